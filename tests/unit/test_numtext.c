/* test_numtext.c - numbers as text (numtext.c, nutate.h "writing
 * numbers"): nutate_format_g and nutate_format_f write byte for byte what
 * glibc's snprintf writes, for every precision, on random doubles of every
 * magnitude (the exact path and the fallback), on decimal numbers whose
 * digits end in ties, and on the edges (zeros, powers of two and ten,
 * subnormals, non-finite); nutate_round_* is strtod of that text; and
 * nutate_format_shortest reads back exactly with no fewer digits
 * possible, on the same doubles and on those its method treats apart. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numtext.h" /* nt_write_cells */
#include "nutate/nutate.h"

static uint64_t rng_state = 0x9e3779b97f4a7c15ull;

static uint64_t next_u64(void)
{
	uint64_t x = rng_state;
	x ^= x << 13;
	x ^= x >> 7;
	x ^= x << 17;
	return rng_state = x;
}

static double from_bits(uint64_t b)
{
	double x;
	memcpy(&x, &b, sizeof x);
	return x;
}

/* The i-th test number: random bit patterns (every magnitude), random
 * mantissas between 2^-80 and 2^80, and short decimals (ties in the
 * digits printf drops). */
static double sample(int i)
{
	uint64_t r = next_u64();
	switch (i % 3) {
	case 0:
		return from_bits(r);
	case 1:
		return ldexp((double)(r >> 11) / 9007199254740992.0,
			     (int)(next_u64() % 161) - 80) *
		       (r & 1 ? -1 : 1);
	default: {
		static const double scale[] = { 1, 10, 100, 1e3, 1e4, 1e6,
						1e9, 1e12, 1e15 };
		double v = (double)(r % 100000000000000ull) /
			   scale[next_u64() % 9];
		return r & 2 ? -v : v;
	}
	}
}

static const double edges[] = {
	0.0, -0.0, 1.0, -1.0, 0.5, 1.5, 2.5, 0.125, 0.375, 1e-5, 1e-4,
	9.9999999999995, 999999999999.5, 1234567890125.0, 0.1, 0.2, 0.3,
	1e15, 1e16, 1e17, 1e18, 1e19, 1e22, 1e23, 9007199254740993.0,
	4503599627370496.0, 5e-324, 2.2250738585072014e-308, DBL_MAX,
	DBL_MIN, 1e-13, 1e-14, 123456.5, 0.00012345, 99.5, 0.95, 0.05,
	40.9178410661, 7.450580596923828e-09, 9.5, 0.999999999999999,
	HUGE_VAL, -HUGE_VAL,
};
#define N_EDGES (sizeof edges / sizeof edges[0])

static void check_g(double x, int precision)
{
	char want[512], got[512];
	int nw = snprintf(want, sizeof want, "%.*g", precision, x);
	int ng = nutate_format_g(got, sizeof got, x, precision);
	if (strcmp(want, got) != 0 || nw != ng)
		fail_msg("%%.%dg of %a: printf '%s', nutate '%s'", precision, x,
			 want, got);
	double r = nutate_round_g(x, precision), s = strtod(want, NULL);
	if (memcmp(&r, &s, sizeof r) != 0)
		fail_msg("round_g(%a, %d): %a, strtod %a", x, precision, r, s);
}

static void check_f(double x, int decimals)
{
	char want[512], got[512];
	int nw = snprintf(want, sizeof want, "%.*f", decimals, x);
	int ng = nutate_format_f(got, sizeof got, x, decimals);
	if (strcmp(want, got) != 0 || nw != ng)
		fail_msg("%%.%df of %a: printf '%s', nutate '%s'", decimals, x,
			 want, got);
	double r = nutate_round_f(x, decimals), s = strtod(want, NULL);
	if (memcmp(&r, &s, sizeof r) != 0)
		fail_msg("round_f(%a, %d): %a, strtod %a", x, decimals, r, s);
}

static void g_matches_printf(void **state)
{
	(void)state;
	for (size_t i = 0; i < N_EDGES; i++)
		for (int p = 0; p <= 18; p++)
			check_g(edges[i], p);
	for (int i = 0; i < 30000; i++) {
		double x = sample(i);
		if (isnan(x))
			continue;
		for (int p = 1; p <= 17; p++)
			check_g(x, p);
	}
	check_g(NAN, 12);
}

