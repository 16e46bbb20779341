/* test_call_scope.c - a program that set a locale with a decimal comma
 * (setlocale(LC_ALL, "de_DE.UTF-8"), as Python's locale.setlocale and
 * most graphical programs do), or that rounds upward, embeds the library
 * as one in the C locale rounding to nearest does: the same config is
 * read, the same flight flown and the same files written, byte for byte;
 * the program's callbacks run in its own locale and rounding, and both
 * are its own again after every call, also in two threads at once with
 * a locale and a rounding each, and when a callback calls the library
 * itself.  The locale is NUTATE_TEST_LOCALE, else the first of a few
 * that is installed; without one the tests are skipped, unless
 * NUTATE_TEST_LOCALE names it (then they fail: CI installs it).  Only
 * the public API (nutate/nutate.h). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <fenv.h>
#include <locale.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nutate/nutate.h"
#include "../remove_tree.h"

static char comma_locale[64];
static char config[1024], dir_c[64], dir_comma[64], dir_up[64];

/* "1,5" where the thread's locale writes a decimal comma. */
static const char *one_and_a_half(char buf[16])
{
	snprintf(buf, 16, "%.1f", 1.5);
	return buf;
}

static int find_comma_locale(void)
{
	const char *named = getenv("NUTATE_TEST_LOCALE");
	static const char *const tries[] = { "de_DE.UTF-8", "fr_FR.UTF-8",
					     "de_DE.utf8", "nl_NL.UTF-8" };
	char b[16];
	for (size_t i = 0; i < (named ? 1 : 4); i++) {
		const char *name = named ? named : tries[i];
		if (setlocale(LC_ALL, name) &&
		    strcmp(one_and_a_half(b), "1,5") == 0) {
			snprintf(comma_locale, sizeof comma_locale, "%s", name);
			break;
		}
	}
	setlocale(LC_ALL, "C");
	if (!*comma_locale && named) {
		fprintf(stderr, "NUTATE_TEST_LOCALE=%s: no such locale with a "
			"decimal comma\n", named);
		return -1;
	}
	return 0;
}

static int setup(void **state)
{
	(void)state;
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	if (!root || find_comma_locale())
		return -1;
	/* the vertical dive of angular-momentum: its plugin logs the
	 * re-referencing of the attitude, numbers in the text */
	snprintf(config, sizeof config,
		 "%s/configs/formulations/angular-momentum-steep-low.ini",
		 root);
	snprintf(dir_c, sizeof dir_c, "/tmp/nutate-test-locale-XXXXXX");
	snprintf(dir_comma, sizeof dir_comma, "/tmp/nutate-test-locale-XXXXXX");
	snprintf(dir_up, sizeof dir_up, "/tmp/nutate-test-locale-XXXXXX");
	if (!mkdtemp(dir_c) || !mkdtemp(dir_comma) || !mkdtemp(dir_up))
		return -1;
	return 0;
}

static int teardown(void **state)
{
	(void)state;
	remove_tree(dir_c);
	remove_tree(dir_comma);
	remove_tree(dir_up);
	setlocale(LC_ALL, "C");
	return 0;
}

/* What the program's callbacks saw. */
typedef struct seen {
	int logs, rows, log_rounding, row_rounding;
	char log_number[16], row_number[16], message[600];
} seen;

static void on_log(void *user, int level, const char *plugin,
		   const char *message)
{
	seen *s = user;
	(void)level, (void)plugin;
	if (!s->logs++) {
		one_and_a_half(s->log_number);
		s->log_rounding = fegetround();
		snprintf(s->message, sizeof s->message, "%s", message);
	}
}

static int on_values(void *user, const double *v, size_t n,
		     nutate_error *err)
{
	seen *s = user;
	(void)v, (void)n, (void)err;
	if (!s->rows++) {
		one_and_a_half(s->row_number);
		s->row_rounding = fegetround();
	}
	return 0;
}

/* The model of the config at path with `changes` (a -s each, NULL ended)
 * and a context that logs to log (may be NULL). */
