/* histories.c - NAME-histories.dat: the trajectory of every history
 * flight, read back from the trajectory.csv it wrote, with the phases
 * made continuous and the rows thinned (docs/study.md, "Histories"). */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "study_internal.h"
#include "trajectory_file.h"

enum { H_T, H_ALT, H_ALPHA, H_Q1, H_Q2, H_Q3, H_Q4, H_W1, H_W2, H_W3, H_A1,
       H_P1, H_A2, H_P2, H_H1, H_AH, H_PH, H_EVENT, H_N };

static const char *const history_columns[H_N] = {
	"time [s]", "altitude [ft]", "angle_of_attack [deg]", "q1 [1]",
	"q2 [1]", "q3 [1]", "q4 [1]", "omega1 [rad/s]", "omega2 [rad/s]",
	"omega3 [rad/s]", "A1 [1]", "P1 [rad]", "A2 [1]", "P2 [rad]",
	"H1 [slug*ft^2/s]", "Ah [slug*ft^2/s]", "Ph [rad]", "event [1]"
};

/* The same columns by name, in the same order: what a history flight
 * writes (plan.c), whatever its config's [output] columns. */
const char study_history_columns[] =
	"time altitude angle_of_attack q1 q2 q3 q4 omega1 omega2 omega3 A1 P1 "
	"A2 P2 H1 Ah Ph event";

#define HISTORY_ROWS 250 /* at most about this many rows per history */

/* A trajectory.csv as read: H_N numbers per row, the last 1 on an
 * event's row. */
typedef struct trajectory {
	int idx[H_N]; /* the file's column of each */
	double *rows; /* n x H_N */
	size_t n, cap;
} trajectory;

/* The phase rates of a row: P1' and P2' from q' = Q omega / 2 (exact);
 * Ph' from H' = -omega x H (the aerodynamic moment is left out). */
static void phase_rates(const double *v, double r[3])
{
	double q1 = v[H_Q1], q2 = v[H_Q2], q3 = v[H_Q3], q4 = v[H_Q4];
	double w1 = v[H_W1], w2 = v[H_W2], w3 = v[H_W3];
	double d1 = (q4 * w1 - q3 * w2 + q2 * w3) / 2;
	double d2 = (q3 * w1 + q4 * w2 - q1 * w3) / 2;
	double d3 = (-q2 * w1 + q1 * w2 + q4 * w3) / 2;
	double d4 = (-q1 * w1 - q2 * w2 - q3 * w3) / 2;
	double a1 = q1 * q1 + q4 * q4, a2 = q2 * q2 + q3 * q3;
	double ah = v[H_AH], h2 = ah * sin(v[H_PH]), h3 = ah * cos(v[H_PH]);
	r[0] = a1 > 0 ? (q4 * d1 - q1 * d4) / a1 : 0;
	r[1] = a2 > 0 ? (q2 * d3 - q3 * d2) / a2 : 0;
	r[2] = ah > 0 ? w1 - v[H_H1] * (w2 * h2 + w3 * h3) / (ah * ah) : 0;
}

/* The wrapped phase p taken to the branch nearest the prediction. */
static double unwrap(double p, double predicted)
{
	return p + 2 * M_PI * round((predicted - p) / (2 * M_PI));
}

/* The columns of the header line. */
static int read_header(trajectory *t, char *line, char *msg, size_t len)
{
	line[strcspn(line, "\r\n")] = '\0';
	for (int k = 0; k < H_N; k++)
		t->idx[k] = -1;
	int ncol = 0;
	for (char *save = NULL, *tok = strtok_r(line, ",", &save); tok;
	     tok = strtok_r(NULL, ",", &save), ncol++)
		for (int k = 0; k < H_N; k++)
			if (strcmp(tok, history_columns[k]) == 0)
				t->idx[k] = ncol;
	for (int k = 0; k < H_N; k++)
		if (t->idx[k] < 0) {
			snprintf(msg, len, "trajectory.csv has no column '%s'",
				 history_columns[k]);
			return -1;
		}
	return 0;
}

/* One row into t (grown as needed); -1 for a short row. */
static int read_row(trajectory *t, char *line)
{
	line[strcspn(line, "\r\n")] = '\0';
	if (t->n == t->cap) {
		t->cap = t->cap ? 2 * t->cap : 1024;
		t->rows = xrealloc(t->rows, t->cap * H_N * sizeof *t->rows);
	}
	double *v = &t->rows[t->n * H_N];
	int got = 0, col = 0;
	for (char *p = line;; col++) {
		size_t k = strcspn(p, ",");
		for (int c = 0; c < H_N; c++) {
			if (t->idx[c] != col)
				continue;
			v[c] = strtod(p, NULL);
			got++;
		}
		if (!p[k])
			break;
		p += k + 1;
	}
	if (got != H_N)
		return -1;
	t->n++;
	return 0;
}

static int read_trajectory(trajectory *t, FILE *f, char *msg, size_t len)
{
	char *line = NULL;
	size_t llen = 0;
	int rc = 0;
	if (getline(&line, &llen, f) < 0) {
		snprintf(msg, len, "empty trajectory");
		rc = -1;
	} else {
		rc = read_header(t, line, msg, len);
	}
	while (rc == 0 && getline(&line, &llen, f) > 0)
		if (read_row(t, line)) {
			snprintf(msg, len, "a short row in trajectory.csv");
			rc = -1;
		}
	if (rc == 0 && t->n < 2) {
		snprintf(msg, len, "fewer than two rows in trajectory.csv");
		rc = -1;
	}
	free(line);
	return rc;
}

