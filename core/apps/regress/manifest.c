/* manifest.c - reading a regress manifest (see manifest.h and
 * docs/regression.md).
 *
 * The manifest is read once as a document.  Its settings sections
 * ([regress], [axis.AXIS], [tolerance], [tolerance.NAME]) are validated
 * against the tables of sections.c with nutate_doc_check(), as every
 * config section is, after their continued lines are joined; a value
 * section [AXIS.VALUE] has its reserved keys (config, overlay, set)
 * validated the same way, and its other keys become the content of one
 * config section, checked when a combination's model is built. */
#include <fnmatch.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "manifest.h"

const rg_quantity rg_quantities[Q_N] = {
	[Q_TIME] = { "time", "s", "s", 1, 1e-7, 0 },
	[Q_POSITION] = { "position", "m", "ft", RG_FT, 1e-4 * RG_FT, 0 },
	[Q_VELOCITY] = { "velocity", "m/s", "ft/s", RG_FT, 1e-5 * RG_FT, 0 },
	[Q_ATTITUDE] = { "attitude", "rad", "deg", RG_RAD_PER_DEG,
			 1e-5 * RG_RAD_PER_DEG, 0 },
	[Q_BODY_RATES] = { "body_rates", "rad/s", "rad/s", 1, 1e-8, 0 },
	[Q_EVENT_TIME] = { "event_time", "s", "s", 1, 1e-7, 0 },
	[Q_EVENT_ALTITUDE] = { "event_altitude", "m", "ft", RG_FT,
			       1e-4 * RG_FT, 0 },
	[Q_RHS] = { "rhs_evaluations", "", "", 1, 0, 0 },
	[Q_STEPS] = { "steps", "", "", 1, 0, 0 },
	[Q_REJECTED] = { "rejected_steps", "", "", 1, 0, 0 },
	[Q_REREFERENCES] = { "rereferences", "", "", 1, 0, 0 },
	[Q_SWITCHES] = { "switches", "", "", 1, 0, 0 },
};

static const char *const kind_names[] = { "", "formulation", "atmosphere",
					  "aero", "policy", "mass" };

/* ---- small helpers ---- */

int rg_glob_match(const char *glob, const char *s)
{
	return fnmatch(glob, s, 0) == 0;
}

static int is_glob(const char *s)
{
	return strpbrk(s, "*?[") != NULL;
}

static char *stem_of(const char *path)
{
	const char *b = strrchr(path, '/');
	char *s = xstrdup(b ? b + 1 : path);
	char *dot = strrchr(s, '.');
	if (dot && dot != s)
		*dot = '\0';
	return s;
}

/* {manifest_dir} in a value or a set: the manifest's directory, made
 * absolute (a plugin reads a relative file beside the combination's case
 * config, elsewhere than the manifest). */
static char *expand(const rg_manifest *m, const char *s)
{
	static const char tag[] = "{manifest_dir}";
	char *out = xstrdup(""), *p, *dir = NULL;
	while ((p = strstr(s, tag))) {
		if (!dir && !(dir = realpath(m->dir, NULL)))
			dir = xstrdup(m->dir); /* a message will name it */
		char *next = xprintf("%s%.*s%s", out, (int)(p - s), s, dir);
		free(out);
		out = next;
		s = p + strlen(tag);
	}
	char *next = xprintf("%s%s", out, s);
	free(out);
	free(dir);
	return next;
}

int rg_section_line(const nutate_doc *doc, const char *section)
{
	for (size_t i = 0; i < nutate_doc_section_count(doc); i++)
		if (strcmp(nutate_doc_section_name(doc, i), section) == 0)
			return nutate_doc_section_line(doc, i);
	return 0;
}

int rg_key_line(const nutate_doc *doc, const char *section,
		const char *key, size_t k)
{
	nutate_doc_entry e;
	return doc_entry_nth(doc, section, key, k, &e) ? e.line : 0;
}

/* "FILE:LINE" of the manifest for messages, or "FILE" when line is 0. */
static const char *at_line(const rg_manifest *m, int line, char *buf,
			   size_t len)
{
	if (line > 0)
		snprintf(buf, len, "%s:%d", m->path, line);
	else
		snprintf(buf, len, "%s", m->path);
	return buf;
}

static const char *setting(const rg_manifest *m, const char *section,
			   const char *key)
{
	return nutate_doc_get(m->settings, section, key, 0);
}

int rg_axis_index(const rg_manifest *m, const char *name)
{
	for (size_t i = 0; i < m->n_axes; i++)
		if (strcmp(m->axes[i].name, name) == 0)
			return (int)i;
	return -1;
}

