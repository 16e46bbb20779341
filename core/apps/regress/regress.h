/* regress.h - `nutate regress`: the cross product of a manifest's axes
 * (cases, formulation instances, atmosphere, aero and policy plugins with
 * their parameters), flown in parallel (batch.h) and compared quantity by
 * quantity with baselines stored as small INI files, one per combination.
 * The manifest and baseline formats are in docs/regression.md.
 *
 * Each combination's config is a document built from the manifest's
 * (read once), and flown with the caller's context: no flight reads a
 * config file or opens a plugin.  The files are in this directory:
 * manifest.c reads the manifest, combinations.c makes the combinations
 * and their configs, baseline.c reads, writes and compares baselines,
 * report.c prints the table, sections.c holds the parameter tables of
 * both formats, and regress.c runs the whole. */
#ifndef NUTATE_REGRESS_H
#define NUTATE_REGRESS_H

#include <signal.h>
#include <stddef.h>
#include <stdio.h>

#include "nutate/nutate.h"
#include "apps.h" /* NT_APP_*: how a run ends */

/* How a combination compares with its baseline. */
typedef enum nt_regress_status {
	NT_REGRESS_PASS = 0, /* every quantity within its tolerance */
	NT_REGRESS_DRIFT,    /* some quantity (or the set of events, or the
				run's status) differs from the baseline */
	NT_REGRESS_NEW,      /* no baseline */
	NT_REGRESS_UNSTABLE, /* the run was stopped as numerically unstable */
	NT_REGRESS_ERROR,    /* the combination did not load or fly, or its
				baseline cannot be read */
} nt_regress_status;

const char *nt_regress_status_name(nt_regress_status s);

typedef struct nt_regress_options {
	nutate_context *ctx;       /* the plugins every combination is built
				      with, and their log; required */
	const volatile sig_atomic_t *stop; /* polled: once set, no further
				      combination is flown and those flying
				      are interrupted (errors); NULL: never */
	unsigned workers;          /* -j; 0: the online CPUs */
	int update;                /* 1: --update (write the baselines of
				      every combination that is not pass);
				      2: --update-all (rewrite every one that
				      flew) */
	const char *baselines;     /* --baselines DIR instead of the
				      manifest's (NULL: the manifest's) */
	const char *const *only;   /* -c GLOB: only combinations whose name
				      matches one of these */
	size_t n_only;
	const char *const *overrides; /* -s, applied to every run, last */
	size_t n_overrides;
	int list;                  /* --list: print the names, fly nothing */
	const char *show;          /* --config NAME: print its config */
	int verbose;               /* -v: every quantity of every run */
	FILE *out;                 /* the table; NULL: stdout */
	FILE *log;                 /* notes and progress; NULL: stderr */
} nt_regress_options;

/* What one invocation found. */
typedef struct nt_regress_counts {
	size_t combinations; /* flown (after exclusions and -c) */
	size_t excluded;     /* by the manifest's exclusions */
	size_t pass, drift, fresh, unstable, error;
	size_t unstable_expected; /* of `unstable`: as their baselines say */
	size_t written;           /* baselines written by --update */
	double wall;              /* s, of the batch */
} nt_regress_counts;

/* Run the manifest at `path`.  Returns NT_APP_OK when every combination
 * passed or is unstable as its baseline records (with --update: when
 * every combination flew), NT_APP_FAILED when any drifted, is new, is
 * unexpectedly unstable or failed, NT_APP_REFUSED with err (nothing
 * flies) for an error in the manifest, an unknown --config name, no
 * combination to fly, or no context, and NT_APP_UNWRITTEN with err when
 * --update could not write a baseline (its reason on the log).  counts
 * may be NULL. */
int nt_regress_run(const char *path, const nt_regress_options *opt,
		   nt_regress_counts *counts, nutate_error *err);

/* Validate the manifest at path without flying: the manifest itself,
 * every combination's config (each builds a model in ctx, which is then
 * freed), and the baselines that exist of them.  0, or NT_EINVAL with
 * err naming the file and line (and the combination).  A valid manifest
 * gets on log (NULL: stderr) the notes nt_regress_run() would print:
 * value sections never flown, exclusions and tolerances' matches that
 * match nothing, baselines that name no combination. */
int nt_regress_check(nutate_context *ctx, const char *path, FILE *log,
		     nutate_error *err);

/* The sections of a manifest and of a baseline as parameter tables, for
 * `nutate describe`: [regress], [axis.*], the reserved keys of a value
 * (AXIS.*), [tolerance], [tolerance.*]; [run], [impact], [final],
 * [event.*], [cost].  Ended by an entry whose name is NULL.  They are
 * sections of regress files, not of configs: never declared to a
 * context. */
const nutate_section_info *nt_regress_sections(void);


#endif
