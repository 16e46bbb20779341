/* mc_hist.c - histograms of a campaign's impacts: histograms.dat (the
 * counts of impact time, speed, downrange and crossrange in bins) and
 * histograms.gp, the four panels beside the footprint (see campaign.h,
 * docs/monte-carlo.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign.h"
#include "gnuplot.h"
#include "strlist.h"

/* The number of bins for n values: about sqrt(n), 5 to 60. */
static size_t bin_count(size_t n)
{
	size_t k = (size_t)ceil(sqrt((double)n));
	return k < 5 ? 5 : k > 60 ? 60 : k;
}

/* One block: "CENTER COUNT" a bin; *width gets the bins' width. */
static void block(FILE *f, int index, const char *what, const double *v,
		  size_t n, double *width)
{
	double lo = INFINITY, hi = -INFINITY;
	for (size_t i = 0; i < n; i++)
		lo = fmin(lo, v[i]), hi = fmax(hi, v[i]);
	size_t k = bin_count(n);
	double w = hi > lo ? (hi - lo) / (double)k : fmax(fabs(lo), 1) * 1e-3;
	if (!(hi > lo))
		lo -= w * (double)k / 2;
	size_t *count = calloc(k, sizeof *count);
	if (!count)
		k = 0;
	for (size_t i = 0; i < n && count; i++) {
		size_t b = (size_t)((v[i] - lo) / w);
		count[b < k ? b : k - 1]++;
	}
	fprintf(f, "# index %d: %s, %zu values in %zu bins of %.9g\n", index,
		what, n, k, w);
	for (size_t b = 0; b < k; b++)
		fprintf(f, "%.9g %zu\n", lo + w * ((double)b + 0.5), count[b]);
	fprintf(f, "\n\n");
	free(count);
	*width = w;
}

static void panel(FILE *g, int index, const char *label, double width)
{
	fputs("set xlabel ", g);
	nt_gnuplot_str(g, label);
	fprintf(g, "\nset boxwidth %.9g absolute\nplot 'histograms.dat' index "
		"%d using 1:2 with boxes fill solid 0.6 lc rgb '#1f77b4' "
		"notitle\n", width, index);
}

static void script(FILE *g, const campaign *cp, const mc_results *r,
		   const double width[4])
{
	const char *l = mc_len_unit(cp);
	char label[64], title[600];
	fputs("# nutate mc: histograms of the impacts of mc.csv; run "
	      "'gnuplot histograms.gp' in this directory (or gnuplot -e "
	      "\"fmt='png'\" histograms.gp)\n"
	      "if (!exists(\"fmt\")) fmt = 'svg'\n"
	      "if (fmt eq 'png') set terminal pngcairo size 1100,800 font "
	      "'Sans,11' background rgb 'white'; else set terminal svg size "
	      "1100,800 dynamic font 'Helvetica,12' background rgb 'white'\n"
	      "set output 'histograms.'.fmt\nset grid ytics\n"
	      "set ylabel 'runs'\nset yrange [0:*]\nset style fill solid\n",
	      g);
	snprintf(title, sizeof title, "%s: %zu impacts of %zu runs (seed "
		 "%llu)", cp->config, r->n_ok, cp->runs,
		 (unsigned long long)cp->disp.seed);
	fputs("set multiplot layout 2,2 title ", g);
	nt_gnuplot_str(g, title);
	fputs(" noenhanced\n", g);
	panel(g, 0, "impact time (s)", width[0]);
	snprintf(label, sizeof label, "impact speed (%s/s)", l);
	panel(g, 1, label, width[1]);
	snprintf(label, sizeof label, "downrange (%s)", l);
	panel(g, 2, label, width[2]);
	snprintf(label, sizeof label, "crossrange (%s), to the right", l);
	panel(g, 3, label, width[3]);
	fputs("unset multiplot\n", g);
}

int mc_write_histograms(const campaign *cp, const mc_results *r,
			nutate_error *err)
{
	mc_pair p;
	if (mc_pair_open(&p, cp->dir, "histograms.dat", "histograms.gp", err))
		return -1;
	double w[4];
	FILE *f = p.f[0];
	fprintf(f, "# nutate mc: the impacts of the ok runs of mc.csv in bins "
		"(time s, speed %s/s, downrange and crossrange %s)\n",
		mc_len_unit(cp), mc_len_unit(cp));
	block(f, 0, "impact time", r->t, r->n_ok, &w[0]);
	block(f, 1, "impact speed", r->v, r->n_ok, &w[1]);
	block(f, 2, "downrange", r->x, r->n_ok, &w[2]);
	block(f, 3, "crossrange", r->y, r->n_ok, &w[3]);
	script(p.f[1], cp, r, w);
	return mc_pair_done(&p, err);
}
