/* nutate/apps.h - the applications of the nutate program as a library:
 * libnutate-apps.so.0 (docs/embedding.md, docs/python.md).
 *
 * libnutate-apps is built from the sources of the applications that the
 * `nutate` program links (core/apps), on libnutate, and exports these
 * functions alone.  It prints nothing unless given a FILE to print to:
 * a campaign's results are its files.
 *
 *   nutate_context *ctx;                   (nutate_context_new, then:)
 *   nutate_apps_declare(ctx, &err);
 *   nutate_mc_options o = { .runs = 50, .jobs = 1, .output_dir = "mc-out" };
 *   int rc = nutate_mc_run(ctx, "configs/mc/steep-low.ini", &o, &err);
 */
#ifndef NUTATE_APPS_PUBLIC_H
#define NUTATE_APPS_PUBLIC_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include "nutate/nutate.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NUTATE_APPS_API __attribute__((visibility("default")))

/* Declare to ctx the sections the applications read in a config
 * ([dispersion] and [dispersion.NAME]), as the nutate program does:
 * needed before nutate_mc_run, or before building a model of an mc
 * config.  A section ctx already declares is left as it is.  0, or
 * NT_EINVAL with err (no context, or a section it cannot declare). */
NUTATE_APPS_API int nutate_apps_declare(nutate_context *ctx,
					nutate_error *err);

/* A campaign, as `nutate mc CONFIG -n RUNS -j JOBS -o DIR -s ...
 * --no-plot` runs it.  Zero-initialise, then set what you need. */
typedef struct nutate_mc_options {
	size_t runs;            /* -n; 0: the config's [dispersion] runs */
	unsigned jobs;          /* -j: worker processes, forked after the
				   model is built; 0 or 1: every run in the
				   calling process */
	const char *output_dir; /* -o: where mc.csv, mc-summary.ini and the
				   footprint files go; required (created;
				   a campaign already there is refused,
				   unless resume or force) */
	const char *const *overrides; /* -s section.key=value, for every
					 run (dispersion.seed=N changes
					 the seed) */
	size_t n_overrides;
	FILE *log;  /* the notes `nutate mc` prints on stderr; NULL: none */
	FILE *out;  /* the summary it prints on stdout; NULL: none */
	/* Polled by the campaign (a signal handler sets it): the runs in
	 * flight stop, the rows so far are written, and nutate_mc_run
	 * returns 1.  NULL: never. */
	const volatile sig_atomic_t *stop;
	int resume; /* --resume: keep the rows of output_dir/mc.csv and fly
		       the other runs (the same config, overrides and seed) */
	int force;  /* --force: replace a campaign found in output_dir */
} nutate_mc_options;

/* Run the Monte Carlo campaign of config (docs/monte-carlo.md) on ctx
 * (its plugins and log; nutate_apps_declare first).  The files are
 * exactly those of `nutate mc` for the same config, runs and overrides,
 * whatever jobs.  Returns 0 when every run has its row and the nominal
 * run reached the ground; 1 when the campaign was stopped or the nominal
 * run failed (the files hold the runs flown); 2 with err (the message
 * `nutate mc` prints after "nutate: "), before anything flies, for an
 * error in the config, its [dispersion], the options or the directory;
 * 3 with err when the runs flew but their files could not all be
 * written (a full disk: mc.csv keeps its complete rows, and a resume
 * goes on from them). */
NUTATE_APPS_API int nutate_mc_run(nutate_context *ctx, const char *config,
				  const nutate_mc_options *opt,
				  nutate_error *err);

#ifdef __cplusplus
}
#endif

#endif
