/* test_study.c - `nutate study` on tests/study/small.ini (quaternion and
 * angular-momentum at 1/8 s and 1 s, steep-low, to 100,000 ft, and two
 * histories): the CSV and Markdown have the expected rows and columns, the
 * quaternion equations at 1 s are "unstable", the angular-momentum errors
 * shrink with the step, the reference is converged, the output does not
 * depend on -j, errors in a study file name the file and line, the plot
 * data and scripts are written when gnuplot is not on the PATH, and (when
 * it is) the PNG and SVG plots are drawn.  nt_study_check validates a
 * study without flying; nt_study_sections lists the study file's tables;
 * a set stop flag writes nothing; -c naming no case is refused, and so
 * is a journal that is a FIFO; an interrupted study resumes from the runs
 * it kept; the history flights leave nothing in TMPDIR, and gnuplot is
 * started holding no file of the study. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "apps.h"
#include "batch.h"
#include "study.h"
#include "../remove_tree.h"

#define MAX_ROWS 64
#define MAX_COLS 40

static char small[1024], dir1[64], dir2[64], dir3[64], dir4[64],
	tmp[64];
static nutate_context *ctx;

typedef struct table {
	char head[MAX_COLS][64];
	size_t n_cols;
	char cell[MAX_ROWS][MAX_COLS][640];
	size_t n_rows;
} table;

/* A CSV reader for what study.c writes: quoted fields may hold commas. */
static size_t split_csv(char *line, char out[][640], size_t max)
{
	size_t n = 0;
	char *p = line;
	while (n < max) {
		char *o = out[n];
		size_t k = 0;
		if (*p == '"') {
			for (p++; *p && !(*p == '"' && p[1] != '"'); p++) {
				if (*p == '"')
					p++;
				if (k < 639)
					o[k++] = *p;
			}
			if (*p == '"')
				p++;
		} else {
			while (*p && *p != ',' && *p != '\n')
				if (k < 639)
					o[k++] = *p++;
		}
		o[k] = '\0';
		n++;
		if (*p != ',')
			break;
		p++;
	}
	return n;
}

static table *read_csv(const char *path)
{
	FILE *f = fopen(path, "r");
	assert_non_null(f);
	table *t = calloc(1, sizeof *t);
	char line[8192];
	static char head[MAX_COLS][640];
	assert_non_null(fgets(line, sizeof line, f));
	t->n_cols = split_csv(line, head, MAX_COLS);
	for (size_t i = 0; i < t->n_cols; i++)
		snprintf(t->head[i], sizeof t->head[i], "%s", head[i]);
	while (t->n_rows < MAX_ROWS && fgets(line, sizeof line, f)) {
		size_t n = split_csv(line, t->cell[t->n_rows], MAX_COLS);
		assert_int_equal(n, t->n_cols);
		t->n_rows++;
	}
	fclose(f);
	return t;
}

static int col(const table *t, const char *name)
{
	for (size_t i = 0; i < t->n_cols; i++)
		if (strcmp(t->head[i], name) == 0)
			return (int)i;
	fail_msg("no column '%s'", name);
	return -1;
}

static const char *cell(const table *t, size_t row, const char *name)
{
	return t->cell[row][col(t, name)];
}

static double num(const table *t, size_t row, const char *name)
{
	const char *s = cell(t, row, name);
	assert_true(*s);
	return strtod(s, NULL);
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	assert_non_null(f);
	static char buf[1 << 20];
	size_t n = fread(buf, 1, sizeof buf - 1, f);
	buf[n] = '\0';
	fclose(f);
	return buf;
}

static int run_study_log(const char *path, const char *out,
			 unsigned workers, int plot, const char *log_path,
			 nt_err *err)
{
	FILE *log = log_path ? fopen(log_path, "w") : NULL;
	nt_study_options o = { .ctx = ctx, .workers = workers,
			       .output_dir = out, .plot = plot, .log = log };
	int rc = nt_study_run(path, &o, err);
	if (log)
		fclose(log);
	return rc;
}

static int run_study(const char *path, const char *out, unsigned workers,
		     nt_err *err)
{
	return run_study_log(path, out, workers, 0, NULL, err);
}

static int exists(const char *dir, const char *name)
{
	char path[256];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	return access(path, F_OK) == 0;
}

static int setup(void **state)
{
	(void)state;
	snprintf(dir1, sizeof dir1, "/tmp/nutate-test-study-XXXXXX");
	snprintf(dir2, sizeof dir2, "/tmp/nutate-test-study-XXXXXX");
	snprintf(dir3, sizeof dir3, "/tmp/nutate-test-study-XXXXXX");
	snprintf(dir4, sizeof dir4, "/tmp/nutate-test-study-XXXXXX");
	snprintf(tmp, sizeof tmp, "/tmp/nutate-test-study-XXXXXX");
	if (!mkdtemp(dir1) || !mkdtemp(dir2) || !mkdtemp(dir3) ||
	    !mkdtemp(dir4) || !mkdtemp(tmp))
		return -1;
	setenv("TMPDIR", tmp, 1); /* where the history flights go */
	nt_err err = { 0 };
	if (nutate_context_new(&ctx, NULL, &err) ||
	    nt_apps_declare(ctx, &err)) {
		fprintf(stderr, "context: %s\n", err.msg);
		return -1;
	}
	int rc = run_study(small, dir1, 2, &err);
	if (rc)
		fprintf(stderr, "study: %d %s\n", rc, err.msg);
	return rc;
}

static int teardown(void **state)
{
	(void)state;
	remove_tree(dir1);
	remove_tree(dir2);
	remove_tree(dir3);
	remove_tree(dir4);
	remove_tree(tmp);
	nutate_context_free(ctx);
	return 0;
}

/* The study of setup flew its two histories in a directory of TMPDIR
 * and took it away whole: their lock files too, which it once left. */
static void test_histories_leave_nothing(void **state)
{
	(void)state;
	char names[512] = "";
	DIR *d = opendir(tmp);
	assert_non_null(d);
	for (struct dirent *e; (e = readdir(d));)
		if (strcmp(e->d_name, ".") && strcmp(e->d_name, ".."))
			snprintf(names + strlen(names),
				 sizeof names - strlen(names), " %s",
				 e->d_name);
	closedir(d);
	assert_string_equal(names, "");
}