/* The axis whose values a section [AXIS.VALUE] belongs to, or -1. */
static int value_section_axis(const rg_manifest *m, const char *section)
{
	for (size_t i = 0; i < m->n_axes; i++) {
		size_t l = strlen(m->axes[i].name);
		if (strncmp(section, m->axes[i].name, l) == 0 &&
		    section[l] == '.' && section[l + 1])
			return (int)i;
	}
	return -1;
}

static int plugin_kind_of_section(const char *section)
{
	if (strcmp(section, "atmosphere") == 0)
		return NT_KIND_ATMOSPHERE;
	if (strcmp(section, "aero") == 0)
		return NT_KIND_AERO;
	if (strcmp(section, "policy") == 0)
		return NT_KIND_POLICY;
	if (strcmp(section, "mass") == 0)
		return NT_KIND_MASS;
	if (starts(section, "formulation."))
		return NT_KIND_FORMULATION;
	return 0;
}

/* The plugins of the context, by kind, for globs on their names. */
static void list_plugins(rg_manifest *m)
{
	nutate_plugin_info p;
	for (size_t i = 0; nutate_plugin_get(m->ctx, i, &p) == 0; i++)
		if (p.kind >= 1 && p.kind <= NT_KIND_MASS &&
		    sl_find(&m->plugins[p.kind], p.name) < 0)
			sl_add(&m->plugins[p.kind], p.name);
}

static int valid_name(const char *s)
{
	size_t n = strlen(s);
	if (n == 0 || n > RG_MAX_NAME)
		return 0;
	for (; *s; s++)
		if (!(('a' <= *s && *s <= 'z') || ('A' <= *s && *s <= 'Z') ||
		      ('0' <= *s && *s <= '9') || *s == '-' || *s == '_' ||
		      *s == '.'))
			return 0;
	return 1;
}

static int valid_set(const char *s)
{
	const char *eq = strchr(s, '='), *dot = strchr(s, '.');
	return eq && dot && dot < eq;
}

/* ---- files ---- */

int rg_file_index(rg_manifest *m, const char *path, const char *section,
		  const char *key)
{
	for (size_t i = 0; i < m->n_files; i++)
		if (strcmp(m->files[i].path, path) == 0)
			return (int)i;
	m->files = xrealloc(m->files, (m->n_files + 1) * sizeof *m->files);
	rg_file *f = &m->files[m->n_files];
	*f = (rg_file){ .path = xstrdup(path), .section = xstrdup(section),
			.key = xstrdup(key) };
	return (int)m->n_files++;
}

const nutate_doc *rg_file_doc(rg_manifest *m, int index, nutate_error *err)
{
	rg_file *f = &m->files[index];
	if (!f->read) {
		nutate_error e = { 0 };
		f->read = 1;
		if (nutate_doc_read(&f->doc, f->path, &e))
			f->error = doc_file_error(m->doc, f->section, f->key,
						  e.msg);
	}
	if (f->error)
		nutate_error_set(err, "%s", f->error);
	return f->doc;
}

/* ---- values ---- */

/* The reserved keys of value section sec, checked against their table:
 * a copy of the manifest without the section's other keys. */
static int check_value_keys(const rg_manifest *m, const char *sec,
			    nutate_error *err)
{
	nutate_doc *d;
	if (nutate_doc_copy(&d, m->doc, err))
		return NT_EINVAL;
	strlist other = { 0 };
	nutate_doc_entry e;
	for (size_t i = 0; nutate_doc_entry_get(m->doc, i, &e) == 0; i++)
		if (strcmp(e.section, sec) == 0 && strcmp(e.key, "config") &&
		    strcmp(e.key, "overlay") && strcmp(e.key, "set") &&
		    sl_find(&other, e.key) < 0)
			sl_add(&other, e.key);
	for (size_t i = 0; i < other.n; i++)
		nutate_doc_remove(d, sec, other.v[i]);
	int rc = nutate_doc_check(d, sec, rg_value_params, RG_MANIFEST_OWNER,
				  err);
	sl_free(&other);
	nutate_doc_free(d);
	return rc;
}

/* key = value of the axis' section, as value v has it: written at line
 * of the manifest (0: made by nutate, an implicit plugin = NAME), which
 * messages about it name. */
