/* splitting.c - splitting integrators for y' = A(y) + B(y) (integrator.h,
 * nt_split): A the free motion, whose flow the formulation computes
 * (exactly, for the torque-free rigid body), B the perturbation (the
 * aerodynamic loads), applied as kicks with its rates frozen.
 *
 * The base step is Strang's kick-drift-kick,
 *
 *     S(h) = K(h/2, b1) o A(h) o K(h/2, b0),
 *
 * where K(tau, b) adds tau b to the kicked components (V and the angular
 * momentum; P and the attitude stay), b0 are the rates at the start and b1
 * those at the end.  B depends on what it kicks (drag on the speed, rate
 * damping on the body rates), so the end rates are implicit:
 * b1 = B(S(h) y).  They are found by fixed-point iteration from the
 * predictor K(h/2, b0) A(h) K(h/2, b0) y, each iteration one force
 * assembly; each converges by the factor (h/2) |dB/dy|.
 *
 *  - strang: one iteration (one force assembly per step; the rates of the
 *    end, evaluated at the corrected predictor, start the next step).  Its
 *    local error is O(h^3) with or without the dependence of B on the
 *    kicked variables: second order.  It is not symmetric.
 *  - yoshida: Yoshida's triple jump S(w1 h) S(w0 h) S(w1 h),
 *    w1 = 1 / (2 - 2^(1/3)), w0 = 1 - 2 w1, of the base step with its end
 *    rates solved: the converged base step is symmetric (explicit Euler
 *    kick, exact flow, implicit Euler kick: the adjoint of itself), so the
 *    composition is of fourth order.  The iteration starts O(h^2) off and
 *    gains a factor (h/2) |dB/dy| = O(h) per force assembly, so three
 *    iterations leave a defect of O(h^5), which keeps the order 4; it stops
 *    at convergence (the end state reproduces the state its rates were
 *    evaluated at, to 1e-12 of the kick or to rounding) or after
 *    YOSHIDA_MAX_IT.  Costs three end-rate solves per step, one to five
 *    force assemblies each.  A growing correction (the iteration does not
 *    contract: h too long for the damping) is a recoverable failure, and
 *    the caller retries a shorter step.
 *
 * Without a split (nt_system.split NULL) A = 0 and B = f: strang is then
 * Heun's method and yoshida the triple jump of the trapezoidal rule.
 * Neither has an error estimate or dense output: events are located by
 * re-stepping from the step's start, as for rk4. */
#include <float.h>
#include <math.h>
#include <string.h>

#include "error.h"
#include "splitting.h"

/* Recoverable (positive, as nutate/plugin.h's NT_RETRY): the end-kick
 * iteration did not contract. */
enum { NT_SPLIT_DIVERGED = 1 };

typedef struct split_run {
	const nt_system *sys;
	const nt_split *sp; /* NULL: A = 0, B = f */
	size_t n, r;        /* state and rate doubles */
} split_run;

static split_run run_of(const nt_system *sys)
{
	split_run r = { sys, sys->split, sys->dim,
			sys->split ? sys->split->rate_dim : sys->dim };
	return r;
}

/* Inline in base_step: a call of its own at every force assembly was a
 * frame for one more call. */
static inline __attribute__((always_inline)) int
rates(const split_run *r, double t, const double *y, double *b)
{
	return r->sp ? r->sp->rates(r->sys->ctx, t, y, b)
		     : r->sys->f(r->sys->ctx, t, y, b);
}