static void f_matches_printf(void **state)
{
	(void)state;
	for (size_t i = 0; i < N_EDGES; i++)
		for (int d = 0; d <= 17; d++)
			if (fabs(edges[i]) < 1e30)
				check_f(edges[i], d);
	for (int i = 0; i < 30000; i++) {
		double x = sample(i);
		if (isnan(x) || fabs(x) > 1e30)
			continue;
		for (int d = 0; d <= 17; d++)
			check_f(x, d);
	}
}

/* The significant digits of a %e or shortest text, and their count. */
static int digits_of(const char *s, char *out)
{
	int n = 0;
	for (; *s && *s != 'e'; s++)
		if (*s >= '0' && *s <= '9' && (n || *s != '0'))
			out[n++] = *s;
	while (n > 1 && out[n - 1] == '0')
		n--;
	out[n] = '\0';
	return n;
}

static void check_shortest(double x)
{
	char got[64], e[64], dg[32], de[32];
	int n = nutate_format_shortest(got, sizeof got, x);
	assert_int_equal(strlen(got), (size_t)n);
	double back = strtod(got, NULL);
	if (memcmp(&back, &x, sizeof x) != 0)
		fail_msg("shortest of %a is '%s': reads back as %a", x, got,
			 back);
	if (x == 0)
		return;
	int count = digits_of(got, dg);
	/* No fewer digits read back: the nearest with one digit less
	 * (printf's) does not. */
	if (count > 1) {
		snprintf(e, sizeof e, "%.*e", count - 2, x);
		if (strtod(e, NULL) == x)
			fail_msg("shortest of %a is '%s', but '%s' reads back",
				 x, got, e);
	}
	/* Of those digits, the nearest: printf's, but at the power of two
	 * where the gap below is half the gap above. */
	snprintf(e, sizeof e, "%.*e", count - 1, x);
	digits_of(e, de);
	uint64_t b;
	memcpy(&b, &x, sizeof b);
	if (strcmp(dg, de) != 0 && (b & ((1ull << 52) - 1)) != 0)
		fail_msg("shortest of %a is '%s', printf's nearest '%s'", x,
			 got, e);
	/* The layout, character for character: printf's %f of those digits
	 * in fixed notation, its %e beyond. */
	if (strcmp(dg, de) == 0) {
		int X = atoi(strchr(e, 'e') + 1);
		char ref[400];
		if (X >= -4 && X < 16)
			snprintf(ref, sizeof ref, "%.*f",
				 count - 1 - X > 0 ? count - 1 - X : 0, x);
		else
			snprintf(ref, sizeof ref, "%s", e);
		if (strcmp(got, ref) != 0)
			fail_msg("shortest of %a is '%s', laid out as '%s'", x,
				 got, ref);
	}
	/* Fixed notation from 1e-4 to below 1e16, as documented. */
	double a = fabs(x);
	int fixed = strchr(got, 'e') == NULL;
	if (fixed != (back != 0 && a >= 1e-4 && a < 1e16) &&
	    !(a > 9.99999999999999e15 && a < 1e16) &&
	    !(a > 9.99999999999999e-5 && a < 1e-4))
		fail_msg("shortest of %a is '%s': notation", x, got);
}

static void shortest_reads_back(void **state)
{
	(void)state;
	for (size_t i = 0; i < N_EDGES; i++)
		if (isfinite(edges[i]))
			check_shortest(edges[i]);
	for (int i = 0; i < 200000; i++) {
		double x = sample(i);
		if (isfinite(x))
			check_shortest(x);
	}
	char s[16];
	nutate_format_shortest(s, sizeof s, -0.0);
	assert_string_equal(s, "-0");
	nutate_format_shortest(s, sizeof s, 0.1);
	assert_string_equal(s, "0.1");
	nutate_format_shortest(s, sizeof s, 1e16);
	assert_string_equal(s, "1e+16");
	nutate_format_shortest(s, sizeof s, 2.5e-7);
	assert_string_equal(s, "2.5e-07");
	nutate_format_shortest(s, sizeof s, 1234567.0);
	assert_string_equal(s, "1234567");
	nutate_format_shortest(s, sizeof s, -HUGE_VAL);
	assert_string_equal(s, "-inf");
	nutate_format_shortest(s, sizeof s, NAN);
	assert_string_equal(s, "nan");
}

