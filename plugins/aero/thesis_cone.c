/* thesis_cone.c - the thesis' closed-form cone aerodynamics (spec,
 * "Aerodynamics", erratum 5).  Below `turbulence_altitude` every
 * coefficient is multiplied by `turbulence_factor`; that boundary is a
 * declared guard, so the core never lets a step straddle it and this
 * plugin picks the regime from the guard's side, not from the altitude. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"

#define FT 0.3048

typedef struct cone {
	nt_instance base;
	double turbulence_altitude; /* m */
	double turbulence_factor;
	double yaw_sign;       /* -1 restoring (spec), +1 as printed */
	double area;           /* m^2 */
	double diameter;       /* m */
	double sin2_half;      /* sin^2 theta_h */
	double cos2_half;      /* cos^2 theta_h */
	double tan_half;       /* tan theta_h */
	double damping_cutoff; /* rad: Cd saturates above it */
	double sin_cutoff, cos_cutoff;
} cone;

static const char *const yaw_signs[] = { "restoring", "thesis", NULL };

static const nt_param params[] = {
	{ .key = "turbulence_altitude", .type = NT_P_REAL, .unit = "ft",
	  .default_value = "100000 ft", .flags = NT_P_RANGE,
	  .min = 0, .max = INFINITY,
	  .doc = "below it every coefficient is multiplied by turbulence_factor" },
	{ .key = "turbulence_factor", .type = NT_P_REAL, .unit = "",
	  .default_value = "10", .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE,
	  .min = 0, .max = INFINITY, .doc = "coefficient factor below it" },
	{ .key = "yaw_moment_sign", .type = NT_P_ENUM,
	  .default_value = "restoring", .choices = yaw_signs,
	  .doc = "restoring: -Cp sin(theta_v) in the yaw row (spec erratum 5); "
		 "thesis: the printed +Cp sin(theta_v)" },
	{ .key = "reference_area", .type = NT_P_REAL, .unit = "ft^2",
	  .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0, .max = INFINITY,
	  .doc = "default: the thesis' pi sqrt(l^2 + d^2/2) taken in ft as ft^2 "
		 "(25.52 ft^2 for the thesis body)" },
	{ .key = "damping_cutoff", .type = NT_P_REAL, .unit = "deg",
	  .default_value = "10 deg", .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE,
	  .min = 0, .max = M_PI / 2,
	  .doc = "angle of attack above which the damping coefficient saturates" },
	{ 0 },
};

/* The thesis' reference area is a length formula read in feet as an area;
 * keep it exactly as printed, converted to SI. */
static double thesis_area(double length, double diameter)
{
	double l = length / FT, d = diameter / FT;
	return M_PI * sqrt(l * l + d * d / 2) * FT * FT;
}

static int read_params(cone *self, const nt_host *host, const nt_config *cfg)
{
	const char *sign = host->get_string(cfg, "yaw_moment_sign");
	if (host->get_real(cfg, "turbulence_altitude",
			   &self->turbulence_altitude) ||
	    host->get_real(cfg, "turbulence_factor", &self->turbulence_factor) ||
	    host->get_real(cfg, "damping_cutoff", &self->damping_cutoff) ||
	    !sign)
		return NT_EINVAL;
	self->yaw_sign = strcmp(sign, "thesis") == 0 ? 1 : -1;
	if (host->count(cfg, "reference_area") == 0)
		self->area = thesis_area(host->vehicle->length,
					 host->vehicle->diameter);
	else if (host->get_real(cfg, "reference_area", &self->area))
		return NT_EINVAL;
	return NT_OK;
}

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	cone *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (read_params(self, host, cfg) != NT_OK) {
		snprintf(err->msg, sizeof err->msg, "cannot read parameters");
		free(self);
		return NT_EINVAL;
	}
	double half = atan(host->vehicle->diameter / (2 * host->vehicle->length));
	self->diameter = host->vehicle->diameter;
	self->sin2_half = sin(half) * sin(half);
	self->cos2_half = cos(half) * cos(half);
	self->tan_half = tan(half);
	self->sin_cutoff = sin(self->damping_cutoff);
	self->cos_cutoff = cos(self->damping_cutoff);
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *self)
{
	free(self);
}

static size_t guards(const nt_instance *base, nt_guard *out, size_t max)
{
	const cone *self = (const cone *)base;
	if (max >= 1)
		out[0] = (nt_guard){ NT_Q_ALTITUDE, self->turbulence_altitude,
				     "turbulence" };
	return 1;
}

/* The sines and cosines of the angle of attack, atan2(|(v2, v3)|, v1),
 * and of theta_v = atan2(v2, v3), from the air-relative velocity itself:
 * no angle is needed, so none is computed (NT_AERO_NO_ANGLES).  At no
 * speed, or no cross flow, the angles are 0. */
static void flow_angles(const nt_aero_query *q, double *sa, double *ca,
			double *st, double *ct)
{
	const double *vb = q->velocity_body;
	double cross = sqrt(vb[1] * vb[1] + vb[2] * vb[2]), v = q->speed;
	*sa = v > 0 ? cross / v : 0;
	*ca = v > 0 ? vb[0] / v : 1;
	*st = cross > 0 ? vb[1] / cross : 0;
	*ct = cross > 0 ? vb[2] / cross : 1;
}

static int eval(const nt_instance *base, const nt_aero_query *q,
		nt_aero_loads *out, nt_err *err)
{
	const cone *self = (const cone *)base;
	(void)err;
	double sa, cos_a, st, ct;
	flow_angles(q, &sa, &cos_a, &st, &ct);
	double s2a = 2 * sa * cos_a;
	double k = q->side[0] < 0 ? self->turbulence_factor : 1;
	double ca = k * (2 * self->sin2_half + sa * sa * (1 - 3 * sa));
	double cn = k * self->cos2_half * s2a;
	double cp = k * -(1.0 / 3000) * self->tan_half * s2a;
	/* alpha >= the cutoff, both in [0, pi], is cos alpha <= its cosine */
	double sd = cos_a <= self->cos_cutoff ? self->sin_cutoff : sa;
	double cd = k * -sd / self->sin2_half;
	double qs = q->dynamic_pressure * self->area;
	double d = self->diameter;
	double rate_arm = q->speed > 0 ? d / q->speed : 0;

	out->force[0] = -qs * ca;
	out->force[1] = -qs * cn * st;
	out->force[2] = -qs * cn * ct;
	out->moment[0] = 0;
	out->moment[1] = qs * d * (cd * q->omega[1] * rate_arm + cp * ct);
	out->moment[2] = qs * d * (cd * q->omega[2] * rate_arm +
				   self->yaw_sign * cp * st);
	return NT_OK;
}

static const nt_aero_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_AERO,
	.eval = eval,
	.flags = NT_AERO_NO_ANGLES, /* reads the velocity, not alpha */
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_AERO,
	.name = "thesis-cone",
	.version = "1.0",
	.doc = "thesis closed-form cone coefficients, tenfold below 100,000 ft",
	.params = params,
	.create = create,
	.destroy = destroy,
	.guards = guards,
	.ops = &ops,
	.flags = NT_PLUGIN_NO_HOST_MASS, /* keeps the length and diameter, not the mass */
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
