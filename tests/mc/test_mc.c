/* test_mc.c - `nutate mc` campaigns (core/apps/mc) on
 * configs/mc/steep-low.ini: a 20-run campaign writes its files; mc.csv
 * and mc-summary.ini are identical for -j 1, -j 2 and small rounds; a
 * resumed campaign (cut-off file) gives the same files; runs that fail
 * are counted and do not stop the campaign; the values set on one model
 * give the rows of models built from text overrides; a dispersion of the
 * entry speed alone gives the impact mean and spread that one run's
 * sensitivity predicts; errors in [dispersion] name the file and line. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "apps.h"
#include "batch.h"
#include "dispersion.h"
#include "mc.h"
#include "../remove_tree.h"

static char campaign[1024], tmp[64] = "/tmp/nutate-mc-XXXXXX";
static nutate_context *ctx; /* the plugins, as the program's */
static int text_path;       /* mc(): the runs built from text overrides */

static int setup(void **state)
{
	(void)state;
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	snprintf(campaign, sizeof campaign, "%s/configs/mc/steep-low.ini",
		 root ? root : ".");
	nutate_error err = { 0 };
	if (nutate_context_new(&ctx, NULL, &err) ||
	    nt_apps_declare(ctx, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return -1;
	}
	return mkdtemp(tmp) ? 0 : -1;
}

static int teardown(void **state)
{
	(void)state;
	nutate_context_free(ctx);
	return remove_tree(tmp);
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f)
		fail_msg("cannot read %s", path);
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	rewind(f);
	char *s = malloc((size_t)n + 1);
	assert_non_null(s);
	assert_int_equal(fread(s, 1, (size_t)n, f), (size_t)n);
	s[n] = '\0';
	fclose(f);
	return s;
}

/* text without its "date = " line (mc-summary.ini's [provenance] says
 * when it was written: the one line two equal campaigns differ in). */
static char *undated(char *text)
{
	char *d = strstr(text, "\ndate = ");
	if (d) {
		char *end = strchr(d + 1, '\n');
		memmove(d, end ? end : d + strlen(d),
			strlen(end ? end : d + strlen(d)) + 1);
	}
	return text;
}

static void assert_same_file(const char *dir_a, const char *dir_b,
			     const char *name)
{
	char a[256], b[256];
	snprintf(a, sizeof a, "%s/%s", dir_a, name);
	snprintf(b, sizeof b, "%s/%s", dir_b, name);
	char *x = undated(slurp(a)), *y = undated(slurp(b));
	if (strcmp(x, y) != 0)
		fail_msg("%s and %s differ", a, b);
	free(x), free(y);
}

static size_t count_lines(const char *s)
{
	size_t n = 0;
	for (; *s; s++)
		n += *s == '\n';
	return n;
}

/* Run a campaign into tmp/NAME; returns nt_mc_run's status. */
static int mc(const char *config, const char *name, size_t runs,
	      unsigned workers, size_t chunk, int resume,
	      const char *const *sets, size_t n_sets, nt_err *err)
{
	char dir[256];
	snprintf(dir, sizeof dir, "%s/%s", tmp, name);
	FILE *null = fopen("/dev/null", "w");
	nt_mc_options o = { .ctx = ctx, .runs = runs, .workers = workers,
			    .output_dir = dir, .resume = resume,
			    .chunk = chunk, .overrides = sets,
			    .n_overrides = n_sets, .progress = 0,
			    .log = null, .out = null,
			    .text_overrides = text_path };
	*err = (nt_err){ 0 };
	int rc = nt_mc_run(config, &o, err);
	fclose(null);
	return rc;
}

static const char *ini_value(const char *ini, const char *key, char *buf,
			     size_t len)
{
	char pat[80];
	snprintf(pat, sizeof pat, "\n%s = ", key);
	const char *p = strstr(ini, pat);
	if (!p)
		fail_msg("no '%s' in the summary", key);
	p += strlen(pat);
	size_t n = strcspn(p, "\n");
	snprintf(buf, len, "%.*s", (int)n, p);
	return buf;
}

