/* test_loader.c - finding, opening and checking plugin files (loader.c).
 *
 * Usage: test_loader TESTPLUGINS_DIR GOOD_PLUGIN.so...
 * TESTPLUGINS_DIR holds the deliberately broken plugins of tests/plugins;
 * the good ones are the build's own plugins. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "loader.h"
#include "model.h"
#include "simulation.h"

static const char *test_dir;
static char **good;
static int n_good;

/* Not inlined: GCC 12 with -fsanitize=undefined warns of a null %s
 * (format-overflow) in the inlined copies. */
__attribute__((noinline)) static void check_has(const char *msg,
						 const char *needle)
{
	if (!strstr(msg, needle))
		fail_msg("message \"%s\" lacks \"%s\"", msg, needle);
}

static void test_path(char *buf, size_t len, const char *file)
{
	snprintf(buf, len, "%s/%s", test_dir, file);
}

/* A registry that searches only `dir` (not $NUTATE_PLUGIN_PATH, the
 * build tree or the install directory). */
static void registry_in(nt_registry *reg, const char *dir)
{
	nt_err err = { 0 };
	if (nt_registry_init(reg, &err))
		fail_msg("init: %s", err.msg);
	for (size_t i = 0; i < reg->n_dirs; i++)
		free(reg->dirs[i]);
	reg->dirs[0] = strdup(dir);
	assert_non_null(reg->dirs[0]);
	reg->n_dirs = 1;
}

/* registry_in(dir), scanned. */
static void scanned_in(nt_registry *reg, const char *dir)
{
	nt_err err = { 0 };
	registry_in(reg, dir);
	if (nt_registry_scan(reg, &err))
		fail_msg("scan: %s", err.msg);
}

typedef struct broken_case {
	const char *file;
	const char *words[4]; /* all must appear in the message */
} broken_case;

static const broken_case broken[] = {
	{ "bad_abi_major.so", { "ABI 99.", "supports 1.0", "rebuild" } },
	{ "bad_abi_minor.so", { "ABI 1.99", "newer than this nutate",
				"upgrade" } },
	{ "bad_kind.so", { "bad-kind", "unknown kind 42" } },
	{ "no_entry.so", { "no entry point", "nt_plugin_query" } },
	{ "bad_params.so", { "bad-params", "parameter table", "'density0'",
			     "declared twice" } },
	{ "null_create.so", { "create" } },
#define STR_(x) #x
#define STR(x) STR_(x)
	{ "small_struct.so", { "8 bytes", "expected at least",
			       "for ABI 1." STR(NT_ABI_MINOR) } },
	{ "ops_wrong_kind.so", { "'ops-wrong-kind' is an aero plugin",
				 "tagged kind 2 (atmosphere)",
				 "wrong table" } },
	{ "ops_untagged.so", { "'ops-untagged'", "has no kind",
			       ".kind = NT_KIND_ATMOSPHERE" } },
	/* its first plugin good: the file refused whole, nothing registered */
	{ "second_bad.so", { "descriptor 'second-bad' has no create" } },
	{ "required_default.so", { "'required-default' parameter table",
				   "'density0': required, and a default" } },
	{ "int_unit.so", { "'int-unit' parameter table",
			   "'layers': unit 'm' on an integer" } },
	{ "blank_key.so", { "'blank-key' parameter table",
			    "'scale factor' holds a blank (0x20)" } },
	{ "plugin_key_1_3.so", { "'plugin-key-1-3' says ABI 1.3",
				 "NT_P_PLUGIN, key 'base'", "is ABI 1.4",
				 "at least 4" } },
	{ "mass_1_5.so", { "'mass-1-5' says ABI 1.5",
			   "the mass kind (NT_KIND_MASS) is ABI 1.6",
			   "at least 6" } },
};
#define N_BROKEN (sizeof broken / sizeof *broken)

/* They load; they fail at create(), at build time or in the flight. */
static const char *const loadable[] = {
	"create_fails.so", "nan_aero.so",	"fatal_atmo.so",
	"null_guard.so",   "silent_create.so", "retry_aero.so",
	"retry_below.so",  "faint_sound.so",  "angle_promise.so",
	"huge_force.so",
	"nan_derivative.so", "huge_derivative.so", "false_canonical.so",
	"unread_rates.so",
	"nan_enter.so",    "bad_layout.so",     "failing_map.so",
	"lying_layout.so", "lying_omega.so",   "false_order.so",
	"lying_kick.so",
	"bad_air.so",	   "silent_atmo.so",    "silent_aero.so",
	"silent_policy.so", "silent_mass.so",   "silent_derivative.so",
	"bad_mass.so",
	"bad_choice.so",
	"blank_guard.so",  "heat_guard_1_5.so", "refuse_undeclared.so",
};
#define N_LOADABLE (sizeof loadable / sizeof *loadable)

