/* config.c - validation of INI sections against declared parameters. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "config.h"
#include "error.h"
#include "nutate/nutate.h" /* nutate_format_shortest */
#include "suggest.h"
#include "units.h"

typedef struct nt_value {
	nt_ini_entry *entry; /* first occurrence, NULL when defaulted/absent */
	const char *text;    /* entry's value or the default; NULL: absent */
	double v[NT_MAX_VECTOR];
	long i;
	int b;
	int stale; /* v was set as a number: text no longer says it */
	/* A repeatable key: every occurrence, parsed, in file order. */
	struct nt_value *occ;
	size_t n_occ;
} nt_value;

struct nt_config {
	nt_ini *ini;
	char *section;
	const nt_param *params;
	size_t n_params;
	nt_value *values;
	/* the instances of its NT_P_PLUGIN keys (the model's: model.c) */
	const nt_config_child *children;
	size_t n_children;
	/* the value create() refused (nt_config_refuse_key): key k + 1 of
	 * the table (0: none) and its occurrence */
	size_t refused, refused_i;
};

/* Whether two keys are the same: the first letters decide most (a
 * section's keys are looked up at every change between flights). */
static int same_key(const char *a, const char *b)
{
	return a[0] == b[0] && strcmp(a, b) == 0;
}

static size_t table_length(const nt_param *p)
{
	size_t n = 0;
	while (p && p[n].key)
		n++;
	return n;
}

const char *nt_config_where(const nt_ini *ini, const nt_ini_entry *e,
			    char *buf, size_t len)
{
	if (e && e->line == 0)
		snprintf(buf, len, "-s %s.%s=%s", e->section, e->key, e->value);
	else if (e)
		snprintf(buf, len, "%s:%d", nt_ini_entry_file(ini, e), e->line);
	else
		snprintf(buf, len, "%s", ini->file);
	return buf;
}

const char *nt_config_section_where(const nt_ini *ini, const char *section,
				    char *buf, size_t len)
{
	int line = nt_ini_section_line(ini, section);
	if (line > 0)
		snprintf(buf, len, "%s:%d", nt_ini_section_file(ini, section),
			 line);
	else
		snprintf(buf, len, "%s", ini->file);
	return buf;
}

const char *nt_ptype_name(nt_ptype t)
{
	switch (t) {
	case NT_P_REAL: return "number with a unit";
	case NT_P_VECTOR: return "numbers with a unit";
	case NT_P_INT: return "integer";
	case NT_P_BOOL: return "boolean";
	case NT_P_ENUM: return "choice";
	case NT_P_STRING: return "text";
	case NT_P_PLUGIN: return "plugin";
	}
	return "?";
}

/* "greater than 0 s" style check of every component in SI. */
/* p's bounds in unit: "at least A u", "in [A u, B u]", ...; without
 * words (the same bounds again in another unit), "A u" or "[A u, B u]". */
static void range_text(const nt_param *p, const char *unit, int words,
		       char *buf, size_t len)
{
	double lo = p->min, hi = p->max;
	nt_unit_from_si(unit, p->min, &lo);
	nt_unit_from_si(unit, p->max, &hi);
	char lo_s[64], hi_s[64];
	snprintf(lo_s, sizeof lo_s, "%.10g%s%s", lo, *unit ? " " : "", unit);
	snprintf(hi_s, sizeof hi_s, "%.10g%s%s", hi, *unit ? " " : "", unit);
	int min_ex = (p->flags & NT_P_MIN_EXCLUSIVE) != 0,
	    max_ex = (p->flags & NT_P_MAX_EXCLUSIVE) != 0;
	if (isinf(p->max))
		snprintf(buf, len, "%s%s",
			 !words ? "" : min_ex ? "greater than " : "at least ",
			 lo_s);
	else if (isinf(p->min)) /* not "[-inf, 0]" */
		snprintf(buf, len, "%s%s",
			 !words ? "" : max_ex ? "less than " : "at most ", hi_s);
	else
		snprintf(buf, len, "%s%c%s, %s%c", words ? "in " : "",
			 min_ex ? '(' : '[', lo_s, hi_s, max_ex ? ')' : ']');
}