static void test_csv_rows_and_columns(void **state)
{
	(void)state;
	char path[256];
	snprintf(path, sizeof path, "%s/small.csv", dir1);
	table *t = read_csv(path);
	static const char *const want[] = {
		"study", "case", "method", "value", "status", "t_stop_s",
		"position_error_ft", "position_error_rel",
		"velocity_error_ftps", "velocity_error_rel", "nose_error_deg",
		"attitude_error_deg", "body_rate_error_radps", "cpu_s",
		"rhs_evaluations", "steps", "message" };
	for (size_t i = 0; i < sizeof want / sizeof *want; i++)
		col(t, want[i]);
	assert_int_equal(t->n_rows, 4);
	/* Job order: methods in file order, then the values. */
	static const char *const m[4] = { "quaternion", "quaternion",
					  "angular-momentum",
					  "angular-momentum" };
	static const char *const v[4] = { "1/8 s", "1 s", "1/8 s", "1 s" };
	for (size_t r = 0; r < 4; r++) {
		assert_string_equal(cell(t, r, "study"), "small");
		assert_string_equal(cell(t, r, "case"), "steep-low");
		assert_string_equal(cell(t, r, "method"), m[r]);
		assert_string_equal(cell(t, r, "value"), v[r]);
	}
	/* The quaternion equations at 1 s: unstable, no errors. */
	assert_string_equal(cell(t, 1, "status"), "unstable");
	assert_string_equal(cell(t, 1, "position_error_ft"), "");
	assert_non_null(strstr(cell(t, 1, "message"), "unstable"));
	for (size_t r = 0; r < 4; r++) {
		if (r == 1)
			continue;
		assert_string_equal(cell(t, r, "status"), "ok");
		assert_true(fabs(num(t, r, "t_stop_s") - 33.059707) < 1e-5);
		assert_true(num(t, r, "rhs_evaluations") > 0);
		assert_true(num(t, r, "cpu_s") > 0);
	}
	/* Angular momentum: every error shrinks from 1 s to 1/8 s. */
	static const char *const err[] = {
		"position_error_ft", "velocity_error_ftps", "nose_error_deg",
		"attitude_error_deg", "body_rate_error_radps" };
	for (size_t k = 0; k < 5; k++) {
		double fine = num(t, 2, err[k]), coarse = num(t, 3, err[k]);
		assert_true(fine > 0 && fine < coarse / 10);
	}
	/* The quaternion equations at 1/8 s roll tens of degrees off. */
	assert_true(num(t, 0, "attitude_error_deg") > 1);
	assert_true(num(t, 0, "attitude_error_deg") >
		    100 * num(t, 2, "attitude_error_deg"));
	free(t);
}

static void test_reference_converged(void **state)
{
	(void)state;
	char path[256];
	snprintf(path, sizeof path, "%s/small-reference.csv", dir1);
	table *t = read_csv(path);
	int used = 0;
	for (size_t r = 0; r < t->n_rows; r++) {
		if (strcmp(cell(t, r, "used"), "yes") != 0)
			continue;
		used++;
		/* The last two refinements agree to the asked tolerances. */
		assert_true(num(t, r, "position_diff_ft") <= 1e-6);
		assert_true(num(t, r, "attitude_diff_deg") <= 1e-9 * 57.3);
		/* And land on the spec's converged 100,000 ft state. */
		assert_true(fabs(num(t, r, "x_ft") - 20999719.1161) < 1e-3);
		assert_true(fabs(num(t, r, "z_ft") - 102650.1194) < 1e-3);
		assert_true(fabs(num(t, r, "t_s") - 33.059707) < 1e-6);
	}
	assert_true(used >= 1);
	free(t);
}

static void test_markdown(void **state)
{
	(void)state;
	char path[256];
	snprintf(path, sizeof path, "%s/small.md", dir1);
	const char *md = slurp(path);
	assert_non_null(strstr(md, "# Test: quaternion and angular-momentum"));
	assert_non_null(strstr(md, "### Velocity error (ft/s) at 100000 ft"));
	assert_non_null(strstr(md, "### Position error (ft) at 100000 ft"));
	assert_non_null(strstr(md, "### Execution time"));
	assert_non_null(strstr(md, "### Attitude and body-rate errors"));
	assert_non_null(strstr(md, "| step (s) | Quaternion abs | Quaternion "
				   "rel | Angular momentum abs |"));
	assert_non_null(strstr(md, "\n| 1 | unstable | unstable | "));
	assert_non_null(strstr(md, "\n| 1/8 | "));
	assert_non_null(strstr(md, "converged at"));
	assert_non_null(strstr(md, "The last two refinements differ by"));
	/* The plot script is written even without gnuplot. */
	snprintf(path, sizeof path, "%s/small.gp", dir1);
	assert_non_null(strstr(slurp(path), "index 0 using 1:2"));
}

/* Drop the columns that measure time; the rest must be identical. */
static void strip_times(table *t)
{
	int c[] = { col(t, "cpu_s"), col(t, "wall_s"), col(t, "flights") };
	for (size_t r = 0; r < t->n_rows; r++)
		for (size_t k = 0; k < 3; k++)
			t->cell[r][c[k]][0] = '\0';
}

static void test_same_output_for_any_j(void **state)
{
	(void)state;
	nt_err err = { 0 };
	assert_int_equal(run_study(small, dir2, 1, &err), 0);
	char a[256], b[256];
	snprintf(a, sizeof a, "%s/small.csv", dir1);
	snprintf(b, sizeof b, "%s/small.csv", dir2);
	table *ta = read_csv(a), *tb = read_csv(b);
	strip_times(ta);
	strip_times(tb);
	assert_int_equal(ta->n_rows, tb->n_rows);
	for (size_t r = 0; r < ta->n_rows; r++)
		for (size_t c = 0; c < ta->n_cols; c++)
			assert_string_equal(ta->cell[r][c], tb->cell[r][c]);
	free(ta);
	free(tb);
}

/* A study file with text in /tmp; path gets its name. */
static void write_study(char *path, const char *text)
{
	int fd = mkstemp(path);
	assert_true(fd >= 0);
	size_t n = strlen(text);
	assert_int_equal(write(fd, text, n), (ssize_t)n);
	close(fd);
}

/* Errors in a study file: the shared validator's messages, with the file
 * and line, and exit status 2. */