static nutate_model *model_of(const char *path, const char *const *changes,
			      nutate_context **ctx, nutate_log_fn log,
			      void *user)
{
	nutate_doc *doc = NULL;
	nutate_model *m = NULL;
	nutate_error err;
	nutate_context_options copt = { .log = log, .log_user = user };
	if (nutate_context_new(ctx, &copt, &err))
		fail_msg("%s", err.msg);
	if (nutate_doc_read(&doc, path, &err))
		fail_msg("%s", err.msg);
	for (size_t i = 0; changes && changes[i]; i++)
		if (nutate_doc_assign(doc, changes[i], &err))
			fail_msg("%s", err.msg);
	if (nutate_model_new(&m, *ctx, doc, &err))
		fail_msg("%s", err.msg);
	nutate_doc_free(doc);
	return m;
}

/* The dive into dir, the context's log and an observer into s. */
static void fly_dive(const char *dir, seen *s, nutate_flight *f)
{
	static const char *const dive[] = {
		"initial.flight_path_angle=-90 deg", NULL
	};
	nutate_context *ctx;
	nutate_error err;
	nutate_observer obs = { .values = on_values, .user = s };
	nutate_fly_options opt = { .output_dir = dir, .observer = &obs };
	nutate_model *m = model_of(config, dive, &ctx, on_log, s);
	if (nutate_model_fly(m, &opt, f, &err))
		fail_msg("%s", err.msg);
	nutate_model_free(m);
	nutate_context_free(ctx);
}

/* The file's bytes without the lines that differ between any two runs
 * (the wall and cpu time, the date). */
static char *stable_text(const char *dir, const char *name)
{
	char path[256], line[4096];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	FILE *f = fopen(path, "r");
	assert_non_null(f);
	size_t cap = 1 << 20, n = 0;
	char *text = calloc(cap, 1);
	assert_non_null(text);
	while (fgets(line, sizeof line, f))
		if (strncmp(line, "wall_time", 9) && strncmp(line, "cpu_time", 8) &&
		    strncmp(line, "date", 4) && n + strlen(line) < cap) {
			memcpy(text + n, line, strlen(line));
			n += strlen(line);
		}
	fclose(f);
	return text;
}

static void test_flight_and_files_as_in_the_c_locale(void **state)
{
	(void)state;
	if (!*comma_locale)
		skip();
	seen in_c = { 0 }, in_comma = { 0 };
	nutate_flight a = { 0 }, b = { 0 };
	char buf[16];
	fly_dive(dir_c, &in_c, &a);
	setlocale(LC_ALL, comma_locale);
	fly_dive(dir_comma, &in_comma, &b);
	/* the program's own locale, after the calls and inside its
	 * callbacks */
	assert_string_equal(one_and_a_half(buf), "1,5");
	assert_true(in_comma.logs > 0 && in_comma.rows > 0);
	assert_string_equal(in_comma.log_number, "1,5");
	assert_string_equal(in_comma.row_number, "1,5");
	setlocale(LC_ALL, "C");
	/* the same flight, and the plugin's message as the C locale's */
	assert_int_equal(a.status, NUTATE_COMPLETED);
	assert_int_equal(b.status, NUTATE_COMPLETED);
	assert_memory_equal(&a.impact.t, &b.impact.t, sizeof(double));
	assert_int_equal(a.rhs_evaluations, b.rhs_evaluations);
	assert_string_equal(in_c.message, in_comma.message);
	assert_non_null(strstr(in_comma.message, "."));
	for (int i = 0; i < 2; i++) {
		const char *name = i ? "summary.ini" : "trajectory.csv";
		char *x = stable_text(dir_c, name), *y = stable_text(dir_comma,
								     name);
		assert_true(strlen(x) > 1000);
		assert_string_equal(x, y);
		free(x);
		free(y);
	}
	nutate_flight_clear(&a);
	nutate_flight_clear(&b);
}

/* Rounding upward in the program: the flight of rounding to nearest, the
 * callbacks and the program after the call rounding upward. */
static void test_flight_as_rounding_to_nearest(void **state)
{
	(void)state;
	seen near = { 0 }, up = { 0 };
	nutate_flight a = { 0 }, b = { 0 };
	fly_dive(dir_c, &near, &a);
	assert_int_equal(fesetround(FE_UPWARD), 0);
	fly_dive(dir_up, &up, &b);
	int after = fegetround();
	fesetround(FE_TONEAREST);
	assert_int_equal(after, FE_UPWARD);
	assert_int_equal(up.log_rounding, FE_UPWARD);
	assert_int_equal(up.row_rounding, FE_UPWARD);
	assert_int_equal(b.status, NUTATE_COMPLETED);
	assert_memory_equal(&a.impact.t, &b.impact.t, sizeof(double));
	char *x = stable_text(dir_c, "trajectory.csv");
	char *y = stable_text(dir_up, "trajectory.csv");
	assert_string_equal(x, y);
	free(x);
	free(y);
	nutate_flight_clear(&a);
	nutate_flight_clear(&b);
}