static int value_key(const rg_manifest *m, const rg_axis *a, rg_value *v,
		     const char *key, const char *value, int line,
		     nutate_error *err)
{
	if (!v->section && nutate_doc_parse(&v->section, m->path, "", err))
		return NT_EINVAL;
	char *x = expand(m, value);
	int rc = nutate_doc_add_at(v->section, a->section, key, x,
				   line ? m->path : NULL, line, err);
	free(x);
	return rc;
}

int rg_sets_key(const strlist *l, const char *section, const char *key)
{
	size_t n = strlen(section);
	for (size_t i = 0; i < l->n; i++) {
		const char *s = l->v[i];
		if (strncmp(s, section, n) != 0 || s[n] != '.')
			continue;
		if (!key || (starts(s + n + 1, key) &&
			     s[n + 1 + strlen(key)] == '='))
			return 1;
	}
	return 0;
}

/* A value section of a plugin's axis replaces the base config's section
 * whole, so keys without plugin = NAME (and no overlay or config that
 * could give one) cannot build: refused at the section's line, with the
 * reserved key a misspelt one was meant to be. */
static int check_value_plugin(const rg_manifest *m, const rg_axis *a,
			      const rg_value *v, const char *sec,
			      nutate_error *err)
{
	if (!a->kind || !v->section || v->overlay >= 0 || v->config >= 0 ||
	    nutate_doc_count(v->section, a->section, "plugin") > 0 ||
	    rg_sets_key(&v->set, a->section, "plugin") ||
	    rg_sets_key(&m->set, a->section, "plugin"))
		return 0;
	static const char *const reserved[] = { "plugin", "overlay",
						"config", "set" };
	char hint[256] = "";
	nutate_doc_entry e;
	for (size_t i = 0; nutate_doc_entry_get(m->doc, i, &e) == 0; i++) {
		const char *near = strcmp(e.section, sec) ? NULL
				   : nutate_suggest(e.key, reserved, 4);
		if (near) {
			char mean[64];
			snprintf(hint, sizeof hint, "; line %d: '%s'%s", e.line,
				 e.key,
				 nutate_did_you_mean(mean, sizeof mean, ", ",
						     '\'', near));
			break;
		}
	}
	return nutate_error_set(err, "%s:%d: [%s] gives keys of [%s] but no "
				"plugin = NAME, nor an overlay or config "
				"that could: it replaces the base config's "
				"[%s] whole%s", m->path,
				rg_section_line(m->doc, sec), sec, a->section,
				a->section, hint);
}

/* Value v from its section [AXIS.NAME] of the manifest. */
static int value_from_section(rg_manifest *m, const rg_axis *a, rg_value *v,
			      const char *sec, nutate_error *err)
{
	int rc = 0;
	nutate_doc_entry e;
	for (size_t i = 0; rc == 0 && nutate_doc_entry_get(m->doc, i, &e) == 0;
	     i++) {
		if (strcmp(e.section, sec) != 0)
			continue;
		if (strcmp(e.key, "set") == 0) {
			if (!valid_set(e.value))
				return nutate_error_set(
					err, "%s:%d: [%s] set = '%s': expected "
					"section.key=value", m->path, e.line,
					sec, e.value);
			char *x = expand(m, e.value);
			sl_add_at(&v->set, x, m->path, e.line);
			free(x);
		} else if (strcmp(e.key, "config") == 0 ||
			   strcmp(e.key, "overlay") == 0) {
			char *path = path_beside(m->dir, e.value);
			*(e.key[0] == 'c' ? &v->config : &v->overlay) =
				rg_file_index(m, path, sec, e.key);
			free(path);
		} else {
			rc = value_key(m, a, v, e.key, e.value, e.line, err);
		}
	}
	return rc ? rc : check_value_plugin(m, a, v, sec, err);
}

/* A name of axis a's values that is neither a [AXIS.NAME] section nor a
 * plugin of its kind: refused with the nearest of those. */
static int no_such_value(const rg_manifest *m, const rg_axis *a,
			 const char *name, int line, nutate_error *err)
{
	strlist near_of = { 0 };
	size_t len = strlen(a->name);
	for (size_t i = 0; i < nutate_doc_section_count(m->doc); i++) {
		const char *s = nutate_doc_section_name(m->doc, i);
		if (strncmp(s, a->name, len) == 0 && s[len] == '.')
			sl_add(&near_of, s + len + 1);
	}
	for (size_t i = 0; a->kind && i < m->plugins[a->kind].n; i++)
		sl_add(&near_of, m->plugins[a->kind].v[i]);
	const char *near = nutate_suggest(
		name, (const char *const *)near_of.v, near_of.n);
	char hint[256];
	nutate_did_you_mean(hint, sizeof hint, "; ", '\'', near);
	int rc = a->kind
			 ? nutate_error_set(err, "%s:%d: axis '%s': no section "
					    "[%s.%s] and no %s plugin '%s'%s "
					    "(see 'nutate plugins')", m->path,
					    line, a->name, a->name, name,
					    kind_names[a->kind], name, hint)
			 : nutate_error_set(err, "%s:%d: axis '%s': no section "
					    "[%s.%s]%s", m->path, line,
					    a->name, a->name, name, hint);
	sl_free(&near_of);
	return rc;
}

