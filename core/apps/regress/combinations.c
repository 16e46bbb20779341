/* combinations.c - the cross product of a manifest's axes, its
 * exclusions, and the config each combination flies (see manifest.h).
 *
 * A combination's config is a document: a copy of its base config (read
 * once for every combination that starts from it), whose sections each
 * axis' value replaces whole, in place, then the overrides.  Nothing is
 * written out as text and parsed again. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "manifest.h"

#define MAX_COMBINATIONS 100000

/* ---- exclusions and other matchers ---- */

int rg_parse_matcher(const rg_manifest *m, const char *text, int line,
		     const char *where, rg_matcher *out, nutate_error *err)
{
	strlist tok = { 0 };
	sl_split(&tok, text);
	*out = (rg_matcher){ .text = xstrdup(text), .line = line };
	out->t = xrealloc(NULL, (tok.n + 1) * sizeof *out->t);
	int rc = 0;
	for (size_t i = 0; rc == 0 && i < tok.n; i++) {
		const char *s = tok.v[i], *eq = strchr(s, '=');
		rg_term t = { -1, NULL };
		if (eq) {
			char *an = xprintf("%.*s", (int)(eq - s), s);
			t.axis = rg_axis_index(m, an);
			if (t.axis < 0 || !eq[1])
				rc = nutate_error_set(
					err, "%s:%d: %s '%s': %s", m->path, line,
					where, s,
					t.axis < 0 ? "no such axis (see "
						     "[regress] axes)"
						   : "expected AXIS=GLOB");
			free(an);
			t.glob = xstrdup(eq + 1);
		} else {
			t.glob = xstrdup(s);
		}
		out->t[out->n++] = t;
	}
	if (rc == 0 && out->n == 0)
		rc = nutate_error_set(err, "%s:%d: %s is empty: expected "
				      "AXIS=GLOB terms or a glob on the "
				      "combination's name", m->path, line,
				      where);
	sl_free(&tok);
	return rc;
}

void rg_matcher_free(rg_matcher *x)
{
	for (size_t i = 0; i < x->n; i++)
		free(x->t[i].glob);
	free(x->t);
	free(x->text);
}

int rg_matches(const rg_manifest *m, const rg_matcher *x, const rg_combo *c)
{
	for (size_t i = 0; i < x->n; i++) {
		const rg_term *t = &x->t[i];
		const char *s = t->axis < 0
					? c->name
					: m->axes[t->axis].v[c->vi[t->axis]].name;
		if (!rg_glob_match(t->glob, s))
			return 0;
	}
	return 1;
}

/* ---- the cross product ---- */

static char *combo_name(const rg_manifest *m, const size_t *vi)
{
	size_t len = 1;
	for (size_t a = 0; a < m->n_axes; a++)
		len += strlen(m->axes[a].v[vi[a]].name) + 1;
	char *s = xrealloc(NULL, len), *p = s;
	for (size_t a = 0; a < m->n_axes; a++)
		p += sprintf(p, "%s%s", a ? "+" : "", m->axes[a].v[vi[a]].name);
	return s;
}

/* Whether an exclusion removes x (each one that does counts a hit). */
static int excluded_by(rg_manifest *m, const rg_combo *x)
{
	int ex = 0;
	for (size_t e = 0; e < m->n_ex; e++)
		if (rg_matches(m, &m->ex[e], x)) {
			m->ex[e].hits++;
			ex = 1;
		}
	return ex;
}

int rg_enumerate(rg_manifest *m, rg_combo **out, size_t *n_out,
		 strlist *excluded, nutate_error *err)
{
	size_t total = 1;
	for (size_t a = 0; a < m->n_axes; a++) {
		total *= m->axes[a].n;
		if (total > MAX_COMBINATIONS)
			return nutate_error_set(err, "%s: more than %d "
						"combinations", m->path,
						MAX_COMBINATIONS);
	}
	rg_combo *c = xrealloc(NULL, total * sizeof *c);
	size_t n = 0;
	size_t *vi = xrealloc(NULL, m->n_axes * sizeof *vi);
	for (size_t k = 0; k < total; k++) {
		size_t r = k;
		for (size_t a = m->n_axes; a-- > 0;) {
			vi[a] = r % m->axes[a].n;
			r /= m->axes[a].n;
		}
		rg_combo x = { vi, combo_name(m, vi) };
		if (excluded_by(m, &x)) {
			sl_add(excluded, x.name);
			free(x.name);
			continue;
		}
		for (size_t t = 0; t < m->n_tol; t++)
			if (m->tol[t].m.n && rg_matches(m, &m->tol[t].m, &x))
				m->tol[t].m.hits++;
		c[n].vi = xrealloc(NULL, m->n_axes * sizeof *vi);
		memcpy(c[n].vi, vi, m->n_axes * sizeof *vi);
		c[n++].name = x.name;
	}
	free(vi);
	*out = c;
	*n_out = n;
	return 0;
}

