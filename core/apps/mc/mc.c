/* mc.c - a Monte Carlo dispersion campaign from start to end (see mc.h,
 * docs/monte-carlo.md).
 *
 * Every rank reads the config, builds the nominal model and reads the
 * dispersion.  Rank 0 flies the nominal run, reads mc.csv for --resume
 * and tells the other ranks which runs are done; then every rank flies
 * its share of the others (mc_runs.c), and rank 0 appends the rows to
 * mc.csv round by round.  At the end rank 0 rewrites mc.csv in run order
 * and computes the statistics from the rows as written, so a resumed
 * campaign gives the same files as one that was never interrupted. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "campaign.h"
#include "pool.h"
#include "strlist.h"

#define DEFAULT_DIR "mc-out"

/* ---- one process alone ---- */

static int solo_bcast(void *ctx, void *buf, size_t bytes)
{
	(void)ctx, (void)buf, (void)bytes;
	return 0;
}

static int solo_gather(void *ctx, const void *mine, size_t bytes, void *all,
		       const size_t *counts)
{
	(void)ctx, (void)counts;
	if (bytes)
		memcpy(all, mine, bytes);
	return 0;
}

static int solo_any(void *ctx, int flag)
{
	(void)ctx;
	return flag;
}

static const nt_mc_comm solo = { 0, 1, NULL, solo_bcast, solo_gather,
				 solo_any };

/* ---- setting up ---- */

/* The config with -s, and the model built from it. */
static int build_model(campaign *cp, nutate_error *err)
{
	const nt_mc_options *o = cp->opt;
	if (nutate_doc_read(&cp->doc, cp->config, err))
		return -1;
	for (size_t i = 0; i < o->n_overrides; i++)
		if (nutate_doc_assign(cp->doc, o->overrides[i], err))
			return -1;
	if (nutate_model_new(&cp->model, cp->ctx, cp->doc, err))
		return -1;
	/* what made the campaign: the config and -s, not the values of
	 * the run flown last */
	cp->provenance = nutate_model_provenance(cp->model);
	nutate_model_info info;
	nutate_model_info_get(cp->model, &info);
	cp->imperial = info.imperial;
	return 0;
}

/* Everything every rank needs: the nominal model, the dispersion, the
 * ground track, N. */
static int setup(campaign *cp, nutate_error *err)
{
	const nt_mc_options *o = cp->opt;
	if (!cp->ctx)
		return nutate_error_set(err, "mc: no library context");
	if (build_model(cp, err) ||
	    nt_dispersion_read(&cp->disp, cp->doc, cp->ctx, err) ||
	    mc_track_init(&cp->trk, cp->model, err))
		return -1;
	if (cp->disp.n == 0)
		return nutate_error_set(err, "%s: " NT_DISPERSION_NONE,
					cp->config);
	/* --linear's flights come after the campaign's: what would refuse
	 * them is refused before any run */
	if (o->linear && nt_sens_check_inputs(&cp->disp, cp->config, err)) {
		nutate_error_wrap(err, "--linear");
		return -1;
	}
	cp->runs = o->runs ? o->runs : (size_t)cp->disp.runs;
	if (cp->runs == 0)
		return nutate_error_set(err, "%s: how many runs? give -n N or "
					"[dispersion] runs = N", cp->config);
	if (mc_keep_check(cp, err))
		return -1;
	if (cp->rank == 0)
		for (size_t i = 0; i < cp->disp.n_notes; i++)
			fprintf(cp->log, "nutate: note: %s\n",
				cp->disp.notes[i]);
	mc_csv_header(cp);
	return 0;
}

const char *nt_mc_option(const nt_mc_options *o, const char *name)
{
	static const char *const names[][3] = {
		{ "resume", "--resume", "resume" },
		{ "force", "--force", "force" },
		{ "output", "-o DIR", "another output directory" },
		{ "set", "-s", "overrides" },
		{ "runs", "-n", "runs" },
	};
	for (size_t i = 0; i < sizeof names / sizeof *names; i++)
		if (strcmp(names[i][0], name) == 0)
			return names[i][o->api ? 2 : 1];
	return name;
}