/* Valid ones, in TESTPLUGINS_DIR/valid (they fly). */
static const char *const valid[] = { "valid/legacy_1_1.so",
				     "valid/repeat_real.so",
				     "valid/slow_aero.so",
				     "valid/aero_1_4.so" };
#define N_VALID (sizeof valid / sizeof *valid)

/* The C++ plugin, built when a C++ compiler was found. */
static int have_cxx(void)
{
	char path[PATH_MAX];
	snprintf(path, sizeof path, "%s/valid/cxx_aero.so", test_dir);
	return access(path, F_OK) == 0;
}

static void test_broken_files(void **state)
{
	(void)state;
	for (size_t i = 0; i < N_BROKEN; i++) {
		nt_registry reg = { 0 };
		nt_err err = { 0 };
		char path[PATH_MAX];
		test_path(path, sizeof path, broken[i].file);
		if (nt_registry_open_file(&reg, path, &err) == 0)
			fail_msg("%s was accepted", path);
		print_message("%s\n", err.msg);
		check_has(err.msg, path);
		for (int w = 0; w < 4 && broken[i].words[w]; w++)
			check_has(err.msg, broken[i].words[w]);
		assert_int_equal(reg.n, 0); /* nothing of it registered */
		nt_registry_close(&reg);
	}
}

static void test_not_a_shared_object(void **state)
{
	(void)state;
	nt_registry reg = { 0 };
	nt_err err = { 0 };
	char path[PATH_MAX];
	test_path(path, sizeof path, "no-such-file.so");
	assert_int_not_equal(nt_registry_open_file(&reg, path, &err), 0);
	check_has(err.msg, path);
	check_has(err.msg, "cannot read plugin: No such file");
	nt_registry_close(&reg);

	/* A regular file that is not a shared object: dlopen says why. */
	char dir[] = "/tmp/nutate-test-loader-XXXXXX";
	assert_non_null(mkdtemp(dir));
	snprintf(path, sizeof path, "%s/text.so", dir);
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs("not an ELF file\n", f);
	fclose(f);
	assert_int_not_equal(nt_registry_open_file(&reg, path, &err), 0);
	check_has(err.msg, "dlopen");
	check_has(err.msg, path);
	check_has(err.msg, "not a shared object (no ELF header)");
	assert_null(strstr(err.msg, "ldd")); /* no library it needs is missing */
	nt_registry_close(&reg);
	unlink(path);
	rmdir(dir);
}

/* A FIFO or a directory named like a plugin is never dlopen()ed (a FIFO
 * would block the scan for ever): by path, and on the search path. */
static void test_not_regular_files(void **state)
{
	(void)state;
	char dir[] = "/tmp/nutate-test-loader-XXXXXX", fifo[PATH_MAX],
	     sub[PATH_MAX];
	assert_non_null(mkdtemp(dir));
	snprintf(fifo, sizeof fifo, "%s/fifo.so", dir);
	snprintf(sub, sizeof sub, "%s/dir.so", dir);
	assert_int_equal(mkfifo(fifo, 0600), 0);
	assert_int_equal(mkdir(sub, 0700), 0);
	nt_registry reg = { 0 };
	nt_err err = { 0 };
	assert_int_not_equal(nt_registry_open_file(&reg, fifo, &err), 0);
	check_has(err.msg, fifo);
	check_has(err.msg, "not a regular file (a FIFO)");
	assert_int_not_equal(nt_registry_open_file(&reg, sub, &err), 0);
	check_has(err.msg, "Is a directory");
	const nt_plugin_entry *p = NULL;
	reg.scanned = 1;
	assert_int_not_equal(nt_registry_find(&reg, fifo, NT_KIND_AERO,
					      "x.ini:3: [aero]", &p, &err), 0);
	check_has(err.msg, "x.ini:3: [aero]");
	check_has(err.msg, "not a regular file");
	nt_registry_close(&reg);

	registry_in(&reg, dir);
	assert_int_equal(nt_registry_scan(&reg, &err), 0);
	assert_int_equal(reg.n, 0);
	assert_int_equal(reg.n_broken, 2);
	nt_registry_close(&reg);
	unlink(fifo);
	rmdir(sub);
	rmdir(dir);
}

/* Test plugins that are valid as descriptors (they fail later, at
 * create() or during a run). */
