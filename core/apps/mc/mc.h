/* mc.h - `nutate mc`: Monte Carlo dispersion campaigns (docs/monte-carlo.md).
 *
 * A campaign is a config with a [dispersion] section (dispersion.h) and a
 * number of runs N.  The nominal model is built once per process from the
 * config; run i sets run i's drawn values on it (nutate_model_set_reals,
 * no text parsed) and flies it; the nominal run flies it undispersed.
 * The runs are flown on the worker pool (pool.h), forked once after the
 * model is built, on J worker processes (-j 1: in the calling process)
 * and, in an MPI build, split across the ranks (mc_mpi.c).  Rank 0
 * writes, in DIR:
 *
 *   mc.csv          one row per run, in run order: the drawn inputs, the
 *                   impact point, time, speed, status
 *   mc-summary.ini  the statistics: impact mean and covariance, CEP50 and
 *                   CEP90 about the mean and about the nominal impact,
 *                   the 3-sigma footprint ellipse, counts by status
 *   footprint.dat, footprint.gp (and footprint.svg when gnuplot is found)
 *
 * Every file depends only on the config, the seed and N: not on J, on the
 * number of ranks, or on whether the campaign was resumed.
 *
 * The files of the application: mc.c (the campaign from start to end),
 * mc_runs.c (flying the runs, in rounds), mc_track.c (the ground track),
 * mc_csv.c (mc.csv), mc_stats.c and mc_summary.c (the statistics and
 * mc-summary.ini), mc_plot.c (the footprint plot), campaign.h (what they
 * share). */
#ifndef NUTATE_MC_H
#define NUTATE_MC_H

#include <signal.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "nutate/nutate.h"
#include "apps.h" /* NT_APP_*: how a run ends */
#include "dispersion.h"
#include "outcome.h"

/* One run's result: fixed-size and pointer-free, so it can cross a pipe or
 * an MPI message.  status is how the run ended (outcome.h), as mc.csv's
 * status column writes it: ok, unstable, failed, error (the drawn values
 * were refused, e.g. out of their range), no-impact; interrupted is never
 * written (a resumed campaign flies the run again). */
typedef struct nt_mc_row {
	uint64_t run;
	int32_t status;                   /* nt_outcome */
	int32_t pad_;
	double time, latitude, longitude; /* s, rad */
	double downrange, crossrange;     /* m, along and across the nominal
					     ground track */
	double speed;                     /* m/s, earth-relative */
	uint64_t rhs_evaluations;
	double cpu_time;                  /* s, of the flight alone (printed,
					     never written: it varies) */
	char message[240];
	double inputs[NT_DISPERSION_MAX]; /* the drawn values, in their
					     units, as mc.csv writes them */
} nt_mc_row;

/* How the ranks of a distributed campaign talk (mc_mpi.c fills it).  Every
 * call is collective. */
typedef struct nt_mc_comm {
	int rank, size;
	void *ctx;
	/* buf[0..bytes) from rank 0 to every rank. */
	int (*bcast)(void *ctx, void *buf, size_t bytes);
	/* Rank r's `bytes` (counts[r] of them) into all on rank 0, in rank
	 * order. */
	int (*gather)(void *ctx, const void *mine, size_t bytes, void *all,
		      const size_t *counts);
	/* The logical or of flag over the ranks, on every rank. */
	int (*any)(void *ctx, int flag);
} nt_mc_comm;

/* --keep: the runs whose trajectories a campaign keeps. */
#define NT_MC_KEEP_MAX 1000
typedef enum nt_mc_keep_by {
	NT_KEEP_LISTED, NT_KEEP_DOWNRANGE, NT_KEEP_CROSSRANGE, NT_KEEP_TIME,
	NT_KEEP_SPEED, NT_KEEP_MISS
} nt_mc_keep_by;
typedef struct nt_mc_keep {
	nt_mc_keep_by by; /* LISTED: runs[0..n); else the n worst by it */
	size_t n;
	uint64_t runs[NT_MC_KEEP_MAX];
} nt_mc_keep;

/* "3,17,250" (runs of mc.csv) or "worst N QUANTITY", QUANTITY one of
 * downrange, crossrange, time, speed (farthest from the campaign's mean)
 * or miss (farthest from the nominal impact): 0, or NT_EINVAL with err. */
int nt_mc_keep_parse(const char *spec, nt_mc_keep *keep, nutate_error *err);