/* A campaign found in DIR is kept unless asked for: continued with
 * --resume, replaced with --force; otherwise refused before anything is
 * flown or written. */
static int check_dir_free(const campaign *cp, nutate_error *err)
{
	static const char *const files[] = { "mc.csv", "mc-summary.ini",
					     "mc-provenance.ini" };
	const nt_mc_options *o = cp->opt;
	if (o->resume || o->force)
		return 0;
	for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
		char *path = xprintf("%s/%s", cp->dir, files[i]);
		int found = access(path, F_OK) == 0;
		free(path);
		if (found)
			return nutate_error_set(
				err, "%s holds a campaign (%s): continue it "
				"with %s, write elsewhere with %s, or replace "
				"it with %s", cp->dir, files[i],
				nt_mc_option(o, "resume"),
				nt_mc_option(o, "output"),
				nt_mc_option(o, "force"));
	}
	return 0;
}

/* --force: every file of the campaign replaced goes, not only those the
 * new one writes again: its summary (written again at the end only),
 * its plots (the new one may draw none, with --no-plot or without an ok
 * run), its --linear files and its kept runs.  mc.csv and
 * mc-provenance.ini are written next. */
static void clear_replaced(const campaign *cp)
{
	char *summary = xprintf("%s/mc-summary.ini", cp->dir);
	remove(summary);
	free(summary);
	mc_remove_footprint(cp);
	nt_sens_remove(cp->dir);
	mc_keep_clear(cp);
}

/* Rank 0: the nominal run, the output directory, mc.csv started (or
 * resumed). */
static int start_files(campaign *cp, nutate_error *err)
{
	if (check_dir_free(cp, err))
		return -1;
	mc_fly_nominal(cp);
	if (mkdir_p(cp->dir, err))
		return -1;
	if (cp->opt->resume &&
	    (mc_provenance_check(cp, err) || mc_csv_read(cp, err)))
		return -1;
	if (cp->opt->force)
		clear_replaced(cp);
	if (mc_provenance_write(cp, err) || mc_csv_write(cp, err))
		return -1;
	cp->csv = fopen(cp->csv_path, "a");
	if (!cp->csv)
		return nutate_error_set(err, "cannot write '%s': %s",
					cp->csv_path, strerror(errno));
	return 0;
}

/* The runs without a row on rank 0, known to every rank, into pending;
 * *np gets their number. */
static int share_pending(campaign *cp, uint64_t *pending, size_t *np,
			 nutate_error *err)
{
	const nt_mc_comm *c = cp->comm;
	unsigned char *have = calloc(cp->runs, 1);
	int failed = !have;
	if (failed)
		nutate_error_set(err, "out of memory for %zu runs", cp->runs);
	if (!failed && cp->rank == 0) {
		failed = start_files(cp, err) != 0;
		for (size_t i = 0; !failed && i < cp->runs; i++)
			have[i] = cp->lines[i] != NULL;
	}
	if (c->any(c->ctx, failed)) {
		if (!failed)
			nutate_error_set(err, "MPI rank 0 could not start the "
					 "campaign");
		free(have);
		return -1;
	}
	if (c->bcast(c->ctx, have, cp->runs)) {
		free(have);
		return nutate_error_set(err, "MPI broadcast failed");
	}
	*np = 0;
	for (size_t i = 0; i < cp->runs; i++)
		if (!have[i])
			pending[(*np)++] = i;
	free(have);
	return 0;
}

/* ---- the end ---- */

/* --linear: the sensitivity analysis of the campaign's config, its files
 * in DIR, its prediction into r.  0, or -1 with err. */
