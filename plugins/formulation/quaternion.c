/* quaternion.c - the unmodified 13-state equations of motion:
 * state (P, V, q, omega), the spec's "unmodified formulation".
 * The core computes all physics; the state is the canonical one, laid
 * out as nt_canonical, so the core reads it as that (ABI 1.8) and this
 * plugin's copies in and out serve only where it asks them, and the
 * option that renormalises q. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"
#include "nutate/rotation.h"

/* nt_canonical's order (state_is_canonical) */
enum { P = 0, V = 3, Q = 6, W = 10, DIM = 13 };

typedef struct quaternion {
	nt_instance base;
	int normalise; /* renormalise q when leaving the state (option) */
} quaternion;

static const nt_param params[] = {
	{ .key = "normalise", .type = NT_P_BOOL, .default_value = "false",
	  .doc = "build the canonical quaternion from q/|q| (the attitude is "
		 "that of q/|q| either way; this only hides the norm drift)" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	quaternion *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (host->get_bool(cfg, "normalise", &self->normalise) != 0) {
		snprintf(err->msg, sizeof err->msg, "cannot read 'normalise'");
		free(self);
		return NT_EINVAL;
	}
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *self)
{
	free(self);
}

static size_t dimension(const nt_instance *self)
{
	(void)self;
	return DIM;
}

static int enter(nt_instance *self, double t, const nt_canonical *c,
		 double *y, nt_err *err)
{
	(void)self, (void)t, (void)err;
	memcpy(y + V, c->V, sizeof c->V);
	memcpy(y + P, c->P, sizeof c->P);
	memcpy(y + W, c->omega, sizeof c->omega);
	memcpy(y + Q, c->q, sizeof c->q);
	return NT_OK;
}

static int to_canonical(const nt_instance *base, const double *y,
			nt_canonical *c, nt_err *err)
{
	const quaternion *self = (const quaternion *)base;
	(void)err;
	memcpy(c->V, y + V, sizeof c->V);
	memcpy(c->P, y + P, sizeof c->P);
	memcpy(c->omega, y + W, sizeof c->omega);
	memcpy(c->q, y + Q, sizeof c->q);
	if (self->normalise) {
		double n = nt_quat_norm(c->q);
		for (int i = 0; i < 4; i++)
			c->q[i] /= n;
	}
	return NT_OK;
}

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	(void)t, (void)err;
	memcpy(dydt + V, r->V, sizeof r->V);
	memcpy(dydt + P, r->P, sizeof r->P);
	memcpy(dydt + W, r->omega, sizeof r->omega);
	/* q' = Q(q) omega / 2 with the state's own q: the unmodified
	 * equations let |q| drift, which the thesis studies.  Unless q is
	 * renormalised on the way out, c->q is the state's q, and the core's
	 * r->q is exactly that rate. */
	if (!((const quaternion *)self)->normalise) {
		memcpy(dydt + Q, r->q, sizeof r->q);
		return NT_OK;
	}
	double dq[4];
	nt_quat_Q_mul(y + Q, c->omega, dq);
	for (int i = 0; i < 4; i++)
		dydt[Q + i] = dq[i] / 2;
	return NT_OK;
}

static const char *state_name(const nt_instance *self, size_t i)
{
	static const char *const names[DIM] = { "Px", "Py", "Pz", "Vx", "Vy",
		"Vz", "q1", "q2", "q3", "q4", "omega1", "omega2", "omega3" };
	(void)self;
	return i < DIM ? names[i] : NULL;
}

/* ABI 1.8: y is the canonical state, its derivative the canonical
 * rates, unless q is renormalised on the way out. */
static int state_is_canonical(const nt_instance *self)
{
	return !((const quaternion *)self)->normalise;
}

/* ABI 1.9: omega', and q' unless q is renormalised (then its own). */
static unsigned rates_read(const nt_instance *self)
{
	return ((const quaternion *)self)->normalise ? NT_RATE_OMEGA
						      : NT_RATE_OMEGA | NT_RATE_Q;
}

static const nt_formulation_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_FORMULATION,
	.dimension = dimension,
	.enter = enter,
	.to_canonical = to_canonical,
	.derivative = derivative,
	.state_name = state_name,
	.flags = NT_FORMULATION_NO_INERTIA, /* the state holds omega */
	.state_is_canonical = state_is_canonical,
	.rates_read = rates_read,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_FORMULATION,
	.name = "quaternion",
	.version = "1.0",
	.doc = "unmodified 13-state equations: P, V, quaternion, body rates",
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
