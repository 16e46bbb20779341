/* mc_plot.c - the impact footprint: footprint.dat (the points, the
 * ellipse and the CEP circles), footprint.gp (its gnuplot script), and
 * when gnuplot is found footprint.svg and .png with the histograms'
 * (mc_hist.c) beside them (see mc.h, docs/monte-carlo.md). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign.h"
#include "gnuplot.h"
#include "strlist.h"

/* "X Y\n", each with `decimals` ("%.*f"): one point of a data block,
 * without printf's cost (a line for every run). */
static void point(FILE *f, double x, double y, int decimals)
{
	char b[128];
	int n = nutate_format_f(b, sizeof b, x, decimals);
	if (n < 0 || (size_t)n >= sizeof b - 64) { /* a huge number */
		fprintf(f, "%.*f %.*f\n", decimals, x, decimals, y);
		return;
	}
	b[n++] = ' ';
	int m = nutate_format_f(b + n, sizeof b - (size_t)n, y, decimals);
	if (m < 0 || (size_t)(n + m) >= sizeof b - 1) {
		fprintf(f, "%.*f %.*f\n", decimals, x, decimals, y);
		return;
	}
	b[n + m] = '\n';
	fwrite(b, 1, (size_t)(n + m + 1), f);
}

static void circle(FILE *f, double cx, double cy, double a, double b,
		   double th)
{
	for (int i = 0; i <= 180; i++) {
		double u = 2 * M_PI * i / 180;
		double x = a * cos(u), y = b * sin(u);
		point(f, cx + x * cos(th) - y * sin(th),
		      cy + x * sin(th) + y * cos(th), 6);
	}
	fprintf(f, "\n\n");
}

/* s as a gnuplot string: double-quoted, with backquotes, newlines and
 * the other control characters escaped, so that no text of the config
 * (its name) runs a command or starts a line of the script.  -1 when s
 * cannot be one (it never holds a NUL: it is a C string). */
static int gp_text(FILE *f, const char *s)
{
	size_t len = strlen(s);
	int n = nutate_quote_gnuplot(NULL, 0, s, len);
	if (n < 0)
		return -1;
	char *q = xrealloc(NULL, (size_t)n + 1);
	nutate_quote_gnuplot(q, (size_t)n + 1, s, len);
	fputs(q, f);
	free(q);
	return 0;
}

static const char *const what[4] = { "CEP50 about the mean",
				     "CEP90 about the mean",
				     "CEP50 about the nominal",
				     "CEP90 about the nominal" };

/* The CEP radii, in the order of `what`. */
static void cep_radii(const nt_mc_stats *s, double rad[4])
{
	rad[0] = s->cep50_mean;
	rad[1] = s->cep90_mean;
	rad[2] = s->cep50_nominal;
	rad[3] = s->cep90_nominal;
}

/* Whether the ellipse can be drawn: impacts all at one point have
 * semi-axes of 0 but no orientation (a point, not a curve of NaNs). */
static int has_ellipse(const nt_mc_stats *s)
{
	return !isnan(s->semi_major) && !isnan(s->orientation);
}

