/* test_regress.c - `nutate regress` (core/apps/regress/) on
 * tests/regress/small.ini (steep-low; quaternion and angular-momentum at
 * 1/16 s and 1 s, quaternion also at 2 s) against the committed baselines
 * in tests/regress/baselines/small/:
 *
 *  - every combination passes, and the quaternion equations at 1 s and
 *    2 s are `unstable` as their baselines record;
 *  - a small change of a plugin parameter (aero.turbulence_factor 10 ->
 *    10.001, atmosphere.density0 by 4e-7) is `drift`, naming the quantity;
 *  - a removed baseline is `new` and fails the run, never passes;
 *  - --update writes baselines (byte for byte the committed ones) that
 *    then pass, and rewrites only what is not `pass`;
 *  - a count is compared exactly; an unexpected instability, or a
 *    completed run against an unstable baseline, fails;
 *  - tolerances from the manifest, exclusions, globs on the plugin list,
 *    --config (the base config's section order kept), -j independence,
 *    continued lines, and manifest errors with file and line;
 *  - baselines validated by their tables: a negative count, a key given
 *    twice or an unknown section is an error naming the file and line;
 *  - a config that cannot be read is an error row, not a manifest error;
 *  - the stop flag; nt_regress_check(); nt_regress_sections(). */
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nutate/nutate.h"
#include "regress.h"

#define QUAT_FAST "steep-low+quaternion+exponential+thesis-cone+fixed-62.5ms"
#define QUAT_1S "steep-low+quaternion+exponential+thesis-cone+fixed-1s"
#define QUAT_2S "steep-low+quaternion+exponential+thesis-cone+fixed-2s"
#define AM_FAST "steep-low+angular-momentum+exponential+thesis-cone+fixed-62.5ms"
#define AM_1S "steep-low+angular-momentum+exponential+thesis-cone+fixed-1s"
#define AM_2S "steep-low+angular-momentum+exponential+thesis-cone+fixed-2s"

static char root[1024], manifest[1200], committed[1200];
static nutate_context *ctx; /* the plugins of the build tree */

static const char *source_root(void)
{
	const char *r = getenv("NUTATE_SOURCE_ROOT");
	return r ? r : "../..";
}

typedef struct result {
	int rc;
	char *out, *log;
	nt_regress_counts n;
	nt_err err;
} result;

typedef struct args {
	const volatile sig_atomic_t *stop;
	const char *baselines;
	int update, workers, list;
	const char *show;
	const char *only[4];
	const char *sets[4];
} args;

static result run_with(const char *path, args a)
{
	result r = { 0 };
	size_t lo = 0, ll = 0;
	FILE *out = open_memstream(&r.out, &lo);
	FILE *log = open_memstream(&r.log, &ll);
	assert_non_null(out);
	assert_non_null(log);
	nt_regress_options o = { .ctx = ctx,
				 .stop = a.stop,
				 .workers = (unsigned)a.workers,
				 .update = a.update,
				 .baselines = a.baselines,
				 .list = a.list,
				 .show = a.show,
				 .only = a.only,
				 .overrides = a.sets,
				 .out = out,
				 .log = log };
	while (o.n_only < 4 && a.only[o.n_only])
		o.n_only++;
	while (o.n_overrides < 4 && a.sets[o.n_overrides])
		o.n_overrides++;
	r.rc = nt_regress_run(path, &o, &r.n, &r.err);
	fclose(out);
	fclose(log);
	return r;
}

static void result_free(result *r)
{
	free(r->out);
	free(r->log);
}

/* The table row of combination `name`: its status and worst quantity. */
static int row(const char *out, const char *name, char *status,
	       char *worst, char *rest)
{
	size_t n = strlen(name);
	for (const char *p = out; p && *p; p = strchr(p, '\n'), p = p ? p + 1 : p) {
		if (strncmp(p, name, n) != 0 || p[n] != ' ')
			continue;
		char line[1024];
		size_t len = strcspn(p, "\n");
		snprintf(line, sizeof line, "%.*s", (int)len, p);
		char st[32] = "", wq[128] = "";
		int off = 0;
		if (sscanf(line + n, " %31s %127s %n", st, wq, &off) < 2)
			return -1;
		if (status)
			strcpy(status, st);
		if (worst)
			strcpy(worst, wq);
		if (rest)
			snprintf(rest, 512, "%s", line + n + off);
		return 0;
	}
	return -1;
}

static void assert_row(const result *r, const char *name, const char *status)
{
	char st[32];
	if (row(r->out, name, st, NULL, NULL)) {
		print_error("no row for %s in:\n%s\n", name, r->out);
		fail();
	}
	if (strcmp(st, status) != 0) {
		print_error("%s: status %s, expected %s, in:\n%s\n", name, st,
			    status, r->out);
		fail();
	}
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	char *s = malloc((size_t)n + 1);
	assert_non_null(s);
	assert_int_equal(fread(s, 1, (size_t)n, f), (size_t)n);
	s[n] = '\0';
	fclose(f);
	return s;
}

static void spill(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
}

/* A fresh directory; with `from`, a copy of its *.ini files. */
static void temp_dir(char *dir, size_t len, const char *from)
{
	snprintf(dir, len, "/tmp/nutate-regress-XXXXXX");
	assert_non_null(mkdtemp(dir));
	if (!from)
		return;
	DIR *d = opendir(from);
	assert_non_null(d);
	struct dirent *e;
	while ((e = readdir(d))) {
		if (!strstr(e->d_name, ".ini"))
			continue;
		char a[2048], b[2048];
		snprintf(a, sizeof a, "%s/%s", from, e->d_name);
		snprintf(b, sizeof b, "%s/%s", dir, e->d_name);
		char *s = slurp(a);
		assert_non_null(s);
		spill(b, s);
		free(s);
	}
	closedir(d);
}

static void remove_dir(const char *dir)
{
	DIR *d = opendir(dir);
	if (!d)
		return;
	struct dirent *e;
	while ((e = readdir(d))) {
		if (e->d_name[0] == '.')
			continue;
		char p[2048];
		snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
		unlink(p);
	}
	closedir(d);
	rmdir(dir);
}

static char *baseline_path(const char *dir, const char *name)
{
	static char p[2048];
	snprintf(p, sizeof p, "%s/%s.ini", dir, name);
	return p;
}

/* ---- the committed baselines ---- */

