/* perturbed.c - an atmosphere built on another (ABI 1.4 composition): the
 * base plugin's density times 1 + a random profile, and its wind plus
 * random north and east components, each profile a first-order
 * Gauss-Markov process in altitude (the GRAM approach), of unit variance
 * scaled by a standard deviation that may vary with altitude.  A profile
 * is fully determined by `seed` (0: none, the base model bit for bit), so
 * one run is reproducible by itself and [dispersion] can draw the seed
 * per run.  Density only: the base's pressure, temperature and speed of
 * sound are kept. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"
#include "wind.h"

enum { MAX_POINTS = 32, MAX_NODES = 400000,
       P_DENSITY = 0, P_NORTH = 1, P_EAST = 2, N_PROFILES = 3 };

/* A standard deviation against altitude: linear between the points,
 * flat beyond the first and the last. */
typedef struct sigma_table {
	size_t n;
	double alt[MAX_POINTS], sigma[MAX_POINTS];
} sigma_table;

typedef struct perturbed {
	nt_instance base;
	const nt_instance *under; /* the host's: the plugin built on */
	const nt_atmosphere_ops *under_ops;
	long seed;
	double length, top, step; /* m */
	sigma_table density, wind;
	size_t nodes;
	float *profile[N_PROFILES]; /* unit-variance values at k * step */
} perturbed;

static const nt_param params[] = {
	{ .key = "base", .type = NT_P_PLUGIN, .count = NT_KIND_ATMOSPHERE,
	  .flags = NT_P_REQUIRED,
	  .doc = "the atmosphere perturbed (its parameters in [atmosphere.base])" },
	/* a number, not an integer, so that [dispersion] can draw it */
	{ .key = "seed", .type = NT_P_REAL, .unit = "", .default_value = "0",
	  .flags = NT_P_RANGE, .min = 0, .max = 1e15,
	  .doc = "the profiles' seed, its integer part used; 0: no "
		 "perturbation (the base itself); [dispersion] can draw it "
		 "(atmosphere.seed = uniform 1 1e9)" },
	{ .key = "correlation_length", .type = NT_P_REAL, .unit = "km",
	  .default_value = "10 km",
	  .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0, .max = INFINITY,
	  .doc = "the altitude over which a profile's correlation falls by e" },
	{ .key = "density_sigma", .type = NT_P_STRING,
	  .flags = NT_P_REPEATABLE,
	  .doc = "ALTITUDE SIGMA: the density's relative standard deviation "
		 "there (0.05: 5 %), altitudes increasing; none: 0" },
	{ .key = "wind_sigma", .type = NT_P_STRING, .flags = NT_P_REPEATABLE,
	  .doc = "ALTITUDE SPEED: each horizontal wind component's standard "
		 "deviation there (at most 10 km/s), altitudes increasing; "
		 "none: 0" },
	{ .key = "top", .type = NT_P_REAL, .unit = "km",
	  .default_value = "150 km",
	  .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0, .max = INFINITY,
	  .doc = "the highest altitude of the profiles (held above)" },
	{ 0 },
};

/* ---- the profiles ---- */