static void test_bad_study_file(void **state)
{
	(void)state;
	static const struct {
		const char *text, *want;
	} bad[] = {
		{ "[study]\nstop_altitude = 100000 ft\nreference = r\n"
		  "[case.a]\nconfig = x.ini\n[method.m]\nsweep = policy.step\n"
		  "values = 1 s\nstep = 2\n",
		  ":9: [method.m] unknown key 'step' for a study's "
		  "[method.NAME]" },
		{ "[study]\nstop_altitude = 100000 s\n",
		  ":2: [study] stop_altitude = 100000 s: " },
		{ "[study]\nrepeat = 0\n", ":2: [study] repeat = 0: must be in "
					   "[1, 1000]" },
		{ "[study]\nstop_altitude = 0 ft\n[case.a]\nlabel = A\n",
		  "[case.a] missing required key 'config'" },
		{ "[study]\nstop_altitude = 0 ft\n[cases.a]\nconfig = x\n",
		  ":3: unknown section [cases.a]" },
		/* named by its header, also when it has no keys */
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nset = policy.step=1 s\n"
		  "[mehtod.n]\n\n[reference.r]\nrefine = a.b\nstart = 1 s\n",
		  ":8: unknown section [mehtod.n]" },
		/* a refine that is no section.key: named by its line */
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nset = policy.step=1 s\n"
		  "[reference.r]\nrefine = nan\nstart = 1 s\n",
		  ":9: [reference.r] refine = 'nan': expected section.key" },
		{ "[study]\ntitle = a\nname = n\ntitle = b\n",
		  ":4: [study] key 'title' given twice" },
		{ "[study]\nstop_altitude = 0 ft\n[reference.r]\nrefine = a.b\n"
		  "start = 1 s\nfactor = 2\n",
		  ":6: [reference.r] factor = 2: must be in (0, 1)" },
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nsweep = policy.step\n"
		  "values = 1 fortnights\n", ":8: [method.m] values: " },
		/* the study's own cross-references name their line too */
		{ "[study]\nstop_altitude = 0 ft\nreference = rf\n[case.a]\n"
		  "config = x.ini\n[method.m]\nset = policy.step=1 s\n"
		  "[reference.r]\nrefine = a.b\nstart = 1 s\n",
		  ":3: [study] reference names 'rf' but there is no "
		  "[reference.rf]" },
		/* a config that cannot be read: the line that names it */
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = nutate-no-such-config.ini\n[method.m]\n"
		  "set = policy.step=1 s\n[reference.r]\nrefine = a.b\n"
		  "start = 1 s\n",
		  ":5: [case.a] config: /tmp/nutate-no-such-config.ini: " },
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nconfig = nutate-no-such-{case}"
		  ".ini\nset = policy.step=1 s\n[reference.r]\nrefine = a.b\n"
		  "start = 1 s\n",
		  ":7: [method.m] config: /tmp/nutate-no-such-a.ini: " },
		/* every name of the list, also those after the one used */
		{ "[study]\nstop_altitude = 0 ft\nreference = r rf\n[case.a]\n"
		  "config = x.ini\n[method.m]\nset = policy.step=1 s\n"
		  "[reference.r]\nrefine = a.b\nstart = 1 s\n",
		  ":3: [study] reference names 'rf' but there is no "
		  "[reference.rf]" },
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n"
		  "cross_check = r rf\n[case.a]\nconfig = x.ini\n[method.m]\n"
		  "set = policy.step=1 s\n[reference.r]\nrefine = a.b\n"
		  "start = 1 s\n",
		  ":4: [study] cross_check names 'rf' but there is no "
		  "[reference.rf]" },
		/* a reference's integrator, also in one that is not used
		 * (it was skipped in silence as one this build lacked) */
		{ "[study]\nstop_altitude = 0 ft\nreference = r rf\n[case.a]\n"
		  "config = x.ini\n[method.m]\nset = policy.step=1 s\n"
		  "[reference.r]\nrefine = a.b\nstart = 1 s\n[reference.rf]\n"
		  "set = simulation.integrator=dop835\nrefine = a.b\n"
		  "start = 1 s\n",
		  ":12: [reference.rf] set = 'simulation.integrator=dop835': "
		  "'dop835' is not an integrator; did you mean 'dop853'? (one "
		  "of rk4, " },
		{ "[study]\ntitle = t\n[case.a]\nconfig = x.ini\n",
		  ":1: [study] needs stop_altitude" },
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n"
		  "cases = a b\n[case.a]\nconfig = x.ini\n[method.m]\n"
		  "set = policy.step=1 s\n",
		  ":4: [study] cases names 'b' but there is no [case.b]" },
		/* with the nearest name there is */
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n"
		  "cases = alpah\n[case.alpha]\nconfig = x.ini\n[method.m]\n"
		  "set = policy.step=1 s\n",
		  ":4: [study] cases names 'alpah' but there is no "
		  "[case.alpah]; did you mean 'alpha'?" },
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n"
		  "methods = unmodifed\n[case.a]\nconfig = x.ini\n"
		  "[method.unmodified]\nset = policy.step=1 s\n",
		  ":4: [study] methods names 'unmodifed' but there is no "
		  "[method.unmodifed]; did you mean 'unmodified'?" },
		{ "[study]\nstop_altitude = 0 ft\nreference = dop835\n"
		  "[case.a]\nconfig = x.ini\n[method.m]\n"
		  "set = policy.step=1 s\n[reference.dop853]\nrefine = a.b\n"
		  "start = 1 s\n",
		  ":3: [study] reference names 'dop835' but there is no "
		  "[reference.dop835]; did you mean 'dop853'?" },
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n"
		  "methods = m m\n[case.a]\nconfig = x.ini\n[method.m]\n"
		  "set = policy.step=1 s\n",
		  ":4: [study] methods names 'm' twice" },
		/* a key written twice is not a continuation of the first */
		{ "[study]\nstop_altitude = 100000 ft\nstop_altitude = 0 ft\n",
		  ":3: [study] key 'stop_altitude' given twice" },
		{ "[study]\ninclude = x.ini\nrepeat = 5\n",
		  ":3: [study] repeat: a study file with [study] include = is "
		  "a collection" },
		/* a collection's study that cannot be read: the include line
		 * that names it */
		{ "[study]\ntitle = c\ninclude = nutate-no-such-study.ini\n",
		  ":3: [study] include nutate-no-such-study.ini: /tmp/nutate-"
		  "no-such-study.ini: cannot read file: No such file" },
		/* the thesis' numbers: a number (or 'unstable') a value */
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nsweep = policy.step\n"
		  "values = 1 2 s\n[thesis.a.m]\nvelocity = 1e-2 nan\n",
		  ":10: [thesis.a.m] velocity = '1e-2 nan': expected 2 finite "
		  "numbers or 'unstable'" },
		/* decimal numbers, as a config's: no hexadecimal */
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nsweep = policy.step\n"
		  "values = 1 2 s\n[thesis.a.m]\nvelocity = 1e-2 0x10\n",
		  ":10: [thesis.a.m] velocity = '1e-2 0x10': expected 2 finite "
		  "numbers or 'unstable'" },
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nset = policy.step=1 s\n"
		  "[reference.r]\nrefine = policy.step\nstart = 0x10 s\n",
		  ":10: [reference.r] start: '0x10 s': '0x10' is a "
		  "hexadecimal number; write it in decimal" },
		/* read as a config's: a number too small for a double is
		 * refused as such, not taken for a unit or for 0 */
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nsweep = policy.step\n"
		  "values = 1 1e-400\n",
		  ":8: [method.m] values: '1 1e-400': '1e-400' is too small: "
		  "nearer 0 than 4.9e-324" },
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nsweep = policy.step\n"
		  "values = 1 2 s\n[thesis.a.m]\nvelocity = 1e-2 1e-400\n",
		  ":10: [thesis.a.m] velocity = '1e-2 1e-400': expected 2 finite "
		  "numbers or 'unstable'" },
		{ "[study]\nstop_altitude = 0 ft\nreference = r\n[case.a]\n"
		  "config = x.ini\n[method.m]\nset = policy.step=1 s\n"
		  "[thesis.b.m]\nvelocity = 1\n",
		  ":8: [thesis.b.m]: no case and method of the study" },
	};
	for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
		char path[] = "/tmp/nutate-test-bad-study-XXXXXX";
		write_study(path, bad[i].text);
		nt_err err = { 0 };
		assert_int_equal(run_study(path, dir2, 1, &err), 2);
		if (!strstr(err.msg, bad[i].want))
			fail_msg("study %zu: '%s' lacks '%s'", i, err.msg,
				 bad[i].want);
		assert_int_equal(strncmp(err.msg, path, strlen(path)), 0);
		/* nutate check says the same without flying. */
		nt_err cerr = { 0 };
		assert_int_equal(nt_study_check(ctx, path, &cerr), NT_EINVAL);
		assert_string_equal(cerr.msg, err.msg);
		remove(path);
	}
	/* a study file that is not there: named, and not called a config */
	nt_err err = { 0 };
	const char *gone = "/tmp/nutate-no-such-study.ini";
	assert_int_equal(run_study(gone, dir2, 1, &err), 2);
	assert_string_equal(err.msg, "/tmp/nutate-no-such-study.ini: cannot "
				     "read file: No such file or directory");
}

