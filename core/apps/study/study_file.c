/* study_file.c - the study file (docs/study.md), checked against the
 * tables of its sections (study_sections.c), read into a study.  A file
 * with [study] include is a collection: the studies it names are read
 * instead. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numbers.h"
#include "study_internal.h"

/* ---- reading values ---- */

static const char *get(const nutate_doc *d, const char *section,
		       const char *key)
{
	return nutate_doc_get(d, section, key, 0);
}

/* "file:line" of the i-th section.key. */
static const char *where_nth(const nutate_doc *d, const char *section,
			     const char *key, size_t i, char *buf, size_t len)
{
	nutate_doc_entry e;
	if (doc_entry_nth(d, section, key, i, &e))
		snprintf(buf, len, "%s:%d", e.file, e.line);
	else
		snprintf(buf, len, "%s", nutate_doc_name(d));
	return buf;
}

/* "file:line" of section's header (the file alone when it has none):
 * for a key the section lacks. */
static const char *where_section(const nutate_doc *d, const char *section,
				 char *buf, size_t len)
{
	snprintf(buf, len, "%s", nutate_doc_name(d));
	for (size_t i = 0; i < nutate_doc_section_count(d); i++)
		if (strcmp(nutate_doc_section_name(d, i), section) == 0 &&
		    nutate_doc_section_line(d, i) > 0)
			snprintf(buf, len, "%s:%d", nutate_doc_name(d),
				 nutate_doc_section_line(d, i));
	return buf;
}

static const nt_param *param_of(const nt_param *table, const char *key)
{
	while (strcmp(table->key, key) != 0)
		table++;
	return table;
}

/* A number of a validated section, in SI: its value, or its default
 * (NAN when it has neither). */
static double real_of(const nutate_doc *d, const char *section,
		      const nt_param *table, const char *key)
{
	const nt_param *p = param_of(table, key);
	const char *text = get(d, section, key);
	double v = NAN;
	if (!text)
		text = p->default_value;
	if (text)
		nutate_quantity_parse(text, p->unit, &v, 1, NULL, NULL);
	return v;
}

static unsigned uint_of(const nutate_doc *d, const char *section,
			const nt_param *table, const char *key)
{
	const char *text = get(d, section, key);
	return (unsigned)strtoul(text ? text : param_of(table, key)
						       ->default_value,
				 NULL, 10);
}

static char *dup_or(const char *s, const char *fallback)
{
	return s ? xstrdup(s) : fallback ? xstrdup(fallback) : NULL;
}

/* Every value of section.key, in order, each with its file and line:
 * the settings a run applies name them in their messages. */
static void get_all(const nutate_doc *d, const char *section,
		    const char *key, strlist *out)
{
	nutate_doc_entry e;
	for (size_t i = 0; doc_entry_nth(d, section, key, i, &e); i++)
		sl_add_at(out, e.value, e.line ? e.file : NULL, e.line);
}

/* FILE:LINE of the i-th set line (the file's name when it has no line). */
static void set_where(const nutate_doc *d, const strlist *set, size_t i,
		      char *at, size_t len)
{
	if (sl_file(set, i))
		snprintf(at, len, "%s:%d", sl_file(set, i), sl_line(set, i));
	else
		snprintf(at, len, "%s", nutate_doc_name(d));
}

/* Every "section.key=value" of a set list must at least look like one. */
static int check_sets(const nutate_doc *d, const char *section,
		      const strlist *set, nutate_error *err)
{
	for (size_t i = 0; i < set->n; i++) {
		const char *s = set->v[i], *eq = strchr(s, '=');
		const char *dot = strchr(s, '.');
		char at[300];
		set_where(d, set, i, at, sizeof at);
		if (!eq || !dot || dot > eq)
			return nutate_error_set(err, "%s: [%s] set = '%s': "
						"expected section.key=value",
						at, section, s);
	}
	return 0;
}

/* The integrators nutate has: the choices of the core's [simulation]
 * integrator, ended by NULL. */
static const char *const *integrator_names(void)
{
	for (const nutate_section_info *s = nutate_core_sections(); s->name;
	     s++)
		for (const nt_param *p = s->params;
		     strcmp(s->name, "simulation") == 0 && p->key; p++)
			if (strcmp(p->key, "integrator") == 0)
				return p->choices;
	return NULL;
}

/* A reference's set = simulation.integrator=NAME (set->v[k]) that names
 * no integrator, refused at its line with the nearest name: a reference
 * that is not used would not be built, and its misspelt integrator not
 * found, by any other check. */
