/* test_rk4.c - convergence order of every one-step method of order >= 4
 * in nt_steppers[] (integrator.h), driven through its step() at a fixed
 * h, as the simulation does: error at t = 10 for h, h/2, h/4, h/8 must
 * fall by 2^order (observed order within order +- 0.2; +- 0.5 above
 * order 5, see order_tolerance) on
 *   (a) the harmonic oscillator y1' = y2, y2' = -y1;
 *   (b) y' = -y + sin t, y(0) = 1: y = (sin t - cos t)/2 + 3/2 e^-t.
 * Also, for every method: the work buffer of work_size(dim) doubles is
 * enough (guard values after it stay untouched), y is not modified, a
 * right-hand side's status is passed back, and dense output (when the
 * method has it) meets both ends of the step. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "integrator.h"

#define T_END 10.0
#define N_LEVELS 4
#define MAX_DIM 4
#define GUARD 16
#define CANARY -1234.5678

typedef struct problem {
	const char *name;
	size_t dim;
	int (*f)(void *ctx, double t, const double *y, double *dydt);
	void (*exact)(double t, double *y);
} problem;

static int oscillator(void *ctx, double t, const double *y, double *dydt)
{
	(void)ctx, (void)t;
	dydt[0] = y[1];
	dydt[1] = -y[0];
	return 0;
}

static void oscillator_exact(double t, double *y)
{
	y[0] = cos(t);
	y[1] = -sin(t);
}

static int forced(void *ctx, double t, const double *y, double *dydt)
{
	(void)ctx;
	dydt[0] = -y[0] + sin(t);
	return 0;
}

static void forced_exact(double t, double *y)
{
	y[0] = (sin(t) - cos(t)) / 2 + 1.5 * exp(-t);
}

static const problem problems[] = {
	{ "harmonic oscillator", 2, oscillator, oscillator_exact },
	{ "y' = -y + sin t", 1, forced, forced_exact },
};

/* Work buffer of exactly work_size(dim) doubles followed by canaries. */
static double *work_alloc(const nt_stepper_type *st, size_t dim, size_t *n)
{
	*n = st->work_size(dim);
	double *w = malloc((*n + GUARD) * sizeof *w);
	assert_non_null(w);
	for (size_t i = 0; i < *n + GUARD; i++)
		w[i] = CANARY;
	return w;
}

static void work_check(const nt_stepper_type *st, const double *w, size_t n)
{
	for (size_t i = n; i < n + GUARD; i++)
		if (w[i] != CANARY)
			fail_msg("%s wrote past its work_size() buffer "
				 "(element %zu of %zu)", st->name, i, n);
}

/* Max-norm error at T_END after steps of T_END / n. */
static double error_at_end(const nt_stepper_type *st, const problem *p,
			   int n)
{
	nt_system sys = { p->f, NULL, p->dim, NULL };
	size_t nw;
	double *work = work_alloc(st, p->dim, &nw);
	double y[MAX_DIM], y_out[MAX_DIM], y_err[MAX_DIM], exact[MAX_DIM];
	double h = T_END / n;
	p->exact(0, y);
	for (int i = 0; i < n; i++) {
		int rc = st->step(work, &sys, i * h, h, y, y_out,
				  st->has_error ? y_err : NULL);
		if (rc)
			fail_msg("%s on %s: step %d returned %d", st->name,
				 p->name, i, rc);
		memcpy(y, y_out, p->dim * sizeof *y);
	}
	work_check(st, work, nw);
	free(work);
	p->exact(T_END, exact);
	double e = 0;
	for (size_t k = 0; k < p->dim; k++)
		e = fmax(e, fabs(y[k] - exact[k]));
	return e;
}

/* Steps at the coarsest level, and the tolerance on the observed order.
 * A method's error must fall in its asymptotic range and stay well above
 * rounding over all four levels; an eighth-order method reaches rounding
 * (1e-15) on these problems before its error is fully asymptotic (it
 * shows 8.35, 8.42, 8.24 on the forced one), hence the wider tolerance. */
static int coarse_steps(unsigned order)
{
	return order <= 4 ? 50 : order == 5 ? 80 : 5;
}

static double order_tolerance(unsigned order)
{
	return order <= 5 ? 0.2 : 0.5;
}

