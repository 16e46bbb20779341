/* quaternion_rate.c - the spec's "alternative 2" (14 states):
 * state (V, P, A1', A2', P1', P2', A1, A2, P1, P2): the attitude
 *     q = (A1 sin P1, A2 cos P2, A2 sin P2, A1 cos P1)
 * relative to an auxiliary inertial frame (amplitude_phase.h), and the
 * rates of its amplitudes and phases in place of the body rates, which are
 * recovered as omega = 2 Q(q)^T q' / |q|^2 (errata 7).  The second-order
 * equations come from q'' = (Q(q') omega + Q(q) omega') / 2 (errata 8). */
#include <stdlib.h>
#include <string.h>

#include "amplitude_phase.h"

#define NAME "quaternion-rate"

enum { V = 0, P = 3, DA = 6, AMP = 10, DIM = 14 };

typedef struct quaternion_rate {
	nt_instance base;
	ap_frame frame;
} quaternion_rate;

static const nt_param params[] = {
	AP_THRESHOLD_PARAM,
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	quaternion_rate *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	int rc = ap_read_threshold(host, cfg, NAME, &self->frame, err);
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

static size_t dimension(const nt_instance *self)
{
	(void)self;
	return DIM;
}

static int enter(nt_instance *base, double t, const nt_canonical *c,
		 double *y, nt_err *err)
{
	quaternion_rate *self = (quaternion_rate *)base;
	double q[4], dq[4];
	int rc = ap_enter_attitude(&self->frame, base, NAME, t, c, y + AMP, q,
				   err);
	if (rc != NT_OK)
		return rc;
	memcpy(y + V, c->V, sizeof c->V);
	memcpy(y + P, c->P, sizeof c->P);
	/* Body rates are the same in every inertial frame, so q' of the
	 * auxiliary q is Q(q) omega / 2 with the canonical omega. */
	nt_quat_Q_mul(q, c->omega, dq);
	for (int i = 0; i < 4; i++)
		dq[i] /= 2;
	ap_rates(q, dq, y + AMP, y + DA);
	return NT_OK;
}

/* omega = 2 Q(q)^T q' / |q|^2; exact inverse of q' = Q(q) omega / 2
 * because Q^T Q = |q|^2 I. */
static void body_rates(const double q[4], const double dq[4], double w[3])
{
	double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
	nt_quat_Qt_mul(q, dq, w);
	for (int i = 0; i < 3; i++)
		w[i] *= 2 / n2;
}

/* What one evaluation computes of y once (ABI 1.7): q and q' of the
 * amplitudes and phases and their rates. */
enum { KEEP_Q = 0, KEEP_DQ = 4, KEEP_N = 8 };
_Static_assert(KEEP_N <= NT_FORMULATION_KEEP_MAX, "what an evaluation keeps");

static int to_canonical_keep(const nt_instance *base, const double *y,
			     const nt_vehicle *body, nt_canonical *c,
			     double *keep, nt_err *err)
{
	const quaternion_rate *self = (const quaternion_rate *)base;
	double *q = keep + KEEP_Q, *dq = keep + KEEP_DQ;
	(void)body, (void)err; /* the state holds the rates, not H */
	memcpy(c->V, y + V, sizeof c->V);
	memcpy(c->P, y + P, sizeof c->P);
	ap_to_quat_rate(y + AMP, y + DA, q, dq);
	body_rates(q, dq, c->omega);
	ap_frame_to_gc(&self->frame, q, c->q);
	return NT_OK;
}

static int to_canonical(const nt_instance *base, const double *y,
			nt_canonical *c, nt_err *err)
{
	double keep[KEEP_N];
	return to_canonical_keep(base, y, NULL, c, keep, err);
}

/* dy/dt with q and q' of y in keep (KEEP_*). */
static int derivative_kept(const nt_instance *self, double t, const double *y,
			   const nt_canonical *c, const nt_canonical_rates *r,
			   const double *keep, double *dydt, nt_err *err)
{
	(void)self, (void)t;
	int rc = ap_amplitudes_usable(y + AMP, NAME, err);
	if (rc != NT_OK)
		return rc;
	memcpy(dydt + V, r->V, sizeof r->V);
	memcpy(dydt + P, r->P, sizeof r->P);
	memcpy(dydt + AMP, y + DA, 4 * sizeof *y);
	/* q, q' from the state itself (unnormalised); c->omega is the
	 * omega of body_rates() from the same q, q'. */
	const double *q = keep + KEEP_Q, *dq = keep + KEEP_DQ;
	double ddq[4], u[4];
	nt_quat_Q_mul(dq, c->omega, ddq);
	nt_quat_Q_mul(q, r->omega, u);
	for (int i = 0; i < 4; i++)
		ddq[i] = (ddq[i] + u[i]) / 2;
	ap_accels(q, dq, ddq, y + AMP, y + DA, dydt + DA);
	return NT_OK;
}

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	double keep[KEEP_N];
	ap_to_quat_rate(y + AMP, y + DA, keep + KEEP_Q, keep + KEEP_DQ);
	return derivative_kept(self, t, y, c, r, keep, dydt, err);
}

static int check(const nt_instance *base, double t, const double *y,
		 nt_err *err)
{
	const quaternion_rate *self = (const quaternion_rate *)base;
	(void)t;
	return ap_check_amplitudes(&self->frame, y + AMP, NAME, err);
}

static const char *state_name(const nt_instance *self, size_t i)
{
	static const char *const names[DIM] = { "Vx", "Vy", "Vz", "Px", "Py",
		"Pz", "A1'", "A2'", "P1'", "P2'", "A1", "A2", "P1", "P2" };
	(void)self;
	return i < DIM ? names[i] : NULL;
}

/* ABI 1.9: of the rates, omega' alone; q' is the formulation's own. */
static unsigned rates_read(const nt_instance *self)
{
	(void)self;
	return NT_RATE_OMEGA;
}

static const nt_formulation_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_FORMULATION,
	.dimension = dimension,
	.enter = enter,
	.to_canonical = to_canonical,
	.derivative = derivative,
	.check = check,
	.state_name = state_name,
	.flags = NT_FORMULATION_NO_INERTIA, /* the state holds omega */
	.to_canonical_keep = to_canonical_keep,
	.derivative_kept = derivative_kept,
	.rates_read = rates_read,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_FORMULATION,
	.name = NAME,
	.version = "1.0",
	.doc = "alternative 2 (14 states): V, P, attitude amplitudes and "
	       "phases A1, A2, P1, P2 and their rates",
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