/* footprint.dat; *half gets the half width of the plot. */
static void write_dat(FILE *f, const campaign *cp, const mc_results *r,
		      double *half_width)
{
	const nt_mc_stats *s = &r->st;
	int ell = has_ellipse(s), nom = r->has_nominal;
	double mx = s->mean[0], my = s->mean[1];
	fprintf(f, "# nutate mc: downrange, crossrange (%s) of mc.csv\n"
		"# index 0: the impacts of the ok runs\n", mc_len_unit(cp));
	double half = 0;
	for (size_t i = 0; i < r->n_ok; i++) {
		point(f, r->x[i], r->y[i], 4);
		half = fmax(half, fmax(fabs(r->x[i] - mx), fabs(r->y[i] - my)));
	}
	fprintf(f, "\n\n# index 1: the 3-sigma ellipse about the mean\n");
	if (ell)
		circle(f, mx, my, s->semi_major, s->semi_minor, s->orientation);
	else
		fprintf(f, "%.6f %.6f\n\n\n", mx, my);
	double rad[4];
	cep_radii(s, rad);
	for (int k = 0; k < 4; k++) {
		double cx = k < 2 ? mx : r->nominal[0];
		double cy = k < 2 ? my : r->nominal[1];
		fprintf(f, "# index %d: %s\n", 2 + k, what[k]);
		if (k < 2 || nom) {
			circle(f, cx, cy, rad[k], rad[k], 0);
			half = fmax(half, rad[k] + fmax(fabs(cx - mx),
							fabs(cy - my)));
		} else {
			fprintf(f, "%.6f %.6f\n\n\n", mx, my);
		}
	}
	fprintf(f, "# index 6: the mean\n%.4f %.4f\n\n\n", mx, my);
	fprintf(f, "# index 7: the nominal impact\n%.4f %.4f\n",
		nom ? r->nominal[0] : mx, nom ? r->nominal[1] : my);
	if (r->has_linear) {
		const nt_sens_result *L = &r->lin;
		fprintf(f, "\n\n# index 8: the linear prediction's 3-sigma "
			"ellipse (--linear)\n");
		circle(f, L->mean[0], L->mean[1], L->semi_major, L->semi_minor,
		       L->orientation);
		half = fmax(half, L->semi_major + fmax(fabs(L->mean[0] - mx),
						       fabs(L->mean[1] - my)));
	}
	if (ell)
		half = fmax(half, s->semi_major);
	*half_width = half > 0 ? 1.05 * half : 1;
}

/* footprint.gp, for a plot half as wide as `half`. */
static void write_gp(FILE *g, const campaign *cp, const mc_results *r,
		     double half)
{
	const nt_mc_stats *s = &r->st;
	const char *l = mc_len_unit(cp);
	int ell = has_ellipse(s), nom = r->has_nominal;
	double mx = s->mean[0], my = s->mean[1];
	fprintf(g, "# nutate mc: the impact footprint of mc.csv; run "
		"'gnuplot footprint.gp' in this directory (or gnuplot -e "
		"\"fmt='png'\" footprint.gp)\n"
		"if (!exists(\"fmt\")) fmt = 'svg'\n"
		"if (fmt eq 'png') set terminal pngcairo size 900,760 enhanced "
		"font 'Sans,11' background rgb 'white'; else set terminal svg "
		"size 900,760 dynamic enhanced font 'Helvetica,12' background "
		"rgb 'white'\n"
		"set output 'footprint.'.fmt\nset title ");
	char title[600];
	snprintf(title, sizeof title, "%s: %zu impacts of %zu runs (seed "
		 "%llu)", cp->config, r->n_ok, cp->runs,
		 (unsigned long long)cp->disp.seed);
	if (gp_text(g, title))
		fputs("\"\"", g);
	fprintf(g, " noenhanced\nset xlabel 'downrange (%s)'\n"
		"set ylabel 'crossrange (%s), to the right of the nominal "
		"track'\nset size square\nset grid\nset key outside below\n"
		"set format x '%%.0f'\nset format y '%%.0f'\n", l, l);
	fprintf(g, "set xrange [%.4f:%.4f]\nset yrange [%.4f:%.4f]\n",
		mx - half, mx + half, my - half, my + half);
	fprintf(g, "plot 'footprint.dat' index 0 with points pt 7 ps 0.35 "
		"lc rgb '#808080' title 'impacts (%zu)'", r->n_ok);
	if (ell)
		fprintf(g, ", \\\n  '' index 1 with lines lw 2 lc rgb "
			"'#d62728' title '3-sigma ellipse'");
	static const char *const style[4] = {
		"lw 2 lc rgb '#1f77b4'", "lw 2 dt 2 lc rgb '#1f77b4'",
		"lw 1 lc rgb '#2ca02c'", "lw 1 dt 2 lc rgb '#2ca02c'" };
	double rad[4];
	cep_radii(s, rad);
	for (int k = 0; k < 4; k++)
		if (k < 2 || nom)
			fprintf(g, ", \\\n  '' index %d with lines %s title "
				"'%s (%.1f %s)'", 2 + k, style[k], what[k],
				rad[k], l);
	fprintf(g, ", \\\n  '' index 6 with points pt 1 ps 2 lw 2 lc rgb "
		"'black' title 'mean'");
	if (nom)
		fprintf(g, ", \\\n  '' index 7 with points pt 6 ps 2 lw 2 lc "
			"rgb 'black' title 'nominal'");
	if (r->has_linear)
		fprintf(g, ", \\\n  '' index 8 with lines lw 2 dt 3 lc rgb "
			"'#ff7f0e' title 'linear prediction, 3-sigma (%zu "
			"flights)'", r->lin.flights);
	fprintf(g, "\n");
}

