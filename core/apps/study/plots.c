/* plots.c - NAME.dat and NAME.gp: per case, the errors against right-
 * hand-side evaluations (work-precision, log-log: a line per swept
 * method, a point per single run), the errors against the step of the
 * methods that sweep policy.step (log-log, the unstable runs marked at the
 * top edge), and the histories (NAME-histories.dat).  `gnuplot -e
 * "fmt='png'" NAME.gp` draws PNG, plain `gnuplot NAME.gp` SVG. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gnuplot.h"
#include "study_internal.h"

/* Colours of the methods and histories, in order. */
static const char *const colours[] = {
	"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
	"#e377c2", "#17becf", "#7f7f7f", "#bcbd22", "#000000", "#aec7e8"
};
#define N_COLOURS (sizeof colours / sizeof *colours)
#define MAX_LINES 64

/* The blocks of NAME.dat of one case: the methods with errors to plot
 * (idx, blocks) and those that sweep the step (sidx, sblocks). */
typedef struct case_blocks {
	int idx[MAX_LINES], blocks[MAX_LINES], sidx[MAX_LINES],
		sblocks[MAX_LINES];
	size_t n_idx, n_s;
} case_blocks;

/* The decades that hold every value of quantity q (a column of the plot
 * data) of the step-swept methods' runs of case ci; *top is a decade
 * above them, where the unstable runs are drawn. */
static int step_range(const study *st, size_t ci, int q, double *bottom,
		      double *top)
{
	double lo = INFINITY, hi = 0;
	for (size_t i = 0; i < st->n_runs; i++) {
		const run *r = &st->runs[i];
		if (r->c != ci || !r->have_err ||
		    !study_step_swept(&st->methods[r->m]))
			continue;
		const nt_state_error *e = &r->e;
		double v = q == 2   ? e->position / FT
			   : q == 3 ? e->attitude * DEG
			   : q == 4 ? e->velocity / FT
				    : e->nose * DEG;
		if (v > 0 && v < lo)
			lo = v;
		if (v > hi)
			hi = v;
	}
	if (!(hi > 0))
		return -1;
	*bottom = pow(10, floor(log10(lo)));
	*top = pow(10, ceil(log10(hi)) + 1);
	return 0;
}

/* The style of method k of a plot: a line for a swept method, a large
 * point for a single run. */
static void gp_style(FILE *g, const study *st, const int *idx, size_t k)
{
	const method *m = &st->methods[idx[k]];
	const char *c = colours[(size_t)idx[k] % N_COLOURS];
	if (m->sweep)
		fprintf(g, "with linespoints pt %zu ps 0.8 lc '%s' ",
			4 + k % 10, c);
	else
		fprintf(g, "with points pt %zu ps 1.8 lc '%s' ",
			5 + 2 * (k % 5), c);
}

/* One panel's plot command: a line or point per method of `idx`, x
 * column xc, y column yc; top > 0 adds the unstable runs in a band under
 * y = top, a row of symbols per method, each a factor 3 lower. */
static void gp_panel(FILE *g, const study *st, const int *idx,
		     const int *blocks, size_t n_idx, int xc, int yc,
		     double top)
{
	fputs("plot ", g);
	for (size_t k = 0; k < n_idx; k++) {
		fputs(k ? ", \\\n     " : "", g);
		nt_gnuplot_strf(g, "%s.dat", st->name);
		fprintf(g, " index %d using %d:%d ", blocks[k], xc, yc);
		gp_style(g, st, idx, k);
		fputs("notitle", g);
		if (top > 0) {
			fputs(", \\\n     ", g);
			nt_gnuplot_strf(g, "%s.dat", st->name);
			fprintf(g, " index %d using %d:($8 > 0 ? %g : NaN) "
				"with points pt 3 ps 1.6 lc '%s' notitle",
				blocks[k], xc, top / pow(3, (double)k),
				colours[(size_t)idx[k] % N_COLOURS]);
		}
	}
	fputc('\n', g);
}

/* A multiplot panel: column col, row row of an nc x nr grid that fills
 * the canvas between a key strip of height kh at the bottom and a title
 * strip of height th at the top (screen fractions). */
