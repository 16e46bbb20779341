/* bands.h - the band syntax of the altitude-bands and adaptive policies,
 * header-only so that each policy stays one self-contained module.
 *
 * A schedule is an ordered list of repeatable `band` keys:
 *
 *     band = [QUANTITY [> | <]] VALUE UNIT FORMULATION STEP [OPTIONS]
 *     band = below FORMULATION STEP [OPTIONS]        (last band only)
 *
 * QUANTITY is altitude (the default), time, speed, qbar (also
 * dynamic_pressure) or mach; `>` (the default) makes the band apply while
 * the quantity is at or above VALUE, `<` while it is below.  The policy
 * chooses the first band, in the order written, whose condition holds;
 * the last band is the fallback that applies when none of the others
 * does, so it has no condition: write it `below` (or `otherwise`), or, in
 * altitude schedules, with an altitude of 0 ft or less.  Every other band
 * declares its edge as a guard, which the core locates exactly; the guard
 * sides, never the raw quantities, decide the band.  OPTIONS (adaptive
 * policy only) are `min_step STEP` and `max_step STEP`, each at most once.
 *
 * A band that could never be chosen is an error: when two bands compare
 * the same quantity the same way, the later one must have the lower
 * VALUE for `>` (altitude bands from the highest down) and the higher for
 * `<` (time bands from the earliest on). */
#ifndef NUTATE_POLICY_BANDS_H
#define NUTATE_POLICY_BANDS_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "nutate/plugin.h"

#define BANDS_MAX 32
#define BAND_TEXT 64

typedef struct band {
	int has_edge;         /* 0: the fallback (the last band) */
	nt_quantity quantity;
	int above;            /* applies while quantity >= threshold, else < */
	double threshold;     /* SI */
	char formulation[BAND_TEXT];
	double step;          /* s: the step, or the first trial step */
	double min_step, max_step; /* s; 0: no bound */
	char name[BAND_TEXT]; /* of its guard and event, e.g. "band-100000ft" */
} band;

typedef struct band_list {
	band b[BANDS_MAX];
	size_t n;
} band_list;

typedef struct band_quantity {
	const char *word;
	nt_quantity quantity;
	const char *unit;  /* of the expected dimension */
	const char *label; /* in the guard name */
} band_quantity;

static const band_quantity band_quantities[] = {
	{ "altitude", NT_Q_ALTITUDE, "ft", "" },
	{ "time", NT_Q_TIME, "s", "time-" },
	{ "speed", NT_Q_SPEED, "ft/s", "speed-" },
	{ "qbar", NT_Q_DYNAMIC_PRESSURE, "psf", "qbar-" },
	{ "dynamic_pressure", NT_Q_DYNAMIC_PRESSURE, "psf", "qbar-" },
	{ "mach", NT_Q_MACH, "", "mach-" },
	{ NULL, 0, NULL, NULL },
};

static inline const char *band_skip(const char *p)
{
	while (*p == ' ' || *p == '\t')
		p++;
	return p;
}

/* Length of the blank-delimited word at p. */
static inline size_t band_word(const char *p)
{
	size_t n = 0;
	while (p[n] && p[n] != ' ' && p[n] != '\t')
		n++;
	return n;
}

static inline int band_is(const char *p, size_t n, const char *word)
{
	return n == strlen(word) && strncmp(p, word, n) == 0;
}