/* v (n SI numbers) within p's range, or -1 with msg saying the range in
 * the unit the value was written in (written; NULL or "": p's), so that
 * "0 ft" is not told of km, and in p's own too where that differs and a
 * bound is not 0 (the plugin's round numbers). */
static int check_range(const nt_param *p, const double *v, size_t n,
		       const char *written, char *msg, size_t len)
{
	if (!(p->flags & NT_P_RANGE))
		return 0;
	const char *unit = p->unit ? p->unit : "";
	const char *in = written && *written ? written : unit;
	for (size_t k = 0; k < n; k++) {
		int lo_bad = (p->flags & NT_P_MIN_EXCLUSIVE) ? v[k] <= p->min
							     : v[k] < p->min;
		int hi_bad = (p->flags & NT_P_MAX_EXCLUSIVE) ? v[k] >= p->max
							     : v[k] > p->max;
		if (!lo_bad && !hi_bad)
			continue;
		char mine[160], theirs[160];
		range_text(p, in, 1, mine, sizeof mine);
		int zero = (isinf(p->max) || p->max == 0) &&
			   (isinf(p->min) || p->min == 0);
		if (strcmp(in, unit) == 0 || zero) {
			snprintf(msg, len, "must be %s", mine);
		} else {
			range_text(p, unit, 0, theirs, sizeof theirs);
			snprintf(msg, len, "must be %s, that is %s", mine,
				 theirs);
		}
		return -1;
	}
	return 0;
}

/* The unit a number's text (read whole, numbers then a unit) was written
 * in: its last word when that is a unit, else "" (a bare number).  The
 * blanks are the number reader's, whatever the locale. */
static void written_unit(const char *text, char *buf, size_t len)
{
	const char *blank = " \t\n\r\f\v";
	size_t n = strlen(text);
	while (n && strchr(blank, text[n - 1]))
		n--;
	size_t start = n;
	while (start && !strchr(blank, text[start - 1]))
		start--;
	nt_unit u;
	char msg[8];
	snprintf(buf, len, "%.*s", (int)(n - start), text + start);
	if (start == 0 || nt_unit_parse(buf, &u, msg, sizeof msg))
		buf[0] = '\0';
}

static int parse_bool(const char *s, int *out)
{
	static const char *const yes[] = { "true", "yes", "on", "1" };
	static const char *const no[] = { "false", "no", "off", "0" };
	for (size_t i = 0; i < 4; i++) {
		if (strcasecmp(s, yes[i]) == 0)
			return *out = 1, 0;
		if (strcasecmp(s, no[i]) == 0)
			return *out = 0, 0;
	}
	return -1;
}

void nt_list_names(const char *const *names, size_t n, char *buf,
		   size_t len)
{
	size_t used = 0;
	buf[0] = '\0';
	for (size_t i = 0; names && i < n && names[i] && used < len; i++)
		used += (size_t)snprintf(buf + used, len - used, "%s%s",
					 i ? ", " : "", names[i]);
}

/* An integer written as describe writes a range's ends ("1e8", "1e+15"):
 * digits, an exponent of at most 15, a whole number below 2^53; 1 and
 * *out, else 0. */
static int integer_in_e_notation(const char *text, long *out)
{
	char *end;
	const char *p = text + (*text == '-' || *text == '+');
	if (!isdigit((unsigned char)*p))
		return 0;
	while (isdigit((unsigned char)*p))
		p++;
	if (*p != 'e' && *p != 'E')
		return 0;
	long ex = strtol(p + 1, &end, 10);
	double v = strtod(text, NULL);
	if (*end || end == p + 1 || ex < 0 || ex > 15 || !(fabs(v) < 0x1p53) ||
	    v != floor(v))
		return 0;
	*out = (long)v;
	return 1;
}

