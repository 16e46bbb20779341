/* test_config.c - the raw INI layer (ini_file.c) and the validation of
 * sections against declared parameter tables (config.c): every message a
 * user can get names the place (file:line or the -s override), the
 * section and the key, and says what is wrong.
 *
 * Usage: test_config [configs/thesis/steep-low.ini] */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config.h"
#include "files.h"
#include "ini_file.h"
#include "settings.h"

#define FT 0.3048
#define SLUG 14.593902937206364
#define SLUG_FT2 1.3558179483314004
#define DEG (M_PI / 180)

static const char *thesis_config; /* argv[1], or NULL */

/* Not inlined: GCC 12 with -fsanitize=undefined warns of a null %s
 * (format-overflow) in the inlined copies. */
__attribute__((noinline)) static void check_has(const char *msg,
						 const char *needle)
{
	if (!strstr(msg, needle))
		fail_msg("message \"%s\" lacks \"%s\"", msg, needle);
}

/* Every one of the NULL-terminated needles. */
static void check_all(const char *msg, ...)
{
	va_list ap;
	va_start(ap, msg);
	for (const char *n; (n = va_arg(ap, const char *));)
		check_has(msg, n);
	va_end(ap);
}

static void check_rel(double got, double want, double rel, const char *what)
{
	if (!(fabs(got - want) <= rel * fabs(want)))
		fail_msg("%s: got %.17g, want %.17g", what, got, want);
}

/* ---- a table exercising every type ----------------------------------- */

static const char *const colours[] = { "red", "green", NULL };

static const nt_param table[] = {
	{ "step", NT_P_REAL, "s", NULL,
	  NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE, 0, 0, INFINITY,
	  NULL, "integration step" },
	{ "length", NT_P_REAL, "ft", "8 ft", NT_P_RANGE, 0, 0, 100, NULL,
	  "at most 100 m" },
	{ "inertia", NT_P_VECTOR, "slug*ft^2", "1 2 3 slug*ft^2", 0, 3, 0, 0,
	  NULL, "three numbers" },
	{ "count", NT_P_INT, NULL, "3", NT_P_RANGE, 0, 1, 10, NULL,
	  "1 to 10" },
	{ "seed", NT_P_INT, NULL, "1", 0, 0, 0, 0, NULL, "any integer" },
	{ "flag", NT_P_BOOL, NULL, "no", 0, 0, 0, 0, NULL, "a boolean" },
	{ "colour", NT_P_ENUM, NULL, "red", 0, 0, 0, 0, colours, "a choice" },
	{ "label", NT_P_STRING, NULL, NULL, 0, 0, 0, 0, NULL, "free text" },
	{ "item", NT_P_STRING, NULL, NULL, NT_P_REPEATABLE, 0, 0, 0, NULL,
	  "may repeat" },
	{ "depth", NT_P_REAL, "m", "-1 m", NT_P_RANGE | NT_P_MAX_EXCLUSIVE, 0,
	  -INFINITY, 0, NULL, "below 0" },
	{ 0 },
};

#define OWNER "plugin 'test'"

typedef struct fixture {
	nt_ini ini;
	nt_config *cfg;
	nt_err err;
	int rc;
} fixture;

/* Read text as "test.ini", apply the overrides, build [sec] for table. */
static fixture *build(fixture *f, const char *text, const char *override)
{
	memset(f, 0, sizeof *f);
	if (nt_ini_read(&f->ini, "test.ini", text, &f->err))
		fail_msg("reading: %s", f->err.msg);
	if (override && nt_ini_override(&f->ini, override, &f->err))
		fail_msg("override: %s", f->err.msg);
	f->rc = nt_config_build(&f->cfg, &f->ini, "sec", table, OWNER,
				"plugin", &f->err);
	return f;
}

static void release(fixture *f)
{
	nt_config_free(f->cfg);
	nt_ini_free(&f->ini);
}

/* Build must fail; returns the message. */
static const char *build_fails(fixture *f, const char *text,
			       const char *override)
{
	build(f, text, override);
	if (f->rc == 0)
		fail_msg("accepted:\n%s", text);
	assert_null(f->cfg);
	assert_true(f->err.msg[0] != '\0');
	return f->err.msg;
}

/* ---- ini_file.c --------------------------------------------------------- */

static void test_ini_read_string(void **state)
{
	(void)state;
	nt_ini ini;
	nt_err err = { 0 };
	const char *text = "; a comment\n"
			   "[simulation]\n"
			   "max_time = 200 s\n"
			   "\n"
			   "[formulation.fast]\n"
			   "plugin = quaternion   \n"
			   "[empty]\n";
	assert_int_equal(nt_ini_read(&ini, "string.ini", text, &err), 0);
	assert_string_equal(ini.file, "string.ini");
	assert_int_equal(ini.n, 2);
	assert_string_equal(ini.entries[0].section, "simulation");
	assert_string_equal(ini.entries[0].key, "max_time");
	assert_string_equal(ini.entries[0].value, "200 s");
	assert_int_equal(ini.entries[0].line, 3);
	assert_string_equal(ini.entries[1].section, "formulation.fast");
	assert_string_equal(ini.entries[1].value, "quaternion");
	assert_int_equal(ini.entries[1].line, 6);
	/* sections in file order, an empty one included */
	assert_int_equal(ini.n_sections, 3);
	assert_string_equal(ini.sections[2], "empty");
	assert_int_equal(ini.section_lines[0], 2);
	assert_int_equal(ini.section_lines[2], 7);
	assert_true(nt_ini_has_section(&ini, "empty"));
	assert_false(nt_ini_has_section(&ini, "formulation"));
	assert_int_equal(nt_ini_count(&ini, "simulation", "max_time"), 1);
	assert_null(nt_ini_get(&ini, "simulation", "max_time", 1));
	nt_ini_free(&ini);
}

