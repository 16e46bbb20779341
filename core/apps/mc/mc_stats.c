/* mc_stats.c - the statistics of an impact footprint (see mc.h,
 * docs/monte-carlo.md, "The files"): mean, sample covariance, the radial
 * quantiles (CEP) and the 3-sigma ellipse. */
#include <math.h>
#include <stdlib.h>

#include "mc.h"

/* A window's half-width in ranks, in units of sqrt(n): the rank, among
 * all the impacts' squared radii about their mean, of a resample's
 * order statistic has a spread of about sqrt(n q (1 - q)) <= sqrt(n) / 2
 * (how many of its n draws fall below a given radius) and moves a
 * little with the resample's mean; 8 sqrt(n) is many times that, and a
 * miss costs time, not accuracy. */
#define WINDOW_SIGMAS 8.0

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

/* The q-quantile of f of n values (type 7, f increasing), of which
 * v[0..m) hold the order statistics of ranks base to base + m - 1 in
 * some order, and among them the two the quantile interpolates between
 * (or the last of all): v is reordered, and f is applied to those two. */
static double quantile_of(double *v, size_t m, size_t base, size_t n,
			  double q, double (*f)(double))
{
	double h = (double)(n - 1) * q;
	size_t lo = (size_t)floor(h), k = lo - base; /* lower_rank(n, q) */
	if (lo + 1 >= n)
		return f(select_kth(v, m, m - 1));
	double a = select_kth(v, m, k), b = v[k + 1];
	for (size_t i = k + 2; i < m; i++) /* the next order statistic */
		b = v[i] < b ? v[i] : b;
	a = f(a), b = f(b);
	return a + (h - (double)lo) * (b - a);
}

/* The q-quantile of f(v[i]) for an increasing f (n > 0), when v[0..from)
 * holds none greater than any of v[from..n) (so v[from..n) are the order
 * statistics from `from` on, in some order, and (n - 1) q >= from):
 * v[from..n) is reordered. */
static double quantile_from(double *v, size_t n, size_t from, double q,
			    double (*f)(double))
{
	return quantile_of(v + from, n - from, from, n, q, f);
}

static double same(double x)
{
	return x;
}

double nt_mc_quantile(double *v, size_t n, double q)
{
	return n ? quantile_from(v, n, 0, q, same) : NAN;
}

/* Whether the n > 0 values are all v[0]: out at the first that is not
 * (the second, for values with a spread). */
static int all_one(const double *v, size_t n)
{
	for (size_t i = 1; i < n; i++)
		if (v[i] != v[0])
			return 0;
	return 1;
}

double nt_mc_mean(const double *v, size_t n)
{
	double sum = 0;
	for (size_t i = 0; i < n; i++)
		sum += v[i];
	/* values all one: that value, not the few ulps of rounding the sum
	 * gives, so that their spread is exactly 0 */
	return n == 0 ? NAN : all_one(v, n) ? v[0] : sum / (double)n;
}

/* As nt_mc_mean of each, in one pass (the bootstrap takes hundreds). */
static void footprint_mean(const double *x, const double *y, size_t n,
			   double m[2])
{
	double sx = 0, sy = 0;
	for (size_t i = 0; i < n; i++) {
		sx += x[i];
		sy += y[i];
	}
	m[0] = n && all_one(x, n) ? x[0] : sx / (double)n;
	m[1] = n && all_one(y, n) ? y[0] : sy / (double)n;
}

/* The radial quantiles' probabilities: CEP50 and CEP90, in the order of
 * nt_mc_windows. */
static const double radial_q[2] = { 0.5, 0.9 };

/* The rank of the lower of the two order statistics of n values that
 * the q-quantile interpolates between (type 7). */
static size_t lower_rank(size_t n, double q)
{
	return (size_t)floor((double)(n - 1) * q);
}

/* The squared radii of the points about (cx, cy) into r2[0..n). */
static void squared_radii(const double *x, const double *y, size_t n,
			  double cx, double cy, double *r2)
{
	for (size_t i = 0; i < n; i++) {
		double dx = x[i] - cx, dy = y[i] - cy;
		r2[i] = dx * dx + dy * dy;
	}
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
	squared_radii(x, y, n, cx, cy, r2);
	*q50 = quantile_from(r2, n, 0, radial_q[0], sqrt);
	*q90 = quantile_from(r2, n, lower_rank(n, radial_q[0]), radial_q[1],
			     sqrt);
}