static inline int band_msg(nt_err *err, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static inline int band_msg(nt_err *err, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
	return NT_EINVAL;
}

/* Band i of n (text) refused for why: the host names it at its line
 * (ABI 1.11: "FILE:LINE: [policy] band = TEXT (occurrence I of N)"); a
 * host without refuse_key names the section, so the message says which. */
static inline int band_fail(const nt_host *h, const nt_config *cfg,
			    nt_err *err, size_t i, size_t n, const char *text,
			    const char *why)
{
	char keep[sizeof err->msg];
	snprintf(keep, sizeof keep, "%s", why);
	if (NT_REFUSE_KEY(h, cfg, "band", i) == 0)
		snprintf(err->msg, sizeof err->msg, "%s", keep);
	else
		snprintf(err->msg, sizeof err->msg,
			 "band %zu of %zu ('%.80s'): %.360s", i + 1, n, text,
			 keep);
	return NT_EINVAL;
}

/* The quantity word and comparison at *p, if any (else altitude, >). */
static inline const band_quantity *band_condition(const char **p, int *above)
{
	size_t n = band_word(*p);
	const band_quantity *q = band_quantities;
	while (q->word && !band_is(*p, n, q->word))
		q++;
	*above = 1;
	if (!q->word)
		return band_quantities; /* a bare VALUE: an altitude */
	*p = band_skip(*p + n);
	n = band_word(*p);
	if (band_is(*p, n, "<") || band_is(*p, n, "<="))
		*above = 0;
	if (*above == 0 || band_is(*p, n, ">") || band_is(*p, n, ">="))
		*p = band_skip(*p + n);
	return q;
}

/* "band-" LABEL and VALUE UNIT as written, blanks removed. */
static inline void band_guard_name(band *b, const band_quantity *q,
				   const char *from, const char *to)
{
	size_t k = (size_t)snprintf(b->name, sizeof b->name, "band-%s",
				    q->label);
	for (; from < to && k + 1 < sizeof b->name; from++)
		if (*from != ' ' && *from != '\t')
			b->name[k++] = *from;
	b->name[k] = '\0';
}

/* The edge (QUANTITY, comparison, VALUE UNIT) at *p. */
static inline int band_edge(const nt_host *h, const char **p, band *b,
			    nt_err *err)
{
	const band_quantity *q = band_condition(p, &b->above);
	const char *start = *p, *rest = NULL;
	if (h->parse_quantity(h, start, q->unit, &b->threshold, &rest, err))
		return NT_EINVAL;
	b->has_edge = 1;
	b->quantity = q->quantity;
	band_guard_name(b, q, start, rest);
	*p = rest;
	return 0;
}

/* FORMULATION STEP at *p. */
static inline int band_choice(const nt_host *h, const char **p, band *b,
			      nt_err *err)
{
	size_t n = band_word(*p);
	if (n == 0)
		return band_msg(err, "expected a formulation name and a step");
	if (n >= sizeof b->formulation)
		return band_msg(err, "formulation name too long");
	memcpy(b->formulation, *p, n);
	b->formulation[n] = '\0';
	const char *rest = NULL;
	if (h->parse_quantity(h, band_skip(*p + n), "s", &b->step, &rest, err))
		return NT_EINVAL;
	if (!(b->step > 0))
		return band_msg(err, "the step must be positive");
	*p = rest;
	return 0;
}

/* [min_step STEP] [max_step STEP] at *p, when allowed. */
static inline int band_options(const nt_host *h, const char *p, band *b,
			       int allow_bounds, nt_err *err)
{
	int seen_min = 0, seen_max = 0;
	for (p = band_skip(p); *p; p = band_skip(p)) {
		const char *key = p;
		size_t n = band_word(key);
		int is_min = band_is(key, n, "min_step");
		double *slot = is_min			     ? &b->min_step
			       : band_is(key, n, "max_step") ? &b->max_step
							     : NULL;
		if (!slot)
			return band_msg(err, "unexpected '%.*s' after the step",
					(int)n, key);
		if (!allow_bounds)
			return band_msg(err, "'%.*s': step bounds belong to the "
					"adaptive policy; this one flies fixed "
					"steps", (int)n, key);
		int *seen = is_min ? &seen_min : &seen_max;
		if ((*seen)++)
			return band_msg(err, "'%.*s' given twice: which one "
					"holds?", (int)n, key);
		if (h->parse_quantity(h, band_skip(key + n), "s", slot, &p, err))
			return NT_EINVAL;
		if (!(*slot > 0))
			return band_msg(err, "'%.*s' must be positive", (int)n,
					key);
	}
	if (b->min_step > b->step || (b->max_step > 0 && b->step > b->max_step))
		return band_msg(err, "need min_step <= step <= max_step");
	return 0;
}

/* One band; `last` says whether it is the fallback. */
static inline int band_parse(const nt_host *h, const char *text, int last,
			     int allow_bounds, band *b, nt_err *err)
{
	const char *p = band_skip(text);
	size_t n = band_word(p);
	*b = (band){ 0 };
	if (band_is(p, n, "below") || band_is(p, n, "otherwise")) {
		if (!last)
			return band_msg(err, "only the last band may be '%.*s'",
					(int)n, p);
		p = band_skip(p + n);
	} else if (band_edge(h, &p, b, err))
		return NT_EINVAL;
	if (band_choice(h, &p, b, err) || band_options(h, p, b, allow_bounds,
						       err))
		return NT_EINVAL;
	if (!last || !b->has_edge)
		return 0;
	if (b->quantity != NT_Q_ALTITUDE || !b->above || b->threshold > 0)
		return band_msg(err, "the last band is the fallback for "
				"whatever the others leave, so it has no "
				"condition of its own: write it 'below %s ...' "
				"(or with an altitude of 0 ft or less)",
				b->formulation);
	b->has_edge = 0;
	return 0;
}

/* Band j after band i can never be chosen when both compare the same
 * quantity the same way and j's condition implies i's. */
static inline int band_shadowed(const band *i, const band *j)
{
	if (!i->has_edge || !j->has_edge || i->quantity != j->quantity ||
	    i->above != j->above)
		return 0;
	return i->above ? j->threshold >= i->threshold
			: j->threshold <= i->threshold;
}

static inline int bands_check_order(const band_list *l, const nt_host *h,
				    const nt_config *cfg, nt_err *err)
{
	for (size_t j = 1; j < l->n; j++)
		for (size_t i = 0; i < j; i++) {
			if (!band_shadowed(&l->b[i], &l->b[j]))
				continue;
			char why[400];
			snprintf(why, sizeof why, "can never be chosen: band %zu "
				 "('%s') comes first and holds whenever it does; "
				 "list %s", i + 1, h->get_string_at(cfg, "band", i),
				 l->b[j].above ? "the bands from the highest "
						 "value down"
					       : "the bands from the lowest "
						 "value up");
			return band_fail(h, cfg, err, j, l->n,
					 h->get_string_at(cfg, "band", j), why);
		}
	return 0;
}

/* Read every `band` of cfg into l. */
static inline int bands_read(band_list *l, const nt_host *h,
			     const nt_config *cfg, int allow_bounds,
			     nt_err *err)
{
	size_t n = h->count(cfg, "band");
	*l = (band_list){ .n = n };
	if (n > BANDS_MAX) /* the first one too many */
		(void)NT_REFUSE_KEY(h, cfg, "band", BANDS_MAX);
	if (n == 0 || n > BANDS_MAX)
		return band_msg(err, "%zu bands (1 to %d supported)", n,
				BANDS_MAX);
	for (size_t i = 0; i < n; i++) {
		const char *text = h->get_string_at(cfg, "band", i);
		if (!text || band_parse(h, text, i + 1 == n, allow_bounds,
					&l->b[i], err))
			return band_fail(h, cfg, err, i, n, text ? text : "",
					 err->msg);
	}
	return bands_check_order(l, h, cfg, err);
}

/* The guards: one per band with an edge, in band order. */
static inline size_t bands_guards(const band_list *l, nt_guard *out,
				  size_t max)
{
	size_t k = 0;
	for (size_t i = 0; i < l->n; i++) {
		if (!l->b[i].has_edge)
			continue;
		if (k < max)
			out[k] = (nt_guard){ l->b[i].quantity,
					     l->b[i].threshold, l->b[i].name };
		k++;
	}
	return k;
}

/* The first band whose condition holds on the guard sides, else the
 * fallback. */
static inline const band *bands_choose(const band_list *l, const int *side)
{
	size_t k = 0;
	for (size_t i = 0; i + 1 < l->n; i++, k++)
		if ((side[k] > 0) == (l->b[i].above != 0))
			return &l->b[i];
	return &l->b[l->n - 1];
}

/* Formulation names, each once, for formulation_name(). */
static inline const char *bands_formulation(const band_list *l, size_t i)
{
	for (size_t j = 0; j < l->n; j++) {
		int seen = 0;
		for (size_t k = 0; k < j && !seen; k++)
			seen = strcmp(l->b[k].formulation,
				      l->b[j].formulation) == 0;
		if (!seen && i-- == 0)
			return l->b[j].formulation;
	}
	return NULL;
}

#endif