/* Parse text for p into val; message into msg on failure. */
static int parse_value(const nt_param *p, const char *text, nt_value *val,
		       char *msg, size_t len)
{
	char *end;
	switch (p->type) {
	case NT_P_REAL:
	case NT_P_VECTOR: {
		size_t n = p->type == NT_P_REAL ? 1 : p->count;
		if (nt_quantity_parse(text, p->unit, val->v, n, NULL, msg, len))
			return -1;
		char written[64];
		written_unit(text, written, sizeof written);
		return check_range(p, val->v, n, written, msg, len);
	}
	case NT_P_INT:
		errno = 0;
		val->i = strtol(text, &end, 10);
		if (errno == ERANGE) {
			snprintf(msg, len, "'%s' is out of the integer range", text);
			return -1;
		}
		if (end != text && (*end == 'e' || *end == 'E') &&
		    integer_in_e_notation(text, &val->i))
			end = (char *)text + strlen(text); /* "1e8", as describe */
		if (end == text || *end) {
			snprintf(msg, len, "'%s' is not an integer", text);
			return -1;
		}
		val->v[0] = (double)val->i;
		return check_range(p, val->v, 1, NULL, msg, len);
	case NT_P_BOOL:
		if (parse_bool(text, &val->b)) {
			snprintf(msg, len, "'%s' is not true or false (true, "
				 "yes, on or 1; false, no, off or 0)", text);
			return -1;
		}
		return 0;
	case NT_P_ENUM: {
		size_t n = 0;
		for (; p->choices && p->choices[n]; n++)
			if (strcmp(text, p->choices[n]) == 0)
				return 0;
		char choices[256];
		nt_list_names(p->choices, SIZE_MAX, choices, sizeof choices);
		const char *near = n ? nt_suggest(text, p->choices, n) : NULL;
		char hint[256];
		snprintf(msg, len, "'%s' is not one of: %s%s", text, choices,
			 nt_did_you_mean(hint, sizeof hint, "; ", '\'', near));
		return -1;
	}
	case NT_P_STRING:
	case NT_P_PLUGIN: /* a name: the model finds the plugin */
		if (!*text) {
			snprintf(msg, len, "empty value");
			return -1;
		}
		return 0;
	}
	snprintf(msg, len, "undeclared type");
	return -1;
}

static const nt_param *find_param(const nt_param *params, const char *key)
{
	for (size_t i = 0; params && params[i].key; i++)
		if (same_key(params[i].key, key))
			return &params[i];
	return NULL;
}

/* What follows a key no table holds in a message: the nearest of the
 * section's keys (and extra_key) suggested, or, when none is near, the
 * keys there are, where a program would point to its own listing. */
static void key_hint(const nt_config *c, const char *key,
		     const char *extra_key, char *buf, size_t len)
{
	const char *keys[64];
	size_t n = 0;
	for (size_t i = 0; i < c->n_params && n < 63; i++)
		keys[n++] = c->params[i].key;
	if (extra_key)
		keys[n++] = extra_key;
	const char *near = nt_suggest(key, keys, n);
	if (near) {
		nt_did_you_mean(buf, len, "; ", '\'', near);
		return;
	}
	char list[512];
	nt_list_names(keys, n, list, sizeof list);
	snprintf(buf, len, " (%s: %s)", n == 1 ? "its one key" : "its keys",
		 n ? list : "none");
}

static int unknown_key(nt_config *c, const nt_ini_entry *e, const char *owner,
		       const char *extra_key, nt_err *err)
{
	char where[256], hint[600];
	nt_config_where(c->ini, e, where, sizeof where);
	key_hint(c, e->key, extra_key, hint, sizeof hint);
	return nt_err_set(err, "%s: [%s] unknown key '%s' for %s%s", where,
			  c->section, e->key, owner, hint);
}

/* The second entry of a key that may be given once, named by its line. */
static int given_twice(nt_config *c, const nt_ini_entry *e, nt_err *err)
{
	if (nt_ini_get(c->ini, c->section, e->key, 1) != e)
		return 0;
	char where[256];
	return nt_err_set(err, "%s: [%s] key '%s' given twice",
			  nt_config_where(c->ini, e, where, sizeof where),
			  c->section, e->key);
}

/* Every entry of the section is a declared key (or extra_key, the
 * section's own "plugin"), and one not repeatable is given once. */