static void test_small_campaign(void **state)
{
	(void)state;
	nt_err err;
	assert_int_equal(mc(campaign, "j1", 20, 1, 0, 0, NULL, 0, &err), 0);
	char d1[256], path[300];
	snprintf(d1, sizeof d1, "%s/j1", tmp);
	snprintf(path, sizeof path, "%s/mc.csv", d1);
	char *csv = slurp(path);
	assert_int_equal(count_lines(csv), 21);
	assert_true(strncmp(csv, "run,initial.flight_path_angle (deg),"
			    "initial.speed (ft/s),initial.azimuth (deg),"
			    "vehicle.mass (slug),initial.body_rates[0] (rad/s),",
			    120) == 0);
	assert_non_null(strstr(csv, ",status,time (s),latitude (deg),"
			       "longitude (deg),downrange (ft),crossrange (ft),"
			       "speed (ft/s),rhs_evaluations,message\n0,"));
	assert_non_null(strstr(csv, "\n19,"));
	free(csv);
	snprintf(path, sizeof path, "%s/mc-summary.ini", d1);
	char *sum = slurp(path), v[200];
	assert_string_equal(ini_value(sum, "runs", v, sizeof v), "20");
	assert_string_equal(ini_value(sum, "ok", v, sizeof v), "20");
	assert_string_equal(ini_value(sum, "unstable", v, sizeof v), "0");
	assert_string_equal(ini_value(sum, "status", v, sizeof v), "ok");
	/* The nominal run is the config's own: it lands where `nutate run`
	 * does (efficient schedule, within 0.1 ft of the spec's 127115.41). */
	double nom = atof(ini_value(sum, "downrange", v, sizeof v));
	assert_true(fabs(nom - 127116.18) < 0.01);
	double sd = atof(ini_value(sum, "sigma_downrange", v, sizeof v));
	double c50 = atof(ini_value(sum, "cep50_mean", v, sizeof v));
	double c90 = atof(ini_value(sum, "cep90_mean", v, sizeof v));
	double a = atof(ini_value(sum, "semi_major", v, sizeof v));
	assert_true(sd > 100 && sd < 5000);
	assert_true(c50 > 0 && c50 < c90 && c90 < a);
	ini_value(sum, "covariance", v, sizeof v);
	assert_non_null(strstr(v, "ft^2"));
	free(sum);
	snprintf(path, sizeof path, "%s/footprint.gp", d1);
	char *gp = slurp(path);
	assert_non_null(strstr(gp, "'footprint.dat' index 0"));
	assert_non_null(strstr(gp, "3-sigma ellipse"));
	assert_non_null(strstr(gp, "CEP90 about the nominal"));
	free(gp);
	/* The histograms: each of the four blocks counts the 20 ok runs. */
	snprintf(path, sizeof path, "%s/histograms.dat", d1);
	char *hist = slurp(path);
	assert_non_null(hist);
	int blocks = 0;
	for (char *b = strstr(hist, "# index "); b;
	     b = strstr(b + 1, "# index ")) {
		long total = 0;
		for (char *l = strchr(b, '\n') + 1; *l && *l != '\n';
		     l = strchr(l, '\n') + 1) {
			double center;
			long count;
			assert_int_equal(sscanf(l, "%lf %ld", &center, &count),
					 2);
			total += count;
		}
		assert_int_equal(total, 20);
		blocks++;
	}
	assert_int_equal(blocks, 4);
	free(hist);

	/* -j 2, and rounds of 3 runs: the same files. */
	assert_int_equal(mc(campaign, "j2", 20, 2, 3, 0, NULL, 0, &err), 0);
	char d2[256];
	snprintf(d2, sizeof d2, "%s/j2", tmp);
	assert_same_file(d1, d2, "mc.csv");
	assert_same_file(d1, d2, "mc-summary.ini");
	assert_same_file(d1, d2, "footprint.dat");
	assert_same_file(d1, d2, "footprint.gp");
	assert_same_file(d1, d2, "histograms.dat");
	assert_same_file(d1, d2, "histograms.gp");
}

