/* regress.c - `nutate regress` (see regress.h and docs/regression.md):
 * read the manifest, build every selected combination's config as a
 * document, fly them on the batch pool with the caller's context,
 * compare each record with its baseline, write the baselines asked for,
 * and print the table. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "baseline.h"
#include "batch.h"
#include "manifest.h"
#include "regress.h"
#include "report.h"

const char *nt_regress_status_name(nt_regress_status s)
{
	switch (s) {
	case NT_REGRESS_PASS: return "pass";
	case NT_REGRESS_DRIFT: return "drift";
	case NT_REGRESS_NEW: return "new";
	case NT_REGRESS_UNSTABLE: return "unstable";
	case NT_REGRESS_ERROR: return "error";
	}
	return "?";
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* One invocation. */
typedef struct run {
	const char *path;
	nt_regress_options o;
	FILE *out, *log;
	rg_manifest m;
	rg_combo *all; /* every combination but the excluded ones */
	size_t n_all;
	strlist excluded;
	rg_combo *c;   /* the selected ones (-c): copies of all[] */
	size_t n;
	const char *bdir;
	nt_batch_record *rec;
	rg_verdict *v;
	nt_regress_counts cnt;
	int batch_failed, update_failed;
} run;

static int selected(const nt_regress_options *o, const char *name)
{
	if (!o->n_only)
		return 1;
	for (size_t i = 0; i < o->n_only; i++)
		if (rg_glob_match(o->only[i], name))
			return 1;
	return 0;
}

/* --config NAME: the config, with a header that says where it came
 * from.  0, or 2 with err. */
static int show_config(run *r, nutate_error *err)
{
	for (size_t i = 0; i < r->n_all; i++) {
		if (strcmp(r->all[i].name, r->o.show) != 0)
			continue;
		char *header = NULL;
		nutate_doc *doc = rg_combination_doc(&r->m, &r->all[i],
						     r->o.overrides,
						     r->o.n_overrides, &header,
						     err);
		char *text = doc ? nutate_doc_text(doc) : NULL;
		if (text)
			fprintf(r->out, "%s%s%s", header, *text ? "\n" : "",
				text);
		else if (doc)
			nutate_error_set(err, "out of memory");
		free(text), free(header);
		nutate_doc_free(doc);
		return text ? NT_APP_OK : NT_APP_REFUSED;
	}
	nutate_error_set(err, "%s: no combination '%s'%s (see --list)",
			 r->path, r->o.show,
			 sl_find(&r->excluded, r->o.show) >= 0
				 ? " (it is excluded)" : "");
	return NT_APP_REFUSED;
}

/* Whether -c's glob g matches a combination of the manifest, excluded
 * ones included. */
static int only_matches(const run *r, const char *g)
{
	for (size_t i = 0; i < r->n_all; i++)
		if (rg_glob_match(g, r->all[i].name))
			return 1;
	for (size_t i = 0; i < r->excluded.n; i++)
		if (rg_glob_match(g, r->excluded.v[i]))
			return 1;
	return 0;
}

/* The notes on the log: value sections never flown, exclusions,
 * tolerances' matches and -c globs that match nothing (typos, which
 * would leave combinations out, or tolerances unapplied, silently). */
static void print_notes(const run *r)
{
	for (size_t i = 0; i < r->o.n_only; i++)
		if (!only_matches(r, r->o.only[i]))
			fprintf(r->log, "nutate: note: -c %s matches no "
				"combination\n", r->o.only[i]);
	for (size_t i = 0; i < r->m.notes.n; i++)
		fprintf(r->log, "nutate: %s\n", r->m.notes.v[i]);
	for (size_t e = 0; e < r->m.n_ex; e++)
		if (!r->m.ex[e].hits)
			fprintf(r->log, "nutate: note: %s:%d: exclude = %s "
				"matches no combination\n", r->path,
				r->m.ex[e].line, r->m.ex[e].text);
	for (size_t t = 0; t < r->m.n_tol; t++) {
		const rg_tolset *ts = &r->m.tol[t];
		if (ts->m.n && !ts->m.hits)
			fprintf(r->log, "nutate: note: %s:%d: [%s] match = %s "
				"matches no combination (excluded ones aside), "
				"so its tolerances apply to none\n", r->path,
				ts->m.line, ts->section, ts->m.text);
	}
}