/* Numbers read and written alone: a quantity, the writers' fallback to
 * snprintf beyond their exact range, and an application's own code. */
static int write_one_and_a_half(void *arg)
{
	one_and_a_half(arg);
	return 7;
}

static void test_numbers_alone(void **state)
{
	(void)state;
	if (!*comma_locale)
		skip();
	setlocale(LC_ALL, comma_locale);
	double si;
	char buf[64];
	nutate_error err;
	assert_int_equal(nutate_quantity_parse("1.5 ft", "m", &si, 1, NULL,
					       &err), 0);
	assert_true(si == 1.5 * 0.3048);
	nutate_format_g(buf, sizeof buf, 1.25e300, 3); /* snprintf's range */
	assert_string_equal(buf, "1.25e+300");
	nutate_format_f(buf, sizeof buf, 2.5e30, 1);
	assert_string_equal(buf, "2499999999999999908974073741312.0");
	assert_true(nutate_round_g(1.25e-300, 2) == 1.2e-300);
	assert_int_equal(nutate_in_library_scope(write_one_and_a_half, buf), 7);
	assert_string_equal(buf, "1.5");
	assert_string_equal(one_and_a_half(buf), "1,5");
	setlocale(LC_ALL, "C");
}

/* The writers and the rounders in a program that rounds otherwise: what
 * they give rounding to nearest in the C locale (snprintf, then strtod
 * of its text), for numbers of every size, each precision and rounding. */
static uint64_t next_random(uint64_t *x)
{
	*x ^= *x << 13;
	*x ^= *x >> 7;
	*x ^= *x << 17;
	return *x;
}

static double some_number(uint64_t *x, int i)
{
	uint64_t r = next_random(x);
	double v;
	if (i % 3 == 0) { /* any bits at all */
		memcpy(&v, &r, sizeof v);
		return isfinite(v) ? v : 1.5;
	}
	if (i % 3 == 1) /* a ratio of integers: many short decimals */
		return (double)(r % 2000000000) /
		       (double)(1 + next_random(x) % 100000);
	return ldexp((double)(r >> 11), (int)(next_random(x) % 120) - 90);
}

static void test_numbers_as_rounding_to_nearest(void **state)
{
	(void)state;
	static const int modes[] = { FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO };
	uint64_t x = 88172645463325252ull;
	int wrong = 0;
	for (int i = 0; i < 30000; i++) {
		double v = some_number(&x, i), want_g, want_f;
		int p = 1 + i % 17, d = i % 18;
		char g[512], f[512], sh[64], got[512];
		snprintf(g, sizeof g, "%.*g", p, v);
		snprintf(f, sizeof f, "%.*f", d, v);
		want_g = strtod(g, NULL);
		want_f = strtod(f, NULL);
		nutate_format_shortest(sh, sizeof sh, v);
		for (size_t k = 0; k < sizeof modes / sizeof *modes; k++) {
			fesetround(modes[k]);
			double rg = nutate_round_g(v, p), rf = nutate_round_f(v, d);
			nutate_format_g(got, sizeof got, v, p);
			wrong += strcmp(got, g) != 0;
			nutate_format_f(got, sizeof got, v, d);
			wrong += strcmp(got, f) != 0;
			nutate_format_shortest(got, sizeof got, v);
			wrong += strcmp(got, sh) != 0;
			wrong += memcmp(&rg, &want_g, sizeof rg) != 0;
			wrong += memcmp(&rf, &want_f, sizeof rf) != 0;
			wrong += fegetround() != modes[k];
			fesetround(FE_TONEAREST);
		}
	}
	assert_int_equal(wrong, 0);
}

static char steep_low[1024];

static const char *steep_low_path(void)
{
	snprintf(steep_low, sizeof steep_low,
		 "%s/configs/thesis/steep-low.ini", getenv("NUTATE_SOURCE_ROOT"));
	return steep_low;
}

/* A row of trajectory.csv's numbers asked for after the flight by a
 * program that rounds upward: the numbers of the file, as computed while
 * it flew (the degrees, the amplitudes, the re-entry values). */