static int check_entries(nt_config *c, const char *owner,
			 const char *extra_key, nt_err *err)
{
	for (size_t i = 0; i < c->ini->n; i++) {
		nt_ini_entry *e = &c->ini->entries[i];
		if (strcmp(e->section, c->section) != 0)
			continue;
		if (extra_key && strcmp(e->key, extra_key) == 0) {
			e->used = 1;
			if (given_twice(c, e, err))
				return NT_EINVAL;
			continue;
		}
		const nt_param *p = find_param(c->params, e->key);
		if (!p)
			return unknown_key(c, e, owner, extra_key, err);
		e->used = 1;
		if (!(p->flags & NT_P_REPEATABLE) && given_twice(c, e, err))
			return NT_EINVAL;
	}
	return 0;
}

/* "-s SECTION.KEY=SI" of the numbers v of p, which nt_config_set_real
 * set (no line of the file says them), into buf. */
static const char *set_where(const nt_config *c, const nt_param *p,
			     const double *v, char *text, size_t tlen,
			     char *buf, size_t len)
{
	nt_si_text(p, v, text, tlen);
	snprintf(buf, len, "-s %s.%s=%s", c->section, p->key, text);
	return buf;
}

/* "WHERE: [section] key = text" of val, p's value, as every refusal of a
 * value names it: WHERE the file:line or the -s that wrote it (the file
 * alone for a default), the -s of the SI text for a number set through
 * the API; then " (occurrence I of N)" for occurrence i of a repeatable
 * key's n (n = 0: a single key), or " (in the declared default)". */
static void value_named(const nt_config *c, const nt_param *p,
			const nt_value *val, size_t i, size_t n, char *buf,
			size_t len)
{
	char where[NT_SI_TEXT_MAX + 256], text[NT_SI_TEXT_MAX], suffix[64];
	const char *shown = val->text;
	if (val->stale) {
		set_where(c, p, val->v, text, sizeof text, where, sizeof where);
		shown = text;
	} else
		nt_config_where(c->ini, val->entry, where, sizeof where);
	if (n)
		snprintf(suffix, sizeof suffix, " (occurrence %zu of %zu)",
			 i + 1, n);
	else
		snprintf(suffix, sizeof suffix, "%s",
			 val->entry || val->stale ? ""
						  : " (in the declared default)");
	snprintf(buf, len, "%s: [%s] %s%s%s%s", where, c->section, p->key,
		 shown ? " = " : "", shown ? shown : "", suffix);
}

/* Every occurrence of a repeatable key, each validated against its
 * declared type, unit and range as a single key is. */
static int fill_repeated(nt_config *c, const nt_param *p, nt_value *val,
			 nt_err *err)
{
	size_t n = nt_ini_count(c->ini, c->section, p->key);
	if (n == 0)
		return 0;
	val->occ = calloc(n, sizeof *val->occ);
	if (!val->occ)
		return nt_err_set(err, "out of memory");
	val->n_occ = n;
	for (size_t i = 0; i < n; i++) {
		nt_value *o = &val->occ[i];
		char named[sizeof err->msg], msg[400];
		o->entry = nt_ini_get(c->ini, c->section, p->key, i);
		o->text = o->entry->value;
		if (parse_value(p, o->text, o, msg, sizeof msg) == 0)
			continue;
		value_named(c, p, o, i, n, named, sizeof named);
		return nt_err_set(err, "%s: %s", named, msg);
	}
	return 0;
}

static int fill_value(nt_config *c, size_t k, const char *owner, nt_err *err)
{
	const nt_param *p = &c->params[k];
	nt_value *val = &c->values[k];
	val->entry = nt_ini_get(c->ini, c->section, p->key, 0);
	val->text = val->entry ? val->entry->value : p->default_value;
	char where[256], msg[400];
	if (!val->text) {
		if (!(p->flags & NT_P_REQUIRED))
			return 0;
		return nt_err_set(err, "%s: [%s] missing required key '%s' "
				  "for %s (%s%s%s)",
				  nt_config_section_where(c->ini, c->section,
							  where, sizeof where),
				  c->section, p->key, owner,
				  p->doc ? p->doc : "",
				  p->unit && *p->unit ? ", e.g. in " : "",
				  p->unit ? p->unit : "");
	}
	if (p->flags & NT_P_REPEATABLE)
		return fill_repeated(c, p, val, err);
	if (parse_value(p, val->text, val, msg, sizeof msg) == 0)
		return 0;
	char named[sizeof err->msg];
	value_named(c, p, val, 0, 0, named, sizeof named);
	return nt_err_set(err, "%s: %s", named, msg);
}