static int mc_linear(const campaign *cp, mc_results *r, nutate_error *err)
{
	if (!cp->opt->linear)
		return 0;
	nt_sens_options so = { .ctx = cp->ctx, .doc = cp->doc,
			       .config = cp->config, .output_dir = cp->dir,
			       .plot = cp->opt->plot, .log = cp->log,
			       .stop = cp->opt->stop };
	int rc = nt_sensitivity_run(&so, &r->lin, err);
	if (rc) {
		nutate_error_wrap(err, "--linear");
		return -1;
	}
	r->has_linear = 1;
	return 0;
}

/* Rank 0: mc.csv in run order, the summary, the plot.  NT_APP_OK,
 * NT_APP_FAILED when the campaign was interrupted or the nominal run
 * failed, NT_APP_UNWRITTEN with err. */
static int finish_files(campaign *cp, double wall, nutate_error *err)
{
	mc_results res = { 0 };
	fclose(cp->csv);
	cp->csv = NULL;
	int rc = mc_csv_write(cp, err) || mc_results_gather(cp, &res) ||
		 mc_linear(cp, &res, err);
	if (!rc && !res.n_ok)
		mc_remove_footprint(cp);
	if (rc || mc_write_summary(cp, &res, err) ||
	    (res.n_ok && (mc_write_footprint(cp, &res, err) ||
			  mc_write_histograms(cp, &res, err)))) {
		if (!err->msg[0])
			nutate_error_set(err, "out of memory");
		mc_results_free(&res);
		return NT_APP_UNWRITTEN;
	}
	mc_print_summary(cp, &res, wall);
	int plotted = 0;
	mc_remove_pictures(cp); /* of an earlier stage (a resumed one) */
	if (cp->opt->plot && res.n_ok)
		mc_plot(cp, &plotted);
	fprintf(cp->out, "wrote %s, %s/mc-summary.ini%s%s\n", cp->csv_path,
		cp->dir, res.n_ok ? ", footprint.gp, histograms.gp" : "",
		plotted ? " and their .svg and .png" : "");
	int status = 0;
	if (res.n_rows == cp->runs && mc_keep_runs(cp, &res, err)) {
		mc_results_free(&res);
		return NT_APP_UNWRITTEN;
	}
	if (res.n_rows < cp->runs) {
		fprintf(cp->log, "nutate: mc: interrupted: %zu of %zu runs are "
			"in %s; continue with %s\n", res.n_rows, cp->runs,
			cp->csv_path, nt_mc_option(cp->opt, "resume"));
		status = 1;
	}
	if (cp->opt->until && res.n_rows == cp->runs) {
		fprintf(cp->out, "until %s: %s at %zu runs ",
			cp->opt->until->text, cp->until_met ? "met" : "NOT met",
			cp->runs);
		if (isfinite(cp->until_rel))
			fprintf(cp->out, "(the interval's half width is %.3g %% "
				"of the value)\n", 100 * cp->until_rel);
		else /* no interval, or a value of 0 */
			fprintf(cp->out, "(the interval's width relative to the "
				"value is undefined: %zu ok impacts)\n",
				res.n_ok);
		if (!cp->until_met) {
			fprintf(cp->log, "nutate: mc: the target %s was not met "
				"within the %zu runs allowed (-n): fly more, or "
				"ask less\n", cp->opt->until->text, cp->runs);
			status = 1;
		}
	}
	if (cp->nominal.status != NT_OUTCOME_OK) {
		char text[sizeof cp->nominal.message + 40];
		nt_outcome_text(nt_outcome_name(cp->nominal.status),
				cp->nominal.message, text, sizeof text);
		fprintf(cp->log, "nutate: mc: the nominal run did not reach "
			"the ground: %s\n", text);
		status = 1;
	}
	mc_results_free(&res);
	return status;
}