/* --until: fly until the 95 % interval of a statistic (NT_MC_INTERVALS'
 * order) is within rel of its value. */
typedef struct nt_mc_until {
	int stat;
	double rel;      /* 0.01: 1 % */
	char text[64];   /* "cep90 rel 1 %" */
} nt_mc_until;

/* "STAT rel P%", STAT one of cep50, cep90, semi_major, semi_minor,
 * mean_downrange, mean_crossrange: 0, or NT_EINVAL with err. */
int nt_mc_until_parse(const char *spec, nt_mc_until *until,
		      nutate_error *err);

typedef struct nt_mc_options {
	/* The plugins, the log sink and the declared [dispersion] sections
	 * (the program's context); required. */
	nutate_context *ctx;
	size_t runs;            /* -n; 0: [dispersion] runs */
	unsigned workers;       /* -j; 0: the online CPUs (1 per MPI rank) */
	const char *output_dir; /* -o; NULL: "mc-out" */
	const char *const *overrides; /* -s, applied to every run */
	size_t n_overrides;
	int resume;   /* keep the rows of DIR/mc.csv, fly the other runs */
	int force;    /* replace a campaign found in DIR (else refused) */
	int plot;     /* run gnuplot on footprint.gp when it is found */
	int progress; /* the progress line: -1 when stderr is a terminal */
	size_t chunk; /* runs per round per rank; 0: 1024 */
	FILE *log;    /* notes and progress; NULL: stderr */
	FILE *out;    /* the printed summary; NULL: stdout */
	const nt_mc_comm *comm; /* NULL: this process alone */
	/* Polled by the campaign and its flights (the caller's signal
	 * handler sets it): the runs in flight stop, the rows so far are
	 * written, and nt_mc_run returns 1.  NULL: never. */
	const volatile sig_atomic_t *stop;
	/* 1: build every run's model afresh from the config with the drawn
	 * values as text overrides ("section.key=VALUE UNIT"), instead of
	 * setting them on one model: the same rows, far slower (tests). */
	int text_overrides;
	/* Runs flown again after the campaign with their trajectories, into
	 * DIR/runs/run-I; NULL: none. */
	const nt_mc_keep *keep;
	/* Fly in steps until this target is met, the runs (-n) the most;
	 * NULL: all the runs. */
	const nt_mc_until *until;
	/* 1: also run `nutate sensitivity` on the campaign's config (4N + 1
	 * flights) and show its linear prediction beside the campaign's
	 * figures: [linear] of mc-summary.ini, the footprint's dashed
	 * ellipse, its files in DIR */
	int linear;
	/* 1: called through nutate/apps.h, whose callers set the fields of
	 * nutate_mc_options, not the program's options: messages name
	 * those */
	int api;
} nt_mc_options;

/* How a message names option `name` ("resume", "force", "output",
 * "set") to the caller: the program's "--resume", or through
 * nutate/apps.h the field ("resume", "another output directory"). */
const char *nt_mc_option(const nt_mc_options *o, const char *name);

/* Run the campaign of `config`.  Returns NT_APP_OK when every run has
 * its row (failed runs are rows too) and the nominal run reached the
 * ground, NT_APP_FAILED when the campaign was interrupted or the nominal
 * run failed (the files are written for the runs that were flown),
 * NT_APP_REFUSED with err, before anything flies, for an error in the
 * config, its [dispersion], the arguments or the directory, and
 * NT_APP_UNWRITTEN with err when the runs flew but their files could not
 * all be written (mc.csv keeps the complete rows). */
int nt_mc_run(const char *config, const nt_mc_options *opt,
	      nutate_error *err);

/* ---- statistics (mc-summary.ini) ---- */

typedef struct nt_mc_stats {
	size_t n;
	double mean[2];    /* downrange, crossrange */
	double cov[3];     /* xx, xy, yy: the sample covariance (n - 1) */
	double sigma[2], correlation;
	double cep50_mean, cep90_mean;       /* radial quantiles about the mean */
	int has_nominal;
	double cep50_nominal, cep90_nominal; /* ... about the nominal point */
	double k;          /* the ellipse's size in sigmas (3) */
	double semi_major, semi_minor;       /* k sqrt(eigenvalues) */
	double orientation; /* rad, of the major axis, from +x towards +y,
			       in (-pi/2, pi/2] */
	double inside;     /* fraction of the points inside the ellipse */
} nt_mc_stats;