int nt_config_build(nt_config **out, nt_ini *ini, const char *section,
		    const nt_param *params, const char *owner,
		    const char *extra_key, nt_err *err)
{
	nt_config *c = calloc(1, sizeof *c);
	*out = NULL;
	if (!c)
		return nt_err_set(err, "out of memory");
	c->ini = ini;
	c->params = params;
	c->n_params = table_length(params);
	c->section = strdup(section);
	c->values = calloc(c->n_params + 1, sizeof *c->values);
	if (!c->section || !c->values) {
		nt_config_free(c);
		return nt_err_set(err, "out of memory");
	}
	int rc = check_entries(c, owner, extra_key, err);
	for (size_t k = 0; rc == 0 && k < c->n_params; k++)
		rc = fill_value(c, k, owner, err);
	if (rc) {
		nt_config_free(c);
		return rc;
	}
	*out = c;
	return 0;
}

void nt_config_free(nt_config *c)
{
	if (!c)
		return;
	for (size_t k = 0; c->values && k < c->n_params; k++)
		free(c->values[k].occ);
	free(c->section);
	free(c->values);
	free(c);
}

/* The value of a single key of that type.  A repeatable key has no one
 * value: its getters are the *_at ones (a STRING's first occurrence
 * stays readable, as it always was). */
static const nt_value *lookup(const nt_config *c, const char *key,
			      nt_ptype type)
{
	for (size_t k = 0; k < c->n_params; k++) {
		const nt_param *p = &c->params[k];
		if (!same_key(p->key, key))
			continue;
		if (p->type != type || !c->values[k].text)
			return NULL;
		if ((p->flags & NT_P_REPEATABLE) && type != NT_P_STRING &&
		    type != NT_P_ENUM)
			return NULL;
		return &c->values[k];
	}
	return NULL;
}

/* Occurrence i of a repeatable key of that type, or NULL. */
static const nt_value *lookup_at(const nt_config *c, const char *key,
				 nt_ptype type, size_t i)
{
	for (size_t k = 0; k < c->n_params; k++) {
		const nt_param *p = &c->params[k];
		if (!same_key(p->key, key))
			continue;
		if (p->type != type || !(p->flags & NT_P_REPEATABLE) ||
		    i >= c->values[k].n_occ)
			return NULL;
		return &c->values[k].occ[i];
	}
	return NULL;
}

int nt_config_get_real_at(const nt_config *c, const char *key, size_t i,
			  double *out)
{
	const nt_value *v = lookup_at(c, key, NT_P_REAL, i);
	if (!v)
		return NT_EINVAL;
	*out = v->v[0];
	return 0;
}

int nt_config_get_vector_at(const nt_config *c, const char *key, size_t i,
			    double *out, size_t n)
{
	const nt_value *v = lookup_at(c, key, NT_P_VECTOR, i);
	const nt_param *p = find_param(c->params, key);
	if (!v || !p || n != p->count)
		return NT_EINVAL;
	memcpy(out, v->v, n * sizeof *out);
	return 0;
}

int nt_config_get_int_at(const nt_config *c, const char *key, size_t i,
			 long *out)
{
	const nt_value *v = lookup_at(c, key, NT_P_INT, i);
	if (!v)
		return NT_EINVAL;
	*out = v->i;
	return 0;
}

int nt_config_get_bool_at(const nt_config *c, const char *key, size_t i,
			  int *out)
{
	const nt_value *v = lookup_at(c, key, NT_P_BOOL, i);
	if (!v)
		return NT_EINVAL;
	*out = v->b;
	return 0;
}

int nt_config_get_real(const nt_config *c, const char *key, double *out)
{
	const nt_value *v = lookup(c, key, NT_P_REAL);
	if (!v)
		return NT_EINVAL;
	*out = v->v[0];
	return 0;
}

int nt_config_get_vector(const nt_config *c, const char *key, double *out,
			 size_t n)
{
	const nt_value *v = lookup(c, key, NT_P_VECTOR);
	const nt_param *p = find_param(c->params, key);
	if (!v || !p || n != p->count)
		return NT_EINVAL;
	memcpy(out, v->v, n * sizeof *out);
	return 0;
}