static void test_order(void **state)
{
	(void)state;
	int tested = 0;
	for (size_t m = 0; nt_steppers[m]; m++) {
		const nt_stepper_type *st = nt_steppers[m];
		if (st->order < 4)
			continue;
		tested++;
		for (size_t k = 0; k < sizeof problems / sizeof *problems; k++) {
			const problem *p = &problems[k];
			double e[N_LEVELS];
			int n = coarse_steps(st->order);
			for (int l = 0; l < N_LEVELS; l++, n *= 2)
				e[l] = error_at_end(st, p, n);
			print_message("%s on %s: errors %.3e %.3e %.3e %.3e\n",
				      st->name, p->name, e[0], e[1], e[2],
				      e[3]);
			if (!(e[N_LEVELS - 1] > 100 * DBL_EPSILON))
				fail_msg("%s on %s: finest error %g is too "
					 "close to rounding to measure the "
					 "order (raise coarse_steps)",
					 st->name, p->name, e[N_LEVELS - 1]);
			for (int l = 0; l + 1 < N_LEVELS; l++) {
				double obs = log2(e[l] / e[l + 1]);
				double tol = order_tolerance(st->order);
				if (!(fabs(obs - st->order) <= tol))
					fail_msg("%s on %s: observed order %.3f "
						 "between h/%d and h/%d, declared "
						 "%u (+- %.1f)", st->name, p->name,
						 obs, 1 << l, 1 << (l + 1),
						 st->order, tol);
			}
		}
	}
	assert_true(tested >= 1); /* rk4 at least */
}

/* A right-hand side that fails on its n-th call. */
typedef struct failing {
	int calls, fail_at, status;
} failing;

static int failing_f(void *ctx, double t, const double *y, double *dydt)
{
	failing *f = ctx;
	if (++f->calls == f->fail_at)
		return f->status;
	return oscillator(NULL, t, y, dydt);
}

static void test_status_and_inputs(void **state)
{
	(void)state;
	for (size_t m = 0; nt_steppers[m]; m++) {
		const nt_stepper_type *st = nt_steppers[m];
		size_t nw;
		double *work = work_alloc(st, 2, &nw);
		double y[2] = { 1, 0 }, y_out[2], y_err[2];
		/* y is const: unchanged after the step */
		nt_system good = { oscillator, NULL, 2, NULL };
		assert_int_equal(st->step(work, &good, 0, 0.1, y, y_out,
					  st->has_error ? y_err : NULL), 0);
		assert_true(y[0] == 1 && y[1] == 0);
		/* a step of 0 is the identity */
		assert_int_equal(st->step(work, &good, 0, 0, y, y_out, NULL), 0);
		assert_true(y_out[0] == 1 && y_out[1] == 0);
		/* status of a failing stage comes back, recoverable or not */
		for (int status = -1; status <= 1; status += 2)
			for (int at = 1; at <= 2; at++) {
				/* a fresh buffer: no state of an earlier
				 * step (e.g. first-same-as-last) */
				size_t nf;
				double *fresh = work_alloc(st, 2, &nf);
				failing ctx = { 0, at, status };
				nt_system bad = { failing_f, &ctx, 2, NULL };
				int rc = st->step(fresh, &bad, 0, 0.1, y, y_out,
						  NULL);
				free(fresh);
				if (rc != status)
					fail_msg("%s: stage %d returned %d, step "
						 "returned %d", st->name, at,
						 status, rc);
			}
		work_check(st, work, nw);
		free(work);
	}
}

static void test_dense(void **state)
{
	(void)state;
	for (size_t m = 0; nt_steppers[m]; m++) {
		const nt_stepper_type *st = nt_steppers[m];
		if (!st->has_dense)
			continue;
		assert_non_null(st->dense);
		size_t nw;
		double *work = work_alloc(st, 2, &nw);
		double y[2] = { 1, 0 }, y_out[2], y0[2], y1[2], ym[2], ex[2];
		nt_system sys = { oscillator, NULL, 2, NULL };
		double h = 0.1;
		assert_int_equal(st->step(work, &sys, 0, h, y, y_out, NULL), 0);
		if (st->prepare_dense)
			assert_int_equal(st->prepare_dense(work, &sys, 0), 0);
		assert_int_equal(st->dense(work, &sys, 0, y0), 0);
		assert_int_equal(st->dense(work, &sys, 1, y1), 0);
		assert_int_equal(st->dense(work, &sys, 0.5, ym), 0);
		oscillator_exact(h / 2, ex);
		for (int k = 0; k < 2; k++) {
			if (fabs(y0[k] - y[k]) > 1e-14 ||
			    fabs(y1[k] - y_out[k]) > 1e-14)
				fail_msg("%s: dense output misses the ends of "
					 "the step", st->name);
			if (fabs(ym[k] - ex[k]) > 1e-6)
				fail_msg("%s: dense output at h/2 is off by %g",
					 st->name, fabs(ym[k] - ex[k]));
		}
		work_check(st, work, nw);
		free(work);
	}
}

