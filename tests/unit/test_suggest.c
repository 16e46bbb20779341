/* test_suggest.c - the nearest name to a mistyped one (suggest.c): an
 * edit of a letter, case, a swap of two letters, and no name when none
 * is close. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "suggest.h"

static void test_nearest(void **state)
{
	(void)state;
	static const char *const keys[] = { "step", "formulation", "min_step",
					    "max_step" };
	assert_string_equal(nt_suggest("stp", keys, 4), "step");
	assert_string_equal(nt_suggest("STEP", keys, 4), "step");
	assert_string_equal(nt_suggest("formulaton", keys, 4), "formulation");
	assert_string_equal(nt_suggest("max-step", keys, 4), "max_step");
	assert_null(nt_suggest("qqqqqqqq", keys, 4));
	assert_null(nt_suggest("step", keys, 0));
	/* two letters swapped are one edit: the key, not a shorter one */
	static const char *const aero[] = { "cd", "cl_alpha", "clp", "cmq" };
	assert_string_equal(nt_suggest("cpl", aero, 4), "clp");
	assert_string_equal(nt_suggest("cqm", aero, 4), "cmq");
	static const char *const initial[] = { "altitude", "latitude" };
	assert_string_equal(nt_suggest("ltaitude", initial, 2), "latitude");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_nearest),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
