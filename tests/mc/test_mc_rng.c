/* test_mc_rng.c - the dispersion generator (core/apps/mc/dispersion.c), no
 * flights: the draws are a pure function of (seed, run, parameter), the
 * sample moments of 2000 draws of each distribution match the analytic
 * ones within their sampling error, correlations are imposed, and a drawn
 * value becomes the override text that mc.csv shows; the two ends of the
 * hash give variates inside (0, 1). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dispersion.h"

#define N 2000

static void add(nt_dispersion *d, const char *name, nt_dist_kind k,
		double a, double b, double lo, double hi, const char *unit)
{
	nt_dist dist = { k, a, b, lo, hi };
	nt_err err = { 0 };
	assert_int_equal(nt_dispersion_add(d, name, &dist, unit, &err), 0);
}

static void moments(const double *v, size_t n, double *m, double *s)
{
	double a = 0, q = 0;
	for (size_t i = 0; i < n; i++)
		a += v[i];
	*m = a / (double)n;
	for (size_t i = 0; i < n; i++)
		q += (v[i] - *m) * (v[i] - *m);
	*s = sqrt(q / (double)(n - 1));
}

/* |sample - expected| within 4 standard errors (a false alarm about once
 * in 16,000 checks; the draws are fixed, so the test is deterministic). */
static void assert_moments(const double *v, size_t n, double mean,
			   double sigma)
{
	double m, s;
	moments(v, n, &m, &s);
	double se_m = sigma / sqrt((double)n), se_s = sigma / sqrt(2.0 * n);
	if (fabs(m - mean) > 4 * se_m || fabs(s - sigma) > 4 * se_s)
		fail_msg("mean %.6g (expected %.6g +- %.3g), sigma %.6g "
			 "(expected %.6g +- %.3g)", m, mean, 4 * se_m, s,
			 sigma, 4 * se_s);
}

static void test_pure_function(void **state)
{
	(void)state;
	uint64_t s = nt_rng_stream("initial.speed");
	assert_true(s == nt_rng_stream("initial.speed"));
	assert_true(s != nt_rng_stream("initial.speed "));
	double u = nt_rng_uniform(7, 123, s, 0);
	assert_true(u > 0 && u < 1);
	/* The same key gives the same variate, whatever came before. */
	for (int i = 0; i < 100; i++)
		nt_rng_uniform(7, (uint64_t)i, s, 0);
	assert_true(u == nt_rng_uniform(7, 123, s, 0));
	/* Each key word matters. */
	assert_true(u != nt_rng_uniform(8, 123, s, 0));
	assert_true(u != nt_rng_uniform(7, 124, s, 0));
	assert_true(u != nt_rng_uniform(7, 123, s + 1, 0));
	assert_true(u != nt_rng_uniform(7, 123, s, 1));
	assert_true(nt_rng_uniform(1, 2, 0, 0) != nt_rng_uniform(2, 1, 0, 0));

	/* A campaign's draws: run i is the same whether drawn alone, after
	 * other runs, or with another parameter added to the list. */
	nt_dispersion a = { .seed = 2024 }, b = { .seed = 2024 };
	nt_err err = { 0 };
	add(&a, "initial.speed", NT_DIST_NORMAL, 12000, 20, 0, 0, "ft/s");
	add(&b, "vehicle.mass", NT_DIST_UNIFORM, 0, 0, 49, 51, "slug");
	add(&b, "initial.speed", NT_DIST_NORMAL, 12000, 20, 0, 0, "ft/s");
	assert_int_equal(nt_dispersion_prepare(&a, &err), 0);
	assert_int_equal(nt_dispersion_prepare(&b, &err), 0);
	double va[1], vb[2], v0[1];
	nt_dispersion_draw(&a, 500, v0);
	for (uint64_t i = 0; i < 500; i++)
		nt_dispersion_draw(&a, i, va);
	nt_dispersion_draw(&a, 500, va);
	nt_dispersion_draw(&b, 500, vb);
	assert_true(va[0] == v0[0]);
	assert_true(vb[1] == va[0]);
	nt_dispersion_free(&a);
	nt_dispersion_free(&b);
}

static void test_uniform_variates(void **state)
{
	(void)state;
	/* Mean 1/2, variance 1/12, and no lag-1 correlation, over runs. */
	double v[N], lag = 0;
	for (int i = 0; i < N; i++)
		v[i] = nt_rng_uniform(99, (uint64_t)i, 5, 0);
	assert_moments(v, N, 0.5, sqrt(1 / 12.0));
	for (int i = 1; i < N; i++)
		lag += (v[i] - 0.5) * (v[i - 1] - 0.5);
	lag /= (N - 1) / 12.0;
	assert_true(fabs(lag) < 4 / sqrt((double)N));
	/* Ten bins, chi-square with 9 degrees of freedom below 27.9 (p =
	 * 0.001). */
	int bins[10] = { 0 };
	for (int i = 0; i < N; i++)
		bins[(int)(v[i] * 10)]++;
	double chi2 = 0;
	for (int k = 0; k < 10; k++)
		chi2 += (bins[k] - N / 10.0) * (bins[k] - N / 10.0) / (N / 10.0);
	assert_true(chi2 < 27.9);
}