static void test_loadable_test_plugins(void **state)
{
	(void)state;
	for (size_t i = 0; i < N_LOADABLE + N_VALID; i++) {
		nt_registry reg = { 0 };
		nt_err err = { 0 };
		char path[PATH_MAX];
		test_path(path, sizeof path,
			  i < N_LOADABLE ? loadable[i] : valid[i - N_LOADABLE]);
		if (nt_registry_open_file(&reg, path, &err))
			fail_msg("%s", err.msg);
		assert_int_equal(reg.n, 1);
		assert_int_equal(nt_desc_check(reg.plugins[0]->desc, &err), 0);
		assert_string_equal(reg.plugins[0]->file, path);
		nt_registry_close(&reg);
	}
	/* create_fails' create() fails as documented, touching nothing */
	nt_registry reg = { 0 };
	nt_err err = { 0 };
	char path[PATH_MAX];
	test_path(path, sizeof path, "create_fails.so");
	assert_int_equal(nt_registry_open_file(&reg, path, &err), 0);
	nt_instance dummy, *inst = &dummy; /* must be overwritten */
	const nt_plugin_desc *d = reg.plugins[0]->desc;
	assert_int_equal(d->create(NULL, NULL, &inst, &err), NT_EINVAL);
	assert_null(inst);
	assert_string_equal(err.msg, "deliberate failure");
	nt_registry_close(&reg);
}

static const char *base_name(const char *path)
{
	const char *s = strrchr(path, '/');
	return s ? s + 1 : path;
}

static void test_good_plugins(void **state)
{
	(void)state;
	int kinds[NT_KIND_MASS + 1] = { 0 };
	assert_true(n_good >= 4);
	for (int i = 0; i < n_good; i++) {
		nt_registry reg = { 0 };
		nt_err err = { 0 };
		if (nt_registry_open_file(&reg, good[i], &err))
			fail_msg("%s", err.msg);
		assert_true(reg.n >= 1);
		for (size_t k = 0; k < reg.n; k++) {
			const nt_plugin_desc *d = reg.plugins[k]->desc;
			if (nt_desc_check(d, &err))
				fail_msg("%s: %s", good[i], err.msg);
			assert_non_null(d->version);
			assert_non_null(d->doc);
			assert_true(d->kind >= NT_KIND_FORMULATION &&
				    d->kind <= NT_KIND_MASS);
			kinds[d->kind]++;
		}
		/* A file with one plugin is named exactly as the plugin; one
		 * with several (band-policies.so) holds distinct names. */
		char want[256];
		snprintf(want, sizeof want, "%s.so", reg.plugins[0]->desc->name);
		if (reg.n == 1)
			assert_string_equal(base_name(good[i]), want);
		for (size_t a = 0; a < reg.n; a++)
			for (size_t b = a + 1; b < reg.n; b++)
				assert_string_not_equal(reg.plugins[a]->desc->name,
							reg.plugins[b]->desc->name);
		nt_registry_close(&reg);
	}
	for (int k = NT_KIND_FORMULATION; k <= NT_KIND_MASS; k++)
		if (!kinds[k])
			fail_msg("no good %s plugin among the %d files",
				 nt_kind_name((nt_kind)k), n_good);
}

/* A registry holding every good plugin, already "scanned". */
static void good_registry(nt_registry *reg)
{
	*reg = (nt_registry){ 0 };
	for (int i = 0; i < n_good; i++) {
		nt_err err = { 0 };
		if (nt_registry_open_file(reg, good[i], &err))
			fail_msg("%s", err.msg);
	}
	reg->scanned = 1;
}

static void test_find_by_name(void **state)
{
	(void)state;
	nt_registry reg;
	nt_err err = { 0 };
	const nt_plugin_entry *p = NULL;
	good_registry(&reg);
	assert_int_equal(nt_registry_find(&reg, "exponential",
					  NT_KIND_ATMOSPHERE, "t.ini:1", &p,
					  &err), 0);
	assert_string_equal(p->desc->name, "exponential");

	/* wrong kind: both kinds named, with the file */
	const char *where = "test.ini:32: [atmosphere]";
	assert_int_not_equal(nt_registry_find(&reg, "thesis-cone",
					      NT_KIND_ATMOSPHERE, where, &p,
					      &err), 0);
	check_has(err.msg, where);
	check_has(err.msg, "'thesis-cone'");
	check_has(err.msg, "thesis-cone.so");
	check_has(err.msg, "is an aero plugin, not an atmosphere plugin");
	assert_int_not_equal(nt_registry_find(&reg, "quaternion",
					      NT_KIND_POLICY, where, &p, &err),
			     0);
	check_has(err.msg, "is a formulation plugin, not a policy plugin");
	assert_int_not_equal(nt_registry_find(&reg, "fixed", NT_KIND_AERO,
					      where, &p, &err), 0);
	check_has(err.msg, "is a policy plugin, not an aero plugin");

	/* unknown: the nearest of the right kind suggested */
	assert_int_not_equal(nt_registry_find(&reg, "exponentail",
					      NT_KIND_ATMOSPHERE, where, &p,
					      &err), 0);
	check_has(err.msg, where);
	check_has(err.msg, "unknown plugin 'exponentail'");
	check_has(err.msg, "did you mean 'exponential'?");
	nt_registry_close(&reg);
}