static void committed_baselines_pass(void **state)
{
	(void)state;
	result r = run_with(manifest, (args){ 0 });
	if (r.rc)
		print_error("%s%s\n", r.out, r.log);
	assert_int_equal(r.rc, 0);
	assert_int_equal(r.n.combinations, 5);
	assert_int_equal(r.n.excluded, 1);
	assert_int_equal(r.n.pass, 3);
	assert_int_equal(r.n.unstable, 2);
	assert_int_equal(r.n.unstable_expected, 2);
	assert_row(&r, QUAT_FAST, "pass");
	assert_row(&r, AM_FAST, "pass");
	assert_row(&r, AM_1S, "pass");
	assert_null(strstr(r.out, AM_2S)); /* excluded */
	/* Runs are deterministic: the same binary reproduces its baselines
	 * to the last bit. */
	char rest[512];
	assert_int_equal(row(r.out, AM_FAST, NULL, NULL, rest), 0);
	assert_non_null(strstr(rest, "identical"));
	result_free(&r);
}

static void unstable_is_reported(void **state)
{
	(void)state;
	result r = run_with(manifest, (args){ .only = { "*fixed-[12]s" } });
	assert_int_equal(r.rc, 0);
	assert_row(&r, QUAT_1S, "unstable");
	assert_row(&r, QUAT_2S, "unstable");
	char rest[512];
	assert_int_equal(row(r.out, QUAT_1S, NULL, NULL, rest), 0);
	assert_non_null(strstr(rest, "as the baseline"));
	assert_row(&r, AM_1S, "pass");
	assert_int_equal(r.n.combinations, 3);
	result_free(&r);
	/* The baseline file says so, in words. */
	char *b = slurp(baseline_path(committed, QUAT_1S));
	assert_non_null(b);
	assert_non_null(strstr(b, "status = unstable"));
	assert_non_null(strstr(b, "quaternion norm"));
	free(b);
}

/* ---- drift ---- */

static void parameter_change_drifts(void **state)
{
	(void)state;
	result r = run_with(manifest,
			    (args){ .sets = { "aero.turbulence_factor=10.001" } });
	assert_int_equal(r.rc, 1);
	assert_int_equal(r.n.drift, 3);
	assert_int_equal(r.n.unstable_expected, 2);
	const char *names[] = { QUAT_FAST, AM_FAST, AM_1S };
	for (int i = 0; i < 3; i++) {
		char st[32], worst[128];
		assert_int_equal(row(r.out, names[i], st, worst, NULL), 0);
		assert_string_equal(st, "drift");
		/* The quantity is named: one of the impact state's. */
		assert_true(strncmp(worst, "impact.", 7) == 0);
	}
	/* The details list every quantity beyond its tolerance. */
	const char *d = strstr(r.out, "drift " QUAT_FAST ":");
	assert_non_null(d);
	const char *pos = strstr(d, "impact.position");
	assert_non_null(pos);
	char line[300];
	snprintf(line, sizeof line, "%.*s", (int)strcspn(pos, "\n"), pos);
	assert_non_null(strstr(line, "BEYOND"));
	result_free(&r);
}

static void density_change_drifts(void **state)
{
	(void)state;
	result r = run_with(manifest, (args){
		.only = { QUAT_FAST },
		.sets = { "atmosphere.density0=2.5033173e-6 slug/ft^3" } });
	assert_int_equal(r.rc, 1);
	assert_int_equal(r.n.combinations, 1);
	char st[32], worst[128];
	assert_int_equal(row(r.out, QUAT_FAST, st, worst, NULL), 0);
	assert_string_equal(st, "drift");
	assert_string_equal(worst, "impact.velocity");
	result_free(&r);
}

static void counts_are_exact(void **state)
{
	(void)state;
	char dir[64];
	temp_dir(dir, sizeof dir, committed);
	char *p = baseline_path(dir, AM_FAST);
	char *b = slurp(p);
	assert_non_null(b);
	char *k = strstr(b, "rhs_evaluations = ");
	assert_non_null(k);
	unsigned long n = strtoul(k + 18, NULL, 10);
	char *tail = strchr(k, '\n');
	char *edited = NULL;
	assert_true(asprintf(&edited, "%.*srhs_evaluations = %lu%s",
			     (int)(k - b), b, n + 1, tail) > 0);
	spill(p, edited);
	result r = run_with(manifest, (args){ .baselines = dir });
	assert_int_equal(r.rc, 1);
	char st[32], worst[128], rest[512];
	assert_int_equal(row(r.out, AM_FAST, st, worst, rest), 0);
	assert_string_equal(st, "drift");
	assert_string_equal(worst, "cost.rhs_evaluations");
	assert_non_null(strstr(rest, "-1"));
	assert_non_null(strstr(rest, "exact"));
	assert_int_equal(r.n.drift, 1);
	result_free(&r);
	/* --update rewrites that one only, and then it passes. */
	r = run_with(manifest, (args){ .baselines = dir, .update = 1 });
	assert_int_equal(r.rc, 0);
	assert_int_equal(r.n.written, 1);
	result_free(&r);
	char *now = slurp(p);
	assert_string_equal(now, b);
	r = run_with(manifest, (args){ .baselines = dir });
	assert_int_equal(r.rc, 0);
	result_free(&r);
	free(now), free(edited), free(b);
	remove_dir(dir);
}

/* ---- new ---- */

static void missing_baseline_is_new(void **state)
{
	(void)state;
	char dir[64];
	temp_dir(dir, sizeof dir, committed);
	assert_int_equal(unlink(baseline_path(dir, AM_1S)), 0);
	result r = run_with(manifest, (args){ .baselines = dir });
	assert_int_equal(r.rc, 1); /* never silently passed */
	assert_row(&r, AM_1S, "new");
	assert_row(&r, AM_FAST, "pass");
	assert_int_equal(r.n.fresh, 1);
	assert_non_null(strstr(r.out, "--update"));
	result_free(&r);
	/* An unstable run without a baseline is new too. */
	assert_int_equal(unlink(baseline_path(dir, QUAT_1S)), 0);
	r = run_with(manifest, (args){ .baselines = dir });
	assert_int_equal(r.rc, 1);
	char rest[512];
	assert_row(&r, QUAT_1S, "new");
	assert_int_equal(row(r.out, QUAT_1S, NULL, NULL, rest), 0);
	assert_non_null(strstr(rest, "unstable"));
	result_free(&r);
	remove_dir(dir);
	/* A baseline directory that is a file holds no baseline it could
	 * read: refused before anything flies, not combinations to
	 * --update, nor an error row for each. */
	char file[96];
	temp_dir(dir, sizeof dir, NULL);
	snprintf(file, sizeof file, "%s/plain", dir);
	FILE *f = fopen(file, "w");
	assert_non_null(f);
	fclose(f);
	r = run_with(manifest, (args){ .baselines = file });
	assert_int_equal(r.rc, NT_APP_REFUSED);
	assert_int_equal(r.n.fresh + r.n.error, 0);
	assert_non_null(strstr(r.err.msg, "is not a directory"));
	assert_non_null(strstr(r.err.msg, file));
	result_free(&r);
	unlink(file);
	rmdir(dir);
}

