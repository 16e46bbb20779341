/* test_perturbed.c - the perturbed atmosphere plugin seen through the ABI
 * only, built on a plain base by a fake host (ABI 1.4 composition).
 *
 * Usage: test_perturbed PATH/perturbed.so
 * The base is this test's own: density 1 kg/m^3, 288 K, still air.  The
 * checks: seed 0 is the base bit for bit; over 2000 seeds the density's
 * relative perturbation has the declared standard deviation (and the one
 * interpolated between the table's points), its correlation between two
 * altitudes is exp(-distance / correlation_length), the wind's likewise;
 * a seed gives the same profile twice; a table whose altitudes do not
 * increase, and a host without get_plugin, are refused with a reason,
 * the point refused named to the host (ABI 1.11: refuse_key), and to a
 * host of 1.10, which has no refuse_key, not. */
#include <dlfcn.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "nutate/plugin.h"

static const char *plugin_file;

/* ---- the base: this test's ------------------------------------------------ */

static int base_eval(const nt_instance *self, const nt_atmo_query *q,
		     nt_atmosphere *out, nt_err *err)
{
	(void)self, (void)q, (void)err;
	*out = (nt_atmosphere){ .temperature = 288, .pressure = 101325,
				.density = 1, .speed_of_sound = 340 };
	return NT_OK;
}

static const nt_atmosphere_ops base_ops = { sizeof base_ops,
					    NT_KIND_ATMOSPHERE, base_eval, 0 };
static const nt_plugin_desc base_desc = {
	.abi_major = NT_ABI_MAJOR, .abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof base_desc, .kind = NT_KIND_ATMOSPHERE,
	.name = "unit", .ops = &base_ops,
};
static nt_instance base_instance = { &base_desc, NULL };

/* ---- the fake host: a section of texts --------------------------------- */

enum { MAX_SET = 12 };

struct nt_config {
	const char *key[MAX_SET], *value[MAX_SET];
	int with_base;
};

static const char *text_of(const nt_config *c, const char *key, size_t i)
{
	for (int k = 0; k < MAX_SET && c->key[k]; k++)
		if (strcmp(c->key[k], key) == 0 && i-- == 0)
			return c->value[k];
	return NULL;
}

/* "12 km", "5 m/s", "0.05": the number times km's 1000 when given in km */
static int parse_quantity(const nt_host *h, const char *text,
			  const char *unit, double *si, const char **rest,
			  nt_err *err)
{
	(void)h, (void)unit;
	char *end;
	*si = strtod(text, &end);
	if (end == text)
		return snprintf(err->msg, sizeof err->msg, "not a number: %s",
				text), NT_EINVAL;
	while (*end == ' ')
		end++;
	if (strncmp(end, "km", 2) == 0)
		*si *= 1000, end += 2;
	else if (strncmp(end, "m/s", 3) == 0)
		end += 3;
	while (*end == ' ')
		end++;
	if (rest)
		*rest = end;
	return 0;
}

static int get_real(const nt_config *c, const char *key, double *out)
{
	const char *v = text_of(c, key, 0);
	static const struct { const char *key, *dflt; } d[] = {
		{ "correlation_length", "10 km" }, { "top", "150 km" } };
	static const struct { const char *key, *dflt; } d2[] = {
		{ "seed", "0" } };
	for (size_t i = 0; !v && i < 2; i++)
		if (strcmp(key, d[i].key) == 0)
			v = d[i].dflt;
	if (!v && strcmp(key, d2[0].key) == 0)
		v = d2[0].dflt;
	return v ? parse_quantity(NULL, v, NULL, out, NULL, &(nt_err){ 0 })
		 : NT_EINVAL;
}

static int get_int(const nt_config *c, const char *key, long *out)
{
	const char *v = text_of(c, key, 0);
	*out = v ? atol(v) : 0;
	return 0;
}

static size_t count(const nt_config *c, const char *key)
{
	size_t n = 0;
	while (text_of(c, key, n))
		n++;
	return n;
}

