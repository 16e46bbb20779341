/* campaign.h - what the files of `nutate mc` share (see mc.h): the state
 * of one campaign on one rank, and the functions each file offers the
 * others. */
#ifndef NUTATE_CAMPAIGN_H
#define NUTATE_CAMPAIGN_H

#include <signal.h>
#include <stdio.h>

#include "dispersion.h"
#include "sensitivity.h"
#include "mc.h"

/* The columns of an mc.csv row after the status: time, latitude,
 * longitude, downrange, crossrange, speed. */
#define N_OUT 6

/* The nominal ground track (mc_track.c): the great circle through the
 * point under the nominal initial position, along the horizontal part of
 * the nominal earth-relative initial velocity (along the azimuth when
 * that velocity is vertical). */
typedef struct mc_track {
	double up[3], along[3], across[3];
	double radius;
} mc_track;

typedef struct campaign {
	const nt_mc_options *opt;
	const char *config;
	const nt_mc_comm *comm;
	int rank, size;
	FILE *log, *out;
	nutate_context *ctx; /* the caller's */
	nutate_doc *doc;     /* the config with -s: what every run flies */
	nutate_model *model; /* built once from doc; run values are set on
				it between flights */
	char *provenance;    /* the nominal model's, taken before any run's
				values are set (NULL when out of memory) */
	nt_dispersion disp;
	mc_track trk;
	int imperial;
	size_t runs;
	unsigned workers;
	char *dir, *csv_path, *header;
	char **lines; /* rank 0: run i's row with its newline */
	FILE *csv;
	nt_mc_row nominal;
	/* progress */
	int show;
	double t0, last;
	size_t received;          /* rows flown on this rank so far */
	size_t total, done_before; /* runs to fly, runs resumed */
	size_t flown;      /* rows written in this session (all ranks) */
	/* --until: whether the target was met, the interval's half width
	 * over the value at the last step */
	int until_met;
	double until_rel;
	double flight_cpu; /* their flights' CPU time, s */
} campaign;

/* ---- mc_track.c ---- */

/* The track of the model's nominal initial state. */
int mc_track_init(mc_track *k, const nutate_model *m, nutate_error *err);
/* An impact's distances along and across the track (m). */
void mc_track_point(const mc_track *k, const nutate_event *impact,
		    double *down, double *cross);

/* ---- mc_runs.c ---- */

/* The nominal run, flown on the campaign's model before any run's values
 * are set, into cp->nominal. */
void mc_fly_nominal(campaign *cp);
/* Fly this rank's share of pending[0..np) in rounds of --chunk runs per
 * rank; rank 0 appends each round's rows to mc.csv.  0, or -1 with err
 * when the rows could not be gathered or written. */
int mc_fly_pending(campaign *cp, const uint64_t *pending, size_t np,
		   nutate_error *err);
/* Run `run` (its drawn values vals) as a model of its own: the
 * campaign's document with the values as text overrides.  0, or
 * NT_EINVAL with err. */
int mc_model_of_run(const campaign *cp, uint64_t run, const double *vals,
		    nutate_model **m, nutate_error *err);
/* Seconds on the monotonic clock. */
double mc_now(void);
/* --until: fly pending[0..np) step by step until the target is met, then
 * end the campaign at that step (cp->runs); mc_until.c.  0, or -1 with
 * err. */
int mc_fly_until(campaign *cp, const uint64_t *pending, size_t np,
		 nutate_error *err);
/* The progress line on rank 0 (final: clear it). */
void mc_show_progress(campaign *cp, int final);
/* Whether the caller asked the campaign to stop. */
int mc_stop_asked(const campaign *cp);

/* ---- mc_csv.c ---- */

/* A number as mc.csv writes it: the decimals of each column ("%.*f"). */
extern const int mc_out_decimals[N_OUT];
/* "ft" or "m", following [output] units. */
const char *mc_len_unit(const campaign *cp);
/* The row's numbers in the units mc.csv writes them in. */
void mc_out_values(const campaign *cp, const nt_mc_row *r, double v[N_OUT]);
/* v written with column k's decimals and read back. */
double mc_as_written(double v, int k);
/* msg as one CSV field (malloc'ed): its CR and LF made blanks (a row
 * is one line), then nutate_quote_csv (quoted when it holds a comma, a
 * quote or a blank at an end). */
char *mc_csv_cell(const char *msg);
/* The header line, into cp->header. */
void mc_csv_header(campaign *cp);
/* Row r as an mc.csv line with its newline (malloc'ed). */
char *mc_csv_row(const campaign *cp, const nt_mc_row *r);
/* The status and numbers of an mc.csv line (the fields after the
 * inputs); -1 when it is not a row exactly as mc_csv_row writes it
 * (a number not finite or not in its format, a missing or extra
 * column, a message cell badly quoted or not ending the line). */