/* ---- --update ---- */

/* Baselines that cannot be written after the combinations flew: the
 * status of a flight that failed (the program's exit 1), not of input
 * refused before anything flew (2, which it was), with the reason. */
static void update_unwritable_baselines(void **state)
{
	(void)state;
	char dir[64], link[128];
	temp_dir(dir, sizeof dir, NULL);
	snprintf(link, sizeof link, "%s/link", dir); /* a link to nowhere */
	assert_int_equal(symlink("/nonexistent/nutate-baselines", link), 0);
	result r = run_with(manifest, (args){ .baselines = link, .update = 1 });
	assert_int_equal(r.rc, NT_APP_UNWRITTEN);
	assert_int_equal(r.n.fresh, 5);
	assert_int_equal(r.n.written, 0);
	assert_non_null(strstr(r.err.msg, "cannot write the baselines"));
	assert_non_null(strstr(r.log, "cannot write"));
	result_free(&r);
	unlink(link);
	rmdir(dir);
}

static void update_writes_baselines_that_pass(void **state)
{
	(void)state;
	char dir[64], sub[128];
	temp_dir(dir, sizeof dir, NULL);
	snprintf(sub, sizeof sub, "%s/new/dir", dir); /* created */
	result r = run_with(manifest, (args){ .baselines = sub, .update = 1,
					      .workers = 2 });
	assert_int_equal(r.rc, 0);
	assert_int_equal(r.n.fresh, 5);
	assert_int_equal(r.n.written, 5);
	result_free(&r);
	r = run_with(manifest, (args){ .baselines = sub });
	assert_int_equal(r.rc, 0);
	assert_int_equal(r.n.pass, 3);
	assert_int_equal(r.n.unstable_expected, 2);
	result_free(&r);
	/* Byte for byte the committed baselines: the files are stable. */
	const char *names[] = { QUAT_FAST, QUAT_1S, QUAT_2S, AM_FAST, AM_1S };
	for (int i = 0; i < 5; i++) {
		char *a = slurp(baseline_path(sub, names[i]));
		char *b = slurp(baseline_path(committed, names[i]));
		assert_non_null(a);
		assert_non_null(b);
		assert_string_equal(a, b);
		free(a), free(b);
	}
	/* A baseline is small, readable INI: quantity = value unit. */
	nutate_doc *doc;
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_read(&doc, baseline_path(sub, AM_FAST),
					 &err), 0);
	assert_string_equal(nutate_doc_get(doc, "run", "status", 0),
			    "completed");
	assert_non_null(strstr(nutate_doc_get(doc, "impact", "position", 0),
			       " ft"));
	assert_string_equal(nutate_doc_get(doc, "event.1", "name", 0),
			    "turbulence");
	assert_non_null(nutate_doc_get(doc, "cost", "rhs_evaluations", 0));
	nutate_doc_free(doc);
	/* --update-all rewrites every one that flew. */
	r = run_with(manifest, (args){ .baselines = sub, .update = 2 });
	assert_int_equal(r.rc, 0);
	assert_int_equal(r.n.written, 5);
	result_free(&r);
	remove_dir(sub);
	snprintf(sub, sizeof sub, "%s/new", dir);
	rmdir(sub);
	rmdir(dir);
}

static void status_changes_fail(void **state)
{
	(void)state;
	char dir[64];
	temp_dir(dir, sizeof dir, committed);
	/* Swap: a completed baseline for an unstable run, and the reverse. */
	char *completed = slurp(baseline_path(committed, QUAT_FAST));
	char *unstable = slurp(baseline_path(committed, QUAT_1S));
	spill(baseline_path(dir, QUAT_1S), completed);
	spill(baseline_path(dir, AM_1S), unstable);
	result r = run_with(manifest, (args){ .baselines = dir });
	assert_int_equal(r.rc, 1);
	char st[32], worst[128], rest[512];
	assert_int_equal(row(r.out, QUAT_1S, st, worst, rest), 0);
	assert_string_equal(st, "unstable");
	assert_non_null(strstr(rest, "the baseline completed"));
	assert_int_equal(row(r.out, AM_1S, st, worst, NULL), 0);
	assert_string_equal(st, "drift");
	assert_string_equal(worst, "run.status");
	assert_int_equal(r.n.unstable, 2);
	assert_int_equal(r.n.unstable_expected, 1);
	result_free(&r);
	free(completed), free(unstable);
	remove_dir(dir);
}

/* ---- the manifest ---- */

/* A manifest in a temporary directory; the case is configs/thesis. */
static void write_manifest(const char *path, const char *body)
{
	char *text = NULL;
	assert_true(asprintf(&text,
			     "[regress]\naxes = case formulation policy\n%s"
			     "\n[case.steep-low]\nconfig = %s/configs/thesis/"
			     "steep-low.ini\n",
			     body, root) > 0);
	spill(path, text);
	free(text);
}

/* A manifest of body (see write_manifest) as m.ini in a new temporary
 * dir (64 bytes), its path in path (128 bytes). */
static void temp_manifest(char *dir, char *path, const char *body)
{
	temp_dir(dir, 64, NULL);
	snprintf(path, 128, "%s/m.ini", dir);
	write_manifest(path, body);
}