/* --list: the names (with -v, the excluded ones too). */
static void print_list(const run *r)
{
	for (size_t i = 0; i < r->n; i++)
		fprintf(r->out, "%s\n", r->c[i].name);
	if (r->o.verbose)
		for (size_t i = 0; i < r->excluded.n; i++)
			if (selected(&r->o, r->excluded.v[i]))
				fprintf(r->out, "%s excluded\n",
					r->excluded.v[i]);
}

/* A combination whose config could not be assembled: an error record. */
static void unassembled(nt_batch_record *rec, size_t i, const char *why)
{
	memset(rec, 0, sizeof *rec);
	rec->job = i;
	rec->status = NUTATE_FAILED;
	rec->outcome = NT_OUTCOME_ERROR;
	snprintf(rec->message, sizeof rec->message, "%s", why);
}

/* Build every selected combination's config and fly them all. */
static void fly(run *r)
{
	size_t n = r->n, k = 0;
	nt_batch_job *jobs = xrealloc(NULL, n * sizeof *jobs);
	nutate_doc **docs = xrealloc(NULL, n * sizeof *docs);
	size_t *map = xrealloc(NULL, n * sizeof *map);
	r->rec = xrealloc(NULL, n * sizeof *r->rec);
	for (size_t i = 0; i < n; i++) {
		nutate_error e = { 0 };
		docs[i] = rg_combination_doc(&r->m, &r->c[i], r->o.overrides,
					     r->o.n_overrides, NULL, &e);
		if (!docs[i]) {
			unassembled(&r->rec[i], i, e.msg);
			continue;
		}
		jobs[k] = (nt_batch_job){ .doc = docs[i] };
		map[k++] = i;
	}
	nt_batch_record *got = xrealloc(NULL, (k ? k : 1) * sizeof *got);
	nt_batch_options bo = { .ctx = r->o.ctx, .workers = r->o.workers,
				.stop = r->o.stop };
	nutate_error err = { 0 };
	double t0 = now();
	r->batch_failed = nt_batch_run(jobs, k, &bo, got, &err) != 0;
	r->cnt.wall = now() - t0;
	if (r->batch_failed)
		fprintf(r->log, "nutate: regress: %s\n", err.msg);
	for (size_t i = 0; i < k; i++)
		r->rec[map[i]] = got[i];
	for (size_t i = 0; i < n; i++)
		nutate_doc_free(docs[i]);
	free(got), free(jobs), free(map), free(docs);
}

/* With --update, write combination i's baseline when it is due. */
static void update(run *r, size_t i, const char *bpath)
{
	rg_verdict *x = &r->v[i];
	int outdated = x->status == NT_REGRESS_NEW ||
		       x->status == NT_REGRESS_DRIFT ||
		       (x->status == NT_REGRESS_UNSTABLE && !x->expected);
	if (!r->o.update || x->status == NT_REGRESS_ERROR ||
	    !(outdated || r->o.update == 2) || r->update_failed)
		return;
	nutate_error e = { 0 };
	if (mkdir_p(r->bdir, &e) ||
	    rg_write_baseline(bpath, r->c[i].name, r->path, &r->rec[i], &e)) {
		fprintf(r->log, "nutate: regress: %s\n", e.msg);
		r->update_failed = 1;
		return;
	}
	x->written = 1;
	r->cnt.written++;
}

