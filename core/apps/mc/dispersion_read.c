/* dispersion_read.c - the [dispersion] sections of a config document read
 * into an nt_dispersion (see dispersion.h), on the public API alone: the
 * tables of the core's sections and of the plugins the config names say
 * which values can be dispersed and in which units. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dispersion.h"
#include "numbers.h"
#include "strlist.h"

#define SECTION "dispersion"
#define MAX_TOKENS 24

/* The keys of [dispersion] that are not dispersed values. */
const nt_param nt_dispersion_params[] = {
	{ "seed", NT_P_INT, NULL, "1", NT_P_RANGE, 0, 0, 18446744073709551615.0,
	  NULL,
	  "the generator's seed, an integer >= 0: run i's values depend only "
	  "on (seed, i)" },
	{ "runs", NT_P_INT, NULL, NULL, NT_P_RANGE, 0, 1, 1e8, NULL,
	  "the number of runs when `nutate mc -n` is not given, 1 to 1e8" },
	{ "correlation", NT_P_STRING, NULL, NULL, NT_P_REPEATABLE, 0, 0, 0,
	  NULL,
	  "NAME NAME RHO: the correlation, -1 to 1, of the normal scores of "
	  "two dispersed values (a Gaussian copula); repeat the key for more "
	  "pairs" },
	{ NULL, 0, NULL, NULL, 0, 0, 0, 0, NULL, NULL },
};

const char nt_dispersion_doc[] =
	"distributions of config values for `nutate mc` (docs/monte-carlo.md)."
	"  Besides seed, runs and correlation, every key is a value to "
	"disperse: SECTION.KEY = normal MEAN SIGMA, uniform LO HI or "
	"truncated_normal MEAN SIGMA LO HI, for any key of type \"number with "
	"a unit\" of a core or plugin section (SECTION.KEY[I]: component I of "
	"a vector), each number with a unit of the value's dimension";