static const char *get_string_at(const nt_config *c, const char *key,
				 size_t i)
{
	return text_of(c, key, i);
}

static const nt_instance *get_plugin(const nt_config *c, const char *key)
{
	return c->with_base && strcmp(key, "base") == 0 ? &base_instance
							 : NULL;
}

/* What the plugin last refused (refuse_key), "" when nothing. */
static char refused[64];

static int refuse_key(const nt_config *c, const char *key, size_t i)
{
	if (!text_of(c, key, i))
		return NT_EINVAL;
	snprintf(refused, sizeof refused, "%s %zu", key, i);
	return 0;
}

static nt_host host = {
	.struct_size = sizeof host, .abi_minor = NT_ABI_MINOR,
	.get_real = get_real, .get_int = get_int, .count = count,
	.get_string_at = get_string_at, .parse_quantity = parse_quantity,
	.get_plugin = get_plugin, .refuse_key = refuse_key,
};

/* ---- the plugin ------------------------------------------------------------ */

static const nt_plugin_desc *desc;

static int setup(void **state)
{
	(void)state;
	void *dl = dlopen(plugin_file, RTLD_NOW | RTLD_LOCAL);
	if (!dl)
		return -1;
	const nt_plugin_desc *(*query)(uint32_t);
	*(void **)&query = dlsym(dl, NT_PLUGIN_ENTRY);
	desc = query ? query(0) : NULL;
	return desc && strcmp(desc->name, "perturbed") == 0 ? 0 : -1;
}

/* The perturbed instance of seed, on the standard section of this test:
 * density sigma 0.02 at 0 km to 0.10 at 60 km, wind 4 m/s. */
static nt_instance *make(long seed, int with_base, nt_err *err)
{
	static char seed_text[32];
	snprintf(seed_text, sizeof seed_text, "%ld", seed);
	nt_config c = { .key = { "seed", "density_sigma", "density_sigma",
				 "wind_sigma", "correlation_length" },
			.value = { seed_text, "0 km 0.02", "60 km 0.10",
				   "0 km 4 m/s", "10 km" },
			.with_base = with_base };
	nt_instance *inst = NULL;
	if (desc->create(&host, &c, &inst, err))
		return NULL;
	inst->desc = desc;
	inst->host = &host;
	return inst;
}

static nt_atmosphere at(const nt_instance *inst, double h)
{
	nt_atmo_query q = { .altitude = h };
	nt_atmosphere a;
	nt_err err;
	assert_int_equal(((const nt_atmosphere_ops *)desc->ops)->eval(inst, &q,
								      &a, &err),
			 NT_OK);
	return a;
}

static void seed_zero_is_the_base(void **state)
{
	(void)state;
	nt_err err = { 0 };
	nt_instance *p = make(0, 1, &err);
	assert_non_null(p);
	for (double h = -100; h < 2e5; h += 777) {
		nt_atmosphere a = at(p, h), b;
		base_eval(&base_instance, &(nt_atmo_query){ .altitude = h }, &b,
			  &err);
		assert_memory_equal(&a, &b, sizeof a);
	}
	desc->destroy(p);
}

/* Sample statistics of x and y over n: sigma of x, correlation. */
static void stats(const double *x, const double *y, int n, double *sx,
		  double *rho)
{
	double mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
	for (int i = 0; i < n; i++)
		mx += x[i] / n, my += y[i] / n;
	for (int i = 0; i < n; i++) {
		xx += (x[i] - mx) * (x[i] - mx);
		yy += (y[i] - my) * (y[i] - my);
		xy += (x[i] - mx) * (y[i] - my);
	}
	*sx = sqrt(xx / (n - 1));
	*rho = xy / sqrt(xx * yy);
}

