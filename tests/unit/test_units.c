/* test_units.c - unit expressions and config quantities (units.h). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "units.h"

#define FT 0.3048
#define LBM 0.45359237
#define G0 9.80665
#define PI 3.14159265358979323846

/* cmocka 1.1.5's assert_float_equal goes through float, too coarse here. */
static void check_rel(double got, double want, double rel, const char *what)
{
	if (!(fabs(got - want) <= rel * fabs(want)))
		fail_msg("%s: got %.17g, want %.17g (rel %g)", what, got, want,
			 rel);
}

/* noinline: GCC's -Wformat-overflow sees a NULL through inlining under
 * the sanitizers (a false positive). */
__attribute__((noinline)) static void check_has(const char *msg,
					       const char *needle)
{
	if (!strstr(msg, needle))
		fail_msg("message \"%s\" lacks \"%s\"", msg, needle);
}

/* Parse one value that must succeed. */
static double q1(const char *text, const char *expected)
{
	char msg[256];
	double v = NAN;

	if (nt_quantity_parse(text, expected, &v, 1, NULL, msg, sizeof msg))
		fail_msg("'%s' (expected %s) failed: %s", text, expected, msg);
	return v;
}

/* Parse one value that must fail; returns the message (static buffer). */
static const char *q1_fail(const char *text, const char *expected)
{
	static char msg[512];
	double v = 42.0;

	if (!nt_quantity_parse(text, expected, &v, 1, NULL, msg, sizeof msg))
		fail_msg("'%s' (expected %s) was accepted as %g", text,
			 expected, v);
	assert_true(v == 42.0);  /* out untouched on failure */
	assert_true(msg[0] != '\0');
	return msg;
}

typedef struct unit_case {
	const char *name;
	double factor;
	const char *dim_name;
} unit_case;

/* Every unit with its defining factor, and what it measures. */
static const unit_case unit_cases[] = {
	{ "m", 1.0, "length" },
	{ "km", 1000.0, "length" },
	{ "cm", 0.01, "length" },
	{ "mm", 0.001, "length" },
	{ "ft", 0.3048, "length" },
	{ "kft", 304.8, "length" },
	{ "in", 0.0254, "length" },
	{ "mi", 1609.344, "length" },
	{ "nmi", 1852.0, "length" },
	{ "kg", 1.0, "mass" },
	{ "g", 0.001, "mass" },
	{ "slug", LBM * G0 / FT, "mass" },
	{ "lbm", 0.45359237, "mass" },
	{ "s", 1.0, "time" },
	{ "ms", 0.001, "time" },
	{ "min", 60.0, "time" },
	{ "h", 3600.0, "time" },
	{ "rad", 1.0, "angle" },
	{ "deg", PI / 180.0, "angle" },
	{ "arcmin", PI / 10800.0, "angle" },
	{ "arcsec", PI / 648000.0, "angle" },
	{ "K", 1.0, "temperature" },
	{ "degR", 5.0 / 9.0, "temperature" },
	{ "N", 1.0, "force" },
	{ "kN", 1000.0, "force" },
	{ "lbf", LBM * G0, "force" },
	{ "Pa", 1.0, "pressure" },
	{ "kPa", 1000.0, "pressure" },
	{ "hPa", 100.0, "pressure" },
	{ "bar", 1.0e5, "pressure" },
	{ "atm", 101325.0, "pressure" },
	{ "psf", LBM * G0 / (FT * FT), "pressure" },
	{ "psi", LBM * G0 / (0.0254 * 0.0254), "pressure" },
};

static void test_every_unit_factor_and_dimension(void **state)
{
	(void)state;
	for (size_t i = 0; i < sizeof unit_cases / sizeof unit_cases[0]; i++) {
		const unit_case *c = &unit_cases[i];
		char msg[256], name[64];
		nt_unit u;

		if (nt_unit_parse(c->name, &u, msg, sizeof msg))
			fail_msg("'%s': %s", c->name, msg);
		check_rel(u.factor, c->factor, 1e-15, c->name);
		nt_dim_name(u.dim, name, sizeof name);
		if (strcmp(name, c->dim_name))
			fail_msg("'%s' is a %s, want %s", c->name, name,
				 c->dim_name);
	}
}

