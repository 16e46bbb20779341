/* us1976.c - the U.S. Standard Atmosphere 1976, -5 km to 1000 km geometric
 * altitude (docs/atmospheres.md).
 *
 * Below 86 km: the seven geopotential layers, evaluated in closed form.
 * Above: the standard's kinetic temperature in closed form, and the total
 * number density N and mass density rho from the species N2, O, O2, Ar, He
 * and H, integrated from the standard's diffusion equations onto a grid
 * (us1976_tables.h) once, at build time, into the static const table
 * us76_knots of the generated us1976_knots.h (us1976_knots_gen.c) shared
 * by every instance, and interpolated in log space.  p = N k T above
 * 86 km; the speed of sound is the standard's sqrt(gamma R* TM / M0) below
 * 86 km and sqrt(gamma R* T / M) with the mixture's M above.  Optional: a
 * constant north/east wind or a wind profile varying with altitude
 * (wind_point), a temperature offset (hot or cold day), and what to do
 * above 1000 km. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"
#include "us1976_tables.h"
#include "wind.h"
#include "us1976_knots.h" /* generated: us76_knots */

enum { ABOVE_ERROR, ABOVE_VACUUM, ABOVE_CLAMP };
static const char *const above_choices[] = { "error", "vacuum", "clamp",
					     NULL };

/* A wind profile: n points, altitudes strictly increasing (m), north and
 * east components (m/s); linear in altitude between points, constant
 * beyond the ends. */
typedef struct wind_profile {
	size_t n;
	double *altitude, *north, *east;
} wind_profile;

typedef struct us1976 {
	nt_instance base;
	double wind_north, wind_east; /* m/s, without a profile */
	wind_profile profile;         /* n = 0: the steady wind above */
	double temperature_offset;    /* K */
	int above;                    /* ABOVE_* */
	us76_lower lower;
	/* Number and mass densities above 86 km are the standard's times
	 * this: the ratio of the offset lower atmosphere's pressure at 86 km
	 * to the standard's (1 without an offset). */
	double upper_scale;
} us1976;

static const nt_param params[] = {
	{ .key = "wind_north", .type = NT_P_REAL, .unit = "m/s",
	  .default_value = "0 m/s", .flags = NT_P_RANGE, .min = -NT_WIND_MAX,
	  .max = NT_WIND_MAX,
	  .doc = "constant wind towards the local north at every altitude, "
		 "relative to the surface (on a non-rotating planet: to the "
		 "inertial frame); at most 10 km/s either way, over ten times "
		 "the fastest wind known" },
	{ .key = "wind_east", .type = NT_P_REAL, .unit = "m/s",
	  .default_value = "0 m/s", .flags = NT_P_RANGE, .min = -NT_WIND_MAX,
	  .max = NT_WIND_MAX,
	  .doc = "constant wind towards the local east at every altitude, "
		 "relative to the surface; at most 10 km/s either way" },
	{ .key = "wind_point", .type = NT_P_STRING,
	  .flags = NT_P_REPEATABLE,
	  .doc = "one point of a wind profile, 'ALTITUDE NORTH EAST', e.g. "
		 "'30000 ft  0 70 ft/s' (the altitude with its unit, then the "
		 "north and east components with one speed unit); repeat the "
		 "key with altitudes strictly increasing; the wind is linear in "
		 "altitude between points and constant beyond the ends; each "
		 "component at most 10 km/s either way, as wind_north's; not "
		 "with wind_north or wind_east" },
	{ .key = "temperature_offset", .type = NT_P_REAL, .unit = "K",
	  .default_value = "0 K", .flags = NT_P_RANGE, .min = -100, .max = 100,
	  .doc = "hot/cold day: added to the temperature up to 71 km "
		 "geopotential, tapered to 0 at 86 km; pressure stays "
		 "hydrostatic from 101325 Pa at sea level" },
	{ .key = "above_1000km", .type = NT_P_ENUM,
	  .default_value = "error", .choices = above_choices,
	  .doc = "above the standard's 1000 km top: error (fatal, the "
		 "default), vacuum (no density or pressure; temperature and "
		 "speed of sound of 1000 km) or clamp (the 1000 km values)" },
	{ 0 },
};

