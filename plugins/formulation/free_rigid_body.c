/* free_rigid_body.c - a 13-state formulation for the splitting integrators:
 * state (V, P, H, q) with H the angular momentum in INERTIAL axes (constant
 * in torque-free motion) and q the attitude quaternion (q4 scalar).
 *
 * It offers the ABI 1.1 operations of nt_formulation_ops:
 *  - free_flow: the exact torque-free rotation of the rigid body (closed
 *    form, torque_free.h: trigonometric for an axially symmetric body,
 *    Jacobi elliptic functions and Carlson's R_J for any other, so that
 *    I_yy != I_zz is carried exactly, not kicked), and the translation
 *    under the planet's gravity (the core's, through env) by Nystrom's
 *    fourth-order method at sub-steps of at most gravity_substep;
 *  - kick: V += tau F/m, H += tau T^T M (the aerodynamic loads frozen,
 *    in inertial axes).
 * With every other integrator it is an ordinary formulation:
 * V' = g + T^T F/m, P' = V, H' = T^T M, q' = Q(q) omega / 2, with
 * omega = I^-1 T(q/|q|) H.  See docs/formulations.md. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"
#include "nutate/rotation.h"
#include "torque_free.h"

enum { V = 0, P = 3, H = 6, Q = 9, DIM = 13 };

typedef struct free_rigid_body {
	nt_instance base;
	double inertia[3][3], inertia_inv[3][3];
	tf_body body;
	double substep; /* s: the longest step of the gravity drift */
} free_rigid_body;