static void gp_place(FILE *g, int col, int row, int nc, int nr, double kh,
		     double th)
{
	double w = 1.0 / nc, h = (1 - kh - th) / nr;
	fprintf(g, "set origin %.4f,%.4f\nset size %.4f,%.4f\n", col * w,
		kh + (nr - 1 - row) * h, w, h);
}

/* The key strip under the panels: an empty plot whose key lists the
 * methods (and the unstable symbol), three to a row. */
static void gp_key(FILE *g, const study *st, const int *idx, size_t n,
		   int unstable, double kh)
{
	fprintf(g, "set origin 0,0\nset size 1,%.4f\nunset border\nunset "
		"tics\nunset grid\nunset xlabel\nunset ylabel\nunset "
		"logscale\nset xrange [0:1]\nset yrange [0:1]\nset key center "
		"center horizontal maxcols 3 samplen 2 font ',9'\nplot ", kh);
	for (size_t k = 0; k < n; k++) {
		fputs(k ? ", \\\n     NaN " : "NaN ", g);
		gp_style(g, st, idx, k);
		fputs("title ", g);
		nt_gnuplot_str(g, st->methods[idx[k]].label);
	}
	if (unstable)
		fputs(", \\\n     NaN with points pt 3 ps 1.6 lc 'black' "
		      "title 'unstable (drawn under the top edge)'", g);
	fputc('\n', g);
}

/* One run's row of NAME.dat. */
static void dat_row(FILE *d, const study *st, const run *r,
		    const nt_batch_record *b)
{
	double number = st->methods[r->m].values[r->v].number;
	if (r->have_err)
		fprintf(d, "%lu %.6e %.6e %.6e %.6e %.6e %g 0\n",
			b->rhs_evaluations, r->e.position / FT,
			r->e.attitude * DEG, r->e.velocity / FT,
			r->e.nose * DEG, b->cpu_time, number);
	else
		fprintf(d, "%lu NaN NaN NaN NaN NaN %g 1\n",
			b->rhs_evaluations, number);
}

/* The block of method mi of case ci in NAME.dat: its runs with errors
 * and its unstable runs.  Returns how many rows; *plotted how many with
 * errors. */
static int dat_block(FILE *d, const session *x, const study *st, size_t ci,
		     size_t mi, int *plotted)
{
	int n = 0;
	*plotted = 0;
	for (size_t i = 0; i < st->n_runs; i++) {
		const run *r = &st->runs[i];
		if (r->c != ci || r->m != mi)
			continue;
		const nt_batch_record *b = study_rec(x, r->spec);
		int unstable = b->loaded && b->status == NUTATE_UNSTABLE;
		if (!r->have_err && !unstable)
			continue;
		if (!n)
			fprintf(d, "# %s %s: rhs position_ft attitude_deg "
				"velocity_ftps nose_deg cpu_s value unstable\n",
				st->cases[ci].name, st->methods[mi].name);
		dat_row(d, st, r, b);
		*plotted += r->have_err;
		n++;
	}
	return n;
}

/* Case ci's blocks of NAME.dat, numbered from *block on. */
static void dat_case(FILE *d, const session *x, const study *st, size_t ci,
		     int *block, case_blocks *cb)
{
	cb->n_idx = cb->n_s = 0;
	for (size_t mi = 0; mi < st->n_methods && cb->n_idx < MAX_LINES;
	     mi++) {
		int plotted;
		if (!dat_block(d, x, st, ci, mi, &plotted))
			continue;
		fputs("\n\n", d);
		if (plotted) {
			cb->idx[cb->n_idx] = (int)mi;
			cb->blocks[cb->n_idx++] = *block;
		}
		if (study_step_swept(&st->methods[mi]) && cb->n_s < MAX_LINES) {
			cb->sidx[cb->n_s] = (int)mi;
			cb->sblocks[cb->n_s++] = *block;
		}
		++*block;
	}
}

static const char *const ylab[4] = {
	"position error (ft)", "velocity error (ft/s)",
	"nose-pointing error (deg)", "attitude error, roll included (deg)"
};
static const int ycol[4] = { 2, 4, 5, 3 };