/* nt_study_check: small.ini builds; a run whose settings do not build a
 * model, or whose config or overlay file is missing, is named, a setting
 * or file by the study file's line that gives it (8: the method's first
 * line). */
static void test_check(void **state)
{
	(void)state;
	nt_err err = { 0 };
	assert_int_equal(nt_study_check(ctx, small, &err), 0);
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	static const struct {
		const char *method, *at, *want;
	} bad[] = {
		{ "set = policy.step=-1 s\n", ":8: [policy] step = -1 s",
		  "(t: a, m)" },
		/* a file that cannot be read: the study line that names
		 * it, its section and key */
		{ "overlay = no-such-overlay.ini\n", ":8: [method.m] overlay: "
		  "/tmp/no-such-overlay.ini: ", "(t: a, m)" },
		{ "config = no-such-config.ini\n", ":8: [method.m] config: "
		  "/tmp/no-such-config.ini: ", "(t: a, m)" },
		{ "set = policy.step=1 s\n[case.b]\nconfig = no-such-case.ini\n",
		  ":10: [case.b] config: /tmp/no-such-case.ini: ", "(t: b, " },
		{ "set = policy.step=1 s\n[history.h]\noverlay = no.ini\n",
		  ":10: [history.h] overlay: /tmp/no.ini: ", "(t: a, history h)" },
		{ "set = policy.no_such_key=1\n", ":8: [policy] unknown key "
		  "'no_such_key'", "(t: a, m)" },
	};
	for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
		char path[] = "/tmp/nutate-test-check-study-XXXXXX", text[2048];
		snprintf(text, sizeof text,
			 "[study]\nname = t\nstop_altitude = 100000 ft\n"
			 "reference = r\n[case.a]\nconfig = %s/configs/thesis/"
			 "steep-low.ini\n[method.m]\n%s[reference.r]\n"
			 "set = policy.plugin=fixed\nrefine = policy.step\n"
			 "start = 1/16 s\n", root ? root : ".", bad[i].method);
		write_study(path, text);
		nt_err e = { 0 };
		assert_int_equal(nt_study_check(ctx, path, &e), NT_EINVAL);
		if (!strstr(e.msg, bad[i].want))
			fail_msg("check %zu: '%s' lacks '%s'", i, e.msg,
				 bad[i].want);
		if (bad[i].at && (strncmp(e.msg, path, strlen(path)) ||
				  strncmp(e.msg + strlen(path), bad[i].at,
					  strlen(bad[i].at))))
			fail_msg("check %zu: '%s' does not begin '%s%s'", i,
				 e.msg, path, bad[i].at);
		/* nutate study refuses the file the same way, before any
		 * flight and before its output directory is made */
		char out[] = "/tmp/nutate-test-check-out-XXXXXX";
		assert_non_null(mkdtemp(out));
		rmdir(out);
		nt_err r = { 0 };
		assert_int_equal(run_study(path, out, 1, &r), 2);
		if (strcmp(r.msg, e.msg))
			fail_msg("study %zu: '%s' is not '%s'", i, r.msg,
				 e.msg);
		struct stat st;
		assert_int_not_equal(stat(out, &st), 0);
		remove(path);
	}
}

/* A study read from the current directory names the files beside it as
 * they are written (no "./" before them), as a regression manifest
 * does. */
static void test_check_here(void **state)
{
	(void)state;
	char dir[] = "/tmp/nutate-test-check-here-XXXXXX", cwd[4096];
	assert_non_null(mkdtemp(dir));
	assert_non_null(getcwd(cwd, sizeof cwd));
	assert_int_equal(chdir(dir), 0);
	FILE *f = fopen("s.ini", "w");
	assert_non_null(f);
	fputs("[study]\nname = t\nstop_altitude = 100000 ft\n"
	      "reference = r\n[case.a]\nconfig = no-such-case.ini\n"
	      "[method.m]\nset = policy.step=1 s\n[reference.r]\n"
	      "set = policy.plugin=fixed\nrefine = policy.step\n"
	      "start = 1/16 s\n", f);
	fclose(f);
	nt_err e = { 0 };
	assert_int_equal(nt_study_check(ctx, "s.ini", &e), NT_EINVAL);
	const char *want = "s.ini:6: [case.a] config: no-such-case.ini: "
			   "cannot read file";
	if (strncmp(e.msg, want, strlen(want)))
		fail_msg("'%s' does not begin '%s'", e.msg, want);
	remove("s.ini");
	assert_int_equal(chdir(cwd), 0);
	rmdir(dir);
}

/* A reference whose refined key no model has is refused before anything
 * flies, named by the study's refine = line (9), as nutate check does;
 * it was flown, every level an error whose message went nowhere, and the
 * study said the reference did not converge. */
/* A study of steep-low with reference r of these lines after its
 * "set = policy.plugin=fixed" (line 8), and method m. */