static void profile_free(wind_profile *p)
{
	free(p->altitude);
	free(p->north);
	free(p->east);
	*p = (wind_profile){ 0 };
}

/* The i-th of n wind points (text) refused for why: the host names it
 * at its line (ABI 1.11), or the message does. */
static int point_fail(const nt_host *h, const nt_config *cfg, nt_err *err,
		      size_t i, size_t n, const char *text, const char *why)
{
	char msg[sizeof err->msg];
	if (NT_REFUSE_KEY(h, cfg, "wind_point", i) == 0)
		snprintf(msg, sizeof msg, "%s", why);
	else
		snprintf(msg, sizeof msg, "wind_point %zu of %zu ('%.100s'): "
			 "%.360s", i + 1, n, text, why);
	memcpy(err->msg, msg, sizeof msg);
	return NT_EINVAL;
}

/* The next blank- or comma-separated token of *p, copied to tok. */
static size_t next_token(const char **p, char *tok, size_t len)
{
	const char *s = *p;
	while (*s == ' ' || *s == '\t' || *s == ',')
		s++;
	size_t n = 0;
	while (s[n] && s[n] != ' ' && s[n] != '\t' && s[n] != ',')
		n++;
	if (n >= len)
		n = len - 1;
	memcpy(tok, s, n);
	tok[n] = '\0';
	*p = s + n;
	return n;
}

/* 'ALTITUDE [UNIT] NORTH EAST [UNIT]': the altitude with its own unit,
 * then two speeds sharing the last unit; bare numbers are SI. */
static int parse_point(const nt_host *h, const char *text, double *alt,
		       double *north, double *east, nt_err *err)
{
	const char *rest;
	if (h->parse_quantity(h, text, "m", alt, &rest, err))
		return NT_EINVAL;
	char tok[4][64];
	size_t k = 0;
	while (k < 4 && next_token(&rest, tok[k], sizeof tok[k]))
		k++;
	/* The last token is the speed unit unless it looks like a number. */
	int has_unit = k > 0 && !strchr("+-.0123456789", tok[k - 1][0]);
	if (k - (size_t)has_unit != 2) {
		snprintf(err->msg, sizeof err->msg, "expected 'ALTITUDE NORTH "
			 "EAST' with units, e.g. '30000 ft 0 70 ft/s'");
		return NT_EINVAL;
	}
	const char *unit = has_unit ? tok[2] : "";
	double *v[2] = { north, east };
	for (int c = 0; c < 2; c++) {
		char q[160];
		snprintf(q, sizeof q, "%.63s %.63s", tok[c], unit);
		if (h->parse_quantity(h, q, "m/s", v[c], NULL, err)) {
			char why[sizeof err->msg];
			snprintf(why, sizeof why, "%s component: %.400s",
				 c ? "east" : "north", err->msg);
			memcpy(err->msg, why, sizeof why);
			return NT_EINVAL;
		}
		/* the range of wind_north and wind_east, which the host
		 * checks for those: a string's numbers are the plugin's */
		if (!(fabs(*v[c]) <= NT_WIND_MAX)) {
			snprintf(err->msg, sizeof err->msg, "%s component: "
				 "%.6g m/s: must be in [%g m/s, %g m/s], as "
				 "wind_north and wind_east",
				 c ? "east" : "north", *v[c], -NT_WIND_MAX,
				 NT_WIND_MAX);
			return NT_EINVAL;
		}
	}
	return 0;
}

