/* test_api.c - the public API (nutate/nutate.h), linked against the
 * shared library alone: contexts and plugins, documents, models changed
 * between flights, the trajectory observer, models flown in threads, the
 * files of nutate_model_fly, and a library that never prints.
 *
 * Environment (set by meson): NUTATE_PLUGIN_PATH, the build's plugins;
 * NUTATE_SOURCE_ROOT, for configs/; NUTATE_PROGRAM, the nutate program
 * whose files nutate_model_fly must reproduce. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <fcntl.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "nutate/nutate.h"

#define FT 0.3048

static nutate_context *ctx; /* the build's plugins, for every test */
static char tmp_root[256];  /* scratch, removed at the end */

static const char *source_root(void)
{
	const char *r = getenv("NUTATE_SOURCE_ROOT");
	assert_non_null(r);
	return r;
}

/* The absolute path of configs/REL. */
static const char *config(const char *rel)
{
	static char buf[4][1024];
	static int k;
	char *b = buf[k++ % 4];
	snprintf(b, sizeof buf[0], "%s/configs/%s", source_root(), rel);
	return b;
}

/* The whole text of a file (malloc'ed), or NULL. */
static char *slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	fseek(f, 0, SEEK_SET);
	char *b = malloc((size_t)n + 1);
	if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
		free(b);
		b = NULL;
	}
	if (b)
		b[n] = '\0';
	fclose(f);
	return b;
}

/* text with the first `from` replaced by `to` (malloc'ed). */
static char *replace(const char *text, const char *from, const char *to)
{
	const char *at = strstr(text, from);
	assert_non_null(at);
	size_t head = (size_t)(at - text), lf = strlen(from), lt = strlen(to);
	char *b = malloc(strlen(text) - lf + lt + 1);
	assert_non_null(b);
	memcpy(b, text, head);
	memcpy(b + head, to, lt);
	strcpy(b + head + lt, at + lf);
	return b;
}

/* The line number of the first line of text that starts with `line`. */
static int line_of(const char *text, const char *line)
{
	int n = 1;
	for (const char *p = text; *p; n++) {
		if (strncmp(p, line, strlen(line)) == 0)
			return n;
		p = strchr(p, '\n');
		if (!p)
			break;
		p++;
	}
	fail_msg("no line '%s'", line);
	return 0;
}

static int has(const char *text, const char *needle)
{
	if (strstr(text, needle))
		return 1;
	print_message("'%s' does not contain '%s'\n", text, needle);
	return 0;
}

static int same_bits(double a, double b)
{
	return memcmp(&a, &b, sizeof a) == 0;
}

/* Two events bit for bit: time, state, where, what. */
static void assert_same_event(const nutate_event *a, const nutate_event *b)
{
	assert_string_equal(a->name, b->name);
	assert_string_equal(a->formulation, b->formulation);
	assert_true(same_bits(a->t, b->t));
	assert_memory_equal(&a->state, &b->state, sizeof a->state);
	assert_true(same_bits(a->downrange, b->downrange));
	assert_true(same_bits(a->env.altitude, b->env.altitude));
	assert_true(same_bits(a->env.latitude, b->env.latitude));
	assert_true(same_bits(a->env.longitude, b->env.longitude));
	assert_true(same_bits(a->env.speed, b->env.speed));
	assert_true(same_bits(a->step, b->step));
}

/* Two flights alike: status, impact, events and cost, bit for bit. */
static void assert_same_flight(const nutate_flight *a, const nutate_flight *b)
{
	assert_int_equal(a->status, b->status);
	assert_int_equal(a->impacted, b->impacted);
	assert_same_event(&a->impact, &b->impact);
	assert_int_equal(a->n_events, b->n_events);
	for (size_t i = 0; i < a->n_events; i++)
		assert_same_event(&a->events[i], &b->events[i]);
	assert_int_equal(a->rhs_evaluations, b->rhs_evaluations);
	assert_int_equal(a->steps, b->steps);
	assert_int_equal(a->rejected_steps, b->rejected_steps);
}

static nutate_doc *read_doc(const char *path)
{
	nutate_doc *doc = NULL;
	nutate_error err = { 0 };
	if (nutate_doc_read(&doc, path, &err))
		fail_msg("%s", err.msg);
	return doc;
}

static nutate_model *new_model(const nutate_doc *doc)
{
	nutate_model *m = NULL;
	nutate_error err = { 0 };
	if (nutate_model_new(&m, ctx, doc, &err))
		fail_msg("%s", err.msg);
	return m;
}

/* The model of a config file, with "section.key=value" overrides. */
static nutate_model *model_of(const char *path, const char *const *set)
{
	nutate_doc *doc = read_doc(path);
	nutate_error err = { 0 };
	for (size_t i = 0; set && set[i]; i++)
		if (nutate_doc_assign(doc, set[i], &err))
			fail_msg("%s", err.msg);
	nutate_model *m = new_model(doc);
	nutate_doc_free(doc);
	return m;
}

/* Fly m (opt may be NULL): a completed flight with an impact. */
static void fly_ok(nutate_model *m, const nutate_fly_options *opt,
		   nutate_flight *f)
{
	nutate_error err = { 0 };
	int rc = nutate_model_fly(m, opt, f, &err);
	if (rc)
		fail_msg("flight: %d %s %s", rc, f->message, err.msg);
	assert_int_equal(f->status, NUTATE_COMPLETED);
	assert_string_equal(f->message, "");
	assert_true(f->impacted);
	assert_true(f->has_final);
}

/* A steep-low flight with overrides, for comparisons. */
static void fly_config(const char *path, const char *const *set,
		       nutate_flight *f)
{
	nutate_model *m = model_of(path, set);
	fly_ok(m, NULL, f);
	nutate_model_free(m);
}

/* ---- the context -------------------------------------------------------- */

static void test_version(void **state)
{
	(void)state;
	assert_string_equal(nutate_version(), NT_EXPECTED_VERSION);
}

/* The unit of a plain number that nutate_columns() gives, "1", is taken
 * back by every unit function, as "" is. */
static void test_unit_of_a_plain_number(void **state)
{
	(void)state;
	nutate_error err = { 0 };
	double f = 0, si = 0;
	char buf[64];
	size_t n = 0;
	const nutate_column *cols = nutate_columns(&n);
	int found = 0;
	for (size_t i = 0; i < n; i++)
		found |= strcmp(cols[i].unit, "1") == 0;
	assert_true(found);
	assert_int_equal(nutate_unit_factor("1", &f, &err), 0);
	assert_true(f == 1.0);
	assert_int_equal(nutate_unit_factor_like("1", "", &f, &err), 0);
	assert_int_equal(nutate_unit_factor_like("", "1", &f, &err), 0);
	assert_int_equal(nutate_unit_factor_like("ft", "1", &f, &err),
			 NT_EINVAL);
	assert_int_equal(nutate_unit_si("1", buf, sizeof buf, &err), 0);
	assert_string_equal(buf, "");
	assert_non_null(nutate_unit_dimension("1", buf, sizeof buf));
	assert_int_equal(nutate_quantity_parse("0.5", "1", &si, 1, NULL, &err),
			 0);
	assert_true(si == 0.5);
}

static void test_context_plugins(void **state)
{
	(void)state;
	size_t n = nutate_plugin_count(ctx);
	assert_true(n >= 5);
	int found = 0;
	for (size_t i = 0; i < n; i++) {
		nutate_plugin_info p;
		assert_int_equal(nutate_plugin_get(ctx, i, &p), 0);
		assert_non_null(p.name);
		assert_non_null(p.file);
		assert_non_null(p.params);
		assert_int_equal(p.abi_major, NT_ABI_MAJOR);
		if (strcmp(p.name, "quaternion") == 0) {
			found = 1;
			assert_int_equal(p.kind, NT_KIND_FORMULATION);
			assert_string_equal(p.kind_name, "formulation");
		}
	}
	assert_true(found);
	nutate_plugin_info p;
	assert_int_not_equal(nutate_plugin_get(ctx, n, &p), 0);

	nutate_error err = { 0 };
	assert_int_equal(nutate_plugin_find(ctx, "exponential", &p, &err), 0);
	assert_int_equal(p.kind, NT_KIND_ATMOSPHERE);
	assert_non_null(strstr(p.file, "exponential.so"));
	assert_int_equal(nutate_plugin_find(ctx, "quaternoin", &p, &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "unknown plugin 'quaternoin'"));
	assert_true(has(err.msg, "did you mean 'quaternion'?"));
	/* the broken files skipped are counted only when there are some */
	assert_false(has(err.msg, "(0 broken"));
	assert_false(has(err.msg, "nutate plugins")); /* a command's words */
	/* err may be NULL */
	assert_int_equal(nutate_plugin_find(ctx, "no-such", &p, NULL),
			 NT_EINVAL);
	/* a section without its plugin: named, in the library's words */
	nutate_doc *doc = read_doc(config("thesis/steep-low.ini"));
	assert_int_equal(nutate_doc_remove(doc, "atmosphere", "plugin"), 1);
	nutate_model *m = NULL;
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), NT_EINVAL);
	assert_true(has(err.msg, "[atmosphere] missing required key 'plugin' "
			"(the atmosphere plugin to use)"));
	nutate_doc_free(doc);

	/* The search path starts with $NUTATE_PLUGIN_PATH. */
	assert_true(nutate_search_dir_count(ctx) >= 2);
	assert_string_equal(nutate_search_dir_get(ctx, 0),
			    getenv("NUTATE_PLUGIN_PATH"));
	assert_null(nutate_search_dir_get(ctx, nutate_search_dir_count(ctx)));
	assert_null(nutate_broken_get(ctx, nutate_broken_count(ctx)));
}

/* plugin_path with no_default_path: that directory alone. */
static void test_context_own_path(void **state)
{
	(void)state;
	nutate_context *c = NULL;
	nutate_error err = { 0 };
	nutate_context_options opt = { .plugin_path = tmp_root,
				       .no_default_path = 1 };
	assert_int_equal(nutate_context_new(&c, &opt, &err), 0);
	assert_int_equal(nutate_search_dir_count(c), 1);
	assert_string_equal(nutate_search_dir_get(c, 0), tmp_root);
	assert_int_equal(nutate_plugin_count(c), 0);
	nutate_plugin_info p;
	assert_int_equal(nutate_plugin_find(c, "quaternion", &p, &err),
			 NT_EINVAL);
	/* A model that names a plugin the context does not have. */
	nutate_doc *doc = read_doc(config("thesis/steep-low.ini"));
	nutate_model *m = NULL;
	assert_int_equal(nutate_model_new(&m, c, doc, &err), NT_EINVAL);
	assert_null(m);
	assert_true(has(err.msg, "unknown"));
	/* ... and has none at all: the message says where it looked. */
	char want[400];
	snprintf(want, sizeof want, "no plugin was found in the search path, "
		 "%s", tmp_root);
	const char *end = strstr(err.msg, want); /* the message's end */
	assert_true(end && end[strlen(want)] == '\0');
	nutate_context_free(c);
	nutate_context_options empty = { .plugin_path = "",
					 .no_default_path = 1 };
	assert_int_equal(nutate_context_new(&c, &empty, &err), 0);
	assert_int_equal(nutate_model_new(&m, c, doc, &err), NT_EINVAL);
	assert_true(has(err.msg, "no plugin was found in the search path (it "
			"has no directory)"));
	nutate_doc_free(doc);
	nutate_context_free(c);
	nutate_context_free(NULL);
}

/* A name that a broken file of the search path declares: the file and
 * why it was refused, not "unknown plugin". */
static void test_context_broken_named(void **state)
{
	(void)state;
	nutate_context *c = NULL;
	nutate_error err = { 0 };
	nutate_context_options opt = {
		.plugin_path = getenv("NUTATE_TEST_PLUGINS"),
		.no_default_path = 1,
	};
	assert_non_null(opt.plugin_path);
	assert_int_equal(nutate_context_new(&c, &opt, &err), 0);
	assert_true(nutate_broken_count(c) > 0);
	const char *why = nutate_broken_find(c, "null-create");
	assert_non_null(why);
	assert_true(has(why, "null_create.so"));
	assert_true(has(why, "has no create"));
	nutate_plugin_info p;
	assert_int_equal(nutate_plugin_find(c, "null-create", &p, &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "plugin 'null-create' is in a broken file, "
			"which was skipped: "));
	assert_true(has(err.msg, why));
	/* a plugin that loaded, and a name nothing declares */
	assert_null(nutate_broken_find(c, "create-fails"));
	assert_null(nutate_broken_find(c, "no-such"));
	assert_int_equal(nutate_plugin_find(c, "no-such", &p, &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "unknown plugin 'no-such'"));
	assert_true(has(err.msg, "broken plugin files skipped"));
	nutate_context_free(c);
}

