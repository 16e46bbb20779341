/* mc_inputs.c - which inputs a campaign's impacts follow ([inputs] of
 * mc-summary.ini; see campaign.h): each dispersed input's correlation
 * with the downrange and the crossrange over the ok runs, and the slopes
 * of a least-squares fit of each on all the inputs, with its R^2. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign.h"

/* The drawn inputs of each ok row, n_ok x d: the draws of its run as
 * mc.csv reads back (nutate_round_g: what the row's %.12g text is as a
 * double, without the text; a resumed row was checked to be those
 * draws when it was read). */
static double *ok_inputs(const campaign *cp, const mc_results *r)
{
	size_t d = cp->disp.n;
	double *x = malloc((r->n_ok ? r->n_ok : 1) * d * sizeof *x);
	for (size_t i = 0; x && i < r->n_ok; i++) {
		double *xi = x + i * d;
		nt_dispersion_draw(&cp->disp, r->run[i], xi);
		for (size_t j = 0; j < d; j++)
			xi[j] = nutate_round_g(xi[j], NT_DISPERSION_DIGITS);
	}
	return x;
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

/* The means of the n x d inputs x. */
static void input_means(const double *x, size_t n, size_t d, double *mean)
{
	memset(mean, 0, d * sizeof *mean);
	for (size_t i = 0; i < n; i++)
		for (size_t j = 0; j < d; j++)
			mean[j] += x[i * d + j];
	for (size_t j = 0; n && j < d; j++)
		mean[j] /= (double)n;
}

void mc_input_fit(const campaign *cp, const mc_results *r, mc_fit *fit)
{
	size_t d = cp->disp.n;
	double mean[NT_DISPERSION_MAX], x[NT_DISPERSION_MAX];
	memset(fit, 0, sizeof *fit);
	if (r->n_ok < 3 || r->n_ok < d + 2)
		return; /* fewer rows than unknowns: no fit */
	double *in = ok_inputs(cp, r), *xx = calloc(d * d, sizeof *xx);
	double xy[2][NT_DISPERSION_MAX] = { 0 }, yy[2] = { 0 };
	double sd[NT_DISPERSION_MAX];
	if (!in || !xx) {
		free(in), free(xx);
		return;
	}
	fit->n = r->n_ok;
	input_means(in, r->n_ok, d, mean);
	for (size_t i = 0; i < r->n_ok; i++) {
		double y[2] = { r->x[i] - r->st.mean[0], r->y[i] - r->st.mean[1] };
		for (size_t j = 0; j < d; j++)
			x[j] = in[i * d + j] - mean[j];
		for (size_t j = 0; j < d; j++) {
			for (size_t k = j; k < d; k++) /* the upper half */
				xx[j * d + k] += x[j] * x[k];
			xy[0][j] += x[j] * y[0], xy[1][j] += x[j] * y[1];
		}
		yy[0] += y[0] * y[0], yy[1] += y[1] * y[1];
	}
	free(in);
	for (size_t j = 0; j < d; j++) /* the same sums, bit for bit */
		for (size_t k = 0; k < j; k++)
			xx[j * d + k] = xx[k * d + j];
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
