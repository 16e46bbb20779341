/* test_mc_stats.c - the footprint statistics of mc-summary.ini
 * (nt_mc_statistics in core/apps/mc/mc_stats.c) on synthetic impact
 * points with a known answer: mean, covariance, CEP about the mean and
 * about a nominal point, the 3-sigma ellipse's axes and orientation. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dispersion.h"
#include "mc.h"
#include "sensitivity_files.h"

#define close_to(a, b, tol) assert_true(fabs((a) - (b)) <= (tol))

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* By selection, exactly what the sorted order statistics give: random
 * arrays of every small size, with and without repeated values. */
static void test_quantile_selects(void **state)
{
	(void)state;
	uint64_t z = 12345;
	for (size_t n = 1; n < 200; n++)
		for (int repeats = 0; repeats < 2; repeats++) {
			double v[200], sorted[200], w[200];
			for (size_t i = 0; i < n; i++) {
				z = nt_rng_mix64(z);
				v[i] = repeats ? (double)(z % 7)
					       : (double)(z >> 11) * 0x1p-53;
			}
			memcpy(sorted, v, n * sizeof *v);
			qsort(sorted, n, sizeof *sorted, cmp_double);
			for (double q = 0; q <= 1; q += 0.05) {
				memcpy(w, v, n * sizeof *v);
				double h = (double)(n - 1) * q;
				size_t lo = (size_t)floor(h);
				double want = lo + 1 >= n ? sorted[n - 1]
					: sorted[lo] + (h - (double)lo) *
						(sorted[lo + 1] - sorted[lo]);
				double got = nt_mc_quantile(w, n, q);
				assert_memory_equal(&got, &want, sizeof got);
			}
		}
}

static void test_quantile(void **state)
{
	(void)state;
	double s[4] = { 1, 2, 3, 4 };
	close_to(nt_mc_quantile(s, 4, 0.5), 2.5, 1e-15);
	close_to(nt_mc_quantile(s, 4, 0.9), 3.7, 1e-15); /* R: type 7 */
	close_to(nt_mc_quantile(s, 4, 0), 1, 0);
	close_to(nt_mc_quantile(s, 4, 1), 4, 0);
	close_to(nt_mc_quantile(s, 1, 0.9), 1, 0);
	assert_true(isnan(nt_mc_quantile(s, 0, 0.5)));
}

/* The windowed selection gives the numbers of the selection among all,
 * bit for bit, whether the quantiles are inside the windows or not: the
 * windows of the footprint itself (inside), of a resample of it, narrow
 * ones about the quantiles, ones below, above and empty.  want: the
 * statistics of (x, y)[0..n). */
static void windows_give_the_same(const double *x, const double *y,
				  size_t n, const double want[NT_MC_INTERVALS])
{
	enum { MAX = 257 };
	double scratch[2 * MAX], w[NT_MC_INTERVALS], r2c = want[2] * want[2];
	double r9 = want[3] * want[3];
	nt_mc_windows own, cases[12];
	nt_mc_interval_windows(x, y, n, scratch, &own);
	cases[0] = own;
	double xr[MAX], yr[MAX]; /* a resample's windows */
	for (size_t i = 0; i < n; i++) {
		size_t k = (size_t)(nt_rng_uniform(5, i, 1, 0) * (double)n);
		xr[i] = x[k < n ? k : n - 1], yr[i] = y[k < n ? k : n - 1];
	}
	nt_mc_interval_windows(xr, yr, n, scratch, &cases[1]);
	cases[2] = (nt_mc_windows){ { r2c, r9 }, { r2c, r9 } };
	cases[3] = (nt_mc_windows){ { -2, -2 }, { -1, -1 } };
	cases[4] = (nt_mc_windows){ { 1e300, 1e300 }, { INFINITY, INFINITY } };
	cases[5] = (nt_mc_windows){ { 1, 1 }, { 0, 0 } };
	/* windows that end at a quantile's lower order statistic, begin at
	 * its upper one, or hold exactly those two */
	double s2[MAX];
	for (size_t i = 0; i < n; i++) {
		double dx = x[i] - want[0], dy = y[i] - want[1];
		s2[i] = dx * dx + dy * dy;
	}
	qsort(s2, n, sizeof *s2, cmp_double);
	size_t l[2] = { (size_t)floor((double)(n - 1) * 0.5),
			(size_t)floor((double)(n - 1) * 0.9) };
	for (int j = 0; j < 2; j++) {
		size_t a = l[j] >= 2 ? l[j] - 2 : 0;
		size_t u = l[j] + 1 < n ? l[j] + 1 : l[j];
		size_t b = u + 2 < n ? u + 2 : n - 1;
		cases[6 + 3 * j] = cases[7 + 3 * j] = cases[8 + 3 * j] = own;
		cases[6 + 3 * j].lo[j] = s2[a], cases[6 + 3 * j].hi[j] = s2[l[j]];
		cases[7 + 3 * j].lo[j] = s2[u], cases[7 + 3 * j].hi[j] = s2[b];
		cases[8 + 3 * j].lo[j] = s2[l[j]], cases[8 + 3 * j].hi[j] = s2[u];
	}
	for (int c = 0; c < 12; c++) {
		nt_mc_interval_statistics(x, y, n, scratch, &cases[c], w);
		assert_memory_equal(w, want, sizeof w);
	}
}