/* The plugins of a file named by path, as a config's `plugin = PATH`. */
static void test_plugin_file(void **state)
{
	(void)state;
	nutate_context *c = NULL;
	nutate_error err = { 0 };
	assert_int_equal(nutate_context_new(&c, NULL, &err), 0);
	char path[4096];
	snprintf(path, sizeof path, "%s/band-policies.so",
		 getenv("NUTATE_PLUGIN_PATH"));
	nutate_plugin_info p;
	assert_int_equal(nutate_plugin_file(c, path, 0, &p, &err), 0);
	assert_string_equal(p.name, "altitude-bands");
	assert_string_equal(p.file, path);
	assert_int_equal(nutate_plugin_file(c, path, 1, &p, &err), 0);
	assert_string_equal(p.name, "adaptive");
	assert_int_equal(nutate_plugin_file(c, path, 2, &p, &err), NT_EINVAL);
	assert_true(has(err.msg, "band-policies.so holds 2 plugins, not 3"));
	assert_int_equal(nutate_plugin_file(c, "band-policies.so", 0, &p,
					    &err), NT_EINVAL);
	assert_true(has(err.msg, "has no '/'): write ./band-policies.so"));
	snprintf(path, sizeof path, "%s/null_create.so",
		 getenv("NUTATE_TEST_PLUGINS"));
	for (int again = 0; again < 2; again++) {
		assert_int_equal(nutate_plugin_file(c, path, 0, &p, NULL),
				 NT_EINVAL);
		assert_int_equal(nutate_plugin_file(c, path, 0, &p, &err),
				 NT_EINVAL);
		assert_true(has(err.msg, "null_create.so: descriptor "
				"'null-create' has no create"));
	}
	nutate_context_free(c);
}

/* Read, build, fly twice: the same flight bit for bit. */
static void test_lifecycle(void **state)
{
	(void)state;
	const char *path = config("thesis/steep-low.ini");
	nutate_doc *doc = read_doc(path);
	assert_string_equal(nutate_doc_name(doc), path);
	assert_string_equal(nutate_doc_get(doc, "initial", "speed", 0),
			    "12000 ft/s");
	nutate_model *m = new_model(doc);
	/* The model has its own copy: the document may go. */
	nutate_doc_free(doc);

	nutate_model_info info;
	nutate_model_info_get(m, &info);
	assert_string_equal(info.config, path);
	assert_string_equal(info.integrator, "rk4");
	assert_string_equal(info.policy, "fixed");
	assert_int_equal(info.n_formulations, 1);
	assert_string_equal(nutate_model_formulation(m, 0), "unmodified");
	assert_null(nutate_model_formulation(m, 1));
	assert_true(info.imperial);
	assert_true(fabs(info.vehicle.mass / (50 * 14.59390293720636) - 1) <
		    1e-12);

	nutate_flight a, b;
	fly_ok(m, NULL, &a);
	fly_ok(m, NULL, &b);
	assert_same_flight(&a, &b);
	/* The thesis' steep-low impact at 1/16 s, as `nutate run` prints
	 * it: t = 40.917841 s, downrange 127116.811 ft. */
	assert_true(fabs(a.impact.t - 40.917841) < 1e-6);
	assert_true(fabs(a.impact.downrange / FT - 127116.811) < 1e-3);
	assert_true(a.rhs_evaluations > 0 && a.steps > 0);
	const nutate_event *turb = nutate_flight_event(&a, "turbulence");
	assert_non_null(turb);
	assert_true(fabs(turb->env.altitude / FT - 100000) < 1e-5);
	assert_null(nutate_flight_event(&a, "no-such-event"));
	assert_string_equal(nutate_status_name(a.status), "completed");
	assert_string_equal(nutate_status_name(NUTATE_UNSTABLE), "unstable");

	/* Flown into again after clearing. */
	nutate_flight_clear(&b);
	assert_null(b.events);
	assert_int_equal(b.n_events, 0);
	fly_ok(m, NULL, &b);
	assert_same_flight(&a, &b);
	nutate_flight_clear(&a);
	nutate_flight_clear(&b);
	nutate_model_free(m);
	nutate_model_free(NULL);
	nutate_doc_free(NULL);
	nutate_flight_clear(NULL); /* every free function accepts NULL */
}

/* ---- documents ------------------------------------------------------------ */

static const char doc_text[] = "; a small document\n"   /* 1 */
			       "[simulation]\n"          /* 2 */
			       "integrator = rk4\n"      /* 3 */
			       "max_time = 200 s\n"      /* 4 */
			       "\n"                      /* 5 */
			       "[atmosphere]\n"          /* 6 */
			       "plugin = exponential\n"  /* 7 */
			       "density0 = 1 kg/m^3\n";  /* 8 */

static nutate_doc *parse(const char *name, const char *text)
{
	nutate_doc *doc = NULL;
	nutate_error err = { 0 };
	if (nutate_doc_parse(&doc, name, text, &err))
		fail_msg("%s", err.msg);
	return doc;
}

static void assert_entry(const nutate_doc *doc, size_t i, const char *section,
			 const char *key, const char *value, const char *file,
			 int line)
{
	nutate_doc_entry e;
	assert_int_equal(nutate_doc_entry_get(doc, i, &e), 0);
	assert_string_equal(e.section, section);
	assert_string_equal(e.key, key);
	assert_string_equal(e.value, value);
	assert_string_equal(e.file, file);
	assert_int_equal(e.line, line);
}

/* The plugin whose parameters a section of a document holds, as a model
 * built from it would load it: by name, by path (the first of the
 * section's kind in the file), and for the sections of plugins built on
 * others, through their parents' parameters. */
static void test_section_plugin(void **state)
{
	(void)state;
	char text[8192];
	snprintf(text, sizeof text,
		 "[atmosphere]\n"                     /* 1 */
		 "plugin = perturbed\n"               /* 2 */
		 "base = perturbed\n"                 /* 3 */
		 "[atmosphere.base]\n"                /* 4 */
		 "base = exponential\n"               /* 5 */
		 "[atmosphere.base.base]\n"           /* 6 */
		 "[policy]\n"                         /* 7 */
		 "plugin = %s/band-policies.so\n"     /* 8 */
		 "[aero]\n"                           /* 9 */
		 "plugin = %s/band-policies.so\n"     /* 10 */
		 "[formulation.fast]\n"               /* 11 */
		 "plugin = angular-momentum\n"        /* 12 */
		 "[mass]\n",                          /* 13 */
		 getenv("NUTATE_PLUGIN_PATH"), getenv("NUTATE_PLUGIN_PATH"));
	nutate_doc *doc = parse("s.ini", text);
	nutate_plugin_info p;
	nutate_error err = { 0 };
	static const struct {
		const char *section, *plugin, *kind;
	} found[] = {
		{ "atmosphere", "perturbed", "atmosphere" },
		{ "atmosphere.base", "perturbed", "atmosphere" },
		{ "atmosphere.base.base", "exponential", "atmosphere" },
		{ "policy", "altitude-bands", "policy" },
		{ "formulation.fast", "angular-momentum", "formulation" },
	};
	for (size_t i = 0; i < sizeof found / sizeof *found; i++) {
		assert_int_equal(nutate_section_plugin(ctx, doc,
						       found[i].section, &p,
						       &err), 0);
		assert_string_equal(p.name, found[i].plugin);
		assert_string_equal(p.kind_name, found[i].kind);
	}
	static const struct {
		const char *section, *message;
	} refused[] = {
		{ "aero", "s.ini:10: [aero]: " },
		{ "aero", "band-policies.so holds no aero plugin" },
		{ "mass", "s.ini:13: [mass] has no key 'plugin'" },
		{ "initial", "[initial] holds no plugin's parameters" },
		{ "atmosphere.nokey", "[atmosphere.nokey]: plugin 'perturbed' "
				      "of [atmosphere] is built on no plugin "
				      "called 'nokey'" },
		{ "atmosphere.base.base.base", "plugin 'exponential' of "
					       "[atmosphere.base.base] is "
					       "built on no plugin called "
					       "'base'" },
	};
	for (size_t i = 0; i < sizeof refused / sizeof *refused; i++) {
		err.msg[0] = '\0';
		assert_int_equal(nutate_section_plugin(ctx, doc,
						       refused[i].section, &p,
						       &err), NT_EINVAL);
		if (!has(err.msg, refused[i].message))
			fail_msg("[%s]: %s", refused[i].section, err.msg);
	}
	nutate_doc_free(doc);
	/* a parent that names no plugin for its child's section */
	doc = parse("t.ini", "[atmosphere]\nplugin = perturbed\n");
	assert_int_equal(nutate_section_plugin(ctx, doc, "atmosphere.base", &p,
					       &err), NT_EINVAL);
	assert_true(has(err.msg, "t.ini:1: [atmosphere] gives no 'base': "
			"plugin 'perturbed' is built on no plugin there"));
	nutate_doc_free(doc);
}

static void test_doc_read(void **state)
{
	(void)state;
	nutate_doc *doc = parse("a.ini", doc_text);
	assert_string_equal(nutate_doc_name(doc), "a.ini");
	assert_int_equal(nutate_doc_section_count(doc), 2);
	assert_string_equal(nutate_doc_section_name(doc, 0), "simulation");
	assert_string_equal(nutate_doc_section_name(doc, 1), "atmosphere");
	assert_null(nutate_doc_section_name(doc, 2));
	assert_true(nutate_doc_has_section(doc, "atmosphere"));
	assert_false(nutate_doc_has_section(doc, "aero"));
	assert_int_equal(nutate_doc_entry_count(doc), 4);
	assert_entry(doc, 0, "simulation", "integrator", "rk4", "a.ini", 3);
	assert_entry(doc, 1, "simulation", "max_time", "200 s", "a.ini", 4);
	assert_entry(doc, 2, "atmosphere", "plugin", "exponential", "a.ini", 7);
	assert_entry(doc, 3, "atmosphere", "density0", "1 kg/m^3", "a.ini", 8);
	nutate_doc_entry e;
	assert_int_not_equal(nutate_doc_entry_get(doc, 4, &e), 0);
	assert_int_equal(nutate_doc_count(doc, "simulation", "max_time"), 1);
	assert_int_equal(nutate_doc_count(doc, "simulation", "rtol"), 0);
	assert_null(nutate_doc_get(doc, "simulation", "max_time", 1));
	assert_null(nutate_doc_get(doc, "nothing", "max_time", 0));
	char where[256];
	assert_string_equal(nutate_doc_where(doc, "atmosphere", "density0",
					     where, sizeof where), "a.ini:8");
	assert_string_equal(nutate_doc_where(doc, "atmosphere", "absent",
					     where, sizeof where), "a.ini");
	nutate_doc_free(doc);

	/* The thesis config from its file: lines as in the file. */
	const char *path = config("thesis/steep-low.ini");
	char *text = slurp(path);
	assert_non_null(text);
	doc = read_doc(path);
	char want[1200];
	snprintf(want, sizeof want, "%s:%d", path,
		 line_of(text, "speed = 12000 ft/s"));
	assert_string_equal(nutate_doc_where(doc, "initial", "speed", where,
					     sizeof where), want);
	assert_int_equal(nutate_doc_section_count(doc), 9);
	assert_true(nutate_doc_has_section(doc, "formulation.unmodified"));
	nutate_doc_free(doc);
	free(text);

	/* A file that is not there, a syntax error: file and line. */
	nutate_error err = { 0 };
	doc = (nutate_doc *)&err; /* set to NULL on failure */
	assert_int_equal(nutate_doc_read(&doc, "/no/such/file.ini", &err),
			 NT_EINVAL);
	assert_null(doc);
	assert_true(has(err.msg, "/no/such/file.ini: cannot read file: No such file"));
	assert_int_equal(nutate_doc_parse(&doc, "b.ini", "[a]\nx = 1\nnot a "
					  "line\n", &err), NT_EINVAL);
	assert_true(has(err.msg, "b.ini:3: syntax error"));
}

