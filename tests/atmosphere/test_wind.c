/* test_wind.c - the us1976 wind: a steady wind (wind_north, wind_east)
 * and a profile varying with altitude (repeated wind_point keys), read
 * through the real core (config validation, the host's unit parser) from
 * in-memory configs, then evaluated through the plugin's ABI.  Checks the
 * NED wind at and between the profile's points and beyond its ends, and
 * that bad profiles (unordered, wrong unit, malformed, both kinds of wind)
 * are refused at create() with a message naming the offending entry. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "model.h"

#define FT 0.3048

/* A NESC-like drop (case 08) with the [atmosphere] keys of a test. */
static const char *const config_head =
	"[simulation]\nend_time = 1 s\nstop_altitude = -1000 ft\n"
	"max_time = 2 s\n"
	"[planet]\nmodel = wgs84\n"
	"[vehicle]\nmass = 1 slug\nlength = 0.5 ft\ndiameter = 0.5 ft\n"
	"inertia = 3.6 3.6 3.6 slug*ft^2\n"
	"[initial]\naltitude = 30000 ft\nvelocity_ned = 0 0 0 ft/s\n"
	"euler_angles = 0 0 0 deg\nbody_rates = 0 0 0 deg/s\n"
	"[aero]\nplugin = constant\nreference_area = 0.1963495 ft^2\n"
	"cd = 0.1\n"
	"[formulation.main]\nplugin = quaternion\n"
	"[policy]\nplugin = fixed\nformulation = main\nstep = 1/64 s\n"
	"[atmosphere]\nplugin = us1976\n";

typedef struct loaded {
	nt_model m;
	int rc;
	nt_err err;
} loaded;

static loaded *load(const char *atmosphere_keys)
{
	loaded *l = calloc(1, sizeof *l);
	assert_non_null(l);
	size_t n = strlen(config_head) + strlen(atmosphere_keys) + 1;
	char *text = malloc(n);
	assert_non_null(text);
	snprintf(text, n, "%s%s", config_head, atmosphere_keys);
	nt_model_options opt = { .config_path = "wind-test.ini",
				 .config_text = text };
	l->rc = nt_model_load(&l->m, &opt, &l->err);
	free(text);
	return l;
}

static void unload(loaded *l)
{
	if (l->rc == 0)
		nt_model_free(&l->m);
	free(l);
}

/* The NED wind (ft/s) at altitude h_ft. */
static void wind_at(const loaded *l, double h_ft, double w[3])
{
	const nt_slot *s = &l->m.atmosphere;
	const nt_atmosphere_ops *ops = s->plugin->desc->ops;
	nt_atmo_query q = { .altitude = h_ft * FT };
	nt_atmosphere a;
	nt_err err = { { 0 } };
	int rc = ops->eval(s->inst, &q, &a, &err);
	if (rc)
		print_error("eval at %g ft: %s\n", h_ft, err.msg);
	assert_int_equal(rc, 0);
	for (int i = 0; i < 3; i++)
		w[i] = a.wind_ned[i] / FT;
}

static void expect_wind(const loaded *l, double h_ft, double n, double e)
{
	double w[3];
	wind_at(l, h_ft, w);
	if (fabs(w[0] - n) > 1e-9 || fabs(w[1] - e) > 1e-9 || w[2] != 0)
		print_error("at %g ft: wind %.12g %.12g %.12g ft/s, expected "
			    "%.12g %.12g 0\n", h_ft, w[0], w[1], w[2], n, e);
	assert_true(fabs(w[0] - n) <= 1e-9 && fabs(w[1] - e) <= 1e-9);
	assert_true(w[2] == 0);
}

static void expect_refused(const char *keys, const char *const *words)
{
	loaded *l = load(keys);
	if (l->rc == 0)
		print_error("accepted: %s\n", keys);
	assert_int_not_equal(l->rc, 0);
	for (size_t i = 0; words[i]; i++) {
		if (!strstr(l->err.msg, words[i]))
			print_error("'%s' not in: %s\n", words[i], l->err.msg);
		assert_non_null(strstr(l->err.msg, words[i]));
	}
	unload(l);
}

static void test_still(void **state)
{
	(void)state;
	loaded *l = load("");
	assert_int_equal(l->rc, 0);
	for (double h = -1000; h <= 40000; h += 5000)
		expect_wind(l, h, 0, 0);
	unload(l);
}

static void test_steady(void **state)
{
	(void)state;
	loaded *l = load("wind_north = -5 ft/s\nwind_east = 20 ft/s\n");
	assert_int_equal(l->rc, 0);
	for (double h = -1000; h <= 400000; h += 25000)
		expect_wind(l, h, -5, 20);
	unload(l);
}

/* NESC case 08: W_E = -20 + 0.003 h ft/s. */
static void test_nesc_shear(void **state)
{
	(void)state;
	loaded *l = load("wind_point = 0 ft 0 -20 ft/s\n"
			 "wind_point = 30000 ft 0 70 ft/s\n");
	assert_int_equal(l->rc, 0);
	static const double h[] = { 0, 1, 6666.666666666667, 10000, 16291,
				    29999, 30000 };
	for (size_t i = 0; i < sizeof h / sizeof *h; i++)
		expect_wind(l, h[i], 0, -20 + 0.003 * h[i]);
	expect_wind(l, -500, 0, -20);   /* constant beyond the ends */
	expect_wind(l, 35000, 0, 70);
	expect_wind(l, 300000, 0, 70);
	unload(l);
}

