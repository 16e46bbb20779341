/* sensitivity_files.c - see sensitivity_files.h. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dispersion.h"
#include "gnuplot.h"
#include "sensitivity_files.h"
#include "strlist.h"

static const char *const out_names[NT_SENS_OUT] = { "downrange",
						    "crossrange", "time",
						    "speed" };

/* P(|X| <= r) for X normal about 0 with principal variances l1, l2:
 * X = (sqrt(l1) rho cos psi, sqrt(l2) rho sin psi) with (rho, psi) the
 * polar form of a standard normal pair, so |X| <= r is rho^2 <= r^2 / v,
 * v = l1 cos^2 psi + l2 sin^2 psi, of probability 1 - exp(-r^2 / 2v).
 * Smooth in psi however thin the ellipse (the angle of the footprint's
 * own axes would need ever more directions as it thins). */
static double inside(double l1, double l2, double r)
{
	enum { N = 1440 };
	double sum = 0;
	for (int i = 0; i < N; i++) {
		double ps = 2 * M_PI * (i + 0.5) / N, x = cos(ps), y = sin(ps);
		double v = l1 * x * x + l2 * y * y;
		sum += v > 0 ? -expm1(-r * r / (2 * v)) : 1;
	}
	return sum / N;
}

double nt_normal_cep(double xx, double xy, double yy, double p)
{
	double half = 0.5 * (xx + yy), rad = hypot(0.5 * (xx - yy), xy);
	double l1 = half + rad, l2 = fmax(half - rad, 0);
	if (!(l1 > 0))
		return 0;
	double lo = 0, hi = 10 * sqrt(l1 + l2);
	for (int it = 0; it < 80; it++) {
		double mid = (lo + hi) / 2;
		if (inside(l1, l2, mid) < p)
			lo = mid;
		else
			hi = mid;
	}
	return (lo + hi) / 2;
}

void nt_sens_ellipse(nt_sens *s)
{
	double xx = s->cov[NT_SENS_DOWN][NT_SENS_DOWN];
	double xy = s->cov[NT_SENS_DOWN][NT_SENS_CROSS];
	double yy = s->cov[NT_SENS_CROSS][NT_SENS_CROSS];
	/* as nutate mc's 3-sigma ellipse (mc_stats.c) */
	double half = 0.5 * (xx + yy), rad = hypot(0.5 * (xx - yy), xy);
	double l1 = half + rad, l2 = half - rad;
	s->semi_major = 3 * sqrt(l1 > 0 ? l1 : 0);
	s->semi_minor = 3 * sqrt(l2 > 0 ? l2 : 0);
	s->orientation = 0.5 * atan2(2 * xy, xx - yy);
	s->cep50 = nt_normal_cep(xx, xy, yy, 0.5);
	s->cep90 = nt_normal_cep(xx, xy, yy, 0.9);
}

/* The unit of output k in the file's units: that of its quantity. */
static const char *out_unit(const nt_sens *s, size_t k)
{
	static const char *const si[] = { "m", "m", "s", "m/s" };
	static const char *const imp[] = { "ft", "ft", "s", "ft/s" };
	return s->imperial ? imp[k % NT_SENS_OUT] : si[k % NT_SENS_OUT];
}

/* The name of output k: "downrange", ..., "event turbulence time". */
static const char *out_name(const nt_sens *s, size_t k, char *buf,
			    size_t len)
{
	if (k < NT_SENS_OUT)
		return out_names[k];
	snprintf(buf, len, "event %s %s", s->event[k / NT_SENS_OUT - 1],
		 out_names[k % NT_SENS_OUT]);
	return buf;
}

static void write_csv(const nt_sens *s, FILE *f)
{
	fputs("input,unit,mean,sigma", f);
	char b[100], cell[300];
	for (size_t k = 0; k < s->n_out; k++) {
		const char *n = out_name(s, k, b, sizeof b);
		char head[600];
		snprintf(head, sizeof head, "d %s / d input (%s per unit),%s "
			 "at +1 sigma (%s),%s at -1 sigma (%s),%s "
			 "nonlinearity", n, out_unit(s, k), n, out_unit(s, k),
			 n, out_unit(s, k), n);
		/* an event's name is a plugin's: quoted where it needs it */
		for (char *c = strtok(head, ","); c; c = strtok(NULL, ",")) {
			nutate_quote_csv(cell, sizeof cell, c, strlen(c));
			fprintf(f, ",%s", cell);
		}
	}
	fputc('\n', f);
	for (size_t j = 0; j < s->d.n; j++) {
		char cell[400];
		const nt_dispersed *p = &s->d.p[j];
		nutate_quote_csv(cell, sizeof cell, p->name, strlen(p->name));
		fprintf(f, "%s,%s,%.12g,%.12g", cell, *p->unit ? p->unit : "1",
			s->mean[j], s->sigma[j]);
		for (size_t k = 0; k < s->n_out; k++)
			fprintf(f, ",%.9g,%.9g,%.9g,%.4f", s->deriv[j][k],
				s->plus[j][k], s->minus[j][k],
				s->nonlinear[j][k]);
		fputc('\n', f);
	}
}

/* The four quantities of the impact (k0 = 0) or of an event, each at
 * the means, its second-order mean and its linear sigma. */
static void quantity_lines(const nt_sens *s, size_t k0, FILE *f)
{
	for (size_t k = k0; k < k0 + NT_SENS_OUT; k++) {
		const char *n = out_names[k - k0], *u = out_unit(s, k);
		fprintf(f, "%s = %.12g %s\nmean_%s = %.12g %s  ; second "
			"order\nsigma_%s = %.12g %s\n", n, s->base[k], u, n,
			s->base[k] + s->mean_shift[k], u, n,
			sqrt(s->cov[k][k]), u);
	}
}