static void tolerances_come_from_the_manifest(void **state)
{
	(void)state;
	char dir[64], path[128];
	temp_manifest(dir, path,
		       "baselines = b\n"
		       "[axis.formulation]\nsection = formulation.main\n"
		       "replaces = formulation.*\nvalues = quaternion\n"
		       "[policy.fast]\nplugin = fixed\nformulation = main\n"
		       "step = 1/16 s\n"
		       "[tolerance]\nposition = 1 ft\nvelocity = 0 ft/s rel 1e-5\n"
		       "time = 1e-5 s\nattitude = 0.01 deg\nbody_rates = 1e-6 rad/s\n"
		       "[tolerance.loose-counts]\nmatch = policy=fast\n"
		       "rhs_evaluations = 8\nsteps = 2\n");
	result r = run_with(path, (args){ .update = 1 });
	assert_int_equal(r.rc, 0);
	result_free(&r);
	r = run_with(path, (args){ .sets = { "aero.turbulence_factor=10.001" } });
	if (r.rc)
		print_error("%s%s\n", r.out, r.log);
	assert_int_equal(r.rc, 0); /* within the loosened tolerances */
	assert_row(&r, "steep-low+quaternion+fast", "pass");
	result_free(&r);
	r = run_with(path, (args){ .sets = { "aero.turbulence_factor=11" } });
	assert_int_equal(r.rc, 1); /* beyond them */
	assert_row(&r, "steep-low+quaternion+fast", "drift");
	result_free(&r);
	char b[160];
	snprintf(b, sizeof b, "%s/b", dir);
	remove_dir(b);
	unlink(path);
	rmdir(dir);
}

static void globs_and_exclusions(void **state)
{
	(void)state;
	char dir[64], path[128];
	temp_dir(dir, sizeof dir, NULL);
	snprintf(path, sizeof path, "%s/m.ini", dir);
	write_manifest(path,
		       "exclude = formulation=quaternion-* policy=slow\n"
		       "exclude = *+angular-momentum+slow\n"
		       "exclude = steep-high+*\n"
		       "[axis.formulation]\nsection = formulation.main\n"
		       "replaces = formulation.*\nvalues = *\n"
		       "[policy.fast]\nplugin = fixed\nformulation = main\n"
		       "step = 1/16 s\n"
		       "[policy.slow]\nplugin = fixed\nformulation = main\n"
		       "step = 1 s\n"
		       "[tolerance.typo]\nmatch = policy=fats\nsteps = 1\n");
	result r = run_with(path, (args){ .list = 1 });
	assert_int_equal(r.rc, 0);
	/* the exclusion that matches nothing: a note on the log, after
	 * "nutate: " as every line nutate writes there */
	if (!strstr(r.log, "nutate: note: ") ||
	    !strstr(r.log, ":5: exclude = steep-high+* matches no "
			   "combination"))
		fail_msg("no note of the unmatched exclusion in: %s", r.log);
	/* and so is a tolerance whose match is a typo: it applies to none */
	if (!strstr(r.log, ":19: [tolerance.typo] match = policy=fats matches "
			   "no combination"))
		fail_msg("no note of the unmatched tolerance in: %s", r.log);
	/* Every formulation plugin found, in name order, each with both
	 * policies, less the exclusions. */
	assert_non_null(strstr(r.out, "steep-low+angular-momentum+fast\n"));
	assert_non_null(strstr(r.out, "steep-low+quaternion+fast\n"));
	assert_non_null(strstr(r.out, "steep-low+quaternion+slow\n"));
	assert_non_null(strstr(r.out, "steep-low+quaternion-rate+fast\n"));
	assert_null(strstr(r.out, "steep-low+quaternion-rate+slow"));
	assert_null(strstr(r.out, "steep-low+angular-momentum+slow"));
	assert_true(strstr(r.out, "angular-momentum+fast") <
		    strstr(r.out, "quaternion+fast"));
	assert_int_equal(r.n.excluded, 2);
	result_free(&r);
	/* a -c glob that matches nothing (a typo) is noted too, beside one
	 * that does; one that matches an excluded combination is not */
	r = run_with(path, (args){ .list = 1,
				   .only = { "*+fast", "step-low+*",
					     "*+angular-momentum+slow" } });
	assert_int_equal(r.rc, 0);
	if (!strstr(r.log, "nutate: note: -c step-low+* matches no "
			   "combination\n") ||
	    strstr(r.log, "-c *+fast") ||
	    strstr(r.log, "-c *+angular-momentum+slow"))
		fail_msg("the notes of -c are not those expected: %s", r.log);
	assert_non_null(strstr(r.out, "steep-low+quaternion+fast\n"));
	result_free(&r);
	/* --config: the assembled config, which `nutate run` can fly. */
	r = run_with(path, (args){ .show = "steep-low+quaternion-rate+fast" });
	assert_int_equal(r.rc, 0);
	nutate_doc *doc;
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_parse(&doc, "shown", r.out, &err), 0);
	assert_string_equal(nutate_doc_get(doc, "formulation.main", "plugin",
					   0), "quaternion-rate");
	assert_false(nutate_doc_has_section(doc, "formulation.unmodified"));
	assert_string_equal(nutate_doc_get(doc, "policy", "step", 0), "1/16 s");
	assert_string_equal(nutate_doc_get(doc, "aero", "plugin", 0),
			    "thesis-cone");
	nutate_doc_free(doc);
	result_free(&r);
	r = run_with(path, (args){ .show = "steep-low+angular-momentum+slow" });
	assert_int_equal(r.rc, 2);
	assert_non_null(strstr(r.err.msg, "excluded"));
	result_free(&r);
	unlink(path);
	rmdir(dir);
}

/* nutate check of a manifest notes what a run would: an exclusion and a
 * tolerance's match that match nothing (typos that a "valid" would
 * hide), a value section never flown. */
static void check_notes_what_a_run_notes(void **state)
{
	(void)state;
	char dir[64], path[128];
	temp_manifest(dir, path,
		       "exclude = policy=slwo\n"
		       "[axis.formulation]\nsection = formulation.main\n"
		       "replaces = formulation.*\nvalues = quaternion\n"
		       "[axis.policy]\nvalues = fast\n"
		       "[policy.fast]\nplugin = fixed\nformulation = main\n"
		       "step = 1/16 s\n"
		       "[policy.slow]\nplugin = fixed\nformulation = main\n"
		       "step = 1 s\n"
		       "[tolerance.typo]\nmatch = policy=fats\nsteps = 1\n"
		       "[tolerance.fine]\nmatch = policy=fast\nsteps = 0\n");
	char *log = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&log, &len);
	assert_non_null(f);
	nutate_error err = { 0 };
	int rc = nt_regress_check(ctx, path, f, &err);
	fclose(f);
	if (rc)
		fail_msg("check: %s", err.msg);
	if (!strstr(log, "m.ini:3: exclude = policy=slwo matches no "
			 "combination\n") ||
	    !strstr(log, "m.ini:19: [tolerance.typo] match = policy=fats "
			 "matches no combination") ||
	    !strstr(log, "[policy.slow] is not in [axis.policy] values"))
		fail_msg("the check does not note them: %s", log);
	if (strstr(log, "[tolerance.fine]")) /* it matches: no note */
		fail_msg("a tolerance that matches is noted: %s", log);
	free(log);
	unlink(path);
	rmdir(dir);
}