/* Three points, both components, mixed units, commas allowed. */
static void test_profile(void **state)
{
	(void)state;
	loaded *l = load("wind_point = 1 km, 10 -10 m/s\n"
			 "wind_point = 5000 ft  0 0 ft/s\n"
			 "wind_point = 10000 ft -30 60 ft/s\n");
	assert_int_equal(l->rc, 0);
	double n1 = 10 / FT, e1 = -10 / FT, h1 = 1000 / FT;
	expect_wind(l, h1, n1, e1); /* at the points */
	expect_wind(l, 5000, 0, 0);
	expect_wind(l, 10000, -30, 60);
	double u = (4000 - h1) / (5000 - h1); /* between them */
	expect_wind(l, 4000, n1 * (1 - u), e1 * (1 - u));
	expect_wind(l, 7500, -15, 30);
	expect_wind(l, 9000, -24, 48);
	expect_wind(l, 0, n1, e1); /* beyond the ends */
	expect_wind(l, 20000, -30, 60);
	unload(l);
}

/* One point: a steady wind written as a profile. */
static void test_one_point(void **state)
{
	(void)state;
	loaded *l = load("wind_point = 2000 ft 3 4 ft/s\n");
	assert_int_equal(l->rc, 0);
	expect_wind(l, 0, 3, 4);
	expect_wind(l, 2000, 3, 4);
	expect_wind(l, 90000, 3, 4);
	unload(l);
}

static void test_bad_profiles(void **state)
{
	(void)state;
	expect_refused("wind_point = 0 ft 0 -20 ft/s\n"
		       "wind_point = 30000 ft 0 70 ft/s\n"
		       "wind_point = 20000 ft 0 40 ft/s\n",
		       (const char *const[]){ "wind-test.ini:31: [atmosphere] "
					      "wind_point = 20000 ft 0 40 ft/s "
					      "(occurrence 3 of 3): plugin "
					      "'us1976'",
					      "'30000 ft 0 70 ft/s'",
					      "increase strictly", NULL });
	expect_refused("wind_point = 0 ft 0 -20 ft/s\n"
		       "wind_point = 0 ft 0 70 ft/s\n",
		       (const char *const[]){ "wind-test.ini:30: [atmosphere] "
					      "wind_point = 0 ft 0 70 ft/s "
					      "(occurrence 2 of 2)",
					      "increase strictly", NULL });
	expect_refused("wind_point = 0 ft 0 -20 ft\n",
		       (const char *const[]){ "wind_point = 0 ft 0 -20 ft "
					      "(occurrence 1 of 1)", "north",
					      "'ft' is a length", NULL });
	expect_refused("wind_point = 0 ft/s 0 -20 ft/s\n",
		       (const char *const[]){ "(occurrence 1 of 1)",
					      "'ft/s' is a speed", NULL });
	expect_refused("wind_point = 0 ft 0 -20 furlong/s\n",
		       (const char *const[]){ "(occurrence 1 of 1)",
					      "furlong", NULL });
	expect_refused("wind_point = 0 ft 5 ft/s\n",
		       (const char *const[]){ "(occurrence 1 of 1)",
					      "expected 'ALTITUDE NORTH EAST'",
					      NULL });
	expect_refused("wind_point = 0 ft 5 6 7 ft/s\n",
		       (const char *const[]){ "expected 'ALTITUDE NORTH EAST'",
					      NULL });
	expect_refused("wind_point = 0 ft north 6 ft/s\n",
		       (const char *const[]){ "(occurrence 1 of 1)", "north",
					      NULL });
	expect_refused("wind_east = 20 ft/s\n"
		       "wind_point = 0 ft 0 -20 ft/s\n",
		       (const char *const[]){ "wind-test.ini:30: [atmosphere] "
					      "wind_point = 0 ft 0 -20 ft/s",
					      "steady wind", "not both", NULL });
	/* finite, but no air speed a flight can take: the bound of
	 * wind_north and wind_east */
	expect_refused("wind_point = 0 ft 0 -20 ft/s\n"
		       "wind_point = 30000 ft 0 1e300 ft/s\n",
		       (const char *const[]){ "wind-test.ini:30: [atmosphere] "
					      "wind_point = 30000 ft 0 1e300 "
					      "ft/s (occurrence 2 of 2)",
					      "east component: 3.048e+299 m/s",
					      "must be in [-10000 m/s, 10000 "
					      "m/s]", NULL });
	expect_refused("wind_point = 0 ft -10001 0 m/s\n",
		       (const char *const[]){ "north component: -10001 m/s",
					      "must be in", NULL });
}

/* A steady wind of 1e300 m/s is finite: refused by its declared range,
 * at its line, with its value and unit, before any flight; the bound
 * itself is flown. */
static void test_wind_range(void **state)
{
	(void)state;
	expect_refused("wind_east = 1e300 m/s\n",
		       (const char *const[]){ "wind-test.ini:",
					      "[atmosphere] wind_east = 1e300 "
					      "m/s: must be in [-10000 m/s, "
					      "10000 m/s]", NULL });
	expect_refused("wind_north = -3.3e4 ft/s\n",
		       (const char *const[]){ "[atmosphere] wind_north = "
					      "-3.3e4 ft/s: must be in",
					      NULL });
	loaded *l = load("wind_north = -10000 m/s\nwind_east = 1e4 m/s\n");
	assert_int_equal(l->rc, 0);
	expect_wind(l, 1000, -10000 / FT, 10000 / FT);
	unload(l);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_still),
		cmocka_unit_test(test_steady),
		cmocka_unit_test(test_nesc_shear),
		cmocka_unit_test(test_profile),
		cmocka_unit_test(test_one_point),
		cmocka_unit_test(test_bad_profiles),
		cmocka_unit_test(test_wind_range),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
