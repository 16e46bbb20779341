/* plan.c - the plan of a study invocation: every run, history and
 * reference level as a document of its own.  Each config and overlay
 * file is read once, the first time a run names it; a run's document is
 * a copy of its config with the overlay's sections, then its settings
 * assigned in order (docs/study.md, "The settings of a run"). */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "study_internal.h"
#include "trajectory_file.h"

void study_note(const session *x, const char *fmt, ...)
{
	if (!x->log)
		return;
	va_list ap;
	va_start(ap, fmt);
	vfprintf(x->log, fmt, ap);
	va_end(ap);
}

/* The index in x->files of the file at path, read the first time. */
static size_t config_file_at(session *x, const char *path)
{
	for (size_t i = 0; i < x->n_files; i++)
		if (strcmp(x->files[i].path, path) == 0)
			return i;
	x->files = xrealloc(x->files, (x->n_files + 1) * sizeof *x->files);
	config_file *f = &x->files[x->n_files];
	*f = (config_file){ .path = xstrdup(path) };
	nutate_error err = { 0 };
	if (nutate_doc_read(&f->doc, path, &err)) {
		f->doc = NULL;
		f->error = xstrdup(err.msg);
	}
	return x->n_files++;
}

/* The config of a run (the case's or sec's own) with the overlay's
 * sections, as a new document; NULL with *why when a file is missing,
 * naming the study line of its config or overlay key. */
static nutate_doc *run_config(session *x, const study *st, const scase *c,
			      const char *sec, const char *config,
			      const char *overlay, char **why)
{
	char *path = study_resolve(st, config ? config : c->config, c->name);
	size_t b = config_file_at(x, path), o = SIZE_MAX;
	free(path);
	if (overlay) {
		char *ov = study_resolve(st, overlay, c->name);
		o = config_file_at(x, ov);
		free(ov);
	}
	const config_file *base = &x->files[b];
	const config_file *over = o == SIZE_MAX ? NULL : &x->files[o];
	if (!base->doc) {
		char *case_sec = xprintf("case.%s", c->name);
		*why = doc_file_error(st->file, config ? sec : case_sec,
				      "config", base->error);
		free(case_sec);
		return NULL;
	}
	if (over && !over->doc) {
		*why = doc_file_error(st->file, sec, "overlay", over->error);
		return NULL;
	}
	nutate_doc *d = NULL;
	nutate_error err = { 0 };
	if (nutate_doc_copy(&d, base->doc, &err) ||
	    (over && nutate_doc_overlay(d, over->doc, &err))) {
		nutate_doc_free(d);
		*why = xstrdup(err.msg);
		return NULL;
	}
	return d;
}

/* s's document: the run's config, then the settings in order, each
 * keeping the place it was written (the study's line, or -s); sec is
 * the study section that names config and overlay. */
static void spec_build(session *x, spec *s, const study *st, const scase *c,
		       const char *sec, const char *config,
		       const char *overlay, const strlist *settings)
{
	nutate_doc *d = run_config(x, st, c, sec, config, overlay, &s->error);
	nutate_error err = { 0 };
	for (size_t i = 0; d && i < settings->n; i++)
		if (nutate_doc_assign_at(d, settings->v[i],
					 sl_file(settings, i),
					 sl_line(settings, i), &err)) {
			s->error = xstrdup(err.msg);
			nutate_doc_free(d);
			d = NULL;
		}
	s->doc = d;
}

/* How the reference keys name a run's config. */
static char *config_name(const study *st, const scase *c, const char *config,
			 const char *overlay)
{
	char *path = study_resolve(st, config ? config : c->config, c->name);
	if (!overlay)
		return path;
	char *ov = study_resolve(st, overlay, c->name);
	char *both = xprintf("%s + %s", path, ov);
	free(path), free(ov);
	return both;
}

static size_t add_spec(session *x)
{
	x->specs = xrealloc(x->specs, (x->n_specs + 1) * sizeof *x->specs);
	x->specs[x->n_specs] = (spec){ 0 };
	return x->n_specs++;
}

static void add_cli_sets(const session *x, strlist *to)
{
	for (size_t i = 0; i < x->n_overrides; i++)
		sl_add(to, x->overrides[i]);
}

static size_t add_run_spec(session *x, study *st, size_t ci, size_t mi,
			   size_t vi)
{
	size_t k = add_spec(x);
	const scase *c = &st->cases[ci];
	const method *m = &st->methods[mi];
	strlist set = { 0 };
	sl_add_all(&set, &st->stop_set);
	sl_add_all(&set, &st->set);
	sl_add_all(&set, &m->set);
	if (m->sweep)
		sl_add_at(&set, m->sweep_sets.v[vi], sl_file(&m->sweep_sets, vi),
			  sl_line(&m->sweep_sets, vi));
	add_cli_sets(x, &set);
	spec *s = &x->specs[k];
	char *sec = xprintf("method.%s", m->name);
	spec_build(x, s, st, c, sec, m->config, m->overlay, &set);
	free(sec);
	sl_free(&set);
	s->repeat = st->repeat;
	s->what = xprintf("%s: %s, %s%s%s", st->name, c->name, m->name,
			  *m->values[vi].text ? " at " : "",
			  m->values[vi].setting);
	return k;
}