static void test_resume(void **state)
{
	(void)state;
	nt_err err;
	assert_int_equal(mc(campaign, "full", 20, 2, 0, 0, NULL, 0, &err), 0);
	char full[256], part[256], path[300];
	snprintf(full, sizeof full, "%s/full", tmp);
	snprintf(part, sizeof part, "%s/part", tmp);
	/* Header, rows 0-6, and half of row 7: a campaign killed while
	 * writing. */
	snprintf(path, sizeof path, "%s/mc.csv", full);
	char *csv = slurp(path);
	char *p = csv;
	for (int k = 0; k < 8; k++)
		p = strchr(p, '\n') + 1;
	p += strlen(p) / 40;
	*p = '\0';
	assert_int_equal(mkdir(part, 0777), 0);
	snprintf(path, sizeof path, "%s/mc.csv", part);
	FILE *f = fopen(path, "w");
	fputs(csv, f);
	fclose(f);
	free(csv);
	assert_int_equal(mc(campaign, "part", 20, 2, 0, 1, NULL, 0, &err), 0);
	assert_same_file(full, part, "mc.csv");
	assert_same_file(full, part, "mc-summary.ini");
	/* Resuming a complete campaign flies nothing and changes nothing;
	 * growing it to 25 runs adds the last 5. */
	assert_int_equal(mc(campaign, "part", 20, 1, 0, 1, NULL, 0, &err), 0);
	assert_same_file(full, part, "mc.csv");
	assert_int_equal(mc(campaign, "part", 25, 1, 0, 1, NULL, 0, &err), 0);
	snprintf(path, sizeof path, "%s/mc.csv", part);
	csv = slurp(path);
	assert_int_equal(count_lines(csv), 26);
	free(csv);
	/* Another model cannot resume these rows: mc-provenance.ini says
	 * what started the campaign (the config's SHA-256, each -s, the
	 * plugins), whatever the rows' inputs. */
	const char *const wider[] = { "vehicle.diameter=4 ft" };
	assert_int_equal(mc(campaign, "part", 25, 1, 0, 1, wider, 1, &err), 2);
	assert_non_null(strstr(err.msg, "mc-provenance.ini: the campaign in "));
	assert_non_null(strstr(err.msg, "now: override_1 = vehicle.diameter=4 "
				       "ft"));
	/* Nor another seed; without that file (an older campaign) the
	 * rows' inputs still tell. */
	const char *const seed[] = { "dispersion.seed=7" };
	assert_int_equal(mc(campaign, "part", 25, 1, 0, 1, seed, 1, &err), 2);
	assert_non_null(strstr(err.msg, "override_1 = dispersion.seed=7"));
	snprintf(path, sizeof path, "%s/mc-provenance.ini", part);
	assert_int_equal(remove(path), 0);
	assert_int_equal(mc(campaign, "part", 25, 1, 0, 1, seed, 1, &err), 2);
	assert_non_null(strstr(err.msg, "mc.csv:2: run 0's inputs are not the "
				       "draws of seed 7"));
	/* Nor can a campaign of fewer runs. */
	assert_int_equal(mc(campaign, "part", 10, 1, 0, 1, NULL, 0, &err), 2);
	assert_non_null(strstr(err.msg, "but the campaign has 10 runs"));
}

/* Steps from 1/16 s to 1/4 s on the unmodified equations (unstable from
 * about 0.14 s), and masses of which a quarter are negative (an error when
 * the drawn config is validated): every run has its row and its status. */
static void test_failures_counted(void **state)
{
	(void)state;
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	char cfg[1024];
	snprintf(cfg, sizeof cfg, "%s/tests/mc/failures.ini", root ? root : ".");
	nt_err err;
	assert_int_equal(mc(cfg, "fail", 40, 2, 0, 0, NULL, 0, &err), 0);
	char path[300];
	snprintf(path, sizeof path, "%s/fail/mc-summary.ini", tmp);
	char *sum = slurp(path), v[64];
	long ok = atol(ini_value(sum, "ok", v, sizeof v));
	long un = atol(ini_value(sum, "unstable", v, sizeof v));
	long er = atol(ini_value(sum, "error", v, sizeof v));
	long rows = atol(ini_value(sum, "rows", v, sizeof v));
	assert_int_equal(rows, 40);
	assert_true(ok > 0 && un > 0 && er > 0);
	assert_int_equal(ok + un + er, 40);
	free(sum);
	snprintf(path, sizeof path, "%s/fail/mc.csv", tmp);
	char *csv = slurp(path);
	assert_non_null(strstr(csv, ",unstable,,,,,,,"));
	assert_non_null(strstr(csv, ",error,,,,,,,0,-s vehicle.mass=-"));
	free(csv);
}

/* The runs' values set on one model give the rows of models built
 * afresh for each run from the config with the values as text overrides
 * (`nutate run -s` of a row): the same mc.csv, for steep-low (vector
 * components, a correlation, [vehicle], a plugin's density) and for
 * failures.ini (error rows with their messages, unstable rows, a
 * policy's step). */
