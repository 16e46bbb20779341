/* test_mc_hostile.c - `nutate mc` and hostile text (docs/reliability.md,
 * "Text in result files" and "Limits"):
 *
 * - a config named with quotes, a backslash, backquotes, $( ) and a
 *   newline: footprint.gp runs no command under gnuplot (when gnuplot is
 *   found: it draws footprint.svg and creates no other file), the
 *   summary's config value is one line, quoted;
 * - --resume refuses, with exit 2 and FILE:LINE, a row of mc.csv it does
 *   not fully understand: inf, nan, a NUL, a column more or less, a
 *   number not in its format, a run repeated or out of range, a bad
 *   message cell; and an mc.csv or mc-provenance.ini that is no regular
 *   file (a FIFO, a directory, /dev/zero), without waiting on it;
 * - the statistics of one impact, and of impacts all at one point, say
 *   they are undefined, never nan;
 * - a campaign in the output directory is kept unless --resume continues
 *   or --force replaces it.
 *
 * argv[1]: the nutate program; $NUTATE_SOURCE_ROOT: the source tree. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <ctype.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include "../remove_tree.h"

static const char *nutate;
static char config[1024], tmp[64] = "/tmp/nutate-mc-hostile-XXXXXX";

/* Run argv in directory dir (NULL: here), stderr into errfile (NULL:
 * /dev/null), stdout into /dev/null; the exit status. */