static int check_integrator(const nutate_doc *d, const char *section,
			    const strlist *set, size_t k, nutate_error *err)
{
	const char *name = set->v[k] + strlen("simulation.integrator=");
	const char *const *known = integrator_names();
	size_t n = 0;
	while (known && known[n])
		n++;
	if (!known || in_list(known, name))
		return 0;
	char at[300], list[400] = "", hint[256];
	const char *near = nutate_suggest(name, known, n);
	for (size_t i = 0; i < n; i++)
		snprintf(list + strlen(list), sizeof list - strlen(list),
			 "%s%s", i ? ", " : "", known[i]);
	set_where(d, set, k, at, sizeof at);
	return nutate_error_set(err, "%s: [%s] set = '%s': '%s' is not an "
				"integrator%s (one of %s)", at, section,
				set->v[k], name,
				nutate_did_you_mean(hint, sizeof hint, "; ",
						    '\'', near),
				list);
}

char *study_number_text(double v)
{
	if (v > 0 && v < 1) {
		double inv = 1 / v, l = log10(inv);
		if (fabs(inv - round(inv)) < 1e-9 * inv && inv < 1e9 &&
		    fabs(l - round(l)) > 1e-9)
			return xprintf("1/%.0f", round(inv));
	}
	return xprintf("%g", v);
}

static void free_values(value *v, size_t n)
{
	for (size_t j = 0; j < n; j++)
		free(v[j].text), free(v[j].setting);
	free(v);
}

/* The trailing unit of "1/16 1/8 1 s" (tok loses it), or "". */
static int values_unit(strlist *tok, const char *text, const char *where,
		       const char **unit, nutate_error *err)
{
	double f;
	*unit = "";
	if (!tok->n || !nt_app_is_unit_word(tok->v[tok->n - 1]))
		return 0;
	*unit = tok->v[tok->n - 1];
	tok->n--;
	nutate_error uerr = { 0 };
	if (nutate_unit_factor(*unit, &f, &uerr))
		return nutate_error_set(err, "%s: '%s': %s", where, text,
					uerr.msg);
	return 0;
}

/* "1/16 1/8 1 s" into values: numbers, then an optional unit. */
static int parse_values(const char *text, const char *where, value **out,
			size_t *n_out, char **unit_out, nutate_error *err)
{
	strlist tok = { 0 };
	sl_split(&tok, text);
	size_t all = tok.n;
	const char *unit;
	int rc = values_unit(&tok, text, where, &unit, err);
	size_t n = tok.n;
	tok.n = all;
	if (rc == 0 && n == 0)
		rc = nutate_error_set(err, "%s: '%s': expected numbers and an "
				      "optional unit", where, text);
	value *v = rc ? NULL : xrealloc(NULL, n * sizeof *v);
	for (size_t i = 0; rc == 0 && i < n; i++) {
		nutate_error nerr = { 0 };
		if (nt_app_number(tok.v[i], &v[i].number, &nerr)) {
			rc = nutate_error_set(err, "%s: '%s': %s", where, text,
					      nerr.msg);
			free_values(v, i);
			break;
		}
		v[i].text = xstrdup(tok.v[i]);
		v[i].setting = *unit ? xprintf("%s %s", tok.v[i], unit)
				     : xstrdup(tok.v[i]);
	}
	if (rc == 0) {
		if (unit_out)
			*unit_out = xstrdup(unit);
		*out = v;
		*n_out = n;
	}
	sl_free(&tok);
	return rc;
}

/* ---- paths ---- */

static char *stem_of(const char *path)
{
	const char *b = strrchr(path, '/');
	b = b ? b + 1 : path;
	char *s = xstrdup(b);
	char *dot = strrchr(s, '.');
	if (dot && dot != s)
		*dot = '\0';
	return s;
}

char *study_resolve(const study *st, const char *tmpl, const char *case_name)
{
	char buf[2048];
	size_t k = 0;
	for (const char *p = tmpl; *p && k + 1 < sizeof buf;) {
		if (strncmp(p, "{case}", 6) == 0) {
			k += (size_t)snprintf(buf + k, sizeof buf - k, "%s",
					      case_name);
			p += 6;
		} else {
			buf[k++] = *p++;
		}
	}
	buf[k < sizeof buf ? k : sizeof buf - 1] = '\0';
	return path_beside(st->dir, buf);
}

/* ---- the study ---- */