static void test_same_as_text_overrides(void **state)
{
	(void)state;
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	char failures[1024];
	snprintf(failures, sizeof failures, "%s/tests/mc/failures.ini",
		 root ? root : ".");
	const char *const configs[] = { campaign, failures };
	const char *const names[][2] = { { "set", "text" },
					 { "fail-set", "fail-text" } };
	for (size_t i = 0; i < 2; i++) {
		nt_err err;
		for (int t = 0; t < 2; t++) {
			text_path = t;
			assert_int_equal(mc(configs[i], names[i][t], 40, 2, 0,
					    0, NULL, 0, &err), 0);
		}
		text_path = 0;
		char a[256], b[256];
		snprintf(a, sizeof a, "%s/%s", tmp, names[i][0]);
		snprintf(b, sizeof b, "%s/%s", tmp, names[i][1]);
		assert_same_file(a, b, "mc.csv");
		assert_same_file(a, b, "mc-summary.ini");
	}
	char path[300];
	snprintf(path, sizeof path, "%s/fail-set/mc.csv", tmp);
	char *csv = slurp(path);
	assert_non_null(strstr(csv, ",error,,,,,,,0,-s vehicle.mass=-"));
	assert_non_null(strstr(csv, ",unstable,"));
	free(csv);
}

/* A run that kills its worker (tests/mc/crash.ini: the atmosphere's
 * create() kills its process above a density) is a failed row that names
 * the signal, and only that run is: the other runs of its worker's job
 * are flown again.  The files are the same for 2 workers and for 3 in
 * rounds of 7 runs, and every other run is ok. */
static void test_worker_killed(void **state)
{
	(void)state;
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	const char *plugins = getenv("NUTATE_MC_TEST_PLUGINS");
	if (!plugins)
		skip();
	char cfg[1024];
	snprintf(cfg, sizeof cfg, "%s/tests/mc/crash.ini", root ? root : ".");
	nutate_context *with_crash, *keep = ctx;
	nutate_context_options co = { .plugin_path = plugins };
	nutate_error err = { 0 };
	assert_int_equal(nutate_context_new(&with_crash, &co, &err), 0);
	assert_int_equal(nt_apps_declare(with_crash, &err), 0);
	ctx = with_crash;
	assert_int_equal(mc(cfg, "crash2", 200, 2, 0, 0, NULL, 0, &err), 0);
	assert_int_equal(mc(cfg, "crash3", 200, 3, 7, 0, NULL, 0, &err), 0);
	/* The runs that must crash: a drawn density above 2.6e-6. */
	nutate_doc *doc;
	nt_dispersion d;
	assert_int_equal(nutate_doc_read(&doc, cfg, &err), 0);
	assert_int_equal(nt_dispersion_read(&d, doc, ctx, &err), 0);
	ctx = keep;
	size_t crashing = 0;
	for (uint64_t run = 0; run < 200; run++) {
		double v[64];
		nt_dispersion_draw(&d, run, v);
		crashing += v[1] > 2.6e-6;
	}
	nt_dispersion_free(&d);
	nutate_doc_free(doc);
	nutate_context_free(with_crash);
	char a[256], b[256], path[300], v[64];
	snprintf(a, sizeof a, "%s/crash2", tmp);
	snprintf(b, sizeof b, "%s/crash3", tmp);
	assert_same_file(a, b, "mc.csv");
	assert_same_file(a, b, "mc-summary.ini");
	snprintf(path, sizeof path, "%s/mc-summary.ini", a);
	char *sum = slurp(path);
	assert_true(crashing > 10);
	assert_int_equal(atol(ini_value(sum, "failed", v, sizeof v)), crashing);
	assert_int_equal(atol(ini_value(sum, "ok", v, sizeof v)),
			 200 - crashing);
	free(sum);
	snprintf(path, sizeof path, "%s/mc.csv", a);
	char *csv = slurp(path);
	assert_non_null(strstr(csv, ",failed,,,,,,,0,the worker process died "
				    "of signal 9"));
	free(csv);
}

/* A key of a plugin the config names by the path of its file is
 * dispersed as one named on the search path: it was "no section
 * [aero] in the config". */