static void test_ini_syntax_error(void **state)
{
	(void)state;
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_not_equal(nt_ini_read(&ini, "bad.ini",
					 "[a]\nx = 1\nthis is not ini\n", &err),
			     0);
	check_all(err.msg, "bad.ini:3", "syntax error", NULL);
	nt_ini_free(&ini);
	assert_int_not_equal(nt_ini_read(&ini, "bad2.ini", "[a\nx = 1\n",
					 &err), 0);
	check_has(err.msg, "bad2.ini:1");
	nt_ini_free(&ini);
}

static void test_ini_missing_file(void **state)
{
	(void)state;
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_not_equal(nt_ini_read(&ini, "/nonexistent/nutate.ini",
					 NULL, &err), 0);
	check_all(err.msg, "/nonexistent/nutate.ini", "cannot read",
		  "No such file", NULL);
	nt_ini_free(&ini);
}

/* A directory opens for reading on Linux but cannot be read: it must
 * not pass for an empty config. */
static void test_ini_directory(void **state)
{
	(void)state;
	nt_ini ini;
	nt_err err = { 0 };
	int rc = nt_ini_read(&ini, "/", NULL, &err);
	nt_ini_free(&ini);
	if (rc == 0)
		fail_msg("nt_ini_read(\"/\") succeeded: a directory was read "
			 "as an empty config");
	check_has(err.msg, "cannot read");
}

/* A failed read keeps nothing: the document is empty, nothing to free. */
static void assert_empty(const nt_ini *ini)
{
	assert_null(ini->file);
	assert_null(ini->entries);
	assert_null(ini->sections);
	assert_int_equal(ini->n, 0);
	assert_int_equal(ini->n_sections, 0);
}

/* Read len bytes, which must fail with every one of the needles. */
static void mem_fails(const char *text, size_t len, ...)
{
	nt_ini ini;
	nt_err err = { 0 };
	if (nt_ini_read_mem(&ini, "m.ini", text, len, &err) == 0)
		fail_msg("accepted %zu bytes", len);
	assert_empty(&ini);
	va_list ap;
	va_start(ap, len);
	for (const char *n; (n = va_arg(ap, const char *));)
		check_has(err.msg, n);
	va_end(ap);
}

/* inih stops a line at a NUL; the reader refuses it, naming the line. */
static void test_ini_nul_byte(void **state)
{
	(void)state;
	static const char text[] = "[a]\nx = 1\ny = 2\0 3\nz = 4\n";
	mem_fails(text, sizeof text - 1, "m.ini:3:", "NUL byte", "column 6",
		  NULL);
	static const char in_key[] = "[a]\nx\0y = 1\n";
	mem_fails(in_key, sizeof in_key - 1, "m.ini:2:", "NUL", NULL);
	static const char in_section[] = "[a\0b]\nx = 1\n";
	mem_fails(in_section, sizeof in_section - 1, "m.ini:1:", "NUL", NULL);
	static const char last[] = "[a]\nx = 1\0"; /* at the very end */
	mem_fails(last, sizeof last - 1, "m.ini:2:", "NUL", NULL);
}

static void test_ini_control_characters(void **state)
{
	(void)state;
	const char *cr = "[a]\nx = 1\ry = 2\n";
	mem_fails(cr, strlen(cr), "m.ini:2:", "0x0D", "carriage return",
		  NULL);
	const char *bell = "[a]\nx = a\ab\n";
	mem_fails(bell, strlen(bell), "m.ini:2:", "0x07", NULL);
	/* CRLF line ends and tabs are text */
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_equal(nt_ini_read(&ini, "crlf.ini",
				     "[a]\r\nx =\t1\t2\r\ny = 3\r\n", &err), 0);
	assert_int_equal(ini.n, 2);
	assert_string_equal(ini.entries[0].value, "1\t2");
	assert_string_equal(ini.entries[1].value, "3");
	nt_ini_free(&ini);
}

/* The file's own byte-order mark is skipped, its first section seen;
 * another one (files pasted together) is named. */
static void test_ini_byte_order_mark(void **state)
{
	(void)state;
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_equal(nt_ini_read(&ini, "bom.ini",
				     "\xEF\xBB\xBF[empty]\n[a]\nx = 1\n", &err),
			 0);
	assert_int_equal(ini.n_sections, 2);
	assert_string_equal(ini.sections[0], "empty");
	assert_int_equal(ini.section_lines[0], 1);
	nt_ini_free(&ini);
	const char *later = "[a]\nx = 1\n\xEF\xBB\xBF[b]\ny = 2\n";
	mem_fails(later, strlen(later), "m.ini:3:", "byte-order mark",
		  "U+FEFF", NULL);
	const char *in_value = "[a]\nx = \xEF\xBB\xBF" "1\n";
	mem_fails(in_value, strlen(in_value), "m.ini:2:", "byte-order mark",
		  NULL);
}

/* inih cuts section names to 49 characters: a longer one is refused as
 * what it is, not reported as an unknown (cut) section. */
static void test_ini_long_section_name(void **state)
{
	(void)state;
	char text[200], name[60];
	memset(name, 'n', 49);
	name[49] = '\0';
	snprintf(text, sizeof text, "[a]\nx = 1\n[%s]\ny = 2\n", name);
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_equal(nt_ini_read(&ini, "s.ini", text, &err), 0);
	assert_string_equal(ini.sections[1], name);
	assert_string_equal(ini.entries[1].section, name);
	nt_ini_free(&ini);
	snprintf(text, sizeof text, "[a]\nx = 1\n[%sXY]\ny = 2\n", name);
	mem_fails(text, strlen(text), "m.ini:3:", "section name",
		  "51 characters", "at most 49", NULL);
}

/* Lines longer than inih's buffer (200) are read by the reader itself,
 * as inih reads a short one: the key and the value trimmed, an inline
 * comment cut; past 4096 characters, or as a continuation, refused. */