int nt_config_get_int(const nt_config *c, const char *key, long *out)
{
	const nt_value *v = lookup(c, key, NT_P_INT);
	if (!v)
		return NT_EINVAL;
	*out = v->i;
	return 0;
}

int nt_config_get_bool(const nt_config *c, const char *key, int *out)
{
	const nt_value *v = lookup(c, key, NT_P_BOOL);
	if (!v)
		return NT_EINVAL;
	*out = v->b;
	return 0;
}

const char *nt_config_get_string(const nt_config *c, const char *key)
{
	const nt_value *v = lookup(c, key, NT_P_STRING);
	if (!v)
		v = lookup(c, key, NT_P_ENUM);
	if (!v)
		v = lookup(c, key, NT_P_PLUGIN);
	return v ? v->text : NULL;
}

void nt_config_set_children(nt_config *c, const nt_config_child *children,
			    size_t n)
{
	c->children = children;
	c->n_children = n;
}

const nt_instance *nt_config_child_instance(const nt_config *c,
					   const char *key)
{
	for (size_t i = 0; c && i < c->n_children; i++)
		if (strcmp(c->children[i].key, key) == 0)
			return c->children[i].inst;
	return NULL;
}

size_t nt_config_count(const nt_config *c, const char *key)
{
	/* A declared key given once at most: its view knows (no search of
	 * the whole INI, which re-reading a section between flights does
	 * for every optional key). */
	for (size_t k = 0; k < c->n_params; k++)
		if (same_key(c->params[k].key, key) &&
		    !(c->params[k].flags & NT_P_REPEATABLE))
			return c->values[k].entry != NULL;
	return nt_ini_count(c->ini, c->section, key);
}

const char *nt_config_stale_key(const nt_config *c, size_t k)
{
	return c && k < c->n_params && c->values[k].stale ? c->params[k].key
							  : NULL;
}

size_t nt_config_param_count(const nt_config *c)
{
	return c ? c->n_params : 0;
}

void nt_config_clear_stale(nt_config *c)
{
	for (size_t k = 0; c && k < c->n_params; k++)
		c->values[k].stale = 0;
}

const char *nt_config_get_string_at(const nt_config *c, const char *key,
				    size_t i)
{
	const nt_ini_entry *e = nt_ini_get(c->ini, c->section, key, i);
	return e ? e->value : NULL;
}

const char *nt_config_section(const nt_config *c)
{
	return c->section;
}

const char *nt_config_key_where(const nt_config *c, const char *key,
				char *buf, size_t len)
{
	/* a number set through the API (nt_config_set_real): no line of the
	 * file says it, the -s of its value as SI text does */
	char text[NT_SI_TEXT_MAX];
	for (size_t k = 0; k < c->n_params; k++)
		if (c->values[k].stale && same_key(c->params[k].key, key))
			return set_where(c, &c->params[k], c->values[k].v, text,
					 sizeof text, buf, len);
	const nt_ini_entry *e = nt_ini_get(c->ini, c->section, key, 0);
	return e ? nt_config_where(c->ini, e, buf, len)
		 : nt_config_section_where(c->ini, c->section, buf, len);
}

int nt_config_refuse_key(const nt_config *c, const char *key, size_t i)
{
	for (size_t k = 0; c && key && k < c->n_params; k++) {
		if (!same_key(c->params[k].key, key))
			continue;
		int repeatable = (c->params[k].flags & NT_P_REPEATABLE) != 0;
		if (i >= (repeatable ? c->values[k].n_occ : 1))
			return NT_EINVAL;
		/* the view is the host's (made by nt_config_build): what the
		 * plugin refused is the one mark it leaves on it */
		nt_config *own = (nt_config *)c;
		own->refused = k + 1;
		own->refused_i = i;
		return 0;
	}
	return NT_EINVAL;
}