/* 0 when every number footprint.dat and footprint.gp would hold is
 * finite (the impacts are: mc.csv is checked; their statistics could
 * still overflow). */
static int all_finite(const mc_results *r)
{
	const nt_mc_stats *s = &r->st;
	double rad[4];
	cep_radii(s, rad);
	int bad = !isfinite(s->mean[0]) || !isfinite(s->mean[1]);
	for (int k = 0; k < 4; k++)
		bad |= (k < 2 || r->has_nominal) && !isfinite(rad[k]);
	bad |= isinf(s->semi_major) || isinf(s->semi_minor);
	for (size_t i = 0; i < r->n_ok; i++)
		bad |= !isfinite(r->x[i]) || !isfinite(r->y[i]);
	return bad ? -1 : 0;
}

int mc_write_footprint(const campaign *cp, const mc_results *r,
		       nutate_error *err)
{
	if (all_finite(r))
		return nutate_error_set(err, "cannot write '%s/footprint.dat': "
					"a statistic of the impacts is not "
					"finite (they overflow); no result "
					"file holds such a number", cp->dir);

	mc_pair p;
	if (mc_pair_open(&p, cp->dir, "footprint.dat", "footprint.gp", err))
		return -1;
	double half;
	write_dat(p.f[0], cp, r, &half);
	write_gp(p.f[1], cp, r, half);
	return mc_pair_done(&p, err);
}

void mc_remove_pictures(const campaign *cp)
{
	static const char *const names[] = {
		"footprint.svg", "footprint.png", "histograms.svg",
		"histograms.png", "mc-gnuplot.log" };
	remove_files_in(cp->dir, names, sizeof names / sizeof *names);
}

void mc_remove_footprint(const campaign *cp)
{
	static const char *const names[] = {
		"footprint.dat", "footprint.gp", "histograms.dat",
		"histograms.gp" };
	remove_files_in(cp->dir, names, sizeof names / sizeof *names);
	mc_remove_pictures(cp);
}

void mc_plot(const campaign *cp, int *plotted)
{
	*plotted = 0;
	if (!nt_gnuplot_found()) {
		fprintf(cp->log, "nutate: mc: gnuplot not found: the plots are "
			"skipped (run 'gnuplot footprint.gp' and 'gnuplot "
			"histograms.gp' in %s later)\n", cp->dir);
		return;
	}
	static const char *const scripts[] = { "footprint.gp",
					       "histograms.gp" };
	static const char *const fmts[] = { "svg", "png" };
	char *log = xprintf("%s/mc-gnuplot.log", cp->dir);
	remove(log);
	int ok = 1;
	for (int i = 0; i < 2; i++)
		for (int k = 0; k < 2; k++)
			ok &= nt_gnuplot_run(cp->dir, scripts[i], fmts[k],
					     "mc-gnuplot.log") == 0;
	*plotted = ok;
	if (ok)
		remove(log); /* nothing to read */
	else
		fprintf(cp->log, "nutate: mc: gnuplot failed, see %s\n", log);
	free(log);
}