/* Inline in base_step, which kicks three times a step. */
static inline __attribute__((always_inline)) int
kick(const split_run *r, double t, const double *y, const double *b,
     double tau, double *y_out)
{
	if (r->sp && r->sp->kicked) { /* three runs of components: inline */
		const size_t *k = r->sp->kicked;
		double *v = y_out + k[0], *m = y_out + k[1];
		if (y_out != y)
			nt_state_copy(y_out, y, r->n);
		v[0] += tau * b[0], v[1] += tau * b[1], v[2] += tau * b[2];
		m[0] += tau * b[3], m[1] += tau * b[4], m[2] += tau * b[5];
		for (size_t i = 6; i < r->r; i++)
			y_out[k[2] + i - 6] += tau * b[i];
		return 0;
	}
	if (r->sp)
		return r->sp->kick(r->sys->ctx, t, y, b, tau, y_out);
	for (size_t i = 0; i < r->n; i++)
		y_out[i] = y[i] + tau * b[i];
	return 0;
}

static int flow(const split_run *r, double t, double h, const double *y,
		double *y_out)
{
	if (r->sp)
		return r->sp->flow(r->sys->ctx, t, h, y, y_out);
	memcpy(y_out, y, r->n * sizeof *y);
	return 0;
}

/* The work buffer: the rates at the start, during and at the end of a
 * step (n doubles each: rate_dim <= dim), and four states. */
enum { W_B0, W_B, W_CARRY, W_YA, W_YB, W_YP, W_YN, W_COUNT };

static size_t work_size(size_t dim)
{
	return W_COUNT * dim;
}

static double *slot(double *work, size_t n, int k)
{
	return work + (size_t)k * n;
}

/* yn reproduces yp, the state the rates were evaluated at: to 1e-12 of
 * the kick yn - yb, or to rounding, in every component. */
static int converged(size_t n, const double *yn, const double *yp,
		     const double *yb)
{
	for (size_t i = 0; i < n; i++)
		if (fabs(yn[i] - yp[i]) > 1e-12 * fabs(yn[i] - yb[i]) +
						  4 * DBL_EPSILON * fabs(yn[i]))
			return 0;
	return 1;
}

/* One base step S(h) from (t, y), b_in the rates at y, into y_out and its
 * end rates b_out (which may be b_in); iterations: 1 (strang) or until
 * converged (at most max_it).  Inline in strang's step, whose whole work
 * it is. */
static inline __attribute__((always_inline)) int
base_step(double *work, const split_run *r, double t, double h,
	  const double *y, const double *b_in, double *y_out, double *b_out,
	  int max_it)
{
	size_t n = r->n;
	double *ya = slot(work, n, W_YA), *yp = slot(work, n, W_YP);
	/* one iteration (strang) flows into y_out and kicks it there: no
	 * convergence test reads yb or yn then */
	double *yb = max_it == 1 ? y_out : slot(work, n, W_YB);
	double *yn = max_it == 1 ? y_out : slot(work, n, W_YN);
	int rc;
	/* the start rates where they are, unless b_out overwrites them */
	const double *b0 = b_in;
	if (b_out == b_in) {
		double *copy = slot(work, n, W_B0);
		memcpy(copy, b_in, r->r * sizeof *copy);
		b0 = copy;
	}
	if ((rc = kick(r, t, y, b0, h / 2, ya)) ||
	    (rc = flow(r, t, h, ya, yb)) ||
	    (rc = kick(r, t + h, yb, b0, h / 2, yp)))
		return rc;
	double change_prev = INFINITY;
	for (int it = 1;; it++) {
		if ((rc = rates(r, t + h, yp, b_out)) ||
		    (rc = kick(r, t + h, yb, b_out, h / 2, yn)))
			return rc;
		if (it >= max_it || converged(n, yn, yp, yb))
			break;
		/* A growing correction: (h/2) |dB/dy| >= 1, the iteration
		 * diverges; recoverable, the caller retries a shorter step. */
		double change = 0;
		for (size_t i = 0; i < n; i++)
			change = fmax(change, fabs(yn[i] - yp[i]));
		if (it >= 2 && !(change < change_prev))
			return NT_SPLIT_DIVERGED;
		change_prev = change;
		memcpy(yp, yn, n * sizeof *yp);
	}
	if (yn != y_out)
		memcpy(y_out, yn, n * sizeof *y_out);
	return 0;
}