static void test_plugin_by_path(void **state)
{
	(void)state;
	nutate_doc *doc;
	nt_dispersion by_name, by_path;
	nutate_error err = { 0 };
	char path[1024];
	snprintf(path, sizeof path, "%s/thesis-cone.so",
		 getenv("NUTATE_PLUGIN_PATH"));
	assert_int_equal(nutate_doc_read(&doc, campaign, &err), 0);
	assert_int_equal(nutate_doc_add(doc, "dispersion",
					"aero.turbulence_factor",
					"normal 10 1", &err), 0);
	assert_int_equal(nt_dispersion_read(&by_name, doc, ctx, &err), 0);
	assert_int_equal(nutate_doc_set(doc, "aero", "plugin", path, &err), 0);
	if (nt_dispersion_read(&by_path, doc, ctx, &err))
		fail_msg("%s", err.msg);
	assert_int_equal(by_path.n, by_name.n);
	for (uint64_t run = 0; run < 5; run++) {
		double a[64], b[64];
		nt_dispersion_draw(&by_name, run, a);
		nt_dispersion_draw(&by_path, run, b);
		assert_memory_equal(a, b, by_name.n * sizeof *a);
	}
	nt_dispersion_free(&by_name);
	nt_dispersion_free(&by_path);
	/* a plugin that cannot be found is named as the model names it
	 * (it was "no section [aero] in the config" too) */
	static const char *const wrong[][2] = {
		{ "no-such-cone", "unknown plugin 'no-such-cone'" },
		{ "band-policies.so", "band-policies.so holds no aero plugin" },
	};
	for (size_t i = 0; i < 2; i++) {
		char bad[1100];
		snprintf(bad, sizeof bad, "%s%s", i ? getenv("NUTATE_PLUGIN_PATH")
						    : "", i ? "/" : "");
		strncat(bad, wrong[i][0], sizeof bad - strlen(bad) - 1);
		assert_int_equal(nutate_doc_set(doc, "aero", "plugin", bad,
						&err), 0);
		assert_int_equal(nt_dispersion_read(&by_path, doc, ctx, &err),
				 NT_EINVAL);
		if (!strstr(err.msg, "[dispersion] aero.turbulence_factor: ") ||
		    !strstr(err.msg, wrong[i][1]))
			fail_msg("%s", err.msg);
	}
	nutate_doc_free(doc);
}

/* A distribution off the config's value is noted, its numbers with
 * their unit, and a number without one without a blank before the
 * next word ("mean 11  is not"). */
static void test_off_centre_note(void **state)
{
	(void)state;
	nutate_doc *doc;
	nt_dispersion d;
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_read(&doc, campaign, &err), 0);
	assert_int_equal(nutate_doc_add(doc, "dispersion",
					"aero.turbulence_factor",
					"normal 11 1", &err), 0);
	assert_int_equal(nutate_doc_add(doc, "dispersion", "initial.altitude",
					"normal 500100 ft 10 ft", &err), 0);
	if (nt_dispersion_read(&d, doc, ctx, &err))
		fail_msg("%s", err.msg);
	const char *want[] = { "aero.turbulence_factor: the distribution's "
			       "mean 11 is not the config's value 10 (the ",
			       "initial.altitude: the distribution's mean "
			       "500100 ft is not the config's value 500000 ft "
			       "(the " };
	for (size_t w = 0; w < 2; w++) {
		int found = 0;
		for (size_t i = 0; i < d.n_notes; i++)
			found |= strstr(d.notes[i], want[w]) != NULL;
		if (!found)
			fail_msg("no note says '%s' (%zu notes, the first '%s')",
				 want[w], d.n_notes,
				 d.n_notes ? d.notes[0] : "");
	}
	nt_dispersion_free(&d);
	nutate_doc_free(doc);
}

/* Fly m; the flight (the caller clears it). */
static nutate_flight flight_of(nutate_model *m)
{
	nutate_flight f;
	nutate_error err = { 0 };
	nutate_model_fly(m, NULL, &f, &err);
	return f;
}

static void assert_same_flight(const nutate_flight *a, const nutate_flight *b)
{
	assert_int_equal(a->status, b->status);
	assert_string_equal(a->message, b->message);
	assert_int_equal(a->rhs_evaluations, b->rhs_evaluations);
	assert_int_equal(a->steps, b->steps);
	assert_int_equal(a->impacted, b->impacted);
	assert_memory_equal(&a->impact.state, &b->impact.state,
			    sizeof a->impact.state);
	assert_memory_equal(&a->impact.env.position_fixed,
			    &b->impact.env.position_fixed,
			    sizeof a->impact.env.position_fixed);
	assert_true(a->impact.t == b->impact.t);
	assert_memory_equal(&a->final.state, &b->final.state,
			    sizeof a->final.state);
}