static void gp_work_precision(FILE *g, const study *st, const scase *c,
			      const case_blocks *cb)
{
	int h = 420 + 20 * (((int)cb->n_idx + 2) / 3);
	double kh = (20.0 * (((int)cb->n_idx + 2) / 3) + 16) / h;
	fputs("\n# ", g);
	nt_gnuplot_str(g, c->name);
	fprintf(g, ": error against right-hand-side evaluations\neval "
		"term(1000, %d)\nset output ", h);
	nt_gnuplot_strf(g, "%s-%s.", st->name, c->name);
	fprintf(g, ".fmt\nreset\neval common\n"
		"set logscale xy\nset mxtics 1\nset mytics 1\nset format x "
		"'10^{%%L}'\nset format y '10^{%%L}'\nset xlabel 'right-hand-"
		"side evaluations'\nunset key\nset multiplot title ");
	nt_gnuplot_str(g, c->label);
	fputc('\n', g);
	for (int p = 0; p < 2; p++) {
		gp_place(g, p, 0, 2, 1, kh, 36.0 / h);
		fprintf(g, "set ylabel '%s'\n", ylab[p ? 3 : 0]);
		gp_panel(g, st, cb->idx, cb->blocks, cb->n_idx, 1,
			 ycol[p ? 3 : 0], 0);
	}
	gp_key(g, st, cb->idx, cb->n_idx, 0, kh);
	fputs("unset multiplot\n", g);
}

static void gp_step(FILE *g, const study *st, size_t ci,
		    const case_blocks *cb)
{
	double bot[4], top[4];
	int any = cb->n_s > 0;
	for (int p = 0; p < 4 && any; p++)
		any = step_range(st, ci, ycol[p], &bot[p], &top[p]) == 0;
	if (!any)
		return;
	const scase *c = &st->cases[ci];
	int h = 760 + 20 * (((int)cb->n_s + 3) / 3);
	double kh = (20.0 * (((int)cb->n_s + 3) / 3) + 16) / h;
	fputs("\n# ", g);
	nt_gnuplot_str(g, c->name);
	fprintf(g, ": error against the step\neval term(1000, %d)\nset "
		"output ", h);
	nt_gnuplot_strf(g, "%s-step-%s.", st->name, c->name);
	fprintf(g, ".fmt\nreset\neval common\nset logscale "
		"xy\nset mxtics 1\nset mytics 1\nset format x '%%g'\nset "
		"format y '10^{%%L}'\nset xlabel 'step (s)'\nunset key\nset "
		"multiplot title ");
	nt_gnuplot_str(g, c->label);
	fputc('\n', g);
	for (int p = 0; p < 4; p++) {
		gp_place(g, p % 2, p / 2, 2, 2, kh, 30.0 / h);
		fprintf(g, "set ylabel '%s'\nset yrange [%g:%g]\n", ylab[p],
			bot[p], top[p]);
		gp_panel(g, st, cb->sidx, cb->sblocks, cb->n_s, 7, ycol[p],
			 top[p]);
	}
	gp_key(g, st, cb->sidx, cb->n_s, 1, kh);
	fputs("unset multiplot\n", g);
}

/* One panel of the histories: column col of every history of the case. */
static void gp_history_panel(FILE *g, const study *st, size_t ci,
			     const int *hb, size_t n_h, int p, int col)
{
	for (size_t k = 0; k < n_h; k++) {
		const history *h = &st->hists[hb[k]];
		fputs(k ? ", \\\n     " : "", g);
		nt_gnuplot_strf(g, "%s-histories.dat", st->name);
		fprintf(g, " index %d using 1:%d with "
			"lines lw 1.2 lc '%s' ", h->block[ci], col,
			colours[(size_t)hb[k] % N_COLOURS]);
		if (p == 0) {
			fputs("title ", g);
			nt_gnuplot_str(g, h->label);
		} else {
			fputs("notitle", g);
		}
	}
	fputc('\n', g);
}