/* A history's flight: the settings of a run, every step written
 * (output.interval=0 comes before the history's own settings and -s, so
 * that they may change it), with the amplitude columns, in feet. */
static size_t add_history_spec(session *x, study *st, size_t ci, size_t hi)
{
	size_t k = add_spec(x);
	const scase *c = &st->cases[ci];
	const history *h = &st->hists[hi];
	strlist set = { 0 };
	sl_add_all(&set, &st->stop_set);
	sl_add_all(&set, &st->set);
	sl_add(&set, "output.interval=0 s");
	sl_add_all(&set, &h->set);
	add_cli_sets(x, &set);
	/* what histories.c reads, whatever the config chose */
	sl_add(&set, "output.amplitudes=false");
	char *columns = xprintf("output.columns=%s", study_history_columns);
	sl_add(&set, columns);
	free(columns);
	sl_add(&set, "output.units=imperial");
	spec *s = &x->specs[k];
	char *sec = xprintf("history.%s", h->name);
	spec_build(x, s, st, c, sec, h->config, h->overlay, &set);
	free(sec);
	sl_free(&set);
	s->repeat = 1;
	if (x->tmpdir)
		s->output_dir = xprintf("%s/%s-%s-%s", x->tmpdir, st->name,
					h->name, c->name);
	s->what = xprintf("%s: %s, history %s", st->name, c->name, h->name);
	return k;
}

double study_level_value(const refspec *r, size_t level)
{
	return r->start * pow(r->factor, (double)level);
}

char *study_level_text(const refspec *r, size_t level)
{
	char *n = study_number_text(study_level_value(r, level));
	char *t = *r->unit ? xprintf("%s %s", n, r->unit) : xstrdup(n);
	free(n);
	return t;
}

/* The reference runs' settings in order: stop, the study's, the command
 * line's, the reference's own (the refined key follows). */
static void ref_settings(const session *x, const study *st,
			 const refspec *r, strlist *set)
{
	sl_add_all(set, &st->stop_set);
	sl_add_all(set, &st->set);
	add_cli_sets(x, set);
	sl_add_all(set, &r->set);
}

void study_plan_level(session *x, task *t)
{
	size_t level = t->n_levels;
	size_t k = add_spec(x);
	const study *st = t->st;
	const scase *c = &st->cases[t->c];
	strlist set = { 0 };
	ref_settings(x, st, t->ref, &set);
	char *v = xprintf("%s=%.17g %s", t->ref->refine,
			  study_level_value(t->ref, level), t->ref->unit);
	sl_add_at(&set, v, t->ref->refine_file, t->ref->refine_line);
	free(v);
	spec *s = &x->specs[k];
	char *sec = xprintf("reference.%s", t->ref->name);
	spec_build(x, s, st, c, sec, t->ref->config, t->ref->overlay, &set);
	free(sec);
	sl_free(&set);
	char *lt = study_level_text(t->ref, level);
	s->what = xprintf("%s: %s, reference %s at %s", st->name, c->name,
			  t->ref->name, lt);
	free(lt);
	s->repeat = 1;
	t->spec[t->n_levels++] = k;
}

void study_plan_first(session *x)
{
	for (size_t i = 0; i < x->n_tasks; i++) {
		task *t = &x->tasks[i];
		while (t->n_levels < FIRST_ROUND_LEVELS &&
		       t->n_levels < t->ref->max_levels)
			study_plan_level(x, t);
	}
}

/* A reference shared by every study that would compute the same one. */
static size_t find_task(session *x, study *st, size_t ci, const refspec *r)
{
	const scase *c = &st->cases[ci];
	char *cfg = config_name(st, c, r->config, r->overlay);
	char *key = xprintf("%s\n%s\n%.17g %.17g %s\n%.17g %.17g %.17g %u",
			    cfg, r->refine, r->start, r->factor, r->unit,
			    r->pos_tol, r->vel_tol, r->att_tol, r->max_levels);
	free(cfg);
	strlist set = { 0 };
	ref_settings(x, st, r, &set);
	for (size_t i = 0; i < set.n; i++) {
		char *k2 = xprintf("%s\n%s", key, set.v[i]);
		free(key);
		key = k2;
	}
	sl_free(&set);
	for (size_t i = 0; i < x->n_tasks; i++)
		if (strcmp(x->tasks[i].key, key) == 0) {
			free(key);
			return i;
		}
	x->tasks = xrealloc(x->tasks, (x->n_tasks + 1) * sizeof *x->tasks);
	task *t = &x->tasks[x->n_tasks];
	*t = (task){ .key = key, .st = st, .c = ci, .ref = r, .best = -1 };
	return x->n_tasks++;
}