/* The value [AXIS.NAME] of the manifest, or an implicit {plugin = NAME}. */
static int add_value(rg_manifest *m, rg_axis *a, const char *name, int line,
		     nutate_error *err)
{
	for (size_t i = 0; i < a->n; i++)
		if (strcmp(a->v[i].name, name) == 0)
			return nutate_error_set(err, "%s:%d: [axis.%s] values: "
						"'%s' is listed twice", m->path,
						line, a->name, name);
	if (!valid_name(name))
		return nutate_error_set(err, "%s:%d: axis '%s': value name "
					"'%s': expected 1 to %d letters, digits"
					", '-', '_' or '.'", m->path, line,
					a->name, name, RG_MAX_NAME);
	char *sec = xprintf("%s.%s", a->name, name);
	a->v = xrealloc(a->v, (a->n + 1) * sizeof *a->v);
	rg_value *v = &a->v[a->n++];
	*v = (rg_value){ .name = xstrdup(name), .config = -1, .overlay = -1 };
	int rc = 0;
	if (nutate_doc_has_section(m->doc, sec))
		rc = value_from_section(m, a, v, sec, err);
	else if (a->kind && sl_find(&m->plugins[a->kind], name) >= 0)
		rc = value_key(m, a, v, "plugin", name, 0, err);
	else
		rc = no_such_value(m, a, name, line, err);
	free(sec);
	return rc;
}

static void value_free(rg_value *v)
{
	free(v->name);
	sl_free(&v->set);
	nutate_doc_free(v->section);
}

/* ---- axes ---- */

/* The names of axis a's value sections [AXIS.NAME], in file order. */
static void value_sections(const rg_manifest *m, const rg_axis *a,
			   strlist *out)
{
	int self = rg_axis_index(m, a->name);
	for (size_t i = 0; i < nutate_doc_section_count(m->doc); i++) {
		const char *s = nutate_doc_section_name(m->doc, i);
		if (value_section_axis(m, s) == self)
			sl_add(out, s + strlen(a->name) + 1);
	}
}

/* Without `values`: every value section, in file order. */
static int values_by_default(rg_manifest *m, rg_axis *a, const strlist *secs,
			     nutate_error *err)
{
	int rc = 0;
	for (size_t i = 0; rc == 0 && i < secs->n; i++) {
		char *sec = xprintf("%s.%s", a->name, secs->v[i]);
		rc = add_value(m, a, secs->v[i], rg_section_line(m->doc, sec),
			       err);
		free(sec);
	}
	char at[1100];
	if (rc == 0 && a->n == 0)
		rc = nutate_error_set(err, "%s: [regress] axes: axis '%s' has "
				      "no values (no [%s.NAME] section and no "
				      "[axis.%s] values = ...)",
				      at_line(m, rg_key_line(m->settings, "regress",
							  "axes", 0),
					      at, sizeof at),
				      a->name, a->name, a->name);
	return rc;
}

/* A glob in `values`: the value sections and the plugins of the axis'
 * kind it matches, in name order. */
static int values_of_glob(rg_manifest *m, rg_axis *a, const char *glob,
			  const strlist *secs, int line, nutate_error *err)
{
	strlist hits = { 0 };
	for (size_t k = 0; k < secs->n; k++)
		if (rg_glob_match(glob, secs->v[k]))
			sl_add(&hits, secs->v[k]);
	const strlist *pl = &m->plugins[a->kind];
	for (size_t k = 0; a->kind && k < pl->n; k++)
		if (rg_glob_match(glob, pl->v[k]) && sl_find(&hits, pl->v[k]) < 0)
			sl_add(&hits, pl->v[k]);
	int rc = 0;
	if (hits.n == 0)
		rc = nutate_error_set(err, "%s:%d: [axis.%s] values: '%s' "
				      "matches no [%s.NAME] section%s", m->path,
				      line, a->name, glob, a->name,
				      a->kind ? " and no plugin" : "");
	sl_sort(&hits);
	for (size_t k = 0; rc == 0 && k < hits.n; k++) {
		int dup = 0;
		for (size_t j = 0; j < a->n; j++)
			dup |= strcmp(a->v[j].name, hits.v[k]) == 0;
		if (!dup)
			rc = add_value(m, a, hits.v[k], line, err);
	}
	sl_free(&hits);
	return rc;
}

