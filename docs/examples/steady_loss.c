/* steady_loss.c - an example mass plugin (docs/plugin-guide.md): a body
 * that sheds mass at a constant rate (a vented propellant, an outgassing
 * coat) until a floor, its inertia shrinking in proportion:
 *     m(t) = max(m0 - rate t, floor),   I(t) = I0 m(t) / m0
 * m0 and I0 are [vehicle]'s.  It reads the time alone, not the heat
 * load, so it needs no nose radius.  The floor is a kink in m(t): a
 * guard on the time marks it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nutate/plugin.h>

typedef struct steady_loss {
	nt_instance base;
	double rate, floor; /* kg/s, kg */
	double m0, i0[3][3]; /* [vehicle]'s, read at create */
} steady_loss;

static const nt_param params[] = {
	{ .key = "rate", .type = NT_P_REAL, .unit = "slug/s",
	  .flags = NT_P_REQUIRED | NT_P_RANGE, .min = 0, .max = INFINITY,
	  .doc = "mass shed per second" },
	{ .key = "floor", .type = NT_P_REAL, .unit = "slug",
	  .flags = NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0,
	  .max = INFINITY, .doc = "the mass below which nothing more is shed" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	steady_loss *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (host->get_real(cfg, "rate", &self->rate) ||
	    host->get_real(cfg, "floor", &self->floor)) {
		snprintf(err->msg, sizeof err->msg, "cannot read parameters");
		free(self);
		return NT_EINVAL;
	}
	self->m0 = host->vehicle->mass;
	memcpy(self->i0, host->vehicle->inertia, sizeof self->i0);
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *self)
{
	free(self);
}

/* The time (s) at which the mass reaches the floor; infinite when it
 * never does. */
static double time_at_floor(const steady_loss *self)
{
	return self->rate > 0 && self->m0 > self->floor
		       ? (self->m0 - self->floor) / self->rate
		       : INFINITY;
}

/* The kink where the mass reaches the floor, as a guard on the time:
 * the core locates it, and no step straddles it. */
static size_t guards(const nt_instance *base, nt_guard *out, size_t max)
{
	double t = time_at_floor((const steady_loss *)base);
	if (!isfinite(t))
		return 0;
	if (max >= 1)
		out[0] = (nt_guard){ NT_Q_TIME, t, "floor-reached" };
	return 1;
}

/* The properties at q->t and their partial derivatives: with respect
 * to the time (per_second) and to the heat load (per_heat: none here).
 * Past the floor by the guard's side, not by the mass computed, so that
 * every stage of a step sees one regime. */
static int eval(const nt_instance *base, const nt_mass_query *q,
		nt_mass_eval *out, nt_err *err)
{
	const steady_loss *self = (const steady_loss *)base;
	(void)err;
	/* cm 0, every derivative 0, and spin_kept 0: the mass lost leaves
	 * with the body's velocity where it was, taking its angular momentum */
	memset(out, 0, sizeof *out);
	double m = self->m0 - self->rate * q->t, dm = -self->rate;
	int guarded = q->side && isfinite(time_at_floor(self));
	int floored = guarded ? q->side[0] > 0 : m < self->floor;
	if (floored)
		m = self->floor, dm = 0;
	out->value.mass = m;
	out->per_second.mass = dm;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			out->value.inertia[i][j] = self->i0[i][j] * m / self->m0;
			out->per_second.inertia[i][j] =
				self->i0[i][j] * dm / self->m0;
		}
	return NT_OK;
}

static const nt_mass_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_MASS,
	.eval = eval,
	.flags = 0, /* not constant; reads no heat load */
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_MASS,
	.name = "steady-loss",
	.version = "1.0",
	.doc = "example: mass shed at a constant rate down to a floor, the "
	       "inertia in proportion",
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