/* Bit for bit, beyond the digits mc.csv shows: run i's values set on one
 * model (nt_dispersion_reals, nutate_model_set_reals) fly as the model
 * built afresh with run i's text overrides, and are refused when it
 * cannot be built, for 40 runs of each campaign. */
static void test_set_values_bitwise(void **state)
{
	(void)state;
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	char failures[1024];
	snprintf(failures, sizeof failures, "%s/tests/mc/failures.ini",
		 root ? root : ".");
	const char *const configs[] = { campaign, failures };
	for (size_t c = 0; c < 2; c++) {
		nutate_doc *doc;
		nutate_model *m;
		nt_dispersion d;
		nutate_error err = { 0 };
		assert_int_equal(nutate_doc_read(&doc, configs[c], &err), 0);
		assert_int_equal(nutate_model_new(&m, ctx, doc, &err), 0);
		assert_int_equal(nt_dispersion_read(&d, doc, ctx, &err), 0);
		size_t refused = 0;
		for (uint64_t run = 0; run < 40; run++) {
			double vals[64];
			nutate_real r[64];
			char buf[16384];
			size_t n;
			nt_dispersion_draw(&d, run, vals);
			nt_dispersion_reals(&d, vals, r);
			int no = nutate_model_set_reals(m, r, d.n, &err) != 0;
			assert_int_equal(nt_dispersion_overrides(&d, vals, buf,
								 sizeof buf,
								 &n), 0);
			nutate_doc *t;
			nutate_model *fresh = NULL;
			assert_int_equal(nutate_doc_copy(&t, doc, &err), 0);
			for (const char *p = buf; n--; p += strlen(p) + 1)
				assert_int_equal(nutate_doc_assign(t, p, &err),
						 0);
			assert_int_equal(nutate_model_new(&fresh, ctx, t,
							  &err) != 0, no);
			refused += no;
			if (!no) {
				nutate_flight a = flight_of(m),
					      b = flight_of(fresh);
				assert_same_flight(&a, &b);
				nutate_flight_clear(&a);
				nutate_flight_clear(&b);
			}
			nutate_model_free(fresh);
			nutate_doc_free(t);
		}
		/* failures.ini draws negative masses */
		assert_true(c == 0 ? refused == 0 : refused > 0);
		nt_dispersion_free(&d);
		nutate_model_free(m);
		nutate_doc_free(doc);
	}
}

/* Impact downrange and time of one flight at entry speed v (ft/s). */
static void fly_at(double v, double *down, double *t)
{
	char speed[64];
	snprintf(speed, sizeof speed, "%.6f ft/s", v);
	nutate_context *ctx;
	nutate_doc *doc;
	nutate_model *m;
	nutate_flight f;
	nutate_error err = { 0 };
	assert_int_equal(nutate_context_new(&ctx, NULL, &err), 0);
	assert_int_equal(nt_apps_declare(ctx, &err), 0);
	assert_int_equal(nutate_doc_read(&doc, campaign, &err), 0);
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), 0);
	assert_int_equal(nutate_model_set(m, "initial", "speed", speed, &err),
			 0);
	assert_int_equal(nutate_model_fly(m, NULL, &f, &err), 0);
	assert_true(f.impacted);
	*down = f.impact.downrange / 0.3048;
	*t = f.impact.t;
	nutate_flight_clear(&f);
	nutate_model_free(m);
	nutate_doc_free(doc);
	nutate_context_free(ctx);
}

/* Only the entry speed dispersed, N(12000, 10 ft/s): the mean and sigma
 * of the impact downrange and time are those of the linearisation of one
 * run, within the sampling error of N = 400. */
/* TMP/NAME.ini: the campaign's config with [dispersion] replaced by
 * dispersion (the section's lines after its header); the number of the
 * header's line into *header_line (may be NULL). */
static void campaign_with(const char *name, const char *dispersion,
			  char *cfg, size_t len, int *header_line)
{
	char *text = slurp(campaign);
	char *disp = strstr(text, "\n[dispersion]");
	assert_non_null(disp);
	disp[1] = '\0';
	snprintf(cfg, len, "%s/%s.ini", tmp, name);
	FILE *f = fopen(cfg, "w");
	fprintf(f, "%s[dispersion]\n%s", text, dispersion);
	fclose(f);
	int line = 1;
	for (const char *p = text; *p; p++)
		line += *p == '\n';
	if (header_line)
		*header_line = line;
	free(text);
}