static void test_ini_long_line(void **state)
{
	(void)state;
	static char text[6000];
	strcpy(text, "[ a ]\n  x :  ");
	size_t at = strlen(text);
	memset(text + at, '1', 250);
	strcpy(text + at + 250, "  ; why\ny = 2\n");
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_equal(nt_ini_read(&ini, "m.ini", text, &err), 0);
	assert_int_equal(ini.n, 2);
	assert_string_equal(ini.entries[0].section, " a ");
	assert_string_equal(ini.entries[0].key, "x");
	assert_int_equal(strlen(ini.entries[0].value), 250);
	assert_int_equal(ini.entries[0].line, 2);
	assert_string_equal(ini.entries[1].value, "2");
	assert_int_equal(ini.entries[1].line, 3);
	nt_ini_free(&ini);

	strcpy(text, "[a]\nx = ");
	memset(text + 8, '1', 5000);
	strcpy(text + 5008, "\n");
	mem_fails(text, strlen(text), "m.ini:2:", "line longer than 4096",
		  NULL);
	strcpy(text, "[a]\nx = 1\n ");
	memset(text + 11, '1', 250);
	strcpy(text + 261, "\n");
	mem_fails(text, strlen(text), "m.ini:3:", "a continuation line",
		  NULL);
	memset(text, '1', 250);
	strcpy(text + 250, " = 1\n[a]\n");
	mem_fails(text, strlen(text), "m.ini:1:", "before any [section]",
		  NULL);
}

static void test_ini_too_many_entries(void **state)
{
	(void)state;
	size_t n = NT_INI_MAX_ENTRIES + 1, len = 0;
	char *text = malloc(16 * n + 8);
	assert_non_null(text);
	len += (size_t)sprintf(text, "[a]\n");
	for (size_t i = 0; i < n; i++)
		len += (size_t)sprintf(text + len, "k%zu = 1\n", i);
	mem_fails(text, len, "m.ini", "more than 10000 entries", NULL);
	free(text);
}

/* Files a config may not be: a FIFO (opening it would wait for a
 * writer), a device (/dev/zero never ends), a file over the limit. */
static void test_ini_not_regular_files(void **state)
{
	(void)state;
	char dir[] = "/tmp/nutate-test-config-XXXXXX", path[300];
	assert_non_null(mkdtemp(dir));
	nt_ini ini;
	nt_err err = { 0 };

	snprintf(path, sizeof path, "%s/fifo.ini", dir);
	assert_int_equal(mkfifo(path, 0600), 0);
	assert_int_not_equal(nt_ini_read(&ini, path, NULL, &err), 0);
	assert_empty(&ini);
	check_all(err.msg, path, "cannot read file", "not a regular file",
		  "FIFO", NULL);
	unlink(path);

	assert_int_not_equal(nt_ini_read(&ini, "/dev/zero", NULL, &err), 0);
	check_all(err.msg, "/dev/zero", "not a regular file",
		  "character device", NULL);

	snprintf(path, sizeof path, "%s/big.ini", dir);
	int fd = open(path, O_CREAT | O_WRONLY, 0600);
	assert_true(fd >= 0);
	assert_int_equal(ftruncate(fd, NT_MAX_CONFIG_BYTES + 1), 0);
	close(fd);
	assert_int_not_equal(nt_ini_read(&ini, path, NULL, &err), 0);
	check_all(err.msg, path, "4194305 bytes", "more than the 4194304",
		  NULL);
	unlink(path);
	rmdir(dir);
}

/* -s values and names set through the API are one line of text. */
static void test_ini_set_control_characters(void **state)
{
	(void)state;
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_equal(nt_ini_read(&ini, "o.ini", "[a]\nx = 1\n", &err), 0);
	assert_int_not_equal(nt_ini_override(&ini, "a.x=1\n[b]", &err), 0);
	check_all(err.msg, "-s", "[a] x", "0x0A", "newline", NULL);
	assert_int_not_equal(nt_ini_set(&ini, "a", "y", "p\rq", &err), 0);
	check_all(err.msg, "carriage return", NULL);
	assert_int_not_equal(nt_ini_add(&ini, "a\nb", "y", "1", &err), 0);
	check_all(err.msg, "section name", "0x0A", NULL);
	assert_int_equal(ini.n, 1);
	assert_string_equal(ini.entries[0].value, "1");
	nt_ini_free(&ini);
}

static void test_ini_override(void **state)
{
	(void)state;
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_equal(nt_ini_read(&ini, "o.ini",
				     "[policy]\nstep = 1/16 s\n"
				     "[formulation.fast]\nplugin = q\n",
				     &err), 0);
	/* replaces a value, the entry now comes from -s (line 0) */
	assert_int_equal(nt_ini_override(&ini, "policy.step=1 s", &err), 0);
	assert_int_equal(nt_ini_count(&ini, "policy", "step"), 1);
	nt_ini_entry *e = nt_ini_get(&ini, "policy", "step", 0);
	assert_string_equal(e->value, "1 s");
	assert_int_equal(e->line, 0);
	char where[256];
	check_has(nt_config_where(&ini, e, where, sizeof where),
		  "-s policy.step=1 s");
	/* the section is up to the last dot */
	assert_int_equal(nt_ini_override(&ini, "formulation.fast.step=2 s",
					 &err), 0);
	e = nt_ini_get(&ini, "formulation.fast", "step", 0);
	assert_non_null(e);
	assert_string_equal(e->value, "2 s");
	assert_null(nt_ini_get(&ini, "formulation", "fast.step", 0));
	/* a new key, and a new section */
	assert_int_equal(nt_ini_override(&ini, "policy.extra=x", &err), 0);
	assert_int_equal(nt_ini_count(&ini, "policy", "extra"), 1);
	assert_int_equal(nt_ini_override(&ini, "newsec.k=v", &err), 0);
	assert_true(nt_ini_has_section(&ini, "newsec"));
	/* blanks after '=' are not part of the value */
	assert_int_equal(nt_ini_override(&ini, "policy.step=  3 s", &err), 0);
	assert_string_equal(nt_ini_get(&ini, "policy", "step", 0)->value,
			    "3 s");
	/* malformed */
	static const char *const bad[] = { "policy", "policy=1", "step=1",
					   ".step=1", "policy.=1" };
	for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
		err.msg[0] = '\0';
		if (nt_ini_override(&ini, bad[i], &err) == 0)
			fail_msg("-s '%s' accepted", bad[i]);
		check_all(err.msg, bad[i], "section.key=value", NULL);
	}
	nt_ini_free(&ini);
}