static void profiles_have_their_statistics(void **state)
{
	(void)state;
	enum { N = 2000 };
	static double d20[N], d30[N], d50[N], w10[N], w20[N];
	nt_err err = { 0 };
	for (int s = 0; s < N; s++) {
		nt_instance *p = make(s + 1, 1, &err);
		assert_non_null(p);
		d20[s] = at(p, 20e3).density - 1;
		d30[s] = at(p, 30e3).density - 1;
		d50[s] = at(p, 50e3).density - 1;
		w10[s] = at(p, 10e3).wind_ned[0];
		w20[s] = at(p, 20e3).wind_ned[0];
		if (s == 0) { /* the same seed, the same profile */
			nt_instance *again = make(1, 1, &err);
			assert_true(at(again, 20e3).density - 1 == d20[0]);
			desc->destroy(again);
		}
		desc->destroy(p);
	}
	double sd, rho;
	/* sigma 0.02 + (0.10 - 0.02) 20 / 60 at 20 km; exp(-1) over 10 km */
	stats(d20, d30, N, &sd, &rho);
	assert_true(fabs(sd / (0.02 + 0.08 * 20 / 60.0) - 1) < 0.06);
	assert_true(fabs(rho - exp(-1)) < 0.06);
	stats(d30, d50, N, &sd, &rho); /* 0.06 at 30 km; exp(-2) over 20 km */
	assert_true(fabs(sd / 0.06 - 1) < 0.06);
	assert_true(fabs(rho - exp(-2)) < 0.06);
	stats(w10, w20, N, &sd, &rho); /* the wind: 4 m/s, exp(-1) */
	assert_true(fabs(sd / 4 - 1) < 0.06);
	assert_true(fabs(rho - exp(-1)) < 0.06);
}

static void bad_sections_are_refused(void **state)
{
	(void)state;
	nt_err err = { 0 };
	nt_config c = { .key = { "seed", "density_sigma", "density_sigma" },
			.value = { "3", "30 km 0.05", "20 km 0.08" },
			.with_base = 1 };
	nt_instance *inst = NULL;
	refused[0] = '\0';
	assert_int_equal(desc->create(&host, &c, &inst, &err), NT_EINVAL);
	assert_non_null(strstr(err.msg, "must increase"));
	assert_string_equal(refused, "density_sigma 1"); /* the second point */
	nt_host old = host;
	refused[0] = '\0';
	host.abi_minor = 10; /* a 1.10 host: no refuse_key, the same message */
	host.refuse_key = NULL;
	assert_int_equal(desc->create(&host, &c, &inst, &err), NT_EINVAL);
	assert_non_null(strstr(err.msg, "density_sigma 2: altitude"));
	assert_string_equal(refused, "");
	host = old; /* a table too short for refuse_key: not offered either */
	host.struct_size = offsetof(nt_host, refuse_key);
	assert_int_equal(desc->create(&host, &c, &inst, &err), NT_EINVAL);
	assert_string_equal(refused, "");
	host = old;
	/* a standard deviation no wind has: refused, with its unit */
	nt_config w = { .key = { "seed", "wind_sigma", "wind_sigma" },
			.value = { "3", "0 km 4 m/s", "30 km 1e300 m/s" },
			.with_base = 1 };
	assert_int_equal(desc->create(&host, &w, &inst, &err), NT_EINVAL);
	assert_non_null(strstr(err.msg, "wind_sigma 2: '30 km 1e300 m/s': "
					"1e+300 m/s: must be at most 10000 m/s"));
	assert_string_equal(refused, "wind_sigma 1");
	assert_null(make(3, 0, &err)); /* no base to perturb */
	assert_non_null(strstr(err.msg, "no atmosphere plugin"));
	host.abi_minor = 3; /* a 1.3 host has no get_plugin */
	assert_null(make(3, 1, &err));
	assert_non_null(strstr(err.msg, "get_plugin"));
	host = old;
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		fprintf(stderr, "usage: test_perturbed PATH/perturbed.so\n");
		return 2;
	}
	plugin_file = argv[1];
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(seed_zero_is_the_base),
		cmocka_unit_test(profiles_have_their_statistics),
		cmocka_unit_test(bad_sections_are_refused),
	};
	return cmocka_run_group_tests(tests, setup, NULL);
}
