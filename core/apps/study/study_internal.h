/* study_internal.h - what the files of `nutate study` share (study.h is
 * what the rest of the program sees):
 *
 *   study_file.c  the study file: its parameter tables, reading and
 *                 checking it, collections (include)
 *   plan.c        the plan: every run, history and reference level as a
 *                 document, built from configs read once
 *   fly.c         flying the plan on the batch, the reference refinement
 *   compare.c     states compared at the stop altitude, the ratios
 *   tables_csv.c  NAME.csv and NAME-reference.csv
 *   tables_md.c   NAME.md and index.md
 *   plots.c       NAME.dat and NAME.gp
 *   histories.c   NAME-histories.dat
 *   study.c       nt_study_run: the above in order
 *   check.c       nt_study_check: a study file validated without flying */
#ifndef NUTATE_STUDY_INTERNAL_H
#define NUTATE_STUDY_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "batch.h"
#include "nutate/nutate.h"
#include "strlist.h"
#include "study.h"

#define FT 0.3048
#define DEG (180 / M_PI)
#define MAX_LEVELS 24
#define FIRST_ROUND_LEVELS 4
#define LATER_ROUND_LEVELS 2
#define REPEAT_BUDGET 0.05 /* s of CPU per timed run, at most */

/* ---- the study file (study_file.c) ---- */

typedef struct value {
	char *text;    /* as written, "1/16"; "" when the method has no sweep */
	char *setting; /* what the sweep key is set to: "1/16 s" */
	double number; /* the number as written (1/16), for plots */
} value;

typedef struct scase {
	char *name, *label, *config, *thesis;
} scase;

typedef struct method {
	char *name, *label, *config, *overlay, *sweep;
	strlist set;
	strlist sweep_sets; /* per value: "SWEEP=SETTING", at the values line */
	value *values;
	size_t n_values;
} method;

typedef struct refspec {
	char *name, *label, *config, *overlay, *refine, *unit;
	char *refine_file; /* where refine = was written, for messages */
	int refine_line;
	strlist set;
	double start, factor; /* in the numbers of `unit` */
	double pos_tol, vel_tol, att_tol; /* SI; 0: not checked */
	unsigned max_levels;
} refspec;

typedef struct run {
	size_t c, m, v, spec;
	int have_err;
	nt_state_error e;
	int have_terr;      /* against the thesis' own reference */
	nt_state_error te;
} run;

/* A [history.NAME]: one flight per case with its trajectory written, for
 * the plots of altitude, angle of attack, amplitudes and phases. */
typedef struct history {
	char *name, *label, *config, *overlay;
	strlist set;
	size_t *spec;  /* per case */
	int *block;    /* per case: its index in NAME-histories.dat, or -1 */
} history;

/* [study] ratio = METHOD BASELINE: METHOD's evaluations against those the
 * swept BASELINE needs for the same position error. */
typedef struct ratio_spec {
	size_t m, base;
} ratio_spec;

typedef struct study {
	char *path, *dir, *name, *title, *doc, *sweep_label, *stop_text;
	double stop; /* m */
	unsigned repeat;
	strlist set, ref_order, includes;
	strlist stop_set; /* "simulation.stop_altitude=...", at its line */
	char *cross_check;
	scase *cases;
	size_t n_cases;
	method *methods;
	size_t n_methods;
	refspec *refs;
	size_t n_refs;
	const refspec *ref_used, *check_used;
	size_t *main_task, *check_task; /* per case; SIZE_MAX: none */
	run *runs;
	size_t n_runs;
	history *hists;
	size_t n_hists;
	ratio_spec *ratios;
	size_t n_ratios;
	int tref_m, tref_v; /* thesis_reference: method and value; -1: none */
	nutate_doc *file;   /* the study file, kept for the [thesis.*] values */
	char *from; /* the include line that names it, "FILE:LINE: [study]
		       include NAME"; NULL for the command line's */
} study;

/* ---- one invocation: the studies and what they fly (plan.c) ---- */

/* A config or overlay file, read once for every run that names it. */
typedef struct config_file {
	char *path;
	nutate_doc *doc; /* NULL when it could not be read: */
	char *error;     /* why */
} config_file;

/* One flight to make: a run, a history or a reference level. */
typedef struct spec {
	nutate_doc *doc;  /* NULL when the run cannot even be attempted: */
	char *error;      /* why */
	char *output_dir; /* histories: where the trajectory goes */
	char *what;       /* for progress lines */
	unsigned repeat;
} spec;

/* A reference of one case: its refinement levels so far. */
typedef struct task {
	char *key; /* what makes two studies' references the same one */
	study *st;
	size_t c;
	const refspec *ref;
	size_t spec[MAX_LEVELS];
	size_t n_levels;
	int done, converged, best; /* best: the level used, -1: none */
	int unchanged; /* levels best - 1 and best flew the same run: the
			  refined key changes nothing, nothing converged */
	int have_diff;
	nt_state_error diff; /* between levels best - 1 and best */
} task;

/* The runs finished so far, kept in DIR (journal.c). */
typedef struct study_journal {
	char *path;
	FILE *f;               /* appended as runs end; NULL: none kept */
	char **keys;           /* the runs found there (--resume) */
	nt_batch_record **recs;
	size_t n;
	int failed;            /* errno of the first write that failed */
} study_journal;

