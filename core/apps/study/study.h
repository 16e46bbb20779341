/* study.h - `nutate study`: a grid of runs (cases x methods x step sizes
 * or tolerances) flown in parallel (batch.h), compared at the stop
 * altitude with a reference that nutate computes and refines until it is
 * converged, and written as CSV, Markdown and (with gnuplot) plots.
 * The study file format is in docs/study.md. */
#ifndef NUTATE_STUDY_H
#define NUTATE_STUDY_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include "nutate/nutate.h"
#include "apps.h" /* NT_APP_*: how a run ends */

/* How far one state is from another (both taken at the same altitude). */
typedef struct nt_state_error {
	double position, velocity;         /* |dP| m, |dV| m/s */
	double position_rel, velocity_rel; /* over |P_ref|, |V_ref| */
	double nose;     /* rad: angle between the body x axes */
	double attitude; /* rad: rotation angle between the attitudes
			    (the nose and the roll about it) */
	double rates;    /* rad/s: |omega - omega_ref| */
	double time;     /* s: t - t_ref */
} nt_state_error;

/* The canonical state of r carried, to first order, from r's altitude to
 * exactly `altitude` (events are located to a tolerance, 1e-6 ft by
 * default; this removes that residual from the comparisons).  *t is the
 * corrected time. */
void nt_state_at_altitude(const nutate_event *r, double altitude,
			  nt_canonical *c, double *t);

/* e = state a against the reference state ref, both moved to `altitude`
 * (pass NAN to compare them where they are). */
void nt_state_compare(const nutate_event *a, const nutate_event *ref,
		      double altitude, nt_state_error *e);

typedef struct nt_study_options {
	/* The plugins and declared sections every run is built with (the
	 * program's, with its log sink); required. */
	nutate_context *ctx;
	unsigned workers;       /* -j; 0: the online CPUs */
	const char *output_dir; /* -o; NULL: "study-out" */
	const char *const *cases; /* -c: only these cases (NULL: all) */
	size_t n_cases;
	const char *const *overrides; /* -s, applied to every run */
	size_t n_overrides;
	int plot;    /* run gnuplot on the scripts, when it is found */
	int resume;  /* take the runs DIR/study-runs.journal kept (an
			interrupted study's) instead of flying them again */
	int verbose; /* a line per run */
	int progress; /* without verbose: one line on log, rewritten as the
			 runs end ("[12/149 runs]"), for a terminal */
	FILE *log;   /* progress and notes; NULL: none */
	/* Polled; when set, no further run is started, the running ones are
	 * interrupted and nothing is written (returns 1).  May be NULL. */
	const volatile sig_atomic_t *stop;
} nt_study_options;

/* Run the study (or collection of studies) in `path`.  Returns NT_APP_OK
 * when every run completed or was found unstable and every reference
 * converged, NT_APP_FAILED when some run failed otherwise or a reference
 * did not converge (the files are written all the same) or the runs were
 * interrupted (no files), NT_APP_REFUSED with err for an error in the
 * study file (nothing flies), NT_APP_UNWRITTEN with err when the runs
 * flew but the results could not all be written (the journal keeps the
 * runs: --resume writes them without flying them again).  Every config
 * and overlay file is read once. */
int nt_study_run(const char *path, const nt_study_options *opt,
		 nutate_error *err);

/* Validate the study (or collection) in `path` completely without flying:
 * every section against its table, and every run, history and reference
 * built as a model with the study's settings (each distinct one once).
 * 0, or NT_EINVAL with err naming the file, line or run at fault. */
int nt_study_check(nutate_context *ctx, const char *path, nutate_error *err);

/* The sections of a study file and their keys, for `nutate describe`:
 * "study", "case.*", "method.*", "reference.*", "history.*", "thesis.*",
 * ended by an entry whose name is NULL.  They are sections of study
 * files, not of flight configs: no context declares them. */
const nutate_section_info *nt_study_sections(void);

/* The `nutate study` command (cmd_study.c): argv after "study". */
int nt_cmd_study(int argc, char **argv);

#endif