static void test_trajectory_values_as_the_file(void **state)
{
	(void)state;
	nutate_context *ctx;
	nutate_model *m = model_of(steep_low_path(), NULL, &ctx, NULL, NULL);
	nutate_flight f = { 0 };
	nutate_error err;
	assert_int_equal(nutate_model_fly(m, NULL, &f, &err), 0);
	size_t n = 0;
	const char *unit, *doc;
	while (nutate_trajectory_column(n, 0, &unit, &doc))
		n++;
	assert_true(n >= 40);
	double *near = calloc(n, sizeof *near), *up = calloc(n, sizeof *up);
	assert_true(near && up);
	for (size_t k = 0; k <= f.n_events; k++) {
		const nutate_event *e = k < f.n_events ? &f.events[k]
						       : &f.impact;
		nutate_trajectory_values(m, e, near);
		fesetround(FE_UPWARD);
		nutate_trajectory_values(m, e, up);
		int after = fegetround();
		fesetround(FE_TONEAREST);
		assert_int_equal(after, FE_UPWARD);
		assert_memory_equal(near, up, n * sizeof *near);
	}
	free(near);
	free(up);
	nutate_flight_clear(&f);
	nutate_model_free(m);
	nutate_context_free(ctx);
}

/* The last message of the plugin loaded-atmo. */
typedef struct destroy_log {
	char message[600];
} destroy_log;

static void keep_destroyed(void *user, int level, const char *plugin,
			  const char *message)
{
	destroy_log *l = user;
	(void)level;
	if (strcmp(plugin, "loaded-atmo") == 0)
		snprintf(l->message, sizeof l->message, "%s", message);
}

/* A plugin's destroy() runs in the library's scope too: its number in a
 * message is written with a point when the model is freed. */
static void test_plugin_destroyed_in_the_c_locale(void **state)
{
	(void)state;
	if (!*comma_locale)
		skip();
	char change[1200];
	const char *changes[] = { change, NULL };
	snprintf(change, sizeof change, "atmosphere.plugin=%s/valid/"
		 "loaded_atmo.so", getenv("NUTATE_TEST_PLUGINS"));
	destroy_log l = { "" };
	nutate_context *ctx;
	setlocale(LC_ALL, comma_locale);
	nutate_model *m = model_of(steep_low_path(), changes, &ctx,
				   keep_destroyed, &l);
	assert_string_equal(l.message, "");
	nutate_model_free(m);
	nutate_context_free(ctx);
	setlocale(LC_ALL, "C");
	assert_string_equal(l.message, "destroyed; halving altitude 13000.0 ft");
}

/* A plugin file's own code runs when it is opened and closed (as a C++
 * plugin's static objects do): by nutate_section_plugin and
 * nutate_plugin_file, which open a file a config names by its path, and
 * by nutate_context_free, which closes it.  Its numbers as text have a
 * point there too. */
static void test_plugin_file_loaded_in_the_c_locale(void **state)
{
	(void)state;
	if (!*comma_locale)
		skip();
	char path[1024], unloaded[96], change[1200], text[64] = "";
	int unloaded_seen = 0;
	snprintf(path, sizeof path, "%s/valid/loaded_atmo.so",
		 getenv("NUTATE_TEST_PLUGINS"));
	snprintf(unloaded, sizeof unloaded, "%s/unloaded.txt", dir_comma);
	snprintf(change, sizeof change, "atmosphere.plugin=%s", path);
	setenv("NUTATE_TEST_UNLOADED", unloaded, 1);
	setlocale(LC_ALL, comma_locale);
	for (int by_section = 0; by_section < 2; by_section++) {
		nutate_context *ctx;
		nutate_doc *doc;
		nutate_plugin_info info;
		nutate_error err;
		remove(unloaded);
		assert_int_equal(nutate_context_new(&ctx, NULL, &err), 0);
		assert_int_equal(nutate_doc_read(&doc, steep_low_path(), &err), 0);
		assert_int_equal(nutate_doc_assign(doc, change, &err), 0);
		int rc = by_section ? nutate_section_plugin(ctx, doc, "atmosphere",
							    &info, &err)
				    : nutate_plugin_file(ctx, path, 0, &info,
							 &err);
		if (rc)
			fail_msg("%s", err.msg);
		assert_string_equal(info.params[2].key, "mark");
		assert_string_equal(info.params[2].default_value, "13000.0 ft");
		nutate_doc_free(doc);
		nutate_context_free(ctx);
		/* dlclose need not unload the file: under the sanitizers'
		 * runtime it stays mapped to the end of the process, and its
		 * destructor has not run yet (nothing to check then) */
		FILE *f = fopen(unloaded, "r");
		if (!f)
			continue;
		assert_non_null(fgets(text, sizeof text, f));
		fclose(f);
		assert_string_equal(text, "1.5\n");
		unloaded_seen++;
	}
#if !defined(__SANITIZE_ADDRESS__)
	assert_int_equal(unloaded_seen, 2); /* glibc unloads it */
#endif
	setlocale(LC_ALL, "C");
	unsetenv("NUTATE_TEST_UNLOADED");
	remove(unloaded);
}