static void test_doc_edit(void **state)
{
	(void)state;
	nutate_doc *doc = parse("a.ini", doc_text);
	nutate_error err = { 0 };
	char where[256];

	/* set replaces a key: the override's line is 0; the others keep
	 * theirs. */
	assert_int_equal(nutate_doc_set(doc, "simulation", "max_time", "100 s",
					&err), 0);
	assert_entry(doc, 1, "simulation", "max_time", "100 s", "a.ini", 0);
	assert_entry(doc, 0, "simulation", "integrator", "rk4", "a.ini", 3);
	assert_entry(doc, 3, "atmosphere", "density0", "1 kg/m^3", "a.ini", 8);
	assert_string_equal(nutate_doc_where(doc, "simulation", "max_time",
					     where, sizeof where),
			    "-s simulation.max_time=100 s");
	/* ... and adds one the document lacks, at the end. */
	assert_int_equal(nutate_doc_set(doc, "simulation", "rtol", "1e-9",
					&err), 0);
	assert_int_equal(nutate_doc_entry_count(doc), 5);
	assert_entry(doc, 4, "simulation", "rtol", "1e-9", "a.ini", 0);

	/* assign: "section.key=value", dots in the section, blanks trimmed. */
	assert_int_equal(nutate_doc_assign(doc, "atmosphere.density0 = 2 "
					   "kg/m^3 ", &err), 0);
	assert_string_equal(nutate_doc_get(doc, "atmosphere", "density0", 0),
			    "2 kg/m^3");
	assert_int_equal(nutate_doc_assign(doc, "formulation.fine.plugin="
					   "quaternion", &err), 0);
	assert_true(nutate_doc_has_section(doc, "formulation.fine"));
	assert_string_equal(nutate_doc_get(doc, "formulation.fine", "plugin",
					   0), "quaternion");
	assert_int_equal(nutate_doc_section_count(doc), 3);

	/* add: a repeatable key, twice; set and assign then refuse it. */
	assert_int_equal(nutate_doc_add(doc, "aero", "table", "a.csv", &err),
			 0);
	assert_int_equal(nutate_doc_add(doc, "aero", "table", "b.csv", &err),
			 0);
	assert_int_equal(nutate_doc_count(doc, "aero", "table"), 2);
	assert_string_equal(nutate_doc_get(doc, "aero", "table", 1), "b.csv");
	assert_int_equal(nutate_doc_set(doc, "aero", "table", "c.csv", &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "appears several times"));
	assert_int_equal(nutate_doc_assign(doc, "aero.table=c.csv", &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "appears several times"));
	assert_string_equal(nutate_doc_get(doc, "aero", "table", 0), "a.csv");
	assert_int_equal(nutate_doc_add(doc, "", "x", "1", &err), NT_EINVAL);

	/* remove: every occurrence of a key; then a whole section. */
	assert_int_equal(nutate_doc_remove(doc, "aero", "table"), 2);
	assert_int_equal(nutate_doc_count(doc, "aero", "table"), 0);
	assert_int_equal(nutate_doc_remove(doc, "aero", "table"), 0);
	size_t sections = nutate_doc_section_count(doc);
	assert_int_equal(nutate_doc_remove(doc, "atmosphere", NULL), 2);
	assert_false(nutate_doc_has_section(doc, "atmosphere"));
	assert_int_equal(nutate_doc_section_count(doc), sections - 1);
	assert_null(nutate_doc_get(doc, "atmosphere", "plugin", 0));
	for (size_t i = 0; i < nutate_doc_section_count(doc); i++)
		assert_string_not_equal(nutate_doc_section_name(doc, i),
					"atmosphere");

	/* text: every section in order with its entries. */
	char *text = nutate_doc_text(doc);
	assert_non_null(text);
	assert_string_equal(text, "[simulation]\n"
				  "integrator = rk4\n"
				  "max_time = 100 s\n"
				  "rtol = 1e-9\n"
				  "\n"
				  "[formulation.fine]\n"
				  "plugin = quaternion\n"
				  "\n"
				  "[aero]\n");
	/* ... which reads back as the same document. */
	nutate_doc *back = parse("back.ini", text);
	char *again = nutate_doc_text(back);
	assert_string_equal(again, text);
	free(again);
	free(text);
	nutate_doc_free(back);
	nutate_doc_free(doc);
}

/* A bad assignment: the CLI's -s message. */
static void test_doc_bad_assignment(void **state)
{
	(void)state;
	nutate_doc *doc = parse("a.ini", doc_text);
	nutate_error err = { 0 };
	static const char *const bad[] = { "policy.step", "policystep=1 s",
					   ".step=1 s", "policy.=1 s" };
	for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
		err.msg[0] = '\0';
		assert_int_equal(nutate_doc_assign(doc, bad[i], &err),
				 NT_EINVAL);
		char want[128];
		snprintf(want, sizeof want, "-s '%s': expected "
			 "section.key=value", bad[i]);
		assert_string_equal(err.msg, want);
	}
	assert_int_equal(nutate_doc_entry_count(doc), 4);
	nutate_doc_free(doc);
}

/* assign_at: an assignment written in another file (a study's or a
 * manifest's set = line) keeps that place: where, entries, copies and a
 * model's messages name it; it is still set on top of the document (the
 * provenance's overrides), and a later set makes it an override again. */
static void test_doc_assign_at(void **state)
{
	(void)state;
	nutate_doc *doc = parse("a.ini", doc_text);
	nutate_error err = { 0 };
	char where[256];
	assert_int_equal(nutate_doc_assign_at(doc, "simulation.max_time=300 s",
					      "study.ini", 12, &err), 0);
	assert_entry(doc, 1, "simulation", "max_time", "300 s", "study.ini",
		     12);
	assert_string_equal(nutate_doc_where(doc, "simulation", "max_time",
					     where, sizeof where),
			    "study.ini:12");
	/* a key the document lacks: added, its new section has no line */
	assert_int_equal(nutate_doc_assign_at(doc, "policy.step = 1/8 s",
					      "study.ini", 13, &err), 0);
	assert_entry(doc, 4, "policy", "step", "1/8 s", "study.ini", 13);
	assert_int_equal(nutate_doc_section_line(doc, 2), 0);
	nutate_doc *copy = NULL;
	assert_int_equal(nutate_doc_copy(&copy, doc, &err), 0);
	assert_entry(copy, 4, "policy", "step", "1/8 s", "study.ini", 13);
	nutate_doc_free(copy);
	/* set again without a place: an override (-s) of the document */
	assert_int_equal(nutate_doc_set(doc, "simulation", "max_time", "100 s",
					&err), 0);
	assert_entry(doc, 1, "simulation", "max_time", "100 s", "a.ini", 0);
	/* refusals name the place */
	assert_int_equal(nutate_doc_assign_at(doc, "policystep=1 s",
					      "study.ini", 14, &err),
			 NT_EINVAL);
	assert_string_equal(err.msg, "study.ini:14: 'policystep=1 s': expected "
				     "section.key=value");
	assert_int_equal(nutate_doc_assign_at(doc, "policy.step=1 s",
					      "study.ini", 0, &err),
			 NT_EINVAL);
	/* add_at: a repeatable key's values, each with its own line */
	assert_int_equal(nutate_doc_add_at(doc, "policy", "band", "1 s",
					   "manifest.ini", 30, &err), 0);
	assert_int_equal(nutate_doc_add_at(doc, "policy", "band", "2 s",
					   "manifest.ini", 31, &err), 0);
	assert_entry(doc, 5, "policy", "band", "1 s", "manifest.ini", 30);
	assert_entry(doc, 6, "policy", "band", "2 s", "manifest.ini", 31);
	nutate_doc_free(doc);

	/* A model: its messages name the study's line; its provenance lists
	 * the assignment among the overrides. */
	doc = read_doc(config("thesis/steep-low.ini"));
	assert_int_equal(nutate_doc_assign_at(doc, "policy.step=-1 s",
					      "study.ini", 20, &err), 0);
	nutate_model *m = NULL;
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), NT_EINVAL);
	if (strncmp(err.msg, "study.ini:20: [policy] step = -1 s: ", 36))
		fail_msg("'%s' does not name study.ini:20", err.msg);
	assert_int_equal(nutate_doc_assign_at(doc, "policy.step=1/8 s",
					      "study.ini", 21, &err), 0);
	m = new_model(doc);
	char *prov = nutate_model_provenance(m);
	assert_non_null(prov);
	assert_true(has(prov, "override_1 = policy.step=1/8 s"));
	free(prov);
	/* the number set over it replaces the text and its place: the
	 * place is freed with the text (the sanitizer build's leak check) */
	assert_int_equal(nutate_model_set_real(m, "policy", "step", 0, 0.25,
					       &err), 0);
	prov = nutate_model_provenance(m);
	assert_true(has(prov, "override_1 = policy.step=0.25 s"));
	assert_string_equal(nutate_doc_where(nutate_model_doc(m), "policy",
					     "step", where, sizeof where),
			    "-s policy.step=0.25 s");
	free(prov);
	nutate_model_free(m);
	nutate_doc_free(doc);

	/* A section an overlay put in is not the config's text either: its
	 * keys are overrides of the provenance (they were left out, and
	 * config_sha256 did not tell the model apart). */
	doc = read_doc(config("thesis/steep-low.ini"));
	nutate_doc *ov = parse("ov.ini", "[atmosphere]\nplugin = exponential\n"
				       "density0 = 2.5033163e-6 slug/ft^3\n"
				       "halving_altitude = 20000 ft\n");
	assert_int_equal(nutate_doc_overlay(doc, ov, &err), 0);
	m = new_model(doc);
	prov = nutate_model_provenance(m);
	assert_true(has(prov, "= atmosphere.halving_altitude=20000 ft"));
	assert_true(has(prov, "= atmosphere.plugin=exponential"));
	assert_false(has(prov, "= initial.speed")); /* the text's own */
	/* and the text's section it replaced is named, key by key, to be
	 * taken out before the overrides are set */
	assert_true(has(prov, "removed_1 = atmosphere.plugin\n"
			      "removed_2 = atmosphere.density0\n"
			      "removed_3 = atmosphere.halving_altitude\n"
			      "override_1 = "));
	free(prov);
	nutate_model_free(m);
	nutate_doc_free(ov);
	nutate_doc_free(doc);
}

/* The provenance names each key of the text that the document no longer
 * has: without it, the text and the overrides would fly another model
 * (here one with the text's max_time of 200 s). */
static void test_provenance_removed(void **state)
{
	(void)state;
	nutate_error err = { 0 };
	nutate_doc *doc = read_doc(config("thesis/steep-low.ini"));
	assert_int_equal(nutate_doc_set(doc, "simulation", "max_time", "100 s",
					&err), 0);
	assert_int_equal(nutate_doc_remove(doc, "simulation", "max_time"), 1);
	assert_int_equal(nutate_doc_add(doc, "output", "note", "x", &err), 0);
	assert_int_equal(nutate_doc_remove(doc, "output", "note"), 1);
	nutate_model *m = new_model(doc);
	char *prov = nutate_model_provenance(m);
	/* set over, the key is still the text's; a key added and taken
	 * out again is none of the text's */
	assert_true(has(prov, "removed_1 = simulation.max_time\n"));
	assert_false(has(prov, "removed_2") || has(prov, "output.note"));
	free(prov);
	nutate_model_free(m);
	nutate_doc_free(doc);

	doc = read_doc(config("thesis/steep-low.ini"));
	assert_int_equal(nutate_doc_remove(doc, "simulation", "max_time"), 1);
	assert_int_equal(nutate_doc_remove(doc, "simulation", "max_time"), 0);
	assert_int_equal(nutate_doc_add(doc, "simulation", "max_time", "100 s",
					&err), 0);
	nutate_doc *copy = NULL;
	assert_int_equal(nutate_doc_copy(&copy, doc, &err), 0);
	m = new_model(copy); /* the copy keeps what its original took */
	prov = nutate_model_provenance(m);
	assert_true(has(prov, "removed_1 = simulation.max_time\n"
			      "override_1 = simulation.max_time=100 s\n"));
	assert_false(has(prov, "removed_2"));
	free(prov);
	nutate_model_free(m);
	nutate_doc_free(copy);
	nutate_doc_free(doc);
}

/* nutate_text_fit keeps a long text's start and end, cut at character
 * boundaries, and a short one whole. */
static void test_text_fit(void **state)
{
	(void)state;
	char buf[40], text[300];
	nutate_text_fit(buf, sizeof buf, "short");
	assert_string_equal(buf, "short");
	memset(text, 'a', sizeof text);
	memcpy(text, "\xc3\xa9t\xc3\xa9 ", 6); /* "été " */
	snprintf(text + 250, 50, "%s", "\xc3\xa9: the reason");
	nutate_text_fit(buf, sizeof buf, text);
	assert_true(strlen(buf) < sizeof buf);
	assert_non_null(strstr(buf, " ... "));
	const char *end = "the reason";
	assert_string_equal(buf + strlen(buf) - strlen(end), end);
	assert_memory_equal(buf, "\xc3\xa9t\xc3\xa9 ", 6);
	for (const unsigned char *p = (const unsigned char *)buf; *p; p++)
		if ((*p & 0xC0) == 0x80) /* a continuation follows a lead */
			assert_true(p > (const unsigned char *)buf &&
				    (p[-1] & 0x80));
	nutate_text_fit(NULL, 10, "x"); /* nothing, no crash */
	nutate_text_fit(buf, 0, "x");
}

/* nutate_did_you_mean words a suggestion as the library's messages do,
 * and is nothing without one. */
static void test_did_you_mean(void **state)
{
	(void)state;
	char buf[64];
	assert_string_equal(nutate_did_you_mean(buf, sizeof buf, "; ", '\'',
						"step"),
			    "; did you mean 'step'?");
	assert_string_equal(nutate_did_you_mean(buf, sizeof buf, "; ", '[',
						"policy"),
			    "; did you mean [policy]?");
	assert_string_equal(nutate_did_you_mean(buf, sizeof buf, "; ", '\'',
						NULL),
			    "");
	assert_string_equal(nutate_did_you_mean(NULL, 0, "; ", '\'', "x"), "");
}

