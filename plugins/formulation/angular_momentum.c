/* angular_momentum.c - the spec's "alternative 1" (13 states):
 * state (V, P, H1, Ah, Ph, A1, A2, P1, P2) with
 *     H = (H1, Ah sin Ph, Ah cos Ph)        body angular momentum, omega = I^-1 H
 *     q = (A1 sin P1, A2 cos P2, A2 sin P2, A1 cos P1)   relative to an
 *                                            auxiliary inertial frame
 * A fast roll about the body x axis makes P1, P2 (and, torque-free, Ph)
 * grow linearly instead of oscillating, which is the point of the
 * transformation.  The auxiliary frame keeps A1, A2 away from zero
 * (amplitude_phase.h); Ah = 0 (no pitch or yaw rate) cannot be
 * represented and is refused. */
#include <stdlib.h>
#include <string.h>

#include "amplitude_phase.h"

#define NAME "angular-momentum"

enum { V = 0, P = 3, H1 = 6, AH = 7, PH = 8, AMP = 9, DIM = 13 };

/* Below this |Ah|/|H| the phase Ph is numerically meaningless. */
#define AH_RELATIVE_MIN 1e-12

typedef struct angular_momentum {
	nt_instance base;
	ap_frame frame;
	double inertia[3][3], inertia_inv[3][3]; /* copied from the vehicle */
} angular_momentum;