/* Whether a text of `count` significant digits reads back as x: the
 * nearest such (printf's) and the two beside it, which at a power of two,
 * where the gap below is half the gap above, may read back when the
 * nearest does not. */
static int fewer_digits_read_back(double x, int count)
{
	char e[64], t[64];
	snprintf(e, sizeof e, "%.*e", count - 1, x);
	char *exp = strchr(e, 'e');
	uint64_t d = 0;
	for (const char *c = e; c < exp; c++)
		if (*c >= '0' && *c <= '9')
			d = d * 10 + (uint64_t)(*c - '0');
	for (int k = -1; k <= 1; k++) {
		snprintf(t, sizeof t, "%llue%d", (unsigned long long)(d + k),
			 atoi(exp + 1) - (count - 1));
		if (strtod(t, NULL) == fabs(x))
			return 1;
	}
	return 0;
}

/* Every power of two, normal and subnormal (where the spacing of the
 * doubles halves below it, and the interval that reads back is lopsided):
 * reads back, no text of one digit fewer does, and of its digits it is
 * the nearest (printf's, ties to even) whenever that one reads back. */
static void shortest_at_powers_of_two(void **state)
{
	(void)state;
	for (int e = -1074; e <= 1023; e++) {
		double x = ldexp(1.0, e);
		char got[64], dg[32], e_text[64], de[32];
		nutate_format_shortest(got, sizeof got, x);
		if (strtod(got, NULL) != x)
			fail_msg("shortest of 2^%d is '%s': does not read back",
				 e, got);
		int count = digits_of(got, dg);
		if (count > 1 && fewer_digits_read_back(x, count - 1))
			fail_msg("shortest of 2^%d is '%s': %d digits read back",
				 e, got, count - 1);
		snprintf(e_text, sizeof e_text, "%.*e", count - 1, x);
		digits_of(e_text, de);
		if (strtod(e_text, NULL) == x && strcmp(dg, de) != 0)
			fail_msg("shortest of 2^%d is '%s', but the nearest '%s' "
				 "reads back", e, got, e_text);
	}
}

/* The paths of the digits' method apart from the general one: the
 * smallest subnormals (a scaled value of one or two digits), integers
 * below 2^53 (their own digits), and short decimals (whose digits end in
 * zeros the method must drop). */
static void shortest_small_and_short(void **state)
{
	(void)state;
	for (uint64_t t = 1; t < 20000; t++)
		check_shortest(from_bits(t));
	for (int i = 1; i < 20000; i++) {
		check_shortest((double)i * 1000);
		check_shortest(i / 1000.0);
		check_shortest(i * 1e-7);
		check_shortest(9007199254740992.0 - i);
	}
}

/* The shortest text of x (finite, not zero, no power of two) found by
 * search, apart from the library's digits: the fewest significant digits
 * P whose nearest decimal (printf's %.*e, ties to even) reads back as x
 * (with its interval even, the nearest of P digits reads back when any
 * does), laid out as printf's %f of those digits from 1e-4 to below 1e16
 * and as its %e beyond. */
static void shortest_by_search(double x, char *out, size_t cap)
{
	char e[64];
	int P = 1;
	for (; P < 17; P++) {
		snprintf(e, sizeof e, "%.*e", P - 1, x);
		if (strtod(e, NULL) == x)
			break;
	}
	snprintf(e, sizeof e, "%.*e", P - 1, x);
	char dg[32];
	int count = digits_of(e, dg); /* P less the zeros that end them */
	int X = atoi(strchr(e, 'e') + 1);
	if (X >= -4 && X < 16)
		snprintf(out, cap, "%.*f", count - 1 - X > 0 ? count - 1 - X : 0,
			 x);
	else if (count < P) /* %e's zeros dropped */
		snprintf(out, cap, "%.*e", count - 1, x);
	else
		snprintf(out, cap, "%s", e);
}