/* A NULL where a call needs a pointer is a status and a message naming
 * the call and the argument, not a crash. */
static void test_null_arguments(void **state)
{
	(void)state;
	nutate_error err = { 0 };
	nutate_doc *doc = NULL;
	nutate_model *m = NULL;
	nutate_flight f = { 0 };
	assert_int_equal(nutate_doc_read(&doc, NULL, &err), NT_EINVAL);
	assert_string_equal(err.msg, "nutate_doc_read: the argument 'path' is "
				     "NULL");
	assert_int_equal(nutate_doc_parse(&doc, NULL, "[s]\n", &err),
			 NT_EINVAL);
	assert_null(doc);
	doc = read_doc(config("thesis/steep-low.ini"));
	assert_int_equal(nutate_doc_set(doc, "initial", "speed", NULL, &err),
			 NT_EINVAL);
	assert_string_equal(err.msg, "nutate_doc_set: the argument 'value' is "
				     "NULL");
	assert_int_equal(nutate_doc_assign(doc, NULL, NULL), NT_EINVAL);
	assert_int_equal(nutate_model_new(&m, ctx, NULL, &err), NT_EINVAL);
	assert_string_equal(err.msg, "nutate_model_new: the argument 'doc' is "
				     "NULL");
	assert_int_equal(nutate_model_new(&m, NULL, doc, &err), NT_EINVAL);
	m = new_model(doc);
	assert_int_equal(nutate_model_set(m, "initial", NULL, "1 ft/s", &err),
			 NT_EINVAL);
	assert_string_equal(err.msg, "nutate_model_set: the argument 'key' is "
				     "NULL");
	/* Refused, the flight is still cleared: nutate_flight_clear after
	 * every return is safe, even on a flight never flown into. */
	memset(&f, 0xab, sizeof f);
	assert_int_equal(nutate_model_fly(NULL, NULL, &f, &err), NT_EINVAL);
	assert_null(f.events);
	assert_int_equal(f.n_events, 0);
	assert_int_equal(f.has_final, 0);
	nutate_flight_clear(&f);
	assert_int_equal(nutate_model_fly(m, NULL, NULL, &err), NT_EINVAL);
	assert_int_equal(nutate_model_fly(m, NULL, &f, &err), 0);
	assert_int_equal(f.status, NUTATE_COMPLETED);
	nutate_flight_clear(&f);
	nutate_model_free(m);
	nutate_doc_free(doc);
}

/* A document overlaid onto itself is overlaid with a copy of itself. */
static void test_doc_overlay_self(void **state)
{
	(void)state;
	nutate_doc *doc = parse("a.ini", doc_text);
	nutate_doc *twin = parse("a.ini", doc_text);
	nutate_doc *copy = NULL;
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_copy(&copy, twin, &err), 0);
	assert_int_equal(nutate_doc_overlay(twin, copy, &err), 0);
	assert_int_equal(nutate_doc_overlay(doc, doc, &err), 0);
	char *got = nutate_doc_text(doc), *want = nutate_doc_text(twin);
	assert_string_equal(got, want);
	assert_int_equal(nutate_doc_entry_count(doc),
			 nutate_doc_entry_count(twin));
	for (size_t i = 0; i < nutate_doc_entry_count(doc); i++) {
		nutate_doc_entry a, b;
		assert_int_equal(nutate_doc_entry_get(doc, i, &a), 0);
		assert_int_equal(nutate_doc_entry_get(twin, i, &b), 0);
		assert_string_equal(a.section, b.section);
		assert_string_equal(a.value, b.value);
		assert_string_equal(a.file, b.file);
		assert_int_equal(a.line, b.line);
	}
	free(got);
	free(want);
	nutate_doc_free(copy);
	nutate_doc_free(twin);
	nutate_doc_free(doc);
	/* every section was replaced: each key of the text is named as
	 * taken out, and set again among the overrides */
	doc = read_doc(config("thesis/steep-low.ini"));
	assert_int_equal(nutate_doc_overlay(doc, doc, &err), 0);
	nutate_model *m = new_model(doc);
	char *prov = nutate_model_provenance(m);
	assert_true(has(prov, "removed_1 = simulation.integrator\n"));
	assert_true(has(prov, "override_1 = simulation.integrator=rk4\n"));
	free(prov);
	nutate_model_free(m);
	nutate_doc_free(doc);
}

/* overlay: a section of the overlay replaces the document's whole, its
 * entries keep the overlay's file and line; copy is independent. */
static void test_doc_overlay_copy(void **state)
{
	(void)state;
	nutate_doc *doc = parse("a.ini", doc_text);
	nutate_doc *ov = parse("b.ini", "[atmosphere]\n"           /* 1 */
				       "plugin = us1976\n"         /* 2 */
				       "\n"                        /* 3 */
				       "[policy]\n"                /* 4 */
				       "plugin = fixed\n");        /* 5 */
	nutate_doc *copy = NULL;
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_copy(&copy, doc, &err), 0);
	assert_int_equal(nutate_doc_overlay(doc, ov, &err), 0);

	assert_int_equal(nutate_doc_count(doc, "atmosphere", "density0"), 0);
	assert_string_equal(nutate_doc_get(doc, "atmosphere", "plugin", 0),
			    "us1976");
	assert_string_equal(nutate_doc_get(doc, "policy", "plugin", 0),
			    "fixed");
	assert_int_equal(nutate_doc_section_count(doc), 3);
	/* The untouched section keeps its file and lines. */
	assert_entry(doc, 0, "simulation", "integrator", "rk4", "a.ini", 3);
	char where[256];
	assert_string_equal(nutate_doc_where(doc, "simulation", "max_time",
					     where, sizeof where), "a.ini:4");
	/* The overlay's entries are where the overlay had them. */
	int seen = 0;
	for (size_t i = 0; i < nutate_doc_entry_count(doc); i++) {
		nutate_doc_entry e;
		assert_int_equal(nutate_doc_entry_get(doc, i, &e), 0);
		if (strcmp(e.section, "atmosphere") == 0) {
			assert_string_equal(e.key, "plugin");
			assert_string_equal(e.file, "b.ini");
			assert_int_equal(e.line, 2);
			seen++;
		}
		if (strcmp(e.section, "policy") == 0) {
			assert_string_equal(e.file, "b.ini");
			assert_int_equal(e.line, 5);
			seen++;
		}
	}
	assert_int_equal(seen, 2);
	assert_string_equal(nutate_doc_where(doc, "atmosphere", "plugin",
					     where, sizeof where), "b.ini:2");

	/* The copy was taken before: as the original was. */
	assert_string_equal(nutate_doc_name(copy), "a.ini");
	assert_int_equal(nutate_doc_entry_count(copy), 4);
	assert_entry(copy, 3, "atmosphere", "density0", "1 kg/m^3", "a.ini", 8);
	assert_false(nutate_doc_has_section(copy, "policy"));
	/* ... and changing it leaves the original alone. */
	assert_int_equal(nutate_doc_set(copy, "simulation", "integrator",
					"dopri5", &err), 0);
	assert_string_equal(nutate_doc_get(doc, "simulation", "integrator", 0),
			    "rk4");
	nutate_doc_free(copy);
	nutate_doc_free(ov);
	nutate_doc_free(doc);

	/* A model's messages name the overlay where it is at fault. */
	char msg[600];
	doc = read_doc(config("thesis/steep-low.ini"));
	ov = parse("b.ini", "[atmosphere]\n"                   /* 1 */
			    "plugin = exponential\n"           /* 2 */
			    "density0 = -1 kg/m^3\n"           /* 3 */
			    "\n"                               /* 4 */
			    "[polcy]\n");                      /* 5 */
	assert_int_equal(nutate_doc_overlay(doc, ov, &err), 0);
	nutate_model *m = NULL;
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), NT_EINVAL);
	assert_string_equal(err.msg, "b.ini:5: unknown section [polcy]; did "
				     "you mean [policy]?");
	assert_int_equal(nutate_doc_remove(doc, "polcy", NULL), 0);
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), NT_EINVAL);
	snprintf(msg, sizeof msg, "%s", err.msg);
	assert_true(has(msg, "b.ini:3: [atmosphere] density0 = -1 kg/m^3: "
			"must be"));
	/* A copy keeps where the overlay's entries came from. */
	assert_int_equal(nutate_doc_copy(&copy, doc, &err), 0);
	assert_string_equal(nutate_doc_where(copy, "atmosphere", "density0",
					     where, sizeof where), "b.ini:3");
	nutate_doc_free(copy);
	nutate_doc_free(ov);
	nutate_doc_free(doc);
}

/* A model that cannot be built from the text: its message. */
static void model_fails(const char *name, const char *text, char *msg,
			size_t len)
{
	nutate_doc *doc = parse(name, text);
	nutate_model *m = (nutate_model *)doc;
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), NT_EINVAL);
	assert_null(m);
	snprintf(msg, len, "%s", err.msg);
	nutate_doc_free(doc);
}

/* An unknown section, a bad unit: file, line, section and key named as
 * `nutate run` names them (tests/bad/unknown-section.ini, ...). */
static void test_doc_errors(void **state)
{
	(void)state;
	char *text = slurp(config("thesis/steep-low.ini"));
	char msg[600], want[200];
	char *bad = replace(text, "[simulation]", "[simulaton]");
	model_fails("bad.ini", bad, msg, sizeof msg);
	snprintf(want, sizeof want, "bad.ini:%d: unknown section [simulaton]; "
		 "did you mean [simulation]?", line_of(text, "[simulation]"));
	assert_string_equal(msg, want);
	free(bad);

	bad = replace(text, "speed = 12000 ft/s", "speed = 12000 furlong/s");
	model_fails("bad.ini", bad, msg, sizeof msg);
	snprintf(want, sizeof want, "bad.ini:%d: [initial] speed = 12000 "
		 "furlong/s: unknown unit 'furlong'", line_of(text, "speed ="));
	assert_true(has(msg, want));
	free(bad);

	/* The same through the API: the override is named as -s. */
	nutate_doc *doc = parse("good.ini", text);
	nutate_model *m = NULL;
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_assign(doc, "polcy.step=1 s", &err), 0);
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), NT_EINVAL);
	assert_string_equal(err.msg, "-s polcy.step=1 s: unknown section "
				     "[polcy]; did you mean [policy]?");
	nutate_doc_remove(doc, "polcy", NULL);
	assert_int_equal(nutate_doc_set(doc, "initial", "speed", "12 ft", &err),
			 0);
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), NT_EINVAL);
	assert_true(has(err.msg, "-s initial.speed=12 ft: [initial] speed = "
			"12 ft: 'ft' is a length"));
	assert_int_equal(nutate_doc_set(doc, "initial", "speed", "12000 ft/s",
					&err), 0);
	assert_int_equal(nutate_doc_set(doc, "initial", "sped", "1 ft/s",
					&err), 0);
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), NT_EINVAL);
	assert_true(has(err.msg, "[initial] unknown key 'sped'"));
	assert_true(has(err.msg, "did you mean 'speed'?"));
	nutate_doc_remove(doc, "initial", "sped");
	m = new_model(doc);
	nutate_model_free(m);
	nutate_doc_free(doc);
	free(text);
}

/* nutate_doc_check: a section against a table of the caller's. */
static void test_doc_check(void **state)
{
	(void)state;
	static const nt_param params[] = {
		{ "runs", NT_P_INT, NULL, "10", NT_P_RANGE, 0, 1, 1e6, NULL,
		  "how many" },
		{ "spread", NT_P_REAL, "ft", NULL, NT_P_REQUIRED, 0, 0, 0, NULL,
		  "how far" },
		{ 0 },
	};
	nutate_doc *doc = parse("c.ini", "[mine]\nruns = 5\nspread = 3 ft\n");
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_check(doc, "mine", params, "my app", &err),
			 0);
	assert_int_equal(nutate_doc_set(doc, "mine", "runs", "0", &err), 0);
	assert_int_equal(nutate_doc_check(doc, "mine", params, "my app", &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "[mine] runs = 0: must be in [1, 1000000]"));
	assert_int_equal(nutate_doc_set(doc, "mine", "runs", "2", &err), 0);
	nutate_doc_remove(doc, "mine", "spread");
	assert_int_equal(nutate_doc_check(doc, "mine", params, "my app", &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "c.ini:1: [mine] missing required key 'spread' "
			"for my app"));
	nutate_doc_free(doc);
}

/* ---- changing a model ---------------------------------------------------- */

/* The steep-low flight after m's change equals that of a model built
 * from the config with `set` applied. */
static void assert_like_fresh(nutate_model *m, const char *const *set)
{
	nutate_flight a, b;
	fly_ok(m, NULL, &a);
	fly_config(config("thesis/steep-low.ini"), set, &b);
	assert_same_flight(&a, &b);
	nutate_flight_clear(&a);
	nutate_flight_clear(&b);
}