/* ---- callbacks that call the library, and two threads at once ---- */

/* What one thread's callbacks saw: each must run in that thread's own
 * locale and rounding, and a call into the library from inside one must
 * read and write with a point all the same. */
typedef struct inside {
	const char *number; /* "1,5" or "1.5": the thread's own */
	int rounding;       /* the thread's own */
	int calls, wrong;
	char what[200];     /* the first wrong thing seen */
} inside;

static void inside_wrong(inside *in, const char *what)
{
	if (!in->wrong++)
		snprintf(in->what, sizeof in->what, "%s", what);
}

/* The checks of one callback, and its calls into the library. */
static void inside_callback(inside *in)
{
	char b[64];
	double si = 0;
	nutate_error err;
	in->calls++;
	if (strcmp(one_and_a_half(b), in->number) ||
	    fegetround() != in->rounding)
		inside_wrong(in, "the callback runs in another locale or rounding");
	if (nutate_quantity_parse("1.5 ft", "m", &si, 1, NULL, &err) ||
	    si != 1.5 * 0.3048)
		inside_wrong(in, "nutate_quantity_parse(\"1.5 ft\") from it");
	nutate_format_g(b, sizeof b, 1.5, 3);
	if (strcmp(b, "1.5"))
		inside_wrong(in, "nutate_format_g(1.5) from it");
	nutate_format_g(b, sizeof b, 1.25e300, 3); /* through snprintf */
	if (strcmp(b, "1.25e+300"))
		inside_wrong(in, "nutate_format_g(1.25e300) from it");
	if (nutate_round_g(0.1 + 0.2, 3) != 0.3)
		inside_wrong(in, "nutate_round_g from it");
	if (strcmp(one_and_a_half(b), in->number) ||
	    fegetround() != in->rounding)
		inside_wrong(in, "the callback is not in its own locale or "
			     "rounding after a call into the library");
}

static void inside_log(void *user, int level, const char *plugin,
		       const char *message)
{
	(void)level, (void)plugin, (void)message;
	inside_callback(user);
}

static int inside_values(void *user, const double *v, size_t n,
			 nutate_error *err)
{
	(void)v, (void)n, (void)err;
	inside_callback(user);
	return 0;
}

/* The dive, whose plugin logs, with callbacks that call the library in a
 * program whose locale writes a decimal comma. */
static void test_callbacks_call_the_library(void **state)
{
	(void)state;
	if (!*comma_locale)
		skip();
	inside in = { "1,5", FE_UPWARD, 0, 0, "" };
	setlocale(LC_ALL, comma_locale);
	fesetround(FE_UPWARD);
	nutate_context *ctx;
	const char *changes[] = { "initial.flight_path_angle=-90 deg", NULL };
	nutate_model *m = model_of(config, changes, &ctx, inside_log, &in);
	nutate_observer obs = { .values = inside_values, .user = &in };
	nutate_fly_options opt = { .observer = &obs };
	nutate_flight f = { 0 };
	nutate_error err;
	int rc = nutate_model_fly(m, &opt, &f, &err);
	nutate_flight_clear(&f);
	nutate_model_free(m);
	nutate_context_free(ctx);
	int after = fegetround();
	char b[16];
	one_and_a_half(b);
	fesetround(FE_TONEAREST);
	setlocale(LC_ALL, "C");
	assert_int_equal(rc, 0);
	assert_int_equal(after, FE_UPWARD);
	assert_string_equal(b, "1,5");
	assert_true(in.calls > 10);
	if (in.wrong)
		fail_msg("%d wrong: %s", in.wrong, in.what);
}

/* One thread's flights of steep-low, each into its own directory with an
 * observer: the impact of the last, the callbacks' checks, and whether
 * the thread's locale and rounding were its own after every call. */