static void check_by_search(double x)
{
	char want[400], got[64];
	uint64_t b;
	memcpy(&b, &x, sizeof b);
	if (!isfinite(x) || x == 0 || (b & ((1ull << 52) - 1)) == 0)
		return;
	shortest_by_search(x, want, sizeof want);
	nutate_format_shortest(got, sizeof got, x);
	if (strcmp(want, got) != 0)
		fail_msg("shortest of %a is '%s', by search '%s'", x, got, want);
}

/* The writer's paths (the digits of the near path or the regular one; 15
 * to 17 digits, fewer, an integer's; fixed notation, 0.000ddd and the
 * exponent's) against the search: a trajectory's numbers, mostly of 15 to
 * 17 digits, short decimals and integers of every size, the neighbours
 * of the powers of ten where the notation changes, and every magnitude. */
static void shortest_matches_search(void **state)
{
	(void)state;
	for (int i = 0; i < 60000; i++) {
		uint64_t r = next_u64();
		double m = (double)(r >> 11) / 9007199254740992.0;
		check_by_search(ldexp(m, (int)(next_u64() % 80) - 40));
		check_by_search(-from_bits(next_u64()));
		double v = (double)(r % 100000000000ull) *
			   pow(10, (int)(next_u64() % 40) - 30);
		check_by_search(v);
		check_by_search((double)(next_u64() >> (next_u64() % 64)));
	}
	for (int e = -10; e <= 20; e++) {
		double x = pow(10, e), up = x, down = x;
		for (int k = 0; k < 200; k++) {
			check_by_search(up);
			check_by_search(down);
			up = nextafter(up, INFINITY);
			down = nextafter(down, 0);
		}
	}
}

/* A row's cells: each number as nutate_format_shortest writes it, -0 as
 * 0 and a NaN as nothing, between commas. */
static void cells_are_shortest(void **state)
{
	(void)state;
	static const double specials[] = { 0.0, -0.0, NAN, -NAN, HUGE_VAL,
					   -HUGE_VAL, 5e-324, -0x1p-1030,
					   0.0625, -75, 12000 };
	for (int row = 0; row < 20000; row++) {
		double v[40];
		char got[40 * 48], want[40 * 48];
		size_t n = 1 + next_u64() % 40, used = 0;
		for (size_t k = 0; k < n; k++) {
			uint64_t r = next_u64();
			v[k] = r % 4 ? sample((int)r)
				     : specials[r / 4 % (sizeof specials /
							   sizeof *specials)];
			if (k)
				want[used++] = ',';
			if (isnan(v[k]))
				continue;
			used += (size_t)nutate_format_shortest(
				want + used, sizeof want - used,
				v[k] == 0 ? 0.0 : v[k]);
		}
		size_t len = (size_t)(nt_write_cells(got, v, n) - got);
		if (len != used || memcmp(got, want, used) != 0)
			fail_msg("cells '%.*s', each alone '%.*s'", (int)len, got,
				 (int)used, want);
	}
}

/* A short buffer: a NUL-terminated prefix and the whole length, as
 * snprintf. */
static void short_buffers(void **state)
{
	(void)state;
	char s[5] = "xxxx";
	assert_int_equal(nutate_format_g(s, sizeof s, 3.14159265, 12), 10);
	assert_string_equal(s, "3.14");
	assert_int_equal(nutate_format_f(s, sizeof s, -2.5, 3), 6);
	assert_string_equal(s, "-2.5");
	assert_int_equal(nutate_format_shortest(s, sizeof s, 0.125), 5);
	assert_string_equal(s, "0.12");
	assert_int_equal(nutate_format_shortest(NULL, 0, 0.125), 5);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(g_matches_printf),
		cmocka_unit_test(f_matches_printf),
		cmocka_unit_test(shortest_reads_back),
		cmocka_unit_test(shortest_at_powers_of_two),
		cmocka_unit_test(shortest_small_and_short),
		cmocka_unit_test(shortest_matches_search),
		cmocka_unit_test(cells_are_shortest),
		cmocka_unit_test(short_buffers),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