static int run_in(const char *dir, char *const *argv, const char *errfile)
{
	fflush(NULL);
	pid_t pid = fork();
	if (pid == 0) {
		int fd = open("/dev/null", O_WRONLY);
		int ef = errfile ? open(errfile, O_WRONLY | O_CREAT | O_TRUNC,
					0644)
				 : fd;
		dup2(fd, 1);
		dup2(ef, 2);
		if (dir && chdir(dir))
			_exit(126);
		alarm(60); /* a program that hangs fails instead */
		execvp(argv[0], argv);
		_exit(127);
	}
	int st = 0;
	waitpid(pid, &st, 0);
	return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

static char *slurp(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	char *b = malloc(1 << 20);
	size_t n = fread(b, 1, (1 << 20) - 1, f);
	b[n] = '\0';
	fclose(f);
	if (len)
		*len = n;
	return b;
}

static void spit(const char *path, const char *b, size_t n)
{
	FILE *f = fopen(path, "wb");
	assert_non_null(f);
	assert_int_equal(fwrite(b, 1, n, f), n);
	assert_int_equal(fclose(f), 0);
}

static int exists(const char *path)
{
	struct stat sb;
	return stat(path, &sb) == 0;
}

static int have_gnuplot(void)
{
	char *argv[] = { "gnuplot", "--version", NULL };
	return run_in(NULL, argv, NULL) == 0;
}

static void test_hostile_config_name(void **state)
{
	(void)state;
	char name[1024], out[1024], path[1100];
	/* Every character that could end a gnuplot or an ini string, or
	 * run a command in one. */
	snprintf(name, sizeof name, "%s/q'd\"b\\s`touch pwned`$(touch "
		 "pwned2)\nsystem(\"touch pwned3\")\n.ini", tmp);
	size_t n;
	char *text = slurp(config, &n);
	assert_non_null(text);
	spit(name, text, n);
	free(text);
	snprintf(out, sizeof out, "%s/out", tmp);
	char *argv[] = { (char *)nutate, "mc", name, "-n", "4", "-j", "1",
			 "-o", out, NULL };
	assert_int_equal(run_in(tmp, argv, NULL), 0);
	snprintf(path, sizeof path, "%s/footprint.gp", out);
	char *gp = slurp(path, NULL);
	assert_non_null(gp);
	assert_null(strchr(gp, '`'));
	assert_null(strstr(gp, "\nsystem("));
	free(gp);
	if (have_gnuplot()) {
		/* nutate drew it; and once more by hand. */
		snprintf(path, sizeof path, "%s/footprint.svg", out);
		assert_true(exists(path));
		remove(path);
		char *gnu[] = { "gnuplot", "footprint.gp", NULL };
		assert_int_equal(run_in(out, gnu, NULL), 0);
		assert_true(exists(path));
	} else {
		printf("gnuplot not found: footprint.gp is not run\n");
	}
	static const char *const planted[] = { "pwned", "pwned2", "pwned3" };
	for (int k = 0; k < 3; k++) {
		snprintf(path, sizeof path, "%s/%s", out, planted[k]);
		assert_false(exists(path));
		snprintf(path, sizeof path, "%s/%s", tmp, planted[k]);
		assert_false(exists(path));
	}
	/* The summary: one config line, quoted, read back by inih as the
	 * name (the escapes of nutate_quote_ini). */
	snprintf(path, sizeof path, "%s/mc-summary.ini", out);
	char *sum = slurp(path, NULL);
	assert_non_null(sum);
	char *c = strstr(sum, "\nconfig = \"");
	assert_non_null(c);
	assert_non_null(strstr(c, "q'd\\\"b\\\\s`touch pwned`$(touch "
				  "pwned2)\\nsystem(\\\"touch pwned3\\\")\\n"
				  ".ini\"\nruns = 4\n"));
	assert_null(strstr(sum, "\nsystem("));
	free(sum);
}

/* A 6-run campaign in tmp/r, its mc.csv kept in *csv. */
static char *campaign_csv(size_t *len, char *dir, size_t cap)
{
	snprintf(dir, cap, "%s/r", tmp);
	char *argv[] = { (char *)nutate, "mc", config, "-n", "6", "-j", "1",
			 "-o", dir, "--no-plot", NULL };
	assert_int_equal(run_in(NULL, argv, NULL), 0);
	char path[1100];
	snprintf(path, sizeof path, "%s/mc.csv", dir);
	char *csv = slurp(path, len);
	assert_non_null(csv);
	return csv;
}

/* The start of line `line` (1-based) of text. */
static char *line_at(char *text, int line)
{
	for (int i = 1; i < line; i++)
		text = strchr(text, '\n') + 1;
	return text;
}

typedef struct {
	const char *what;
	int line;	     /* the row changed */
	int cell;	     /* its cell counted from the end (1: message) */
	const char *becomes; /* the new cell; NULL: see below */
} corruption;

static const corruption bad_rows[] = {
	{ "inf", 3, 4, "inf" },
	{ "-inf", 3, 4, "-inf" },
	{ "nan", 3, 3, "nan" },
	{ "1e999", 3, 3, "1e999" },
	{ "a number not in its format", 3, 4, "1.5e2" },
	{ "hexadecimal", 3, 4, "0x10" },
	{ "a blank", 3, 4, " 1.0000" },
	{ "a column more", 3, 1, "x,y" },
	{ "rhs_evaluations not an integer", 3, 2, "12.5" },
	{ "rhs_evaluations empty", 3, 2, "" },
	{ "a stray quote in the message", 3, 1, "a\"b" },
	{ "an unterminated quoted message", 3, 1, "\"ab" },
	{ "a NUL", 3, 4, NULL },
};

static void test_resume_refuses(void **state)
{
	(void)state;
	char dir[1024], path[1100], errf[1100];
	size_t len;
	char *csv = campaign_csv(&len, dir, sizeof dir);
	snprintf(path, sizeof path, "%s/mc.csv", dir);
	snprintf(errf, sizeof errf, "%s/stderr", tmp);
	char *argv[] = { (char *)nutate, "mc", config, "-n", "6", "-j", "1",
			 "-o", dir, "--no-plot", "--resume", NULL };
	/* The file as written resumes. */
	assert_int_equal(run_in(NULL, argv, errf), 0);
	for (size_t k = 0; k < sizeof bad_rows / sizeof *bad_rows; k++) {
		const corruption *c = &bad_rows[k];
		char *b = malloc(len + 64), *row = line_at(csv, c->line);
		char *eol = strchr(row, '\n');
		/* The cell `c->cell` from the end of the row (its message
		 * is empty: no comma in it). */
		char *comma[64];
		int nc = 0;
		for (char *q = row; q < eol; q++)
			if (*q == ',')
				comma[nc++] = q;
		char *start = comma[nc - c->cell] + 1;
		char *end = c->cell == 1 ? eol : comma[nc - c->cell + 1];
		size_t pre = (size_t)(start - csv), n = pre;
		memcpy(b, csv, pre);
		if (c->becomes) {
			memcpy(b + n, c->becomes, strlen(c->becomes));
			n += strlen(c->becomes);
		} else { /* the cell with a NUL in its middle */
			memcpy(b + n, start, 2);
			b[n + 2] = '\0';
			n += 3;
			start += 2;
			memcpy(b + n, start, (size_t)(end - start));
			n += (size_t)(end - start);
		}
		size_t rest = len - (size_t)(end - csv);
		memcpy(b + n, end, rest);
		n += rest;
		spit(path, b, n);
		free(b);
		int rc = run_in(NULL, argv, errf);
		char *msg = slurp(errf, NULL);
		char want[1200];
		snprintf(want, sizeof want, "%s:%d: ", path, c->line);
		if (rc != 2 || !strstr(msg, want))
			print_error("%s: exit %d, %s", c->what, rc, msg);
		assert_int_equal(rc, 2);
		assert_non_null(strstr(msg, want));
		/* what is wrong, and what to do about it */
		if (c->becomes)
			assert_non_null(strstr(msg, "delete the line"));
		free(msg);
	}
	/* A run repeated, and one the campaign does not have. */
	char *b = malloc(2 * len);
	char *r2 = line_at(csv, 3), *r3 = line_at(csv, 4);
	size_t n = (size_t)(r3 - csv);
	memcpy(b, csv, n);
	memcpy(b + n, r2, (size_t)(r3 - r2)); /* run 1 twice */
	memcpy(b + n + (size_t)(r3 - r2), r3, len - n);
	spit(path, b, len + (size_t)(r3 - r2));
	assert_int_equal(run_in(NULL, argv, errf), 2);
	char *msg = slurp(errf, NULL);
	assert_non_null(strstr(msg, "appears twice"));
	free(msg);
	char *fewer[] = { (char *)nutate, "mc", config, "-n", "3", "-j", "1",
			  "-o", dir, "--no-plot", "--resume", NULL };
	spit(path, csv, len);
	assert_int_equal(run_in(NULL, fewer, errf), 2);
	msg = slurp(errf, NULL);
	/* the remedy is the number all the file's rows need: 6, not 4 */
	assert_non_null(strstr(msg, "the campaign has 3 runs (-n): a "
				    "campaign grows, never shrinks; resume it "
				    "with -n 6 or more"));
	free(msg);
	free(b);
	free(csv);
}

/* --resume reads mc.csv and mc-provenance.ini only as regular files: a
 * FIFO in their place is not waited on, a directory or a device (an
 * endless /dev/zero) not read; each is refused, with exit 2, before
 * anything flies. */
static void test_resume_not_regular(void **state)
{
	(void)state;
	char dir[1024], errf[1100], path[1100];
	snprintf(errf, sizeof errf, "%s/stderr", tmp);
	char *argv[] = { (char *)nutate, "mc", config, "-n", "3", "-j", "1",
			 "-o", dir, "--no-plot", "--resume", NULL };
	static const struct {
		const char *file, *kind, *want;
	} odd[] = { { "mc.csv", "fifo", "not a regular file" },
		    { "mc.csv", "dir", "Is a directory" },
		    { "mc.csv", "zero", "not a regular file" },
		    { "mc-provenance.ini", "fifo", "not a regular file" } };
	for (size_t k = 0; k < sizeof odd / sizeof *odd; k++) {
		snprintf(dir, sizeof dir, "%s/odd-%zu", tmp, k);
		assert_int_equal(mkdir(dir, 0777), 0);
		snprintf(path, sizeof path, "%s/%s", dir, odd[k].file);
		if (strcmp(odd[k].kind, "fifo") == 0)
			assert_int_equal(mkfifo(path, 0666), 0);
		else if (strcmp(odd[k].kind, "dir") == 0)
			assert_int_equal(mkdir(path, 0777), 0);
		else
			assert_int_equal(symlink("/dev/zero", path), 0);
		int rc = run_in(NULL, argv, errf);
		char *msg = slurp(errf, NULL);
		char want[1300];
		snprintf(want, sizeof want, "cannot read '%s': %s", path,
			 odd[k].want);
		if (rc != 2 || !strstr(msg, want))
			print_error("%s as a %s: exit %d, %s", odd[k].file,
				    odd[k].kind, rc, msg);
		assert_int_equal(rc, 2);
		assert_non_null(strstr(msg, want));
		free(msg);
		snprintf(path, sizeof path, "%s/mc-summary.ini", dir);
		assert_false(exists(path));
	}
}

/* A campaign in the output directory is never replaced unasked: a second
 * `nutate mc` into it exits 2, names --resume and --force, and leaves
 * mc.csv as it was; --resume continues it, --force replaces it. */
static void test_no_campaign_overwritten(void **state)
{
	(void)state;
	char out[1024], path[1100], errf[1100];
	snprintf(out, sizeof out, "%s/kept", tmp);
	snprintf(path, sizeof path, "%s/mc.csv", out);
	snprintf(errf, sizeof errf, "%s/kept.err", tmp);
	char *first[] = { (char *)nutate, "mc", config, "-n", "4", "-j", "1",
			  "-o", out, "--no-plot", NULL };
	assert_int_equal(run_in(NULL, first, NULL), 0);
	size_t len;
	char *csv = slurp(path, &len);
	char *again[] = { (char *)nutate, "mc", config, "-n", "6", "-j", "1",
			  "-o", out, "--no-plot", NULL };
	assert_int_equal(run_in(NULL, again, errf), 2);
	char *msg = slurp(errf, NULL);
	assert_non_null(strstr(msg, "holds a campaign (mc.csv)"));
	assert_non_null(strstr(msg, "--resume"));
	assert_non_null(strstr(msg, "--force"));
	free(msg);
	size_t len2;
	char *same = slurp(path, &len2);
	assert_true(len2 == len && memcmp(same, csv, len) == 0);
	free(same);
	char *resume[] = { (char *)nutate, "mc", config, "-n", "6", "-j", "1",
			   "-o", out, "--no-plot", "--resume", NULL };
	assert_int_equal(run_in(NULL, resume, NULL), 0);
	char *grown = slurp(path, &len2);
	assert_true(len2 > len && memcmp(grown, csv, len) == 0);
	free(grown);
	char *force[] = { (char *)nutate, "mc", config, "-n", "4", "-j", "1",
			  "-o", out, "--no-plot", "--force", NULL };
	assert_int_equal(run_in(NULL, force, NULL), 0);
	char *again4 = slurp(path, &len2);
	assert_true(len2 == len && memcmp(again4, csv, len) == 0);
	free(again4);
	free(csv);
}

/* Whether text holds "nan" as a word (a number printed as NaN), not
 * inside one ("provenance"). */
static int has_nan(const char *text)
{
	for (const char *p = text; (p = strstr(p, "nan")); p++) {
		int before = p > text && isalpha((unsigned char)p[-1]);
		if (!before && !isalpha((unsigned char)p[3]))
			return 1;
	}
	return 0;
}

static void test_one_impact_undefined(void **state)
{
	(void)state;
	char out[1024], path[1100];
	snprintf(out, sizeof out, "%s/one", tmp);
	char *argv[] = { (char *)nutate, "mc", config, "-n", "1", "-j", "1",
			 "-o", out, "--no-plot", NULL };
	assert_int_equal(run_in(NULL, argv, NULL), 0);
	snprintf(path, sizeof path, "%s/mc-summary.ini", out);
	char *sum = slurp(path, NULL);
	assert_non_null(sum);
	assert_false(has_nan(sum));
	assert_null(strstr(sum, "inf"));
	assert_non_null(strstr(sum, "\nsigma_downrange = ; undefined: fewer "
				    "than 2 ok impacts\n"));
	assert_non_null(strstr(sum, "\ninside = ; undefined: fewer than 2 "
				    "ok impacts\n"));
	assert_non_null(strstr(sum, "\ncep50_mean = 0 "));
	free(sum);
	snprintf(path, sizeof path, "%s/footprint.dat", out);
	char *dat = slurp(path, NULL);
	assert_non_null(dat);
	assert_false(has_nan(dat));
	assert_null(strstr(dat, "inf"));
	free(dat);
}

/* Impacts all at one point (a dispersion of sigma 0): a spread of 0, and
 * what it leaves undefined (the ellipse's orientation, the fits' R^2)
 * written as undefined, never nan. */
static void test_no_spread_undefined(void **state)
{
	(void)state;
	char cfg[1024], out[1024], path[1100];
	size_t n;
	char *text = slurp(config, &n);
	assert_non_null(text);
	char *disp = strstr(text, "\n[dispersion]");
	assert_non_null(disp);
	snprintf(disp, (size_t)(text + (1 << 20) - disp), "\n[dispersion]\n"
		 "seed = 1\ninitial.speed = normal 12000 ft/s 0 ft/s\n");
	snprintf(cfg, sizeof cfg, "%s/no-spread.ini", tmp);
	spit(cfg, text, strlen(text));
	free(text);
	snprintf(out, sizeof out, "%s/no-spread", tmp);
	char *argv[] = { (char *)nutate, "mc", cfg, "-n", "6", "-j", "1",
			 "-o", out, "--no-plot", NULL };
	assert_int_equal(run_in(NULL, argv, NULL), 0);
	static const char *const files[] = { "mc-summary.ini", "footprint.dat",
					     "footprint.gp" };
	for (int k = 0; k < 3; k++) {
		snprintf(path, sizeof path, "%s/%s", out, files[k]);
		char *body = slurp(path, NULL);
		assert_non_null(body);
		assert_false(has_nan(body));
		if (k == 0) {
			assert_non_null(strstr(body, "\nsemi_major = 0 ft\n"));
			assert_non_null(strstr(body, "\norientation = ; "
						     "undefined: the impacts "
						     "have no spread\n"));
			assert_non_null(strstr(body, "\nr2 = - -  ;"));
		}
		free(body);
	}
}

int main(int argc, char **argv)
{
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	if (argc < 2 || !root) {
		fprintf(stderr, "usage: test_mc_hostile NUTATE (with "
			"$NUTATE_SOURCE_ROOT)\n");
		return 2;
	}
	nutate = argv[1];
	snprintf(config, sizeof config, "%s/configs/mc/steep-low.ini", root);
	if (!mkdtemp(tmp))
		return 2;
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_hostile_config_name),
		cmocka_unit_test(test_resume_refuses),
		cmocka_unit_test(test_resume_not_regular),
		cmocka_unit_test(test_no_campaign_overwritten),
		cmocka_unit_test(test_one_impact_undefined),
		cmocka_unit_test(test_no_spread_undefined),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	if (rc == 0 && !getenv("NUTATE_KEEP_TMP"))
		remove_tree(tmp);
	return rc;
}