static void write_ref_study(char *path, const char *ref)
{
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	char text[2048];
	snprintf(text, sizeof text,
		 "[study]\nname = t\nstop_altitude = 100000 ft\n"
		 "reference = r\n[case.a]\nconfig = %s/configs/thesis/"
		 "steep-low.ini\n[reference.r]\nset = policy.plugin=fixed\n"
		 "%s[method.m]\nset = policy.step=1 s\n", root ? root : ".",
		 ref);
	write_study(path, text);
}

static void test_bad_reference(void **state)
{
	(void)state;
	char path[] = "/tmp/nutate-test-bad-ref-XXXXXX";
	write_ref_study(path, "refine = policy.stp\nstart = 1/16 s\n");
	char out[] = "/tmp/nutate-test-bad-ref-out-XXXXXX";
	assert_non_null(mkdtemp(out));
	rmdir(out);
	nt_err e = { 0 };
	assert_int_equal(run_study(path, out, 1, &e), 2);
	char want[200];
	snprintf(want, sizeof want, "%s:9: [policy] unknown key 'stp'", path);
	if (strncmp(e.msg, want, strlen(want)))
		fail_msg("'%s' does not begin '%s'", e.msg, want);
	struct stat st;
	assert_int_not_equal(stat(out, &st), 0); /* nothing written */
	nt_err c = { 0 };
	assert_int_equal(nt_study_check(ctx, path, &c), NT_EINVAL);
	assert_int_equal(strncmp(c.msg, want, strlen(want)), 0);
	remove(path);
}

/* Fly the study of write_ref_study with reference lines ref, on one
 * worker, into a new directory; its log kept in log (160 bytes) and
 * its Markdown in md (160 bytes); the exit status.  ref_study_done()
 * removes them. */
static int ref_study_flown(char *path, const char *ref, char *out,
			   char *log, char *md)
{
	write_ref_study(path, ref);
	assert_non_null(mkdtemp(out));
	snprintf(log, 160, "%s.log", out);
	snprintf(md, 160, "%s/t.md", out);
	nt_err e = { 0 };
	return run_study_log(path, out, 1, 0, log, &e);
}

static void ref_study_done(const char *path, const char *out,
			   const char *log)
{
	remove_tree(out);
	remove(log);
	remove(path);
}

/* A reference whose refined key the config does not use (rtol under
 * RK4's fixed step) flies the same run at every level: it is not
 * converged (status 1), and the message names the refine = line (9)
 * and says so.  It "converged", its levels differing by exactly 0, and
 * every error was measured against RK4 at 1/16 s. */
static void test_reference_that_changes_nothing(void **state)
{
	(void)state;
	char path[] = "/tmp/nutate-test-same-ref-XXXXXX";
	char out[] = "/tmp/nutate-test-same-ref-out-XXXXXX";
	char log[160], md[160];
	assert_int_equal(ref_study_flown(path, "refine = simulation.rtol\n"
					 "start = 1e-6\nfactor = 1/10\n"
					 "max_refinements = 4\n",
					 out, log, md),
			 1);
	char want[200];
	snprintf(want, sizeof want, "%s:9: [reference.r] refine = "
		 "simulation.rtol changes nothing in this config", path);
	const char *text = slurp(log); /* one buffer: read one at a time */
	if (!strstr(text, want))
		fail_msg("no '%s' in: %s", want, text);
	if (!strstr(text, "runs and 1 reference, on 1 worker\n"))
		fail_msg("'1 reference', '1 worker' in: %s", text);
	text = slurp(md);
	if (!strstr(text, "**not converged**") ||
	    !strstr(text, "flew the same run"))
		fail_msg("the Markdown calls it converged: %s", text);
	ref_study_done(path, out, log);
}

/* A reference that does not converge within max_refinements says what
 * to change (status 1); it said only that it did not converge. */
static void test_unconverged_reference_says_what_to_do(void **state)
{
	(void)state;
	char path[] = "/tmp/nutate-test-unconv-ref-XXXXXX";
	char out[] = "/tmp/nutate-test-unconv-ref-out-XXXXXX";
	char log[160], md[160];
	assert_int_equal(ref_study_flown(path, "refine = policy.step\n"
					 "start = 1/8 s\nmax_refinements = 2\n",
					 out, log, md),
			 1);
	const char *text = slurp(log);
	if (!strstr(text, "reference 'r' did not converge within 2 "
			  "refinements; allow more (max_refinements)"))
		fail_msg("no advice in: %s", text);
	ref_study_done(path, out, log);
}

/* Study file path refused by nutate study (status 2, e) and by nutate
 * check (c). */
static void refused_by_both(const char *path, nt_err *e, nt_err *c)
{
	char out[] = "/tmp/nutate-test-refused-out-XXXXXX";
	assert_non_null(mkdtemp(out));
	rmdir(out);
	assert_int_equal(run_study(path, out, 1, e), 2);
	assert_int_equal(nt_study_check(ctx, path, c), NT_EINVAL);
}

/* A reference none of whose levels builds: nutate check (which builds
 * its first and last levels) and nutate study (its first four) name the
 * same level, the first; they named whichever document sorted first. */
static void test_bad_reference_level(void **state)
{
	(void)state;
	char path[] = "/tmp/nutate-test-bad-level-XXXXXX";
	write_ref_study(path, "set = vehicle.mass=-1 slug\n"
			"refine = policy.step\nstart = 1/16 s\n");
	nt_err e = { 0 }, c = { 0 };
	refused_by_both(path, &e, &c);
	if (!strstr(c.msg, "(t: a, reference r at 1/16 s)") ||
	    strcmp(c.msg, e.msg))
		fail_msg("check: '%s', study: '%s'", c.msg, e.msg);
	remove(path);
}

/* A collection that includes itself: refused as a cycle at its include
 * line, by nutate study and nutate check alike (it was "includes nested
 * too deep", as if the studies were only many). */
static void test_include_cycle(void **state)
{
	(void)state;
	char path[] = "/tmp/nutate-test-cycle-XXXXXX", text[256];
	write_study(path, "");
	snprintf(text, sizeof text, "[study]\ntitle = c\ninclude = %s\n",
		 strrchr(path, '/') + 1);
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
	nt_err e = { 0 }, c = { 0 };
	refused_by_both(path, &e, &c);
	char want[200];
	snprintf(want, sizeof want, "%s:3: [study] include ", path);
	if (strncmp(e.msg, want, strlen(want)) ||
	    !strstr(e.msg, ": includes itself (a cycle of [study] include)") ||
	    strcmp(c.msg, e.msg))
		fail_msg("study: '%s', check: '%s'", e.msg, c.msg);
	remove(path);
}

