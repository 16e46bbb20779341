/* lying_kick.c - a 13-state formulation for the splitting integrators
 * (V, P, inertial H, q, as free-rigid-body's) whose state_layout (ABI
 * 1.10) promises a plain kick, V += tau a and H += tau M, while its kick
 * also turns q.  The core would kick the state itself and fly another
 * attitude than the formulation's own calls; it must hold the promise to
 * the kick when the formulation is entered and refuse it there.  It is
 * never flown: its derivative and free flow fail. */
#include <string.h>

#include "common.h"
#include "nutate/rotation.h"

enum { V = 0, P = 3, H = 6, Q = 9, DIM = 13 };

static size_t dimension(const nt_instance *self)
{
	(void)self;
	return DIM;
}

static int enter(nt_instance *self, double t, const nt_canonical *c,
		 double *y, nt_err *err)
{
	double T[3][3], hb[3];
	(void)t, (void)err;
	memcpy(y + V, c->V, sizeof c->V);
	memcpy(y + P, c->P, sizeof c->P);
	memcpy(y + Q, c->q, sizeof c->q);
	nt_quat_to_matrix(c->q, T);
	nt_mat_vec(NT_CMAT(self->host->vehicle->inertia), c->omega, hb);
	nt_mat_t_vec(NT_CMAT(T), hb, y + H);
	return NT_OK;
}

static int to_canonical(const nt_instance *self, const double *y,
			nt_canonical *c, nt_err *err)
{
	double T[3][3];
	(void)err;
	memcpy(c->V, y + V, sizeof c->V);
	memcpy(c->P, y + P, sizeof c->P);
	memcpy(c->q, y + Q, sizeof c->q);
	nt_omega_of_momentum(y + Q, y + H,
			     NT_CMAT(self->host->vehicle->inertia_inv), T,
			     c->omega);
	return NT_OK;
}

static int never(nt_err *err)
{
	snprintf(err->msg, sizeof err->msg, "lying-kick is not to be flown");
	return NT_EFAIL;
}

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	(void)self, (void)t, (void)y, (void)c, (void)r, (void)dydt;
	return never(err);
}

static int free_flow(const nt_instance *self, double t, double h,
		     const double *y, double *y_out, const nt_free_env *env,
		     nt_err *err)
{
	(void)self, (void)t, (void)h, (void)y, (void)y_out, (void)env;
	return never(err);
}

/* The plain kick, and a turn of q it did not promise. */
static int kick(const nt_instance *self, double t, const double *y,
		const nt_perturbation *p, double tau, double *y_out, nt_err *err)
{
	(void)self, (void)t, (void)err;
	memcpy(y_out, y, DIM * sizeof *y);
	for (int i = 0; i < 3; i++) {
		y_out[V + i] += tau * p->accel[i];
		y_out[H + i] += tau * p->moment[i];
	}
	y_out[Q + 3] += tau * 1e-3;
	return NT_OK;
}

static void state_layout(const nt_instance *self, nt_state_layout *layout)
{
	(void)self;
	*layout = (nt_state_layout){ .P = P, .V = V, .q = Q, .H = H,
				     .plain_kick = 1, .omega_of_H = 1 };
}

static const nt_formulation_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_FORMULATION,
	.dimension = dimension,
	.enter = enter,
	.to_canonical = to_canonical,
	.derivative = derivative,
	.free_flow = free_flow,
	.kick = kick,
	.state_layout = state_layout,
};

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_FORMULATION, "lying-kick", NULL, tp_bare_create, &ops);

TP_ENTRY(desc)