void rg_combos_free(rg_combo *c, size_t n)
{
	for (size_t i = 0; i < n; i++)
		free(c[i].vi), free(c[i].name);
	free(c);
}

/* ---- replacing sections in place ---- */

static long section_index(const nutate_doc *doc, const char *name)
{
	for (size_t i = 0; i < nutate_doc_section_count(doc); i++)
		if (strcmp(nutate_doc_section_name(doc, i), name) == 0)
			return (long)i;
	return -1;
}

/* Remove the sections of doc that match a glob of globs; returns where
 * the first one was among those that stay, or -1 when none matched. */
static long remove_matching(nutate_doc *doc, const strlist *globs)
{
	long first = -1, kept = 0;
	strlist gone = { 0 };
	for (size_t i = 0; i < nutate_doc_section_count(doc); i++) {
		const char *s = nutate_doc_section_name(doc, i);
		int hit = 0;
		for (size_t g = 0; g < globs->n; g++)
			hit |= rg_glob_match(globs->v[g], s);
		if (!hit)
			kept++;
		else if (first < 0)
			first = kept;
		if (hit)
			sl_add(&gone, s);
	}
	for (size_t i = 0; i < gone.n; i++)
		nutate_doc_remove(doc, gone.v[i], NULL);
	sl_free(&gone);
	return first;
}

/* Add the sections of `add` (none of which doc has), the first of them
 * at position pos (-1: at the end).  nutate_doc_overlay() adds a section
 * at the end: the sections from pos on then follow, overlaid again. */
static int add_sections_at(nutate_doc *doc, const nutate_doc *add, long pos,
			   nutate_error *err)
{
	size_t before = nutate_doc_section_count(doc);
	if (nutate_doc_overlay(doc, add, err))
		return NT_EINVAL;
	if (pos < 0 || (size_t)pos >= before)
		return 0;
	nutate_doc *tail;
	if (nutate_doc_copy(&tail, doc, err))
		return NT_EINVAL;
	for (size_t i = 0; i < nutate_doc_section_count(doc); i++)
		if ((long)i < pos || i >= before)
			nutate_doc_remove(tail, nutate_doc_section_name(doc, i),
					  NULL);
	int rc = nutate_doc_overlay(doc, tail, err);
	nutate_doc_free(tail);
	return rc;
}

/* Each section of overlay replaces its namesake where it stands, or is
 * added at the end. */
static int overlay_in_place(nutate_doc *doc, const nutate_doc *overlay,
			    nutate_error *err)
{
	int rc = 0;
	for (size_t s = 0; rc == 0 && s < nutate_doc_section_count(overlay);
	     s++) {
		const char *sec = nutate_doc_section_name(overlay, s);
		nutate_doc *one;
		if (nutate_doc_copy(&one, overlay, err))
			return NT_EINVAL;
		for (size_t k = 0; k < nutate_doc_section_count(overlay); k++)
			if (k != s)
				nutate_doc_remove(
					one, nutate_doc_section_name(overlay, k),
					NULL);
		long pos = section_index(doc, sec);
		nutate_doc_remove(doc, sec, NULL);
		rc = add_sections_at(doc, one, pos, err);
		nutate_doc_free(one);
	}
	return rc;
}

/* ---- a combination's config ---- */

/* A value of the atmosphere, aero or policy axis that is an overlay
 * alone, whose overlay has no section of the axis (nor a set = to make
 * one): the config's section went, and none took its place.  The
 * config's model would then say its own [policy] has no plugin. */
static int overlay_lacks_section(const rg_manifest *m, const rg_axis *ax,
				 const rg_value *v, const nutate_doc *doc,
				 nutate_error *err)
{
	if (v->section || (ax->kind != NT_KIND_ATMOSPHERE &&
			   ax->kind != NT_KIND_AERO &&
			   ax->kind != NT_KIND_POLICY) ||
	    nutate_doc_has_section(doc, ax->section) ||
	    rg_sets_key(&v->set, ax->section, NULL))
		return 0;
	char *sec = xprintf("%s.%s", ax->name, v->name);
	int line = rg_key_line(m->doc, sec, "overlay", 0);
	nutate_error_set(err, "%s:%d: [%s] overlay: %s has no [%s] section: "
			 "the value replaces the config's [%s] with the "
			 "overlay's, so the combination has none (give the "
			 "overlay a [%s], or the value its keys)", m->path,
			 line, sec, m->files[v->overlay].path, ax->section,
			 ax->section, ax->section);
	free(sec);
	return NT_EINVAL;
}

/* Value v of axis ax: the sections matching `replaces` (and `section`)
 * go, and the value's section takes the place of the first one removed;
 * then the overlay's sections replace their namesakes. */