/* The study file's tables: every family, and every default valid. */
static void test_sections(void **state)
{
	(void)state;
	static const char *const names[] = { "study", "case.*", "method.*",
		"reference.*", "history.*", "thesis.*" };
	const nutate_section_info *s = nt_study_sections();
	for (size_t i = 0; i < 6; i++, s++) {
		assert_string_equal(s->name, names[i]);
		assert_non_null(s->doc);
		char text[1024], sec[64];
		snprintf(sec, sizeof sec, "%s", s->name);
		char *star = strchr(sec, '*');
		if (star)
			*star = 'x';
		int k = snprintf(text, sizeof text, "[%s]\n", sec);
		for (const nt_param *p = s->params; p->key; p++) {
			assert_non_null(p->doc);
			if (p->flags & NT_P_REQUIRED)
				k += snprintf(text + k, sizeof text - (size_t)k,
					      "%s = a.b\n", p->key);
		}
		nutate_doc *d;
		nt_err err = { 0 };
		assert_int_equal(nutate_doc_parse(&d, "t.ini", text, &err), 0);
		if (nutate_doc_check(d, sec, s->params, s->name, &err))
			fail_msg("[%s]: %s", sec, err.msg);
		nutate_doc_free(d);
	}
	assert_null(s->name);
}

/* A stop flag already set: nothing flown, nothing written, 1. */
/* A study's runs are kept in DIR/study-runs.journal as they end: an
 * interrupted study (here, its journal cut after three runs and in the
 * middle of the fourth) resumes with --resume, flies only the runs it
 * lacks, and writes the tables of a whole study; a journal of another
 * format is not used. */
static void test_resume(void **state)
{
	(void)state;
	char dir[64] = "/tmp/nutate-test-study-XXXXXX", path[128], log[160];
	assert_non_null(mkdtemp(dir));
	nt_err err = { 0 };
	assert_int_equal(run_study(small, dir, 2, &err), 0);
	snprintf(path, sizeof path, "%s/study-runs.journal", dir);
	FILE *f = fopen(path, "rb");
	assert_non_null(f);
	static char buf[1 << 22];
	size_t n = fread(buf, 1, sizeof buf, f), at;
	fclose(f);
	char *nl = memchr(buf, '\n', n);
	assert_non_null(nl);
	at = (size_t)(nl - buf) + 1;
	for (int k = 0; k < 3; k++) { /* three whole runs */
		uint32_t len;
		memcpy(&len, buf + at, sizeof len);
		at += sizeof len + len + sizeof(nt_batch_record);
		assert_true(at < n);
	}
	f = fopen(path, "wb");
	fwrite(buf, 1, at + 100, f); /* and the start of a fourth */
	fclose(f);
	char whole[128];
	snprintf(whole, sizeof whole, "%s/small.csv", dir);
	table *before = read_csv(whole);
	snprintf(log, sizeof log, "%s/log", dir);
	FILE *lf = fopen(log, "w");
	nt_study_options o = { .ctx = ctx, .workers = 2, .output_dir = dir,
			       .resume = 1, .log = lf };
	assert_int_equal(nt_study_run(small, &o, &err), 0);
	fclose(lf);
	assert_non_null(strstr(slurp(log), "nutate: 3 runs taken from"));
	table *after = read_csv(whole);
	strip_times(before);
	strip_times(after);
	assert_int_equal(after->n_rows, before->n_rows);
	for (size_t r = 0; r < after->n_rows; r++)
		for (size_t c = 0; c < after->n_cols; c++)
			assert_string_equal(after->cell[r][c],
					    before->cell[r][c]);
	/* the journal was written again whole: a second resume takes all */
	lf = fopen(log, "w");
	o.log = lf;
	assert_int_equal(nt_study_run(small, &o, &err), 0);
	fclose(lf);
	assert_null(strstr(slurp(log), "nutate: 3 runs taken"));
	assert_non_null(strstr(slurp(log), "runs taken from"));
	/* another format: flown again, and said so */
	f = fopen(path, "r+b");
	fputc('X', f);
	fclose(f);
	lf = fopen(log, "w");
	o.log = lf;
	assert_int_equal(nt_study_run(small, &o, &err), 0);
	fclose(lf);
	assert_non_null(strstr(slurp(log), "is from another nutate"));
	assert_null(strstr(slurp(log), "runs taken from"));
	/* no journal at all (another -o): said, and everything flown */
	assert_int_equal(unlink(path), 0);
	lf = fopen(log, "w");
	o.log = lf;
	assert_int_equal(nt_study_run(small, &o, &err), 0);
	fclose(lf);
	char want[200];
	snprintf(want, sizeof want, "nutate: --resume: there is no %s: every "
		 "run is flown\n", path);
	if (!strstr(slurp(log), want))
		fail_msg("no '%s' in: %s", want, slurp(log));
	free(before);
	free(after);
	remove_tree(dir);
}

static void test_stop(void **state)
{
	(void)state;
	char dir[64] = "/tmp/nutate-test-study-XXXXXX";
	assert_non_null(mkdtemp(dir));
	volatile sig_atomic_t stop = 1;
	nt_study_options o = { .ctx = ctx, .workers = 2, .output_dir = dir,
			       .stop = &stop };
	nt_err err = { 0 };
	assert_int_equal(nt_study_run(small, &o, &err), 1);
	assert_false(exists(dir, "small.csv"));
	assert_false(exists(dir, "small.md"));
	remove_tree(dir);
}

/* -c with a name that is no case of the study is refused, nearest case
 * suggested, before anything is flown or written: a misspelt case is
 * not left out silently. */
static void test_unknown_case(void **state)
{
	(void)state;
	char dir[64] = "/tmp/nutate-test-study-XXXXXX";
	assert_non_null(mkdtemp(dir));
	const char *const cases[] = { "steep-low", "steep-lo" };
	nt_study_options o = { .ctx = ctx, .workers = 1, .output_dir = dir,
			       .cases = cases, .n_cases = 2 };
	nt_err err = { 0 };
	assert_int_equal(nt_study_run(small, &o, &err), 2);
	assert_non_null(strstr(err.msg, "-c steep-lo: the study has no case "
				       "of that name; did you mean "
				       "'steep-low'?"));
	assert_false(exists(dir, "small.csv"));
	assert_false(exists(dir, "study-runs.journal"));
	remove_tree(dir);
}

/* A collection that includes one study twice: the second include line,
 * then the first; it was the two paths alone, with no line of the
 * collection. */