typedef struct session {
	nutate_context *ctx;
	const char *const *overrides; /* -s, applied to every run */
	size_t n_overrides;
	const char *const *cases; /* -c; none: every case */
	size_t n_cases;
	int verbose;
	int progress;    /* the one rewritten line (nt_study_options) */
	FILE *log;       /* NULL: no notes */
	int check_only;  /* planned to be built, not flown: no directory
			    for the histories' trajectories */
	study **st;
	size_t n_st;
	task *tasks;
	size_t n_tasks;
	spec *specs;
	size_t n_specs;
	config_file *files;
	size_t n_files;
	nt_batch_record *recs; /* one per spec */
	size_t n_flown;
	const size_t *map; /* during a batch: job index -> spec */
	size_t n_before, n_batch; /* its progress lines: already counted,
				     in all */
	int failed;
	study_journal journal;
	size_t n_reused;  /* runs taken from the journal, not flown */
	const char *outdir;
	char *tmpdir; /* the histories' trajectories, removed at the end */
} session;

/* journal.c */
/* What identifies run i for the journal (malloc'ed), or NULL for a run
 * it does not keep (one that cannot be built, or leaves files). */
char *study_run_key(const session *x, size_t i);
/* DIR's journal: with resume, the runs it holds are read first; then it
 * is written afresh with them, and the runs that end are appended. */
int study_journal_open(study_journal *j, const char *dir, int resume,
		       FILE *log, nutate_error *err);
/* The record of the run with key, or NULL. */
const nt_batch_record *study_journal_find(const study_journal *j,
					  const char *key);
void study_journal_add(study_journal *j, const char *key,
		       const nt_batch_record *r);
void study_journal_close(study_journal *j);

/* study_file.c */
/* Read the study (or collection of studies) in path and every file it
 * includes into x->st; -1 with err for an error in one of them. */
int study_load_all(session *x, const char *path, nutate_error *err);
void study_free(study *st);
/* The study directory joined with a path template; {case} is replaced. */
char *study_resolve(const study *st, const char *tmpl, const char *case_name);
/* The value of [thesis.CASE.METHOD] key for value index vi, or NULL. */
const char *study_thesis_value(const study *st, size_t ci, size_t mi, size_t vi,
			       const char *key, char *buf, size_t len);
int study_has_thesis(const study *st, size_t ci, const char *key);
/* "1/2048" for a unit fraction, %g otherwise. */
char *study_number_text(double v);

/* study_sections.c: the tables of [study] and [reference.NAME], and
 * every section of d checked against its table (unknown sections, keys,
 * values). */
extern const nt_param study_params[], study_ref_params[];
/* The keys that may be given several times, each entry one value
 * (NULL-terminated, for nutate_doc_join_continuations). */
extern const char *const study_list_keys[];
int study_check_file(const nutate_doc *d, nutate_error *err);

/* plan.c */
/* 0 when each -c names a case of one of the studies at least; else 2
 * with err naming it (a misspelt case is not left out silently). */
int study_check_case_args(const session *x, const char *path,
			  nutate_error *err);
/* Keep the selected cases of st and add its runs, histories and
 * references (their levels are added by study_plan_first and fly.c). */
void study_plan(session *x, study *st);
/* One more refinement level of t. */
void study_plan_level(session *x, task *t);
/* The first round of every reference's levels (the first that
 * study_fly flies), so that their models are built, and refused, with
 * the runs' before anything is flown. */
void study_plan_first(session *x);
double study_level_value(const refspec *r, size_t level);
char *study_level_text(const refspec *r, size_t level);
void study_session_free(session *x);
/* A note in the log (nothing when there is none). */
void study_note(const session *x, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* fly.c */
/* Fly every spec and refine every reference until it converged or ran
 * out of levels; -1 with err when the batch could not run. */
int study_fly(session *x, const nt_batch_options *base, nutate_error *err);
const nt_batch_record *study_rec(const session *x, size_t spec);
/* Completed at the stop altitude. */
int study_rec_ok(const nt_batch_record *r);
const task *study_main_task(const session *x, const study *st, size_t ci);
/* The record of the level a reference uses, or NULL. */
const nt_batch_record *study_ref_rec(const session *x, const task *t);

/* compare.c */
void study_compute_errors(session *x, study *st);
typedef struct ratio_result {
	int ok;
	const run *m;    /* the method's run */
	double n_base;   /* the baseline's evaluations at m's position error */
	const char *how;
} ratio_result;
void study_compute_ratio(const session *x, const study *st, size_t ci,
			 const ratio_spec *rs, ratio_result *out);
const run *study_find_run(const study *st, size_t ci, size_t mi,
			  const char *vtext);
void study_count_runs(const session *x, const study *st, size_t *unstable,
		      size_t *failed);
/* "ok", "error", "no stop", "unstable", ... for a table. */
const char *study_status_text(const nt_batch_record *r);
int study_step_swept(const method *m);

/* tables_csv.c */
int study_write_csv(const session *x, const study *st, const char *path,
		    nutate_error *err);
int study_write_ref_csv(const session *x, const study *st, const char *path,
			nutate_error *err);

/* tables_md.c */
int study_write_md(const session *x, const study *st, const char *path,
		   int plotted, nutate_error *err);
int study_write_index(const session *x, const char *path, const char *title,
		      nutate_error *err);

/* plots.c */
int study_write_plot(const session *x, const study *st, const char *dir,
		     nutate_error *err);

/* histories.c */
int study_write_histories(session *x, study *st, nutate_error *err);
/* The [output] columns a history flight writes, by name (histories.c). */
extern const char study_history_columns[];

/* Build (and free) the model of every distinct document x plans, as
 * `nutate check` does: 0, or NT_EINVAL with the first run's message.
 * `nutate study` runs it before any flight, so that a study file whose
 * settings no model accepts is an error of the file, not failed runs. */
int study_build_all(const session *x, nutate_error *err);

#endif
