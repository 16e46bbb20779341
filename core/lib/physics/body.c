/* body.c - the body's mass properties at one evaluation, from a [mass]
 * plugin (nutate/plugin.h, nt_mass_ops): the plugin's values checked,
 * the inertia inverted once, and the rates formed by the chain rule with
 * the heating rate of the evaluation. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "error.h"
#include "nutate/rotation.h"
#include "physics.h"

/* Every number of p finite. */
static int props_finite(const nt_mass_props *p)
{
	return isfinite(p->mass) && nt_all_finite(p->cm, 3) &&
	       nt_all_finite(&p->inertia[0][0], 9);
}

/* The first number of p that is not finite, named as PART.FIELD into
 * what; 0 when all are. */
static int props_bad(const nt_mass_props *p, const char *part, char *what,
		     size_t len)
{
	const double *n[3] = { &p->mass, p->cm, &p->inertia[0][0] };
	static const char *const field[3] = { "mass", "cm", "inertia" };
	static const int count[3] = { 1, 3, 9 };
	for (int f = 0; f < 3; f++)
		for (int i = 0; i < count[f]; i++) {
			if (isfinite(n[f][i]))
				continue;
			if (count[f] == 1)
				snprintf(what, len, "%s.%s = %g (not finite)", part,
					 field[f], n[f][i]);
			else if (count[f] == 3)
				snprintf(what, len, "%s.%s[%d] = %g (not finite)",
					 part,
					 field[f], i, n[f][i]);
			else
				snprintf(what, len, "%s.%s[%d][%d] = %g (not finite)",
					 part,
					 field[f], i / 3, i % 3, n[f][i]);
			return 1;
		}
	return 0;
}

/* Why the plugin's output is refused, off the path of a good one: the
 * first number not finite, or a spin_kept outside 0 to 1. */
static int mass_refused(const char *name, const nt_mass_eval *out, double t,
			double heat_load, nt_err *err)
{
	char what[96];
	if (!props_bad(&out->value, "value", what, sizeof what) &&
	    !props_bad(&out->per_second, "per_second", what, sizeof what) &&
	    !props_bad(&out->per_heat, "per_heat", what, sizeof what))
		snprintf(what, sizeof what, "spin_kept = %g (expected 0 to 1)",
			 out->spin_kept);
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