static void free_cases_methods(study *st)
{
	for (size_t i = 0; i < st->n_cases; i++) {
		scase *c = &st->cases[i];
		free(c->name), free(c->label), free(c->config), free(c->thesis);
	}
	free(st->cases);
	for (size_t i = 0; i < st->n_methods; i++) {
		method *m = &st->methods[i];
		free(m->name), free(m->label), free(m->config);
		free(m->overlay), free(m->sweep);
		sl_free(&m->set), sl_free(&m->sweep_sets);
		free_values(m->values, m->n_values);
	}
	free(st->methods);
}

void study_free(study *st)
{
	if (!st)
		return;
	free(st->path), free(st->dir), free(st->name), free(st->title);
	free(st->doc), free(st->sweep_label), free(st->stop_text);
	free(st->cross_check), free(st->from);
	sl_free(&st->set), sl_free(&st->ref_order), sl_free(&st->includes);
	sl_free(&st->stop_set);
	free_cases_methods(st);
	for (size_t i = 0; i < st->n_refs; i++) {
		refspec *r = &st->refs[i];
		free(r->name), free(r->label);
		free(r->config), free(r->overlay);
		free(r->refine), free(r->unit);
		free(r->refine_file);
		sl_free(&r->set);
	}
	free(st->refs);
	for (size_t i = 0; i < st->n_hists; i++) {
		history *h = &st->hists[i];
		free(h->name), free(h->label);
		free(h->config), free(h->overlay);
		sl_free(&h->set);
		free(h->spec), free(h->block);
	}
	free(st->hists), free(st->ratios);
	free(st->main_task), free(st->check_task), free(st->runs);
	nutate_doc_free(st->file);
	free(st);
}

/* Sections with a prefix, in file order (or in the order of `order`). */
static void sections_with(const nutate_doc *d, const char *prefix,
			  const char *order, strlist *out, strlist *names)
{
	strlist want = { 0 };
	sl_split(&want, order);
	size_t lp = strlen(prefix);
	for (size_t i = 0; i < nutate_doc_section_count(d); i++) {
		const char *s = nutate_doc_section_name(d, i);
		if (starts(s, prefix) && s[lp] && !strchr(s + lp, '.'))
			sl_add(names, s + lp);
	}
	const strlist *from = want.n ? &want : names;
	for (size_t i = 0; i < from->n; i++)
		sl_add(out, from->v[i]);
	sl_free(&want);
}

/* A name that [study] key (cases, methods) gives twice: an error naming
 * its line, else 0. */
static int listed_twice(const study *st, const char *key, const strlist *l,
			nutate_error *err)
{
	for (size_t i = 0; i < l->n; i++)
		for (size_t j = 0; j < i; j++)
			if (strcmp(l->v[i], l->v[j]) == 0) {
				char at[256];
				return nutate_error_set(
					err, "%s: [study] %s names '%s' twice",
					where_nth(st->file, "study", key, 0, at,
						  sizeof at),
					key, l->v[i]);
			}
	return 0;
}

/* [study] key names `name`, but there is no [kind.name]: an error at
 * key's line, with the nearest of names[0..n) (the sections there are). */
static int no_section(const study *st, const char *key, const char *name,
		      const char *kind, const char *const *names, size_t n,
		      nutate_error *err)
{
	char at[256], hint[256];
	const char *near = nutate_suggest(name, names, n);
	return nutate_error_set(err, "%s: [study] %s names '%s' but there is "
				"no [%s.%s]%s",
				where_nth(st->file, "study", key, 0, at,
					  sizeof at),
				key, name, kind, name,
				nutate_did_you_mean(hint, sizeof hint, "; ",
						    '\'', near));
}

static int load_cases(study *st, nutate_error *err)
{
	const nutate_doc *d = st->file;
	strlist order = { 0 }, names = { 0 };
	sections_with(d, "case.", get(d, "study", "cases"), &order, &names);
	int rc = listed_twice(st, "cases", &order, err);
	st->cases = xrealloc(NULL, (order.n + 1) * sizeof *st->cases);
	for (size_t i = 0; rc == 0 && i < order.n; i++) {
		char sec[200];
		snprintf(sec, sizeof sec, "case.%s", order.v[i]);
		if (sl_find(&names, order.v[i]) < 0) {
			rc = no_section(st, "cases", order.v[i], "case",
					(const char *const *)names.v, names.n,
					err);
			break;
		}
		scase *c = &st->cases[st->n_cases++];
		c->name = xstrdup(order.v[i]);
		c->config = xstrdup(get(d, sec, "config"));
		c->label = dup_or(get(d, sec, "label"), order.v[i]);
		c->thesis = dup_or(get(d, sec, "thesis"), NULL);
	}
	if (rc == 0 && st->n_cases == 0)
		rc = nutate_error_set(err, "%s: no [case.NAME] section",
				      st->path);
	sl_free(&order), sl_free(&names);
	return rc;
}