/* A value section that `values` leaves out never flies: say so. */
static void note_unlisted(rg_manifest *m, const rg_axis *a,
			  const strlist *secs)
{
	for (size_t i = 0; i < secs->n; i++) {
		int listed = 0;
		for (size_t k = 0; k < a->n; k++)
			listed |= strcmp(a->v[k].name, secs->v[i]) == 0;
		if (listed)
			continue;
		char *sec = xprintf("%s.%s", a->name, secs->v[i]);
		char *n = xprintf("note: %s:%d: [%s] is not in [axis.%s] values"
				  ", so it is not flown", m->path,
				  rg_section_line(m->doc, sec), sec, a->name);
		sl_add(&m->notes, n);
		free(n), free(sec);
	}
}

static int load_axis(rg_manifest *m, rg_axis *a, nutate_error *err)
{
	char *decl = xprintf("axis.%s", a->name);
	const char *section = setting(m, decl, "section");
	a->section = xstrdup(section ? section : a->name);
	sl_split(&a->replaces, setting(m, decl, "replaces"));
	if (a->replaces.n == 0)
		sl_add(&a->replaces, a->section);
	a->kind = plugin_kind_of_section(a->section);
	const char *values = setting(m, decl, "values");
	strlist secs = { 0 };
	value_sections(m, a, &secs);
	int rc = 0;
	if (!values) {
		rc = values_by_default(m, a, &secs, err);
	} else {
		int line = rg_key_line(m->settings, decl, "values", 0);
		strlist items = { 0 };
		sl_split(&items, values);
		for (size_t i = 0; rc == 0 && i < items.n; i++)
			rc = is_glob(items.v[i])
				     ? values_of_glob(m, a, items.v[i], &secs,
						      line, err)
				     : add_value(m, a, items.v[i], line, err);
		sl_free(&items);
		if (rc == 0)
			note_unlisted(m, a, &secs);
	}
	sl_free(&secs);
	free(decl);
	return rc;
}

/* [regress] axes: the names, each a valid name listed once. */
static int read_axes(rg_manifest *m, nutate_error *err)
{
	strlist names = { 0 };
	sl_split(&names, setting(m, "regress", "axes"));
	int line = rg_key_line(m->settings, "regress", "axes", 0);
	if (names.n == 0)
		return nutate_error_set(err, "%s:%d: [regress] needs axes = "
					"AXIS... (e.g. 'axes = case formulation"
					" atmosphere aero policy')", m->path,
					line);
	m->axes = xrealloc(NULL, names.n * sizeof *m->axes);
	int rc = 0;
	for (size_t i = 0; rc == 0 && i < names.n; i++) {
		const char *n = names.v[i];
		if (!valid_name(n) || strchr(n, '.') ||
		    strcmp(n, "axis") == 0 || strcmp(n, "regress") == 0 ||
		    strcmp(n, "tolerance") == 0)
			rc = nutate_error_set(err, "%s:%d: [regress] axes: '%s'"
					      " cannot name an axis (letters, "
					      "digits, '-' and '_'; not axis, "
					      "regress or tolerance)", m->path,
					      line, n);
		else if (rg_axis_index(m, n) >= 0)
			rc = nutate_error_set(err, "%s:%d: [regress] axes: '%s'"
					      " is listed twice", m->path, line,
					      n);
		else
			m->axes[m->n_axes++] = (rg_axis){ .name = xstrdup(n) };
	}
	sl_free(&names);
	return rc;
}

/* ---- the sections ---- */

static int is_settings_section(const char *s)
{
	return strcmp(s, "regress") == 0 || starts(s, "axis.") ||
	       strcmp(s, "tolerance") == 0 || starts(s, "tolerance.");
}

/* The settings sections apart, their continued values joined (but set
 * and exclude, each of whose lines is one entry); the value sections are
 * left as read, so that their repeated keys (band) stay repeated. */