static void test_included_twice(void **state)
{
	(void)state;
	char path[] = "/tmp/nutate-test-twice-XXXXXX", text[2200];
	snprintf(text, sizeof text,
		 "[study]\ntitle = t\ninclude = %s\ninclude = %s\n", small,
		 small);
	write_study(path, text);
	nt_err err = { 0 };
	assert_int_equal(nt_study_check(ctx, path, &err), NT_EINVAL);
	char want[3000];
	snprintf(want, sizeof want, "%s:4: [study] include %s: ", path, small);
	if (strncmp(err.msg, want, strlen(want)))
		fail_msg("'%s' does not begin '%s'", err.msg, want);
	snprintf(want, sizeof want, "(the first by %s:3: [study] include ",
		 path);
	if (!strstr(err.msg, want))
		fail_msg("'%s' lacks '%s'", err.msg, want);
	remove(path);
}

/* A journal that is no regular file (a FIFO) is refused, with --resume
 * or without, before anything flies: it is neither waited on nor
 * written. */
static void test_journal_not_regular(void **state)
{
	(void)state;
	char dir[64] = "/tmp/nutate-test-study-XXXXXX", fifo[128];
	assert_non_null(mkdtemp(dir));
	snprintf(fifo, sizeof fifo, "%s/study-runs.journal", dir);
	assert_int_equal(mkfifo(fifo, 0666), 0);
	for (int resume = 0; resume < 2; resume++) {
		nt_study_options o = { .ctx = ctx, .workers = 1,
				       .output_dir = dir, .resume = resume };
		nt_err err = { 0 };
		assert_int_equal(nt_study_run(small, &o, &err), 2);
		assert_non_null(strstr(err.msg, "study-runs.journal': not a "
					       "regular file"));
		assert_false(exists(dir, "small.csv"));
	}
	remove_tree(dir);
}

/* One whitespace-separated table of a gnuplot data file: the rows of
 * block `index` (blocks are separated by two blank lines). */
static size_t read_block(const char *path, int index, double rows[][12],
			 size_t max, size_t *n_cols)
{
	FILE *f = fopen(path, "r");
	assert_non_null(f);
	char line[1024];
	int block = 0, blank = 0, data = 0;
	size_t n = 0;
	while (fgets(line, sizeof line, f)) {
		if (line[0] == '\n') {
			if (++blank == 2 && data) {
				block++;
				data = 0;
			}
			if (block > index)
				break;
			continue;
		}
		blank = 0;
		if (line[0] == '#')
			continue;
		data = 1;
		if (block != index || n == max)
			continue;
		size_t k = 0;
		char *p = line, *end;
		while (k < 12) {
			double v = strtod(p, &end);
			if (end == p)
				break;
			rows[n][k++] = v;
			p = end;
		}
		*n_cols = k;
		n++;
	}
	fclose(f);
	return n;
}

/* Without gnuplot on the PATH: a note, no plots, but every data file and
 * script; the step data mark the unstable run; the histories' phases are
 * continuous, and the coarse history keeps count of the turns. */
static void test_plot_data_without_gnuplot(void **state)
{
	(void)state;
	char log[128], path[256];
	const char *saved = getenv("PATH");
	char *keep = saved ? strdup(saved) : NULL;
	setenv("PATH", dir4, 1); /* an empty directory */
	snprintf(log, sizeof log, "%s/log", dir4);
	nt_err err = { 0 };
	int rc = run_study_log(small, dir3, 2, 1, log, &err);
	if (keep)
		setenv("PATH", keep, 1);
	free(keep);
	assert_int_equal(rc, 0);
	assert_non_null(strstr(slurp(log), "gnuplot not found"));
	assert_true(exists(dir3, "small.dat"));
	assert_true(exists(dir3, "small.gp"));
	assert_true(exists(dir3, "small-histories.dat"));
	assert_false(exists(dir3, "small-steep-low.png"));
	assert_false(exists(dir3, "small-steep-low.svg"));
	snprintf(path, sizeof path, "%s/small.gp", dir3);
	const char *gp = slurp(path);
	assert_non_null(strstr(gp, "set output \"small-steep-low.\".fmt"));
	assert_non_null(strstr(gp, "set output \"small-step-steep-low.\".fmt"));
	assert_non_null(strstr(gp, "set output "
				   "\"small-histories-steep-low.\".fmt"));
	assert_non_null(strstr(gp, "title 'unstable (drawn under the top "
				   "edge)'"));
	/* The quaternion block: 1/8 s completed, 1 s unstable. */
	static double rows[400][12];
	size_t nc = 0;
	snprintf(path, sizeof path, "%s/small.dat", dir3);
	assert_int_equal(read_block(path, 0, rows, 400, &nc), 2);
	assert_int_equal(nc, 8);
	assert_true(rows[0][7] == 0 && rows[0][1] > 0);
	assert_true(rows[1][7] == 1 && isnan(rows[1][1]));
	assert_true(fabs(rows[1][6] - 1) < 1e-12);
	/* Histories: t alt alpha A1 A2 Ah P1 P2 Ph. */
	snprintf(path, sizeof path, "%s/small-histories.dat", dir3);
	static double coarse[400][12], fine[400][12];
	size_t nk = read_block(path, 0, coarse, 400, &nc);
	assert_int_equal(nc, 9);
	size_t nf = read_block(path, 1, fine, 400, &nc);
	assert_true(nk > 30 && nk < 60); /* 1 s steps, and the events */
	assert_true(nf > 100 && nf < 400); /* thinned */
	double *lc = coarse[nk - 1], *lf = fine[nf - 1];
	assert_true(fabs(lc[0] - 33.059707) < 1e-5);
	assert_true(fabs(lf[0] - 33.059707) < 1e-5);
	assert_true(fabs(lc[1] - 100000) < 1e-3);
	/* P1 turns at about omega1 / 2 = 10 rad/s, P2 at -10 rad/s. */
	assert_true(fabs(lf[6] - lf[0] * 10) < 0.05 * lf[0] * 10);
	assert_true(fabs(lf[7] + lf[0] * 10) < 0.05 * lf[0] * 10);
	for (size_t i = 1; i < nf; i++)
		assert_true(fabs(fine[i][6] - fine[i - 1][6]) < M_PI);
	/* The coarse history counts the same turns (its phase errors are
	 * well under a turn), and its amplitudes agree. */
	for (int k = 6; k < 9; k++)
		assert_true(fabs(lc[k] - lf[k]) < 0.5);
	for (int k = 3; k < 6; k++)
		assert_true(fabs(lc[k] - lf[k]) < 0.01 * fabs(lf[k]) + 1e-6);
}

/* With gnuplot (when this machine has it): PNG and SVG, linked from the
 * Markdown. */