/* Read every wind_point of cfg into p (none: p->n = 0). */
static int read_profile(const nt_host *h, const nt_config *cfg,
			wind_profile *p, nt_err *err)
{
	size_t n = h->count(cfg, "wind_point");
	*p = (wind_profile){ 0 };
	if (n == 0)
		return 0;
	if (h->count(cfg, "wind_north") || h->count(cfg, "wind_east")) {
		(void)NT_REFUSE_KEY(h, cfg, "wind_point", 0);
		snprintf(err->msg, sizeof err->msg, "give either a steady wind "
			 "(wind_north, wind_east) or a profile (wind_point), "
			 "not both");
		return NT_EINVAL;
	}
	p->altitude = malloc(n * sizeof *p->altitude);
	p->north = malloc(n * sizeof *p->north);
	p->east = malloc(n * sizeof *p->east);
	if (!p->altitude || !p->north || !p->east) {
		profile_free(p);
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	p->n = n;
	for (size_t i = 0; i < n; i++) {
		const char *text = h->get_string_at(cfg, "wind_point", i);
		if (!text)
			text = "";
		nt_err why = { { 0 } };
		if (parse_point(h, text, &p->altitude[i], &p->north[i],
				&p->east[i], &why)) {
			profile_free(p);
			return point_fail(h, cfg, err, i, n, text, why.msg);
		}
		if (i > 0 && !(p->altitude[i] > p->altitude[i - 1])) {
			snprintf(why.msg, sizeof why.msg, "altitude %.6g m is not "
				 "above the %.6g m of wind_point %zu ('%.100s'): "
				 "the altitudes must increase strictly",
				 p->altitude[i], p->altitude[i - 1], i,
				 h->get_string_at(cfg, "wind_point", i - 1));
			profile_free(p);
			return point_fail(h, cfg, err, i, n, text, why.msg);
		}
	}
	return 0;
}

/* The profile's north and east wind at altitude z. */
static void profile_eval(const wind_profile *p, double z, double *north,
			 double *east)
{
	size_t n = p->n;
	if (!(z > p->altitude[0]) || n == 1) {
		*north = p->north[0];
		*east = p->east[0];
		return;
	}
	if (z >= p->altitude[n - 1]) {
		*north = p->north[n - 1];
		*east = p->east[n - 1];
		return;
	}
	size_t lo = 0, hi = n - 1; /* altitude[lo] < z < altitude[hi] */
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (p->altitude[mid] <= z)
			lo = mid;
		else
			hi = mid;
	}
	double u = (z - p->altitude[lo]) / (p->altitude[hi] - p->altitude[lo]);
	*north = p->north[lo] + u * (p->north[hi] - p->north[lo]);
	*east = p->east[lo] + u * (p->east[hi] - p->east[lo]);
}

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	us1976 *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	const char *above = host->get_string(cfg, "above_1000km");
	if (host->get_real(cfg, "wind_north", &self->wind_north) ||
	    host->get_real(cfg, "wind_east", &self->wind_east) ||
	    host->get_real(cfg, "temperature_offset",
			   &self->temperature_offset) || !above) {
		snprintf(err->msg, sizeof err->msg, "cannot read parameters");
		free(self);
		return NT_EINVAL;
	}
	self->above = -1;
	for (int i = 0; above_choices[i]; i++)
		if (strcmp(above, above_choices[i]) == 0)
			self->above = i;
	if (self->above < 0 || !(fabs(self->temperature_offset) <= 100)) {
		(void)NT_REFUSE_KEY(host, cfg, self->above < 0
						       ? "above_1000km"
						       : "temperature_offset",
				    0);
		snprintf(err->msg, sizeof err->msg,
			 "above_1000km '%s' or temperature_offset %g K out of "
			 "range", above, self->temperature_offset);
		free(self);
		return NT_EINVAL;
	}
	int rc = read_profile(host, cfg, &self->profile, err);
	if (rc) {
		free(self);
		return rc;
	}

	us76_lower standard;
	double t, tm, p_std, p;
	us76_lower_init(&standard, 0.0);
	us76_lower_init(&self->lower, self->temperature_offset);
	us76_lower_eval(&standard, US76_Z7, &t, &tm, &p_std);
	us76_lower_eval(&self->lower, US76_Z7, &t, &tm, &p);
	self->upper_scale = p / p_std;
	/* The species above 86 km need nothing from the parameters: their
	 * knots are us76_knots, integrated at build time. */
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *base)
{
	us1976 *self = (us1976 *)base;
	if (self)
		profile_free(&self->profile);
	free(self);
}