static void jobs_do_not_change_the_table(void **state)
{
	(void)state;
	result a = run_with(manifest, (args){ .workers = 1 });
	result b = run_with(manifest, (args){ .workers = 3 });
	assert_int_equal(a.rc, 0);
	assert_int_equal(b.rc, 0);
	/* Equal up to the last line's wall time. */
	char *la = strrchr(a.out, ';'), *lb = strrchr(b.out, ';');
	assert_non_null(la);
	assert_non_null(lb);
	assert_int_equal(la - a.out, lb - b.out);
	assert_memory_equal(a.out, b.out, (size_t)(la - a.out));
	result_free(&a);
	result_free(&b);
}

static void expect_manifest_error(const char *body, const char *words)
{
	char dir[64], path[128];
	temp_dir(dir, sizeof dir, NULL);
	snprintf(path, sizeof path, "%s/m.ini", dir);
	write_manifest(path, body);
	result r = run_with(path, (args){ .list = 1 });
	if (r.rc != 2 || !strstr(r.err.msg, words) ||
	    !strstr(r.err.msg, path))
		print_error("expected '%s' in: %s\n", words, r.err.msg);
	assert_int_equal(r.rc, 2);
	assert_non_null(strstr(r.err.msg, words));
	assert_non_null(strstr(r.err.msg, path));
	result_free(&r);
	/* nutate check finds it too. */
	nutate_error err = { 0 };
	assert_int_equal(nt_regress_check(ctx, path, NULL, &err), NT_EINVAL);
	assert_non_null(strstr(err.msg, words));
	unlink(path);
	rmdir(dir);
}

#define POLICY "[policy.fast]\nplugin = fixed\nformulation = main\nstep = 1/16 s\n"
#define FORMS "[axis.formulation]\nsection = formulation.main\nvalues = quaternion\n"

static void manifest_errors_name_file_and_line(void **state)
{
	(void)state;
	expect_manifest_error(FORMS POLICY "[polcy.x]\nplugin = fixed\n",
			      ":10: unknown section [polcy.x]");
	/* a misspelt value, or axis, gets the nearest name: the value
	 * sections and plugins of its axis, the axes of [regress] axes */
	expect_manifest_error(FORMS POLICY "[axis.policy]\nvalues = fats\n",
			      ":11: axis 'policy': no section [policy.fats] "
			      "and no policy plugin 'fats'; did you mean "
			      "'fast'?");
	expect_manifest_error(FORMS POLICY "[axis.polcy]\nvalues = fast\n",
			      ":10: [axis.polcy]: 'polcy' is not an axis (see "
			      "[regress] axes, which has 'policy')");
	expect_manifest_error("exclude = speed=fast\n" FORMS POLICY,
			      ":3: [regress] exclude 'speed=fast': no such axis");
	expect_manifest_error(FORMS POLICY "[tolerance]\nposition = 1 s\n",
			      "[tolerance] position = '1 s'");
	expect_manifest_error(FORMS POLICY "[tolerance]\nheight = 1 ft\n",
			      "unknown key 'height'");
	/* a bare number is refused (but 0), as in a config */
	expect_manifest_error(FORMS POLICY "[tolerance]\nposition = 1e-4\n",
			      "[tolerance] position = '1e-4': '1e-4' has no "
			      "unit, but the value is a length");
	/* a count is compared in whole numbers; the example has no blank
	 * where a count has no unit */
	expect_manifest_error(FORMS POLICY "[tolerance]\nrhs_evaluations = "
			      "1.5\n", "rhs_evaluations = '1.5': a count's "
			      "tolerance is a whole number (expected ABSOLUTE "
			      "[UNIT] [rel RELATIVE], e.g. '2 rel 1e-12')");
	expect_manifest_error("[axis.formulation]\nsection = formulation.main\n"
			      "values = quaternion no-such-plugin\n" POLICY,
			      "no section [formulation.no-such-plugin] and no "
			      "formulation plugin 'no-such-plugin'");
	expect_manifest_error("[axis.formulation]\nsection = formulation.main\n"
			      "values = zz*\n" POLICY,
			      "'zz*' matches no [formulation.NAME] section");
	expect_manifest_error(FORMS "[policy.a+b]\nplugin = fixed\n",
			      "value name 'a+b'");
	/* The keys of the manifest's sections are checked by their tables
	 * (sections.c), as a config's are. */
	expect_manifest_error("title = a\ndoc = d\ntitle = b\n" FORMS POLICY,
			      ":5: [regress] key 'title' given twice");
	expect_manifest_error("[axis.formulation]\nsection = formulation.main"
			      "\nvalus = quaternion\n" POLICY,
			      ":5: [axis.formulation] unknown key 'valus' for "
			      "the regress manifest; did you mean 'values'?");
	expect_manifest_error(FORMS POLICY "overlay = a.ini\noverlay = b.ini\n",
			      ":11: [policy.fast] key 'overlay' given twice");
	expect_manifest_error(FORMS POLICY "[tolerance.x]\ntime = 1 s\n",
			      "[tolerance.x] missing required key 'match'");
	/* An empty section is named by its header's line. */
	expect_manifest_error(FORMS POLICY "[polcy.y]\n",
			      ":10: unknown section [polcy.y]");
	/* A value section whose overlay is misspelt holds keys but no
	 * plugin: refused at its line, the misspelling named (it ended as
	 * the base config's "[policy] missing required key 'plugin'",
	 * without a line of the manifest). */
	expect_manifest_error(FORMS "[policy.fast]\noverla = a.ini\n",
			      ":6: [policy.fast] gives keys of [policy] but "
			      "no plugin = NAME, nor an overlay or config that "
			      "could: it replaces the base config's [policy] "
			      "whole; line 7: 'overla', did you mean "
			      "'overlay'?");
	/* ... which a set = policy.plugin=NAME gives */
	char dir[64], path[128];
	temp_dir(dir, sizeof dir, NULL);
	snprintf(path, sizeof path, "%s/m.ini", dir);
	write_manifest(path, FORMS "[policy.fast]\nformulation = main\n"
			     "step = 1/16 s\nset = policy.plugin=fixed\n");
	result r = run_with(path, (args){ .list = 1 });
	if (r.rc != 0)
		print_error("refused: %s\n", r.err.msg);
	assert_int_equal(r.rc, 0);
	result_free(&r);
	unlink(path);
	rmdir(dir);
}