/* t as a block of out: time, altitude, angle of attack, A1, A2, Ah and
 * the phases P1, P2, Ph made continuous.  A phase is carried from row to
 * row by the trapezoidal rule on its rate and then put on the branch of
 * the written phase nearest to that, so that steps longer than half a
 * turn (8 s of hybrid method 1) keep count of the turns.  Rows are
 * thinned to about HISTORY_ROWS (every event row is kept). */
static void write_block(const trajectory *t, FILE *out, double align[3],
			int *aligned)
{
	const double *rows = t->rows;
	size_t n = t->n;
	fprintf(out, "# t_s altitude_ft alpha_deg A1 A2 Ah_slugft2ps P1_rad "
		"P2_rad Ph_rad (phases continuous)\n");
	double span = rows[(n - 1) * H_N + H_T] - rows[H_T];
	double cont[3] = { rows[H_P1], rows[H_P2], rows[H_PH] }, rate[3];
	/* Start on the branch nearest the case's first history (a phase
	 * starting at +-pi, such as P2 with q3 = +-0, would be 2 pi off). */
	for (int k = 0; k < 3; k++) {
		if (*aligned)
			cont[k] = unwrap(cont[k], align[k]);
		align[k] = cont[k];
	}
	*aligned = 1;
	double kept = -INFINITY;
	phase_rates(rows, rate);
	for (size_t i = 0; i < n; i++) {
		const double *v = &rows[i * H_N];
		if (i) {
			double r[3], dt = v[H_T] - rows[(i - 1) * H_N + H_T];
			phase_rates(v, r);
			static const int ph[3] = { H_P1, H_P2, H_PH };
			for (int k = 0; k < 3; k++) {
				cont[k] = unwrap(v[ph[k]], cont[k] +
						 dt * (rate[k] + r[k]) / 2);
				rate[k] = r[k];
			}
		}
		if (v[H_T] - kept < span / HISTORY_ROWS && i + 1 < n &&
		    v[H_EVENT] == 0)
			continue;
		kept = v[H_T];
		fprintf(out, "%.6f %.3f %.6g %.8g %.8g %.8g %.8g %.8g %.8g\n",
			v[H_T], v[H_ALT], v[H_ALPHA], v[H_A1], v[H_A2], v[H_AH],
			cont[0], cont[1], cont[2]);
	}
	fputs("\n\n", out);
}

/* DIR/trajectory.csv of a history flight as a block of out (see
 * write_block); the flight's files are removed.  -1 with msg when it
 * cannot be read. */
static int read_history(const char *dir, FILE *out, double align[3],
			int *aligned, char *msg, size_t len)
{
	char *path = xprintf("%s/trajectory.csv", dir);
	FILE *f = fopen(path, "r");
	trajectory t = { 0 };
	int rc = -1;
	if (!f)
		snprintf(msg, len, "no trajectory: %s", strerror(errno));
	else
		rc = read_trajectory(&t, f, msg, len);
	if (rc == 0)
		write_block(&t, out, align, aligned);
	free(t.rows);
	if (f)
		fclose(f);
	free(path);
	nt_flight_dir_remove(dir);
	return rc;
}

/* The history flight of case ci: its block, or a note why it has none. */
static void history_block(session *x, study *st, size_t ci, history *h,
			  FILE *f, double align[3], int *aligned, int *block)
{
	const spec *s = &x->specs[h->spec[ci]];
	const nt_batch_record *b = study_rec(x, h->spec[ci]);
	char msg[900] = "";
	fprintf(f, "# %s %s\n", st->cases[ci].name, h->name);
	if (!study_rec_ok(b)) {
		nt_outcome_text(study_status_text(b), b->message, msg,
				sizeof msg);
		read_history(s->output_dir, f, align, aligned,
			     msg + strlen(msg), 0);
	} else if (read_history(s->output_dir, f, align, aligned, msg,
				sizeof msg) == 0) {
		h->block[ci] = (*block)++;
		return;
	}
	study_note(x, "nutate: %s: %s\n", s->what, msg);
	x->failed = 1;
}

/* DIR/NAME-histories.dat: a block per case and history that flew. */
int study_write_histories(session *x, study *st, nutate_error *err)
{
	if (!st->n_hists)
		return 0;
	char *dat = xprintf("%s/%s-histories.dat", x->outdir, st->name);
	FILE *f = fopen(dat, "w");
	if (!f) {
		int rc = nutate_error_set(err, "cannot write '%s': %s", dat,
					  strerror(errno));
		free(dat);
		return rc;
	}
	fprintf(f, "# %s: histories (nutate study %s)\n", st->title, st->path);
	int block = 0;
	for (size_t ci = 0; ci < st->n_cases; ci++) {
		double align[3] = { 0 };
		int aligned = 0;
		for (size_t hi = 0; hi < st->n_hists; hi++)
			if (st->hists[hi].spec[ci] != SIZE_MAX)
				history_block(x, st, ci, &st->hists[hi], f,
					      align, &aligned, &block);
	}
	int rc = fclose(f) ? nutate_error_set(err, "cannot write '%s': %s",
			dat, strerror(errno))
			   : 0;
	free(dat);
	return rc;
}