/* The inverse of nt_rng_mix64 (the splitmix64 finaliser): the key whose
 * variate has the bits wanted. */
static uint64_t inverse_odd(uint64_t m)
{
	uint64_t x = m; /* Newton's iteration, 6 bits and more a step */
	for (int i = 0; i < 6; i++)
		x *= 2 - m * x;
	return x;
}

/* x from y = x ^ (x >> s): each pass fixes s more high bits. */
static uint64_t unshift(uint64_t y, int s)
{
	uint64_t x = y;
	for (int k = s; k < 64; k += s)
		x = y ^ (x >> s);
	return x;
}

static uint64_t unmix64(uint64_t h)
{
	uint64_t z = unshift(h, 31) * inverse_odd(0x94D049BB133111EBu);
	z = unshift(z, 27) * inverse_odd(0xBF58476D1CE4E5B9u);
	return unshift(z, 30) - 0x9E3779B97F4A7C15u;
}

static void test_variate_extremes(void **state)
{
	(void)state;
	/* The bits of each end: a variate strictly in (0, 1), and a normal
	 * draw within 8.3 sigma (the largest 53-bit value plus 1/2 rounds
	 * to 2^53: u must not become 1 and the quantile inf). */
	static const uint64_t bits[2] = { 0, ~(uint64_t)0 };
	for (int e = 0; e < 2; e++) {
		uint64_t key = unmix64(bits[e]) ^ 0xA54FF53A5F1D36F1u;
		assert_true(nt_rng_mix64(key ^ 0xA54FF53A5F1D36F1u) == bits[e]);
		double u = nt_rng_uniform_at(key, 0);
		assert_true(u > 0 && u < 1);
		double z = nt_normal_quantile(u);
		assert_true(isfinite(z) && fabs(z) < 8.3);
	}
}

static void test_normal_quantile(void **state)
{
	(void)state;
	assert_true(fabs(nt_normal_quantile(0.975) - 1.959963984540054) < 1e-14);
	assert_true(fabs(nt_normal_quantile(0.5)) < 1e-16);
	assert_true(fabs(nt_normal_quantile(1e-10) + 6.361340902404056) < 1e-12);
	for (double x = -8; x <= 8; x += 0.25) {
		double p = nt_normal_cdf(x);
		double back = x < 0 ? nt_normal_quantile(p)
				    : -nt_normal_quantile(nt_normal_cdf(-x));
		assert_true(fabs(back - x) < 1e-12 * (1 + fabs(x)));
	}
}

static void test_distributions(void **state)
{
	(void)state;
	nt_dispersion d = { .seed = 20240611 };
	nt_err err = { 0 };
	add(&d, "initial.flight_path_angle", NT_DIST_NORMAL, -75, 0.1, 0, 0,
	    "deg");
	add(&d, "vehicle.mass", NT_DIST_UNIFORM, 0, 0, 49, 51, "slug");
	add(&d, "atmosphere.density0", NT_DIST_TRUNCATED_NORMAL, 2.5e-6,
	    1.25e-7, 2.4e-6, 2.9e-6, "slug/ft^3");
	add(&d, "initial.body_rates[0]", NT_DIST_TRUNCATED_NORMAL, 20, 0.5,
	    20.6, 22, "rad/s"); /* both bounds in the upper tail */
	assert_int_equal(nt_dispersion_prepare(&d, &err), 0);
	static double v[4][N];
	for (int i = 0; i < N; i++) {
		double x[4];
		nt_dispersion_draw(&d, (uint64_t)i, x);
		for (int k = 0; k < 4; k++)
			v[k][i] = x[k];
	}
	for (int k = 0; k < 4; k++) {
		double m, s;
		nt_dist_moments(&d.p[k].dist, &m, &s);
		assert_moments(v[k], N, m, s);
		if (d.p[k].dist.kind != NT_DIST_NORMAL)
			for (int i = 0; i < N; i++)
				assert_true(v[k][i] >= d.p[k].dist.lo &&
					    v[k][i] <= d.p[k].dist.hi);
	}
	/* The analytic moments themselves: uniform and a symmetric cut. */
	double m, s;
	nt_dist_moments(&d.p[1].dist, &m, &s);
	assert_true(fabs(m - 50) < 1e-12 && fabs(s - 2 / sqrt(12.0)) < 1e-12);
	nt_dist sym = { NT_DIST_TRUNCATED_NORMAL, 0, 1, -1, 1 };
	nt_dist_moments(&sym, &m, &s);
	assert_true(fabs(m) < 1e-15 && fabs(s - 0.5395600937549) < 1e-12);
	nt_dispersion_free(&d);
}

