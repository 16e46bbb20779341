/* test_finite.c - the first refused number of a struct of results, named
 * with its value and unit (finite.c): by the record of a state
 * (nt_event_finite), whose aero loads count only when they were
 * evaluated and whose finite numbers that overflow when added name the
 * largest; and by a list with a rule for numbers below 0, where -0 is
 * 0.  The atmosphere's and the mass plugin's refusals are flown by the
 * catalogue (tests/bad/atmosphere-*.ini, mass-*.ini). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "finite.h"
#include "simulation.h"

/* A record that passes: every number 0 but a unit quaternion's. */
static nt_event_record good_record(void)
{
	nt_event_record r;
	memset(&r, 0, sizeof r);
	r.state.q[3] = 1;
	return r;
}

static void check_refused(const nt_event_record *r, const char *expected)
{
	char what[96] = "";
	assert_int_equal(nt_event_finite(r, what, sizeof what), -1);
	assert_string_equal(what, expected);
}

static void test_record_names_the_number(void **state)
{
	(void)state;
	nt_event_record r = good_record();
	char what[96] = "";
	assert_int_equal(nt_event_finite(&r, what, sizeof what), 0);
	r.env.mach = INFINITY;
	check_refused(&r, "Mach number = inf, not a finite number");
	r.state.V[1] = NAN; /* before the Mach number in the list */
	check_refused(&r, "velocity[1] = nan m/s, not a finite number");
	r = good_record();
	r.body.inertia[1][2] = -INFINITY;
	check_refused(&r, "inertia[1][2] = -inf kg*m^2, not a finite number");
}

static void test_record_aero_only_when_evaluated(void **state)
{
	(void)state;
	nt_event_record r = good_record();
	char what[96] = "";
	r.env.aero.moment[2] = NAN; /* not evaluated: not written either */
	assert_int_equal(nt_event_finite(&r, what, sizeof what), 0);
	r.env.has_aero = 1;
	check_refused(&r, "aerodynamic moment[2] = nan N*m, not a finite "
			  "number");
}

static void test_record_overflow_names_largest(void **state)
{
	(void)state;
	nt_event_record r = good_record();
	r.env.air.pressure = 1e308;
	r.env.dynamic_pressure = 1.5e308;
	check_refused(&r, "dynamic pressure = 1.5e+308 Pa, too large: its "
			  "numbers overflow when added");
}

typedef struct two {
	double level, shift[3];
} two;

static const nt_number_field two_numbers[] = {
	{ "level", "K", offsetof(two, level), 1, "below 0 (none is)" },
	{ "shift", "m/s", offsetof(two, shift), 3, NULL },
};

static void test_below_zero_rule(void **state)
{
	(void)state;
	nt_number_refusal bad;
	char what[64];
	two t = { -0.0, { -5, 0, 0 } }; /* -0 is 0; a shift may be below 0 */
	assert_int_equal(nt_number_refused(two_numbers, 2, &t, "huge", &bad),
			 0);
	t.level = -300;
	assert_int_equal(nt_number_refused(two_numbers, 2, &t, "huge", &bad),
			 1);
	nt_number_refusal_text(&bad, what, sizeof what);
	assert_string_equal(what, "level = -300 K");
	assert_string_equal(bad.why, "below 0 (none is)");
	t = (two){ 1, { 0, 1e308, 1e308 } }; /* the first of equals */
	assert_int_equal(nt_number_refused(two_numbers, 2, &t, NULL, &bad), 0);
	assert_int_equal(nt_number_refused(two_numbers, 2, &t, "huge", &bad),
			 1);
	nt_number_refusal_text(&bad, what, sizeof what);
	assert_string_equal(what, "shift[1] = 1e+308 m/s");
	assert_string_equal(bad.why, "huge");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_record_names_the_number),
		cmocka_unit_test(test_record_aero_only_when_evaluated),
		cmocka_unit_test(test_record_overflow_names_largest),
		cmocka_unit_test(test_below_zero_rule),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