/* `-s 'policy.step = 1 s'` means what the same line means in a file. */
static void test_ini_override_blanks(void **state)
{
	(void)state;
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_equal(nt_ini_read(&ini, "o.ini", "[policy]\nstep = 1 s\n",
				     &err), 0);
	assert_int_equal(nt_ini_override(&ini, "policy.step = 2 s ", &err), 0);
	nt_ini_entry *e = nt_ini_get(&ini, "policy", "step", 0);
	int n = (int)ini.n;
	const char *v = e ? e->value : "(none)";
	char value[64];
	snprintf(value, sizeof value, "%s", v);
	nt_ini_free(&ini);
	if (n != 1 || strcmp(value, "2 s") != 0)
		fail_msg("-s 'policy.step = 2 s ' gave %d entries, [policy] "
			 "step = '%s' (blanks around the key and after the "
			 "value are kept)", n, value);
}

/* A name or value set on a document that its text could not hold (it
 * would read back as another document) is refused, naming what. */
static void test_ini_set_unreadable(void **state)
{
	(void)state;
	static const struct {
		const char *section, *key, *value, *words;
	} bad[] = {
		{ "s]", "k", "1", "']'" },
		{ "s", ";k", "1", "comment" },
		{ "s", "#k", "1", "comment" },
		{ "s", "[k", "1", "[section]" },
		{ "s", "a=b", "1", "'=' or ':'" },
		{ "s", "a:b", "1", "'=' or ':'" },
		{ "s", "k", "12 ft ;x", "';' after a blank" },
		{ "s", "k", "12 ft\t;x", "';' after a blank" },
	};
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_equal(nt_ini_read(&ini, "u.ini", "[s]\nk = 1\n", &err), 0);
	for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
		err.msg[0] = '\0';
		assert_int_not_equal(nt_ini_set(&ini, bad[i].section, bad[i].key,
						bad[i].value, &err), 0);
		check_all(err.msg, bad[i].key, bad[i].words, "read back", NULL);
		assert_int_not_equal(nt_ini_add(&ini, bad[i].section, bad[i].key,
						bad[i].value, &err), 0);
	}
	assert_int_not_equal(nt_ini_override(&ini, "s.k=2 s ; two", &err), 0);
	/* a ';' inside a word, and the names a campaign uses, are text a
	 * config holds */
	assert_int_equal(nt_ini_set(&ini, "s", "k", "a;b", &err), 0);
	assert_int_equal(nt_ini_add(&ini, "dispersion", "initial.body_rates[0]",
				    "normal 20 rad/s 0.5 rad/s", &err), 0);
	assert_int_equal((int)ini.n, 2);
	nt_ini_free(&ini);
}

static void test_ini_override_duplicate(void **state)
{
	(void)state;
	nt_ini ini;
	nt_err err = { 0 };
	assert_int_equal(nt_ini_read(&ini, "d.ini", "[s]\nk = 1\nk = 2\n",
				     &err), 0);
	assert_int_not_equal(nt_ini_override(&ini, "s.k=3", &err), 0);
	check_all(err.msg, "s.k=3", "several times", NULL);
	/* where they are, so that the file can be edited */
	check_all(err.msg, "(d.ini:2 and 3)", NULL);
	nt_ini_free(&ini);
}

/* ---- config.c: validation ------------------------------------------- */

static void test_valid_section(void **state)
{
	(void)state;
	fixture f;
	build(&f, "[sec]\n"
		  "plugin = test\n"
		  "step = 1/16 s\n"
		  "inertia = 8.0 63.9 64.1 slug*ft^2\n"
		  "count = 7\n"
		  "flag = yes\n"
		  "colour = green\n"
		  "label = some text\n"
		  "item = a\n"
		  "item = b\n"
		  "[other]\n"
		  "whatever = 1\n",
	      NULL);
	if (f.rc)
		fail_msg("%s", f.err.msg);
	const nt_config *c = f.cfg;
	double v, vec[3];
	long i;
	int b;
	assert_int_equal(nt_config_get_real(c, "step", &v), 0);
	check_rel(v, 0.0625, 1e-15, "step");
	assert_int_equal(nt_config_get_real(c, "length", &v), 0);
	check_rel(v, 8 * FT, 1e-15, "length (default)");
	assert_int_equal(nt_config_get_vector(c, "inertia", vec, 3), 0);
	check_rel(vec[0], 8.0 * SLUG_FT2, 1e-12, "inertia[0]");
	check_rel(vec[2], 64.1 * SLUG_FT2, 1e-12, "inertia[2]");
	assert_int_equal(nt_config_get_int(c, "count", &i), 0);
	assert_int_equal(i, 7);
	assert_int_equal(nt_config_get_bool(c, "flag", &b), 0);
	assert_int_equal(b, 1);
	assert_string_equal(nt_config_get_string(c, "colour"), "green");
	assert_string_equal(nt_config_get_string(c, "label"), "some text");
	assert_int_equal(nt_config_count(c, "item"), 2);
	assert_string_equal(nt_config_get_string_at(c, "item", 1), "b");
	assert_null(nt_config_get_string_at(c, "item", 2));
	assert_string_equal(nt_config_section(c), "sec");
	char where[256];
	assert_string_equal(nt_config_key_where(c, "count", where,
						sizeof where), "test.ini:5");
	/* wrong type, wrong count, undeclared: NT_EINVAL, nothing written */
	v = 42;
	assert_int_equal(nt_config_get_real(c, "colour", &v), NT_EINVAL);
	assert_int_equal(nt_config_get_real(c, "nokey", &v), NT_EINVAL);
	assert_true(v == 42);
	assert_int_equal(nt_config_get_vector(c, "inertia", vec, 2), NT_EINVAL);
	assert_int_equal(nt_config_get_int(c, "step", &i), NT_EINVAL);
	assert_int_equal(nt_config_get_bool(c, "count", &b), NT_EINVAL);
	assert_null(nt_config_get_string(c, "step"));
	release(&f);
}