static void test_exact_feet(void **state)
{
	(void)state;
	assert_true(q1("500000 ft", "ft") == 152400.0);
	assert_true(q1("1 mi", "m") == 1609.344);
	assert_true(q1("3 nmi", "m") == 5556.0);
	assert_true(q1("2 kft", "ft") == 609.6);
}

static void test_slug(void **state)
{
	(void)state;
	check_rel(q1("1 slug", "slug"), 14.5939029372, 1e-9, "slug");
	check_rel(q1("1 lbf", "N"), 4.4482216152605, 1e-13, "lbf");
	check_rel(q1("1 psi", "Pa"), 6894.757293168, 1e-12, "psi");
	check_rel(q1("1 psf", "Pa"), 47.880258980336, 1e-12, "psf");
}

static void test_derived_units(void **state)
{
	(void)state;
	check_rel(q1("2.5033163e-6 slug/ft^3", "kg/m^3"),
		  2.5033163e-6 * 14.5939029372 / (FT * FT * FT), 1e-9,
		  "slug/ft^3");
	check_rel(q1("1.4115668498e16 ft^3/s^2", "m^3/s^2"),
		  1.4115668498e16 * FT * FT * FT, 1e-14, "ft^3/s^2");
	check_rel(q1("32.174 ft/s^2", "m/s^2"), 9.8066352, 1e-12, "ft/s^2");
	check_rel(q1("100 lbf*ft", "N*m"), 135.5817948331400, 1e-13, "lbf*ft");
	check_rel(q1("1 kg.m^2", "slug*ft^2"), 1.0, 0.0, "kg.m^2");
	check_rel(q1("3 s^-1", "1/s"), 3.0, 0.0, "s^-1");
	check_rel(q1("3 m^+2", "m^2"), 3.0, 0.0, "m^+2");
	check_rel(q1("1 kg*m/s^2", "N"), 1.0, 0.0, "kg*m/s^2 is N");
}

static void test_vector(void **state)
{
	const double si = 14.5939029372 * FT * FT;
	const char *texts[] = { "8.0 63.9 64.1 slug*ft^2",
				"8.0, 63.9, 64.1 slug*ft^2",
				"8.0,63.9,64.1\tslug*ft^2 " };
	(void)state;
	for (size_t t = 0; t < 3; t++) {
		double v[3];
		char msg[256];

		if (nt_quantity_parse(texts[t], "kg*m^2", v, 3, NULL, msg,
				      sizeof msg))
			fail_msg("'%s': %s", texts[t], msg);
		check_rel(v[0], 8.0 * si, 1e-9, "Ixx");
		check_rel(v[1], 63.9 * si, 1e-9, "Iyy");
		check_rel(v[2], 64.1 * si, 1e-9, "Izz");
	}
}

static void test_fractions(void **state)
{
	(void)state;
	assert_true(q1("1/16 s", "s") == 0.0625);
	assert_true(q1("-1/8 s", "s") == -0.125);
	assert_true(q1("3/4 in", "m") == 0.75 * 0.0254);
	assert_true(q1("1e1/-4 m", "m") == -2.5);
}

static void test_angles(void **state)
{
	(void)state;
	check_rel(q1("-75 deg", "deg"), -75.0 * PI / 180.0, 1e-15, "deg");
	check_rel(q1("3600 arcsec", "rad"), PI / 180.0, 1e-15, "arcsec");
	check_rel(q1("10 deg/s", "rad/s"), 10.0 * PI / 180.0, 1e-15, "deg/s");
	assert_true(q1("0.5 rad", "deg") == 0.5);
}

/* A bare number is a plain number's, or 0: a dimensional value without
 * its unit is refused, naming the dimension and the key's unit (so that
 * "altitude = 500000" is never taken for metres when ft was meant). */