static void continued_lines(void **state)
{
	(void)state;
	char dir[64], path[128];
	temp_dir(dir, sizeof dir, NULL);
	snprintf(path, sizeof path, "%s/m.ini", dir);
	/* values continues on an indented line; band is repeated in a value
	 * section, where every line is its own key. */
	write_manifest(path,
		       "[axis.formulation]\nsection = formulation.main\n"
		       "replaces = formulation.*\nvalues = quaternion\n"
		       "    angular-momentum\n"
		       "[policy.bands]\nplugin = altitude-bands\n"
		       "band = 100000 ft main 1/8 s\n"
		       "band = below main 1/16 s\n");
	result r = run_with(path, (args){ .list = 1 });
	assert_int_equal(r.rc, 0);
	assert_string_equal(r.out, "steep-low+quaternion+bands\n"
				   "steep-low+angular-momentum+bands\n");
	result_free(&r);
	r = run_with(path, (args){ .show = "steep-low+quaternion+bands" });
	assert_int_equal(r.rc, 0);
	nutate_doc *doc;
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_parse(&doc, "shown", r.out, &err), 0);
	assert_int_equal(nutate_doc_count(doc, "policy", "band"), 2);
	assert_string_equal(nutate_doc_get(doc, "policy", "band", 1),
			    "below main 1/16 s");
	nutate_doc_free(doc);
	result_free(&r);
	assert_int_equal(nt_regress_check(ctx, path, NULL, &err), 0);
	unlink(path);
	rmdir(dir);
}

/* ---- --config ---- */

/* A manifest of quaternion and one policy value [policy.NAME] that is
 * an overlay alone, NAME.ini holding text (its path in over, 160
 * bytes); the manifest's line 8 is the overlay = line. */
static void overlay_manifest(char *dir, char *path, char *over,
			     const char *name, const char *text)
{
	char *body = NULL;
	assert_true(asprintf(&body, "[axis.formulation]\nsection = "
			     "formulation.main\nreplaces = formulation.*\n"
			     "values = quaternion\n[policy.%s]\noverlay = "
			     "%s.ini\n", name, name) > 0);
	temp_manifest(dir, path, body);
	free(body);
	snprintf(over, 160, "%s/%s.ini", dir, name);
	spill(over, text);
}

/* The header of --config names the overlay a value's sections came
 * from; it said only "with those of the values". */
static void config_names_the_overlay(void **state)
{
	(void)state;
	char dir[64], path[128], over[160];
	overlay_manifest(dir, path, over, "bands",
			 "[policy]\nplugin = altitude-bands\n"
			 "band = below main 1/16 s\n");
	result r = run_with(path, (args){ .show = "steep-low+quaternion+bands" });
	assert_int_equal(r.rc, 0);
	char *want = NULL;
	assert_true(asprintf(&want, "policy=bands (overlay %s)", over) > 0);
	char *flat = strdup(r.out); /* the header is wrapped at a blank, */
	char *w = flat;             /* which became "\n;  ": unwrap it */
	for (const char *p = flat; *p; p++)
		if (strncmp(p, "\n;  ", 4) == 0)
			p += 3, *w++ = ' ';
		else
			*w++ = *p;
	*w = '\0';
	if (!strstr(flat, want))
		fail_msg("no '%s' in: %s", want, r.out);
	free(want), free(flat);
	result_free(&r);
	unlink(over);
	unlink(path);
	rmdir(dir);
}

/* A policy value that is an overlay alone, whose overlay has no
 * [policy]: named by the value's overlay line.  The config's [policy]
 * had gone, and the message blamed the case config's [policy] for
 * having no plugin. */
static void overlay_without_the_axis_section(void **state)
{
	(void)state;
	char dir[64], path[128], over[160];
	overlay_manifest(dir, path, over, "quat",
			 "[formulation.quat]\nplugin = quaternion\n");
	nutate_error err = { 0 };
	assert_int_equal(nt_regress_check(ctx, path, NULL, &err), NT_EINVAL);
	char *want = NULL;
	assert_true(asprintf(&want, "m.ini:8: [policy.quat] overlay: %s has no "
			     "[policy] section", over) > 0);
	if (!strstr(err.msg, want))
		fail_msg("no '%s' in: %s", want, err.msg);
	free(want);
	unlink(over);
	unlink(path);
	rmdir(dir);
}

static void config_keeps_the_section_order(void **state)
{
	(void)state;
	result r = run_with(manifest, (args){ .show = QUAT_FAST });
	assert_int_equal(r.rc, 0);
	assert_true(strncmp(r.out, "; Test: two formulations at two steps, "
			    "steep-low: combination " QUAT_FAST " of ", 80) == 0);
	/* The values take the places of the sections they replace:
	 * [formulation.main] stands where [formulation.unmodified] stood. */
	static const char *const order[] = { "simulation", "planet", "vehicle",
		"initial", "atmosphere", "aero", "formulation.main", "policy",
		"output" };
	nutate_doc *doc;
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_parse(&doc, "shown", r.out, &err), 0);
	assert_int_equal(nutate_doc_section_count(doc), 9);
	for (size_t i = 0; i < 9; i++)
		assert_string_equal(nutate_doc_section_name(doc, i), order[i]);
	assert_string_equal(nutate_doc_get(doc, "atmosphere", "plugin", 0),
			    "exponential");
	/* And it is the config that flies: it builds a model. */
	nutate_model *m;
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), 0);
	nutate_model_free(m);
	nutate_doc_free(doc);
	result_free(&r);
}

/* ---- files that cannot be read, and the stop flag ---- */