const char *nt_config_take_refusal(const nt_config *c, char *buf,
				   size_t len)
{
	if (!c || !c->refused)
		return NULL;
	size_t k = c->refused - 1, i = c->refused_i;
	const nt_param *p = &c->params[k];
	const nt_value *val = &c->values[k];
	((nt_config *)c)->refused = 0; /* as nt_config_refuse_key marks */
	if (p->flags & NT_P_REPEATABLE) {
		value_named(c, p, &val->occ[i], i, val->n_occ, buf, len);
	} else if (!val->text) { /* absent: where it would go */
		char where[256];
		snprintf(buf, len, "%s: [%s] %s (not given)",
			 nt_config_section_where(c->ini, c->section, where,
						 sizeof where),
			 c->section, p->key);
	} else {
		value_named(c, p, val, 0, 0, buf, len);
	}
	return buf;
}

void nt_si_text(const nt_param *p, const double *v, char *buf, size_t len)
{
	size_t n = p->type == NT_P_VECTOR ? p->count : 1;
	char unit[64] = "", msg[256];
	nt_unit u;
	if (nt_unit_parse(p->unit ? p->unit : "", &u, msg, sizeof msg) == 0)
		nt_dim_si_unit(u.dim, unit, sizeof unit);
	size_t used = 0;
	buf[0] = '\0';
	for (size_t i = 0; i < n && used + 30 < len; i++) {
		if (i)
			buf[used++] = ' ';
		used += (size_t)nutate_format_shortest(buf + used, len - used,
						       v[i]);
	}
	if (*unit && used < len)
		snprintf(buf + used, len - used, " %s", unit);
}

int nt_config_set_real(nt_config *c, const char *key, size_t component,
		       double si, nt_real_undo *undo, nt_err *err)
{
	for (size_t k = 0; k < c->n_params; k++) {
		const nt_param *p = &c->params[k];
		if (!same_key(p->key, key))
			continue;
		size_t n = p->type == NT_P_VECTOR ? p->count : 1;
		if ((p->type != NT_P_REAL && p->type != NT_P_VECTOR) ||
		    (p->flags & NT_P_REPEATABLE))
			return nt_err_set(err, "[%s] %s is a %s, not a number "
					  "that can be set", c->section, key,
					  nt_ptype_name(p->type));
		if (component >= n)
			return nt_err_set(err, "[%s] %s has %zu component%s, "
					  "not %zu", c->section, key, n,
					  n == 1 ? "" : "s", component + 1);
		if (!isfinite(si))
			return nt_err_set(err, "[%s] %s: %g is not finite",
					  c->section, key, si);
		nt_value *val = &c->values[k];
		if (!val->text)
			return nt_err_set(err, "[%s] %s has no value to change "
					  "(give it in the config)", c->section,
					  key);
		double v[NT_MAX_VECTOR];
		memcpy(v, val->v, sizeof v);
		v[component] = si;
		char msg[400];
		if (check_range(p, v, n, NULL, msg, sizeof msg)) {
			/* as a -s of the whole value would be named */
			nt_value set = { .stale = 1 };
			char named[sizeof err->msg];
			memcpy(set.v, v, sizeof v);
			value_named(c, p, &set, 0, 0, named, sizeof named);
			return nt_err_set(err, "%s: %s", named, msg);
		}
		if (undo)
			*undo = (nt_real_undo){ k, component,
						val->v[component], val->stale };
		val->v[component] = si;
		val->stale = 1;
		return 0;
	}
	char hint[600];
	key_hint(c, key, NULL, hint, sizeof hint);
	return nt_err_set(err, "[%s] has no key '%s'%s", c->section, key, hint);
}

void nt_config_undo_real(nt_config *c, const nt_real_undo *undo)
{
	nt_value *val = &c->values[undo->k];
	val->v[undo->component] = undo->v;
	val->stale = undo->stale;
}

void nt_config_relink(nt_config *c)
{
	for (size_t k = 0; c && k < c->n_params; k++) {
		nt_value *v = &c->values[k];
		v->entry = nt_ini_get(c->ini, c->section, c->params[k].key, 0);
		v->text = v->entry ? v->entry->value
				   : c->params[k].default_value;
	}
}

const nt_param *nt_config_params(const nt_config *c)
{
	return c->params;
}

/* p's key: not empty, not the section's own `plugin`, and only what a
 * config's key can hold: besides nt_name_problem's, no '.' (-s
 * section.key=value and a plugin key's [SECTION.KEY] split at the last
 * one) and no ':' (inih ends a key there, as at '='). */