static void test_find_by_path(void **state)
{
	(void)state;
	nt_registry reg = { 0 };
	nt_err err = { 0 };
	const nt_plugin_entry *p = NULL;
	char path[PATH_MAX];
	reg.scanned = 1;
	test_path(path, sizeof path, "create_fails.so");
	assert_int_equal(nt_registry_find(&reg, path, NT_KIND_ATMOSPHERE,
					  "w", &p, &err), 0);
	assert_string_equal(p->desc->name, "create-fails");
	test_path(path, sizeof path, "nan_aero.so");
	assert_int_not_equal(nt_registry_find(&reg, path, NT_KIND_ATMOSPHERE,
					      "w.ini:3: [atmosphere]", &p,
					      &err), 0);
	check_has(err.msg, "w.ini:3: [atmosphere]");
	check_has(err.msg, path);
	check_has(err.msg, "no atmosphere plugin");
	test_path(path, sizeof path, "bad_abi_major.so");
	assert_int_not_equal(nt_registry_find(&reg, path, NT_KIND_ATMOSPHERE,
					      "w.ini:3: [atmosphere]", &p,
					      &err), 0);
	check_has(err.msg, "w.ini:3: [atmosphere]");
	check_has(err.msg, path);
	check_has(err.msg, "ABI 99.");
	nt_registry_close(&reg);
}

/* A scan of the test plugin directory: the valid ones are registered,
 * each broken one is remembered with its file and reason, and "unknown
 * plugin" says how many were skipped. */
static void test_scan_remembers_broken(void **state)
{
	(void)state;
	nt_registry reg;
	nt_err err = { 0 };
	scanned_in(&reg, test_dir);
	assert_int_equal(reg.n, N_LOADABLE);
	assert_int_equal(reg.n_broken, N_BROKEN);
	for (size_t i = 0; i < N_BROKEN; i++) {
		int seen = 0;
		for (size_t k = 0; k < reg.n_broken; k++)
			seen += strstr(reg.broken[k], broken[i].file) &&
				strstr(reg.broken[k], broken[i].words[0]);
		if (seen != 1)
			fail_msg("%s remembered %d times with its reason",
				 broken[i].file, seen);
	}
	const nt_plugin_entry *p = NULL;
	assert_int_not_equal(nt_registry_find(&reg, "no-such-plugin",
					      NT_KIND_AERO, "x.ini:1", &p,
					      &err), 0);
	char want[64];
	snprintf(want, sizeof want, " (%zu broken plugin files skipped)",
		 (size_t)N_BROKEN);
	check_has(err.msg, "unknown plugin 'no-such-plugin' (the aero "
		  "plugins: ");
	check_has(err.msg, want);
	/* with none broken, none is said to be skipped */
	nt_registry valid_only;
	char valid_dir[PATH_MAX];
	test_path(valid_dir, sizeof valid_dir, "valid");
	scanned_in(&valid_only, valid_dir);
	assert_int_not_equal(nt_registry_find(&valid_only, "no-such-plugin",
					      NT_KIND_AERO, "x.ini:1", &p,
					      &err), 0);
	/* the library's words: no command of the program's ("nutate
	 * plugins"), but with none near, the plugins of the kind there are
	 * and where they were looked for (a plugin built elsewhere, its
	 * directory not on the path) */
	char want_path[PATH_MAX + 160];
	snprintf(want_path, sizeof want_path, "x.ini:1: unknown plugin "
		 "'no-such-plugin' (the aero plugins: aero-1-4, cxx-aero, "
		 "slow-aero); the search path is %s", valid_dir);
	assert_string_equal(err.msg, want_path);
	nt_registry_close(&valid_only);
	assert_int_equal(nt_registry_find(&reg, "fatal-atmo",
					  NT_KIND_ATMOSPHERE, "x.ini:1", &p,
					  &err), 0);
	/* scanning is done once */
	assert_int_equal(nt_registry_scan(&reg, &err), 0);
	assert_int_equal(reg.n_broken, N_BROKEN);
	nt_registry_close(&reg);
}

/* A plugin named by a broken file of the search path is not said to be
 * unknown: the file and the reason it was refused are.  So for each
 * descriptor of the file up to the refused one; a name that cannot be
 * read (another major, a descriptor too small for it) stays unknown, and
 * a file named by path leaves no names behind. */