static void unreadable_config_is_an_error_row(void **state)
{
	(void)state;
	char dir[64], path[128];
	temp_dir(dir, sizeof dir, NULL);
	snprintf(path, sizeof path, "%s/m.ini", dir);
	write_manifest(path, "baselines = b\n" FORMS POLICY
		       "[case.gone]\nconfig = no-such-file.ini\n");
	/* As when a run's config cannot be read: the combinations that
	 * need it fail, the others fly, and the manifest is not at fault. */
	result r = run_with(path, (args){ 0 });
	assert_int_equal(r.rc, 1);
	assert_row(&r, "gone+quaternion+fast", "error");
	assert_row(&r, "steep-low+quaternion+fast", "new");
	assert_non_null(strstr(r.out, "cannot read file"));
	result_free(&r);
	r = run_with(path, (args){ .show = "gone+quaternion+fast" });
	assert_int_equal(r.rc, 2);
	assert_non_null(strstr(r.err.msg, "no-such-file.ini: cannot read"));
	/* named by the manifest's line that names the file, its section
	 * and key, as a study names it */
	char want[256];
	snprintf(want, sizeof want, "m.ini:12: [case.gone] config: "
		 "%s/no-such-file.ini: cannot read file: No such", dir);
	assert_non_null(strstr(r.err.msg, want));
	result_free(&r);
	nutate_error err = { 0 };
	assert_int_equal(nt_regress_check(ctx, path, NULL, &err), NT_EINVAL);
	assert_non_null(strstr(err.msg, "combination gone+quaternion+fast"));
	assert_non_null(strstr(err.msg, "m.ini:12: [case.gone] config: "));
	unlink(path);
	rmdir(dir);
}

static void stop_flag_interrupts(void **state)
{
	(void)state;
	static volatile sig_atomic_t stop = 1;
	result r = run_with(manifest, (args){ .stop = &stop });
	assert_int_equal(r.rc, 1);
	assert_int_equal(r.n.error, 5);
	assert_non_null(strstr(r.log, "interrupted"));
	result_free(&r);
}

/* ---- baselines are validated ---- */

/* small.ini in dir, with its baselines in dir/b (copies of the
 * committed ones). */
static void manifest_copy(const char *dir, char *path, size_t len,
			  char *bdir, size_t blen)
{
	char *text = slurp(manifest), *edited = NULL;
	assert_non_null(text);
	char *c = strstr(text, "config = ../../configs/");
	char *b = strstr(text, "baselines = baselines/small");
	assert_non_null(c);
	assert_non_null(b);
	assert_true(b < c);
	assert_true(asprintf(&edited, "%.*sbaselines = b%.*sconfig = %s/%s",
			     (int)(b - text), text,
			     (int)(c - b - strlen("baselines = baselines/small")),
			     b + strlen("baselines = baselines/small"), root,
			     c + strlen("config = ../../")) > 0);
	snprintf(path, len, "%s/m.ini", dir);
	spill(path, edited);
	free(text), free(edited);
	snprintf(bdir, blen, "%s/b", dir);
	assert_int_equal(mkdir(bdir, 0777), 0);
	char tmp[64];
	temp_dir(tmp, sizeof tmp, committed);
	DIR *d = opendir(tmp);
	struct dirent *e;
	while ((e = readdir(d))) {
		char from[2048], to[2048];
		snprintf(from, sizeof from, "%s/%s", tmp, e->d_name);
		snprintf(to, sizeof to, "%s/%s", bdir, e->d_name);
		if (e->d_name[0] != '.')
			assert_int_equal(rename(from, to), 0);
	}
	closedir(d);
	rmdir(tmp);
}

/* Replace the line of baseline `name` in bdir that begins with `from`. */
static void edit_baseline(const char *bdir, const char *name,
			  const char *from, const char *to)
{
	char *p = baseline_path(bdir, name), *b = slurp(p), *edited = NULL;
	assert_non_null(b);
	char *k = strstr(b, from);
	assert_non_null(k);
	assert_true(asprintf(&edited, "%.*s%s%s", (int)(k - b), b, to,
			     strchr(k, '\n')) > 0);
	spill(p, edited);
	free(b), free(edited);
}

static void expect_baseline_error(const char *from, const char *to,
				  const char *words)
{
	char dir[64], path[128], bdir[160];
	temp_dir(dir, sizeof dir, NULL);
	manifest_copy(dir, path, sizeof path, bdir, sizeof bdir);
	nutate_error err = { 0 };
	assert_int_equal(nt_regress_check(ctx, path, NULL, &err), 0);
	edit_baseline(bdir, AM_FAST, from, to);
	result r = run_with(path, (args){ 0 });
	assert_int_equal(r.rc, 1);
	assert_row(&r, AM_FAST, "error");
	assert_row(&r, QUAT_FAST, "pass");
	const char *d = strstr(r.out, "error " AM_FAST ": baseline: ");
	if (!d || !strstr(d, words) || !strstr(d, baseline_path(bdir, AM_FAST)))
		print_error("expected '%s' in:\n%s\n", words, r.out);
	assert_non_null(d);
	assert_non_null(strstr(d, words));
	assert_non_null(strstr(d, baseline_path(bdir, AM_FAST)));
	result_free(&r);
	assert_int_equal(nt_regress_check(ctx, path, NULL, &err), NT_EINVAL);
	if (!strstr(err.msg, words))
		print_error("expected '%s' in:\n%s\n", words, err.msg);
	assert_non_null(strstr(err.msg, words));
	/* the baseline's path names the combination */
	char want[2200];
	snprintf(want, sizeof want, "%s: baseline: %s", path,
		 baseline_path(bdir, AM_FAST));
	assert_non_null(strstr(err.msg, want));
	remove_dir(bdir);
	unlink(path);
	rmdir(dir);
}

/* A baseline that cannot be read (a directory in its place): an error
 * row naming it, the other combinations compared, and an error of
 * nutate check, as for a FIFO; run in the sanitizer build, the leak
 * checker sees this error path too. */
