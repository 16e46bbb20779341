/* test_error.c - error messages that do not fit their 512 bytes
 * (error.c): the middle is cut, the start (where) and the end (why)
 * are kept, by nt_err_set, nt_err_wrap and nt_msg_format alike, and the
 * cuts fall between UTF-8 characters; and the message of a plugin's
 * failure that came without one (nt_err_no_message). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <string.h>

#include "error.h"

static void check_has(const char *msg, const char *needle)
{
	if (!strstr(msg, needle))
		fail_msg("message \"%s\" lacks \"%s\"", msg, needle);
}

static void check_ends(const char *msg, const char *end)
{
	size_t n = strlen(msg), k = strlen(end);
	if (n < k || strcmp(msg + n - k, end) != 0)
		fail_msg("message \"%s\" does not end with \"%s\"", msg, end);
}

static void test_short_messages_whole(void **state)
{
	(void)state;
	nt_err err;
	assert_int_equal(nt_err_set(&err, "%s:%d: bad", "a.ini", 3), NT_EINVAL);
	assert_string_equal(err.msg, "a.ini:3: bad");
	nt_err_wrap(&err, "[%s]", "vehicle");
	assert_string_equal(err.msg, "[vehicle]: a.ini:3: bad");
}

/* A 1000-character path in front of the reason: the reason stays. */
static void test_long_context_keeps_reason(void **state)
{
	(void)state;
	char path[1001];
	memset(path, 'p', 1000);
	path[0] = '/';
	path[1000] = '\0';
	nt_err err;
	nt_err_set(&err, "%s: cannot open: No such file or directory", path);
	assert_int_equal(strlen(err.msg), sizeof err.msg - 1);
	assert_true(strncmp(err.msg, "/ppp", 4) == 0);
	check_has(err.msg, " ... ");
	check_ends(err.msg, "cannot open: No such file or directory");

	/* wrapping with a long context: the old message's end survives */
	nt_err_set(&err, "the cause at the end");
	nt_err_wrap(&err, "%s:12: [atmosphere]", path);
	assert_int_equal(strlen(err.msg), sizeof err.msg - 1);
	check_ends(err.msg, ":12: [atmosphere]: the cause at the end");

	/* wrapping many times: every wrap keeps the cause */
	nt_err_set(&err, "THE CAUSE");
	for (int i = 0; i < 40; i++)
		nt_err_wrap(&err, "context number %d of a deep stack", i);
	check_ends(err.msg, ": THE CAUSE");
	assert_true(strncmp(err.msg, "context number 39", 17) == 0);
	assert_true(strlen(err.msg) < sizeof err.msg);
}

static void test_format_small_buffers(void **state)
{
	(void)state;
	char buf[32];
	nt_msg_format(buf, sizeof buf, "%s", "short");
	assert_string_equal(buf, "short");
	nt_msg_format(buf, sizeof buf, "%s%s", "where-where-where-where-where:",
		      " why-why-why-why-why-why-why-why-end");
	assert_int_equal(strlen(buf), sizeof buf - 1);
	check_ends(buf, "-end");
	check_has(buf, " ... ");
	char tiny[5];
	nt_msg_format(tiny, sizeof tiny, "%s", "abcdefghij");
	assert_string_equal(tiny, "ghij"); /* too small for both ends */
	char one[1];
	nt_msg_format(one, sizeof one, "%s", "abc");
	assert_string_equal(one, "");
}

/* A cut never splits a UTF-8 character. */
static void test_utf8_boundaries(void **state)
{
	(void)state;
	char text[2000] = "";
	for (int i = 0; i < 300; i++)
		strcat(text, "\xc3\xa9"); /* e acute, 2 bytes */
	for (size_t len = 20; len < 200; len++) {
		char buf[200];
		nt_msg_format(buf, len, "%s", text);
		const char *cut = strstr(buf, " ... ");
		assert_non_null(cut);
		/* both sides of the cut are whole characters */
		assert_int_equal((cut - buf) % 2, 0);
		assert_int_equal(strlen(cut + 5) % 2, 0);
	}
}

/* A plugin's failure without a message gets one naming the function
 * and the status; one with a message keeps it, cut to its buffer. */
static void test_no_message(void **state)
{
	(void)state;
	nt_err err = { { 0 } };
	nt_err_no_message(&err, "eval", NT_EFAIL);
	assert_string_equal(err.msg, "eval() failed with status -4 (NT_EFAIL) "
			    "and no message (the plugin did not fill "
			    "err->msg)");
	err.msg[0] = '\0';
	nt_err_no_message(&err, NULL, 7);
	assert_string_equal(err.msg, "failed with status 7 (an unknown "
			    "status) and no message (the plugin did not "
			    "fill err->msg)");
	nt_err_set(&err, "below my model");
	nt_err_no_message(&err, "eval", NT_ERANGE);
	assert_string_equal(err.msg, "below my model");
	memset(err.msg, 'x', sizeof err.msg); /* no NUL: cut */
	nt_err_no_message(&err, "eval", NT_ERANGE);
	assert_int_equal(strlen(err.msg), sizeof err.msg - 1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_short_messages_whole),
		cmocka_unit_test(test_long_context_keeps_reason),
		cmocka_unit_test(test_format_small_buffers),
		cmocka_unit_test(test_utf8_boundaries),
		cmocka_unit_test(test_no_message),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