typedef struct flier {
	int comma;             /* a thread-local comma locale, rounding up */
	char dirs[2][96];      /* the last two flights' files */
	double impact;
	inside in;
	int flights, wrong_after, failed;
} flier;

#define FLIGHTS_PER_THREAD 12

static void *fly_many(void *arg)
{
	flier *fl = arg;
	locale_t mine = (locale_t)0;
	if (fl->comma) {
		mine = newlocale(LC_ALL_MASK, comma_locale, (locale_t)0);
		if (!mine) {
			fl->failed = 1;
			return NULL;
		}
		uselocale(mine);
		fesetround(FE_UPWARD);
	}
	fl->in = (inside){ fl->comma ? "1,5" : "1.5",
			   fl->comma ? FE_UPWARD : FE_TONEAREST, 0, 0, "" };
	nutate_context *ctx;
	nutate_model *m = model_of(steep_low_path(), NULL, &ctx, inside_log,
				   &fl->in);
	nutate_observer obs = { .values = inside_values, .user = &fl->in };
	for (int i = 0; i < FLIGHTS_PER_THREAD; i++) {
		nutate_fly_options opt = { .observer = &obs,
					   .output_dir = fl->dirs[i % 2] };
		nutate_flight f = { 0 };
		nutate_error err;
		char b[16];
		fl->failed |= nutate_model_fly(m, &opt, &f, &err) != 0;
		fl->impact = f.impact.t;
		nutate_flight_clear(&f);
		fl->wrong_after += strcmp(one_and_a_half(b), fl->in.number) != 0 ||
				   fegetround() != fl->in.rounding;
		fl->flights++;
	}
	nutate_model_free(m);
	nutate_context_free(ctx);
	if (mine) {
		fesetround(FE_TONEAREST);
		uselocale(LC_GLOBAL_LOCALE);
		freelocale(mine);
	}
	return NULL;
}

static void test_two_threads_each_its_own(void **state)
{
	(void)state;
	if (!*comma_locale)
		skip();
	flier fl[2] = { { .comma = 1 }, { .comma = 0 } };
	pthread_t t[2];
	for (int k = 0; k < 2; k++)
		for (int j = 0; j < 2; j++) {
			snprintf(fl[k].dirs[j], sizeof fl[k].dirs[j],
				 "%s/%d-%d", dir_comma, k, j);
		}
	for (int k = 0; k < 2; k++)
		assert_int_equal(pthread_create(&t[k], NULL, fly_many, &fl[k]), 0);
	for (int k = 0; k < 2; k++)
		assert_int_equal(pthread_join(t[k], NULL), 0);
	for (int k = 0; k < 2; k++) {
		assert_int_equal(fl[k].failed, 0);
		assert_int_equal(fl[k].flights, FLIGHTS_PER_THREAD);
		assert_int_equal(fl[k].wrong_after, 0);
		assert_true(fl[k].in.calls > FLIGHTS_PER_THREAD);
		if (fl[k].in.wrong)
			fail_msg("thread %d: %d wrong: %s", k, fl[k].in.wrong,
				 fl[k].in.what);
	}
	/* the main thread's locale untouched by either */
	char b[16];
	assert_string_equal(one_and_a_half(b), "1.5");
	assert_int_equal(fegetround(), FE_TONEAREST);
	assert_memory_equal(&fl[0].impact, &fl[1].impact, sizeof(double));
	for (int j = 0; j < 2; j++)
		for (int i = 0; i < 2; i++) {
			const char *name = i ? "summary.ini" : "trajectory.csv";
			char *x = stable_text(fl[0].dirs[j], name);
			char *y = stable_text(fl[1].dirs[j], name);
			assert_true(strlen(x) > 1000);
			assert_string_equal(x, y);
			free(x);
			free(y);
		}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_flight_and_files_as_in_the_c_locale),
		cmocka_unit_test(test_numbers_alone),
		cmocka_unit_test(test_flight_as_rounding_to_nearest),
		cmocka_unit_test(test_numbers_as_rounding_to_nearest),
		cmocka_unit_test(test_trajectory_values_as_the_file),
		cmocka_unit_test(test_plugin_destroyed_in_the_c_locale),
		cmocka_unit_test(test_plugin_file_loaded_in_the_c_locale),
		cmocka_unit_test(test_callbacks_call_the_library),
		cmocka_unit_test(test_two_threads_each_its_own),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