/* The radial quantiles against the sorted radii (the 90 % point is
 * selected in the half the median's selection leaves), and the
 * bootstrap's statistics bit for bit those of nt_mc_statistics: random
 * footprints of many sizes, with repeated points. */
static void test_interval_statistics(void **state)
{
	(void)state;
	enum { MAX = 257 };
	double x[MAX], y[MAX], r[MAX], scratch[2 * MAX];
	for (size_t n = 2; n <= MAX; n += n < 20 ? 1 : 37) {
		for (size_t i = 0; i < n; i++) {
			uint64_t k = n * 1000 + i;
			x[i] = floor(8 * nt_rng_uniform(3, k, 1, 0)) * 100;
			y[i] = 30 * nt_rng_uniform(3, k, 2, 0) - 10;
		}
		nt_mc_stats st;
		assert_int_equal(nt_mc_statistics(x, y, n, NULL, 3, &st), 0);
		for (size_t i = 0; i < n; i++)
			r[i] = hypot(x[i] - st.mean[0], y[i] - st.mean[1]);
		qsort(r, n, sizeof *r, cmp_double);
		double h = (double)(n - 1) * 0.9, lo = floor(h);
		size_t l = (size_t)lo, u = l + 1 < n ? l + 1 : l;
		double want = r[l] + (h - lo) * (r[u] - r[l]);
		close_to(st.cep90_mean, want, 1e-12 * (1 + want));
		double w[NT_MC_INTERVALS];
		nt_mc_interval_statistics(x, y, n, scratch, NULL, w);
		double of_st[NT_MC_INTERVALS] = { st.mean[0], st.mean[1],
						  st.cep50_mean, st.cep90_mean,
						  st.semi_major, st.semi_minor };
		assert_memory_equal(w, of_st, sizeof w);
		windows_give_the_same(x, y, n, of_st);
	}
}

/* Four points on the axes of an ellipse turned by th about (cx, cy). */
static void test_four_points(void **state)
{
	(void)state;
	const double a = 300, b = 100, th = 30 * M_PI / 180;
	const double cx = 127000, cy = 12;
	const double u[4][2] = { { a, 0 }, { -a, 0 }, { 0, b }, { 0, -b } };
	double x[4], y[4];
	for (int i = 0; i < 4; i++) {
		x[i] = cx + u[i][0] * cos(th) - u[i][1] * sin(th);
		y[i] = cy + u[i][0] * sin(th) + u[i][1] * cos(th);
	}
	const double nominal[2] = { cx - 50, cy };
	nt_mc_stats s;
	assert_int_equal(nt_mc_statistics(x, y, 4, nominal, 3, &s), 0);
	assert_int_equal(s.n, 4);
	close_to(s.mean[0], cx, 1e-9);
	close_to(s.mean[1], cy, 1e-9);
	/* Principal variances 2a^2/3 and 2b^2/3 (n - 1 = 3), turned. */
	double l1 = 2 * a * a / 3, l2 = 2 * b * b / 3;
	double c = cos(th), sn = sin(th);
	close_to(s.cov[0], l1 * c * c + l2 * sn * sn, 1e-6);
	close_to(s.cov[1], (l1 - l2) * c * sn, 1e-6);
	close_to(s.cov[2], l1 * sn * sn + l2 * c * c, 1e-6);
	close_to(s.sigma[0], sqrt(s.cov[0]), 1e-12);
	close_to(s.correlation, s.cov[1] / sqrt(s.cov[0] * s.cov[2]), 1e-12);
	close_to(s.semi_major, 3 * sqrt(l1), 1e-6);
	close_to(s.semi_minor, 3 * sqrt(l2), 1e-6);
	close_to(s.orientation, th, 1e-12);
	/* Distances from the mean: b, b, a, a. */
	close_to(s.cep50_mean, (a + b) / 2, 1e-9);
	close_to(s.cep90_mean, a, 1e-9);
	/* From the nominal point: sorted distances, then type 7. */
	double r[4];
	for (int i = 0; i < 4; i++)
		r[i] = hypot(x[i] - nominal[0], y[i] - nominal[1]);
	for (int i = 0; i < 4; i++)
		for (int j = i + 1; j < 4; j++)
			if (r[j] < r[i]) {
				double t = r[i];
				r[i] = r[j];
				r[j] = t;
			}
	assert_true(s.has_nominal);
	close_to(s.cep50_nominal, 0.5 * (r[1] + r[2]), 1e-9);
	close_to(s.cep90_nominal, r[2] + 0.7 * (r[3] - r[2]), 1e-9);
	/* All four are at Mahalanobis distance sqrt(3/2) < 3: inside. */
	close_to(s.inside, 1, 0);
}