/* What a plugin refuses (host->refuse_key, ABI 1.11) is named as the
 * core names a value it refuses itself: file:line, the -s that wrote it,
 * the -s of a number set through the API, the occurrence of a repeatable
 * key; an undeclared key or occurrence is no refusal, and taking the
 * refusal forgets it. */
static void test_refused_key_named(void **state)
{
	(void)state;
	fixture f;
	char buf[512];
	build(&f, "[sec]\nstep = 2 s\nitem = a\nitem = b\nlength = 3 ft\n",
	      "sec.length=5 ft");
	if (f.rc)
		fail_msg("%s", f.err.msg);
	const nt_config *c = f.cfg;
	assert_null(nt_config_take_refusal(c, buf, sizeof buf));
	assert_int_equal(nt_config_refuse_key(c, "nokey", 0), NT_EINVAL);
	assert_int_equal(nt_config_refuse_key(c, "step", 1), NT_EINVAL);
	assert_int_equal(nt_config_refuse_key(c, "item", 2), NT_EINVAL);
	assert_null(nt_config_take_refusal(c, buf, sizeof buf));
	assert_int_equal(nt_config_refuse_key(c, "step", 0), 0);
	assert_string_equal(nt_config_take_refusal(c, buf, sizeof buf),
			    "test.ini:2: [sec] step = 2 s");
	assert_null(nt_config_take_refusal(c, buf, sizeof buf)); /* taken */
	assert_int_equal(nt_config_refuse_key(c, "item", 1), 0);
	assert_string_equal(nt_config_take_refusal(c, buf, sizeof buf),
			    "test.ini:4: [sec] item = b (occurrence 2 of 2)");
	assert_int_equal(nt_config_refuse_key(c, "length", 0), 0);
	assert_string_equal(nt_config_take_refusal(c, buf, sizeof buf),
			    "-s sec.length=5 ft: [sec] length = 5 ft");
	assert_int_equal(nt_config_refuse_key(c, "count", 0), 0);
	assert_string_equal(nt_config_take_refusal(c, buf, sizeof buf),
			    "test.ini: [sec] count = 3 (in the declared "
			    "default)");
	assert_int_equal(nt_config_refuse_key(c, "label", 0), 0);
	assert_string_equal(nt_config_take_refusal(c, buf, sizeof buf),
			    "test.ini:1: [sec] label (not given)");
	nt_err err;
	assert_int_equal(nt_config_set_real(f.cfg, "step", 0, 0.5, NULL, &err),
			 0);
	assert_int_equal(nt_config_refuse_key(c, "step", 0), 0);
	assert_string_equal(nt_config_take_refusal(c, buf, sizeof buf),
			    "-s sec.step=0.5 s: [sec] step = 0.5 s");
	release(&f);
}

static void test_defaults_and_absent(void **state)
{
	(void)state;
	fixture f;
	build(&f, "[sec]\nstep = 2 s\n", NULL);
	if (f.rc)
		fail_msg("%s", f.err.msg);
	long i;
	int b;
	assert_int_equal(nt_config_get_int(f.cfg, "count", &i), 0);
	assert_int_equal(i, 3);
	assert_int_equal(nt_config_get_bool(f.cfg, "flag", &b), 0);
	assert_int_equal(b, 0);
	assert_string_equal(nt_config_get_string(f.cfg, "colour"), "red");
	assert_null(nt_config_get_string(f.cfg, "label")); /* no default */
	assert_int_equal(nt_config_count(f.cfg, "item"), 0);
	release(&f);
	/* a section that is not in the file at all: defaults, but the
	 * required key is missing */
	const char *m = build_fails(&f, "[elsewhere]\nx = 1\n", NULL);
	check_all(m, "test.ini", "[sec]", "missing required key 'step'", OWNER,
		  NULL);
	release(&f);
}

static void test_unknown_key(void **state)
{
	(void)state;
	fixture f;
	const char *m = build_fails(&f, "[sec]\nstep = 1 s\nstp = 1 s\n", NULL);
	check_all(m, "test.ini:3", "[sec]", "unknown key 'stp'", OWNER,
		  "did you mean 'step'?", NULL);
	release(&f);
	/* the extra key is a candidate too */
	m = build_fails(&f, "[sec]\nstep = 1 s\nplugn = x\n", NULL);
	check_has(m, "did you mean 'plugin'?");
	release(&f);
	/* nothing near: no suggestion */
	m = build_fails(&f, "[sec]\nstep = 1 s\nzzzzzzzzzz = 1\n", NULL);
	check_has(m, "unknown key 'zzzzzzzzzz'");
	if (strstr(m, "did you mean"))
		fail_msg("far-fetched suggestion: %s", m);
	if (strstr(m, "nutate describe")) /* the command line's to add */
		fail_msg("a command's words in a library message: %s", m);
	/* instead, the keys there are, in the table's order */
	check_has(m, "(its keys: step, length, inertia, count, seed, flag, "
		  "colour, label, item, depth");
	release(&f);
	/* from the command line: the message shows the override */
	m = build_fails(&f, "[sec]\nstep = 1 s\n", "sec.stp=1 s");
	check_all(m, "-s sec.stp=1 s", "unknown key 'stp'", "'step'", NULL);
	release(&f);
}