static void test_bare_numbers(void **state)
{
	(void)state;
	assert_true(q1("5.", NULL) == 5.0);
	assert_true(q1("0.3", "") == 0.3);
	assert_true(q1("0", "ft/s") == 0.0);
	assert_true(q1("-0.0", "deg") == 0.0);
	const char *m = q1_fail("12000", "ft/s");
	check_has(m, "'12000' has no unit");
	check_has(m, "a speed");
	check_has(m, "'12000 ft/s' or '12000 m/s'"); /* meant in which? */
	check_has(q1_fail("  -3.5e2  ", "deg"), "'-3.5e2 deg' or '-3.5e2 rad'");
	assert_null(strstr(q1_fail("4", "m"), " or ")); /* the key's is SI */
	check_has(q1_fail(".5", "slug"), "a mass");
	check_has(q1_fail("+7", "1/s"), "'+7 1/s'");
	check_has(q1_fail("1/16", "s"), "'1/16 s'");
	double v[3];
	char msg[256];
	assert_int_equal(nt_quantity_parse("0 0 0", "ft", v, 3, NULL, msg,
					   sizeof msg), 0);
	assert_int_equal(nt_quantity_parse("0 5 0", "ft", v, 3, NULL, msg,
					   sizeof msg), -1);
	check_has(msg, "'0 5 0 ft'");
}

static void test_angle_is_a_dimension(void **state)
{
	(void)state;
	assert_true(q1("2 1/s", "1/s") == 2.0);
	check_has(q1_fail("2 rad/s", "1/s"), "frequency");
	check_has(q1_fail("2 1/s", "rad/s"), "angular rate");
	check_has(q1_fail("5 ft", "deg"), "angle");
}

static void test_wrong_dimension(void **state)
{
	const char *m;

	(void)state;
	m = q1_fail("12 ft", "ft/s");
	check_has(m, "length");
	check_has(m, "speed");
	check_has(m, "'ft'");
	check_has(m, "m/s");
	check_has(q1_fail("1 slug", "slug*ft^2"), "inertia");
	check_has(q1_fail("1 lbf", "lbf*ft"), "moment or energy");
	check_has(q1_fail("1 m/km", "m/s"), "dimensionless");
	/* A dimensionless value takes no unit, even a dimensionless one. */
	check_has(q1_fail("0.3 ft", NULL), "no unit");
	check_has(q1_fail("0.3 m/km", ""), "no unit");
}

static void test_unknown_unit(void **state)
{
	const char *m;

	(void)state;
	m = q1_fail("12 fts", "ft/s");
	check_has(m, "unknown unit 'fts'");
	check_has(m, "ft");
	check_has(q1_fail("12 ft/sec", "ft/s"), "'sec'");
	check_has(q1_fail("12 KM", "m"),
		  "unknown unit 'KM' (did you mean 'km'?)");
}

static void test_non_finite_rejected(void **state)
{
	const char *bad[] = { "nan", "NaN", "inf", "-INF", "Infinity",
			      "nan(0x1)", "1/inf" };
	(void)state;
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
		check_has(q1_fail(bad[i], "m"), "not a finite number");
	check_has(q1_fail("nan ft", "m"), "'nan'");
	check_has(q1_fail("1/0", "s"), "divides by zero");
	check_has(q1_fail("1/-0.0 s", "s"), "divides by zero");
	check_has(q1_fail("0x1p3", "m"), "hexadecimal");
	check_has(q1_fail("1e999", "m"), "too large");
	check_has(q1_fail("1e308 mi", "m"), "too large");
	check_has(q1_fail("1e300/1e-300", "m"), "too large");
	check_has(q1_fail("1/1e400", "m"), "'1e400' of '1/1e400' is too large");
}

/* A number written as not 0 that no double but 0 is near is refused,
 * as one too large is: strtod reads it as 0, the value it was not. */
static void test_underflow_refused(void **state)
{
	const char *bad[] = { "1e-400", "-2e-324 m", "0.0001e-321",
			      "1e-200/1e200" };
	(void)state;
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
		check_has(q1_fail(bad[i], "m"), "is too small: nearer 0 than "
			  "4.9e-324");
	/* what is 0 as written, and the smallest doubles, are taken */
	const char *good[] = { "0e-400 m", "0.000e999 m", "0/1e-300 m",
			       "3e-324 m", "1e-310 m" };
	for (size_t i = 0; i < sizeof good / sizeof good[0]; i++) {
		double v = -1;
		char msg[256];
		assert_int_equal(nt_quantity_parse(good[i], "m", &v, 1, NULL,
						   msg, sizeof msg), 0);
		assert_true(v >= 0 && v < 1e-300);
	}
}

static void test_bad_numbers(void **state)
{
	(void)state;
	check_has(q1_fail("12ft", "ft"), "'12 ft'");
	check_has(q1_fail("1.2.3", "m"), "'1.2.3' is not a number");
	check_has(q1_fail("1e", "m"), "not a number");
	check_has(q1_fail("-", "m"), "not a number");
	check_has(q1_fail("1/2/3", "m"), "not a number");
	check_has(q1_fail("", "m"), "expected 1 number, found 0");
	check_has(q1_fail("ft", "m"), "found 0 before 'ft'");
}