static int read_settings(rg_manifest *m, nutate_error *err)
{
	static const char *const lists[] = { "set", "exclude", NULL };
	if (nutate_doc_copy(&m->settings, m->doc, err))
		return NT_EINVAL;
	strlist other = { 0 };
	for (size_t i = 0; i < nutate_doc_section_count(m->doc); i++) {
		const char *s = nutate_doc_section_name(m->doc, i);
		if (!is_settings_section(s))
			sl_add(&other, s);
	}
	for (size_t i = 0; i < other.n; i++)
		nutate_doc_remove(m->settings, other.v[i], NULL);
	sl_free(&other);
	return nutate_doc_join_continuations(m->settings, lists, err);
}

/* [axis.NAME] of no axis: a typo here or in [regress] axes, whose
 * nearest name is given either way. */
static int not_an_axis(const rg_manifest *m, const char *s, int line,
		       nutate_error *err)
{
	const char **names = xrealloc(NULL, (m->n_axes + 1) * sizeof *names);
	for (size_t k = 0; k < m->n_axes; k++)
		names[k] = m->axes[k].name;
	const char *near = nutate_suggest(s + 5, names, m->n_axes);
	int rc = nutate_error_set(err, "%s:%d: [%s]: '%s' is not an axis (see "
				  "[regress] axes%s%s%s)", m->path, line, s,
				  s + 5, near ? ", which has '" : "",
				  near ? near : "", near ? "'" : "");
	free(names);
	return rc;
}

/* Section i of the manifest: known, and its keys those of its table. */
static int check_section(const rg_manifest *m, size_t i, nutate_error *err)
{
	const char *s = nutate_doc_section_name(m->doc, i);
	const nt_param *table = NULL;
	if (strcmp(s, "regress") == 0)
		table = rg_regress_params;
	else if (strcmp(s, "tolerance") == 0)
		table = rg_tolerance_params;
	else if (starts(s, "tolerance.") && s[10])
		table = rg_tolerance_match_params;
	else if (starts(s, "axis.") && rg_axis_index(m, s + 5) >= 0)
		table = rg_axis_params;
	else if (starts(s, "axis."))
		return not_an_axis(m, s, nutate_doc_section_line(m->doc, i),
				   err);
	else if (value_section_axis(m, s) >= 0)
		return check_value_keys(m, s, err);
	else
		return nutate_error_set(err, "%s:%d: unknown section [%s] "
					"(expected [regress], [axis.AXIS], "
					"[AXIS.VALUE] for an axis of [regress] "
					"axes, [tolerance] or [tolerance.NAME])",
					m->path,
					nutate_doc_section_line(m->doc, i), s);
	return nutate_doc_check(m->settings, s, table, RG_MANIFEST_OWNER, err);
}

static int check_sections(const rg_manifest *m, nutate_error *err)
{
	for (size_t i = 0; i < nutate_doc_section_count(m->doc); i++)
		if (check_section(m, i, err))
			return NT_EINVAL;
	return 0;
}

/* ---- [regress] ---- */

static int read_regress(rg_manifest *m, nutate_error *err)
{
	const char *t = setting(m, "regress", "title");
	m->title = xstrdup(t ? t : m->path);
	const char *b = setting(m, "regress", "baselines");
	if (b) {
		m->baselines = path_beside(m->dir, b);
	} else {
		char *stem = stem_of(m->path);
		char *rel = xprintf("baselines/%s", stem);
		m->baselines = path_beside(m->dir, rel);
		free(stem), free(rel);
	}
	const char *c = setting(m, "regress", "config");
	if (c) {
		char *path = path_beside(m->dir, c);
		m->config = rg_file_index(m, path, "regress", "config");
		free(path);
	}
	for (size_t i = 0; i < nutate_doc_count(m->settings, "regress", "set");
	     i++) {
		const char *s = nutate_doc_get(m->settings, "regress", "set", i);
		if (!valid_set(s))
			return nutate_error_set(err, "%s:%d: [regress] set = "
						"'%s': expected section.key="
						"value", m->path,
						rg_key_line(m->settings, "regress",
							 "set", i),
						s);
		char *x = expand(m, s);
		sl_add_at(&m->set, x, m->path,
			  rg_key_line(m->settings, "regress", "set", i));
		free(x);
	}
	return 0;
}