static void test_model_set_speed(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	nutate_flight f0, f1;
	fly_ok(m, NULL, &f0);
	nutate_error err = { 0 };

	const char *const faster[] = { "initial.speed=12100 ft/s", NULL };
	assert_int_equal(nutate_model_set(m, "initial", "speed", "12100 ft/s",
					  &err), 0);
	assert_string_equal(nutate_doc_get(nutate_model_doc(m), "initial",
					   "speed", 0), "12100 ft/s");
	fly_ok(m, NULL, &f1);
	assert_false(same_bits(f0.impact.t, f1.impact.t));
	assert_like_fresh(m, faster);

	/* Back to 12000 ft/s by an SI number: the first flight again. */
	double si;
	assert_int_equal(nutate_quantity_parse("12000 ft/s", "ft/s", &si, 1,
					       NULL, &err), 0);
	assert_true(fabs(si - 12000 * FT) < 1e-9);
	assert_int_equal(nutate_model_set_real(m, "initial", "speed", 0, si,
					       &err), 0);
	nutate_flight f2;
	fly_ok(m, NULL, &f2);
	assert_same_flight(&f0, &f2);

	/* And to 12100 ft/s again by number: as the text did. */
	assert_int_equal(nutate_quantity_parse("12100 ft/s", "ft/s", &si, 1,
					       NULL, &err), 0);
	assert_int_equal(nutate_model_set_real(m, "initial", "speed", 0, si,
					       &err), 0);
	assert_like_fresh(m, faster);

	nutate_flight_clear(&f0);
	nutate_flight_clear(&f1);
	nutate_flight_clear(&f2);
	nutate_model_free(m);
}

/* A value set by number stays when another key of its section is set
 * by text afterwards, and the model's document shows it. */
static void test_model_set_real_then_text(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	nutate_error err = { 0 };
	double si;
	assert_int_equal(nutate_quantity_parse("12100 ft/s", "ft/s", &si, 1,
					       NULL, &err), 0);
	assert_int_equal(nutate_model_set_real(m, "initial", "speed", 0, si,
					       &err), 0);
	assert_int_equal(nutate_model_set(m, "initial", "azimuth", "0 deg",
					  &err), 0);
	const char *const faster[] = { "initial.speed=12100 ft/s", NULL };
	assert_like_fresh(m, faster);

	/* The document of the model says so, in SI, and builds the same
	 * model. */
	const nutate_doc *doc = nutate_model_doc(m);
	const char *text = nutate_doc_get(doc, "initial", "speed", 0);
	assert_non_null(text);
	double back;
	assert_int_equal(nutate_quantity_parse(text, "ft/s", &back, 1, NULL,
					       &err), 0);
	assert_true(same_bits(back, si));
	assert_string_equal(text, "3688.0800000000004 m/s");
	/* with the fewest digits that read back */
	assert_int_equal(nutate_model_set_real(m, "initial", "speed", 0,
					       3688.08, &err), 0);
	assert_string_equal(nutate_doc_get(nutate_model_doc(m), "initial",
					   "speed", 0),
			    "3688.08 m/s");
	assert_int_equal(nutate_model_set_real(m, "initial", "speed", 0, si,
					       &err), 0);
	/* asked for again: a number set is written into it when it is */
	doc = nutate_model_doc(m);
	nutate_model *again = new_model(doc);
	nutate_flight a, b;
	fly_ok(m, NULL, &a);
	fly_ok(again, NULL, &b);
	assert_same_flight(&a, &b);
	nutate_flight_clear(&a);
	nutate_flight_clear(&b);
	nutate_model_free(again);
	nutate_model_free(m);
}

static void test_model_set_plugin_section(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	nutate_flight f0, f1;
	fly_ok(m, NULL, &f0);
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_set(m, "atmosphere", "density0",
					  "3e-6 slug/ft^3", &err), 0);
	fly_ok(m, NULL, &f1);
	assert_false(same_bits(f0.impact.t, f1.impact.t));
	const char *const denser[] = { "atmosphere.density0=3e-6 slug/ft^3",
				       NULL };
	assert_like_fresh(m, denser);

	/* By number, in SI: kg/m^3. */
	double si;
	assert_int_equal(nutate_quantity_parse("2.5033163e-6 slug/ft^3",
					       "kg/m^3", &si, 1, NULL, &err), 0);
	assert_int_equal(nutate_model_set_real(m, "atmosphere", "density0", 0,
					       si, &err), 0);
	nutate_flight_clear(&f1);
	fly_ok(m, NULL, &f1);
	assert_same_flight(&f0, &f1);

	/* Another plugin: a new model, not a change. */
	assert_int_equal(nutate_model_set(m, "atmosphere", "plugin", "us1976",
					  &err), NT_EINVAL);
	assert_true(has(err.msg, "-s atmosphere.plugin=us1976: "
				 "[atmosphere] plugin"));
	assert_true(has(err.msg, "build a new model"));
	/* A section the model does not have. */
	assert_int_equal(nutate_model_set(m, "atmosfere", "x", "1", &err),
			 NT_EINVAL);
	assert_string_equal(err.msg, "-s atmosfere.x=1: unknown section "
			    "[atmosfere]; did you mean [atmosphere]?");
	/* A key taken for a section: no section of any config, as the
	 * config reader says; not one of a plugin built on. */
	assert_int_equal(nutate_model_set(m, "initial.speed", "x", "1", &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "unknown section [initial.speed]"));
	/* A section a config may have, but not this model's. */
	assert_int_equal(nutate_model_set(m, "formulation.nosuch", "step",
					  "1 s", &err), NT_EINVAL);
	assert_string_equal(err.msg, "-s formulation.nosuch.step=1 s: the "
			    "model has no section [formulation.nosuch]");
	assert_int_equal(nutate_model_set_real(m, "atmosfere", "x", 0, 1, &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "did you mean [atmosphere]?"));
	/* A key the plugin does not declare. */
	assert_int_equal(nutate_model_set(m, "atmosphere", "density", "1 kg/m^3",
					  &err), NT_EINVAL);
	assert_true(has(err.msg, "[atmosphere] unknown key 'density'"));
	assert_int_equal(nutate_doc_count(nutate_model_doc(m), "atmosphere",
					  "density"), 0);
	nutate_flight_clear(&f1);
	fly_ok(m, NULL, &f1);
	assert_same_flight(&f0, &f1);
	nutate_flight_clear(&f0);
	nutate_flight_clear(&f1);
	nutate_model_free(m);
}

static void test_model_set_vectors(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	nutate_error err = { 0 };
	double inertia[3];
	assert_int_equal(nutate_quantity_parse("8.0 70 64.1 slug*ft^2",
					       "slug*ft^2", inertia, 3, NULL,
					       &err), 0);
	assert_int_equal(nutate_model_set_real(m, "vehicle", "inertia", 1,
					       inertia[1], &err), 0);
	nutate_model_info info;
	nutate_model_info_get(m, &info);
	assert_true(same_bits(info.vehicle.inertia[1][1], inertia[1]));
	const char *const heavier[] = { "vehicle.inertia=8.0 70 64.1 slug*ft^2",
					NULL };
	assert_like_fresh(m, heavier);

	assert_int_equal(nutate_model_set_real(m, "initial", "body_rates", 0,
					       19.5, &err), 0);
	const char *const both[] = { "vehicle.inertia=8.0 70 64.1 slug*ft^2",
				     "initial.body_rates=19.5 0.005 -0.003 "
				     "rad/s", NULL };
	assert_like_fresh(m, both);

	/* No fourth component; a choice is no number. */
	assert_int_equal(nutate_model_set_real(m, "initial", "body_rates", 3,
					       1, &err), NT_EINVAL);
	assert_true(has(err.msg, "[initial] body_rates has 3 components"));
	assert_int_equal(nutate_model_set_real(m, "simulation", "integrator",
					       0, 1, &err), NT_EINVAL);
	/* A key the section lacks: the nearest suggested, as
	 * nutate_model_set does, else the keys it has; a plugin's name is
	 * no number, and is named so, not said to be missing. */
	assert_int_equal(nutate_model_set_real(m, "initial", "sped", 0, 1,
					       &err), NT_EINVAL);
	assert_string_equal(err.msg, "[initial] has no key 'sped'; did you "
				     "mean 'speed'?");
	assert_int_equal(nutate_model_set_real(m, "planet", "zzzzqq", 0, 1,
					       &err), NT_EINVAL);
	assert_true(has(err.msg, "[planet] has no key 'zzzzqq' (its keys: "));
	assert_true(has(err.msg, "radius"));
	assert_int_equal(nutate_model_set_real(m, "atmosphere", "plugin", 0, 1,
					       &err), NT_EINVAL);
	assert_string_equal(err.msg, "[atmosphere] plugin: another plugin "
				     "makes another model: set it in the "
				     "document and build a new model");
	assert_like_fresh(m, both);
	nutate_model_free(m);
}

/* A number refused after it was stored (by the section's or the
 * model's checks, not its range) leaves the document as it was, text
 * and places; a number set is in the provenance without the document
 * having been asked for. */
static void test_model_set_real_refused_doc(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	nutate_error err = { 0 };
	char *before = nutate_doc_text(nutate_model_doc(m));
	char *prov0 = nutate_model_provenance(m);
	assert_non_null(before);
	assert_non_null(prov0);
	assert_false(has(prov0, "override_"));
	/* the start below the stop altitude: the model's checks refuse it */
	assert_int_equal(nutate_model_set_real(m, "initial", "altitude", 0, 0,
					       &err), NT_EINVAL);
	/* a body that is no rigid body: the section's check, named by the
	 * -s of the value refused (not by the file's line of the old one) */
	assert_int_equal(nutate_model_set_real(m, "vehicle", "inertia", 2,
					       1000, &err), NT_EINVAL);
	assert_true(has(err.msg, "-s vehicle.inertia=") &&
		    has(err.msg, " 1000 kg*m^2: [vehicle] inertia"));
	/* a range: the value in SI with its unit, as a -s */
	assert_int_equal(nutate_model_set_real(m, "initial", "latitude", 0, 2,
					       &err), NT_EINVAL);
	assert_string_equal(err.msg, "-s initial.latitude=2 rad: [initial] "
				     "latitude = 2 rad: must be in [-90 deg, "
				     "90 deg]");
	nutate_real both[] = { { "initial", "speed", 0, 3000 },
			       { "vehicle", "inertia", 2, 1000 } };
	assert_int_equal(nutate_model_set_reals(m, both, 2, &err), NT_EINVAL);
	char *after = nutate_doc_text(nutate_model_doc(m));
	assert_string_equal(after, before);
	char where[256]; /* still the file's line (the file's path may hold
			  * "-s" itself: a checkout in a folder "x-s") */
	assert_true(strncmp(nutate_doc_where(nutate_model_doc(m), "initial",
					     "altitude", where, sizeof where),
			    "-s ", 3) != 0);
	assert_non_null(strstr(where, "steep-low.ini:"));
	char *prov1 = nutate_model_provenance(m);
	assert_false(has(prov1, "override_"));
	free(after), free(prov1);

	/* accepted: the provenance lists it, the document not read first */
	nutate_model_free(m);
	m = model_of(config("thesis/steep-low.ini"), NULL);
	assert_int_equal(nutate_model_set_real(m, "initial", "speed", 0, 3700,
					       &err), 0);
	char *prov2 = nutate_model_provenance(m);
	assert_true(has(prov2, "override_1 = initial.speed=3700 m/s"));
	free(prov2);
	free(before), free(prov0);
	nutate_model_free(m);
}

/* A value out of range fails and leaves the model as it was. */
static void test_model_set_out_of_range(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	nutate_flight f0, f1;
	fly_ok(m, NULL, &f0);
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_set(m, "initial", "flight_path_angle",
					  "-100 deg", &err), NT_EINVAL);
	assert_true(has(err.msg, "[initial] flight_path_angle = -100 deg: "
			"must be in [-90 deg, 90 deg]"));
	assert_string_equal(nutate_doc_get(nutate_model_doc(m), "initial",
					   "flight_path_angle", 0), "-75 deg");
	assert_int_equal(nutate_model_set_real(m, "initial",
					       "flight_path_angle", 0, -2, &err),
			 NT_EINVAL);
	assert_true(has(err.msg, "[initial] flight_path_angle"));
	assert_int_equal(nutate_model_set_real(m, "vehicle", "mass", 0, -1,
					       &err), NT_EINVAL);
	assert_true(has(err.msg, "[vehicle] mass"));
	assert_int_equal(nutate_model_set_real(m, "initial", "speed", 0, NAN,
					       &err), NT_EINVAL);
	assert_int_equal(nutate_model_set(m, "atmosphere", "density0",
					  "-1 kg/m^3", &err), NT_EINVAL);
	assert_true(has(err.msg, "[atmosphere] density0"));
	assert_int_equal(nutate_model_set(m, "atmosphere", "density0",
					  "1 ft", &err), NT_EINVAL);
	/* A matrix that is not positive definite: re-read [vehicle] fails. */
	assert_int_equal(nutate_model_set(m, "vehicle", "inertia_products",
					  "100 0 0 slug*ft^2", &err), NT_EINVAL);
	assert_true(has(err.msg, "positive definite"));
	assert_int_equal(nutate_doc_count(nutate_model_doc(m), "vehicle",
					  "inertia_products"), 0);
	fly_ok(m, NULL, &f1);
	assert_same_flight(&f0, &f1);
	nutate_flight_clear(&f0);
	nutate_flight_clear(&f1);
	nutate_model_free(m);

	/* A section the document lacks stays absent after a failure. */
	nutate_doc *doc = read_doc(config("thesis/steep-low.ini"));
	assert_int_equal(nutate_doc_remove(doc, "output", NULL), 3);
	m = new_model(doc);
	nutate_doc_free(doc);
	assert_int_equal(nutate_model_set(m, "output", "interval", "-1 s",
					  &err), NT_EINVAL);
	assert_true(has(err.msg, "[output] interval = -1 s"));
	assert_false(nutate_doc_has_section(nutate_model_doc(m), "output"));
	assert_int_equal(nutate_model_set(m, "output", "interval", "2 s",
					  &err), 0);
	assert_string_equal(nutate_doc_get(nutate_model_doc(m), "output",
					   "interval", 0), "2 s");
	nutate_model_free(m);
}