/* A large circular normal sample (drawn by the campaign generator): CEP50
 * = sigma sqrt(2 ln 2), CEP90 = sigma sqrt(2 ln 10), and 1 - exp(-9/2) of
 * the points inside the 3-sigma ellipse. */
static void test_circular_normal(void **state)
{
	(void)state;
	enum { n = 20000 };
	static double x[n], y[n];
	const double sig = 250;
	for (int i = 0; i < n; i++) {
		x[i] = 1e5 + sig * nt_normal_quantile(
					   nt_rng_uniform(11, (uint64_t)i, 1, 0));
		y[i] = -20 + sig * nt_normal_quantile(
					   nt_rng_uniform(11, (uint64_t)i, 2, 0));
	}
	nt_mc_stats s;
	assert_int_equal(nt_mc_statistics(x, y, n, NULL, 3, &s), 0);
	assert_false(s.has_nominal);
	assert_true(isnan(s.cep50_nominal));
	close_to(s.mean[0], 1e5, 4 * sig / sqrt(n));
	close_to(s.mean[1], -20, 4 * sig / sqrt(n));
	close_to(s.sigma[0], sig, 4 * sig / sqrt(2.0 * n));
	close_to(s.sigma[1], sig, 4 * sig / sqrt(2.0 * n));
	close_to(s.correlation, 0, 4 / sqrt(n));
	/* A median's standard error: sqrt(p (1-p) / n) / density. */
	double c50 = sig * sqrt(2 * log(2.0)), c90 = sig * sqrt(2 * log(10.0));
	double f50 = c50 / (sig * sig) * 0.5, f90 = c90 / (sig * sig) * 0.1;
	close_to(s.cep50_mean, c50, 4 * sqrt(0.25 / n) / f50);
	close_to(s.cep90_mean, c90, 4 * sqrt(0.09 / n) / f90);
	close_to(s.inside, 1 - exp(-4.5), 4 * sqrt(0.011 / n));
	close_to(s.semi_major, 3 * sig, 3 * 4 * sig / sqrt(2.0 * n) * 2);
}

static void test_degenerate(void **state)
{
	(void)state;
	const double x[3] = { 1, 2, 3 }, y[3] = { 5, 5, 5 };
	nt_mc_stats s;
	assert_int_equal(nt_mc_statistics(x, y, 3, NULL, 3, &s), 0);
	close_to(s.cov[0], 1, 1e-15);
	close_to(s.cov[2], 0, 0);
	close_to(s.semi_minor, 0, 0);
	close_to(s.semi_major, 3, 1e-15);
	close_to(s.orientation, 0, 0);
	assert_true(isnan(s.correlation));
	assert_true(isnan(s.inside)); /* no area: not defined */
	/* One point: a mean and CEPs of zero, no covariance. */
	assert_int_equal(nt_mc_statistics(x, y, 1, NULL, 3, &s), 0);
	close_to(s.mean[0], 1, 0);
	close_to(s.cep50_mean, 0, 0);
	assert_true(isnan(s.cov[0]) && isnan(s.semi_major));
	assert_int_equal(nt_mc_statistics(x, y, 0, NULL, 3, &s), 0);
	assert_true(isnan(s.mean[0]));
}

/* The CEP of a normal footprint (linear covariance): the closed forms of
 * the circular case (sqrt(2 ln 2) and sqrt(2 ln 10) sigma), the
 * one-dimensional limit (0.6745 and 1.6449 sigma), and a rotated
 * elliptical case against 200,000 samples' radial quantile. */