static void test_missing_required(void **state)
{
	(void)state;
	fixture f;
	const char *m = build_fails(&f, "[sec]\nlength = 2 ft\n", NULL);
	check_all(m, "test.ini", "[sec]", "missing required key 'step'",
		  "integration step", NULL);
	release(&f);
}

static void test_not_a_number(void **state)
{
	(void)state;
	fixture f;
	const char *m = build_fails(&f, "[sec]\nstep = fast\n", NULL);
	check_all(m, "test.ini:2", "[sec]", "step", "fast", "number", NULL);
	release(&f);
	m = build_fails(&f, "[sec]\nstep = 1 s\ninertia = 1 2 slug*ft^2\n",
			NULL);
	check_all(m, "test.ini:3", "inertia", "3 numbers", NULL);
	release(&f);
	m = build_fails(&f, "[sec]\nstep = 1 s\ncount = 2.5\n", NULL);
	check_all(m, "test.ini:3", "count", "not an integer", NULL);
	release(&f);
	m = build_fails(&f, "[sec]\nstep = 1 s\ncount = 1.5e1\n", NULL);
	check_all(m, "test.ini:3", "count", "not an integer", NULL);
	release(&f);
	m = build_fails(&f, "[sec]\nstep = 1 s\nseed = 1e16\n", NULL);
	check_all(m, "test.ini:3", "seed", "not an integer", NULL);
	release(&f);
	/* as describe writes a range's ends */
	build(&f, "[sec]\nstep = 1 s\ncount = 1e1\nseed = -2E+3\n", NULL);
	long count = 0, seed = 0;
	assert_int_equal(f.rc, 0);
	assert_int_equal(nt_config_get_int(f.cfg, "count", &count), 0);
	assert_int_equal(nt_config_get_int(f.cfg, "seed", &seed), 0);
	assert_int_equal(count, 10);
	assert_int_equal(seed, -2000);
	release(&f);
	m = build_fails(&f, "[sec]\nstep = 1 s\nflag = maybe\n", NULL);
	check_all(m, "test.ini:3", "flag", "maybe", NULL);
	release(&f);
	m = build_fails(&f, "[sec]\nstep = nan s\n", NULL);
	check_all(m, "test.ini:2", "nan", "finite", NULL);
	release(&f);
	m = build_fails(&f, "[sec]\nstep = inf s\n", NULL);
	check_all(m, "test.ini:2", "inf", "finite", NULL);
	release(&f);
}

/* strtol saturates at LONG_MAX: that must not pass for the number
 * written. */
static void test_integer_overflow(void **state)
{
	(void)state;
	fixture f;
	build(&f, "[sec]\nstep = 1 s\nseed = 99999999999999999999999\n", NULL);
	long seed = 0;
	int rc = f.rc;
	if (rc == 0)
		nt_config_get_int(f.cfg, "seed", &seed);
	release(&f);
	if (rc == 0)
		fail_msg("seed = 99999999999999999999999 accepted as %ld: "
			 "strtol's ERANGE is not checked", seed);
}

static void test_wrong_dimension(void **state)
{
	(void)state;
	fixture f;
	const char *m = build_fails(&f, "[sec]\nstep = 2 ft\n", NULL);
	check_all(m, "test.ini:2", "[sec]", "step", "'ft' is a length",
		  "time", NULL);
	release(&f);
	m = build_fails(&f, "[sec]\nstep = 2 furlong\n", NULL);
	check_all(m, "test.ini:2", "unknown unit 'furlong'", NULL);
	release(&f);
}

static void test_out_of_range(void **state)
{
	(void)state;
	fixture f;
	const char *m = build_fails(&f, "[sec]\nstep = -1 s\n", NULL);
	check_all(m, "test.ini:2", "[sec]", "step", "greater than 0 s", NULL);
	release(&f);
	m = build_fails(&f, "[sec]\nstep = 0 s\n", NULL);
	check_has(m, "greater than 0 s");
	release(&f);
	/* shown in the unit the value was written in, then in the declared
	 * one (ft), the limit being 100 m */
	m = build_fails(&f, "[sec]\nstep = 1 s\nlength = 101 m\n", NULL);
	check_all(m, "test.ini:3", "length = 101 m: must be in [0 m, 100 m], "
		  "that is [0 ft, 328.0839895 ft]", NULL);
	release(&f);
	/* a bound of 0 needs no second unit: "-1 m" is not told of ft */
	m = build_fails(&f, "[sec]\nstep = 1 s\ndepth = 1 km\n", NULL);
	check_all(m, "depth = 1 km: must be less than 0 km", NULL);
	assert_null(strstr(m, "that is"));
	release(&f);
	m = build_fails(&f, "[sec]\nstep = 1 s\ncount = 11\n", NULL);
	check_all(m, "count", "[1, 10]", NULL);
	release(&f);
	/* no lower bound: a bound, not a range from -inf */
	m = build_fails(&f, "[sec]\nstep = 1 s\ndepth = 0 m\n", NULL);
	check_all(m, "depth", "must be less than 0 m", NULL);
	assert_null(strstr(m, "inf"));
	release(&f);
}

static void test_duplicate_key(void **state)
{
	(void)state;
	fixture f;
	const char *m = build_fails(&f, "[sec]\nstep = 1 s\nflag = no\n"
					"step = 2 s\n", NULL);
	check_all(m, "test.ini:4", "[sec]", "'step'", "twice", NULL);
	release(&f);
	/* a repeatable key may repeat */
	build(&f, "[sec]\nstep = 1 s\nitem = a\nitem = b\nitem = c\n", NULL);
	assert_int_equal(f.rc, 0);
	assert_int_equal(nt_config_count(f.cfg, "item"), 3);
	release(&f);
}

