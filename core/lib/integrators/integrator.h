/* integrator.h - one-step methods as read-only method tables (GSL's
 * step type): a method knows how to take one step of a given size and,
 * optionally, estimate its error and interpolate inside it.  Step-size
 * control lives in control.c, the loop in simulation.c. */
#ifndef NUTATE_INTEGRATOR_H
#define NUTATE_INTEGRATOR_H

#include <stddef.h>
#include <string.h>

#include "nutate/plugin.h" /* NT_CANONICAL_DIM */

/* src into dst, n numbers of a state: for the common length, the
 * canonical state's 13, a copy the compiler lays out as a few moves,
 * where a length it does not know calls the library's memcpy with the
 * caller's registers saved around it (the splitting methods' kicks and
 * the carried rates, every step). */
static inline void nt_state_copy(double *dst, const double *src, size_t n)
{
	if (n == NT_CANONICAL_DIM)
		memcpy(dst, src, NT_CANONICAL_DIM * sizeof *dst);
	else
		memcpy(dst, src, n * sizeof *dst);
}

/* A problem split as y' = A(y) + B(y) for the splitting methods
 * (splitting.c): A, the free motion, has a flow the problem computes; B,
 * the perturbation, is applied as kicks with its rates b frozen (rate_dim
 * doubles, evaluated at one state: one force assembly).  Statuses as f's. */
typedef struct nt_split {
	size_t rate_dim;
	int (*rates)(void *ctx, double t, const double *y, double *b);
	/* y_out = y kicked for tau with b frozen (y_out may be y). */
	int (*kick)(void *ctx, double t, const double *y, const double *b,
		    double tau, double *y_out);
	/* y_out = the flow of A over h from (t, y) (y_out != y). */
	int (*flow)(void *ctx, double t, double h, const double *y,
		    double *y_out);
	/* When not NULL: the kick is y_out = y with tau b[0..2] added to
	 * y[kicked[0]..+2], tau b[3..5] to y[kicked[1]..+2] and tau b[6..]
	 * to y[kicked[2]..] (rate_dim >= 6), nothing else, and the method
	 * applies it itself instead of calling kick (the same numbers). */
	const size_t *kicked;
} nt_split;

/* The problem as an integrator sees it: dy/dt = f(t, y).  f returns 0,
 * positive (recoverable: retry with a smaller step) or negative (fatal).
 * split, when not NULL, is the same problem split for the splitting
 * methods; without it they take A = 0 and B = f. */
typedef struct nt_system {
	int (*f)(void *ctx, double t, const double *y, double *dydt);
	void *ctx;
	size_t dim;
	const nt_split *split;
} nt_system;

typedef struct nt_stepper_type {
	const char *name;
	const char *doc;
	unsigned order;   /* order of the solution carried forward */
	int has_error;    /* step() fills y_err: the step size is controlled */
	int has_dense;    /* dense() works after a successful step() */
	/* Scratch doubles needed for a system of dimension dim. */
	size_t (*work_size)(size_t dim);
	/* One step from (t, y) of size h into y_out (y_out != y).  y_err may be
	 * NULL when the caller does not want it. */
	int (*step)(double *work, const nt_system *sys, double t, double h,
		    const double *y, double *y_out, double *y_err);
	/* Interpolate at t + theta h, theta in [0, 1], after step() (and
	 * prepare_dense(), when the method has one).  No evaluations. */
	int (*dense)(const double *work, const nt_system *sys, double theta,
		     double *y_out);
	/* ---- optional members (NULL or 0 when absent) ---- */
	/* Order of the embedded solution the error estimate compares with;
	 * the controller's exponent is 1 / (error_order + 1). */
	unsigned error_order;
	/* step() with f(t, y) already known (dydt): saves the first
	 * evaluation after a rejected step and, with end_derivative, on every
	 * step of a first-same-as-last method. */
	int (*step_fsal)(double *work, const nt_system *sys, double t,
			 double h, const double *y, const double *dydt,
			 double *y_out, double *y_err);
	/* f(t + h, y_out) of the last step(), when the method computed it. */
	const double *(*end_derivative)(const double *work, size_t dim);
	/* Evaluations dense() needs beyond those of step() (t: the step's
	 * start); called once after a step, only when it is interpolated. */
	int (*prepare_dense)(double *work, const nt_system *sys, double t);
	/* What step_fsal() takes at (t, y) when it is not f(t, y) (the
	 * splitting methods: the frozen perturbation rates b), into d (dim
	 * doubles at most); NULL: f. */
	int (*start)(double *work, const nt_system *sys, double t,
		     const double *y, double *d);
	/* What the caller passes to step_fsal() for the step from y_out, when
	 * the last step() left it (its own approximation of start(y_out));
	 * NULL: end_derivative, when there is one. */
	const double *(*carry)(const double *work, size_t dim);
	/* Nonzero: a splitting method, which needs the formulation's free flow
	 * and kick (nt_system.split) to be of any use in a simulation. */
	int splitting;
	/* Splitting: each free flow of a step starts from the step's start y,
	 * kicked (strang); 0 when one starts from an earlier flow's end
	 * (yoshida's three base steps). */
	int flows_from_start;
	/* Nonzero: every derivative step() evaluates enters the state of a
	 * later stage or y_out with a nonzero weight, and nothing else reads
	 * it (no error estimate, no derivative carried out): a non-finite
	 * derivative makes a state non-finite that the caller tests anyway,
	 * in the same step (rk4). */
	int stages_carry_derivatives;
} nt_stepper_type;

extern const nt_stepper_type nt_stepper_rk4;
extern const nt_stepper_type nt_stepper_dopri5;
extern const nt_stepper_type nt_stepper_dop853;
extern const nt_stepper_type nt_stepper_strang;
extern const nt_stepper_type nt_stepper_yoshida;

/* NULL-terminated list of every method, for lookup by name. */
extern const nt_stepper_type *const nt_steppers[];

const nt_stepper_type *nt_stepper_find(const char *name);

/* Their names, NULL-terminated, in the same order (for the enum of
 * [simulation] integrator). */
extern const char *const nt_stepper_names[];

#endif