static void count(nt_regress_counts *cnt, const rg_verdict *x)
{
	switch (x->status) {
	case NT_REGRESS_PASS: cnt->pass++; break;
	case NT_REGRESS_DRIFT: cnt->drift++; break;
	case NT_REGRESS_NEW: cnt->fresh++; break;
	case NT_REGRESS_UNSTABLE:
		cnt->unstable++;
		cnt->unstable_expected += (size_t)x->expected;
		break;
	case NT_REGRESS_ERROR: cnt->error++; break;
	}
}

/* Compare every record with its baseline; returns the width of the
 * table's first column. */
static int judge_all(run *r)
{
	int width = (int)strlen("combination");
	r->v = xrealloc(NULL, r->n * sizeof *r->v);
	for (size_t i = 0; i < r->n; i++) {
		char *bpath = xprintf("%s/%s.ini", r->bdir, r->c[i].name);
		rg_evaluate(&r->m, &r->c[i], &r->rec[i], bpath, &r->v[i]);
		int w = (int)strlen(r->c[i].name);
		if (w > width)
			width = w;
		update(r, i, bpath);
		count(&r->cnt, &r->v[i]);
		free(bpath);
	}
	r->cnt.combinations = r->n;
	return width;
}

static void print_report(const run *r, int width)
{
	FILE *out = r->out;
	const nt_regress_counts *cnt = &r->cnt;
	fprintf(out, "%s: %zu combinations (%zu excluded%s), baselines in "
		"%s\n\n", r->m.title, r->n, cnt->excluded,
		r->o.n_only ? ", others not selected" : "", r->bdir);
	rg_print_table(out, r->c, r->v, r->n, width);
	rg_print_details(out, r->c, r->v, r->n, r->o.verbose);
	int head = 0;
	for (size_t i = 0; r->o.update && i < r->n; i++)
		if (r->v[i].written)
			fprintf(out, "%s%s/%s.ini written (%s)\n",
				head++ ? "" : "\n", r->bdir, r->c[i].name,
				nt_regress_status_name(r->v[i].status));
	fprintf(out, "\n%zu combinations: %zu pass, %zu drift, %zu new, %zu "
		"unstable (%zu as their baselines), %zu error; %zu excluded; "
		"%.1f s", r->n, cnt->pass, cnt->drift, cnt->fresh,
		cnt->unstable, cnt->unstable_expected, cnt->error,
		cnt->excluded, cnt->wall);
	if (r->o.update)
		fprintf(out, "; %zu baselines written", cnt->written);
	fprintf(out, "\n");
}

/* The exit status of a run that flew (see nt_regress_run). */
static int verdict(const run *r)
{
	const nt_regress_counts *cnt = &r->cnt;
	size_t unexpected = cnt->unstable - cnt->unstable_expected;
	int rc;
	if (r->o.update)
		rc = cnt->error || r->update_failed || r->batch_failed;
	else
		rc = cnt->error || cnt->drift || cnt->fresh || unexpected ||
		     r->batch_failed;
	if (cnt->fresh && !r->o.update)
		fprintf(r->out, "%zu combinations have no baseline: fly them "
			"with --update to write them, and commit them\n",
			cnt->fresh);
	return r->update_failed ? NT_APP_UNWRITTEN
	       : rc		? NT_APP_FAILED
				: NT_APP_OK;
}

/* Fly the selected combinations, and report. */
static int fly_and_report(run *r, nutate_error *err)
{
	if (r->n == 0) {
		nutate_error_set(err, "%s: no combination to fly%s", r->path,
				 r->o.n_only ? " (-c matches none)" : "");
		return NT_APP_REFUSED;
	}
	fly(r);
	int width = judge_all(r);
	print_report(r, width);
	if (!r->o.n_only)
		rg_note_stale_baselines(r->log, r->bdir, r->all, r->n_all,
					&r->excluded);
	int rc = verdict(r);
	for (size_t i = 0; i < r->n; i++)
		rg_verdict_free(&r->v[i]);
	free(r->v), free(r->rec);
	return rc;
}