static const nt_param params[] = {
	AP_THRESHOLD_PARAM,
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	if (!host->vehicle) {
		snprintf(err->msg, sizeof err->msg,
			 NAME ": the host gives no vehicle inertia");
		return NT_EINVAL;
	}
	angular_momentum *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	int rc = ap_read_threshold(host, cfg, NAME, &self->frame, err);
	if (rc != NT_OK) {
		free(self);
		return rc;
	}
	memcpy(self->inertia, host->vehicle->inertia, sizeof self->inertia);
	memcpy(self->inertia_inv, host->vehicle->inertia_inv,
	       sizeof self->inertia_inv);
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

/* NT_ESINGULAR unless |Ah| > AH_RELATIVE_MIN |H|. */
static int ah_check(double h1, double ah, nt_err *err)
{
	double hn = hypot(h1, ah);
	if (!isfinite(hn)) {
		snprintf(err->msg, sizeof err->msg,
			 NAME ": the angular momentum is not finite");
		return NT_ERANGE;
	}
	if (fabs(ah) > AH_RELATIVE_MIN * hn)
		return NT_OK;
	snprintf(err->msg, sizeof err->msg,
		 NAME ": no pitch or yaw rate (Ah = 0): the phase Ph is "
		      "undefined; use formulation 'quaternion' here "
		      "(|Ah|/|H| = %.3g)",
		 hn > 0 ? fabs(ah) / hn : 0.0);
	return NT_ESINGULAR;
}

/* Enter with the body's inertia at t: H = I omega (body axes). */
static int enter_with(angular_momentum *self, double t, const nt_canonical *c,
		      const double inertia[3][3], double *y, nt_err *err)
{
	nt_instance *base = &self->base;
	double h[3], q_aux[4];
	nt_mat_vec(inertia, c->omega, h);
	double ah = hypot(h[1], h[2]);
	int rc = ah_check(h[0], ah, err);
	if (rc == NT_OK)
		rc = ap_enter_attitude(&self->frame, base, NAME, t, c, y + AMP,
				       q_aux, err);
	if (rc != NT_OK)
		return rc;
	memcpy(y + V, c->V, sizeof c->V);
	memcpy(y + P, c->P, sizeof c->P);
	y[H1] = h[0];
	y[AH] = ah;
	y[PH] = atan2(h[1], h[2]);
	return NT_OK;
}

static int enter(nt_instance *base, double t, const nt_canonical *c,
		 double *y, nt_err *err)
{
	angular_momentum *self = (angular_momentum *)base;
	return enter_with(self, t, c, NT_CMAT(self->inertia), y, err);
}

/* ABI 1.6: a body whose inertia varies; H is the body's, whatever I. */
static int enter_body(nt_instance *base, double t, const nt_canonical *c,
		      const nt_vehicle *body, double *y, nt_err *err)
{
	return enter_with((angular_momentum *)base, t, c,
			  NT_CMAT(body->inertia), y, err);
}

/* What one evaluation computes of y once (ABI 1.7): H2 and H3, and the
 * auxiliary quaternion of the amplitudes and phases. */
enum { KEEP_H2 = 0, KEEP_H3 = 1, KEEP_Q = 2, KEEP_N = 6 };
_Static_assert(KEEP_N <= NT_FORMULATION_KEEP_MAX, "what an evaluation keeps");

/* The canonical state, the body rates omega = I^-1 H by inertia_inv;
 * keep: H2, H3 and the auxiliary q on the way (KEEP_*). */
static void canonical_with(const angular_momentum *self, const double *y,
			   const double inertia_inv[3][3], nt_canonical *c,
			   double keep[KEEP_N])
{
	double h[3] = { y[H1], y[AH] * sin(y[PH]), y[AH] * cos(y[PH]) };
	memcpy(c->V, y + V, sizeof c->V);
	memcpy(c->P, y + P, sizeof c->P);
	nt_mat_vec(inertia_inv, h, c->omega);
	keep[KEEP_H2] = h[1];
	keep[KEEP_H3] = h[2];
	ap_to_quat(y + AMP, keep + KEEP_Q);
	ap_frame_to_gc(&self->frame, keep + KEEP_Q, c->q);
}

static int to_canonical(const nt_instance *base, const double *y,
			nt_canonical *c, nt_err *err)
{
	const angular_momentum *self = (const angular_momentum *)base;
	double keep[KEEP_N];
	(void)err;
	canonical_with(self, y, NT_CMAT(self->inertia_inv), c, keep);
	return NT_OK;
}

static int to_canonical_body(const nt_instance *base, const double *y,
			     const nt_vehicle *body, nt_canonical *c,
			     nt_err *err)
{
	double keep[KEEP_N];
	(void)err;
	canonical_with((const angular_momentum *)base, y,
		       NT_CMAT(body->inertia_inv), c, keep);
	return NT_OK;
}

static int to_canonical_keep(const nt_instance *base, const double *y,
			     const nt_vehicle *body, nt_canonical *c,
			     double *keep, nt_err *err)
{
	const angular_momentum *self = (const angular_momentum *)base;
	(void)err;
	canonical_with(self, y,
		       body ? NT_CMAT(body->inertia_inv)
			    : NT_CMAT(self->inertia_inv),
		       c, keep);
	return NT_OK;
}

/* dy/dt with H2, H3 and the auxiliary q of y in keep (KEEP_*). */
static int derivative_kept(const nt_instance *self, double t, const double *y,
			   const nt_canonical *c, const nt_canonical_rates *r,
			   const double *keep, double *dydt, nt_err *err)
{
	(void)self, (void)t;
	/* Only an exact zero breaks the divisions; check() refuses small
	 * values between steps, with the same message. */
	int rc = y[AH] == 0 ? ah_check(y[H1], y[AH], err) : NT_OK;
	if (rc == NT_OK)
		rc = ap_amplitudes_usable(y + AMP, NAME, err);
	if (rc != NT_OK)
		return rc;
	memcpy(dydt + V, r->V, sizeof r->V);
	memcpy(dydt + P, r->P, sizeof r->P);
	/* H2, H3 and q from the state itself, unnormalised. */
	dydt[H1] = r->H[0];
	ap_polar_rate(keep[KEEP_H2], keep[KEEP_H3], r->H[1], r->H[2], y[AH],
		      &dydt[AH], &dydt[PH]);
	/* q' = Q(q) omega / 2 holds in any inertial frame (amplitude_phase.h),
	 * so the auxiliary q moves with the same body rates. */
	double dq[4];
	nt_quat_Q_mul(keep + KEEP_Q, c->omega, dq);
	for (int i = 0; i < 4; i++)
		dq[i] /= 2;
	ap_rates(keep + KEEP_Q, dq, y + AMP, dydt + AMP);
	return NT_OK;
}

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	double keep[KEEP_N];
	keep[KEEP_H2] = y[AH] * sin(y[PH]);
	keep[KEEP_H3] = y[AH] * cos(y[PH]);
	ap_to_quat(y + AMP, keep + KEEP_Q);
	return derivative_kept(self, t, y, c, r, keep, dydt, err);
}

static int check(const nt_instance *base, double t, const double *y,
		 nt_err *err)
{
	const angular_momentum *self = (const angular_momentum *)base;
	(void)t;
	int rc = ah_check(y[H1], y[AH], err);
	return rc != NT_OK ? rc :
			     ap_check_amplitudes(&self->frame, y + AMP, NAME, err);
}

static const char *state_name(const nt_instance *self, size_t i)
{
	static const char *const names[DIM] = { "Vx", "Vy", "Vz", "Px", "Py",
		"Pz", "H1", "Ah", "Ph", "A1", "A2", "P1", "P2" };
	(void)self;
	return i < DIM ? names[i] : NULL;
}

/* ABI 1.9: of the rates, H' (body axes) alone; omega and q' are the
 * formulation's own. */
static unsigned rates_read(const nt_instance *self)
{
	(void)self;
	return NT_RATE_H;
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
	.enter_body = enter_body,
	.to_canonical_body = to_canonical_body,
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
	.doc = "alternative 1 (13 states): V, P, angular momentum H1, Ah, Ph, "
	       "attitude amplitudes and phases A1, A2, P1, P2",
	.params = params,
	.create = create,
	.destroy = destroy,
	.ops = &ops,
	.flags = NT_PLUGIN_NO_HOST_MASS, /* keeps the inertia, not the mass */
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