static void test_plots_with_gnuplot(void **state)
{
	(void)state;
	if (system("command -v gnuplot >/dev/null 2>&1") != 0) {
		skip();
		return;
	}
	char dir[64] = "/tmp/nutate-test-study-XXXXXX", path[256];
	assert_non_null(mkdtemp(dir));
	nt_err err = { 0 };
	assert_int_equal(run_study_log(small, dir, 2, 1, NULL, &err), 0);
	static const char *const files[] = {
		"small-steep-low.png", "small-steep-low.svg",
		"small-step-steep-low.png", "small-step-steep-low.svg",
		"small-histories-steep-low.png",
		"small-histories-steep-low.svg" };
	for (size_t i = 0; i < sizeof files / sizeof *files; i++)
		assert_true(exists(dir, files[i]));
	assert_false(exists(dir, "small-gnuplot.log"));
	snprintf(path, sizeof path, "%s/small.md", dir);
	const char *md = slurp(path);
	assert_non_null(strstr(md, "(small-step-steep-low.png)"));
	assert_non_null(strstr(md, "(small-histories-steep-low.svg)"));
	remove_tree(dir);
}

/* gnuplot is handed no file of the study: a gnuplot of this test's own
 * lists the files it was started with (into the log the study keeps
 * when gnuplot fails), and the study's journal, open while the plots are
 * drawn, is not among them. */
static void test_gnuplot_inherits_no_file(void **state)
{
	(void)state;
	char bin[64] = "/tmp/nutate-test-study-XXXXXX";
	char out[64] = "/tmp/nutate-test-study-XXXXXX", path[256];
	assert_non_null(mkdtemp(bin));
	assert_non_null(mkdtemp(out));
	snprintf(path, sizeof path, "%s/gnuplot", bin);
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs("#!/bin/sh\nls -l /proc/self/fd >&2\nexit 1\n", f);
	assert_int_equal(fclose(f), 0);
	assert_int_equal(chmod(path, 0755), 0);
	const char *saved = getenv("PATH"); /* where ls is */
	assert_non_null(saved);
	char *keep = strdup(saved);
	assert_non_null(keep);
	size_t len = strlen(bin) + strlen(keep) + 2;
	char *with = malloc(len);
	assert_non_null(with);
	snprintf(with, len, "%s:%s", bin, keep);
	setenv("PATH", with, 1);
	nt_err err = { 0 };
	run_study_log(small, out, 2, 1, NULL, &err);
	setenv("PATH", keep, 1);
	free(keep), free(with);
	snprintf(path, sizeof path, "%s/small-gnuplot.log", out);
	const char *seen = slurp(path);
	remove_tree(bin);
	remove_tree(out);
	assert_non_null(strstr(seen, "small-gnuplot.log")); /* its stderr */
	if (strstr(seen, "study-runs.journal"))
		fail_msg("gnuplot was started holding the journal: %s", seen);
}

/* Text of a study file reaches the plot script only as gnuplot strings:
 * quotes, backquotes, newlines and backslashes in a title, a case's or a
 * history's label run nothing when gnuplot reads the script. */
static void test_hostile_text(void **state)
{
	(void)state;
	char dir[64] = "/tmp/nutate-test-study-XXXXXX", path[128], gp[256];
	char text[4096], f1[128], f2[128], f3[128];
	assert_non_null(mkdtemp(dir));
	snprintf(f1, sizeof f1, "%s/pwn-backquote", dir);
	snprintf(f2, sizeof f2, "%s/pwn-system", dir);
	snprintf(f3, sizeof f3, "%s/pwn-newline", dir);
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	snprintf(text, sizeof text,
		 "[study]\nname = hostile\n"
		 "title = t`touch %s` ' \" system(\"touch %s\") \\\n"
		 "stop_altitude = 100000 ft\n"
		 "[case.c]\nconfig = %s/configs/thesis/steep-low.ini\n"
		 "label = \"a'\\nsystem('touch %s')\\n\\\\\"\n"
		 "[history.h]\nlabel = \"x\\\"\\nprint `touch %s`\"\n"
		 "set = policy.step=1/8 s\n",
		 f1, f2, root ? root : ".", f3, f1);
	snprintf(path, sizeof path, "%s/hostile-XXXXXX", dir);
	write_study(path, text);
	nt_err err = { 0 };
	int plot = system("command -v gnuplot >/dev/null 2>&1") == 0;
	char log[128];
	snprintf(log, sizeof log, "%s/log", dir);
	int rc = run_study_log(path, dir, 1, plot, log, &err);
	if (rc)
		fail_msg("hostile study: %s %s", err.msg, slurp(log));
	snprintf(gp, sizeof gp, "%s/hostile.gp", dir);
	const char *g = slurp(gp);
	assert_non_null(strstr(g, "title \"\\\"a'\\\\nsystem('touch "));
	assert_null(strstr(g, "`"));
	/* Every line a comment, a command nutate writes, or a plot's
	 * continuation: none starts with a label's text. */
	assert_null(strstr(g, "\nsystem("));
	assert_null(strstr(g, "\nprint"));
	if (plot) {
		char cmd[512];
		/* And gnuplot itself, once more, on the script. */
		snprintf(cmd, sizeof cmd, "cd %s && gnuplot hostile.gp "
			 ">/dev/null 2>&1", dir);
		assert_int_equal(system(cmd), 0);
		assert_true(exists(dir, "hostile-histories-c.svg"));
	}
	assert_int_equal(access(f1, F_OK), -1);
	assert_int_equal(access(f2, F_OK), -1);
	assert_int_equal(access(f3, F_OK), -1);
	remove_tree(dir);
}

int main(void)
{
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	snprintf(small, sizeof small, "%s/tests/study/small.ini",
		 root ? root : ".");
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_histories_leave_nothing),
		cmocka_unit_test(test_csv_rows_and_columns),
		cmocka_unit_test(test_reference_converged),
		cmocka_unit_test(test_markdown),
		cmocka_unit_test(test_same_output_for_any_j),
		cmocka_unit_test(test_bad_study_file),
		cmocka_unit_test(test_check),
		cmocka_unit_test(test_check_here),
		cmocka_unit_test(test_bad_reference),
		cmocka_unit_test(test_reference_that_changes_nothing),
		cmocka_unit_test(test_unconverged_reference_says_what_to_do),
		cmocka_unit_test(test_bad_reference_level),
		cmocka_unit_test(test_include_cycle),
		cmocka_unit_test(test_sections),
		cmocka_unit_test(test_stop),
		cmocka_unit_test(test_unknown_case),
		cmocka_unit_test(test_included_twice),
		cmocka_unit_test(test_journal_not_regular),
		cmocka_unit_test(test_resume),
		cmocka_unit_test(test_plot_data_without_gnuplot),
		cmocka_unit_test(test_plots_with_gnuplot),
		cmocka_unit_test(test_gnuplot_inherits_no_file),
		cmocka_unit_test(test_hostile_text),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