static void unreadable_baseline_is_an_error_row(void **state)
{
	(void)state;
	char dir[64], path[128], bdir[160];
	temp_dir(dir, sizeof dir, NULL);
	manifest_copy(dir, path, sizeof path, bdir, sizeof bdir);
	char *bp = baseline_path(bdir, AM_FAST);
	assert_int_equal(unlink(bp), 0);
	assert_int_equal(mkdir(bp, 0777), 0);
	result r = run_with(path, (args){ 0 });
	assert_int_equal(r.rc, 1);
	assert_row(&r, AM_FAST, "error");
	assert_row(&r, QUAT_FAST, "pass");
	/* named a baseline, never a config */
	char want[2200];
	snprintf(want, sizeof want, "baseline: %s: cannot read file: Is a "
		 "directory", bp);
	assert_non_null(strstr(r.out, want));
	assert_null(strstr(r.out, "config"));
	result_free(&r);
	nutate_error err = { 0 };
	assert_int_equal(nt_regress_check(ctx, path, NULL, &err), NT_EINVAL);
	assert_non_null(strstr(err.msg, want));
	/* a FIFO there: the check says so, and waits for no writer */
	assert_int_equal(rmdir(bp), 0);
	assert_int_equal(mkfifo(bp, 0666), 0);
	assert_int_equal(nt_regress_check(ctx, path, NULL, &err), NT_EINVAL);
	snprintf(want, sizeof want, "baseline: %s: cannot read file: not a "
		 "regular file (a FIFO)", bp);
	assert_non_null(strstr(err.msg, want));
	unlink(bp);
	remove_dir(bdir);
	unlink(path);
	rmdir(dir);
}

static void baselines_are_validated(void **state)
{
	(void)state;
	/* The lines: 3 [run], 4 status, 6 [impact], 7 time, ... */
	expect_baseline_error("time = ", "time = 1 s\ntime = 2 s",
			      ".ini:8: [impact] key 'time' given twice");
	expect_baseline_error("steps = ", "steps = -1",
			      "[cost] steps = -1: must be at least 0");
	expect_baseline_error("status = ", "status = done",
			      ".ini:4: [run] status = done: 'done' is not one "
			      "of: completed, unstable");
	expect_baseline_error("[cost]", "[costs]",
			      "unknown section [costs]");
	expect_baseline_error("position = ", "position = 1 2 ft",
			      "[impact] position = 1 2 ft");
	/* an event section left out of the sequence, or named otherwise,
	 * is not silently skipped (it was: never compared) */
	expect_baseline_error("[cost]", "[event.3]\nname = x\ntime = 1 s\n"
			      "altitude = 1 ft\n[cost]",
			      "[event.3] without [event.2] before it");
	expect_baseline_error("[event.1]", "[event.01]",
			      "unknown section [event.01]");
	/* a long message keeps the baseline's file and line for nutate
	 * check too (they fell in the middle it cuts: the combination's
	 * name was written twice before them) */
	expect_baseline_error("quaternion = ", "quaternion = "
			      "0.091779876977422126 -0.7107355455772133 "
			      "0.69105734533357266 0.09418696249359898 junk",
			      ".ini:10: [impact] quaternion = ");
}

/* A count written with an exponent is the number it says: 263e1 is
 * 2630 (it was read as 263), so a run of 2628 drifts by -2. */
static void counts_read_as_numbers(void **state)
{
	(void)state;
	char dir[64], path[128], bdir[160];
	temp_dir(dir, sizeof dir, NULL);
	manifest_copy(dir, path, sizeof path, bdir, sizeof bdir);
	edit_baseline(bdir, AM_FAST, "rhs_evaluations = 2628",
		      "rhs_evaluations = 263e1");
	result r = run_with(path, (args){ 0 });
	assert_int_equal(r.rc, 1);
	assert_row(&r, AM_FAST, "drift");
	const char *d = strstr(r.out, AM_FAST "  drift");
	assert_non_null(d);
	char line[400];
	snprintf(line, sizeof line, "%.*s", (int)strcspn(d, "\n"), d);
	if (!strstr(line, "cost.rhs_evaluations") || !strstr(line, " -2 "))
		fail_msg("not a drift of -2 evaluations: %s", line);
	result_free(&r);
	remove_dir(bdir);
	unlink(path);
	rmdir(dir);
}

static void sections_are_tables(void **state)
{
	(void)state;
	static const char *const names[] = { "regress", "axis.*", "AXIS.*",
		"tolerance", "tolerance.*", "run", "impact", "final",
		"event.*", "cost" };
	const nutate_section_info *s = nt_regress_sections();
	size_t n = 0;
	for (; s[n].name; n++) {
		assert_true(n < 10);
		assert_string_equal(s[n].name, names[n]);
		assert_non_null(s[n].params);
		assert_non_null(s[n].params[0].key);
		assert_non_null(s[n].doc);
	}
	assert_int_equal(n, 10);
}

int main(void)
{
	snprintf(root, sizeof root, "%s", source_root());
	snprintf(manifest, sizeof manifest, "%s/tests/regress/small.ini", root);
	snprintf(committed, sizeof committed,
		 "%s/tests/regress/baselines/small", root);
	nutate_error err = { 0 };
	if (nutate_context_new(&ctx, NULL, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 1;
	}
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(committed_baselines_pass),
		cmocka_unit_test(unstable_is_reported),
		cmocka_unit_test(parameter_change_drifts),
		cmocka_unit_test(density_change_drifts),
		cmocka_unit_test(counts_are_exact),
		cmocka_unit_test(missing_baseline_is_new),
		cmocka_unit_test(update_writes_baselines_that_pass),
		cmocka_unit_test(update_unwritable_baselines),
		cmocka_unit_test(status_changes_fail),
		cmocka_unit_test(tolerances_come_from_the_manifest),
		cmocka_unit_test(globs_and_exclusions),
		cmocka_unit_test(check_notes_what_a_run_notes),
		cmocka_unit_test(jobs_do_not_change_the_table),
		cmocka_unit_test(manifest_errors_name_file_and_line),
		cmocka_unit_test(continued_lines),
		cmocka_unit_test(config_keeps_the_section_order),
		cmocka_unit_test(config_names_the_overlay),
		cmocka_unit_test(overlay_without_the_axis_section),
		cmocka_unit_test(unreadable_config_is_an_error_row),
		cmocka_unit_test(unreadable_baseline_is_an_error_row),
		cmocka_unit_test(stop_flag_interrupts),
		cmocka_unit_test(baselines_are_validated),
		cmocka_unit_test(counts_read_as_numbers),
		cmocka_unit_test(sections_are_tables),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	nutate_context_free(ctx);
	return rc;
}