/* 95 % bootstrap intervals of a footprint's statistics, in this order:
 * the mean downrange and crossrange, CEP50 and CEP90 about the mean, the
 * 3-sigma ellipse's semi-axes. */
enum { NT_MC_INTERVALS = 6, NT_MC_RESAMPLES = 400 };
typedef struct nt_mc_intervals {
	int resamples;
	double lo[NT_MC_INTERVALS], hi[NT_MC_INTERVALS]; /* NaN: undefined */
} nt_mc_intervals;

/* The intervals of the impacts (x, y)[0..n) by `resamples` resamples
 * (each a function of seed and its number): 0, or -1 out of memory.
 * Fewer than 2 impacts leave them NaN. */
int nt_mc_bootstrap(const double *x, const double *y, size_t n,
		    uint64_t seed, int resamples, nt_mc_intervals *ci);

/* Where a resample's squared radii of CEP50 and CEP90 about its mean
 * are expected (the impacts' length unit squared): the order statistics
 * of all the impacts some ranks either side of the quantiles' (see
 * mc_stats.c).  A resample whose quantiles lie inside is selected among
 * the radii inside alone; one whose quantiles do not, among all: the
 * numbers are the same either way, only the time differs. */
typedef struct nt_mc_windows {
	double lo[2], hi[2]; /* [0]: the median's, [1]: the 90 % point's */
} nt_mc_windows;

/* The windows of the impacts (x, y)[0..n) (n > 0), with n doubles of
 * scratch. */
void nt_mc_interval_windows(const double *x, const double *y, size_t n,
			    double *scratch, nt_mc_windows *w);

/* The statistics the intervals are of, in their order, of the impacts
 * (x, y)[0..n) (n > 1), with 2n doubles of scratch and the windows (or
 * NULL) of nt_mc_interval_windows: the numbers nt_mc_statistics gives
 * them (k = 3), bit for bit, without the rest. */
void nt_mc_interval_statistics(const double *x, const double *y, size_t n,
			       double *scratch, const nt_mc_windows *win,
			       double w[NT_MC_INTERVALS]);

/* The q-quantile of v[0..n) (linear between order statistics: h =
 * (n - 1) q, as R's type 7), by selection: v is reordered. */
double nt_mc_quantile(double *v, size_t n, double q);

/* The mean of n values (NaN for none); exactly the value when they are
 * all one, so that a spread about it is exactly 0. */
double nt_mc_mean(const double *v, size_t n);

/* Statistics of the points (x[i], y[i]); nominal may be NULL.  n >= 2
 * for the covariance and ellipse (else they are NAN).  Returns -1 when
 * out of memory. */
int nt_mc_statistics(const double *x, const double *y, size_t n,
		     const double *nominal, double k, nt_mc_stats *s);

/* ---- MPI launchers (mc_launcher.c, in every build) ---- */

/* How many ranks an MPI launcher (mpirun, mpiexec, srun with PMI/PMIx)
 * started, as the environment it gives them says: 0 when none started
 * this process, 1 when its size variable says one rank, and 2 for more
 * than one -- also when it names this rank without saying how many, as
 * more than one cannot be ruled out. */
int nt_mc_launched_ranks(void);

/* ---- MPI (mc_mpi.c, built with meson -Dmpi=true only) ---- */

/* MPI_Init, and c for MPI_COMM_WORLD. */
int nt_mc_mpi_start(nt_mc_comm *c, nutate_error *err);
/* MPI_Finalize. */
void nt_mc_mpi_end(nt_mc_comm *c);

/* The [dispersion] sections of a built model checked as `nutate mc`
 * reads them (`nutate check`), against the tables of its context's
 * plugins; *n gets the number of dispersed values. */
int nt_mc_check(const nutate_model *m, size_t *n, nutate_error *err);

/* The overrides that make run `run` of the campaign of doc (its
 * [dispersion]) a plain run: "section.key=VALUE UNIT", one per dispersed
 * key (a vector's components joined), as mc.csv's values apply them;
 * NUL-separated in *text (the caller frees it), *n of them.  NT_EINVAL
 * with err for a bad or missing [dispersion]. */
int nt_mc_run_overrides(const nutate_doc *doc, nutate_context *ctx,
			uint64_t run, char **text, size_t *n,
			nutate_error *err);

/* The `nutate mc` command (cmd_mc.c): argv after "mc". */
int nt_cmd_mc(int argc, char **argv);

#endif