static void test_broken_by_name(void **state)
{
	(void)state;
	nt_registry reg;
	nt_err err = { 0 };
	const nt_plugin_entry *p = NULL;
	scanned_in(&reg, test_dir);
	static const struct {
		const char *name, *file, *why;
	} named[] = {
		{ "null-create", "null_create.so", "has no create" },
		{ "bad-params", "bad_params.so", "declared twice" },
		{ "second-bad-good", "second_bad.so",
		  "descriptor 'second-bad' has no create" },
		{ "second-bad", "second_bad.so",
		  "descriptor 'second-bad' has no create" },
		{ "mass-1-5", "mass_1_5.so", "is ABI 1.6" },
	};
	for (size_t i = 0; i < sizeof named / sizeof *named; i++) {
		char path[PATH_MAX];
		test_path(path, sizeof path, named[i].file);
		assert_int_not_equal(nt_registry_find(&reg, named[i].name,
						      NT_KIND_ATMOSPHERE,
						      "x.ini:7: [atmosphere]",
						      &p, &err), 0);
		check_has(err.msg, "x.ini:7: [atmosphere]: plugin '");
		check_has(err.msg, "is in a broken file, which was skipped");
		check_has(err.msg, path);
		check_has(err.msg, named[i].why);
		assert_non_null(nt_registry_broken_of(&reg, named[i].name));
		assert_int_not_equal(nt_registry_lookup(&reg, named[i].name,
							&p, &err), 0);
		check_has(err.msg, path);
	}
	const char *unreadable[] = { "bad-abi-major", "small-struct" };
	for (size_t i = 0; i < 2; i++) {
		assert_int_not_equal(nt_registry_find(&reg, unreadable[i],
						      NT_KIND_ATMOSPHERE, "x",
						      &p, &err), 0);
		check_has(err.msg, "unknown plugin");
		assert_null(nt_registry_broken_of(&reg, unreadable[i]));
	}
	assert_null(nt_registry_broken_of(&reg, "fatal-atmo"));
	nt_registry_close(&reg);

	nt_registry by_path = { 0 };
	char path[PATH_MAX];
	test_path(path, sizeof path, "null_create.so");
	assert_int_not_equal(nt_registry_open_file(&by_path, path, &err), 0);
	by_path.scanned = 1;
	assert_null(nt_registry_broken_of(&by_path, "null-create"));
	nt_registry_close(&by_path);
}

/* A broken file that the scan of its directory opened and refused is
 * refused again, with the same reason, when it is named by path: the
 * scan's handle is not taken for one whose descriptors passed (a NULL
 * create was called, a wrong ABI flown). */
static void test_broken_by_path_after_scan(void **state)
{
	(void)state;
	nt_registry reg;
	nt_err err = { 0 };
	scanned_in(&reg, test_dir);
	for (size_t i = 0; i < N_BROKEN; i++) {
		char path[PATH_MAX];
		const nt_plugin_entry *p = NULL;
		test_path(path, sizeof path, broken[i].file);
		for (int again = 0; again < 2; again++) {
			if (nt_registry_find(&reg, path, NT_KIND_AERO,
					     "x.ini:3", &p, &err) == 0)
				fail_msg("%s, named after the scan refused "
					 "it, was accepted", path);
			check_has(err.msg, "x.ini:3");
			for (int w = 0; w < 4 && broken[i].words[w]; w++)
				check_has(err.msg, broken[i].words[w]);
		}
	}
	nt_registry_close(&reg);
}

/* The search path starts with $NUTATE_PLUGIN_PATH, in order. */
static void test_search_path(void **state)
{
	(void)state;
	nt_registry reg;
	nt_err err = { 0 };
	setenv("NUTATE_PLUGIN_PATH", "/first:/second", 1);
	assert_int_equal(nt_registry_init(&reg, &err), 0);
	unsetenv("NUTATE_PLUGIN_PATH");
	assert_true(reg.n_dirs >= 3);
	assert_string_equal(reg.dirs[0], "/first");
	assert_string_equal(reg.dirs[1], "/second");
	nt_registry_close(&reg);
	/* a directory named again (with a slash more) is listed once: the
	 * first time */
	setenv("NUTATE_PLUGIN_PATH", "/first:/second/:/first/:/second", 1);
	assert_int_equal(nt_registry_init(&reg, &err), 0);
	unsetenv("NUTATE_PLUGIN_PATH");
	assert_string_equal(reg.dirs[0], "/first");
	assert_string_equal(reg.dirs[1], "/second/");
	for (size_t i = 2; i < reg.n_dirs; i++)
		if (strstr(reg.dirs[i], "/first") == reg.dirs[i] ||
		    strstr(reg.dirs[i], "/second") == reg.dirs[i])
			fail_msg("listed twice: %s", reg.dirs[i]);
	nt_registry_close(&reg);
}