/* [method.NAME]'s sweep and values. */
static int load_sweep(study *st, method *m, const char *sec,
		      nutate_error *err)
{
	const nutate_doc *d = st->file;
	const char *vals = get(d, sec, "values");
	char at0[256];
	if (!m->sweep != !vals)
		return nutate_error_set(err, "%s: [%s] sweep = KEY and values "
					"= LIST go together",
					where_section(d, sec, at0, sizeof at0),
					sec);
	if (m->sweep && !strchr(m->sweep, '.'))
		return nutate_error_set(err, "%s: [%s] sweep = '%s': expected "
					"section.key",
					where_nth(d, sec, "sweep", 0, at0,
						  sizeof at0),
					sec, m->sweep);
	if (vals) {
		char where[300], at[256];
		snprintf(where, sizeof where, "%s: [%s] values",
			 where_nth(d, sec, "values", 0, at, sizeof at), sec);
		if (parse_values(vals, where, &m->values, &m->n_values, NULL,
				 err))
			return -1;
		/* each value's setting, at the line of the values */
		nutate_doc_entry e;
		doc_entry_nth(d, sec, "values", 0, &e);
		for (size_t i = 0; i < m->n_values; i++) {
			char *a = xprintf("%s=%s", m->sweep,
					  m->values[i].setting);
			sl_add_at(&m->sweep_sets, a, e.file, e.line);
			free(a);
		}
		return 0;
	}
	m->values = xrealloc(NULL, sizeof *m->values);
	m->values[0] = (value){ xstrdup(""), xstrdup(""), 0 };
	m->n_values = 1;
	return 0;
}

static int load_methods(study *st, nutate_error *err)
{
	const nutate_doc *d = st->file;
	strlist order = { 0 }, names = { 0 };
	sections_with(d, "method.", get(d, "study", "methods"), &order,
		      &names);
	int rc = listed_twice(st, "methods", &order, err);
	st->methods = xrealloc(NULL, (order.n + 1) * sizeof *st->methods);
	for (size_t i = 0; rc == 0 && i < order.n; i++) {
		char sec[200];
		snprintf(sec, sizeof sec, "method.%s", order.v[i]);
		if (sl_find(&names, order.v[i]) < 0) {
			rc = no_section(st, "methods", order.v[i], "method",
					(const char *const *)names.v, names.n,
					err);
			break;
		}
		method *m = &st->methods[st->n_methods++];
		*m = (method){ 0 };
		m->name = xstrdup(order.v[i]);
		m->label = dup_or(get(d, sec, "label"), order.v[i]);
		m->config = dup_or(get(d, sec, "config"), NULL);
		m->overlay = dup_or(get(d, sec, "overlay"), NULL);
		m->sweep = dup_or(get(d, sec, "sweep"), NULL);
		get_all(d, sec, "set", &m->set);
		rc = check_sets(d, sec, &m->set, err);
		if (rc == 0)
			rc = load_sweep(st, m, sec, err);
	}
	if (rc == 0 && st->n_methods == 0 && st->n_hists == 0)
		rc = nutate_error_set(err, "%s: no [method.NAME] or "
				      "[history.NAME] section", st->path);
	sl_free(&order), sl_free(&names);
	return rc;
}

static int load_histories(study *st, nutate_error *err)
{
	const nutate_doc *d = st->file;
	strlist order = { 0 }, names = { 0 };
	sections_with(d, "history.", NULL, &order, &names);
	int rc = 0;
	st->hists = xrealloc(NULL, (order.n + 1) * sizeof *st->hists);
	for (size_t i = 0; rc == 0 && i < order.n; i++) {
		char sec[200];
		snprintf(sec, sizeof sec, "history.%s", order.v[i]);
		history *h = &st->hists[st->n_hists++];
		*h = (history){ 0 };
		h->name = xstrdup(order.v[i]);
		h->label = dup_or(get(d, sec, "label"), order.v[i]);
		h->config = dup_or(get(d, sec, "config"), NULL);
		h->overlay = dup_or(get(d, sec, "overlay"), NULL);
		get_all(d, sec, "set", &h->set);
		rc = check_sets(d, sec, &h->set, err);
	}
	sl_free(&order), sl_free(&names);
	return rc;
}