static int check_key(const nt_param *p, nt_err *err)
{
	char why[200];
	if (!*p->key)
		return nt_err_set(err, "a parameter key is empty");
	if (strcmp(p->key, "plugin") == 0)
		return nt_err_set(err, "parameter key 'plugin' is reserved");
	if (nt_name_problem(p->key, ".:", why, sizeof why))
		return nt_err_set(err, "parameter key %s, which no key of a "
				  "config can hold", why);
	return 0;
}

/* p's type and what it takes: a plugin's kind, a vector's count, an
 * enum's choices, and a unit on a number or a vector only (any other
 * type's value has no unit, so one there would be shown and ignored). */
static int check_type(const nt_param *p, nt_err *err)
{
	char msg[400];
	nt_unit u;
	int number = p->type == NT_P_REAL || p->type == NT_P_VECTOR;
	if (p->type < NT_P_REAL || p->type > NT_P_PLUGIN)
		return nt_err_set(err, "parameter '%s': unknown type %d",
				  p->key, (int)p->type);
	if (p->type == NT_P_PLUGIN &&
	    (p->count < NT_KIND_FORMULATION || p->count > NT_KIND_MASS ||
	     (p->flags & NT_P_REPEATABLE)))
		return nt_err_set(err, "parameter '%s': a plugin parameter "
				  "names one plugin of a kind (count: "
				  "NT_KIND_*)", p->key);
	if (!number && p->unit && *p->unit)
		return nt_err_set(err, "parameter '%s': unit '%s' on a%s %s, "
				  "which takes none: only a number or a vector "
				  "has a unit (leave .unit NULL)", p->key,
				  p->unit, p->type == NT_P_INT ? "n" : "",
				  nt_ptype_name(p->type));
	if (number && nt_unit_parse(p->unit ? p->unit : "", &u, msg, sizeof msg))
		return nt_err_set(err, "parameter '%s': %s", p->key, msg);
	if (p->type == NT_P_VECTOR &&
	    (p->count < 1 || p->count > NT_MAX_VECTOR))
		return nt_err_set(err, "parameter '%s': vector of %u "
				  "components (1 to %d)", p->key, p->count,
				  NT_MAX_VECTOR);
	if (p->type == NT_P_ENUM && (!p->choices || !p->choices[0]))
		return nt_err_set(err, "parameter '%s': choice without choices",
				  p->key);
	return 0;
}

/* p's range and default: a range that holds a value, and a default that
 * parses into it, on a key that may have one (a required key's value is
 * the config's, a repeatable key's count too). */
static int check_default(const nt_param *p, nt_err *err)
{
	char msg[400];
	nt_value val;
	if ((p->flags & NT_P_RANGE) && !(p->min <= p->max))
		return nt_err_set(err, "parameter '%s': empty range", p->key);
	if (p->default_value && (p->flags & NT_P_REQUIRED))
		return nt_err_set(err, "parameter '%s': required, and a default "
				  "('%s'): a required key has none (the config "
				  "must give it); drop NT_P_REQUIRED or the "
				  "default", p->key, p->default_value);
	if (p->default_value && (p->flags & NT_P_REPEATABLE))
		return nt_err_set(err, "parameter '%s': a repeatable key has no "
				  "default (its count is what the config "
				  "gives)", p->key);
	if (p->default_value &&
	    parse_value(p, p->default_value, &val, msg, sizeof msg))
		return nt_err_set(err, "parameter '%s': default '%s': %s",
				  p->key, p->default_value, msg);
	return 0;
}

static int check_param(const nt_param *p, nt_err *err)
{
	return check_key(p, err) || check_type(p, err) ||
	       check_default(p, err);
}

int nt_params_check(const nt_param *params, nt_err *err)
{
	for (size_t i = 0; params && params[i].key; i++) {
		if (check_param(&params[i], err))
			return NT_EINVAL;
		for (size_t j = 0; j < i; j++)
			if (strcmp(params[i].key, params[j].key) == 0)
				return nt_err_set(err, "parameter '%s' declared "
						  "twice", params[i].key);
	}
	return 0;
}