/* The optional members agree with step(): step_fsal() given f(t, y)
 * takes the same step, end_derivative() is f(t + h, y_out). */
static void test_fsal(void **state)
{
	(void)state;
	for (size_t m = 0; nt_steppers[m]; m++) {
		const nt_stepper_type *st = nt_steppers[m];
		if (!st->step_fsal && !st->end_derivative)
			continue;
		size_t nw;
		double *work = work_alloc(st, 2, &nw);
		nt_system sys = { oscillator, NULL, 2, NULL };
		double t = 0.3, h = 0.1, y[2] = { 0.6, -0.8 }, dydt[2];
		double y1[2], e1[2], y2[2], e2[2], f1[2];
		assert_int_equal(st->step(work, &sys, t, h, y, y1,
					  st->has_error ? e1 : NULL), 0);
		if (st->end_derivative) {
			const double *d = st->end_derivative(work, 2);
			oscillator(NULL, t + h, y1, f1);
			if (d && (fabs(d[0] - f1[0]) > 1e-15 ||
				  fabs(d[1] - f1[1]) > 1e-15))
				fail_msg("%s: end_derivative is not f(t + h, "
					 "y_out)", st->name);
		}
		if (st->step_fsal) {
			oscillator(NULL, t, y, dydt);
			assert_int_equal(st->step_fsal(work, &sys, t, h, y, dydt,
						       y2, st->has_error ? e2
									 : NULL),
					 0);
			for (int k = 0; k < 2; k++) {
				if (fabs(y2[k] - y1[k]) > 1e-15)
					fail_msg("%s: step_fsal and step differ "
						 "by %g", st->name,
						 fabs(y2[k] - y1[k]));
				if (st->has_error &&
				    fabs(e2[k] - e1[k]) > 1e-15)
					fail_msg("%s: step_fsal's error estimate "
						 "differs from step's",
						 st->name);
			}
		}
		work_check(st, work, nw);
		free(work);
	}
}

/* An error estimate, where there is one, is of the size of the actual
 * local error: within a factor 100 of it for a small step. */
static void test_error_estimate(void **state)
{
	(void)state;
	for (size_t m = 0; nt_steppers[m]; m++) {
		const nt_stepper_type *st = nt_steppers[m];
		if (!st->has_error)
			continue;
		size_t nw;
		double *work = work_alloc(st, 2, &nw);
		nt_system sys = { oscillator, NULL, 2, NULL };
		double y[2] = { 1, 0 }, y_out[2], y_err[2], ex[2];
		double h = st->order >= 8 ? 0.5 : 0.2;
		assert_int_equal(st->step(work, &sys, 0, h, y, y_out, y_err), 0);
		oscillator_exact(h, ex);
		double err = 0, est = 0;
		for (int k = 0; k < 2; k++) {
			err = fmax(err, fabs(y_out[k] - ex[k]));
			est = fmax(est, fabs(y_err[k]));
		}
		print_message("%s: local error %.3e, estimate %.3e\n",
			      st->name, err, est);
		if (!(est > 0) || !isfinite(est))
			fail_msg("%s: error estimate %g", st->name, est);
		/* the estimate bounds the error of the lower-order solution,
		 * so it may exceed the actual error by orders of magnitude,
		 * but never be smaller than it by much */
		if (est < err / 100)
			fail_msg("%s: error estimate %.3e for an actual error "
				 "of %.3e", st->name, est, err);
		work_check(st, work, nw);
		free(work);
	}
}

static void test_table(void **state)
{
	(void)state;
	size_t n = 0;
	for (; nt_steppers[n]; n++) {
		const nt_stepper_type *st = nt_steppers[n];
		assert_non_null(st->name);
		assert_non_null(st->step);
		assert_non_null(st->work_size);
		assert_true(st->order >= 1);
		assert_true(!st->has_dense || st->dense);
		assert_ptr_equal(nt_stepper_find(st->name), st);
		assert_non_null(nt_stepper_names[n]);
		assert_string_equal(nt_stepper_names[n], st->name);
	}
	assert_null(nt_stepper_names[n]);
	assert_ptr_equal(nt_stepper_find("rk4"), &nt_stepper_rk4);
	assert_null(nt_stepper_find("no-such-method"));
	assert_null(nt_stepper_find(NULL));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_table),
		cmocka_unit_test(test_order),
		cmocka_unit_test(test_status_and_inputs),
		cmocka_unit_test(test_dense),
		cmocka_unit_test(test_fsal),
		cmocka_unit_test(test_error_estimate),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