static void campaign_free(campaign *cp)
{
	if (cp->csv)
		fclose(cp->csv);
	for (size_t i = 0; cp->lines && i < cp->runs; i++)
		free(cp->lines[i]);
	free(cp->lines);
	free(cp->dir), free(cp->csv_path), free(cp->header);
	nt_dispersion_free(&cp->disp);
	free(cp->provenance);
	nutate_model_free(cp->model);
	nutate_doc_free(cp->doc);
}

/* Set up, fly, write: the status of nt_mc_run on this rank. */
static int campaign_run(campaign *cp, nutate_error *err)
{
	const nt_mc_comm *c = cp->comm;
	int failed = setup(cp, err) != 0;
	/* The same config on every rank fails on every rank; a rank that
	 * cannot read it stops them all. */
	if (c->any(c->ctx, failed)) {
		if (!failed)
			nutate_error_set(err, "another MPI rank could not set "
					 "up the campaign");
		return NT_APP_REFUSED;
	}
	cp->lines = calloc(cp->runs, sizeof *cp->lines);
	uint64_t *pending = malloc(cp->runs * sizeof *pending);
	size_t np = 0;
	if (!cp->lines || !pending) {
		/* Every rank enters share_pending's collectives. */
		nutate_error_set(err, "out of memory for %zu runs", cp->runs);
		c->any(c->ctx, 1);
		free(pending);
		return NT_APP_REFUSED;
	}
	if (share_pending(cp, pending, &np, err)) {
		free(pending);
		return NT_APP_REFUSED;
	}
	cp->total = np;
	cp->done_before = cp->runs - np;
	cp->show = cp->opt->progress < 0 ? isatty(2) : cp->opt->progress;
	if (cp->rank == 0 && np)
		fprintf(cp->log, "nutate: mc: %zu runs to fly on %d x %u "
			"worker%s\n", np, cp->size, cp->workers,
			cp->workers == 1 ? "" : "s");
	cp->t0 = cp->last = mc_now();
	int rc = cp->opt->until ? mc_fly_until(cp, pending, np, err)
				: mc_fly_pending(cp, pending, np, err);
	double wall = mc_now() - cp->t0;
	free(pending);
	mc_show_progress(cp, 1);
	if (rc) /* rows lost or not written: the runs flew all the same */
		return NT_APP_UNWRITTEN;
	return cp->rank == 0 ? finish_files(cp, wall, err) : 0;
}

int nt_mc_run(const char *config, const nt_mc_options *opt,
	      nutate_error *err)
{
	campaign cp = { .opt = opt, .config = config, .ctx = opt->ctx,
			.comm = opt->comm ? opt->comm : &solo };
	cp.rank = cp.comm->rank;
	cp.size = cp.comm->size;
	cp.log = opt->log ? opt->log : stderr;
	cp.out = opt->out ? opt->out : stdout;
	cp.workers = opt->workers ? opt->workers
		     : cp.size > 1 ? 1 : nt_pool_default_workers();
	cp.dir = xstrdup(opt->output_dir ? opt->output_dir : DEFAULT_DIR);
	cp.csv_path = xprintf("%s/mc.csv", cp.dir);
	int status = campaign_run(&cp, err);
	if ((status == NT_APP_REFUSED || status == NT_APP_UNWRITTEN) &&
	    cp.rank > 0 && err->msg[0])
		fprintf(cp.log, "nutate: mc: MPI rank %d: %s\n", cp.rank,
			err->msg);
	/* Every rank leaves with rank 0's status. */
	int st = status;
	if (cp.comm->bcast(cp.comm->ctx, &st, sizeof st) == 0)
		status = st;
	campaign_free(&cp);
	return status;
}

/* ---- nutate check ---- */

int nt_mc_check(const nutate_model *m, size_t *n, nutate_error *err)
{
	nt_dispersion d;
	int rc = nt_dispersion_read(&d, nutate_model_doc(m),
				    nutate_model_context(m), err);
	*n = d.n;
	nt_dispersion_free(&d);
	return rc ? NT_EINVAL : 0;
}