int mc_csv_parse(const campaign *cp, const char *line, int *status,
		 double v[N_OUT]);
/* --resume: the rows of an existing DIR/mc.csv into cp->lines. */
int mc_csv_read(campaign *cp, nutate_error *err);

/* A campaign's file written whole or not at all: mc_file_open opens
 * PATH.tmp (its name into *tmp), mc_file_done closes it and renames it
 * over path, or removes it and sets err naming path (-1); either way it
 * frees *tmp.  NULL with err when the .tmp cannot be made. */
FILE *mc_file_open(const char *path, char **tmp, nutate_error *err);
int mc_file_done(FILE *f, char **tmp, const char *path, nutate_error *err);
/* The file of mc_file_open given up: closed, the .tmp removed, *tmp
 * freed (the file at path is left as it was). */
void mc_file_drop(FILE *f, char **tmp);
/* Two such files of dir at once (a plot's data and its script): both
 * opened, or neither (-1 with err); mc_pair_done finishes both, -1 with
 * err naming the first that failed. */
typedef struct mc_pair {
	char *path[2], *tmp[2];
	FILE *f[2];
} mc_pair;
int mc_pair_open(mc_pair *p, const char *dir, const char *first,
		 const char *second, nutate_error *err);
int mc_pair_done(mc_pair *p, nutate_error *err);

/* DIR/mc-provenance.ini (mc_provenance.c): cp->provenance written as the
 * campaign starts; and, for --resume, checked against it (the date and
 * the plugins' paths aside): -1 with err naming a line that differs. */
int mc_provenance_write(const campaign *cp, nutate_error *err);
int mc_provenance_check(const campaign *cp, nutate_error *err);
/* DIR/mc.csv rewritten: the header and cp->lines in run order. */
int mc_csv_write(campaign *cp, nutate_error *err);

/* ---- mc_summary.c ---- */

/* The statistics of the rows as mc.csv has them. */
typedef struct mc_results {
	size_t count[NT_OUTCOMES];
	size_t n_rows;
	double *x, *y, *t, *v;
	uint64_t *run; /* the run of each ok row */
	size_t n_ok;
	double nominal[2];
	int has_nominal;
	nt_mc_stats st;
	nt_mc_intervals ci; /* 95 % bootstrap intervals of st */
	int has_linear;     /* --linear: the sensitivity's prediction */
	nt_sens_result lin;
	double mt, st_t, mv, st_v; /* time and speed: mean, sigma */
} mc_results;

int mc_results_gather(const campaign *cp, mc_results *r);
void mc_results_free(mc_results *r);
int mc_write_summary(const campaign *cp, const mc_results *r,
		     nutate_error *err);
void mc_print_summary(const campaign *cp, const mc_results *r, double wall);

/* ---- mc_plot.c ---- */

int mc_write_footprint(const campaign *cp, const mc_results *r,
		       nutate_error *err);
/* ---- mc_inputs.c ---- */

/* The ok impacts against the drawn inputs: each input's correlation with
 * the downrange and the crossrange ([j][0], [j][1]), the slopes of a
 * least-squares fit of each on all the inputs (per unit of the input,
 * NaN for an input the fit cannot separate) and the fits' R^2; n is 0
 * when there are fewer rows than unknowns. */
typedef struct mc_fit {
	size_t n;
	double corr[NT_DISPERSION_MAX][2], slope[NT_DISPERSION_MAX][2];
	double r2[2];
} mc_fit;
void mc_input_fit(const campaign *cp, const mc_results *r, mc_fit *fit);

/* ---- mc_keep.c ---- */

/* The --keep runs re-flown with their trajectories into DIR/runs/run-I
 * (rank 0, after the campaign's files).  0, or -1 with err. */
int mc_keep_runs(const campaign *cp, const mc_results *r, nutate_error *err);
/* Before any flight: every listed run is one of the campaign's. */
int mc_keep_check(const campaign *cp, nutate_error *err);
/* DIR/runs/run-N of a campaign --force replaces: gone, so that no run of
 * the old campaign stands beside the new one's. */
void mc_keep_clear(const campaign *cp);

/* histograms.dat and histograms.gp: impact time, speed, downrange and
 * crossrange of the ok runs in bins (mc_hist.c). */
int mc_write_histograms(const campaign *cp, const mc_results *r,
			nutate_error *err);
/* No impact to plot: no stale plot of an earlier campaign either (nor
 * the log of its failed plot). */
void mc_remove_footprint(const campaign *cp);
/* The pictures of the plots and the log of a failed one: before they are
 * drawn, or not drawn, for these files. */
void mc_remove_pictures(const campaign *cp);
/* Run gnuplot on footprint.gp, when it is found; notes on cp->log.
 * *plotted is set when footprint.svg was made. */
void mc_plot(const campaign *cp, int *plotted);

#endif