static void test_count_mismatch(void **state)
{
	double v[3] = { 1, 2, 3 };
	char msg[128];

	(void)state;
	assert_int_equal(nt_quantity_parse("1 2 slug*ft^2", "kg*m^2", v, 3,
					   NULL, msg, sizeof msg), -1);
	check_has(msg, "expected 3 numbers, found 2");
	assert_int_equal(nt_quantity_parse("1 2 3 4", "m", v, 3, NULL, msg,
					   sizeof msg), -1);
	check_has(msg, "expected 3 numbers, found 4");
	assert_int_equal(nt_quantity_parse("1 2 3 4 5 ft", "m", v, 3, NULL,
					   msg, sizeof msg), -1);
	check_has(msg, "found 5");
	assert_int_equal(nt_quantity_parse("1,,2 3", "m", v, 3, NULL, msg,
					   sizeof msg), -1);
	check_has(msg, "','");
	assert_true(v[0] == 1 && v[1] == 2 && v[2] == 3);
}

static void test_trailing_garbage(void **state)
{
	(void)state;
	check_has(q1_fail("12 ft/s xyz", "ft/s"), "unexpected 'xyz' after 'ft/s'");
	check_has(q1_fail("12 # speed", "ft/s"), "unexpected '#'");
	check_has(q1_fail("12,", "ft/s"), "unexpected ','");
	check_has(q1_fail("1 slug * ft^2", "slug*ft^2"), "one word");
}

static void test_unit_syntax_errors(void **state)
{
	const char *bad[] = { "kg/m/s", "m^", "m^x", "m*", "*m", "m**s",
			      "m-s", "1", "2/s", "m^1000", "psi^99",
			      "slug * ft", "m^60*m^60" };
	nt_unit u;
	char msg[256];

	(void)state;
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		if (!nt_unit_parse(bad[i], &u, msg, sizeof msg))
			fail_msg("unit '%s' was accepted", bad[i]);
		assert_true(msg[0] != '\0');
	}
	nt_unit_parse("kg/m/s", &u, msg, sizeof msg);
	check_has(msg, "'kg/m*s'");
	nt_unit_parse("slug * ft", &u, msg, sizeof msg);
	check_has(msg, "blank");
}

static void test_unit_parse_forms(void **state)
{
	nt_unit u, v;
	char name[64];

	(void)state;
	assert_int_equal(nt_unit_parse("", &u, NULL, 0), 0);
	assert_true(u.factor == 1.0);
	assert_string_equal(nt_dim_name(u.dim, name, sizeof name),
			    "dimensionless");
	assert_int_equal(nt_unit_parse("  ft/s\t", &u, NULL, 0), 0);
	assert_true(u.factor == FT);
	assert_int_equal(nt_unit_parse("m.s", &u, NULL, 0), 0);
	assert_int_equal(nt_unit_parse("m*s", &v, NULL, 0), 0);
	assert_true(nt_dim_equal(u.dim, v.dim) && u.factor == v.factor);
	assert_int_equal(nt_unit_parse("s^-1", &u, NULL, 0), 0);
	assert_int_equal(nt_unit_parse("1/s", &v, NULL, 0), 0);
	assert_true(nt_dim_equal(u.dim, v.dim));
	assert_int_equal(nt_unit_parse("kg/m*s", &u, NULL, 0), 0);
	assert_int_equal(u.dim.time, -2);  /* the denominator is a product
					    * (exponents in halves) */
	assert_int_equal(nt_unit_parse("m/m", &u, NULL, 0), 0);
	assert_false(nt_dim_equal(u.dim, v.dim));
}