static void copy_file(const char *from, const char *to)
{
	FILE *in = fopen(from, "rb"), *out = fopen(to, "wb");
	assert_non_null(in);
	assert_non_null(out);
	char buf[65536];
	size_t n;
	while ((n = fread(buf, 1, sizeof buf, in)) > 0)
		assert_int_equal(fwrite(buf, 1, n, out), n);
	fclose(in);
	assert_int_equal(fclose(out), 0);
}

/* One plugin name in two files: of one directory, the first by file name
 * is used whatever order the file system lists them in, and the other is
 * reported broken; of two directories of the search path, the earlier
 * directory's is used and nothing is reported (it is how a user's own
 * directory overrides the installed plugins). */
static void test_one_name_two_files(void **state)
{
	(void)state;
	char one[] = "/tmp/nutate-test-loader-XXXXXX";
	char two[] = "/tmp/nutate-test-loader-XXXXXX";
	char a[PATH_MAX], b[PATH_MAX], c[PATH_MAX];
	assert_non_null(mkdtemp(one));
	assert_non_null(mkdtemp(two));
	snprintf(a, sizeof a, "%s/a-copy.so", one);
	snprintf(b, sizeof b, "%s/b-copy.so", one);
	snprintf(c, sizeof c, "%s/0-copy.so", two);
	/* a first, and seven more after it: a file system lists them in an
	 * order of its own (tmpfs: the newest first) */
	copy_file(good[0], a);
	char more[7][PATH_MAX];
	for (int i = 0; i < 7; i++) {
		snprintf(more[i], sizeof more[i], "%s/%c-copy.so", one, 'h' - i);
		copy_file(good[0], more[i]);
	}
	copy_file(good[0], c); /* more[6] is b */
	nt_registry reg;
	nt_err err = { 0 };
	registry_in(&reg, one);
	assert_int_equal(nt_registry_scan(&reg, &err), 0);
	assert_true(reg.n >= 1);
	const char *name = reg.plugins[0]->desc->name;
	const nt_plugin_entry *e = NULL;
	assert_int_equal(nt_registry_find(&reg, name, reg.plugins[0]->desc->kind,
					  "test", &e, &err), 0);
	assert_string_equal(e->file, a);
	assert_int_equal(reg.n_broken, 7); /* b to h: one each */
	check_has(reg.broken[0], b);
	check_has(reg.broken[0], "same directory");
	check_has(reg.broken[0], a);
	nt_registry_close(&reg);

	char path[2 * PATH_MAX + 2];
	snprintf(path, sizeof path, "%s:%s", two, one);
	setenv("NUTATE_PLUGIN_PATH", path, 1);
	assert_int_equal(nt_registry_init(&reg, &err), 0);
	unsetenv("NUTATE_PLUGIN_PATH");
	assert_true(reg.n_dirs >= 2);
	assert_true(reg.n_dirs >= 2);
	for (size_t i = 2; i < reg.n_dirs; i++) /* two and one alone */
		free(reg.dirs[i]);
	reg.n_dirs = 2;
	assert_int_equal(nt_registry_scan(&reg, &err), 0);
	assert_string_equal(reg.plugins[0]->file, c);
	for (size_t i = 0; i < reg.n_broken; i++)
		if (strstr(reg.broken[i], c))
			fail_msg("reported: %s", reg.broken[i]);
	nt_registry_close(&reg);

	/* one twice, as NUTATE_PLUGIN_PATH and the build tree can be: on the
	 * path once, each file read once, and none reported as its own
	 * twin */
	snprintf(path, sizeof path, "%s:%s", one, one);
	setenv("NUTATE_PLUGIN_PATH", path, 1);
	assert_int_equal(nt_registry_init(&reg, &err), 0);
	unsetenv("NUTATE_PLUGIN_PATH");
	assert_string_equal(reg.dirs[0], one);
	for (size_t i = 1; i < reg.n_dirs; i++) {
		if (strcmp(reg.dirs[i], one) == 0)
			fail_msg("%s is on the search path twice", one);
		free(reg.dirs[i]);
	}
	reg.n_dirs = 1;
	assert_int_equal(nt_registry_scan(&reg, &err), 0);
	assert_int_equal(reg.n_broken, 7);
	nt_registry_close(&reg);
	unlink(a), unlink(c);
	for (int i = 0; i < 7; i++)
		unlink(more[i]);
	rmdir(one), rmdir(two);
}