static const nt_param params[] = {
	{ .key = "gravity_substep", .type = NT_P_REAL, .unit = "s",
	  .default_value = "2 s",
	  .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0, .max = 1e6,
	  .doc = "longest step of the translational motion under gravity "
		 "inside one free flow (splitting integrators only): a free "
		 "flow of h takes ceil(|h| / gravity_substep) steps of "
		 "Nystrom's fourth-order method, each three gravity "
		 "evaluations and no force assembly" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	free_rigid_body *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (host->get_real(cfg, "gravity_substep", &self->substep) != 0) {
		snprintf(err->msg, sizeof err->msg,
			 "cannot read 'gravity_substep'");
		free(self);
		return NT_EINVAL;
	}
	memcpy(self->inertia, host->vehicle->inertia, sizeof self->inertia);
	memcpy(self->inertia_inv, host->vehicle->inertia_inv,
	       sizeof self->inertia_inv);
	tf_body_init(NT_CMAT(self->inertia), &self->body);
	if (!(self->body.I[0] > 0 && self->body.I[1] > 0 &&
	      self->body.I[2] > 0)) {
		snprintf(err->msg, sizeof err->msg,
			 "free-rigid-body: the principal moments of inertia "
			 "%g %g %g kg m^2 are not all positive",
			 self->body.I[0], self->body.I[1], self->body.I[2]);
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

/* The state from the canonical one, H = T^T I omega with the body's
 * inertia at t. */
static void state_of(const nt_canonical *c, const double inertia[3][3],
		     double *y)
{
	double T[3][3], hb[3];
	memcpy(y + V, c->V, sizeof c->V);
	memcpy(y + P, c->P, sizeof c->P);
	memcpy(y + Q, c->q, sizeof c->q);
	nt_quat_to_matrix(c->q, T);
	nt_mat_vec(inertia, c->omega, hb);
	nt_mat_t_vec(NT_CMAT(T), hb, y + H);
}

/* The canonical state; omega = I^-1 T(q/|q|) H, the body rates from the
 * inertial momentum. */
static void canonical_of(const double *y, const double inertia_inv[3][3],
			 nt_canonical *c)
{
	double T[3][3];
	memcpy(c->V, y + V, sizeof c->V);
	memcpy(c->P, y + P, sizeof c->P);
	memcpy(c->q, y + Q, sizeof c->q);
	nt_omega_of_momentum(y + Q, y + H, inertia_inv, T, c->omega);
}

static int enter(nt_instance *base, double t, const nt_canonical *c,
		 double *y, nt_err *err)
{
	(void)t, (void)err;
	state_of(c, NT_CMAT(((const free_rigid_body *)base)->inertia), y);
	return NT_OK;
}

static int to_canonical(const nt_instance *base, const double *y,
			nt_canonical *c, nt_err *err)
{
	(void)err;
	canonical_of(y, NT_CMAT(((const free_rigid_body *)base)->inertia_inv),
		     c);
	return NT_OK;
}

/* ABI 1.6: a body whose inertia varies.  H is inertial and changes only
 * by the moment (the inertia's change leaves it), so only the maps to
 * and from the body rates read the body. */
static int enter_body(nt_instance *base, double t, const nt_canonical *c,
		      const nt_vehicle *body, double *y, nt_err *err)
{
	(void)base, (void)t, (void)err;
	state_of(c, NT_CMAT(body->inertia), y);
	return NT_OK;
}

static int to_canonical_body(const nt_instance *base, const double *y,
			     const nt_vehicle *body, nt_canonical *c,
			     nt_err *err)
{
	(void)base, (void)err;
	canonical_of(y, NT_CMAT(body->inertia_inv), c);
	return NT_OK;
}

static int derivative(const nt_instance *base, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	double T[3][3];
	(void)base, (void)t, (void)err;
	memcpy(dydt + V, r->V, sizeof r->V);
	memcpy(dydt + P, r->P, sizeof r->P);
	/* H_inertial' = T^T M: the moment itself (ABI 1.6), the gyroscopic
	 * term of H' being no torque */
	nt_quat_to_matrix(y + Q, T);
	nt_mat_t_vec(NT_CMAT(T), r->moment, dydt + H);
	double dq[4];
	nt_quat_Q_mul(y + Q, c->omega, dq);
	for (int i = 0; i < 4; i++)
		dydt[Q + i] = dq[i] / 2;
	return NT_OK;
}

/* (P, V) under gravity alone for h, by n steps of Nystrom's fourth-order
 * method for P'' = g(P) (Hairer, Norsett and Wanner, Solving ODEs I,
 * II.14): three gravity evaluations a step, where classic RK4 on the
 * first-order system (P, V) takes four for the same order.  On the thesis
 * trajectory at 2 s steps its position is RK4's to the last bit (5e-8 ft
 * from the two-body solution either way) and its velocity error 1.1e-10
 * against RK4's 0.9e-10 ft/s. */
static void drift(const nt_free_env *env, double h, long n, double p[3],
		  double v[3])
{
	double dt = h / (double)n;
	for (long s = 0; s < n; s++) {
		double k1[3], k2[3], k3[3], pt[3];
		env->gravity(env, p, k1);
		for (int i = 0; i < 3; i++)
			pt[i] = p[i] + dt / 2 * v[i] + dt * dt / 8 * k1[i];
		env->gravity(env, pt, k2);
		for (int i = 0; i < 3; i++)
			pt[i] = p[i] + dt * v[i] + dt * dt / 2 * k2[i];
		env->gravity(env, pt, k3);
		for (int i = 0; i < 3; i++) {
			p[i] += dt * v[i] + dt * dt / 6 * (k1[i] + 2 * k2[i]);
			v[i] += dt / 6 * (k1[i] + 4 * k2[i] + k3[i]);
		}
	}
}

static int free_flow(const nt_instance *base, double t, double h,
		     const double *y, double *y_out, const nt_free_env *env,
		     nt_err *err)
{
	const free_rigid_body *self = (const free_rigid_body *)base;
	(void)t;
	if (!env || env->struct_size < offsetof(nt_free_env, body) ||
	    !env->gravity) {
		snprintf(err->msg, sizeof err->msg,
			 "free-rigid-body: the core gave no gravity to the "
			 "free flow");
		return NT_EINVAL;
	}
	memcpy(y_out, y, DIM * sizeof *y);
	if (h == 0)
		return NT_OK;
	long n = (long)ceil(fabs(h) / self->substep);
	drift(env, h, n < 1 ? 1 : n, y_out + P, y_out + V);
	/* the rotation: H (inertial) is constant, the attitude turns; a
	 * varying body turns with the inertia the core holds over the flow */
	double mb[3], q1[4];
	tf_step st;
	tf_body held;
	const nt_vehicle *body = NT_FREE_ENV_BODY(env);
	if (body)
		tf_body_init(NT_CMAT(body->inertia), &held);
	nt_quat_turn(y + Q, y + H, mb);
	tf_flow(body ? &held : &self->body, mb, h, &st);
	tf_quat_mul(st.q, y + Q, q1);
	/* the sign that keeps q continuous across small steps, q1 . q >= 0:
	 * q1 . q is the increment's scalar part times |q|^2 */
	for (int i = 0; i < 4; i++)
		y_out[Q + i] = st.q[3] < 0 ? -q1[i] : q1[i];
	return NT_OK;
}

static int kick(const nt_instance *base, double t, const double *y,
		const nt_perturbation *p, double tau, double *y_out, nt_err *err)
{
	(void)base, (void)t, (void)err;
	if (y_out != y)
		memcpy(y_out, y, DIM * sizeof *y);
	for (int i = 0; i < 3; i++) { /* H is inertial, as p->moment */
		y_out[V + i] += tau * p->accel[i];
		y_out[H + i] += tau * p->moment[i];
	}
	return NT_OK;
}

static const char *state_name(const nt_instance *self, size_t i)
{
	static const char *const names[DIM] = { "Vx", "Vy", "Vz", "Px", "Py",
		"Pz", "Hx", "Hy", "Hz", "q1", "q2", "q3", "q4" };
	(void)self;
	return i < DIM ? names[i] : NULL;
}

/* ABI 1.9: none of the rotational rates: H' is the moment, turned to
 * inertial axes, and q' the formulation's own. */
static unsigned rates_read(const nt_instance *self)
{
	(void)self;
	return 0;
}

/* ABI 1.10: V, P, H (inertial) and q are the canonical numbers as they
 * are (to_canonical copies them and computes omega from H as
 * nt_omega_of_momentum does, with the vehicle's inertia), and the kick
 * adds to V and H alone. */
static void state_layout(const nt_instance *self, nt_state_layout *layout)
{
	(void)self;
	*layout = (nt_state_layout){ .P = P, .V = V, .q = Q, .H = H,
				     .plain_kick = 1, .omega_of_H = 1 };
}

/* FREE_RIGID_BODY_AS_1_9: the test suite builds this file a second time
 * as a plugin of ABI 1.9 sees it (named free-rigid-body-1.9, its table
 * without state_layout), to fly the same numbers through the core's
 * other paths (tests/splitting). */
#ifdef FREE_RIGID_BODY_AS_1_9
#define FRB_NAME "free-rigid-body-1.9"
#define FRB_MINOR 9
#define FRB_OPS_SIZE offsetof(nt_formulation_ops, state_layout)
#else
#define FRB_NAME "free-rigid-body"
#define FRB_MINOR NT_ABI_MINOR
#define FRB_OPS_SIZE sizeof(nt_formulation_ops)
#endif

static const nt_formulation_ops ops = {
	.struct_size = FRB_OPS_SIZE,
	.kind = NT_KIND_FORMULATION,
	.dimension = dimension,
	.enter = enter,
	.to_canonical = to_canonical,
	.derivative = derivative,
	.state_name = state_name,
	.free_flow = free_flow,
	.kick = kick,
	.enter_body = enter_body,
	.to_canonical_body = to_canonical_body,
	.rates_read = rates_read,
	.state_layout = state_layout,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = FRB_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_FORMULATION,
	.name = FRB_NAME,
	.version = "1.0",
	.doc = "13 states V, P, inertial angular momentum, quaternion; exact "
	       "torque-free flow and kicks for the splitting integrators",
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