/* ---- the observer -------------------------------------------------------- */

typedef struct rows {
	double *v; /* n rows of ncols */
	size_t n, cap, ncols;
	char names[16][64]; /* the named rows (events), in order */
	double name_t[16];
	size_t n_named;
	double stop_after; /* values: fail past this time (0: never) */
} rows;

static int on_values(void *user, const double *v, size_t n,
		     nutate_error *err)
{
	rows *r = user;
	if (n != r->ncols) {
		snprintf(err->msg, sizeof err->msg, "%zu values, not %zu", n,
			 r->ncols);
		return 1;
	}
	if (r->n == r->cap) {
		r->cap = r->cap ? 2 * r->cap : 256;
		double *grown = realloc(r->v, r->cap * n * sizeof *r->v);
		if (!grown) {
			snprintf(err->msg, sizeof err->msg, "out of memory");
			return 1;
		}
		r->v = grown;
	}
	memcpy(r->v + r->n++ * n, v, n * sizeof *v);
	if (r->stop_after > 0 && v[0] > r->stop_after) {
		snprintf(err->msg, sizeof err->msg, "enough at t = %g s", v[0]);
		return 1;
	}
	return 0;
}

static int on_event(void *user, const nutate_event *row, nutate_error *err)
{
	rows *r = user;
	(void)err;
	if (row->name[0] && r->n_named < 16) {
		snprintf(r->names[r->n_named], sizeof r->names[0], "%s",
			 row->name);
		r->name_t[r->n_named++] = row->t;
	}
	return 0;
}

static size_t column(const char *name)
{
	size_t n;
	const nutate_column *c = nutate_columns(&n);
	for (size_t i = 0; i < n; i++)
		if (strcmp(c[i].name, name) == 0)
			return i;
	fail_msg("no column '%s'", name);
	return 0;
}

static double at(const rows *r, size_t row, const char *name)
{
	return r->v[row * r->ncols + column(name)];
}

static void test_columns(void **state)
{
	(void)state;
	size_t n = 0;
	const nutate_column *c = nutate_columns(&n);
	assert_true(n >= 30);
	assert_string_equal(c[0].name, "time");
	assert_string_equal(c[0].unit, "s");
	assert_string_equal(c[column("altitude")].unit, "m");
	for (size_t i = 0; i < n; i++) {
		assert_non_null(c[i].unit);
		assert_non_null(c[i].doc);
		for (size_t j = 0; j < i; j++)
			assert_string_not_equal(c[i].name, c[j].name);
	}
}

/* Rows at the model's interval: as many columns as declared, time
 * increasing, the last at the ground; nutate_event_values agrees. */
static void test_observer_values(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	rows r = { 0 };
	nutate_columns(&r.ncols);
	nutate_observer obs = { .values = on_values, .event = on_event,
				.user = &r };
	nutate_fly_options opt = { .observer = &obs };
	nutate_flight f, plain;
	fly_ok(m, &opt, &f);
	/* Watching changes nothing. */
	fly_ok(m, NULL, &plain);
	assert_same_flight(&f, &plain);

	assert_true(r.n > 40); /* about a row a second for 41 s, and events */
	assert_true(same_bits(at(&r, 0, "time"), 0));
	for (size_t i = 1; i < r.n; i++) {
		double dt = at(&r, i, "time") - at(&r, i - 1, "time");
		assert_true(dt >= 0);
		assert_true(dt > 0 || at(&r, i, "event") == 1 ||
			    at(&r, i - 1, "event") == 1);
	}
	size_t last = r.n - 1;
	nutate_model_info info;
	nutate_model_info_get(m, &info);
	assert_true(fabs(at(&r, last, "altitude") - info.stop_altitude) <=
		    1e-6 * FT);
	assert_true(same_bits(at(&r, last, "time"), f.impact.t));
	assert_true(same_bits(at(&r, last, "downrange"), f.impact.downrange));
	assert_true(at(&r, last, "event") == 1);
	assert_true(at(&r, last, "formulation") == 0);
	assert_true(same_bits(at(&r, last, "Px"), f.impact.state.P[0]));
	assert_true(same_bits(at(&r, last, "omega1"),
			      f.impact.state.omega[0]));

	/* The same numbers from the impact record. */
	double v[64];
	assert_true(r.ncols <= 64);
	nutate_event_values(m, &f.impact, v);
	assert_memory_equal(v, r.v + last * r.ncols, r.ncols * sizeof *v);

	/* Rows at least a second apart apart from events: [output]
	 * interval = 1 s, at the first step end at or after each. */
	size_t k = 0;
	for (size_t i = 0; i < r.n; i++) {
		if (at(&r, i, "event") == 1)
			continue;
		double t = at(&r, i, "time");
		assert_true(t >= (double)k - 1e-9);
		assert_true(t < (double)k + 1.0 / 16 + 1e-9);
		k++;
	}
	assert_int_equal(k, 41); /* 0 .. 40 s */

	/* The event callback: every event by name, the impact last. */
	assert_int_equal(r.n_named, f.n_events + 1);
	for (size_t i = 0; i < f.n_events; i++) {
		assert_string_equal(r.names[i], f.events[i].name);
		assert_true(same_bits(r.name_t[i], f.events[i].t));
	}
	assert_string_equal(r.names[f.n_events], f.impact.name);
	assert_string_equal(r.names[0], "turbulence");
	free(r.v);
	nutate_flight_clear(&f);
	nutate_flight_clear(&plain);
	nutate_model_free(m);
}

/* every_step: a row at every accepted step, and one per event. */
static void test_observer_every_step(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	rows r = { 0 };
	nutate_columns(&r.ncols);
	nutate_observer obs = { .values = on_values, .user = &r,
				.every_step = 1, .interval = 5 };
	nutate_fly_options opt = { .observer = &obs };
	nutate_flight f;
	fly_ok(m, &opt, &f);
	/* The initial row, one at every step's end but the last (which
	 * ends on the ground), every event and the impact. */
	assert_int_equal(r.n, 1 + (f.steps - 1) + f.n_events + 1);
	size_t events = 0;
	for (size_t i = 0; i < r.n; i++)
		events += at(&r, i, "event") == 1;
	assert_int_equal(events, f.n_events + 1);
	for (size_t i = 1; i < r.n; i++)
		assert_true(at(&r, i, "time") >= at(&r, i - 1, "time"));
	free(r.v);
	nutate_flight_clear(&f);
	nutate_model_free(m);
}

/* interval: the observer's, not the model's. */
static void test_observer_interval(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	rows r = { 0 };
	nutate_columns(&r.ncols);
	nutate_observer obs = { .values = on_values, .user = &r,
				.interval = 2.5 };
	nutate_fly_options opt = { .observer = &obs };
	nutate_flight f;
	fly_ok(m, &opt, &f);
	size_t k = 0;
	for (size_t i = 0; i < r.n; i++) {
		if (at(&r, i, "event") == 1)
			continue;
		double t = at(&r, i, "time");
		assert_true(t >= 2.5 * (double)k - 1e-9);
		assert_true(t < 2.5 * (double)k + 1.0 / 16 + 1e-9);
		k++;
	}
	assert_int_equal(k, 17); /* 0, 2.5, ... 40 s */
	assert_int_equal(r.n, k + f.n_events + 1);
	free(r.v);
	nutate_flight_clear(&f);
	nutate_model_free(m);
}

/* A section an application declared: the model keeps its text, which
 * nutate_model_set changes and nutate_model_set_real cannot. */
static void test_model_set_app_section(void **state)
{
	(void)state;
	static const nt_param params[] = {
		{ .key = "gain", .type = NT_P_REAL, .doc = "a gain" },
		{ .key = NULL }
	};
	const nutate_section_info app = { "myapp", params, "an application" };
	nutate_context *c = NULL;
	nutate_error err = { 0 };
	assert_int_equal(nutate_context_new(&c, NULL, &err), 0);
	/* the model's own sections are not an application's to declare:
	 * such a declaration did nothing */
	static const char *const own[] = { "initial", "atmosphere",
					   "formulation.fast", "formulation.*",
					   "atmosphere.*", "aero.base" };
	for (size_t i = 0; i < sizeof own / sizeof *own; i++) {
		const nutate_section_info mine = { own[i], params, "mine" };
		assert_int_equal(nutate_context_declare(c, &mine, &err),
				 NT_EINVAL);
		assert_true(has(err.msg, own[i]) &&
			    has(err.msg, "read by the model itself"));
	}
	assert_int_equal(nutate_declared_count(c), 0);
	assert_int_equal(nutate_context_declare(c, &app, &err), 0);
	nutate_doc *doc = read_doc(config("thesis/steep-low.ini"));
	assert_int_equal(nutate_doc_set(doc, "myapp", "gain", "1", &err), 0);
	nutate_model *m = NULL;
	assert_int_equal(nutate_model_new(&m, c, doc, &err), 0);
	assert_int_equal(nutate_model_set(m, "myapp", "gain", "2", &err), 0);
	assert_string_equal(nutate_doc_get(nutate_model_doc(m), "myapp", "gain",
					   0), "2");
	assert_int_equal(nutate_model_set_real(m, "myapp", "gain", 0, 3, &err),
			 NT_EINVAL);
	assert_false(has(err.msg, "did you mean [myapp]"));
	assert_true(has(err.msg, "[myapp] gain: the section is the "
			"application's"));
	assert_string_equal(nutate_doc_get(nutate_model_doc(m), "myapp", "gain",
					   0), "2");
	nutate_model_free(m);
	nutate_doc_free(doc);
	nutate_context_free(c);
}

/* A splitting integrator for a formulation without a free flow: the
 * message names the integrator's line, or the change that set it. */
static void test_integrator_formulation_where(void **state)
{
	(void)state;
	const char *path = config("thesis/steep-low.ini");
	char *text = slurp(path);
	char *split = replace(text, "integrator = rk4", "integrator = strang");
	nutate_doc *doc = parse("split.ini", split);
	nutate_model *m = NULL;
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_new(&m, ctx, doc, &err), NT_EINVAL);
	char want[64];
	snprintf(want, sizeof want, "split.ini:%d: [simulation] integrator = "
		 "strang: ", line_of(split, "integrator = strang"));
	assert_true(has(err.msg, want));
	m = model_of(path, NULL);
	assert_int_equal(nutate_model_set(m, "simulation", "integrator",
					  "strang", &err), NT_EINVAL);
	assert_true(has(err.msg, "-s simulation.integrator=strang: "
			"[simulation] integrator = strang: "));
	nutate_model_free(m);
	nutate_doc_free(doc);
	free(split);
	free(text);
}

/* An observer interval below 0, or NaN, is the caller's mistake: refused
 * before anything flies, not taken for the model's interval. */
static void test_observer_bad_interval(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	const double bad[] = { -1, NAN, -INFINITY };
	for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
		rows r = { 0 };
		nutate_columns(&r.ncols);
		nutate_observer obs = { .values = on_values, .user = &r,
					.interval = bad[i] };
		nutate_fly_options opt = { .observer = &obs };
		nutate_flight f;
		nutate_error err = { 0 };
		assert_int_equal(nutate_model_fly(m, &opt, &f, &err),
				 NT_EINVAL);
		assert_true(has(err.msg, "observer interval"));
		assert_true(has(err.msg, "expected 0"));
		assert_int_equal(r.n, 0);
		assert_false(f.has_final);
		nutate_flight_clear(&f);
	}
	nutate_model_free(m);
}

/* An interval far below the step, whose multiples a step passes by the
 * billion (1e-13 s against 1/16 s): a row at every step, for the
 * observer and for the files alike, found without counting them up. */
