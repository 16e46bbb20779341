/* legacy_formulation.c - a formulation as a plugin built for ABI 1.0 sees
 * it: descriptor minor 0 and an ops table of the 1.0 size (struct_size =
 * NT_FORMULATION_OPS_SIZE_1_0), the unmodified equations (as quaternion).
 * The table's 1.1 members are set to traps: the core must not read past
 * struct_size, so a splitting integrator has to refuse this formulation
 * instead of calling them.  Built into <build>/tests/splitting only. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"
#include "nutate/rotation.h"

enum { V = 0, P = 3, W = 6, Q = 9, DIM = 13 };

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	(void)host, (void)cfg;
	nt_instance *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	*out = self;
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

static int to_canonical(const nt_instance *self, const double *y,
			nt_canonical *c, nt_err *err)
{
	(void)self, (void)err;
	memcpy(c->V, y + V, sizeof c->V);
	memcpy(c->P, y + P, sizeof c->P);
	memcpy(c->omega, y + W, sizeof c->omega);
	memcpy(c->q, y + Q, sizeof c->q);
	return NT_OK;
}

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	(void)self, (void)t, (void)err;
	memcpy(dydt + V, r->V, sizeof r->V);
	memcpy(dydt + P, r->P, sizeof r->P);
	memcpy(dydt + W, r->omega, sizeof r->omega);
	double dq[4];
	nt_quat_Q_mul(y + Q, c->omega, dq);
	for (int i = 0; i < 4; i++)
		dydt[Q + i] = dq[i] / 2;
	return NT_OK;
}

static int trap_flow(const nt_instance *self, double t, double h,
		     const double *y, double *y_out, const nt_free_env *env,
		     nt_err *err)
{
	(void)self, (void)t, (void)h, (void)y, (void)y_out, (void)env;
	snprintf(err->msg, sizeof err->msg, "legacy-quaternion: the core "
		 "called free_flow, past the 1.0 struct_size");
	return NT_EFAIL;
}

static int trap_kick(const nt_instance *self, double t, const double *y,
		     const nt_perturbation *p, double tau, double *y_out,
		     nt_err *err)
{
	(void)self, (void)t, (void)y, (void)p, (void)tau, (void)y_out;
	snprintf(err->msg, sizeof err->msg, "legacy-quaternion: the core "
		 "called kick, past the 1.0 struct_size");
	return NT_EFAIL;
}

static const nt_formulation_ops ops = {
	.struct_size = NT_FORMULATION_OPS_SIZE_1_0,
	.dimension = dimension,
	.enter = enter,
	.to_canonical = to_canonical,
	.derivative = derivative,
	.free_flow = trap_flow,
	.kick = trap_kick,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = 0,
	.struct_size = sizeof desc,
	.kind = NT_KIND_FORMULATION,
	.name = "legacy-quaternion",
	.version = "1.0",
	.doc = "test: the unmodified equations with an ABI 1.0 ops table",
	.create = create,
	.destroy = destroy,
	.ops = &ops,
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