static uint64_t mix(uint64_t z)
{
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

/* A standard normal variate keyed by (seed, profile, k): Box-Muller of
 * two uniforms in (0, 1). */
static double normal(uint64_t seed, int profile, size_t k)
{
	uint64_t key = mix(seed * 4 + (uint64_t)profile) ^ (uint64_t)k;
	double u1 = ((double)(mix(key * 2 + 1) >> 11) + 0.5) / 9007199254740992.0;
	double u2 = ((double)(mix(key * 2 + 2) >> 11) + 0.5) / 9007199254740992.0;
	return sqrt(-2 * log(u1)) * cos(2 * M_PI * u2);
}

/* x(k+1) = rho x(k) + sqrt(1 - rho^2) w(k), x(0) ~ N(0, 1): the exact
 * discrete form of the process at the nodes. */
static void generate(perturbed *self, int profile)
{
	double rho = exp(-self->step / self->length);
	double gain = sqrt(1 - rho * rho), x = normal(self->seed, profile, 0);
	float *p = self->profile[profile];
	p[0] = (float)x;
	for (size_t k = 1; k < self->nodes; k++) {
		x = rho * x + gain * normal(self->seed, profile, k);
		p[k] = (float)x;
	}
}

static double at(const perturbed *self, int profile, double h)
{
	double u = h / self->step;
	if (!(u > 0))
		return self->profile[profile][0];
	size_t k = (size_t)u;
	if (k + 1 >= self->nodes)
		return self->profile[profile][self->nodes - 1];
	double f = u - (double)k;
	const float *p = self->profile[profile];
	return (1 - f) * p[k] + f * p[k + 1];
}

static double sigma_at(const sigma_table *t, double h)
{
	if (t->n == 0)
		return 0;
	if (h <= t->alt[0])
		return t->sigma[0];
	for (size_t i = 1; i < t->n; i++)
		if (h <= t->alt[i])
			return t->sigma[i - 1] +
			       (t->sigma[i] - t->sigma[i - 1]) *
				       (h - t->alt[i - 1]) /
				       (t->alt[i] - t->alt[i - 1]);
	return t->sigma[t->n - 1];
}

/* ---- create ---- */

/* Point i of the repeatable key's "ALTITUDE VALUE" points (value_unit
 * NULL: a bare fraction from 0 to 1), above the one before. */
static int read_point(const nt_host *h, const nt_config *cfg,
		      const char *key, const char *value_unit, sigma_table *t,
		      size_t i, nt_err *err)
{
	const char *text = h->get_string_at(cfg, key, i), *rest;
	if (h->parse_quantity(h, text, "km", &t->alt[i], &rest, err))
		return NT_EINVAL;
	char *end;
	if (value_unit) {
		if (h->parse_quantity(h, rest, value_unit, &t->sigma[i], NULL,
				      err))
			return NT_EINVAL;
		if (t->sigma[i] > NT_WIND_MAX)
			return snprintf(err->msg, sizeof err->msg, "%s %zu: "
					"'%s': %.6g m/s: must be at most %g "
					"m/s, over ten times the fastest wind "
					"known", key, i + 1, text, t->sigma[i],
					NT_WIND_MAX),
			       NT_EINVAL;
	} else {
		t->sigma[i] = strtod(rest, &end);
		if (end == rest || *end ||
		    !(t->sigma[i] >= 0 && t->sigma[i] < 1))
			return snprintf(err->msg, sizeof err->msg,
					"%s %zu: '%s': expected an altitude "
					"and a fraction from 0 to 1 (0.05: 5 "
					"%%)", key, i + 1, text), NT_EINVAL;
	}
	if (!(t->sigma[i] >= 0))
		return snprintf(err->msg, sizeof err->msg, "%s %zu: a negative "
				"standard deviation", key, i + 1), NT_EINVAL;
	if (i && !(t->alt[i] > t->alt[i - 1]))
		return snprintf(err->msg, sizeof err->msg, "%s %zu: altitude "
				"%g km is not above the one before, %g km: the "
				"altitudes must increase", key, i + 1,
				t->alt[i] / 1000, t->alt[i - 1] / 1000),
		       NT_EINVAL;
	return 0;
}

/* The repeatable key's points, altitudes increasing; the host names a
 * point refused at its line (ABI 1.11). */
static int read_table(const nt_host *h, const nt_config *cfg,
		      const char *key, const char *value_unit, sigma_table *t,
		      nt_err *err)
{
	t->n = h->count(cfg, key);
	if (t->n > MAX_POINTS)
		return (void)NT_REFUSE_KEY(h, cfg, key, MAX_POINTS),
		       snprintf(err->msg, sizeof err->msg, "%s: at most %d "
				"points", key, MAX_POINTS), NT_EINVAL;
	for (size_t i = 0; i < t->n; i++)
		if (read_point(h, cfg, key, value_unit, t, i, err))
			return (void)NT_REFUSE_KEY(h, cfg, key, i), NT_EINVAL;
	return 0;
}

static int setup(perturbed *self, const nt_host *h, const nt_config *cfg,
		 nt_err *err)
{
	if (!NT_HOST_HAS_GET_PLUGIN(h))
		return snprintf(err->msg, sizeof err->msg, "this host has no "
				"get_plugin (plugin ABI 1.4 and later)"),
		       NT_EINVAL;
	self->under = h->get_plugin(cfg, "base");
	if (!self->under || self->under->desc->kind != NT_KIND_ATMOSPHERE)
		return (void)NT_REFUSE_KEY(h, cfg, "base", 0),
		       snprintf(err->msg, sizeof err->msg, "base: no "
				"atmosphere plugin to perturb"), NT_EINVAL;
	self->under_ops = self->under->desc->ops;
	double seed;
	if (h->get_real(cfg, "seed", &seed) ||
	    h->get_real(cfg, "correlation_length", &self->length) ||
	    h->get_real(cfg, "top", &self->top) ||
	    read_table(h, cfg, "density_sigma", NULL, &self->density, err) ||
	    read_table(h, cfg, "wind_sigma", "m/s", &self->wind, err))
		return err->msg[0] ? NT_EINVAL
		       : (snprintf(err->msg, sizeof err->msg, "cannot read "
				   "parameters"), NT_EINVAL);
	self->seed = (long)floor(seed);
	/* nodes 1/64 of a correlation length apart (500 m at most): linear
	 * interpolation then keeps the variance within 1 % between them */
	self->step = fmin(self->length / 64, 500);
	double nodes = floor(self->top / self->step) + 2;
	if (nodes > MAX_NODES)
		return (void)NT_REFUSE_KEY(h, cfg, "correlation_length", 0),
		       snprintf(err->msg, sizeof err->msg, "correlation_length "
				"%g m is too short for top = %g km (more than %d "
				"profile points)", self->length, self->top / 1000,
				MAX_NODES), NT_EINVAL;
	self->nodes = (size_t)nodes;
	return 0;
}

static void destroy(nt_instance *base)
{
	perturbed *self = (perturbed *)base;
	if (!self)
		return;
	for (int p = 0; p < N_PROFILES; p++)
		free(self->profile[p]);
	free(self);
}

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	perturbed *self = calloc(1, sizeof *self);
	if (!self)
		return snprintf(err->msg, sizeof err->msg, "out of memory"),
		       NT_ENOMEM;
	int rc = setup(self, host, cfg, err);
	for (int p = 0; rc == 0 && self->seed && p < N_PROFILES; p++) {
		self->profile[p] = malloc(self->nodes * sizeof *self->profile[p]);
		if (!self->profile[p])
			rc = (snprintf(err->msg, sizeof err->msg, "out of "
				       "memory"), NT_ENOMEM);
		else
			generate(self, p);
	}
	if (rc) {
		destroy(&self->base);
		return rc;
	}
	*out = &self->base;
	return NT_OK;
}

