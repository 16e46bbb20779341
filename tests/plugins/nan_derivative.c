/* nan_derivative.c - the unmodified 13-state formulation whose
 * derivative turns NaN from t = 1 s on (its first velocity component).
 * The canonical state it gives stays finite until a stage state of the
 * integrator holds that NaN: the core must stop the run as unstable,
 * saying the derivative was not finite, wherever it tests it. */
#include <string.h>

#include "common.h"

enum { V = 0, P = 3, W = 6, Q = 9, DIM = 13 };

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	(void)host, (void)cfg;
	*out = calloc(1, sizeof **out); /* keeps nothing of its own */
	if (!*out) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	return NT_OK;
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
	(void)self, (void)y, (void)c, (void)err;
	memcpy(dydt + V, r->V, sizeof r->V);
	memcpy(dydt + P, r->P, sizeof r->P);
	memcpy(dydt + W, r->omega, sizeof r->omega);
	memcpy(dydt + Q, r->q, sizeof r->q);
	if (t >= 1)
		dydt[V] = NAN;
	return NT_OK;
}

static const char *state_name(const nt_instance *self, size_t i)
{
	static const char *const names[DIM] = { "Vx", "Vy", "Vz", "Px", "Py",
		"Pz", "omega1", "omega2", "omega3", "q1", "q2", "q3", "q4" };
	(void)self;
	return i < DIM ? names[i] : NULL;
}

static const nt_formulation_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_FORMULATION,
	.dimension = dimension,
	.enter = enter,
	.to_canonical = to_canonical,
	.derivative = derivative,
	.state_name = state_name,
	.flags = NT_FORMULATION_NO_INERTIA,
};

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_FORMULATION, "nan-derivative", NULL, create, &ops);

TP_ENTRY(desc)