static void test_linear_speed(void **state)
{
	(void)state;
	const double sv = 10;
	double d0, t0, dp, tp, dm, tm;
	fly_at(12000, &d0, &t0);
	fly_at(12000 + sv, &dp, &tp);
	fly_at(12000 - sv, &dm, &tm);
	double sd = fabs(dp - dm) / 2, st = fabs(tp - tm) / 2;
	/* The campaign file with only the speed dispersed. */
	char cfg[300], disp[200];
	snprintf(disp, sizeof disp, "seed = 99\ninitial.speed = normal 12000 "
		 "ft/s %g ft/s\n", sv);
	campaign_with("speed", disp, cfg, sizeof cfg, NULL);
	enum { n = 400 };
	nt_err err;
	assert_int_equal(mc(cfg, "speed", n, 2, 0, 0, NULL, 0, &err), 0);
	char path[300];
	snprintf(path, sizeof path, "%s/speed/mc-summary.ini", tmp);
	char *sum = slurp(path), v[64];
	double md = atof(ini_value(sum, "mean_downrange", v, sizeof v));
	double sdd = atof(ini_value(sum, "sigma_downrange", v, sizeof v));
	double mt = atof(ini_value(sum, "mean_time", v, sizeof v));
	double stt = atof(ini_value(sum, "sigma_time", v, sizeof v));
	free(sum);
	print_message("downrange %.3f +- %.3f ft (predicted %.3f +- %.3f), "
		      "time %.5f +- %.5f s (predicted %.5f +- %.5f)\n", md,
		      sdd, d0, sd, mt, stt, t0, st);
	assert_true(sd > 1 && st > 1e-4); /* a real sensitivity */
	assert_true(fabs(md - d0) < 4 * sd / sqrt(n));
	assert_true(fabs(sdd - sd) < 4 * sd / sqrt(2.0 * n));
	assert_true(fabs(mt - t0) < 4 * st / sqrt(n));
	assert_true(fabs(stt - st) < 4 * st / sqrt(2.0 * n));
}

/* The campaign's config with `dispersion` as its [dispersion] section,
 * written to tmp/NAME.ini (cfg); the line number of its first line. */
static size_t with_dispersion(const char *name, const char *dispersion,
			      char *cfg, size_t len)
{
	char *text = slurp(campaign);
	char *disp = strstr(text, "\n[dispersion]");
	disp[1] = '\0';
	snprintf(cfg, len, "%s/%s.ini", tmp, name);
	FILE *f = fopen(cfg, "w");
	fprintf(f, "%s[dispersion]\n%s\n", text, dispersion);
	fclose(f);
	size_t line = count_lines(text) + 2;
	free(text);
	return line;
}

static void assert_config_error(const char *dispersion, const char *words)
{
	char cfg[300];
	size_t line = with_dispersion("bad", dispersion, cfg, sizeof cfg);
	nt_err err;
	assert_int_equal(mc(cfg, "bad", 5, 1, 0, 0, NULL, 0, &err), 2);
	char where[320];
	snprintf(where, sizeof where, "bad.ini:%zu: ", line);
	if (!strstr(err.msg, where) || !strstr(err.msg, words))
		fail_msg("'%s' does not say '%s' ... '%s'", err.msg, where,
			 words);
}

/* --linear with an input of sigma 0 (nothing to differentiate) is
 * refused before the campaign flies, naming the config's line; it was
 * refused after the runs, with mc.csv written and no summary. */
static void test_linear_refused_first(void **state)
{
	(void)state;
	char cfg[300];
	int line;
	campaign_with("flat", "seed = 5\nvehicle.mass = normal 50 slug 1 slug\n"
		      "initial.speed = normal 12000 ft/s 0 ft/s\n", cfg,
		      sizeof cfg, &line);
	line += 3; /* the speed, three lines below the header */
	char dir[300];
	snprintf(dir, sizeof dir, "%s/flat", tmp);
	FILE *null = fopen("/dev/null", "w");
	nt_mc_options o = { .ctx = ctx, .runs = 20, .workers = 1,
			    .output_dir = dir, .linear = 1, .log = null,
			    .out = null, .text_overrides = text_path };
	nt_err err = { 0 };
	assert_int_equal(nt_mc_run(cfg, &o, &err), 2);
	fclose(null);
	char want[400];
	snprintf(want, sizeof want, "--linear: %s:%d: [dispersion] "
		 "initial.speed: its sigma is 0", cfg, line);
	if (!strstr(err.msg, want))
		fail_msg("'%s' lacks '%s'", err.msg, want);
	assert_int_not_equal(access(dir, F_OK), 0); /* nothing written */
}