static int method_index(const study *st, const char *name)
{
	for (size_t i = 0; i < st->n_methods; i++)
		if (strcmp(st->methods[i].name, name) == 0)
			return (int)i;
	return -1;
}

/* [study] ratio = METHOD BASELINE (repeatable). */
static int load_ratios(study *st, nutate_error *err)
{
	const nutate_doc *d = st->file;
	size_t n = nutate_doc_count(d, "study", "ratio");
	st->ratios = xrealloc(NULL, (n + 1) * sizeof *st->ratios);
	for (size_t i = 0; i < n; i++) {
		const char *text = nutate_doc_get(d, "study", "ratio", i);
		strlist w = { 0 };
		sl_split(&w, text);
		int m = w.n == 2 ? method_index(st, w.v[0]) : -1;
		int b = w.n == 2 ? method_index(st, w.v[1]) : -1;
		sl_free(&w);
		char at[256];
		if (m < 0 || b < 0 || !st->methods[b].sweep)
			return nutate_error_set(
				err, "%s: [study] ratio = '%s': expected "
				"METHOD BASELINE, two of the study's methods, "
				"the baseline one with a sweep",
				where_nth(d, "study", "ratio", i, at,
					  sizeof at), text);
		st->ratios[st->n_ratios++] = (ratio_spec){ (size_t)m,
							   (size_t)b };
	}
	return 0;
}

/* [study] thesis_reference = METHOD [VALUE]. */
/* The method of [thesis.CASE.METHOD] named by section, or NULL when no
 * case and method of the study make that name. */
static const method *thesis_method(const study *st, const char *section)
{
	for (size_t c = 0; c < st->n_cases; c++) {
		char *pre = xprintf("thesis.%s.", st->cases[c].name);
		int match = starts(section, pre);
		size_t n = strlen(pre);
		free(pre);
		for (size_t m = 0; match && m < st->n_methods; m++)
			if (strcmp(section + n, st->methods[m].name) == 0)
				return &st->methods[m];
	}
	return NULL;
}

/* Every [thesis.CASE.METHOD] of a case and a method of the study, each
 * of its values a finite number or "unstable" (the thesis' word for a run
 * that diverged), one per value of the method: they go into the tables'
 * number columns. */
static int load_thesis_values(study *st, nutate_error *err)
{
	const nutate_doc *d = st->file;
	char at[256];
	for (size_t i = 0; i < nutate_doc_section_count(d); i++) {
		const char *sec = nutate_doc_section_name(d, i);
		if (!starts(sec, "thesis."))
			continue;
		const method *m = thesis_method(st, sec);
		if (!m)
			return nutate_error_set(err, "%s: [%s]: no case and "
						"method of the study make that "
						"name ([thesis.CASE.METHOD])",
						where_section(d, sec, at,
							      sizeof at), sec);
		nutate_doc_entry e;
		for (size_t k = 0; nutate_doc_entry_get(d, k, &e) == 0; k++) {
			if (strcmp(e.section, sec))
				continue;
			strlist l = { 0 };
			sl_split(&l, e.value);
			int rc = l.n == m->n_values ? 0 : -1;
			for (size_t j = 0; rc == 0 && j < l.n; j++) {
				double x;
				rc = strcmp(l.v[j], "unstable") &&
				     nt_app_number(l.v[j], &x, NULL);
			}
			sl_free(&l);
			if (rc)
				return nutate_error_set(
					err, "%s:%d: [%s] %s = '%s': expected "
					"%zu finite number%s or 'unstable', one "
					"per value of [method.%s]", e.file,
					e.line, sec, e.key, e.value,
					m->n_values,
					m->n_values == 1 ? "" : "s", m->name);
		}
	}
	return 0;
}

static int load_thesis_reference(study *st, nutate_error *err)
{
	const nutate_doc *d = st->file;
	st->tref_m = st->tref_v = -1;
	const char *tr = get(d, "study", "thesis_reference");
	if (!tr)
		return 0;
	strlist w = { 0 };
	sl_split(&w, tr);
	int m = w.n >= 1 && w.n <= 2 ? method_index(st, w.v[0]) : -1;
	int v = -1;
	if (m >= 0) {
		const method *me = &st->methods[m];
		const char *text = w.n == 2 ? w.v[1] : "";
		for (size_t k = 0; k < me->n_values; k++)
			if (strcmp(me->values[k].text, text) == 0)
				v = (int)k;
	}
	sl_free(&w);
	char at[256];
	if (v < 0)
		return nutate_error_set(
			err, "%s: [study] thesis_reference = '%s': expected "
			"METHOD, or METHOD VALUE for a swept method (one of "
			"its values as written)",
			where_nth(d, "study", "thesis_reference", 0, at,
				  sizeof at), tr);
	st->tref_m = m;
	st->tref_v = v;
	return 0;
}