static void test_rest_mode(void **state)
{
	const char *text = "400000 ft angmom 16 s", *rest = NULL;
	double v = 0, w = 0;
	char msg[128];

	(void)state;
	assert_int_equal(nt_quantity_parse(text, "ft", &v, 1, &rest, msg,
					   sizeof msg), 0);
	assert_true(v == 121920.0);
	assert_string_equal(rest, "angmom 16 s");
	rest += strlen("angmom");
	assert_int_equal(nt_quantity_parse(rest, "s", &w, 1, NULL, msg,
					   sizeof msg), 0);
	assert_true(w == 16.0);

	/* A token that is not a unit is left to the caller (the number
	 * itself must then be 0 or plain: "5 angmom" for a length is a
	 * number without its unit). */
	assert_int_equal(nt_quantity_parse("0 angmom", "ft", &v, 1, &rest,
					   msg, sizeof msg), 0);
	assert_true(v == 0.0);
	assert_string_equal(rest, "angmom");
	assert_string_equal(msg, "");
	assert_int_equal(nt_quantity_parse("5 angmom", "ft", &v, 1, &rest,
					   msg, sizeof msg), -1);
	check_has(msg, "has no unit");
	assert_int_equal(nt_quantity_parse("1 2 3", "", &v, 1, &rest, msg,
					   sizeof msg), 0);
	assert_string_equal(rest, "2 3");
	assert_int_equal(nt_quantity_parse("7 s ", "s", &v, 1, &rest, msg,
					   sizeof msg), 0);
	assert_string_equal(rest, "");
	/* A known unit is still checked. */
	assert_int_equal(nt_quantity_parse("7 ft x", "s", &v, 1, &rest, msg,
					   sizeof msg), -1);
	check_has(msg, "length");
}

static void test_dim_names(void **state)
{
	static const struct {
		const char *unit, *name, *si;
	} cases[] = {
		{ "", "dimensionless", "" },
		{ "ft", "length", "m" },
		{ "slug", "mass", "kg" },
		{ "min", "time", "s" },
		{ "deg", "angle", "rad" },
		{ "degR", "temperature", "K" },
		{ "ft/s", "speed", "m/s" },
		{ "ft/s^2", "acceleration", "m/s^2" },
		{ "ft^2", "area", "m^2" },
		{ "in^3", "volume", "m^3" },
		{ "slug/ft^3", "density", "kg/m^3" },
		{ "slug*ft^2", "inertia", "kg*m^2" },
		{ "deg/s", "angular rate", "rad/s" },
		{ "1/min", "frequency", "1/s" },
		{ "lbf", "force", "N" },
		{ "psf", "pressure", "Pa" },
		{ "lbf*ft", "moment or energy", "N*m" },
		{ "ft^3/s^2", "gravitational parameter", "m^3/s^2" },
	};
	char name[64], si[64];
	nt_unit u, back;

	(void)state;
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		assert_int_equal(nt_unit_parse(cases[i].unit, &u, NULL, 0), 0);
		assert_string_equal(nt_dim_name(u.dim, name, sizeof name),
				    cases[i].name);
		assert_string_equal(nt_dim_si_unit(u.dim, si, sizeof si),
				    cases[i].si);
		/* The SI form is itself a unit of factor 1. */
		assert_int_equal(nt_unit_parse(si, &back, NULL, 0), 0);
		assert_true(nt_dim_equal(back.dim, u.dim));
		assert_true(back.factor == 1.0);
	}
}

static void test_unnamed_dims(void **state)
{
	/* exponents in halves: m^2 kg s^-4 (no name) */
	nt_dim power = { .length = 4, .mass = 2, .time = -8 };
	nt_dim odd = { .time = -4, .temperature = -2 };
	nt_dim sutton = { .length = -2, .mass = 1 }; /* kg^0.5/m */
	char buf[64];
	nt_unit u;

	(void)state;
	assert_string_equal(nt_dim_name(power, buf, sizeof buf), "m^2 kg s^-4");
	assert_string_equal(nt_dim_si_unit(power, buf, sizeof buf),
			    "m^2*kg/s^4");
	assert_int_equal(nt_unit_parse(buf, &u, NULL, 0), 0);
	assert_true(nt_dim_equal(u.dim, power));
	assert_string_equal(nt_dim_si_unit(odd, buf, sizeof buf), "1/s^2*K");
	assert_int_equal(nt_unit_parse(buf, &u, NULL, 0), 0);
	assert_true(nt_dim_equal(u.dim, odd));
	/* half powers: the Sutton-Graves constant's unit, both ways */
	assert_string_equal(nt_dim_si_unit(sutton, buf, sizeof buf),
			    "kg^0.5/m");
	assert_string_equal(nt_dim_name(sutton, buf, sizeof buf),
			    "m^-1 kg^0.5");
	assert_int_equal(nt_unit_parse("kg^0.5/m", &u, NULL, 0), 0);
	assert_true(nt_dim_equal(u.dim, sutton) && u.factor == 1);
	assert_int_equal(nt_unit_parse("slug^0.5/ft", &u, NULL, 0), 0);
	assert_true(nt_dim_equal(u.dim, sutton));
	assert_true(fabs(u.factor - sqrt(0.45359237 * 9.80665 / 0.3048) /
				    0.3048) <= 1e-15 * u.factor);
	assert_int_equal(nt_unit_parse("m^-1.5", &u, NULL, 0), 0);
	assert_int_equal(u.dim.length, -3);
	assert_string_equal(nt_dim_si_unit(u.dim, buf, sizeof buf), "1/m^1.5");
	/* a '.' before a letter still multiplies; other fractions are refused */
	assert_int_equal(nt_unit_parse("kg^2.m", &u, NULL, 0), 0);
	assert_true(u.dim.mass == 4 && u.dim.length == 2);
	assert_int_equal(nt_unit_parse("kg^0.6", &u, buf, sizeof buf), -1);
	assert_non_null(strstr(buf, "whole or half number"));
	assert_int_equal(nt_unit_parse("kg^0.55", &u, NULL, 0), -1);
}