/* Impacts all at one point (nothing dispersed but a sigma of 0): a
 * spread of exactly 0 and the statistics that need one undefined, where
 * the rounding of the mean made sigmas of 1e-11 ft, a correlation of 1
 * and an orientation. */
static void test_no_spread(void **state)
{
	(void)state;
	char cfg[300];
	campaign_with("still", "seed = 1\ninitial.speed = normal 12000 ft/s "
		      "0 ft/s\n", cfg, sizeof cfg, NULL);
	nt_err err;
	assert_int_equal(mc(cfg, "still", 10, 1, 0, 0, NULL, 0, &err), 0);
	char path[300];
	snprintf(path, sizeof path, "%s/still/mc-summary.ini", tmp);
	char *sum = slurp(path);
	static const char *const want[] = {
		"\nsigma_downrange = 0 ft\n", "\nsigma_crossrange = 0 ft\n",
		"\nsigma_time = 0 s\n", "\nsigma_speed = 0 ft/s\n",
		"\ncorrelation = ; undefined: a sigma is 0\n",
		"\norientation = ; undefined: the impacts have no spread\n" };
	for (size_t i = 0; i < sizeof want / sizeof *want; i++)
		if (!strstr(sum, want[i]))
			fail_msg("mc-summary.ini lacks '%s'", want[i] + 1);
	free(sum);
}

static void test_config_errors(void **state)
{
	(void)state;
	assert_config_error("initial.speed = normal 12000 ft 1 ft",
			    "'ft' is a length, expected a speed");
	assert_config_error("initial.sped = normal 12000 ft/s 1 ft/s",
			    "[initial] has no key 'sped'; did you mean "
			    "'speed'?");
	assert_config_error("initial.body_rates = normal 20 rad/s 1 rad/s",
			    "disperse its components, e.g. "
			    "initial.body_rates[0]");
	assert_config_error("initial.body_rates[3] = normal 20 rad/s 1 rad/s",
			    "index 3");
	assert_config_error("vehicle.mass = gaussian 50 slug 1 slug",
			    "'gaussian' is not a distribution");
	assert_config_error("vehicle.mass = uniform 51 slug 49 slug",
			    "lower bound");
	assert_config_error("vehicle.mass = normal 50 slug",
			    "2 values expected, 1 given");
	assert_config_error("aero.yaw_moment_sign = normal 1 1",
			    "cannot be dispersed");
	assert_config_error("correlation = vehicle.mass initial.speed 0.5",
			    "'vehicle.mass' is not dispersed");
	assert_config_error("seeds = 4", "unknown key 'seeds'");
	assert_config_error("aero.plugin = uniform 1 2",
			    "the plugin a section names cannot be dispersed");
	/* describe is pointed at the formulation's plugin, not its name */
	assert_config_error("formulation.angmom.nosuch = normal 1 s 1 s",
			    "see 'nutate describe angular-momentum'");
}

/* A [dispersion] section that disperses nothing (a seed alone) is not
 * "no [dispersion] section": the message says what the section needs. */
static void test_nothing_dispersed(void **state)
{
	(void)state;
	char cfg[300];
	with_dispersion("seed-only", "seed = 3", cfg, sizeof cfg);
	nt_err err;
	assert_int_equal(mc(cfg, "seed-only", 5, 1, 0, 0, NULL, 0, &err), 2);
	if (!strstr(err.msg, "seed-only.ini: no value to disperse") ||
	    !strstr(err.msg, "a line SECTION.KEY = DISTRIBUTION"))
		fail_msg("'%s' does not say what [dispersion] needs", err.msg);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_small_campaign),
		cmocka_unit_test(test_resume),
		cmocka_unit_test(test_failures_counted),
		cmocka_unit_test(test_same_as_text_overrides),
		cmocka_unit_test(test_set_values_bitwise),
		cmocka_unit_test(test_worker_killed),
		cmocka_unit_test(test_plugin_by_path),
		cmocka_unit_test(test_off_centre_note),
		cmocka_unit_test(test_linear_speed),
		cmocka_unit_test(test_linear_refused_first),
		cmocka_unit_test(test_no_spread),
		cmocka_unit_test(test_config_errors),
		cmocka_unit_test(test_nothing_dispersed),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