static void test_correlation(void **state)
{
	(void)state;
	nt_dispersion d = { .seed = 3 };
	nt_err err = { 0 };
	add(&d, "initial.speed", NT_DIST_NORMAL, 12000, 20, 0, 0, "ft/s");
	add(&d, "initial.flight_path_angle", NT_DIST_NORMAL, -75, 0.1, 0, 0,
	    "deg");
	add(&d, "vehicle.mass", NT_DIST_UNIFORM, 0, 0, 49, 51, "slug");
	assert_int_equal(nt_dispersion_correlate(&d, "initial.speed",
						 "initial.flight_path_angle",
						 -0.6, 0, &err), 0);
	assert_int_equal(nt_dispersion_prepare(&d, &err), 0);
	static double a[N], b[N], c[N];
	for (int i = 0; i < N; i++) {
		double x[3];
		nt_dispersion_draw(&d, (uint64_t)i, x);
		a[i] = x[0], b[i] = x[1], c[i] = x[2];
	}
	assert_moments(a, N, 12000, 20);
	assert_moments(b, N, -75, 0.1);
	double ma, sa, mb, sb, r = 0;
	moments(a, N, &ma, &sa);
	moments(b, N, &mb, &sb);
	for (int i = 0; i < N; i++)
		r += (a[i] - ma) * (b[i] - mb);
	r /= (N - 1) * sa * sb;
	/* Fisher's z has standard error 1/sqrt(N - 3). */
	assert_true(fabs(atanh(r) - atanh(-0.6)) < 4 / sqrt(N - 3.0));
	/* An uncorrelated parameter keeps its own variates. */
	nt_dispersion e = { .seed = 3 };
	add(&e, "vehicle.mass", NT_DIST_UNIFORM, 0, 0, 49, 51, "slug");
	double y;
	nt_dispersion_draw(&e, 77, &y);
	assert_true(y == c[77]);
	/* An impossible matrix is refused. */
	nt_dispersion f = { .seed = 3 };
	add(&f, "a.x", NT_DIST_NORMAL, 0, 1, 0, 0, "");
	add(&f, "a.y", NT_DIST_NORMAL, 0, 1, 0, 0, "");
	add(&f, "a.z", NT_DIST_NORMAL, 0, 1, 0, 0, "");
	assert_int_equal(
		nt_dispersion_correlate(&f, "a.x", "a.y", 0.9, 0, &err), 0);
	assert_int_equal(
		nt_dispersion_correlate(&f, "a.y", "a.z", 0.9, 0, &err), 0);
	assert_int_equal(
		nt_dispersion_correlate(&f, "a.x", "a.z", -0.9, 0, &err), 0);
	assert_int_not_equal(nt_dispersion_prepare(&f, &err), 0);
	assert_non_null(strstr(err.msg, "not positive definite"));
	nt_dispersion_free(&d);
	nt_dispersion_free(&e);
	nt_dispersion_free(&f);
}

static void test_overrides(void **state)
{
	(void)state;
	nt_dispersion d = { .seed = 1 };
	nt_err err = { 0 };
	add(&d, "initial.speed", NT_DIST_NORMAL, 12000, 20, 0, 0, "ft/s");
	add(&d, "initial.body_rates[2]", NT_DIST_NORMAL, 0, 1, 0, 0, "rad/s");
	add(&d, "initial.body_rates[0]", NT_DIST_NORMAL, 20, 1, 0, 0, "rad/s");
	/* What nt_dispersion_read sets for a component. */
	for (size_t j = 1; j < 3; j++) {
		nt_dispersed *p = &d.p[j];
		snprintf(p->section, sizeof p->section, "initial");
		snprintf(p->key, sizeof p->key, "body_rates");
		p->component = j == 1 ? 2 : 0;
		p->count = 3;
		snprintf(p->vec_tokens[0], sizeof p->vec_tokens[0], "20.0");
		snprintf(p->vec_tokens[1], sizeof p->vec_tokens[1], "0.005");
		snprintf(p->vec_tokens[2], sizeof p->vec_tokens[2], "-0.003");
	}
	assert_int_equal(nt_dispersion_prepare(&d, &err), 0);
	double v[3] = { 12011.123456789012, -0.0031, 20.5 };
	char buf[1024];
	size_t n;
	assert_int_equal(nt_dispersion_overrides(&d, v, buf, sizeof buf, &n), 0);
	assert_int_equal(n, 2);
	assert_string_equal(buf, "initial.speed=12011.1234568 ft/s");
	assert_string_equal(buf + strlen(buf) + 1,
			    "initial.body_rates=20.5 0.005 -0.0031 rad/s");
	assert_int_not_equal(nt_dispersion_overrides(&d, v, buf, 20, &n), 0);
	nt_dispersion_free(&d);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_pure_function),
		cmocka_unit_test(test_uniform_variates),
		cmocka_unit_test(test_variate_extremes),
		cmocka_unit_test(test_normal_quantile),
		cmocka_unit_test(test_distributions),
		cmocka_unit_test(test_correlation),
		cmocka_unit_test(test_overrides),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