/* nt_desc_check on descriptors built here. */
static int dummy_create(const nt_host *h, const nt_config *c,
			nt_instance **out, nt_err *err)
{
	(void)h, (void)c, (void)out, (void)err;
	return NT_EFAIL;
}

static void dummy_destroy(nt_instance *self)
{
	(void)self;
}

static int dummy_eval(const nt_instance *self, const nt_atmo_query *q,
		      nt_atmosphere *out, nt_err *err)
{
	(void)self, (void)q, (void)out, (void)err;
	return NT_OK;
}

static void test_desc_check(void **state)
{
	(void)state;
	nt_err err = { 0 };
	const nt_atmosphere_ops ops = { .struct_size = sizeof ops,
					.kind = NT_KIND_ATMOSPHERE,
					.eval = dummy_eval };
	const nt_atmosphere_ops small_ops = { .struct_size = 4,
					      .kind = NT_KIND_ATMOSPHERE,
					      .eval = dummy_eval };
	const nt_atmosphere_ops no_eval = { .struct_size = sizeof no_eval,
					    .kind = NT_KIND_ATMOSPHERE };
	nt_plugin_desc d = {
		.abi_major = NT_ABI_MAJOR, .abi_minor = NT_ABI_MINOR,
		.struct_size = sizeof d, .kind = NT_KIND_ATMOSPHERE,
		.name = "t", .create = dummy_create, .destroy = dummy_destroy,
		.ops = &ops,
	};
	assert_int_equal(nt_desc_check(&d, &err), 0);
	nt_plugin_desc e = d;
	e.ops = &small_ops;
	assert_int_not_equal(nt_desc_check(&e, &err), 0);
	check_has(err.msg, "ops table is 4 bytes");
	e.ops = &no_eval;
	assert_int_not_equal(nt_desc_check(&e, &err), 0);
	check_has(err.msg, "'eval' is NULL");
	e = d;
	e.destroy = NULL;
	assert_int_not_equal(nt_desc_check(&e, &err), 0);
	check_has(err.msg, "destroy");
	e = d;
	e.name = "";
	assert_int_not_equal(nt_desc_check(&e, &err), 0);
	check_has(err.msg, "name");
	e = d;
	e.kind = NT_KIND_POLICY; /* an atmosphere table as a policy's */
	assert_int_not_equal(nt_desc_check(&e, &err), 0);
	check_has(err.msg, "policy");
	assert_string_equal(nt_kind_name(NT_KIND_AERO), "aero");
	assert_string_equal(nt_kind_name((nt_kind)42), "unknown-kind");
}

static int dummy_mass(const nt_instance *self, const nt_mass_query *q,
		      nt_mass_eval *out, nt_err *err)
{
	(void)self, (void)q, (void)out, (void)err;
	return NT_OK;
}

/* What a minor added to an enum is refused in a plugin that says an
 * older minor, and taken from that minor on; a table larger than its
 * minor's (members it appended, read by struct_size) is not refused. */
static void test_desc_minor_features(void **state)
{
	(void)state;
	nt_err err = { 0 };
	const nt_mass_ops mass = { .struct_size = sizeof mass,
				   .kind = NT_KIND_MASS, .eval = dummy_mass };
	nt_plugin_desc d = {
		.abi_major = NT_ABI_MAJOR, .abi_minor = 6,
		.struct_size = sizeof d, .kind = NT_KIND_MASS, .name = "m",
		.create = dummy_create, .destroy = dummy_destroy, .ops = &mass,
	};
	assert_int_equal(nt_desc_check(&d, &err), 0);
	d.abi_minor = 5;
	assert_int_not_equal(nt_desc_check(&d, &err), 0);
	check_has(err.msg, "plugin 'm' says ABI 1.5, but the mass kind "
		  "(NT_KIND_MASS) is ABI 1.6");

	const nt_atmosphere_ops atmo = { .struct_size = sizeof atmo,
					 .kind = NT_KIND_ATMOSPHERE,
					 .eval = dummy_eval };
	const nt_param on[] = {
		{ .key = "under", .type = NT_P_PLUGIN,
		  .count = NT_KIND_ATMOSPHERE, .flags = NT_P_REQUIRED },
		{ 0 },
	};
	d = (nt_plugin_desc){
		.abi_major = NT_ABI_MAJOR, .abi_minor = 4,
		.struct_size = sizeof d, .kind = NT_KIND_ATMOSPHERE,
		.name = "a", .params = on, .create = dummy_create,
		.destroy = dummy_destroy, .ops = &atmo,
	};
	assert_int_equal(nt_desc_check(&d, &err), 0);
	d.abi_minor = 3;
	assert_int_not_equal(nt_desc_check(&d, &err), 0);
	check_has(err.msg, "plugin 'a' says ABI 1.3, but a plugin parameter "
		  "(NT_P_PLUGIN, key 'under') is ABI 1.4: set .abi_minor");
	/* an ABI 1.0 atmosphere built with this header: its table has the
	 * 1.1 flags, which is no feature of an enum */
	d.params = NULL;
	d.abi_minor = 0;
	assert_int_equal(nt_desc_check(&d, &err), 0);
	assert_int_equal(nt_desc_needs_minor(&d, 0, "x", &err), 0);
}

