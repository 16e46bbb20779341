/* body.c - the body's mass properties at one evaluation, from a [mass]
 * plugin (nutate/plugin.h, nt_mass_ops): the plugin's values checked,
 * the inertia inverted once, and the rates formed by the chain rule with
 * the heating rate of the evaluation. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "error.h"
#include "finite.h"
#include "nutate/rotation.h"
#include "physics.h"

/* Every number of p finite. */
static int props_finite(const nt_mass_props *p)
{
	return isfinite(p->mass) && nt_all_finite(p->cm, 3) &&
	       nt_all_finite(&p->inertia[0][0], 9);
}

/* The numbers of a plugin's answer, each with its unit: the value's, and
 * its derivatives' per second and per J/m^2 of heat load. */
#define PROPS(part, per)                                                      \
	{ #part ".mass", "kg" per, offsetof(nt_mass_eval, part.mass), 1,      \
	  NULL },                                                             \
	{ #part ".cm", "m" per, offsetof(nt_mass_eval, part.cm), 3, NULL },   \
	{ #part ".inertia", "kg*m^2" per,                                     \
	  offsetof(nt_mass_eval, part.inertia), 9, NULL },
static const nt_number_field mass_numbers[] = {
	PROPS(value, "") PROPS(per_second, "/s") PROPS(per_heat, "/(J/m^2)")
};
#undef PROPS

/* Why the plugin's output is refused, off the path of a good one: the
 * first number not finite, or a spin_kept outside 0 to 1. */
static int mass_refused(const char *name, const nt_mass_eval *out, double t,
			double heat_load, nt_err *err)
{
	char what[96];
	nt_number_refusal bad;
	if (nt_number_refused(mass_numbers,
			      sizeof mass_numbers / sizeof *mass_numbers, out,
			      NULL, &bad)) {
		nt_number_refusal_text(&bad, what, sizeof what);
		size_t n = strlen(what);
		snprintf(what + n, sizeof what - n, " (%s)", bad.why);
	} else {
		snprintf(what, sizeof what, "spin_kept = %g (expected 0 to 1)",
			 out->spin_kept);
	}
	return nt_err_set(err, "mass plugin '%s' returned %s at t = %.6f s, "
			  "heat load %g J/m^2", name, what, t, heat_load),
	       NT_ERANGE;
}

/* The plugin's output out at (t, heat_load) as a body, or why not. */
static int body_of(const nt_physics *ph, const nt_mass_eval *out,
		   double t, double heat_load, nt_body *b, nt_err *err)
{
	const char *name = ph->mass->desc->name;
	if (!props_finite(&out->value) || !props_finite(&out->per_second) ||
	    !props_finite(&out->per_heat) || !(out->spin_kept >= 0) ||
	    !(out->spin_kept <= 1))
		return mass_refused(name, out, t, heat_load, err);
	if (!(out->value.mass > 0))
		return nt_err_set(err, "mass plugin '%s' returned a mass of %g "
				  "kg at t = %.6f s, heat load %g J/m^2 "
				  "(expected a positive mass)", name,
				  out->value.mass, t, heat_load),
		       NT_ERANGE;
	b->v = ph->settings->vehicle; /* length, diameter */
	b->v.mass = out->value.mass;
	memcpy(b->v.cm, out->value.cm, sizeof b->v.cm);
	memcpy(b->v.inertia, out->value.inertia, sizeof b->v.inertia);
	if (nt_mat_invert_spd(NT_CMAT(b->v.inertia), b->v.inertia_inv))
		return nt_err_set(err, "mass plugin '%s' returned an inertia "
				  "that is not positive definite at t = %.6f "
				  "s, heat load %g J/m^2", name, t, heat_load),
		       NT_ERANGE;
	b->d = *out;
	return 0;
}

int nt_body_eval(const nt_physics *ph, double t, double heat_load,
		 nt_body *b, nt_err *err)
{
	nt_mass_query q = { t, heat_load, ph->mass_side };
	nt_mass_eval out = { 0 };
	int rc = ph->mass_ops->eval(ph->mass, &q, &out, err);
	if (rc) {
		nt_err_no_message(err, "eval", rc);
		nt_err_wrap(err, "mass plugin '%s'", ph->mass->desc->name);
		return rc;
	}
	return body_of(ph, &out, t, heat_load, b, err);
}

void nt_body_inertia_rate(const nt_body *b, double q, double rate[3][3])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			rate[i][j] = b->d.per_second.inertia[i][j] +
				     b->d.per_heat.inertia[i][j] * q;
}

double nt_body_mass_rate(const nt_body *b, double q)
{
	return b->d.per_second.mass + b->d.per_heat.mass * q;
}
