/* ablation.c - the mass plugin `ablation`: a heat shield that ablates
 * under the stagnation-point heating.
 *
 *   m(Q) = max(m0 - A Q / H_abl, m_min)
 *
 * Q the heat load (J/m^2, the core's integral of the Sutton-Graves
 * heating rate), A the heated area, H_abl the effective heat of ablation
 * (the energy that removes a unit of mass), m0 and the inertia I0 those
 * of [vehicle].  So the mass-loss rate is A q / H_abl while the mass is
 * above m_min, and zero after.  The inertia and the centre of mass move
 * with the fraction ablated, f = (m0 - m) / (m0 - m_min), between
 * [vehicle]'s and the declared end values:
 *
 *   I = I0 + f (I_end - I0),   cm = f cm_shift along the body x axis.
 *
 * Every value is linear in Q above the floor, so its derivative with
 * respect to Q is its slope there and zero below; nothing depends on the
 * time by itself.  The gas leaves with the surface's velocity (ejecta =
 * surface: it takes its angular momentum away) or despun (it takes none,
 * and the body keeps I omega).  A heated area of 0 leaves the body of [vehicle] to
 * the last bit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"
#include "nutate/rotation.h"

#define SLUG (0.45359237 * 9.80665 / 0.3048) /* kg: lbf s^2/ft */

typedef struct ablation {
	nt_instance base;
	double loss_per_heat;  /* A / H_abl: kg per J/m^2 */
	double m0, m_min;      /* kg */
	double i0[3][3], di[3][3]; /* kg m^2: I0, and I_end - I0 */
	double cm_shift;       /* m, along body x at m_min */
	double spin_kept;      /* nt_mass_eval.spin_kept: 0 or 1 (ejecta) */
} ablation;

static const char *const ejecta_choices[] = { "surface", "despun", NULL };

static const nt_param params[] = {
	{ .key = "heated_area", .type = NT_P_REAL, .unit = "ft^2",
	  .flags = NT_P_REQUIRED | NT_P_RANGE, .min = 0, .max = INFINITY,
	  .doc = "area A whose heating ablates the shield: mass is lost at A "
		 "q / heat_of_ablation, q the stagnation-point heating rate "
		 "(0: no ablation)" },
	{ .key = "heat_of_ablation", .type = NT_P_REAL, .unit = "BTU/lbm",
	  .flags = NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0,
	  .max = INFINITY,
	  .doc = "effective heat of ablation: the heat that removes a unit "
		 "of shield mass" },
	{ .key = "minimum_mass", .type = NT_P_REAL, .unit = "slug",
	  .flags = NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0,
	  .max = INFINITY,
	  .doc = "the mass when the shield is gone (below [vehicle] mass): "
		 "ablation stops there" },
	{ .key = "end_inertia", .type = NT_P_VECTOR, .unit = "slug*ft^2",
	  .count = 3, .flags = NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE,
	  .min = 0, .max = INFINITY,
	  .doc = "moments of inertia Ixx Iyy Izz at minimum_mass, about the "
		 "centre of mass then; between, the inertia moves with the "
		 "mass from [vehicle]'s" },
	{ .key = "end_inertia_products", .type = NT_P_VECTOR,
	  .unit = "slug*ft^2", .count = 3,
	  .default_value = "0 0 0 slug*ft^2",
	  .doc = "products of inertia Ixy Ixz Iyz at minimum_mass" },
	{ .key = "cm_shift", .type = NT_P_REAL, .unit = "ft",
	  .default_value = "0 ft",
	  .doc = "move of the centre of mass along the body x axis (toward "
		 "the nose: positive) at minimum_mass, from [vehicle]'s, "
		 "where the aero moments are taken" },
	{ .key = "ejecta", .type = NT_P_ENUM, .default_value = "surface",
	  .choices = ejecta_choices,
	  .doc = "what the ablated gas takes with it: surface (it leaves with "
		 "the velocity of the surface, carrying its angular momentum "
		 "away: I omega' = M - omega x I omega, the spin of a "
		 "symmetric body stays) or despun (it leaves with no angular "
		 "momentum about the centre of mass: the body keeps H = I "
		 "omega and spins up as its inertia falls)" },
	{ 0 },
};