static int start(run *r, const char *path, const nt_regress_options *opt,
		 nutate_error *err)
{
	*r = (run){ .path = path, .o = *opt };
	r->out = r->o.out ? r->o.out : stdout;
	r->log = r->o.log ? r->o.log : stderr;
	if (!r->o.ctx)
		return nutate_error_set(err, "%s: regress needs a context",
					path);
	if (rg_manifest_load(&r->m, r->o.ctx, path, err) ||
	    rg_enumerate(&r->m, &r->all, &r->n_all, &r->excluded, err))
		return NT_EINVAL;
	r->bdir = r->o.baselines ? r->o.baselines : r->m.baselines;
	r->cnt.excluded = r->excluded.n;
	return rg_baselines_check(&r->m, r->bdir, err);
}

static void finish(run *r)
{
	free(r->c);
	rg_combos_free(r->all, r->n_all);
	sl_free(&r->excluded);
	rg_manifest_free(&r->m);
}

int nt_regress_run(const char *path, const nt_regress_options *opt,
		   nt_regress_counts *counts, nutate_error *err)
{
	nutate_error scratch = { 0 };
	err = err ? err : &scratch;
	run r;
	int rc = NT_APP_REFUSED;
	if (start(&r, path, opt, err) == 0) {
		if (r.o.show) {
			rc = show_config(&r, err);
		} else {
			print_notes(&r);
			r.c = xrealloc(NULL, (r.n_all + 1) * sizeof *r.c);
			for (size_t i = 0; i < r.n_all; i++)
				if (selected(&r.o, r.all[i].name))
					r.c[r.n++] = r.all[i];
			if (r.o.list)
				print_list(&r);
			rc = r.o.list ? 0 : fly_and_report(&r, err);
		}
	}
	if (counts)
		*counts = r.cnt;
	finish(&r);
	if (rc == NT_APP_UNWRITTEN && !err->msg[0])
		nutate_error_set(err, "%s: cannot write the baselines", path);
	return rc;
}

/* ---- nutate check MANIFEST.ini ---- */

/* Combination c's config builds a model, and its baseline (if any)
 * reads. */
static int check_combination(rg_manifest *m, nutate_context *ctx,
			     const rg_combo *c, const char *path,
			     nutate_error *err)
{
	nutate_doc *doc = rg_combination_doc(m, c, NULL, 0, NULL, err);
	nutate_model *model = NULL;
	int rc = doc ? nutate_model_new(&model, ctx, doc, err) : NT_EINVAL;
	nutate_model_free(model);
	nutate_doc_free(doc);
	if (rc) {
		nutate_error_wrap(err, "%s: combination %s", path, c->name);
		return rc;
	}
	char *bpath = xprintf("%s/%s.ini", m->baselines, c->name);
	/* none yet is no error; one that is there is read as a document,
	 * which refuses a FIFO or a directory.  Its path names the
	 * combination: the combination's name again before it would push
	 * the baseline's line out of the message's head, and a message
	 * too long for its buffer loses its middle. */
	if (!rg_baseline_missing(bpath)) {
		rc = rg_check_baseline(bpath, err);
		if (rc)
			nutate_error_wrap(err, "%s: baseline", path);
	}
	free(bpath);
	return rc;
}

int nt_regress_check(nutate_context *ctx, const char *path, FILE *log,
		     nutate_error *err)
{
	nutate_error scratch = { 0 };
	err = err ? err : &scratch;
	nt_regress_options o = { .ctx = ctx, .log = log };
	run r;
	int rc = start(&r, path, &o, err);
	for (size_t i = 0; rc == 0 && i < r.n_all; i++)
		rc = check_combination(&r.m, ctx, &r.all[i], path, err);
	if (rc == 0) { /* what a run would note, a check notes */
		print_notes(&r);
		rg_note_stale_baselines(r.log, r.bdir, r.all, r.n_all,
					&r.excluded);
	}
	finish(&r);
	return rc ? NT_EINVAL : 0;
}
