/* mc_inputs.c - which inputs a campaign's impacts follow ([inputs] of
 * mc-summary.ini; see campaign.h): each dispersed input's correlation
 * with the downrange and the crossrange over the ok runs, and the slopes
 * of a least-squares fit of each on all the inputs, with its R^2. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign.h"

/* The drawn inputs of a row (run, then n values) into x: 0, or -1. */
static int row_inputs(const char *line, size_t n, double *x)
{
	const char *p = strchr(line, ',');
	for (size_t j = 0; p && j < n; j++) {
		char *end;
		x[j] = strtod(p + 1, &end);
		p = *end == ',' ? end : NULL;
	}
	return p ? 0 : -1;
}

/* Solve the d x d system a z = b in place (Gauss with partial pivoting);
 * an unknown whose pivot vanishes (an input that does not vary, or one
 * that is a combination of others) is 0 and flagged in bad. */
static void solve(double *a, double *b, size_t d, unsigned char *bad)
{
	for (size_t c = 0; c < d; c++) {
		size_t p = c;
		for (size_t r = c + 1; r < d; r++)
			if (fabs(a[r * d + c]) > fabs(a[p * d + c]))
				p = r;
		for (size_t k = 0; k < d && p != c; k++) {
			double t = a[c * d + k];
			a[c * d + k] = a[p * d + k], a[p * d + k] = t;
		}
		double t = b[c];
		b[c] = b[p], b[p] = t;
		bad[c] = !(fabs(a[c * d + c]) > 1e-12);
		for (size_t r = c + 1; r < d && !bad[c]; r++) {
			double f = a[r * d + c] / a[c * d + c];
			for (size_t k = c; k < d; k++)
				a[r * d + k] -= f * a[c * d + k];
			b[r] -= f * b[c];
		}
	}
	for (size_t c = d; c-- > 0;) {
		double s = b[c];
		for (size_t k = c + 1; k < d; k++)
			s -= a[c * d + k] * b[k];
		b[c] = bad[c] ? 0 : s / a[c * d + c];
	}
}

/* The means of the inputs over the ok rows; their count. */
static size_t input_means(const campaign *cp, const mc_results *r,
			  double *mean)
{
	size_t d = cp->disp.n, m = 0;
	double x[NT_DISPERSION_MAX];
	memset(mean, 0, d * sizeof *mean);
	for (size_t i = 0; i < r->n_ok; i++)
		if (row_inputs(cp->lines[r->run[i]], d, x) == 0) {
			for (size_t j = 0; j < d; j++)
				mean[j] += x[j];
			m++;
		}
	for (size_t j = 0; m && j < d; j++)
		mean[j] /= (double)m;
	return m;
}

void mc_input_fit(const campaign *cp, const mc_results *r, mc_fit *fit)
{
	size_t d = cp->disp.n;
	double mean[NT_DISPERSION_MAX], x[NT_DISPERSION_MAX];
	memset(fit, 0, sizeof *fit);
	fit->n = r->n_ok < 3 ? 0 : input_means(cp, r, mean);
	if (fit->n < d + 2)
		return; /* fewer rows than unknowns: no fit */
	double *xx = calloc(d * d, sizeof *xx), xy[2][NT_DISPERSION_MAX] = { 0 };
	double yy[2] = { 0 }, sd[NT_DISPERSION_MAX];
	if (!xx)
		return;
	for (size_t i = 0; i < r->n_ok; i++) {
		if (row_inputs(cp->lines[r->run[i]], d, x))
			continue;
		double y[2] = { r->x[i] - r->st.mean[0], r->y[i] - r->st.mean[1] };
		for (size_t j = 0; j < d; j++) {
			x[j] -= mean[j];
			for (size_t k = 0; k < d; k++)
				xx[j * d + k] += x[j] * x[k];
			xy[0][j] += x[j] * y[0], xy[1][j] += x[j] * y[1];
		}
		yy[0] += y[0] * y[0], yy[1] += y[1] * y[1];
	}
	for (size_t j = 0; j < d; j++) {
		sd[j] = sqrt(xx[j * d + j]);
		for (int o = 0; o < 2; o++)
			fit->corr[j][o] = sd[j] > 0 && yy[o] > 0
						  ? xy[o][j] / (sd[j] * sqrt(yy[o]))
						  : NAN;
	}
	for (int o = 0; o < 2; o++) {
		/* on the standardized inputs, for the conditioning */
		double a[NT_DISPERSION_MAX * NT_DISPERSION_MAX], b[NT_DISPERSION_MAX];
		unsigned char bad[NT_DISPERSION_MAX];
		for (size_t j = 0; j < d; j++) {
			double sj = sd[j] > 0 ? sd[j] : 1;
			b[j] = xy[o][j] / sj;
			for (size_t k = 0; k < d; k++)
				a[j * d + k] = xx[j * d + k] / (sj * (sd[k] > 0 ? sd[k] : 1));
		}
		solve(a, b, d, bad);
		double explained = 0;
		for (size_t j = 0; j < d; j++) {
			double slope = sd[j] > 0 ? b[j] / sd[j] : 0;
			fit->slope[j][o] = bad[j] ? NAN : slope;
			explained += bad[j] ? 0 : slope * xy[o][j];
		}
		fit->r2[o] = yy[o] > 0 ? explained / yy[o] : NAN;
	}
	free(xx);
}