static int start(double *work, const nt_system *sys, double t,
		 const double *y, double *d)
{
	split_run r = run_of(sys);
	(void)work;
	return rates(&r, t, y, d);
}

static const double *carry(const double *work, size_t dim)
{
	return work + (size_t)W_CARRY * dim;
}

static int strang_fsal(double *work, const nt_system *sys, double t,
		       double h, const double *y, const double *dydt,
		       double *y_out, double *y_err)
{
	split_run r = run_of(sys);
	(void)y_err;
	return base_step(work, &r, t, h, y, dydt, y_out,
			 slot(work, r.n, W_CARRY), 1);
}

static int strang_step(double *work, const nt_system *sys, double t,
		       double h, const double *y, double *y_out,
		       double *y_err)
{
	double *b = slot(work, sys->dim, W_B0);
	int rc = start(work, sys, t, y, b);
	return rc ? rc : strang_fsal(work, sys, t, h, y, b, y_out, y_err);
}

/* Yoshida's triple jump; the iteration of each base step is bounded: 3
 * suffice for the order, 5 keep a pre-asymptotic O(h^5) defect small when
 * (h/2) |dB/dy| is not (tests/unit/test_rk4's problems, where B = f). */
enum { YOSHIDA_MAX_IT = 5 };

static int yoshida_fsal(double *work, const nt_system *sys, double t,
			double h, const double *y, const double *dydt,
			double *y_out, double *y_err)
{
	const double w1 = 1.3512071919596578, /* 1 / (2 - 2^(1/3)) */
		w0 = 1 - 2 * w1;
	const double w[3] = { w1, w0, w1 };
	split_run r = run_of(sys);
	double *b = slot(work, r.n, W_CARRY), tt = t;
	int rc = 0;
	(void)y_err;
	for (int k = 0; k < 3 && rc == 0; k++) {
		rc = base_step(work, &r, tt, w[k] * h, k == 0 ? y : y_out,
			       k == 0 ? dydt : b, y_out, b, YOSHIDA_MAX_IT);
		tt += w[k] * h;
	}
	return rc;
}

static int yoshida_step(double *work, const nt_system *sys, double t,
			double h, const double *y, double *y_out,
			double *y_err)
{
	double *b = slot(work, sys->dim, W_B0);
	int rc = start(work, sys, t, y, b);
	return rc ? rc : yoshida_fsal(work, sys, t, h, y, b, y_out, y_err);
}

const nt_stepper_type nt_stepper_strang = {
	.name = "strang",
	.doc = "Strang splitting, kick-drift-kick: exact free flow of the "
	       "formulation, aerodynamic kicks, one force assembly a step; "
	       "2nd order, fixed step (needs a formulation with free_flow, "
	       "e.g. free-rigid-body)",
	.order = 2,
	.work_size = work_size,
	.step = strang_step,
	.step_fsal = strang_fsal,
	.start = start,
	.carry = carry,
	.splitting = 1,
	.flows_from_start = 1,
};

const nt_stepper_type nt_stepper_yoshida = {
	.name = "yoshida",
	.doc = "Yoshida's triple jump of the symmetric Strang splitting (end "
	       "kicks iterated to convergence): 4th order, fixed step, three "
	       "or more force assemblies a step (needs a formulation with "
	       "free_flow, e.g. free-rigid-body)",
	.order = 4,
	.work_size = work_size,
	.step = yoshida_step,
	.step_fsal = yoshida_fsal,
	.start = start,
	.carry = carry,
	.splitting = 1,
};

int nt_split_check(const nt_stepper_type *st, const char *instance,
		   const char *plugin, const nt_formulation_ops *ops,
		   nt_err *err)
{
	if (!st || !st->splitting || NT_FORMULATION_HAS_SPLIT(ops))
		return 0;
	return nt_err_set(err, "formulation '%s' (plugin '%s') has no "
			  "free_flow: the splitting integrators need a "
			  "formulation that offers it, e.g. 'free-rigid-body'",
			  instance, plugin);
}