/* ---- eval ---- */

/* The base's guards are this one's: their sides pass through. */
static size_t guards(const nt_instance *base, nt_guard *out, size_t max)
{
	const perturbed *self = (const perturbed *)base;
	const nt_plugin_desc *d = self->under->desc;
	return d->guards ? d->guards(self->under, out, max) : 0;
}

static int eval(const nt_instance *base, const nt_atmo_query *q,
		nt_atmosphere *out, nt_err *err)
{
	const perturbed *self = (const perturbed *)base;
	int rc = self->under_ops->eval(self->under, q, out, err);
	if (rc || !self->seed)
		return rc;
	double h = q->altitude;
	/* a factor that would make the density negative is held at 1 % */
	double f = 1 + sigma_at(&self->density, h) * at(self, P_DENSITY, h);
	out->density *= f > 0.01 ? f : 0.01;
	double w = sigma_at(&self->wind, h);
	out->wind_ned[0] += w * at(self, P_NORTH, h);
	out->wind_ned[1] += w * at(self, P_EAST, h);
	return NT_OK;
}

static const nt_atmosphere_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_ATMOSPHERE,
	.eval = eval,
	/* no promise: the base may read the whole query */
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_ATMOSPHERE,
	.name = "perturbed",
	.version = "1.0",
	.doc = "another atmosphere with Gauss-Markov density and wind "
	       "perturbation profiles in altitude, drawn from a seed",
	.params = params,
	.create = create,
	.destroy = destroy,
	.guards = guards,
	.ops = &ops,
	.flags = NT_PLUGIN_NO_HOST_DATA, /* its own: the base's are its own */
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