/* snprintf that may cut (names and messages are bounded on purpose). */
static void cut_printf(char *buf, size_t len, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static void cut_printf(char *buf, size_t len, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(buf, len, fmt, ap);
	va_end(ap);
}

static size_t tokenize(char *s, char **tok, size_t max)
{
	size_t n = 0;
	for (char *p = s; *p; p++)
		if (*p == ',')
			*p = ' ';
	for (char *save = NULL, *t = strtok_r(s, " \t", &save); t && n < max;
	     t = strtok_r(NULL, " \t", &save))
		tok[n++] = t;
	return n;
}

/* The table of section's keys: the core's, or that of the plugin the
 * config's section holds the parameters of (the library finds it as a
 * model would); NULL with why's message when there is none. */
static const nt_param *section_params(const nutate_doc *doc,
				      nutate_context *ctx, const char *section,
				      nutate_error *why)
{
	for (const nutate_section_info *cs = nutate_core_sections(); cs->name;
	     cs++)
		if (strcmp(cs->name, section) == 0)
			return cs->params;
	nutate_plugin_info info;
	if (!nutate_doc_has_section(doc, section)) {
		nutate_error_set(why, "there is no section [%s] in the config",
				 section);
		return NULL;
	}
	return nutate_section_plugin(ctx, doc, section, &info, why)
		       ? NULL
		       : info.params;
}

/* "file:line" of an entry, or "-s section.key=value" for an override. */
static void entry_where(const nutate_doc *doc, const nutate_doc_entry *e,
			char *buf, size_t len)
{
	if (e->line == 0)
		snprintf(buf, len, "-s %s.%s=%s", e->section, e->key, e->value);
	else
		snprintf(buf, len, "%s:%d", nutate_doc_name(doc), e->line);
}

/* The unit `u` (a token of the distribution) and `expected`: the same
 * dimension, or msg says why not. */
static int check_unit(const char *u, const char *expected, char *msg,
		      size_t len)
{
	nutate_error e = { 0 };
	double f;
	if (nutate_unit_factor_like(u, expected, &f, &e) == 0)
		return 0;
	if (nutate_unit_factor(u, &f, &e)) {
		cut_printf(msg, len, "%s", e.msg);
		return -1;
	}
	char a[64], b[64];
	const char *da = nutate_unit_dimension(u, a, sizeof a);
	const char *db = nutate_unit_dimension(expected, b, sizeof b);
	if (db && strcmp(db, "dimensionless") == 0)
		snprintf(msg, len, "'%s' is a %s, but the value is a plain "
			 "number (no unit)", u, da ? da : "?");
	else
		snprintf(msg, len, "'%s' is a %s, expected a %s", u,
			 da ? da : "?", db ? db : "?");
	return -1;
}

/* A bare number (but 0) for a value of a dimension is refused as in the
 * rest of a config, by the core's own rule and message: "12000" for a
 * speed may have meant ft/s, and would be drawn in m/s. */
static int bare_refused(const char *num, const char *expected, char *msg,
			size_t len)
{
	nutate_error e = { 0 };
	double si;
	if (nutate_quantity_parse(num, expected, &si, 1, NULL, &e) == 0)
		return 0;
	cut_printf(msg, len, "%s", e.msg);
	return -1;
}

typedef struct quantity {
	double num;
	const char *unit; /* NULL: bare (SI) */
} quantity;

/* "N [UNIT] N [UNIT] ..." after the distribution's name: exactly `want`
 * quantities, each unit of the dimension of `expected`. */
static int parse_quantities(char **tok, size_t n, size_t want,
			    const char *expected, quantity *q, char *msg,
			    size_t len)
{
	nutate_error e = { 0 };
	double f;
	expected = expected ? expected : "";
	if (nutate_unit_factor(expected, &f, &e)) {
		cut_printf(msg, len, "%s", e.msg);
		return -1;
	}
	size_t k = 0, i = 0;
	while (i < n) {
		if (k == want) {
			snprintf(msg, len, "unexpected '%s' (%zu values "
				 "expected)", tok[i], want);
			return -1;
		}
		if (nt_app_number(tok[i], &q[k].num, &e)) {
			cut_printf(msg, len, "%s", e.msg);
			return -1;
		}
		q[k].unit = NULL;
		i++;
		if (i < n && nt_app_is_unit_word(tok[i])) {
			if (check_unit(tok[i], expected, msg, len))
				return -1;
			q[k].unit = tok[i++];
		} else if (q[k].num != 0 && bare_refused(tok[i - 1], expected,
							 msg, len)) {
			return -1;
		}
		k++;
	}
	if (k != want) {
		snprintf(msg, len, "%zu values expected, %zu given", want, k);
		return -1;
	}
	return 0;
}

static double unit_factor(const char *u)
{
	double f;
	if (!u || !*u || nutate_unit_factor(u, &f, NULL))
		return 1;
	return f;
}

/* q in the unit `unit` of factor f. */
static double in_unit(const quantity *q, const char *unit, double f)
{
	const char *qu = q->unit ? q->unit : "";
	if (strcmp(qu, unit) == 0)
		return q->num;
	return q->num * unit_factor(qu) / f;
}

/* One `name = DIST ...` line, while it is read. */
typedef struct line_ctx {
	const nutate_doc *doc;
	nutate_context *ctx;
	nutate_doc_entry e;
	char where[400];
	/* the dispersed value's name, parsed */
	char section[96], key[64];
	int component; /* -1: the whole (scalar) value */
	const nt_param *p;
	/* the distribution; the units of q point into text */
	char text[1024];
	size_t kind;
	quantity q[4];
	/* the config's value and the unit the draws are written in */
	const char *nominal;
	char unit[48];
	char *vt[MAX_TOKENS];
	char vec[1024];
} line_ctx;

/* "section.key" or "section.key[I]" into lc's section, key, component. */
static int parse_name(line_ctx *lc, nutate_error *err)
{
	const nutate_doc_entry *e = &lc->e;
	char name[160];
	snprintf(name, sizeof name, "%s", e->key);
	char *dot = strrchr(name, '.');
	if (!dot || dot == name || !dot[1]) {
		char keys[200] = "";
		size_t k = 0;
		for (const nt_param *p = nt_dispersion_params; p->key; p++) {
			cut_printf(keys + k, sizeof keys - k, "%s%s",
				   k ? ", " : "", p->key);
			k = strlen(keys);
		}
		return nutate_error_set(err, "%s: [%s] unknown key '%s' "
					"(expected %s or section.key = "
					"DISTRIBUTION ...)", lc->where,
					e->section, e->key, keys);
	}
	snprintf(lc->section, sizeof lc->section, "%.*s", (int)(dot - name),
		 name);
	snprintf(lc->key, sizeof lc->key, "%s", dot + 1);
	lc->component = -1;
	char *br = strchr(lc->key, '[');
	if (br) {
		char *end;
		long c = strtol(br + 1, &end, 10);
		if (end == br + 1 || strcmp(end, "]") != 0 || c < 0 ||
		    c >= NT_DISPERSION_MAX_VECTOR)
			return nutate_error_set(err, "%s: [%s] %s: expected "
						"key[INDEX], INDEX from 0",
						lc->where, e->section, e->key);
		lc->component = (int)c;
		*br = '\0';
	}
	return 0;
}

/* The declared key of params nearest to key (a misspelling), or NULL. */
static const char *nearest_key(const nt_param *params, const char *key)
{
	const char *keys[256];
	size_t n = 0;
	for (const nt_param *q = params; q->key && n < 256; q++)
		keys[n++] = q->key;
	return nutate_suggest(key, keys, n);
}

/* The declared parameter of the name: a number, which the config gives
 * at most once. */
static int find_param(line_ctx *lc, nutate_error *err)
{
	const nutate_doc_entry *e = &lc->e;
	const char *section = lc->section, *key = lc->key;
	const char *dot = strchr(section, '.');
	if (dot && strncmp(section, "formulation.", 12) != 0)
		return nutate_error_set(err, "%s: [%s] %s: [%s] is the section "
					"of a plugin another is built on, made "
					"once with the model: its values cannot "
					"be dispersed (disperse the plugin's "
					"own, such as a perturbed atmosphere's "
					"seed)", lc->where, e->section, e->key,
					section);
	nutate_error why;
	const nt_param *params = section_params(lc->doc, lc->ctx, section, &why),
		       *p = params;
	if (!p)
		return nutate_error_set(err, "%s: [%s] %s: %s", lc->where,
					e->section, e->key, why.msg);
	while (p->key && strcmp(p->key, key) != 0)
		p++;
	if (!p->key && strcmp(key, "plugin") == 0)
		return nutate_error_set(err, "%s: [%s] %s: the plugin a section "
					"names cannot be dispersed: a campaign "
					"flies one model (a campaign per plugin, "
					"or nutate regress, compares them)",
					lc->where, e->section, e->key);
	/* describe knows plugins by name, not a formulation's instance */
	const char *plugin = nutate_doc_get(lc->doc, section, "plugin", 0);
	if (!p->key) {
		char hint[256];
		return nutate_error_set(err, "%s: [%s] %s: [%s] has no key "
					"'%s'%s (see 'nutate describe %s')",
					lc->where, e->section, e->key, section,
					key,
					nutate_did_you_mean(
						hint, sizeof hint, "; ", '\'',
						nearest_key(params, key)),
					plugin ? plugin : section);
	}
	if (p->type != NT_P_REAL && p->type != NT_P_VECTOR)
		return nutate_error_set(err, "%s: [%s] %s: its value is of type "
					"'%s', which cannot be dispersed (only "
					"numbers with a unit)", lc->where,
					e->section, e->key,
					nutate_param_type_name(p->type));
	if (p->type == NT_P_VECTOR && lc->component < 0)
		return nutate_error_set(err, "%s: [%s] %s is a vector of %u: "
					"disperse its components, e.g. %s[0]",
					lc->where, e->section, e->key, p->count,
					e->key);
	if (p->type == NT_P_REAL && lc->component >= 0)
		return nutate_error_set(err, "%s: [%s] %s: '%s' is not a "
					"vector", lc->where, e->section, e->key,
					key);
	if (p->type == NT_P_VECTOR && lc->component >= (int)p->count)
		return nutate_error_set(err, "%s: [%s] %s: index %d: '%s' has "
					"%u components (0 to %u)", lc->where,
					e->section, e->key, lc->component, key,
					p->count, p->count - 1);
	if (nutate_doc_count(lc->doc, section, key) > 1)
		return nutate_error_set(err, "%s: [%s] %s: the config gives "
					"'%s' several times", lc->where,
					e->section, e->key, key);
	lc->p = p;
	return 0;
}

/* The distribution's name and its quantities. */
static int parse_distribution(line_ctx *lc, nutate_error *err)
{
	const nutate_doc_entry *e = &lc->e;
	char *tok[MAX_TOKENS], msg[300];
	snprintf(lc->text, sizeof lc->text, "%s", e->value);
	size_t nt = tokenize(lc->text, tok, MAX_TOKENS);
	static const char *const kinds[] = { "normal", "uniform",
					     "truncated_normal" };
	static const size_t want[] = { 2, 2, 4 };
	size_t kind = 0;
	while (kind < 3 && (nt == 0 || strcmp(tok[0], kinds[kind]) != 0))
		kind++;
	if (kind == 3)
		return nutate_error_set(err, "%s: [%s] %s: '%s' is not a "
					"distribution (normal MEAN SIGMA, "
					"uniform LO HI, truncated_normal MEAN "
					"SIGMA LO HI)", lc->where, e->section,
					e->key, nt ? tok[0] : "");
	if (parse_quantities(tok + 1, nt - 1, want[kind], lc->p->unit, lc->q,
			     msg, sizeof msg))
		return nutate_error_set(err, "%s: [%s] %s: %s", lc->where,
					e->section, e->key, msg);
	lc->kind = kind;
	return 0;
}

/* The unit the draws are written in: a component's vector keeps the
 * config's unit (and its other components' text); a scalar takes the
 * unit of the distribution's first number. */
static int draw_unit(line_ctx *lc, size_t *nvt, nutate_error *err)
{
	const nutate_doc_entry *e = &lc->e;
	const nt_param *p = lc->p;
	lc->unit[0] = '\0';
	*nvt = 0;
	if (lc->component < 0) {
		if (lc->q[0].unit)
			snprintf(lc->unit, sizeof lc->unit, "%s",
				 lc->q[0].unit);
		return 0;
	}
	if (!lc->nominal)
		return nutate_error_set(err, "%s: [%s] %s: the config has no "
					"'%s' to disperse a component of",
					lc->where, e->section, e->key, lc->key);
	snprintf(lc->vec, sizeof lc->vec, "%s", lc->nominal);
	size_t n = tokenize(lc->vec, lc->vt, MAX_TOKENS);
	const size_t longest = sizeof ((nt_dispersed *)0)->vec_tokens[0] - 1;
	double x;
	int bad = n < p->count || n > p->count + 1;
	for (size_t c = 0; !bad && c < p->count; c++)
		bad = nt_app_number(lc->vt[c], &x, NULL) ||
		      strlen(lc->vt[c]) > longest;
	if (bad)
		return nutate_error_set(err, "%s: [%s] %s: cannot read '%s = "
					"%s'", lc->where, e->section, e->key,
					lc->key, lc->nominal);
	if (n == p->count + 1)
		snprintf(lc->unit, sizeof lc->unit, "%s", lc->vt[p->count]);
	*nvt = n;
	return 0;
}

/* A note when the distribution is not centred on the config's value:
 * the nominal run flies the config's value. */
static void note_off_centre(nt_dispersion *d, const line_ctx *lc,
			    const nt_dist *dist, double f, const char *full)
{
	const nt_param *p = lc->p;
	double nom[NT_DISPERSION_MAX_VECTOR], mean, sigma;
	if (!lc->nominal || d->n_notes >= 4 ||
	    nutate_quantity_parse(lc->nominal, p->unit, nom,
				  p->type == NT_P_VECTOR ? p->count : 1, NULL,
				  NULL))
		return;
	nt_dist_moments(dist, &mean, &sigma);
	double v = nom[lc->component >= 0 ? lc->component : 0] / f;
	const char *blank = *lc->unit ? " " : ""; /* none without a unit */
	if (fabs(mean - v) > 1e-9 * (fabs(v) + fabs(sigma)))
		cut_printf(d->notes[d->n_notes++], sizeof d->notes[0],
			   "%s: [dispersion] %s: the distribution's mean "
			   "%.10g%s%s is not the config's value %.10g%s%s (the "
			   "nominal run flies the config's)", lc->where, full,
			   mean, blank, lc->unit, v, blank, lc->unit);
}

/* err, which names the value ("initial.speed: sigma must not be
 * negative"), put after the line's place and section, in the form of
 * the other messages: "FILE:LINE: [dispersion] initial.speed: ...". */
static int in_section(const line_ctx *lc, nutate_error *err)
{
	char why[sizeof err->msg];
	snprintf(why, sizeof why, "%s", err->msg);
	return nutate_error_set(err, "%s: [%s] %s", lc->where, lc->e.section,
				why);
}

/* The line's distribution, in the draws' unit, added to d. */
static int add_line(nt_dispersion *d, line_ctx *lc, size_t nvt,
		    nutate_error *err)
{
	const nt_param *p = lc->p;
	double f = unit_factor(lc->unit);
	nt_dist dist = { .kind = (nt_dist_kind)lc->kind };
	const quantity *q = lc->q;
	if (lc->kind == NT_DIST_UNIFORM) {
		dist.lo = in_unit(&q[0], lc->unit, f);
		dist.hi = in_unit(&q[1], lc->unit, f);
	} else {
		dist.a = in_unit(&q[0], lc->unit, f);
		dist.b = in_unit(&q[1], lc->unit, f);
		if (lc->kind == NT_DIST_TRUNCATED_NORMAL) {
			dist.lo = in_unit(&q[2], lc->unit, f);
			dist.hi = in_unit(&q[3], lc->unit, f);
		}
	}
	char full[160];
	if (lc->component >= 0)
		cut_printf(full, sizeof full, "%s.%s[%d]", lc->section,
			   lc->key, lc->component);
	else
		cut_printf(full, sizeof full, "%s.%s", lc->section, lc->key);
	if (nt_dispersion_add(d, full, &dist, lc->unit, err))
		return in_section(lc, err);
	nt_dispersed *dp = &d->p[d->n - 1];
	snprintf(dp->section, sizeof dp->section, "%s", lc->section);
	snprintf(dp->key, sizeof dp->key, "%s", lc->key);
	dp->component = lc->component;
	dp->count = lc->component >= 0 ? p->count : 1;
	dp->factor = f;
	dp->line = lc->e.line;
	for (size_t c = 0; lc->component >= 0 && c < p->count && c < nvt; c++)
		snprintf(dp->vec_tokens[c], sizeof dp->vec_tokens[c], "%s",
			 lc->vt[c]);
	note_off_centre(d, lc, &dist, f, full);
	return 0;
}

/* name = DIST ... */
static int read_param(nt_dispersion *d, line_ctx *lc, nutate_error *err)
{
	size_t nvt;
	if (parse_name(lc, err) || find_param(lc, err) ||
	    parse_distribution(lc, err))
		return NT_EINVAL;
	/* The nominal value as the config has it (after -s). */
	lc->nominal = nutate_doc_get(lc->doc, lc->section, lc->key, 0);
	if (!lc->nominal)
		lc->nominal = lc->p->default_value;
	if (draw_unit(lc, &nvt, err) || add_line(d, lc, nvt, err))
		return NT_EINVAL;
	return 0;
}

/* The correlations read so far: each pair once, whatever its order. */
typedef struct {
	char a[160], b[160], where[400];
} corr_seen;

typedef struct {
	corr_seen *v;
	size_t n;
} corr_list;

static int read_correlation(nt_dispersion *d, line_ctx *lc, corr_list *seen,
			    nutate_error *err)
{
	char text[600], *tok[4];
	snprintf(text, sizeof text, "%s", lc->e.value);
	size_t n = tokenize(text, tok, 4);
	double rho;
	if (n != 3)
		return nutate_error_set(err, "%s: [%s] correlation: expected "
					"NAME NAME RHO, e.g. initial.speed "
					"initial.flight_path_angle 0.5",
					lc->where, lc->e.section);
	nutate_error why = { 0 };
	if (nt_app_number(tok[2], &rho, &why))
		return nutate_error_set(err, "%s: [%s] correlation: RHO: %s",
					lc->where, lc->e.section, why.msg);
	for (size_t i = 0; i < seen->n; i++) {
		const corr_seen *c = &seen->v[i];
		if ((strcmp(c->a, tok[0]) == 0 && strcmp(c->b, tok[1]) == 0) ||
		    (strcmp(c->a, tok[1]) == 0 && strcmp(c->b, tok[0]) == 0))
			return nutate_error_set(err, "%s: [%s] correlation of "
						"'%s' and '%s' given twice, "
						"here and at %s: which one "
						"holds?", lc->where,
						lc->e.section, tok[0], tok[1],
						c->where);
	}
	if (nt_dispersion_correlate(d, tok[0], tok[1], rho, lc->e.line,
				    err))
		return in_section(lc, err);
	corr_seen *v = xrealloc(seen->v, (seen->n + 1) * sizeof *v);
	seen->v = v;
	v = &v[seen->n++];
	snprintf(v->a, sizeof v->a, "%s", tok[0]);
	snprintf(v->b, sizeof v->b, "%s", tok[1]);
	snprintf(v->where, sizeof v->where, "%s", lc->where);
	return 0;
}

/* seed = S or runs = N, each at most once. */
static int read_count(nt_dispersion *d, line_ctx *lc, int *have_seed,
		      int *have_runs, nutate_error *err)
{
	const nutate_doc_entry *e = &lc->e;
	int seed = e->key[0] == 's';
	const nt_param *p = &nt_dispersion_params[seed ? 0 : 1];
	if (seed ? (*have_seed)++ : (*have_runs)++)
		return nutate_error_set(err, "%s: [%s] '%s' given twice",
					lc->where, e->section, e->key);
	/* Digits only: strtoull would take a sign and blanks, and makes
	 * 2^64 and more ULLONG_MAX. */
	char *end;
	errno = 0;
	unsigned long long v = strtoull(e->value, &end, 10);
	if (end == e->value || *end || !isdigit((unsigned char)e->value[0]) ||
	    errno == ERANGE ||
	    (!seed && ((double)v < p->min || (double)v > p->max)))
		return nutate_error_set(err, "%s: [%s] %s: '%s' is not %s",
					lc->where, e->section, e->key, e->value,
					seed ? "an integer from 0 to 2^64 - 1"
					     : "a number of runs from 1 to "
					       "100000000");
	if (seed)
		d->seed = (uint64_t)v;
	else
		d->runs = (long)v;
	return 0;
}

static int is_dispersion_section(const char *s)
{
	size_t n = strlen(SECTION);
	return strncmp(s, SECTION, n) == 0 && (s[n] == '\0' ||
					       (s[n] == '.' && s[n + 1]));
}

static int is_fixed_key(const char *key)
{
	for (const nt_param *p = nt_dispersion_params; p->key; p++)
		if (strcmp(p->key, key) == 0)
			return 1;
	return 0;
}

int nt_dispersion_read(nt_dispersion *d, const nutate_doc *doc,
		       nutate_context *ctx, nutate_error *err)
{
	*d = (nt_dispersion){ .seed = 1 };
	int have_seed = 0, have_runs = 0;
	corr_list seen = { NULL, 0 };
	size_t n = nutate_doc_entry_count(doc);
	/* Parameters first, then the correlations that name them. */
	for (int pass = 0; pass < 2; pass++)
		for (size_t i = 0; i < n; i++) {
			line_ctx lc = { .doc = doc, .ctx = ctx };
			if (nutate_doc_entry_get(doc, i, &lc.e) ||
			    !is_dispersion_section(lc.e.section))
				continue;
			entry_where(doc, &lc.e, lc.where, sizeof lc.where);
			int fixed = is_fixed_key(lc.e.key);
			int rc = 0;
			if (pass == 0 && !fixed)
				rc = read_param(d, &lc, err);
			else if (pass == 1 &&
				 strcmp(lc.e.key, "correlation") == 0)
				rc = read_correlation(d, &lc, &seen, err);
			else if (pass == 1 && fixed)
				rc = read_count(d, &lc, &have_seed, &have_runs,
						err);
			if (rc) {
				free(seen.v);
				nt_dispersion_free(d);
				return NT_EINVAL;
			}
		}
	free(seen.v);
	if (nt_dispersion_prepare(d, err)) {
		/* "LINE: why" from the matrix, the file in front */
		char why[sizeof err->msg];
		snprintf(why, sizeof why, "%s", err->msg);
		nutate_error_set(err, "%s:%s", nutate_doc_name(doc), why);
		nt_dispersion_free(d);
		return NT_EINVAL;
	}
	return 0;
}