/* The refinement of [reference.NAME]: refine, start and the rest. */
static int load_refinement(study *st, refspec *r, const char *sec,
			   nutate_error *err)
{
	const nutate_doc *d = st->file;
	const char *refine = get(d, sec, "refine");
	char at[256];
	if (!strchr(refine, '.'))
		return nutate_error_set(err, "%s: [%s] refine = '%s': expected "
					"section.key (e.g. policy.step)",
					where_nth(d, sec, "refine", 0, at,
						  sizeof at), sec, refine);
	r->refine = xstrdup(refine);
	nutate_doc_entry e;
	if (doc_entry_nth(d, sec, "refine", 0, &e) && e.line) {
		r->refine_file = xstrdup(e.file);
		r->refine_line = e.line;
	}
	value *v = NULL;
	size_t nv = 0;
	char where[300];
	snprintf(where, sizeof where, "%s: [%s] start",
		 where_nth(d, sec, "start", 0, at, sizeof at), sec);
	int rc = parse_values(get(d, sec, "start"), where, &v, &nv, &r->unit,
			      err);
	if (rc == 0 && nv != 1)
		rc = nutate_error_set(err, "%s: expected one value", where);
	if (rc == 0)
		r->start = v[0].number;
	if (nv)
		free_values(v, nv);
	r->factor = real_of(d, sec, study_ref_params, "factor");
	r->pos_tol = real_of(d, sec, study_ref_params, "position_tolerance");
	r->vel_tol = real_of(d, sec, study_ref_params, "velocity_tolerance");
	r->att_tol = real_of(d, sec, study_ref_params, "attitude_tolerance");
	r->max_levels = uint_of(d, sec, study_ref_params, "max_refinements");
	return rc;
}

static int load_refs(study *st, nutate_error *err)
{
	const nutate_doc *d = st->file;
	strlist order = { 0 }, names = { 0 };
	sections_with(d, "reference.", NULL, &order, &names);
	int rc = 0;
	st->refs = xrealloc(NULL, (order.n + 1) * sizeof *st->refs);
	for (size_t i = 0; rc == 0 && i < order.n; i++) {
		char sec[200];
		snprintf(sec, sizeof sec, "reference.%s", order.v[i]);
		refspec *r = &st->refs[st->n_refs++];
		*r = (refspec){ 0 };
		r->name = xstrdup(order.v[i]);
		r->label = dup_or(get(d, sec, "label"), order.v[i]);
		r->config = dup_or(get(d, sec, "config"), NULL);
		r->overlay = dup_or(get(d, sec, "overlay"), NULL);
		get_all(d, sec, "set", &r->set);
		rc = check_sets(d, sec, &r->set, err);
		for (size_t k = 0; rc == 0 && k < r->set.n; k++)
			if (starts(r->set.v[k], "simulation.integrator="))
				rc = check_integrator(d, sec, &r->set, k, err);
		if (rc == 0)
			rc = load_refinement(st, r, sec, err);
	}
	sl_free(&order), sl_free(&names);
	return rc;
}

static const refspec *find_ref(const study *st, const char *name)
{
	for (size_t i = 0; i < st->n_refs; i++)
		if (strcmp(st->refs[i].name, name) == 0)
			return &st->refs[i];
	return NULL;
}

/* The first reference of `list`; every name of the list is a
 * [reference.NAME], also those after it (whose integrators were checked
 * as they were read, check_integrator). */
static int choose_ref(study *st, const strlist *list, const char *key,
		      const refspec **out, nutate_error *err)
{
	for (size_t i = 0; i < list->n; i++) {
		if (find_ref(st, list->v[i]))
			continue;
		const char **names = xrealloc(NULL, (st->n_refs + 1) *
							    sizeof *names);
		for (size_t k = 0; k < st->n_refs; k++)
			names[k] = st->refs[k].name;
		int rc = no_section(st, key, list->v[i], "reference", names,
				    st->n_refs, err);
		free(names);
		return rc;
	}
	*out = find_ref(st, list->v[0]);
	return 0;
}

