/* study.c - `nutate study` (see study.h and docs/study.md).
 *
 * A study file names cases (base configs), methods (overrides, a config
 * or an overlay file, and an optional sweep of one key over a list of
 * values), a stop altitude and one or more references (a refinement
 * sequence: one key, e.g. policy.step or simulation.rtol, multiplied by a
 * factor until two successive runs agree to stated tolerances).  Every run
 * of every study named in one invocation is planned as a document
 * (plan.c) and goes to the batch in one go; the reference refinements
 * follow in rounds until they converge (fly.c).  Then each run is compared
 * with its case's reference at the stop altitude (compare.c) and the
 * tables and plots are written (tables_csv.c, tables_md.c, plots.c,
 * histories.c). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "gnuplot.h"
#include "study_internal.h"

/* The references that did not converge: noted, and 1. */
static int note_unconverged(const session *x)
{
	int status = 0;
	for (size_t i = 0; i < x->n_tasks; i++) {
		const task *t = &x->tasks[i];
		if (t->converged)
			continue;
		const refspec *r = t->ref;
		if (t->unchanged) {
			char *a = study_level_text(r, (size_t)t->best - 1);
			char *b = study_level_text(r, (size_t)t->best);
			study_note(x, "nutate: %s:%d: [reference.%s] refine = "
				   "%s changes nothing in this config: its "
				   "levels at %s and %s fly the same run (%s: "
				   "%s), so the reference is not converged; "
				   "refine a key the config uses (a step, or "
				   "the tolerance of an error-controlled "
				   "integrator)\n", r->refine_file,
				   r->refine_line, r->name, r->refine, a, b,
				   t->st->name, t->st->cases[t->c].name);
			free(a), free(b);
		} else {
			study_note(x, "nutate: %s: %s: reference '%s' did not "
				   "converge within %u refinements; allow "
				   "more (max_refinements), start nearer the "
				   "converged value (start, factor), or loosen "
				   "its tolerances\n", t->st->name,
				   t->st->cases[t->c].name, r->name,
				   r->max_levels);
		}
		status = 1;
	}
	return status;
}

/* The runs that failed otherwise than unstable: noted, and 1. */
static int note_failed_runs(const session *x, const study *st)
{
	int status = 0;
	for (size_t k = 0; k < st->n_runs; k++) {
		const nt_batch_record *b = study_rec(x, st->runs[k].spec);
		if (study_rec_ok(b) ||
		    (b->loaded && b->status == NUTATE_UNSTABLE))
			continue;
		study_note(x, "nutate: %s: %s\n",
			   x->specs[st->runs[k].spec].what, b->message);
		status = 1;
	}
	return status;
}

/* gnuplot on NAME.gp, SVG then PNG; 1 when both were drawn. */
static int draw_plots(const session *x, const study *st)
{
	char *log = xprintf("%s/%s-gnuplot.log", x->outdir, st->name);
	char *gp = xprintf("%s.gp", st->name);
	char *name = xprintf("%s-gnuplot.log", st->name);
	remove(log);
	int plotted = nt_gnuplot_run(x->outdir, gp, "svg", name) == 0 &&
		      nt_gnuplot_run(x->outdir, gp, "png", name) == 0;
	if (!plotted)
		study_note(x, "nutate: %s: gnuplot failed, see %s\n",
			   st->name, log);
	else
		remove(log); /* only its range warnings */
	free(log), free(gp), free(name);
	return plotted;
}

/* Every file of one study; 0, or -1 with err. */
static int write_study(session *x, study *st, int plot, nutate_error *err)
{
	char *csv = xprintf("%s/%s.csv", x->outdir, st->name);
	char *rcsv = xprintf("%s/%s-reference.csv", x->outdir, st->name);
	char *md = xprintf("%s/%s.md", x->outdir, st->name);
	int rc = st->n_methods ? study_write_csv(x, st, csv, err) : 0;
	if (!rc && st->n_methods)
		rc = study_write_ref_csv(x, st, rcsv, err);
	if (!rc)
		rc = study_write_histories(x, st, err);
	if (!rc)
		rc = study_write_plot(x, st, x->outdir, err);
	int plotted = !rc && plot && draw_plots(x, st);
	if (!rc)
		rc = study_write_md(x, st, md, plotted, err);
	size_t u, fl;
	study_count_runs(x, st, &u, &fl);
	if (!rc && st->n_methods)
		study_note(x, "nutate: %s: %zu runs (%zu unstable, %zu "
			   "failed); wrote %s, %s%s\n", st->name, st->n_runs,
			   u, fl, md, csv, plotted ? " and plots" : "");
	else if (!rc)
		study_note(x, "nutate: %s: %zu histories; wrote %s%s\n",
			   st->name, st->n_hists * st->n_cases, md,
			   plotted ? " and plots" : "");
	free(csv), free(rcsv), free(md);
	return rc;
}

