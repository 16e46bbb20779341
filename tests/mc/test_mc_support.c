/* test_mc_support.c - what nutate.h offers an application that flies one
 * model many times (core/lib/api/mc_support.c): nutate_model_set_reals
 * flies exactly as a model built from the same values written as text
 * overrides, and leaves the model unchanged when it refuses a value;
 * nutate_model_context gives the model's context back; and
 * nutate_model_initial_state is where [initial] puts the body. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/nutate.h"

static char config[1024];
static nutate_context *ctx;

static int setup(void **state)
{
	(void)state;
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	snprintf(config, sizeof config, "%s/configs/mc/steep-low.ini",
		 root ? root : ".");
	nutate_error err = { 0 };
	return nutate_context_new(&ctx, NULL, &err);
}

static int teardown(void **state)
{
	(void)state;
	nutate_context_free(ctx);
	return 0;
}

/* The model of the config with the overrides ov[0..n), as text. */
static nutate_model *model_with(const char *const *ov, size_t n)
{
	nutate_doc *doc;
	nutate_model *m;
	nutate_error err = { 0 };
	assert_int_equal(nutate_doc_read(&doc, config, &err), 0);
	/* [dispersion] is the application's: not declared here */
	nutate_doc_remove(doc, "dispersion", NULL);
	for (size_t i = 0; i < n; i++)
		assert_int_equal(nutate_doc_assign(doc, ov[i], &err), 0);
	if (nutate_model_new(&m, ctx, doc, &err))
		fail_msg("%s", err.msg);
	nutate_doc_free(doc);
	return m;
}

/* The impact of a flight of m. */
static nutate_event impact_of(nutate_model *m)
{
	nutate_flight f;
	nutate_error err = { 0 };
	assert_int_equal(nutate_model_fly(m, NULL, &f, &err), 0);
	assert_true(f.impacted);
	nutate_event e = f.impact;
	nutate_flight_clear(&f);
	return e;
}

static void assert_same_impact(const nutate_event *a, const nutate_event *b)
{
	assert_memory_equal(&a->state, &b->state, sizeof a->state);
	assert_true(a->t == b->t);
}

static const char *const text[] = {
	"initial.speed=12011.25 ft/s",
	"initial.body_rates=20.5 0.005 -0.003 rad/s",
	"vehicle.mass=49.5 slug",
	"atmosphere.density0=2.6e-6 slug/ft^3",
};

static void test_set_reals_as_text(void **state)
{
	(void)state;
	/* The numbers as the config's reader makes them: value times the
	 * unit's factor. */
	nutate_error err = { 0 };
	double f_ft, f_slug, f_rho;
	assert_int_equal(nutate_unit_factor("ft/s", &f_ft, &err), 0);
	assert_int_equal(nutate_unit_factor("slug", &f_slug, &err), 0);
	assert_int_equal(nutate_unit_factor("slug/ft^3", &f_rho, &err), 0);
	nutate_real v[] = {
		{ "initial", "speed", 0, 12011.25 * f_ft },
		{ "initial", "body_rates", 0, 20.5 },
		{ "vehicle", "mass", 0, 49.5 * f_slug },
		{ "atmosphere", "density0", 0, 2.6e-6 * f_rho },
	};
	nutate_model *by_text = model_with(text, 4);
	nutate_model *m = model_with(NULL, 0);
	nutate_event nominal = impact_of(m);
	assert_int_equal(nutate_model_set_reals(m, v, 4, &err), 0);
	nutate_event a = impact_of(m), b = impact_of(by_text);
	assert_same_impact(&a, &b);
	assert_true(a.t != nominal.t);
	/* The same in any order, and again: no run depends on the last. */
	nutate_real r[4] = { v[3], v[1], v[0], v[2] };
	assert_int_equal(nutate_model_set_reals(m, r, 4, &err), 0);
	a = impact_of(m);
	assert_same_impact(&a, &b);
	nutate_model_free(by_text);
	nutate_model_free(m);
}

/* A new mass alone re-creates no plugin that promises to keep nothing of
 * it (NT_PLUGIN_NO_HOST_MASS: thesis-cone, the formulations); the
 * flights must still be those of models built with the same values as
 * text, also when a spared plugin's own section changes with the mass,
 * and when the geometry those plugins keep changes next. */