static void test_enum_not_a_choice(void **state)
{
	(void)state;
	fixture f;
	const char *m = build_fails(&f, "[sec]\nstep = 1 s\ncolour = blue\n",
				    NULL);
	check_all(m, "test.ini:3", "[sec]", "colour", "'blue'",
		  "red, green", NULL);
	release(&f);
	/* choices are exact, and the nearest is suggested, as for a key */
	m = build_fails(&f, "[sec]\nstep = 1 s\ncolour = Red\n", NULL);
	check_has(m, "'Red' is not one of: red, green; did you mean 'red'?");
	release(&f);
	m = build_fails(&f, "[sec]\nstep = 1 s\ncolour = gren\n", NULL);
	check_has(m, "did you mean 'green'?");
	release(&f);
	/* a word that is no boolean is told the words that are */
	m = build_fails(&f, "[sec]\nstep = 1 s\nflag = maybe\n", NULL);
	check_has(m, "'maybe' is not true or false (true, yes, on or 1; "
		     "false, no, off or 0)");
	release(&f);
}

static void test_empty_string(void **state)
{
	(void)state;
	fixture f;
	const char *m = build_fails(&f, "[sec]\nstep = 1 s\nlabel =\n", NULL);
	check_all(m, "test.ini:3", "label", "empty", NULL);
	release(&f);
}

/* ---- nt_params_check: the loader's check of a plugin's table ---------- */

static const char *params_fail(const nt_param *p)
{
	static nt_err err;
	err.msg[0] = '\0';
	if (nt_params_check(p, &err) == 0)
		fail_msg("table with '%s' accepted", p[0].key);
	assert_true(err.msg[0] != '\0');
	return err.msg;
}