/* Whether to draw the plots: asked for, and gnuplot found. */
static int plots_wanted(const session *x, const nt_study_options *opt)
{
	int plot = opt->plot && nt_gnuplot_found();
	if (opt->plot && !plot)
		study_note(x, "nutate: gnuplot not found: the plots are "
			   "skipped; their data (NAME.dat, NAME-histories.dat) "
			   "and scripts (NAME.gp) are written. Install gnuplot "
			   "(apt-get install gnuplot-nox), then run in %s: "
			   "gnuplot NAME.gp (SVG) and gnuplot -e \"fmt='png'\" "
			   "NAME.gp (PNG)\n", x->outdir);
	return plot;
}

/* The results of every study, and index.md for several: the status so
 * far (NT_APP_OK or NT_APP_FAILED), or NT_APP_UNWRITTEN with err. */
static int write_results(session *x, const nt_study_options *opt,
			 nutate_error *err)
{
	int status = note_unconverged(x);
	int plot = plots_wanted(x, opt);
	for (size_t i = 0; i < x->n_st; i++) {
		study *st = x->st[i];
		if (!st->n_cases)
			continue; /* -c left none of its cases */
		study_compute_errors(x, st);
		status |= note_failed_runs(x, st);
		if (write_study(x, st, plot, err))
			return NT_APP_UNWRITTEN;
	}
	if (x->failed)
		status = 1;
	if (x->n_st > 1) {
		char *idx = xprintf("%s/%s.md", x->outdir, "index");
		int wrc = study_write_index(x, idx, "nutate study results",
					    err);
		free(idx);
		if (wrc)
			return NT_APP_UNWRITTEN;
	}
	return status;
}

/* Read the study files and plan every run: 0, or NT_APP_REFUSED with
 * err. */
static int plan(session *x, const char *path, nutate_error *err)
{
	if (study_load_all(x, path, err) ||
	    study_check_case_args(x, path, err))
		return NT_APP_REFUSED;
	size_t n_cases = 0;
	for (size_t i = 0; i < x->n_st; i++) {
		study_plan(x, x->st[i]);
		n_cases += x->st[i]->n_cases;
	}
	if (n_cases == 0) {
		nutate_error_set(err, "%s: no case left to fly (-c names none "
				 "of the study's cases)", path);
		return NT_APP_REFUSED;
	}
	study_plan_first(x);
	if (study_build_all(x, err))
		return NT_APP_REFUSED;
	return mkdir_p(x->outdir, err) ? NT_APP_REFUSED : 0;
}

int nt_study_run(const char *path, const nt_study_options *opt,
		 nutate_error *err)
{
	if (!opt->ctx) {
		nutate_error_set(err, "nutate study: no context");
		return NT_APP_REFUSED;
	}
	session x = { .ctx = opt->ctx, .overrides = opt->overrides,
		      .n_overrides = opt->n_overrides, .cases = opt->cases,
		      .n_cases = opt->n_cases, .verbose = opt->verbose,
		      .progress = opt->progress, .log = opt->log };
	x.outdir = opt->output_dir ? opt->output_dir : "study-out";
	int rc = plan(&x, path, err);
	if (rc) {
		study_session_free(&x);
		return rc;
	}
	unsigned workers = opt->workers ? opt->workers
					: nt_pool_default_workers();
	study_note(&x, "nutate: %zu stud%s, %zu run%s and %zu reference%s, on "
		   "%u worker%s\n", x.n_st, x.n_st == 1 ? "y" : "ies",
		   x.n_specs, x.n_specs == 1 ? "" : "s", x.n_tasks,
		   x.n_tasks == 1 ? "" : "s", workers, workers == 1 ? "" : "s");
	nt_batch_options bo = { .ctx = opt->ctx, .workers = opt->workers,
				.stop = opt->stop };
	nutate_error berr = { 0 };
	if (mkdir_p(x.outdir, err) ||
	    study_journal_open(&x.journal, x.outdir, opt->resume, opt->log,
			       err)) {
		study_session_free(&x);
		return NT_APP_REFUSED;
	}
	if (study_fly(&x, &bo, &berr)) {
		study_note(&x, "nutate: %s\nnutate: no results written; the "
			   "runs that ended are kept in %s: --resume goes on "
			   "from them\n", berr.msg, x.journal.path);
		rc = 1;
	} else {
		if (x.n_reused)
			study_note(&x, "nutate: %zu runs taken from %s, not "
				   "flown again\n", x.n_reused,
				   x.journal.path);
		rc = write_results(&x, opt, err);
	}
	study_session_free(&x);
	return rc;
}