int rg_baselines_check(const rg_manifest *m, const char *dir,
		       nutate_error *err)
{
	struct stat st;
	if (stat(dir, &st) != 0 || S_ISDIR(st.st_mode))
		return 0; /* none yet (every combination is new), or one */
	if (dir != m->baselines) /* given instead of the manifest's */
		return nutate_error_set(err, "%s: the baselines' directory "
					"'%s' is not a directory", m->path,
					dir);
	int line = rg_key_line(m->settings, "regress", "baselines", 0);
	if (line == 0)
		return nutate_error_set(err, "%s: [regress] baselines: the "
					"default directory '%s' is not a "
					"directory", m->path, dir);
	return nutate_error_set(err, "%s:%d: [regress] baselines = %s: '%s' "
				"is not a directory", m->path, line,
				setting(m, "regress", "baselines"), dir);
}

/* At most one axis gives base configs; without [regress] config each of
 * its values must. */
static int check_base_configs(const rg_manifest *m, nutate_error *err)
{
	int config_axis = -1;
	for (size_t i = 0; i < m->n_axes; i++)
		for (size_t k = 0; k < m->axes[i].n; k++) {
			if (m->axes[i].v[k].config < 0)
				continue;
			if (config_axis >= 0 && config_axis != (int)i)
				return nutate_error_set(
					err, "%s: values of axes '%s' and '%s' "
					"both give config; only one axis may",
					m->path, m->axes[config_axis].name,
					m->axes[i].name);
			config_axis = (int)i;
		}
	if (m->config >= 0)
		return 0;
	char at[1100];
	if (config_axis < 0)
		return nutate_error_set(
			err, "%s: [regress]: no base config: give [regress] "
			"config = FILE, or config = FILE in the values of one "
			"axis (the cases)",
			at_line(m, rg_section_line(m->doc, "regress"), at,
				sizeof at));
	const rg_axis *a = &m->axes[config_axis];
	for (size_t k = 0; k < a->n; k++)
		if (a->v[k].config < 0) {
			char *sec = xprintf("%s.%s", a->name, a->v[k].name);
			at_line(m, rg_section_line(m->doc, sec), at, sizeof at);
			free(sec);
			return nutate_error_set(err, "%s: [%s.%s] needs config "
						"= FILE (there is no [regress] "
						"config)", at, a->name,
						a->v[k].name);
		}
	return 0;
}

static int read_exclusions(rg_manifest *m, nutate_error *err)
{
	size_t n = nutate_doc_count(m->settings, "regress", "exclude");
	m->ex = xrealloc(NULL, (n + 1) * sizeof *m->ex);
	for (size_t i = 0; i < n; i++)
		if (rg_parse_matcher(m, nutate_doc_get(m->settings, "regress",
						       "exclude", i),
				     rg_key_line(m->settings, "regress", "exclude",
					      i),
				     "[regress] exclude", &m->ex[m->n_ex++],
				     err))
			return NT_EINVAL;
	return 0;
}

/* ---- tolerances ---- */

static int quantity_index(const char *key)
{
	for (int q = 0; q < Q_N; q++)
		if (strcmp(rg_quantities[q].key, key) == 0)
			return q;
	return -1;
}

/* "1e-4 ft", "0 s rel 1e-9", "rel 1e-9", "0" */
int rg_parse_tolerance(const rg_manifest *m, const char *section,
		       const char *key, const char *value, int line, int q,
		       rg_tolset *t, nutate_error *err)
{
	char *s = xstrdup(value), *rel = NULL, *p = s;
	while ((p = strstr(p, "rel"))) {
		int left = p == s || p[-1] == ' ' || p[-1] == '\t';
		int right = p[3] == ' ' || p[3] == '\t';
		if (left && right) {
			*p = '\0';
			rel = p + 3;
			break;
		}
		p += 3;
	}
	nutate_error e = { 0 };
	double abs = 0, r = 0;
	int rc = 0;
	char *a = s + strspn(s, " \t");
	if (*a && nutate_quantity_parse(a, rg_quantities[q].si, &abs, 1, NULL,
					&e))
		rc = -1;
	if (rc == 0 && rel && nutate_quantity_parse(rel, "", &r, 1, NULL, &e))
		rc = -1;
	if (rc == 0 && (abs < 0 || r < 0))
		rc = nutate_error_set(&e, "a tolerance cannot be negative");
	if (rc == 0 && q >= Q_FIRST_COUNT && abs != floor(abs))
		rc = nutate_error_set(&e, "a count's tolerance is a whole "
				      "number");
	if (rc == 0 && !*a && !rel)
		rc = nutate_error_set(&e, "empty");
	free(s);
	const char *unit = rg_quantities[q].unit;
	if (rc)
		return nutate_error_set(err, "%s:%d: [%s] %s = '%s': %s "
					"(expected ABSOLUTE [UNIT] [rel "
					"RELATIVE], e.g. '%s%s%s rel 1e-12')",
					m->path, line, section, key, value,
					e.msg, q >= Q_FIRST_COUNT ? "2" : "1e-4",
					*unit ? " " : "", unit);
	t->given[q] = 1;
	t->abs[q] = abs;
	t->rel[q] = r;
	return 0;
}