static void write_ini(const nt_sens *s, FILE *f)
{
	const char *l = out_unit(s, NT_SENS_DOWN);
	fprintf(f, "; nutate sensitivity: the impact statistics the inputs' "
		"covariance predicts through the derivatives\n[linear]\n"
		"inputs = %zu\nflights = %zu\n", s->d.n, s->flights);
	quantity_lines(s, 0, f);
	double sx = sqrt(s->cov[0][0]), sy = sqrt(s->cov[1][1]);
	if (sx > 0 && sy > 0)
		fprintf(f, "correlation = %.9g\n", s->cov[0][1] / (sx * sy));
	fprintf(f, "semi_major = %.9g %s\nsemi_minor = %.9g %s\n"
		"orientation = %.9g deg\ncep50_mean = %.9g %s\n"
		"cep90_mean = %.9g %s\n", s->semi_major, l, s->semi_minor, l,
		s->orientation * 180 / M_PI, s->cep50, l, s->cep90, l);
	for (size_t k = NT_SENS_OUT; k < s->n_out; k += NT_SENS_OUT) {
		fputs("\n[event.", f);
		for (const char *c = s->event[k / NT_SENS_OUT - 1]; *c; c++)
			fputc(*c == ']' || *c < ' ' ? '_' : *c, f);
		fputs("]  ; its state, linear\n", f);
		quantity_lines(s, k, f);
	}
}

int nt_sens_write(nt_sens *s, nutate_error *err)
{
	static const char *const names[] = { "sensitivity.csv",
					     "linear-covariance.ini" };
	/* an earlier analysis's files, its plot among them, go first: the
	 * plot is drawn again only when asked for */
	nt_sens_remove(s->dir);
	for (int i = 0; i < 2; i++) {
		char *path = xprintf("%s/%s", s->dir, names[i]);
		FILE *f = fopen(path, "w");
		if (f)
			(i ? write_ini : write_csv)(s, f);
		int bad = !f || ferror(f) | (fclose(f) != 0);
		if (bad)
			nutate_error_set(err, "cannot write '%s': %s", path,
					 strerror(errno));
		free(path);
		if (bad)
			return -1;
	}
	return nt_sens_tornado(s, err);
}

void nt_sens_remove(const char *dir)
{
	static const char *const names[] = {
		"sensitivity.csv", "linear-covariance.ini", "tornado.dat",
		"tornado.gp", "tornado.svg", "tornado.png",
		"tornado-gnuplot.log" };
	remove_files_in(dir, names, sizeof names / sizeof *names);
}

void nt_sens_print(const nt_sens *s)
{
	FILE *f = s->o->out;
	if (!f)
		return;
	fprintf(f, "sensitivity: %s: %zu inputs, %zu flights about their "
		"means\n", s->o->config, s->d.n, s->flights);
	fprintf(f, "%-32s %-22s %14s %14s %10s %12s %8s\n", "input (+1 sigma)",
		"sigma", "downrange", "crossrange", "time", "speed",
		"nonlin.");
	char sig[64];
	for (size_t j = 0; j < s->d.n; j++) {
		snprintf(sig, sizeof sig, "%.6g %s", s->sigma[j],
			 s->d.p[j].unit);
		fprintf(f, "%-32s %-22s %11.3f %-2s %11.3f %-2s %8.4f s "
			"%7.3f %-4s %7.1f %%\n", s->d.p[j].name, sig,
			s->plus[j][0], out_unit(s, 0), s->plus[j][1],
			out_unit(s, 1), s->plus[j][2], s->plus[j][3],
			out_unit(s, 3), 100 * s->worst_nonlinear[j]);
	}
	const char *l = out_unit(s, 0);
	fprintf(f, "mean impact, second order: downrange %.2f %s, crossrange "
		"%.2f %s (at the inputs' means: %.2f and %.2f)\n",
		s->base[0] + s->mean_shift[0], out_unit(s, 0),
		s->base[1] + s->mean_shift[1], out_unit(s, 1), s->base[0],
		s->base[1]);
	fprintf(f, "linear covariance: sigma downrange %.2f %s, crossrange "
		"%.2f %s; 3-sigma ellipse: semi-axes %.2f %s and %.2f %s, "
		"major axis %.2f deg from downrange; CEP50 %.2f %s, CEP90 "
		"%.2f %s about the mean\n", sqrt(s->cov[0][0]), l,
		sqrt(s->cov[1][1]), l, s->semi_major, l, s->semi_minor, l,
		s->orientation * 180 / M_PI, s->cep50, l, s->cep90, l);
	for (size_t e = NT_SENS_OUT; e < s->n_out; e += NT_SENS_OUT) {
		size_t t = e + NT_SENS_TIME, d = e + NT_SENS_DOWN;
		fprintf(f, "event %s: at %.4f s, sigma %.4f s (second-order "
			"mean %.4f s); sigma downrange %.2f %s, crossrange "
			"%.2f %s, speed %.3f %s\n", s->event[e / NT_SENS_OUT - 1],
			s->base[t], sqrt(s->cov[t][t]),
			s->base[t] + s->mean_shift[t], sqrt(s->cov[d][d]), l,
			sqrt(s->cov[d + 1][d + 1]), l,
			sqrt(s->cov[e + NT_SENS_SPEED][e + NT_SENS_SPEED]),
			out_unit(s, NT_SENS_SPEED));
	}
	fprintf(f, "wrote %s/sensitivity.csv, %s/linear-covariance.ini, "
		"%s/tornado.dat, %s/tornado.gp\n", s->dir, s->dir, s->dir,
		s->dir);
}