static int case_selected(const session *x, const char *case_name)
{
	if (!x->n_cases)
		return 1;
	for (size_t i = 0; i < x->n_cases; i++)
		if (strcmp(x->cases[i], case_name) == 0)
			return 1;
	return 0;
}

int study_check_case_args(const session *x, const char *path,
			  nutate_error *err)
{
	strlist names = { 0 };
	for (size_t i = 0; i < x->n_st; i++)
		for (size_t c = 0; c < x->st[i]->n_cases; c++)
			if (sl_find(&names, x->st[i]->cases[c].name) < 0)
				sl_add(&names, x->st[i]->cases[c].name);
	int rc = 0;
	for (size_t k = 0; k < x->n_cases && rc == 0; k++) {
		if (sl_find(&names, x->cases[k]) >= 0)
			continue;
		const char *near = nutate_suggest(
			x->cases[k], (const char *const *)names.v, names.n);
		char hint[256];
		nutate_error_set(err, "%s: -c %s: the study has no case of that "
				 "name%s", path, x->cases[k],
				 nutate_did_you_mean(hint, sizeof hint, "; ",
						     '\'', near));
		rc = 2;
	}
	sl_free(&names);
	return rc;
}

/* Keep only the cases -c selected. */
static void select_cases(const session *x, study *st)
{
	size_t k = 0;
	for (size_t i = 0; i < st->n_cases; i++) {
		if (case_selected(x, st->cases[i].name)) {
			st->cases[k++] = st->cases[i];
		} else {
			scase *c = &st->cases[i];
			free(c->name), free(c->label), free(c->config);
			free(c->thesis);
		}
	}
	st->n_cases = k;
}

/* The directory the histories' trajectories go to, made once. */
static void make_tmpdir(session *x)
{
	if (x->tmpdir || x->check_only)
		return;
	const char *t = getenv("TMPDIR");
	x->tmpdir = xprintf("%s/nutate-study-XXXXXX", t && *t ? t : "/tmp");
	if (!mkdtemp(x->tmpdir)) {
		study_note(x, "nutate: cannot create %s: %s; the histories are "
			   "not flown\n", x->tmpdir, strerror(errno));
		free(x->tmpdir);
		x->tmpdir = NULL;
	}
}

static void plan_histories(session *x, study *st)
{
	if (st->n_hists)
		make_tmpdir(x);
	int fly = x->tmpdir || x->check_only;
	for (size_t hi = 0; hi < st->n_hists; hi++) {
		history *h = &st->hists[hi];
		h->spec = xrealloc(NULL, (st->n_cases + 1) * sizeof *h->spec);
		h->block = xrealloc(NULL, (st->n_cases + 1) * sizeof *h->block);
		for (size_t ci = 0; ci < st->n_cases; ci++) {
			h->block[ci] = -1;
			h->spec[ci] = fly ? add_history_spec(x, st, ci, hi)
					  : SIZE_MAX;
		}
	}
}

void study_plan(session *x, study *st)
{
	select_cases(x, st);
	size_t n = 0;
	for (size_t mi = 0; mi < st->n_methods; mi++)
		n += st->methods[mi].n_values;
	st->runs = xrealloc(NULL, (n * st->n_cases + 1) * sizeof *st->runs);
	st->main_task = xrealloc(NULL, (st->n_cases + 1) * sizeof(size_t));
	st->check_task = xrealloc(NULL, (st->n_cases + 1) * sizeof(size_t));
	for (size_t ci = 0; ci < st->n_cases; ci++) {
		for (size_t mi = 0; mi < st->n_methods; mi++)
			for (size_t v = 0; v < st->methods[mi].n_values; v++) {
				run *r = &st->runs[st->n_runs++];
				*r = (run){ .c = ci, .m = mi, .v = v };
				r->spec = add_run_spec(x, st, ci, mi, v);
			}
		st->main_task[ci] = st->ref_used ? find_task(x, st, ci,
							     st->ref_used)
						 : SIZE_MAX;
		st->check_task[ci] =
			st->check_used ? find_task(x, st, ci, st->check_used)
				       : SIZE_MAX;
	}
	plan_histories(x, st);
}

void study_session_free(session *x)
{
	study_journal_close(&x->journal);
	for (size_t i = 0; i < x->n_st; i++)
		study_free(x->st[i]);
	free(x->st);
	for (size_t i = 0; i < x->n_tasks; i++)
		free(x->tasks[i].key);
	free(x->tasks);
	for (size_t i = 0; i < x->n_specs; i++) {
		spec *s = &x->specs[i];
		nutate_doc_free(s->doc);
		free(s->error), free(s->what);
		if (s->output_dir)
			nt_flight_dir_remove(s->output_dir);
		free(s->output_dir);
	}
	free(x->specs);
	for (size_t i = 0; i < x->n_files; i++) {
		nutate_doc_free(x->files[i].doc);
		free(x->files[i].path), free(x->files[i].error);
	}
	free(x->files);
	free(x->recs);
	if (x->tmpdir)
		rmdir(x->tmpdir); /* emptied above */
	free(x->tmpdir);
}
