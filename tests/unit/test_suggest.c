/* test_suggest.c - the nearest name to a mistyped one (suggest.c): an
 * edit of a letter, case, a swap of two letters, and no name when none
 * is close; and the words of each kind of "did you mean", nothing
 * without a name, and a buffer too small for them. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <string.h>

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

static void test_did_you_mean(void **state)
{
	(void)state;
	char b[64];
	assert_string_equal(nt_did_you_mean(b, sizeof b, "; ", '\'', "step"),
			    "; did you mean 'step'?");
	assert_string_equal(nt_did_you_mean(b, sizeof b, "; ", '[', "policy"),
			    "; did you mean [policy]?");
	assert_string_equal(nt_did_you_mean(b, sizeof b, ", ", '\'', "set"),
			    ", did you mean 'set'?");
	assert_string_equal(nt_did_you_mean(b, sizeof b, " (", '\'', "km"),
			    " (did you mean 'km'?)");
	assert_string_equal(nt_did_you_mean_at(b, sizeof b, "; ", '[',
					       "atmosphere.bse", "a.ini:47"),
			    "; did you mean [atmosphere.bse] (a.ini:47)?");
	assert_string_equal(nt_did_you_mean_at(b, sizeof b, "; ", '[',
					       "policy", NULL),
			    "; did you mean [policy]?");
	/* the buffer is returned, so that a call is a printf argument */
	assert_ptr_equal(nt_did_you_mean(b, sizeof b, "; ", '\'', "x"), b);
}

/* No name near: nothing at all, not even the separator. */
static void test_did_you_mean_nothing(void **state)
{
	(void)state;
	char b[64];
	memset(b, 'x', sizeof b);
	assert_string_equal(nt_did_you_mean(b, sizeof b, "; ", '\'', NULL), "");
	memset(b, 'x', sizeof b);
	assert_string_equal(nt_did_you_mean(b, sizeof b, " (", '[', NULL), "");
	memset(b, 'x', sizeof b);
	assert_string_equal(nt_did_you_mean_at(b, sizeof b, "; ", '[', NULL,
					       "a.ini:47"),
			    "");
	assert_ptr_equal(nt_did_you_mean(b, 1, "; ", '\'', NULL), b);
	/* no buffer: "", and nothing written */
	assert_string_equal(nt_did_you_mean(NULL, 10, "; ", '\'', "x"), "");
	b[0] = 'x';
	assert_string_equal(nt_did_you_mean(b, 0, "; ", '\'', "x"), "");
	assert_int_equal(b[0], 'x');
}

/* Too long for the buffer: cut, and always terminated. */
static void test_did_you_mean_cut(void **state)
{
	(void)state;
	char b[32];
	memset(b, 'x', sizeof b);
	nt_did_you_mean(b, 12, "; ", '\'', "formulation");
	assert_string_equal(b, "; did you m");
	assert_int_equal(b[12], 'x'); /* nothing past len */
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_nearest),
		cmocka_unit_test(test_did_you_mean),
		cmocka_unit_test(test_did_you_mean_nothing),
		cmocka_unit_test(test_did_you_mean_cut),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