static int apply_value(rg_manifest *m, const rg_axis *ax, const rg_value *v,
		       nutate_doc *doc, nutate_error *err)
{
	if (!v->section && v->overlay < 0)
		return 0;
	long pos = remove_matching(doc, &ax->replaces);
	if (v->section) {
		nutate_doc_remove(doc, ax->section, NULL);
		if (add_sections_at(doc, v->section, pos, err))
			return NT_EINVAL;
	}
	if (v->overlay < 0)
		return 0;
	const nutate_doc *ov = rg_file_doc(m, v->overlay, err);
	if (!ov || overlay_in_place(doc, ov, err)) {
		nutate_error_wrap(err, "overlay of [%s.%s]", ax->name, v->name);
		return NT_EINVAL;
	}
	return overlay_lacks_section(m, ax, v, doc, err);
}

/* The overrides, in order: [regress] set, the values' set in axis
 * order, then the caller's. */
static void overrides_of(const rg_manifest *m, const rg_combo *c,
			 const char *const *more, size_t n_more, strlist *sets)
{
	sl_add_all(sets, &m->set);
	for (size_t a = 0; a < m->n_axes; a++)
		sl_add_all(sets, &m->axes[a].v[c->vi[a]].set);
	for (size_t i = 0; i < n_more; i++)
		sl_add(sets, more[i]);
}

/* Comment lines must stay within inih's line length. */
static char *wrap_comment(const char *h)
{
	char *wrapped = xrealloc(NULL, 2 * strlen(h) + 1), *w = wrapped;
	size_t col = 0;
	for (const char *p = h; *p; p++) {
		if (*p == '\n') {
			col = 0;
		} else if (col > 150 && *p == ' ') {
			w += sprintf(w, "\n;  ");
			col = 3;
			continue;
		}
		*w++ = *p;
		col++;
	}
	*w = '\0';
	return wrapped;
}

/* What --config prints above the config: where each part came from. */
static char *header_of(const rg_manifest *m, const rg_combo *c,
		       const char *base, const strlist *sets)
{
	char *h = xprintf("; %s: combination %s of %s\n; the sections of %s, "
			  "with those of the values:", m->title, c->name,
			  m->path, base);
	for (size_t a = 0; a < m->n_axes; a++) {
		const rg_value *v = &m->axes[a].v[c->vi[a]];
		char *next = xprintf("%s%s %s=%s%s%s%s", h, a ? "," : "",
				     m->axes[a].name, v->name,
				     v->overlay >= 0 ? " (overlay " : "",
				     v->overlay >= 0
					     ? m->files[v->overlay].path
					     : "",
				     v->overlay >= 0 ? ")" : "");
		free(h);
		h = next;
	}
	char *next = xprintf("%s\n%s", h, sets->n ? "; then set:" : "");
	free(h);
	h = next;
	for (size_t i = 0; i < sets->n; i++) {
		next = xprintf("%s %s", h, sets->v[i]);
		free(h);
		h = next;
	}
	if (sets->n) {
		next = xprintf("%s\n", h);
		free(h);
		h = next;
	}
	char *wrapped = wrap_comment(h);
	free(h);
	return wrapped;
}

static int base_config(const rg_manifest *m, const rg_combo *c)
{
	int base = m->config;
	for (size_t a = 0; a < m->n_axes; a++)
		if (m->axes[a].v[c->vi[a]].config >= 0)
			base = m->axes[a].v[c->vi[a]].config;
	return base;
}

nutate_doc *rg_combination_doc(rg_manifest *m, const rg_combo *c,
			       const char *const *overrides, size_t n_overrides,
			       char **header, nutate_error *err)
{
	int base = base_config(m, c);
	const nutate_doc *b = rg_file_doc(m, base, err);
	nutate_doc *doc = NULL;
	if (!b || nutate_doc_copy(&doc, b, err))
		return NULL;
	int rc = 0;
	for (size_t a = 0; rc == 0 && a < m->n_axes; a++)
		rc = apply_value(m, &m->axes[a], &m->axes[a].v[c->vi[a]], doc,
				 err);
	strlist sets = { 0 };
	overrides_of(m, c, overrides, n_overrides, &sets);
	/* each keeps its place: the manifest's set = line, or -s */
	for (size_t i = 0; rc == 0 && i < sets.n; i++)
		if ((rc = nutate_doc_assign_at(doc, sets.v[i],
					       sl_file(&sets, i),
					       sl_line(&sets, i), err)))
			nutate_error_wrap(err, "set");
	if (rc == 0 && header)
		*header = header_of(m, c, m->files[base].path, &sets);
	sl_free(&sets);
	if (rc) {
		nutate_doc_free(doc);
		return NULL;
	}
	return doc;
}