static void test_set_reals_mass_only(void **state)
{
	(void)state;
	nutate_error err = { 0 };
	double f_slug, f_ft;
	assert_int_equal(nutate_unit_factor("slug", &f_slug, &err), 0);
	assert_int_equal(nutate_unit_factor("ft", &f_ft, &err), 0);
	nutate_model *m = model_with(NULL, 0);
	struct {
		nutate_real v[2];
		size_t n;
		const char *text[3];
		size_t n_text;
	} steps[] = {
		{ { { "vehicle", "mass", 0, 49.5 * f_slug } }, 1,
		  { "vehicle.mass=49.5 slug" }, 1 },
		{ { { "vehicle", "mass", 0, 50.5 * f_slug },
		    { "aero", "turbulence_factor", 0, 4 } }, 2,
		  { "vehicle.mass=50.5 slug", "aero.turbulence_factor=4" }, 2 },
		{ { { "vehicle", "length", 0, 7 * f_ft } }, 1,
		  { "vehicle.mass=50.5 slug", "aero.turbulence_factor=4",
		    "vehicle.length=7 ft" }, 3 },
	};
	nutate_event last = impact_of(m);
	for (size_t k = 0; k < sizeof steps / sizeof steps[0]; k++) {
		assert_int_equal(nutate_model_set_reals(m, steps[k].v,
							steps[k].n, &err), 0);
		nutate_model *by_text = model_with(steps[k].text,
						   steps[k].n_text);
		nutate_event a = impact_of(m), b = impact_of(by_text);
		assert_same_impact(&a, &b);
		assert_true(a.t != last.t); /* each step changed the flight */
		last = a;
		nutate_model_free(by_text);
	}
	nutate_model_free(m);
}

static void test_set_reals_refused(void **state)
{
	(void)state;
	nutate_model *m = model_with(NULL, 0);
	nutate_event before = impact_of(m);
	nutate_error err = { 0 };
	/* A good value, then one out of range: nothing changes. */
	nutate_real v[] = { { "initial", "speed", 0, 3700 },
			    { "vehicle", "mass", 0, -1 } };
	assert_int_not_equal(nutate_model_set_reals(m, v, 2, &err), 0);
	assert_non_null(strstr(err.msg, "[vehicle] mass"));
	nutate_event after = impact_of(m);
	assert_same_impact(&before, &after);
	/* Each value in range, but the section refuses them together (an
	 * indefinite inertia matrix) after [initial] took its new speed. */
	double f_i;
	assert_int_equal(nutate_unit_factor("slug*ft^2", &f_i, &err), 0);
	nutate_real w[] = { { "initial", "speed", 0, 3700 },
			    { "atmosphere", "density0", 0, 1e-3 },
			    { "vehicle", "inertia_products", 0, 100 * f_i } };
	assert_int_not_equal(nutate_model_set_reals(m, w, 3, &err), 0);
	assert_non_null(strstr(err.msg, "positive definite"));
	after = impact_of(m);
	assert_same_impact(&before, &after);
	/* An unknown key. */
	nutate_real u[] = { { "atmosphere", "density0", 0, 1e-3 },
			    { "initial", "no_such_key", 0, 1 } };
	assert_int_not_equal(nutate_model_set_reals(m, u, 2, &err), 0);
	assert_non_null(strstr(err.msg, "no_such_key"));
	after = impact_of(m);
	assert_same_impact(&before, &after);
	nutate_real x[] = { { "nowhere", "speed", 0, 1 } };
	assert_int_not_equal(nutate_model_set_reals(m, x, 1, &err), 0);
	assert_non_null(strstr(err.msg, "[nowhere]"));
	nutate_model_free(m);
}

static void test_context_and_initial_state(void **state)
{
	(void)state;
	nutate_model *m = model_with(NULL, 0);
	assert_ptr_equal(nutate_model_context(m), ctx);
	nutate_model_info info;
	nutate_model_info_get(m, &info);
	nt_canonical c;
	nutate_model_initial_state(m, &c);
	/* 500,000 ft over latitude 0, longitude 0 of a sphere; 12,000 ft/s
	 * at -75 deg, north. */
	double r = 500000 * 0.3048 + info.planet.radius;
	assert_true(fabs(c.P[0] - r) < 1e-6 && c.P[1] == 0 && c.P[2] == 0);
	const double w = info.planet.rotation_rate;
	double v[3] = { c.V[0] + w * c.P[1], c.V[1] - w * c.P[0], c.V[2] };
	double speed = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
	assert_true(fabs(speed - 12000 * 0.3048) < 1e-9);
	/* north is +z, down is -x at latitude 0, longitude 0 */
	assert_true(fabs(atan2(-v[0], v[2]) - 75 * M_PI / 180) < 1e-12);
	nutate_model_free(m);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_set_reals_as_text),
		cmocka_unit_test(test_set_reals_mass_only),
		cmocka_unit_test(test_set_reals_refused),
		cmocka_unit_test(test_context_and_initial_state),
	};
	return cmocka_run_group_tests(tests, setup, teardown);
}