static void gp_histories(FILE *g, const study *st, size_t ci)
{
	int hb[MAX_LINES];
	size_t n_h = 0;
	for (size_t hi = 0; hi < st->n_hists && n_h < MAX_LINES; hi++)
		if (st->hists[hi].block[ci] >= 0)
			hb[n_h++] = (int)hi;
	if (!n_h)
		return;
	static const struct {
		int col;
		const char *label;
	} hp[8] = { { 2, "altitude (ft)" },
		    { 3, "angle of attack (deg)" },
		    { 4, "A1 = |(q1, q4)|" },
		    { 7, "P1 = atan2(q1, q4) (rad)" },
		    { 5, "A2 = |(q2, q3)|" },
		    { 8, "P2 = atan2(q3, q2) (rad)" },
		    { 6, "Ah = |(H2, H3)| (slug ft^2/s)" },
		    { 9, "Ph = atan2(H2, H3) (rad)" } };
	const scase *c = &st->cases[ci];
	fputs("\n# ", g);
	nt_gnuplot_str(g, c->name);
	fputs(": histories\neval term(1000, 1100)\nset output ", g);
	nt_gnuplot_strf(g, "%s-histories-%s.", st->name, c->name);
	fputs(".fmt\nreset\neval common\nset xlabel "
	      "'time (s)'\nset key bottom left Left reverse samplen 2\nset "
	      "multiplot layout 4,2 title ", g);
	nt_gnuplot_str(g, c->label);
	for (int p = 0; p < 8; p++) {
		fprintf(g, "\nset ylabel '%s'\nplot ", hp[p].label);
		gp_history_panel(g, st, ci, hb, n_h, p, hp[p].col);
	}
	fputs("unset multiplot\n", g);
}

static void gp_header(FILE *g, const study *st)
{
	/* Even in a comment: a newline would end it, a backslash at its
	 * end would continue it. */
	fputs("# ", g);
	nt_gnuplot_str(g, st->title);
	fputs(": plots, drawn by nutate study ", g);
	nt_gnuplot_str(g, st->path);
	fputs(".\n# In this directory: gnuplot ", g);
	nt_gnuplot_strf(g, "%s.gp", st->name);
	fputs(" (SVG), gnuplot -e \"fmt='png'\" ", g);
	nt_gnuplot_strf(g, "%s.gp", st->name);
	fprintf(g, " (PNG).\nif (!exists(\"fmt\")) fmt = 'svg'\n"
		"# PNG: libgd's png terminal (small files), else pngcairo.\n"
		"pngterm = strstrt(' '.GPVAL_TERMINALS.' ', ' png ') ? 'png' : "
		"'pngcairo'\nterm(w, h) = fmt eq 'png' ? sprintf(\"set terminal "
		"%%s size %%d,%%d font 'sans,9'\", pngterm, w * 4 / 5, h * 4 / 5) "
		": sprintf(\"set terminal svg size %%d,%%d dynamic font "
		"'sans,11'\", w, h)\ncommon = \"set grid; set key font ',9'\"\n");
}

int study_write_plot(const session *x, const study *st, const char *dir,
		     nutate_error *err)
{
	char *dat = xprintf("%s/%s.dat", dir, st->name);
	char *gp = xprintf("%s/%s.gp", dir, st->name);
	/* A study of histories only has no NAME.dat. */
	FILE *d = st->n_runs ? fopen(dat, "w") : NULL, *g = fopen(gp, "w");
	int rc = 0;
	if ((st->n_runs && !d) || !g) {
		rc = nutate_error_set(err, "cannot write '%s': %s",
				      g ? dat : gp, strerror(errno));
	} else {
		gp_header(g, st);
		int block = 0;
		for (size_t ci = 0; ci < st->n_cases; ci++) {
			case_blocks cb;
			dat_case(d, x, st, ci, &block, &cb);
			if (cb.n_idx)
				gp_work_precision(g, st, &st->cases[ci], &cb);
			gp_step(g, st, ci, &cb);
			gp_histories(g, st, ci);
		}
	}
	if (d && fclose(d) && !rc)
		rc = nutate_error_set(err, "cannot write '%s': %s",
				dat, strerror(errno));
	if (g && fclose(g) && !rc)
		rc = nutate_error_set(err, "cannot write '%s': %s",
				gp, strerror(errno));
	free(dat), free(gp);
	return rc;
}