/* The declared values into self, checked against [vehicle]. */
static int read_params(const nt_host *host, const nt_config *cfg,
		       ablation *self, nt_err *err)
{
	double area, heat, d[3], p[3];
	if (host->get_real(cfg, "heated_area", &area) ||
	    host->get_real(cfg, "heat_of_ablation", &heat) ||
	    host->get_real(cfg, "minimum_mass", &self->m_min) ||
	    host->get_vector(cfg, "end_inertia", d, 3) ||
	    host->get_vector(cfg, "end_inertia_products", p, 3) ||
	    host->get_real(cfg, "cm_shift", &self->cm_shift) ||
	    !host->get_string(cfg, "ejecta")) {
		snprintf(err->msg, sizeof err->msg,
			 "ablation: cannot read its parameters");
		return NT_EINVAL;
	}
	const nt_vehicle *v = host->vehicle;
	self->spin_kept = strcmp(host->get_string(cfg, "ejecta"), "despun") == 0;
	self->loss_per_heat = area / heat;
	if (!isfinite(self->loss_per_heat)) { /* a heat of 1e-320 BTU/lbm */
		(void)NT_REFUSE_KEY(host, cfg, "heat_of_ablation", 0);
		snprintf(err->msg, sizeof err->msg,
			 "ablation: heated_area %g m^2 over heat_of_ablation "
			 "%g J/kg is not finite: the mass would go at no "
			 "finite rate (a larger heat_of_ablation)", area,
			 heat);
		return NT_EINVAL;
	}
	self->m0 = v->mass;
	if (!(self->m_min < self->m0)) {
		(void)NT_REFUSE_KEY(host, cfg, "minimum_mass", 0);
		snprintf(err->msg, sizeof err->msg,
			 "ablation: minimum_mass %g kg (%g slug) is not below "
			 "[vehicle] mass %g kg (%g slug)", self->m_min,
			 self->m_min / SLUG, self->m0, self->m0 / SLUG);
		return NT_EINVAL;
	}
	double end[3][3] = { { d[0], p[0], p[1] },
			     { p[0], d[1], p[2] },
			     { p[1], p[2], d[2] } }, inv[3][3];
	/* the products are blamed when they were given: the diagonal alone
	 * was checked positive by its range */
	const char *key = host->count(cfg, "end_inertia_products")
				  ? "end_inertia_products"
				  : "end_inertia";
	if (nt_mat_invert_spd(NT_CMAT(end), inv)) {
		(void)NT_REFUSE_KEY(host, cfg, key, 0);
		snprintf(err->msg, sizeof err->msg,
			 "ablation: end_inertia and end_inertia_products are "
			 "not positive definite (the products are too large "
			 "for the moments)");
		return NT_EINVAL;
	}
	if (!nt_mat_of_a_body(NT_CMAT(end))) {
		int k = d[0] >= d[1] && d[0] >= d[2] ? 0 : d[1] >= d[2] ? 1 : 2;
		(void)NT_REFUSE_KEY(host, cfg, "end_inertia", 0);
		snprintf(err->msg, sizeof err->msg,
			 "ablation: no rigid body has this end inertia: a "
			 "principal moment is above the sum of the other two "
			 "(%s%g kg*m^2 against %g kg*m^2)",
			 p[0] || p[1] || p[2] ? "with the products; the "
						"diagonal's "
					      : "",
			 d[k], d[(k + 1) % 3] + d[(k + 2) % 3]);
		return NT_EINVAL;
	}
	memcpy(self->i0, v->inertia, sizeof self->i0);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			self->di[i][j] = end[i][j] - v->inertia[i][j];
	return NT_OK;
}

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	if (!host->vehicle) {
		snprintf(err->msg, sizeof err->msg,
			 "ablation: the host gives no vehicle");
		return NT_EINVAL;
	}
	ablation *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	int rc = read_params(host, cfg, self, err);
	if (rc != NT_OK) {
		free(self);
		return rc;
	}
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *self)
{
	free(self);
}

/* The heat load (J/m^2) at which the shield is gone; infinite when
 * nothing ablates. */
static double heat_when_gone(const ablation *self)
{
	return self->loss_per_heat > 0
		       ? (self->m0 - self->m_min) / self->loss_per_heat
		       : INFINITY;
}

/* The kink where the mass reaches minimum_mass, as a guard on the heat
 * load: the core locates it, and no step straddles it. */
static size_t guards(const nt_instance *base, nt_guard *out, size_t max)
{
	const ablation *self = (const ablation *)base;
	double q = heat_when_gone(self);
	if (!isfinite(q))
		return 0;
	if (max >= 1)
		out[0] = (nt_guard){ NT_Q_HEAT_LOAD, q, "shield-gone" };
	return 1;
}

/* The properties at fraction ablated f, and their slopes per J/m^2 at
 * df the slope of f. */
static void props_at(const ablation *self, double f, nt_mass_props *v,
		     double df, nt_mass_props *per_heat)
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			v->inertia[i][j] = self->i0[i][j] + f * self->di[i][j];
			per_heat->inertia[i][j] = df * self->di[i][j];
		}
	v->cm[0] = f * self->cm_shift;
	per_heat->cm[0] = df * self->cm_shift;
}

static int eval(const nt_instance *base, const nt_mass_query *q,
		nt_mass_eval *out, nt_err *err)
{
	const ablation *self = (const ablation *)base;
	(void)err;
	memset(out, 0, sizeof *out);
	double m = self->m0 - self->loss_per_heat * q->heat_load;
	double slope = -self->loss_per_heat; /* dm/dQ */
	/* past the guard, by its side, so that every stage of a step sees
	 * one regime (no guard: nothing ablates, or a host without sides) */
	int guarded = q->side && self->loss_per_heat > 0; /* see guards() */
	if (guarded ? q->side[0] > 0 : !(m > self->m_min)) {
		m = self->m_min;
		slope = 0;
	}
	double span = self->m0 - self->m_min;
	out->value.mass = m;
	out->per_heat.mass = slope;
	out->spin_kept = self->spin_kept;
	props_at(self, (self->m0 - m) / span, &out->value, -slope / span,
		 &out->per_heat);
	return NT_OK;
}

static const nt_mass_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_MASS,
	.eval = eval,
	.flags = NT_MASS_USES_HEAT,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_MASS,
	.name = "ablation",
	.version = "1.0",
	.doc = "an ablating heat shield: mass lost at heated_area q / "
	       "heat_of_ablation down to minimum_mass; inertia and centre of "
	       "mass moved with the mass toward declared end values",
	.params = params,
	.create = create,
	.destroy = destroy,
	.guards = guards,
	.ops = &ops,
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