static void test_messages_bounded(void **state)
{
	char msg[12];
	double v = 0;

	(void)state;
	memset(msg, 'X', sizeof msg);
	assert_int_equal(nt_quantity_parse("12 fts", "ft/s", &v, 1, NULL, msg,
					   8), -1);
	assert_int_equal(strlen(msg), 7);
	assert_true(msg[8] == 'X' && msg[11] == 'X');
	assert_int_equal(nt_quantity_parse("12 fts", "ft/s", &v, 1, NULL,
					   NULL, 0), -1);
	memset(msg, 'X', sizeof msg);
	assert_int_equal(nt_unit_parse("fts", &(nt_unit){ 0 }, msg, 1), -1);
	assert_true(msg[0] == '\0' && msg[1] == 'X');
	assert_string_equal(nt_dim_name((nt_dim){ .length = 2 }, msg, 3),
			    "le");
	assert_string_equal(nt_dim_name((nt_dim){ .length = 2 }, NULL, 0), "");
	assert_int_equal(nt_quantity_parse("1", "furlong", &v, 1, NULL, msg,
					   sizeof msg), -1);
	assert_int_equal(nt_quantity_parse(NULL, "m", &v, 1, NULL, msg,
					   sizeof msg), -1);
}

static void test_from_si(void **state)
{
	double v = 0;

	(void)state;
	assert_int_equal(nt_unit_from_si("ft", 152400.0, &v), 0);
	assert_true(v == 500000.0);
	assert_int_equal(nt_unit_from_si("deg", PI, &v), 0);
	check_rel(v, 180.0, 1e-15, "deg");
	assert_int_equal(nt_unit_from_si("", 2.5, &v), 0);
	assert_true(v == 2.5);
	v = 1.0;
	assert_int_equal(nt_unit_from_si("fts", 1.0, &v), -1);
	assert_true(v == 1.0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_every_unit_factor_and_dimension),
		cmocka_unit_test(test_exact_feet),
		cmocka_unit_test(test_slug),
		cmocka_unit_test(test_derived_units),
		cmocka_unit_test(test_vector),
		cmocka_unit_test(test_fractions),
		cmocka_unit_test(test_angles),
		cmocka_unit_test(test_bare_numbers),
		cmocka_unit_test(test_angle_is_a_dimension),
		cmocka_unit_test(test_wrong_dimension),
		cmocka_unit_test(test_unknown_unit),
		cmocka_unit_test(test_non_finite_rejected),
		cmocka_unit_test(test_underflow_refused),
		cmocka_unit_test(test_bad_numbers),
		cmocka_unit_test(test_count_mismatch),
		cmocka_unit_test(test_trailing_garbage),
		cmocka_unit_test(test_unit_syntax_errors),
		cmocka_unit_test(test_unit_parse_forms),
		cmocka_unit_test(test_rest_mode),
		cmocka_unit_test(test_dim_names),
		cmocka_unit_test(test_unnamed_dims),
		cmocka_unit_test(test_messages_bounded),
		cmocka_unit_test(test_from_si),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