/* A plugin in C++ loads and flies (steep-low's first 20 s). */
static void test_cxx_plugin(void **state)
{
	(void)state;
	if (!have_cxx()) {
		print_message("no C++ compiler: cxx_aero.so was not built\n");
		skip();
	}
	char path[PATH_MAX], set[PATH_MAX + 32];
	test_path(path, sizeof path, "valid/cxx_aero.so");
	snprintf(set, sizeof set, "aero.plugin=%s", path);
	static const char *const text =
		"[simulation]\nend_time = 20 s\nmax_time = 30 s\n"
		"[planet]\nradius = 2.089997e7 ft\ngm = 1.4115668498e16 ft^3/s^2\n"
		"[vehicle]\nmass = 50 slug\nlength = 8 ft\ndiameter = 2 ft\n"
		"inertia = 8.0 63.9 64.1 slug*ft^2\n"
		"[initial]\naltitude = 500000 ft\nflight_path_angle = -75 deg\n"
		"speed = 12000 ft/s\nbody_rates = 20.0 0.005 -0.003 rad/s\n"
		"[atmosphere]\nplugin = exponential\n"
		"density0 = 2.5033163e-6 slug/ft^3\nhalving_altitude = 13000 ft\n"
		"[aero]\nplugin = thesis-cone\n"
		"[formulation.q]\nplugin = quaternion\n"
		"[policy]\nplugin = fixed\nformulation = q\nstep = 1/16 s\n";
	const char *overrides[] = { set };
	nt_registry reg;
	nt_err err = { 0 };
	good_registry(&reg);
	nt_model_options opt = { .config_path = "cxx.ini", .config_text = text,
				 .overrides = overrides, .n_overrides = 1,
				 .registry = &reg };
	nt_model m;
	if (nt_model_load(&m, &opt, &err))
		fail_msg("%s", err.msg);
	assert_string_equal(m.aero.plugin->desc->name, "cxx-aero");
	nt_result res;
	assert_int_equal(nt_simulate(&m, NULL, NULL, &res), 0);
	assert_true(res.final.env.speed > 0);
	nt_result_free(&res);
	nt_model_free(&m);
	nt_registry_close(&reg);
}

/* Each minor version is held to its own descriptor size. */
static void test_desc_sizes(void **state)
{
	(void)state;
	assert_int_equal(NT_PLUGIN_DESC_SIZE_1_0,
			 offsetof(nt_plugin_desc, ops) + sizeof(void *));
	assert_true(NT_PLUGIN_DESC_SIZE_1_1 <= sizeof(nt_plugin_desc));
	assert_true(NT_PLUGIN_DESC_SIZE_1_2 <= sizeof(nt_plugin_desc));
	nt_registry reg = { 0 };
	nt_err err = { 0 };
	char path[PATH_MAX];
	test_path(path, sizeof path, "valid/legacy_1_1.so");
	assert_int_equal(nt_registry_open_file(&reg, path, &err), 0);
	assert_int_equal(reg.plugins[0]->desc->abi_minor, 1);
	nt_registry_close(&reg);
}

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: %s TESTPLUGINS_DIR GOOD.so...\n",
			argv[0]);
		return 2;
	}
	test_dir = argv[1];
	good = argv + 2;
	n_good = argc - 2;
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_broken_files),
		cmocka_unit_test(test_not_a_shared_object),
		cmocka_unit_test(test_not_regular_files),
		cmocka_unit_test(test_cxx_plugin),
		cmocka_unit_test(test_desc_sizes),
		cmocka_unit_test(test_loadable_test_plugins),
		cmocka_unit_test(test_good_plugins),
		cmocka_unit_test(test_find_by_name),
		cmocka_unit_test(test_find_by_path),
		cmocka_unit_test(test_scan_remembers_broken),
		cmocka_unit_test(test_broken_by_path_after_scan),
		cmocka_unit_test(test_broken_by_name),
		cmocka_unit_test(test_search_path),
		cmocka_unit_test(test_one_name_two_files),
		cmocka_unit_test(test_desc_check),
		cmocka_unit_test(test_desc_minor_features),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
