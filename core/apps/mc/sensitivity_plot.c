/* sensitivity_plot.c - the tornado plot of a sensitivity analysis: what
 * one sigma of each input, either way, does to the impact's downrange
 * and crossrange, the largest on top (see sensitivity_files.h). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gnuplot.h"
#include "sensitivity_files.h"
#include "strlist.h"

/* The inputs by the size of what one sigma does to output k, largest
 * first. */
static void by_effect(const nt_sens *s, int k, size_t *order)
{
	for (size_t j = 0; j < s->d.n; j++)
		order[j] = j;
	for (size_t a = 1; a < s->d.n; a++)
		for (size_t b = a; b > 0; b--) {
			size_t x = order[b - 1], y = order[b];
			double ex = fmax(fabs(s->plus[x][k]), fabs(s->minus[x][k]));
			double ey = fmax(fabs(s->plus[y][k]), fabs(s->minus[y][k]));
			if (ex >= ey)
				break;
			order[b - 1] = y, order[b] = x;
		}
}

/* The unit of downrange and crossrange, in the data and on the plot. */
static const char *len_unit(const nt_sens *s)
{
	return s->imperial ? "ft" : "m";
}

/* What the columns are and their unit, as footprint.dat and
 * histograms.dat say theirs: the row alone means nothing without the
 * script's labels. */
static void data_header(FILE *f, const nt_sens *s)
{
	fprintf(f, "# nutate sensitivity: row, change at +1 sigma, change at "
		"-1 sigma (%s) of the impact's downrange and crossrange\n"
		"# row: the input's place on tornado.gp's y axis, 1 at the "
		"bottom, the largest effect at the top\n", len_unit(s));
}

/* Block k: "ROW PLUS MINUS" a line, the largest effect in the top row. */
static void data_block(FILE *f, const nt_sens *s, int k, const size_t *ord)
{
	fprintf(f, "# index %d: %s change (%s) at +1 and -1 sigma, by row\n",
		k, k ? "crossrange" : "downrange", len_unit(s));
	for (size_t r = 0; r < s->d.n; r++) {
		size_t j = ord[r];
		fprintf(f, "%zu %.9g %.9g\n", s->d.n - r, s->plus[j][k],
			s->minus[j][k]);
	}
	fputs("\n\n", f);
}

/* A tick step of 1, 2 or 5 times a power of ten, about half of m. */
static double tick_step(double m)
{
	double p = pow(10, floor(log10(m / 2))), f = m / 2 / p;
	return p * (f < 1.5 ? 1 : f < 3.5 ? 2 : 5);
}

static void panel(FILE *g, const nt_sens *s, int k, const size_t *ord)
{
	const char *l = len_unit(s);
	double m = 0;
	for (size_t j = 0; j < s->d.n; j++)
		m = fmax(m, fmax(fabs(s->plus[j][k]), fabs(s->minus[j][k])));
	if (m > 0) /* symmetric, three or four labelled ticks a side */
		fprintf(g, "set xrange [%.9g:%.9g]\nset xtics %.9g\n", -1.15 * m,
			1.15 * m, tick_step(m));
	fputs("set ytics (", g);
	for (size_t r = 0; r < s->d.n; r++) {
		fputs(r ? ", " : "", g);
		nt_gnuplot_str(g, s->d.p[ord[r]].name);
		fprintf(g, " %zu", s->d.n - r);
	}
	fprintf(g, ")\nset yrange [0.3:%zu.7]\nset xlabel '%s change (%s)'\n",
		s->d.n, k ? "crossrange" : "downrange", l);
	fprintf(g, "plot 'tornado.dat' index %d using (0):1:($2 < 0 ? $2 : 0):"
		"($2 < 0 ? 0 : $2):($1 - 0.35):($1 + 0.35) with boxxyerror lc "
		"rgb '#d62728' title '+1 sigma', '' index %d using (0):1:($3 < "
		"0 ? $3 : 0):($3 < 0 ? 0 : $3):($1 - 0.35):($1 + 0.35) with "
		"boxxyerror lc rgb '#1f77b4' title '-1 sigma'\n", k, k);
}

static void script(FILE *g, const nt_sens *s, size_t ord[2][NT_DISPERSION_MAX])
{
	fputs("# nutate sensitivity: what one sigma of each input does to "
	      "the impact; run 'gnuplot tornado.gp' here (or gnuplot -e "
	      "\"fmt='png'\" tornado.gp)\n"
	      "if (!exists(\"fmt\")) fmt = 'svg'\n"
	      "if (fmt eq 'png') set terminal pngcairo size 1200,700 font "
	      "'Sans,11' background rgb 'white'; else set terminal svg size "
	      "1200,700 dynamic font 'Helvetica,12' background rgb 'white'\n"
	      "set output 'tornado.'.fmt\nset style fill solid 0.7\n"
	      "set grid xtics\nset key bottom right\nset xzeroaxis\n"
	      "set lmargin 28\n", g);
	fputs("set multiplot layout 1,2 title ", g);
	char title[600];
	snprintf(title, sizeof title, "%s: one sigma of each input, about "
		 "the inputs' means", s->o->config);
	nt_gnuplot_str(g, title);
	fputs(" noenhanced\nset ytics noenhanced\n", g);
	for (int k = 0; k < 2; k++)
		panel(g, s, k, ord[k]);
	fputs("unset multiplot\n", g);
}

int nt_sens_tornado(const nt_sens *s, nutate_error *err)
{
	size_t ord[2][NT_DISPERSION_MAX];
	by_effect(s, 0, ord[0]);
	by_effect(s, 1, ord[1]);
	char *dat = xprintf("%s/tornado.dat", s->dir);
	char *gp = xprintf("%s/tornado.gp", s->dir);
	FILE *f = fopen(dat, "w"), *g = f ? fopen(gp, "w") : NULL;
	int bad = !f || !g;
	if (!bad) {
		data_header(f, s);
		data_block(f, s, 0, ord[0]);
		data_block(f, s, 1, ord[1]);
		script(g, s, ord);
		bad = ferror(f) | ferror(g);
	}
	/* both closed, whatever the first gives */
	int f_failed = f && fclose(f) != 0, g_failed = g && fclose(g) != 0;
	bad |= f_failed || g_failed;
	if (bad)
		nutate_error_set(err, "cannot write '%s' or '%s': %s", dat, gp,
				 strerror(errno));
	free(dat), free(gp);
	if (bad)
		return -1;
	if (!s->o->plot)
		return 0;
	if (!nt_gnuplot_found()) {
		if (s->o->log)
			fprintf(s->o->log, "nutate: sensitivity: gnuplot not "
				"found: wrote %s/tornado.gp, no picture\n",
				s->dir);
		return 0;
	}
	static const char *const fmts[] = { "svg", "png" };
	char *log = xprintf("%s/tornado-gnuplot.log", s->dir);
	remove(log);
	int rc = 0;
	for (int i = 0; i < 2 && rc == 0; i++)
		if (nt_gnuplot_run(s->dir, "tornado.gp", fmts[i],
				   "tornado-gnuplot.log"))
			rc = nutate_error_set(err, "gnuplot failed on %s/"
					      "tornado.gp (see %s)", s->dir,
					      log);
	if (rc == 0)
		remove(log); /* nothing to read */
	free(log);
	return rc ? -1 : 0;
}
