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

/* The q-quantile of f(v[i]) for an increasing f (n > 0), when v[0..from)
 * holds none greater than any of v[from..n) (so v[from..n) are the order
 * statistics from `from` on, in some order, and (n - 1) q >= from):
 * v[from..n) is reordered, and f is applied to the two order statistics
 * the quantile interpolates between. */
static double quantile_from(double *v, size_t n, size_t from, double q,
			    double (*f)(double))
{
	double h = (double)(n - 1) * q;
	size_t lo = (size_t)floor(h);
	if (lo + 1 >= n)
		return f(select_kth(v + from, n - from, n - 1 - from));
	double a = select_kth(v + from, n - from, lo - from), b = v[lo + 1];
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
	return n ? quantile_from(v, n, 0, q, same) : NAN;
}

/* The radii's median and 90 % point about (cx, cy), selected among the
 * squared radii (hypot at every point was half the cost of a bootstrap
 * resample), r2: n doubles of scratch.  The median's selection leaves
 * the larger half after it, and the 90 % point is selected in that half
 * alone. */
static void radial_quantiles(const double *x, const double *y, size_t n,
			     double cx, double cy, double *r2, double *q50,
			     double *q90)
{
	if (n == 0) {
		*q50 = *q90 = NAN;
		return;
	}
	for (size_t i = 0; i < n; i++) {
		double dx = x[i] - cx, dy = y[i] - cy;
		r2[i] = dx * dx + dy * dy;
	}
	*q50 = quantile_from(r2, n, 0, 0.5, sqrt);
	*q90 = quantile_from(r2, n, (size_t)floor((double)(n - 1) * 0.5), 0.9,
			     sqrt);
}

static void footprint_mean(const double *x, const double *y, size_t n,
			   double m[2])
{
	double sx = 0, sy = 0;
	for (size_t i = 0; i < n; i++) {
		sx += x[i];
		sy += y[i];
	}
	m[0] = sx / (double)n;
	m[1] = sy / (double)n;
}

/* The sample covariance xx, xy, yy about the mean m (n > 1). */
static void covariance(const double *x, const double *y, size_t n,
		       const double m[2], double cov[3])
{
	double xx = 0, xy = 0, yy = 0;
	for (size_t i = 0; i < n; i++) {
		double dx = x[i] - m[0], dy = y[i] - m[1];
		xx += dx * dx;
		xy += dx * dy;
		yy += dy * dy;
	}
	cov[0] = xx / (double)(n - 1);
	cov[1] = xy / (double)(n - 1);
	cov[2] = yy / (double)(n - 1);
}

/* The semi-axes of the k-sigma ellipse of cov. */
static void semi_axes(const double cov[3], double k, double *major,
		      double *minor)
{
	double half = 0.5 * (cov[0] + cov[2]);
	double rad = hypot(0.5 * (cov[0] - cov[2]), cov[1]);
	double l1 = half + rad, l2 = half - rad;
	*major = k * sqrt(l1 > 0 ? l1 : 0);
	*minor = k * sqrt(l2 > 0 ? l2 : 0);
}

/* The fraction of the points inside the k-sigma ellipse of cov about m
 * (NAN for a degenerate one). */
static double inside_fraction(const double *x, const double *y, size_t n,
			      const double m[2], const double cov[3], double k)
{
	double xx = cov[0], xy = cov[1], yy = cov[2];
	double det = xx * yy - xy * xy;
	if (!(det > 0))
		return NAN;
	size_t in = 0;
	for (size_t i = 0; i < n; i++) {
		double dx = x[i] - m[0], dy = y[i] - m[1];
		double d2 = (yy * dx * dx - 2 * xy * dx * dy + xx * dy * dy) /
			    det;
		in += d2 <= k * k;
	}
	return (double)in / (double)n;
}

void nt_mc_interval_statistics(const double *x, const double *y, size_t n,
			       double *scratch, double w[NT_MC_INTERVALS])
{
	double m[2], cov[3];
	footprint_mean(x, y, n, m);
	w[0] = m[0], w[1] = m[1];
	radial_quantiles(x, y, n, m[0], m[1], scratch, &w[2], &w[3]);
	covariance(x, y, n, m, cov);
	semi_axes(cov, 3, &w[4], &w[5]);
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
	double *r2 = malloc(n * sizeof *r2);
	if (!r2)
		return -1;
	footprint_mean(x, y, n, s->mean);
	radial_quantiles(x, y, n, s->mean[0], s->mean[1], r2, &s->cep50_mean,
			 &s->cep90_mean);
	if (nominal)
		radial_quantiles(x, y, n, nominal[0], nominal[1], r2,
				 &s->cep50_nominal, &s->cep90_nominal);
	free(r2);
	if (n < 2)
		return 0;
	double *cov = s->cov;
	covariance(x, y, n, s->mean, cov);
	s->sigma[0] = sqrt(cov[0]);
	s->sigma[1] = sqrt(cov[2]);
	if (cov[0] > 0 && cov[2] > 0)
		s->correlation = cov[1] / (s->sigma[0] * s->sigma[1]);
	semi_axes(cov, k, &s->semi_major, &s->semi_minor);
	s->orientation = 0.5 * atan2(2 * cov[1], cov[0] - cov[2]);
	s->inside = inside_fraction(x, y, n, s->mean, cov, k);
	return 0;
}