/* Temperature, pressure, density and speed of sound at z in [-5, 1000] km. */
static void standard_air(const us1976 *self, double z, nt_atmosphere *out)
{
	if (z < US76_Z7) {
		double T, TM, P;
		us76_lower_eval(&self->lower, z, &T, &TM, &P);
		out->temperature = T;
		out->pressure = P;
		out->density = P * US76_M0 / (US76_RSTAR * TM);
		out->speed_of_sound =
			sqrt(US76_GAMMA * US76_RSTAR * TM / US76_M0);
		return;
	}
	double T, dT, lnN, lnrho;
	us76_upper_temperature(z, &T, &dT);
	us76_upper_interp(us76_grid, US76_GRID_SEGMENTS, us76_knots, z, &lnN,
			  &lnrho);
	double N = exp(lnN), rho = exp(lnrho);
	double M = rho * US76_NA / N; /* kg/kmol */
	out->temperature = T;
	out->pressure = self->upper_scale * N * US76_KB * T;
	out->density = self->upper_scale * rho;
	out->speed_of_sound = sqrt(US76_GAMMA * US76_RSTAR * T / M);
}

static int eval(const nt_instance *base, const nt_atmo_query *q,
		nt_atmosphere *out, nt_err *err)
{
	const us1976 *self = (const us1976 *)base;
	double z = q->altitude;
	*out = (nt_atmosphere){ 0 };
	if (isnan(z)) {
		snprintf(err->msg, sizeof err->msg, "altitude is not a number");
		return NT_ERANGE;
	}
	if (z < US76_Z_MIN) {
		snprintf(err->msg, sizeof err->msg,
			 "altitude %.3f m is below -5 km, the bottom of the "
			 "U.S. Standard Atmosphere 1976", z);
		return NT_ERANGE;
	}
	if (z > US76_Z_MAX) {
		if (self->above == ABOVE_ERROR || !isfinite(z)) {
			snprintf(err->msg, sizeof err->msg,
				 "altitude %.3f km is above 1000 km, the top "
				 "of the U.S. Standard Atmosphere 1976 (set "
				 "above_1000km = vacuum or clamp in "
				 "[atmosphere] to fly there)", z / 1000.0);
			return NT_ERANGE;
		}
		standard_air(self, US76_Z_MAX, out);
		if (self->above == ABOVE_VACUUM)
			out->density = out->pressure = 0.0;
	} else {
		standard_air(self, z, out);
	}
	/* Local north-east-down, relative to the surface: the core turns it
	 * into the inertial frame (and adds the planet's rotation, if any). */
	if (self->profile.n) {
		profile_eval(&self->profile, z, &out->wind_ned[0],
			     &out->wind_ned[1]);
	} else {
		out->wind_ned[0] = self->wind_north;
		out->wind_ned[1] = self->wind_east;
	}
	return NT_OK;
}

static const nt_atmosphere_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_ATMOSPHERE,
	.eval = eval,
	/* the query's latitude, longitude and position are never read */
	.flags = NT_ATMO_ALTITUDE_ONLY,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_ATMOSPHERE,
	.name = "us1976",
	.version = "1.1",
	.doc = "U.S. Standard Atmosphere 1976, -5 to 1000 km: T, p, rho, "
	       "speed of sound; optional steady wind or wind profile",
	.params = params,
	.create = create,
	.destroy = destroy,
	.ops = &ops,
	.flags = NT_PLUGIN_NO_HOST_DATA, /* reads no vehicle, no planet */
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