static void test_observer_tiny_interval(void **state)
{
	(void)state;
	const char *const set[] = { "output.interval=1e-13 s", NULL };
	nutate_model *m = model_of(config("thesis/steep-low.ini"), set);
	rows r = { 0 };
	nutate_columns(&r.ncols);
	nutate_observer obs = { .values = on_values, .user = &r,
				.interval = 1e-13 };
	char dir[512];
	snprintf(dir, sizeof dir, "%s/tiny-interval", tmp_root);
	nutate_fly_options opt = { .observer = &obs, .output_dir = dir };
	nutate_flight f;
	fly_ok(m, &opt, &f);
	assert_int_equal(r.n, 1 + (f.steps - 1) + f.n_events + 1);
	char path[600];
	snprintf(path, sizeof path, "%s/trajectory.csv", dir);
	char *csv = slurp(path);
	size_t lines = 0;
	for (const char *c = csv; *c; c++)
		lines += *c == '\n';
	assert_int_equal(lines, 1 + r.n); /* the header, then the rows */
	free(csv);
	free(r.v);
	nutate_flight_clear(&f);
	nutate_model_free(m);
}

/* skip_events: the same flight, the impact and the final state bit for
 * bit, without the located events' records; an observer taking rows
 * keeps them (its rows hold them). */
static void test_skip_events(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("splitting/strang-steep-low.ini"),
				   NULL);
	nutate_flight all, lean, watched;
	fly_ok(m, NULL, &all);
	assert_true(all.n_events >= 3); /* bands and the turbulence */
	nutate_fly_options skip = { .skip_events = 1 };
	fly_ok(m, &skip, &lean);
	assert_int_equal(lean.n_events, 0);
	assert_null(nutate_flight_event(&lean, "turbulence"));
	assert_memory_equal(&lean.impact, &all.impact, sizeof all.impact);
	assert_memory_equal(&lean.final, &all.final, sizeof all.final);
	assert_int_equal(lean.rhs_evaluations, all.rhs_evaluations);
	assert_int_equal(lean.steps, all.steps);
	rows r = { 0 };
	nutate_columns(&r.ncols);
	nutate_observer obs = { .values = on_values, .user = &r };
	nutate_fly_options both = { .observer = &obs, .skip_events = 1 };
	fly_ok(m, &both, &watched);
	assert_int_equal(watched.n_events, all.n_events);
	free(r.v);
	nutate_flight_clear(&all);
	nutate_flight_clear(&lean);
	nutate_flight_clear(&watched);
	nutate_model_free(m);
}

/* A callback that says stop: the flight fails with its message. */
static void test_observer_stops(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	rows r = { .stop_after = 10 };
	nutate_columns(&r.ncols);
	nutate_observer obs = { .values = on_values, .user = &r };
	nutate_fly_options opt = { .observer = &obs };
	nutate_flight f;
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_fly(m, &opt, &f, &err), 1);
	assert_int_equal(f.status, NUTATE_FAILED);
	assert_true(has(f.message, "enough at t = 11 s"));
	assert_false(f.impacted);
	assert_true(f.has_final);
	assert_true(fabs(f.final.t - 11) < 0.1);
	assert_int_equal(r.n, 12); /* 0 .. 11 s */
	/* The model flies on afterwards. */
	nutate_flight g;
	fly_ok(m, NULL, &g);
	free(r.v);
	nutate_flight_clear(&f);
	nutate_flight_clear(&g);
	nutate_model_free(m);
}

static int stop_silently(void *user, const nutate_event *row,
			 nutate_error *err)
{
	(void)user, (void)err;
	return row->t >= 2 ? 7 : 0;
}

/* A callback that says stop and writes no message: the flight says which
 * callback stopped it, and with what. */
static void test_observer_stops_silently(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	nutate_observer obs = { .event = stop_silently };
	nutate_fly_options opt = { .observer = &obs };
	nutate_flight f;
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_fly(m, &opt, &f, &err), 1);
	assert_int_equal(f.status, NUTATE_FAILED);
	assert_true(has(f.message, "the observer's event callback returned 7 "
			"and no message"));
	nutate_flight_clear(&f);
	nutate_model_free(m);
}

/* The stop flag: interrupted. */
static void test_stop_flag(void **state)
{
	(void)state;
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	volatile sig_atomic_t stop = 1;
	nutate_fly_options opt = { .stop = &stop };
	nutate_flight f;
	assert_int_equal(nutate_model_fly(m, &opt, &f, NULL), 1);
	assert_int_equal(f.status, NUTATE_INTERRUPTED);
	assert_true(has(f.message, "interrupted"));
	nutate_flight_clear(&f);
	nutate_model_free(m);
}

/* ---- threads ------------------------------------------------------------- */

typedef struct job {
	const char *config;
	double speed_fps;
	nutate_flight f;
	int rc;
	nutate_error err;
} job;

/* One model of its own from the shared context, flown. */
static void *run_job(void *arg)
{
	job *j = arg;
	char value[64];
	snprintf(value, sizeof value, "%.1f ft/s", j->speed_fps);
	nutate_doc *doc = NULL;
	nutate_model *m = NULL;
	j->rc = nutate_doc_read(&doc, j->config, &j->err);
	if (j->rc == 0)
		j->rc = nutate_doc_set(doc, "initial", "speed", value, &j->err);
	if (j->rc == 0)
		j->rc = nutate_model_new(&m, ctx, doc, &j->err);
	nutate_doc_free(doc);
	/* Fly twice: the model's second flight starts afresh too. */
	for (int k = 0; j->rc == 0 && k < 2; k++) {
		if (k)
			nutate_flight_clear(&j->f);
		j->rc = nutate_model_fly(m, NULL, &j->f, &j->err);
	}
	nutate_model_free(m);
	return NULL;
}

static void test_threads(void **state)
{
	(void)state;
	enum { N = 4 };
	job par[N], seq[N];
	pthread_t th[N];
	char path[1024];
	snprintf(path, sizeof path, "%s", config("thesis/steep-low.ini"));
	for (int i = 0; i < N; i++) {
		par[i] = (job){ .config = path, .speed_fps = 11800 + 150 * i };
		seq[i] = par[i];
	}
	for (int i = 0; i < N; i++)
		assert_int_equal(pthread_create(&th[i], NULL, run_job, &par[i]),
				 0);
	for (int i = 0; i < N; i++)
		assert_int_equal(pthread_join(th[i], NULL), 0);
	for (int i = 0; i < N; i++)
		run_job(&seq[i]);
	for (int i = 0; i < N; i++) {
		if (par[i].rc || seq[i].rc)
			fail_msg("%s %s", par[i].err.msg, seq[i].err.msg);
		assert_int_equal(par[i].f.status, NUTATE_COMPLETED);
		assert_same_flight(&par[i].f, &seq[i].f);
		if (i)
			assert_false(same_bits(par[i].f.impact.t,
					       par[i - 1].f.impact.t));
	}
	for (int i = 0; i < N; i++) {
		nutate_flight_clear(&par[i].f);
		nutate_flight_clear(&seq[i].f);
	}
}

/* ---- files --------------------------------------------------------------- */

/* The file's lines without those starting with a prefix of skip[]. */
static char *lines_without(const char *path, const char *const *skip)
{
	char *text = slurp(path);
	if (!text)
		fail_msg("cannot read %s", path);
	char *out = malloc(strlen(text) + 1), *o = out;
	assert_non_null(out);
	for (char *line = text; *line;) {
		char *end = strchr(line, '\n');
		size_t len = end ? (size_t)(end - line + 1) : strlen(line);
		int keep = 1;
		for (size_t i = 0; skip[i]; i++)
			keep &= strncmp(line, skip[i], strlen(skip[i])) != 0;
		if (keep) {
			memcpy(o, line, len);
			o += len;
		}
		line += len;
	}
	*o = '\0';
	free(text);
	return out;
}

static void assert_same_file(const char *dir_a, const char *dir_b,
			     const char *name)
{
	/* the times of the run, its date, and the values set on top of the
	 * config (the program's -o is one, the library's output_dir not) */
	static const char *const skip[] = { "wall_time =", "cpu_time =",
					    "date =", "override_", NULL };
	static const char *const none[] = { NULL };
	int summary = strcmp(name, "summary.ini") == 0;
	char a[1024], b[1024];
	snprintf(a, sizeof a, "%s/%s", dir_a, name);
	snprintf(b, sizeof b, "%s/%s", dir_b, name);
	char *ta = lines_without(a, summary ? skip : none);
	char *tb = lines_without(b, summary ? skip : none);
	assert_true(strlen(ta) > 100);
	assert_string_equal(ta, tb);
	free(ta);
	free(tb);
}

/* Run the nutate program (NUTATE_PROGRAM) with args; its exit status. */
static int run_program(const char *args)
{
	const char *prog = getenv("NUTATE_PROGRAM");
	assert_non_null(prog);
	char cmd[4096];
	snprintf(cmd, sizeof cmd, "'%s' %s >/dev/null 2>&1", prog, args);
	int st = system(cmd);
	return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* An empty output directory names none: refused, saying so.  A
 * directory refused is named as the config's key only when it is the
 * model's [output] directory; the caller's own output_dir is named as
 * the output directory. */
static void test_fly_empty_output_dir(void **state)
{
	(void)state;
	/* Directories that cannot be made: below a regular file. */
	char model_dir[600], own_dir[600], set_dir[700];
	snprintf(model_dir, sizeof model_dir, "%s/out",
		 config("thesis/steep-low.ini"));
	snprintf(own_dir, sizeof own_dir, "%s/mine",
		 config("thesis/steep-low.ini"));
	snprintf(set_dir, sizeof set_dir, "output.directory=%s", model_dir);
	const char *const set[] = { set_dir, NULL };
	nutate_model *m = model_of(config("thesis/steep-low.ini"), set);
	nutate_fly_options opt = { .output_dir = "" };
	nutate_flight f;
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_fly(m, &opt, &f, &err), NT_EINVAL);
	assert_true(has(err.msg, "output directory is empty"));
	assert_false(has(err.msg, "[output]"));
	assert_false(f.has_final);
	nutate_flight_clear(&f);
	opt.output_dir = own_dir;
	assert_int_equal(nutate_model_fly(m, &opt, &f, &err), NT_EINVAL);
	assert_true(has(err.msg, "output directory '"));
	assert_true(has(err.msg, "/mine': cannot create: "));
	assert_false(has(err.msg, "[output]"));
	nutate_flight_clear(&f);
	nutate_model_info info;
	nutate_model_info_get(m, &info);
	opt.output_dir = info.output_dir;
	assert_int_equal(nutate_model_fly(m, &opt, &f, &err), NT_EINVAL);
	assert_true(has(err.msg, "[output] directory '"));
	assert_true(has(err.msg, "/out': cannot create: "));
	nutate_flight_clear(&f);
	nutate_model_free(m);
}

/* Removes the files nutate_output_file lists from dir, then dir: 0 when
 * that emptied it (nothing the flight left is missing from the list);
 * *which gets the bits of the listed files that were there. */
static int clear_output_dir(const char *dir, unsigned *which)
{
	char path[700];
	const char *name;
	*which = 0;
	for (size_t i = 0; (name = nutate_output_file(i)); i++) {
		snprintf(path, sizeof path, "%s/%s", dir, name);
		if (unlink(path) == 0)
			*which |= 1u << i;
	}
	return rmdir(dir);
}

/* The files a flight leaves in its output directory, completed (the
 * results and the lock) or failed (its partial trajectory), are all
 * those nutate_output_file lists, as `nutate mc --force` removes a
 * replaced campaign's kept runs by it. */
static void test_output_files(void **state)
{
	(void)state;
	static const char *const files[] = { "trajectory.csv",
		"trajectory.partial.csv", "summary.ini", "summary.ini.tmp",
		".nutate.lock" };
	for (size_t i = 0; i < 5; i++)
		assert_string_equal(nutate_output_file(i), files[i]);
	assert_null(nutate_output_file(5));
	assert_null(nutate_output_file((size_t)-1));

	char dir[512];
	unsigned which;
	snprintf(dir, sizeof dir, "%s/output-files-ok", tmp_root);
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	nutate_fly_options opt = { .output_dir = dir };
	nutate_flight f;
	fly_ok(m, &opt, &f);
	nutate_flight_clear(&f);
	nutate_model_free(m);
	assert_int_equal(clear_output_dir(dir, &which), 0);
	assert_int_equal(which, 1u << 0 | 1u << 2 | 1u << 4);

	const char *const set[] = { "simulation.max_time=1 s", NULL };
	m = model_of(config("thesis/steep-low.ini"), set);
	snprintf(dir, sizeof dir, "%s/output-files-failed", tmp_root);
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_fly(m, &opt, &f, &err), 1);
	assert_int_equal(f.status, NUTATE_FAILED);
	nutate_flight_clear(&f);
	nutate_model_free(m);
	assert_int_equal(clear_output_dir(dir, &which), 0);
	assert_int_equal(which, 1u << 1 | 1u << 2 | 1u << 4);
}

/* The descriptors open without close-on-exec (fd 0 to 2 aside): what a
 * program started now would be handed.  *n gets how many, names their
 * files. */