static void test_normal_cep(void **state)
{
	(void)state;
	assert_true(fabs(nt_normal_cep(4, 0, 4, 0.5) / 2 - sqrt(2 * log(2))) <
		    1e-6);
	assert_true(fabs(nt_normal_cep(4, 0, 4, 0.9) / 2 - sqrt(2 * log(10))) <
		    1e-6);
	assert_true(fabs(nt_normal_cep(9, 0, 0, 0.5) / 3 - 0.6744897502) <
		    1e-6);
	assert_true(fabs(nt_normal_cep(0, 0, 9, 0.9) / 3 - 1.6448536270) <
		    1e-6);
	/* nearly one-dimensional (sigmas 883 and 0.01, an impact footprint
	 * with no crossrange spread): the line's quantiles, not a failed
	 * search's bound (the angles of a thin ellipse escaped a grid of
	 * directions once) */
	double thin = nt_normal_cep(883.0 * 883.0, 0, 1e-4, 0.5) / 883;
	assert_true(fabs(thin - 0.6744897502) < 1e-6);
	assert_true(fabs(nt_normal_cep(1e-4, 0, 883.0 * 883.0, 0.9) / 883 -
			 1.6448536270) < 1e-6);
	/* sigmas 30 and 4, rotated by 0.6 rad */
	double c = cos(0.6), s = sin(0.6), a = 900, b = 16;
	double xx = a * c * c + b * s * s, yy = a * s * s + b * c * c;
	double xy = (a - b) * c * s;
	enum { N = 200000 };
	double *r = malloc(N * sizeof *r);
	assert_non_null(r);
	for (int i = 0; i < N; i++) {
		double u1 = nt_rng_uniform(7, (uint64_t)i, 1, 0);
		double u2 = nt_rng_uniform(7, (uint64_t)i, 2, 0);
		double z1 = nt_normal_quantile(u1) * 30, z2 =
			nt_normal_quantile(u2) * 4;
		r[i] = hypot(c * z1 - s * z2, s * z1 + c * z2);
	}
	for (int k = 0; k < 2; k++) {
		double p = k ? 0.9 : 0.5;
		double want = nt_mc_quantile(r, N, p);
		double got = nt_normal_cep(xx, xy, yy, p);
		assert_true(fabs(got - want) < 0.01 * want);
	}
	free(r);
}

/* The bootstrap's 95 % intervals cover the true values about 95 % of the
 * time: 100 campaigns of 400 circular normal impacts (sigma 10), the
 * CEP50 (10 sqrt(2 ln 2)) and the mean (0) inside in 85 to 100 of them;
 * and the intervals are a function of the seed alone. */
static void test_bootstrap_coverage(void **state)
{
	(void)state;
	enum { TRIALS = 100, N = 400 };
	double x[N], y[N], cep = 10 * sqrt(2 * log(2));
	int cep_in = 0, mean_in = 0;
	for (int t = 0; t < TRIALS; t++) {
		for (int i = 0; i < N; i++) {
			uint64_t k = (uint64_t)(t * N + i);
			x[i] = 10 * nt_normal_quantile(nt_rng_uniform(3, k, 1, 0));
			y[i] = 10 * nt_normal_quantile(nt_rng_uniform(3, k, 2, 0));
		}
		nt_mc_intervals ci, again;
		assert_int_equal(nt_mc_bootstrap(x, y, N, 99 + (uint64_t)t, 200,
						 &ci), 0);
		cep_in += ci.lo[2] <= cep && cep <= ci.hi[2];
		mean_in += ci.lo[0] <= 0 && 0 <= ci.hi[0];
		assert_true(ci.lo[2] < ci.hi[2] && ci.lo[4] < ci.hi[4]);
		if (t == 0) {
			assert_int_equal(nt_mc_bootstrap(x, y, N, 99, 200,
							 &again), 0);
			assert_memory_equal(&ci, &again, sizeof ci);
		}
	}
	assert_in_range(cep_in, 85, 100);
	assert_in_range(mean_in, 85, 100);
	nt_mc_intervals none;
	assert_int_equal(nt_mc_bootstrap(x, y, 1, 1, 200, &none), 0);
	assert_true(isnan(none.lo[0]) && isnan(none.hi[5]));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_quantile),
		cmocka_unit_test(test_quantile_selects),
		cmocka_unit_test(test_interval_statistics),
		cmocka_unit_test(test_four_points),
		cmocka_unit_test(test_circular_normal),
		cmocka_unit_test(test_degenerate),
		cmocka_unit_test(test_normal_cep),
		cmocka_unit_test(test_bootstrap_coverage),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