/* [study] reference and cross_check. */
static int choose_refs(study *st, nutate_error *err)
{
	char at[256]; /* file:line for messages */
	const nutate_doc *d = st->file;
	sl_split(&st->ref_order, get(d, "study", "reference"));
	if (st->ref_order.n == 0 && st->n_methods == 0)
		return 0; /* histories only: nothing to compare */
	if (st->ref_order.n == 0)
		return nutate_error_set(err, "%s: [study] needs reference = "
					"NAME (a [reference.NAME] section; "
					"several names: the first this build "
					"can compute)",
					where_section(st->file, "study", at,
						      sizeof at));
	if (choose_ref(st, &st->ref_order, "reference", &st->ref_used, err))
		return -1;
	const char *cc = get(d, "study", "cross_check");
	if (!cc)
		return 0;
	strlist l = { 0 };
	sl_split(&l, cc);
	st->cross_check = xstrdup(cc);
	int rc = choose_ref(st, &l, "cross_check", &st->check_used, err);
	sl_free(&l);
	if (st->check_used == st->ref_used)
		st->check_used = NULL;
	return rc;
}

/* What every study file has: its name, title and includes. */
/* A collection (a [study] with include =) reads its included studies
 * and nothing else of its own: anything but [study] name, title, doc and
 * include is refused, naming its line, where it was silently ignored. */
static int collection_only(const nutate_doc *d, nutate_error *err)
{
	static const char *const keys[] = { "name", "title", "doc", "include",
					    NULL };
	nutate_doc_entry e;
	for (size_t i = 0; nutate_doc_entry_get(d, i, &e) == 0; i++)
		if (strcmp(e.section, "study") || !in_list(keys, e.key))
			return nutate_error_set(
				err, "%s:%d: [%s] %s: a study file with "
				"[study] include = is a collection of the "
				"studies it names, read as they are; give "
				"this in those files", e.file, e.line,
				e.section, e.key);
	return 0;
}

static int study_head(study *st, const char *path, nutate_error *err)
{
	char at[256]; /* file:line for messages */
	if (nutate_doc_read(&st->file, path, err) ||
	    nutate_doc_join_continuations(st->file, study_list_keys, err) ||
	    study_check_file(st->file, err))
		return -1;
	const nutate_doc *d = st->file;
	st->path = xstrdup(path);
	st->dir = path_dir(path);
	st->name = dup_or(get(d, "study", "name"), NULL);
	if (!st->name)
		st->name = stem_of(path);
	for (const char *p = st->name; *p; p++)
		if (*p == '/' || *p == ' ')
			return nutate_error_set(err, "%s: [study] name = '%s': "
						"no blanks or slashes",
						where_nth(d, "study", "name", 0,
							  at, sizeof at),
						st->name);
	st->title = dup_or(get(d, "study", "title"), st->name);
	st->doc = dup_or(get(d, "study", "doc"), NULL);
	size_t n_inc = nutate_doc_count(d, "study", "include");
	for (size_t i = 0; i < n_inc; i++) {
		/* each study named with its include line, for messages */
		nutate_doc_entry e;
		doc_entry_nth(d, "study", "include", i, &e);
		strlist words = { 0 };
		sl_split(&words, e.value);
		for (size_t k = 0; k < words.n; k++)
			sl_add_at(&st->includes, words.v[k], e.file, e.line);
		sl_free(&words);
	}
	return n_inc ? collection_only(d, err) : 0;
}

static int study_load(const char *path, study **out, nutate_error *err)
{
	char at[256]; /* file:line for messages */
	study *st = xrealloc(NULL, sizeof *st);
	*st = (study){ 0 };
	*out = st;
	if (study_head(st, path, err))
		return -1;
	if (st->includes.n)
		return 0; /* a collection of studies: nothing else is read */
	const nutate_doc *d = st->file;
	st->sweep_label = xstrdup(get(d, "study", "sweep_label")
					  ? get(d, "study", "sweep_label")
					  : "value");
	const char *stop = get(d, "study", "stop_altitude");
	if (!stop)
		return nutate_error_set(err, "%s: [study] needs stop_altitude "
					"(e.g. 100000 ft)",
					where_section(d, "study", at,
						      sizeof at));
	st->stop_text = xstrdup(stop);
	nutate_doc_entry e;
	doc_entry_nth(d, "study", "stop_altitude", 0, &e);
	char *stop_set = xprintf("simulation.stop_altitude=%s", stop);
	sl_add_at(&st->stop_set, stop_set, e.file, e.line);
	free(stop_set);
	st->stop = real_of(d, "study", study_params, "stop_altitude");
	st->repeat = uint_of(d, "study", study_params, "repeat");
	get_all(d, "study", "set", &st->set);
	if (check_sets(d, "study", &st->set, err) || load_cases(st, err) ||
	    load_histories(st, err) || load_methods(st, err) ||
	    load_refs(st, err) || load_ratios(st, err) ||
	    load_thesis_values(st, err) || load_thesis_reference(st, err))
		return -1;
	return choose_refs(st, err);
}