static void inherited_fds(int *n, char *names, size_t len)
{
	*n = 0;
	names[0] = '\0';
	for (int fd = 3; fd < 1024; fd++) {
		int flags = fcntl(fd, F_GETFD);
		if (flags < 0 || (flags & FD_CLOEXEC))
			continue;
		char link[64], target[256] = "";
		snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
		ssize_t k = readlink(link, target, sizeof target - 1);
		target[k > 0 ? k : 0] = '\0';
		(*n)++;
		size_t used = strlen(names);
		snprintf(names + used, len - used, " %d=%s", fd, target);
	}
}

typedef struct fds_seen {
	int before, during;
	char names[1024];
} fds_seen;

static int on_row_fds(void *user, const nutate_event *row, nutate_error *err)
{
	(void)row, (void)err;
	fds_seen *s = user;
	if (s->during < 0) /* the first row: the flight's files are open */
		inherited_fds(&s->during, s->names, sizeof s->names);
	return 0;
}

/* A flight's files (its trajectory and lock) are not handed to a
 * program the caller starts while it flies (from an observer, another
 * thread): the library opens them close-on-exec. */
static void test_flight_files_close_on_exec(void **state)
{
	(void)state;
	char dir[512], names[1024];
	fds_seen s = { .during = -1 };
	inherited_fds(&s.before, names, sizeof names);
	snprintf(dir, sizeof dir, "%s/close-on-exec", tmp_root);
	nutate_model *m = model_of(config("thesis/steep-low.ini"), NULL);
	nutate_observer obs = { .event = on_row_fds, .user = &s };
	nutate_fly_options opt = { .observer = &obs, .output_dir = dir };
	nutate_flight f;
	fly_ok(m, &opt, &f);
	nutate_flight_clear(&f);
	nutate_model_free(m);
	if (s.during != s.before)
		fail_msg("a flight holds %d descriptors a child would inherit "
			 "(%d before it):%s", s.during, s.before, s.names);
	unsigned which;
	assert_int_equal(clear_output_dir(dir, &which), 0);
}

/* output_dir: the files `nutate run` writes, byte for byte but for the
 * times of the run. */
static void test_fly_output_dir(void **state)
{
	(void)state;
	const char *path = config("thesis/steep-low.ini");
	char lib[512], cli[512], args[2048];
	snprintf(lib, sizeof lib, "%s/lib/deeper", tmp_root);
	snprintf(cli, sizeof cli, "%s/cli", tmp_root);
	snprintf(args, sizeof args, "run '%s' -o '%s'", path, cli);
	assert_int_equal(run_program(args), 0);

	nutate_model *m = model_of(path, NULL);
	nutate_flight f, plain;
	nutate_fly_options opt = { .output_dir = lib };
	fly_ok(m, &opt, &f);
	assert_same_file(lib, cli, "trajectory.csv");
	assert_same_file(lib, cli, "summary.ini");
	/* Writing changes nothing of the flight. */
	fly_ok(m, NULL, &plain);
	assert_same_flight(&f, &plain);
	nutate_flight_clear(&f);

	/* Flown again into the same directory: the same files. */
	snprintf(args, sizeof args, "%s/lib/again", tmp_root);
	opt.output_dir = args;
	fly_ok(m, &opt, &f);
	assert_same_file(lib, args, "trajectory.csv");
	assert_same_file(lib, args, "summary.ini");
	nutate_flight_clear(&f);

	/* Watched meanwhile at another cadence: the files are still those
	 * of the model's [output] interval, and the observer gets its own
	 * rows. */
	rows r = { 0 };
	nutate_columns(&r.ncols);
	nutate_observer obs = { .values = on_values, .user = &r,
				.every_step = 1 };
	opt.observer = &obs;
	fly_ok(m, &opt, &f);
	assert_same_file(lib, args, "trajectory.csv");
	assert_same_file(lib, args, "summary.ini");
	assert_int_equal(r.n, f.steps + f.n_events + 1);
	nutate_flight_clear(&f);
	r.n = 0;
	obs = (nutate_observer){ .values = on_values, .user = &r,
				 .interval = 5 };
	fly_ok(m, &opt, &f);
	assert_same_file(lib, args, "trajectory.csv");
	assert_int_equal(r.n, 9 + f.n_events + 1); /* 0, 5, ... 40 s */
	for (size_t i = 0; i < r.n; i++)
		assert_true(at(&r, i, "event") == 1 ||
			    fmod(at(&r, i, "time"), 5) < 1.0 / 16);
	free(r.v);
	opt.observer = NULL;
	nutate_flight_clear(&f);

	/* A directory that cannot be made: NT_EINVAL, nothing flown. */
	snprintf(args, sizeof args, "%s/cli/trajectory.csv/x", tmp_root);
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_fly(m, &opt, &f, &err), NT_EINVAL);
	assert_true(err.msg[0] != '\0');
	assert_int_equal(f.steps, 0);
	nutate_flight_clear(&f);
	nutate_flight_clear(&plain);
	nutate_model_free(m);
}

/* ---- the library never prints -------------------------------------------- */

typedef struct log_record {
	int count, info, rereferenced;
	char plugin[64];
} log_record;

static void on_log(void *user, int level, const char *plugin,
		   const char *message)
{
	log_record *l = user;
	l->count++;
	l->info += level == NT_LOG_INFO;
	if (strstr(message, "re-referenced")) {
		l->rereferenced++;
		snprintf(l->plugin, sizeof l->plugin, "%s", plugin);
	}
}

/* stdout and stderr into a file from here to quiet_end(). */
static void quiet_begin(int saved[2], const char *path)
{
	fflush(stdout);
	fflush(stderr);
	int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
	assert_true(fd >= 0);
	saved[0] = dup(1);
	saved[1] = dup(2);
	assert_true(saved[0] >= 0 && saved[1] >= 0);
	dup2(fd, 1);
	dup2(fd, 2);
	close(fd);
}

/* Back to the terminal; how many bytes were written meanwhile. */
static long quiet_end(int saved[2], const char *path)
{
	fflush(stdout);
	fflush(stderr);
	dup2(saved[0], 1);
	dup2(saved[1], 2);
	close(saved[0]);
	close(saved[1]);
	struct stat st;
	assert_int_equal(stat(path, &st), 0);
	return (long)st.st_size;
}

/* The vertical dive in angular-momentum re-references its attitude and
 * says so at INFO, and a few things fail: all of it through the log
 * callback, if any, never on stdout or stderr. */
static int fly_noisy(nutate_context *c, const char *path, nutate_flight *f)
{
	nutate_doc *doc = NULL, *missing = NULL;
	nutate_model *m = NULL, *bad = NULL;
	nutate_error err;
	if (nutate_doc_read(&doc, path, &err) ||
	    nutate_doc_set(doc, "initial", "flight_path_angle", "-90 deg",
			   &err) ||
	    nutate_model_new(&m, c, doc, &err) ||
	    nutate_model_fly(m, NULL, f, &err)) {
		nutate_model_free(m);
		nutate_doc_free(doc);
		return 1;
	}
	/* Failures too: a bad value, a plugin that is not there, a file
	 * that is not there. */
	int rc = nutate_model_set(m, "initial", "speed", "1 ft", &err) == 0;
	rc |= nutate_doc_set(doc, "atmosphere", "plugin", "nope", &err) != 0;
	rc |= nutate_model_new(&bad, c, doc, &err) == 0;
	rc |= nutate_doc_read(&missing, "/no/such.ini", &err) == 0;
	nutate_model_free(bad);
	nutate_model_free(m);
	nutate_doc_free(doc);
	return rc;
}

/* The units known by name: each parses as itself, with the dimension and
 * size the table of the config reference shows, and the unknown-unit
 * message lists the same names in the same order. */
static void test_unit_names(void **state)
{
	(void)state;
	nutate_error err;
	char listed[2048] = "", dim[64];
	size_t n = 0;
	for (const char *u; (u = nutate_unit_name(n)); n++) {
		double f = 0;
		assert_int_equal(nutate_unit_factor(u, &f, &err), 0);
		assert_true(f > 0);
		assert_non_null(nutate_unit_dimension(u, dim, sizeof dim));
		snprintf(listed + strlen(listed), sizeof listed - strlen(listed),
			 "%s%s", n ? ", " : "(known: ", u);
	}
	assert_true(n > 30);
	assert_null(nutate_unit_name(n));
	assert_string_equal(nutate_unit_name(0), "m");
	double f;
	assert_int_not_equal(nutate_unit_factor("furlong", &f, &err), 0);
	assert_true(has(err.msg, listed));
}

static void test_never_prints(void **state)
{
	(void)state;
	char path[512];
	snprintf(path, sizeof path, "%s/printed", tmp_root);
	int saved[2];
	const char *dive = config("formulations/angular-momentum-steep-low.ini");

	/* With a callback: the message reaches it, and nothing else. */
	log_record l = { 0 };
	nutate_context_options opt = { .log = on_log, .log_user = &l };
	nutate_context *c = NULL;
	nutate_flight f = { 0 };
	quiet_begin(saved, path);
	int rc = nutate_context_new(&c, &opt, NULL);
	int flown = rc ? 1 : fly_noisy(c, dive, &f);
	long printed = quiet_end(saved, path);
	assert_int_equal(rc, 0);
	assert_int_equal(flown, 0);
	assert_int_equal(printed, 0);
	assert_int_equal(f.status, NUTATE_COMPLETED);
	assert_true(l.rereferenced > 0);
	assert_true(l.info >= l.rereferenced);
	assert_string_equal(l.plugin, "angular-momentum");
	nutate_flight_clear(&f);
	nutate_context_free(c);

	/* Without one: dropped, still nothing printed. */
	quiet_begin(saved, path);
	rc = nutate_context_new(&c, NULL, NULL);
	flown = rc ? 1 : fly_noisy(c, dive, &f);
	printed = quiet_end(saved, path);
	assert_int_equal(rc, 0);
	assert_int_equal(flown, 0);
	assert_int_equal(printed, 0);
	assert_int_equal(f.status, NUTATE_COMPLETED);
	nutate_flight_clear(&f);
	nutate_context_free(c);
}

/* ---- main ---------------------------------------------------------------- */

static int setup(void **state)
{
	(void)state;
	snprintf(tmp_root, sizeof tmp_root, "/tmp/nutate-test-api-XXXXXX");
	if (!mkdtemp(tmp_root))
		return -1;
	nutate_error err = { 0 };
	if (nutate_context_new(&ctx, NULL, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return -1;
	}
	return 0;
}

static int teardown(void **state)
{
	(void)state;
	nutate_context_free(ctx);
	char cmd[512];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp_root);
	return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_version),
		cmocka_unit_test(test_unit_of_a_plain_number),
		cmocka_unit_test(test_context_plugins),
		cmocka_unit_test(test_context_own_path),
		cmocka_unit_test(test_context_broken_named),
		cmocka_unit_test(test_plugin_file),
		cmocka_unit_test(test_section_plugin),
		cmocka_unit_test(test_lifecycle),
		cmocka_unit_test(test_doc_read),
		cmocka_unit_test(test_doc_edit),
		cmocka_unit_test(test_doc_bad_assignment),
		cmocka_unit_test(test_doc_assign_at),
		cmocka_unit_test(test_doc_overlay_copy),
		cmocka_unit_test(test_provenance_removed),
		cmocka_unit_test(test_doc_overlay_self),
		cmocka_unit_test(test_null_arguments),
		cmocka_unit_test(test_text_fit),
		cmocka_unit_test(test_did_you_mean),
		cmocka_unit_test(test_doc_errors),
		cmocka_unit_test(test_doc_check),
		cmocka_unit_test(test_model_set_speed),
		cmocka_unit_test(test_model_set_real_then_text),
		cmocka_unit_test(test_model_set_plugin_section),
		cmocka_unit_test(test_model_set_vectors),
		cmocka_unit_test(test_model_set_out_of_range),
		cmocka_unit_test(test_model_set_real_refused_doc),
		cmocka_unit_test(test_columns),
		cmocka_unit_test(test_observer_values),
		cmocka_unit_test(test_observer_every_step),
		cmocka_unit_test(test_observer_interval),
		cmocka_unit_test(test_observer_tiny_interval),
		cmocka_unit_test(test_observer_bad_interval),
		cmocka_unit_test(test_integrator_formulation_where),
		cmocka_unit_test(test_model_set_app_section),
		cmocka_unit_test(test_skip_events),
		cmocka_unit_test(test_observer_stops),
		cmocka_unit_test(test_observer_stops_silently),
		cmocka_unit_test(test_stop_flag),
		cmocka_unit_test(test_threads),
		cmocka_unit_test(test_fly_output_dir),
		cmocka_unit_test(test_output_files),
		cmocka_unit_test(test_flight_files_close_on_exec),
		cmocka_unit_test(test_fly_empty_output_dir),
		cmocka_unit_test(test_unit_names),
		cmocka_unit_test(test_never_prints),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