/* One pass over the points about their mean m for radial_quantiles and
 * covariance: the covariance into cov, as covariance gives it (the same
 * sums in the same order), and the radial quantiles into q from the
 * squared radii inside the windows alone: 1, or 0 when a window misses
 * (the order statistics its quantile reads are not all inside it).  The
 * radii below a window are counted and those inside kept (win: 2n
 * doubles), so the ranks inside are known and the selection among them
 * gives the numbers the selection among all gives. */
static int windowed_pass(const double *x, const double *y, size_t n,
			 const double m[2], const nt_mc_windows *w,
			 double *win, double q[2], double cov[3])
{
	double *in0 = win, *in1 = win + n, xx = 0, xy = 0, yy = 0;
	const double lo0 = w->lo[0], hi0 = w->hi[0], lo1 = w->lo[1],
		     hi1 = w->hi[1], cx = m[0], cy = m[1];
	/* how many are below each window and how many not above it: the
	 * difference is how many are inside when lo <= hi */
	size_t below0 = 0, below1 = 0, upto0 = 0, upto1 = 0;
	if (!(lo0 <= hi0 && lo1 <= hi1))
		return 0;
	for (size_t i = 0; i < n; i++) {
		double dx = x[i] - cx, dy = y[i] - cy;
		xx += dx * dx;
		xy += dx * dy;
		yy += dy * dy;
		double d = dx * dx + dy * dy;
		/* no branches (most radii are outside): each radius is
		 * written at its window's end, which moves on when it is
		 * inside (the end <= i) */
		in0[upto0 - below0] = d, in1[upto1 - below1] = d;
		below0 += d < lo0, upto0 += d <= hi0;
		below1 += d < lo1, upto1 += d <= hi1;
	}
	cov[0] = xx / (double)(n - 1);
	cov[1] = xy / (double)(n - 1);
	cov[2] = yy / (double)(n - 1);
	double *in[2] = { in0, in1 };
	size_t kept[2] = { upto0 - below0, upto1 - below1 };
	size_t below[2] = { below0, below1 };
	for (int j = 0; j < 2; j++) {
		size_t lo = lower_rank(n, radial_q[j]);
		size_t top = lo + 1 < n ? lo + 1 : n - 1;
		if (below[j] > lo || top >= below[j] + kept[j])
			return 0;
		q[j] = quantile_of(in[j], kept[j], below[j], n, radial_q[j],
				   sqrt);
	}
	return 1;
}

void nt_mc_interval_windows(const double *x, const double *y, size_t n,
			    double *scratch, nt_mc_windows *w)
{
	double m[2];
	size_t margin = (size_t)ceil(WINDOW_SIGMAS * sqrt((double)n));
	footprint_mean(x, y, n, m);
	squared_radii(x, y, n, m[0], m[1], scratch);
	for (int j = 0; j < 2; j++) {
		size_t lo = lower_rank(n, radial_q[j]);
		size_t a = lo > margin ? lo - margin : 0;
		size_t b = lo + 1 + margin < n ? lo + 1 + margin : n - 1;
		w->lo[j] = select_kth(scratch, n, a);
		w->hi[j] = select_kth(scratch, n, b);
	}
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
			       double *scratch, const nt_mc_windows *win,
			       double w[NT_MC_INTERVALS])
{
	double m[2], cov[3];
	footprint_mean(x, y, n, m);
	w[0] = m[0], w[1] = m[1];
	if (!win || !windowed_pass(x, y, n, m, win, scratch, &w[2], cov)) {
		radial_quantiles(x, y, n, m[0], m[1], scratch, &w[2], &w[3]);
		covariance(x, y, n, m, cov);
	}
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
	/* no spread at all: no axis to point (atan2 of 0, 0 would say 0) */
	s->orientation = cov[0] > 0 || cov[2] > 0
				 ? 0.5 * atan2(2 * cov[1], cov[0] - cov[2])
				 : NAN;
	s->inside = inside_fraction(x, y, n, s->mean, cov, k);
	return 0;
}