/* path, and the studies it includes; `from` is the include line that
 * names path ("FILE:LINE: [study] include NAME"), NULL for the file of
 * the command line: a study that cannot be read is named with it. */
/* The files being read, outermost first, as realpath() gives them (or
 * NULL): an include of one of them is a cycle. */
typedef struct {
	char *v[8];
	int n;
} include_chain;

static int in_chain(const include_chain *c, const char *real)
{
	for (int i = 0; real && i < c->n; i++)
		if (c->v[i] && strcmp(c->v[i], real) == 0)
			return 1;
	return 0;
}

static int load_all(session *x, const char *path, include_chain *chain,
		    const char *from, nutate_error *err)
{
	study *st = NULL;
	int depth = chain->n;
	char *real = realpath(path, NULL);
	int cycle = in_chain(chain, real);
	if (cycle)
		nutate_error_set(err, "%s: includes itself (a cycle of [study] "
				 "include)", path);
	if (cycle || study_load(path, &st, err) ||
	    (st->includes.n && depth > 4 &&
	     nutate_error_set(err, "%s: includes nested too deep", path))) {
		study_free(st);
		free(real);
		if (from)
			nutate_error_wrap(err, "%s", from);
		return -1;
	}
	chain->v[chain->n++] = real;
	if (!st->includes.n) {
		st->from = from ? xstrdup(from) : NULL;
		x->st = xrealloc(x->st, (x->n_st + 1) * sizeof *x->st);
		x->st[x->n_st++] = st;
		free(chain->v[--chain->n]);
		return 0;
	}
	int rc = 0;
	for (size_t i = 0; rc == 0 && i < st->includes.n; i++) {
		const char *inc = st->includes.v[i];
		char *p = inc[0] == '/' ? xstrdup(inc)
					: xprintf("%s/%s", st->dir, inc);
		char *at = xprintf("%s:%d: [study] include %s",
				   sl_file(&st->includes, i),
				   sl_line(&st->includes, i), inc);
		rc = load_all(x, p, chain, at, err);
		free(at), free(p);
	}
	study_free(st);
	free(chain->v[--chain->n]);
	return rc;
}

int study_load_all(session *x, const char *path, nutate_error *err)
{
	include_chain chain = { { NULL }, 0 };
	if (load_all(x, path, &chain, NULL, err))
		return -1;
	/* Names must be unique: they name the output files.  The second
	 * is named by its include line, the first after it. */
	for (size_t i = 0; i < x->n_st; i++)
		for (size_t j = 0; j < i; j++)
			if (strcmp(x->st[i]->name, x->st[j]->name) == 0)
				return nutate_error_set(
					err, "%s: %s and %s are both named "
					"'%s' (the first by %s): each study "
					"needs a name of its own, which names "
					"its files",
					x->st[i]->from ? x->st[i]->from
						       : x->st[i]->path,
					x->st[j]->path, x->st[i]->path,
					x->st[i]->name,
					x->st[j]->from ? x->st[j]->from
						       : x->st[j]->path);
	return 0;
}

/* ---- the thesis' values ---- */

const char *study_thesis_value(const study *st, size_t ci, size_t mi, size_t vi,
			       const char *key, char *buf, size_t len)
{
	char sec[300];
	snprintf(sec, sizeof sec, "thesis.%s.%s", st->cases[ci].name,
		 st->methods[mi].name);
	const char *v = get(st->file, sec, key);
	if (!v)
		return NULL;
	strlist l = { 0 };
	sl_split(&l, v);
	const char *out = NULL;
	if (vi < l.n) {
		snprintf(buf, len, "%s", l.v[vi]);
		out = buf;
	}
	sl_free(&l);
	return out;
}

int study_has_thesis(const study *st, size_t ci, const char *key)
{
	for (size_t mi = 0; mi < st->n_methods; mi++) {
		char sec[300];
		snprintf(sec, sizeof sec, "thesis.%s.%s", st->cases[ci].name,
			 st->methods[mi].name);
		if (get(st->file, sec, key))
			return 1;
	}
	return 0;
}