/* One [tolerance] or [tolerance.NAME] section (its keys are checked). */
static int read_tolset(rg_manifest *m, const char *sec, rg_tolset *t,
		       nutate_error *err)
{
	*t = (rg_tolset){ .section = xstrdup(sec) };
	nutate_doc_entry e;
	int rc = 0;
	for (size_t i = 0;
	     rc == 0 && nutate_doc_entry_get(m->settings, i, &e) == 0; i++) {
		if (strcmp(e.section, sec) != 0)
			continue;
		if (strcmp(e.key, "match") == 0) {
			char *where = xprintf("[%s] match", sec);
			rc = rg_parse_matcher(m, e.value, e.line, where, &t->m,
					      err);
			free(where);
		} else {
			rc = rg_parse_tolerance(m, sec, e.key, e.value, e.line,
						quantity_index(e.key), t, err);
		}
	}
	return rc;
}

/* [tolerance] first, then [tolerance.NAME] in file order. */
static int read_tolerances(rg_manifest *m, nutate_error *err)
{
	strlist secs = { 0 };
	if (nutate_doc_has_section(m->settings, "tolerance"))
		sl_add(&secs, "tolerance");
	for (size_t i = 0; i < nutate_doc_section_count(m->settings); i++) {
		const char *s = nutate_doc_section_name(m->settings, i);
		if (starts(s, "tolerance.") && s[10])
			sl_add(&secs, s);
	}
	m->tol = xrealloc(NULL, (secs.n + 1) * sizeof *m->tol);
	int rc = 0;
	for (size_t s = 0; rc == 0 && s < secs.n; s++)
		rc = read_tolset(m, secs.v[s], &m->tol[m->n_tol++], err);
	sl_free(&secs);
	return rc;
}

/* ---- the manifest ---- */

int rg_manifest_load(rg_manifest *m, nutate_context *ctx, const char *path,
		     nutate_error *err)
{
	*m = (rg_manifest){ .path = xstrdup(path), .dir = path_dir(path),
			    .config = -1, .ctx = ctx };
	if (nutate_doc_read(&m->doc, path, err) || read_settings(m, err))
		return NT_EINVAL;
	if (!nutate_doc_has_section(m->doc, "regress"))
		return nutate_error_set(err, "%s: no [regress] section (see "
					"docs/regression.md)", path);
	if (nutate_doc_check(m->settings, "regress", rg_regress_params,
			     RG_MANIFEST_OWNER, err) ||
	    read_axes(m, err) || check_sections(m, err) || read_regress(m, err))
		return NT_EINVAL;
	list_plugins(m);
	for (size_t i = 0; i < m->n_axes; i++)
		if (load_axis(m, &m->axes[i], err))
			return NT_EINVAL;
	if (check_base_configs(m, err) || read_exclusions(m, err) ||
	    read_tolerances(m, err))
		return NT_EINVAL;
	return 0;
}

void rg_manifest_free(rg_manifest *m)
{
	free(m->path), free(m->dir), free(m->title), free(m->baselines);
	sl_free(&m->set);
	for (size_t i = 0; i < m->n_axes; i++) {
		rg_axis *a = &m->axes[i];
		free(a->name), free(a->section);
		sl_free(&a->replaces);
		for (size_t k = 0; k < a->n; k++)
			value_free(&a->v[k]);
		free(a->v);
	}
	free(m->axes);
	for (size_t i = 0; i < m->n_ex; i++)
		rg_matcher_free(&m->ex[i]);
	free(m->ex);
	for (size_t i = 0; i < m->n_tol; i++)
		rg_matcher_free(&m->tol[i].m), free(m->tol[i].section);
	free(m->tol);
	for (size_t i = 0; i < m->n_files; i++) {
		free(m->files[i].path), free(m->files[i].error);
		free(m->files[i].section), free(m->files[i].key);
		nutate_doc_free(m->files[i].doc);
	}
	free(m->files);
	for (size_t k = 0; k < sizeof m->plugins / sizeof *m->plugins; k++)
		sl_free(&m->plugins[k]);
	sl_free(&m->notes);
	nutate_doc_free(m->doc);
	nutate_doc_free(m->settings);
	*m = (rg_manifest){ 0 };
}