static void test_params_check(void **state)
{
	(void)state;
	nt_err err = { 0 };
	if (nt_params_check(table, &err))
		fail_msg("the test table: %s", err.msg);
	assert_int_equal(nt_params_check(NULL, &err), 0);
	for (const nt_core_section *cs = nt_core_sections; cs->name; cs++)
		if (nt_params_check(cs->params, &err))
			fail_msg("core section [%s]: %s", cs->name, err.msg);

	const nt_param dup[] = {
		{ "a", NT_P_REAL, "s", NULL, 0, 0, 0, 0, NULL, NULL },
		{ "b", NT_P_INT, NULL, NULL, 0, 0, 0, 0, NULL, NULL },
		{ "a", NT_P_REAL, "m", NULL, 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(dup), "'a'", "declared twice", NULL);

	const nt_param unit[] = {
		{ "distance", NT_P_REAL, "furlong", NULL, 0, 0, 0, 0, NULL,
		  NULL },
		{ 0 },
	};
	check_all(params_fail(unit), "distance", "furlong", NULL);

	const nt_param range[] = {
		{ "step", NT_P_REAL, "s", "-1 s",
		  NT_P_RANGE | NT_P_MIN_EXCLUSIVE, 0, 0, INFINITY, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(range), "step", "default", "-1 s",
		  "greater than 0", NULL);

	const nt_param bad_default[] = {
		{ "step", NT_P_REAL, "s", "1 ft", 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(bad_default), "step", "default", "'ft'", NULL);

	const nt_param no_choices[] = {
		{ "mode", NT_P_ENUM, NULL, NULL, 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(no_choices), "mode", "choice", NULL);
	static const char *const empty[] = { NULL };
	const nt_param empty_choices[] = {
		{ "mode", NT_P_ENUM, NULL, NULL, 0, 0, 0, 0, empty, NULL },
		{ 0 },
	};
	check_has(params_fail(empty_choices), "mode");

	const nt_param not_a_choice[] = {
		{ "mode", NT_P_ENUM, NULL, "blue", 0, 0, 0, 0, colours, NULL },
		{ 0 },
	};
	check_all(params_fail(not_a_choice), "mode", "blue", NULL);

	const nt_param reserved[] = {
		{ "plugin", NT_P_STRING, NULL, NULL, 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(reserved), "plugin", "reserved", NULL);

	const nt_param empty_key[] = {
		{ "", NT_P_STRING, NULL, NULL, 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	check_has(params_fail(empty_key), "a parameter key is empty");

	const nt_param bad_type[] = {
		{ "x", (nt_ptype)99, NULL, NULL, 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(bad_type), "'x'", "type 99", NULL);

	const nt_param no_count[] = {
		{ "v", NT_P_VECTOR, "m", NULL, 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(no_count), "'v'", "0 components", NULL);

	const nt_param empty_range[] = {
		{ "r", NT_P_REAL, "m", NULL, NT_P_RANGE, 0, 2, 1, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(empty_range), "'r'", "empty range", NULL);
}

/* A table whose one key is `key`, of type NT_P_REAL in metres. */
static const char *key_fails(const char *key)
{
	const nt_param t[] = {
		{ key, NT_P_REAL, "m", NULL, 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	return params_fail(t);
}

/* What a table says that the core would drop or misread: a key that no
 * config can write, a required key with a default, a unit on a type
 * that takes none. */
static void test_params_check_contradictions(void **state)
{
	(void)state;
	check_all(key_fails("my key"), "parameter key 'my key' holds a blank "
		  "(0x20)", "no key of a config", NULL);
	check_has(key_fails("a=b"), "'a=b' holds '=' (0x3D)");
	check_has(key_fails("a.b"), "'a.b' holds '.' (0x2E)");
	check_has(key_fails("a:b"), "'a:b' holds ':' (0x3A)");
	check_has(key_fails("a;b"), "'a;b' holds ';' (0x3B)");
	check_has(key_fails("a\tb"), "'?' holds a tab (0x09)");
	check_has(key_fails("a\nb"), "'?' holds a control character (0x0A)");
	check_has(key_fails("[a]"), "'[a]' holds '[' (0x5B)");

	const nt_param required_default[] = {
		{ "h", NT_P_REAL, "m", "1 m", NT_P_REQUIRED, 0, 0, 0, NULL,
		  NULL },
		{ 0 },
	};
	check_all(params_fail(required_default), "'h'", "required, and a "
		  "default ('1 m')", NULL);
	const nt_param int_unit[] = {
		{ "n", NT_P_INT, "m", "3", 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(int_unit), "'n'", "unit 'm' on an integer",
		  "takes none", NULL);
	const nt_param bool_unit[] = {
		{ "b", NT_P_BOOL, "s", NULL, 0, 0, 0, 0, NULL, NULL },
		{ 0 },
	};
	check_all(params_fail(bool_unit), "'b'", "unit 's' on a boolean",
		  NULL);
	/* a unit that says "dimensionless" is no unit */
	const nt_param int_no_unit[] = {
		{ "n", NT_P_INT, "", "3", 0, 0, 0, 0, NULL, NULL },
		{ "m", NT_P_INT, NULL, NULL, NT_P_REQUIRED, 0, 0, 0, NULL, NULL },
		{ "key-with_dash2", NT_P_BOOL, NULL, NULL, 0, 0, 0, 0, NULL,
		  NULL },
		{ 0 },
	};
	nt_err err = { 0 };
	if (nt_params_check(int_no_unit, &err))
		fail_msg("%s", err.msg);
}

/* The words a message has for a name's first unfit character. */
static void test_name_problem(void **state)
{
	(void)state;
	char buf[200];
	assert_null(nt_name_problem("turbulence", NULL, buf, sizeof buf));
	assert_null(nt_name_problem("band-1.5km", NULL, buf, sizeof buf));
	assert_non_null(nt_name_problem("band-1.5km", ".", buf, sizeof buf));
	assert_string_equal(buf, "'band-1.5km' holds '.' (0x2E)");
	assert_null(nt_name_problem("\xC3\xA9t\xC3\xA9", NULL, buf,
				    sizeof buf));
	nt_name_problem("a b", NULL, buf, sizeof buf);
	assert_string_equal(buf, "'a b' holds a blank (0x20)");
	nt_name_problem("a\x7F", NULL, buf, sizeof buf);
	assert_string_equal(buf, "'?' holds a control character (0x7F)");
	nt_name_problem("x\\", NULL, buf, sizeof buf);
	assert_string_equal(buf, "'x\\' holds '\\' (0x5C)");
	nt_name_problem("q\"", NULL, buf, sizeof buf);
	assert_string_equal(buf, "'q\"' holds '\"' (0x22)");
}

/* ---- settings.c on the thesis config ------------------------------ */

static void test_thesis_settings(void **state)
{
	(void)state;
	if (!thesis_config)
		skip();
	nt_ini ini;
	nt_settings s;
	nt_err err = { 0 };
	if (nt_ini_read(&ini, thesis_config, NULL, &err) ||
	    nt_settings_read(&s, &ini, &err))
		fail_msg("%s", err.msg);
	check_rel(s.planet.radius, 2.089997e7 * FT, 1e-15, "radius");
	check_rel(s.vehicle.mass, 50 * SLUG, 1e-12, "mass");
	check_rel(s.vehicle.inertia[1][1], 63.9 * SLUG_FT2, 1e-12, "I22");
	check_rel(s.vehicle.inertia_inv[1][1], 1 / (63.9 * SLUG_FT2), 1e-12,
		  "1/I22");
	check_rel(s.initial.flight_path_angle, -75 * DEG, 1e-15, "gamma");
	check_rel(s.initial.speed, 12000 * FT, 1e-15, "speed");
	check_rel(s.initial.body_rates[0], 20, 1e-15, "omega1");
	check_rel(s.event_tolerance, 1e-6 * FT, 1e-12, "event_tolerance");
	assert_ptr_equal(s.integrator, &nt_stepper_rk4);
	assert_int_equal(s.imperial, 1);
	nt_ini_free(&ini);

	/* inertia products that break positive definiteness */
	assert_int_equal(nt_ini_read(&ini, thesis_config, NULL, &err), 0);
	assert_int_equal(nt_ini_override(&ini, "vehicle.inertia_products="
					 "100 0 0 slug*ft^2", &err), 0);
	assert_int_not_equal(nt_settings_read(&s, &ini, &err), 0);
	check_all(err.msg, "[vehicle]", "inertia", "not positive definite",
		  NULL);
	nt_ini_free(&ini);
}

int main(int argc, char **argv)
{
	thesis_config = argc > 1 ? argv[1] : NULL;
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ini_read_string),
		cmocka_unit_test(test_ini_syntax_error),
		cmocka_unit_test(test_ini_missing_file),
		cmocka_unit_test(test_ini_directory),
		cmocka_unit_test(test_ini_nul_byte),
		cmocka_unit_test(test_ini_control_characters),
		cmocka_unit_test(test_ini_byte_order_mark),
		cmocka_unit_test(test_ini_long_section_name),
		cmocka_unit_test(test_ini_long_line),
		cmocka_unit_test(test_ini_too_many_entries),
		cmocka_unit_test(test_ini_not_regular_files),
		cmocka_unit_test(test_ini_set_control_characters),
		cmocka_unit_test(test_ini_override),
		cmocka_unit_test(test_ini_override_blanks),
		cmocka_unit_test(test_ini_override_duplicate),
		cmocka_unit_test(test_ini_set_unreadable),
		cmocka_unit_test(test_valid_section),
		cmocka_unit_test(test_defaults_and_absent),
		cmocka_unit_test(test_unknown_key),
		cmocka_unit_test(test_missing_required),
		cmocka_unit_test(test_not_a_number),
		cmocka_unit_test(test_integer_overflow),
		cmocka_unit_test(test_wrong_dimension),
		cmocka_unit_test(test_out_of_range),
		cmocka_unit_test(test_duplicate_key),
		cmocka_unit_test(test_enum_not_a_choice),
		cmocka_unit_test(test_empty_string),
		cmocka_unit_test(test_refused_key_named),
		cmocka_unit_test(test_params_check),
		cmocka_unit_test(test_params_check_contradictions),
		cmocka_unit_test(test_name_problem),
		cmocka_unit_test(test_thesis_settings),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
