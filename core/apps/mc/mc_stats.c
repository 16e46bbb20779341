/* mc_stats.c - the statistics of an impact footprint (see mc.h,
 * docs/monte-carlo.md, "The files"): mean, sample covariance, the radial
 * quantiles (CEP) and the 3-sigma ellipse. */
#include <math.h>
#include <stdlib.h>

#include "mc.h"

/* The k-th smallest of v[0..n) (k < n, counted from 0), by Hoare's
 * selection with a median-of-three pivot: v is reordered so that no
 * element before k is greater and none after it smaller.  Linear in n,
 * where sorting the radii of a 20,000-run campaign was the largest cost
 * of its statistics. */
static double select_kth(double *v, size_t n, size_t k)
{
	ptrdiff_t lo = 0, hi = (ptrdiff_t)n - 1, want = (ptrdiff_t)k;
	while (lo < hi) {
		double a = v[lo], b = v[lo + (hi - lo) / 2], c = v[hi];
		double pivot = a < b ? (b < c ? b : a < c ? c : a)
				     : (a < c ? a : b < c ? c : b);
		ptrdiff_t i = lo, j = hi;
		while (i <= j) {
			while (v[i] < pivot)
				i++;
			while (v[j] > pivot)
				j--;
			if (i <= j) {
				double t = v[i];
				v[i++] = v[j];
				v[j--] = t;
			}
		}
		/* v[lo..j] <= pivot <= v[i..hi], and v(j..i) == pivot */
		if (want <= j)
			hi = j;
		else if (want >= i)
			lo = i;
		else
			return v[want];
	}
	return v[want];
}

/* The q-quantile of f(v[i]) for an increasing f (v reordered): the
 * order statistics of v are f's, so f is applied to the two of them the
 * quantile interpolates between (n > 0). */
static double quantile_of(double *v, size_t n, double q, double (*f)(double))
{
	double h = (double)(n - 1) * q;
	size_t lo = (size_t)floor(h);
	if (lo + 1 >= n)
		return f(select_kth(v, n, n - 1));
	double a = select_kth(v, n, lo), b = v[lo + 1];
	for (size_t i = lo + 2; i < n; i++) /* the next order statistic */
		b = v[i] < b ? v[i] : b;
	a = f(a), b = f(b);
	return a + (h - (double)lo) * (b - a);
}

static double same(double x)
{
	return x;
}

double nt_mc_quantile(double *v, size_t n, double q)
{
	return n ? quantile_of(v, n, q, same) : NAN;
}

/* The radii's quantiles, selected among the squared radii (hypot at
 * every point was half the cost of a bootstrap resample). */
static int radial_quantiles(const double *x, const double *y, size_t n,
			    double cx, double cy, double *q50, double *q90)
{
	double *r2 = malloc((n ? n : 1) * sizeof *r2);
	if (!r2)
		return -1;
	for (size_t i = 0; i < n; i++) {
		double dx = x[i] - cx, dy = y[i] - cy;
		r2[i] = dx * dx + dy * dy;
	}
	*q50 = n ? quantile_of(r2, n, 0.5, sqrt) : NAN;
	*q90 = n ? quantile_of(r2, n, 0.9, sqrt) : NAN;
	free(r2);
	return 0;
}

int nt_mc_statistics(const double *x, const double *y, size_t n,
		     const double *nominal, double k, nt_mc_stats *s)
{
	*s = (nt_mc_stats){ .n = n, .k = k };
	s->mean[0] = s->mean[1] = NAN;
	s->cov[0] = s->cov[1] = s->cov[2] = NAN;
	s->sigma[0] = s->sigma[1] = s->correlation = NAN;
	s->cep50_mean = s->cep90_mean = NAN;
	s->cep50_nominal = s->cep90_nominal = NAN;
	s->semi_major = s->semi_minor = s->orientation = s->inside = NAN;
	s->has_nominal = nominal != NULL;
	if (n == 0)
		return 0;
	double sx = 0, sy = 0;
	for (size_t i = 0; i < n; i++) {
		sx += x[i];
		sy += y[i];
	}
	double mx = sx / (double)n, my = sy / (double)n;
	s->mean[0] = mx;
	s->mean[1] = my;
	if (radial_quantiles(x, y, n, mx, my, &s->cep50_mean, &s->cep90_mean))
		return -1;
	if (nominal && radial_quantiles(x, y, n, nominal[0], nominal[1],
					&s->cep50_nominal, &s->cep90_nominal))
		return -1;
	if (n < 2)
		return 0;
	double xx = 0, xy = 0, yy = 0;
	for (size_t i = 0; i < n; i++) {
		double dx = x[i] - mx, dy = y[i] - my;
		xx += dx * dx;
		xy += dx * dy;
		yy += dy * dy;
	}
	xx /= (double)(n - 1);
	xy /= (double)(n - 1);
	yy /= (double)(n - 1);
	s->cov[0] = xx;
	s->cov[1] = xy;
	s->cov[2] = yy;
	s->sigma[0] = sqrt(xx);
	s->sigma[1] = sqrt(yy);
	if (xx > 0 && yy > 0)
		s->correlation = xy / (s->sigma[0] * s->sigma[1]);
	double half = 0.5 * (xx + yy);
	double rad = hypot(0.5 * (xx - yy), xy);
	double l1 = half + rad, l2 = half - rad;
	s->semi_major = k * sqrt(l1 > 0 ? l1 : 0);
	s->semi_minor = k * sqrt(l2 > 0 ? l2 : 0);
	s->orientation = 0.5 * atan2(2 * xy, xx - yy);
	double det = xx * yy - xy * xy;
	if (det > 0) {
		size_t in = 0;
		for (size_t i = 0; i < n; i++) {
			double dx = x[i] - mx, dy = y[i] - my;
			double d2 = (yy * dx * dx - 2 * xy * dx * dy +
				     xx * dy * dy) / det;
			in += d2 <= k * k;
		}
		s->inside = (double)in / (double)n;
	}
	return 0;
}
