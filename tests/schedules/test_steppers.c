/* test_steppers.c - the integrator table and the step-size control on
 * problems with known solutions: the orders of dopri5 and dop853 at
 * fixed steps (5 and 8) and of their dense outputs, first-same-as-last
 * steps identical to plain ones, the enum of [simulation] integrator in
 * sync with the table, and the controller's norm and limits. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "control.h"
#include "integrator.h"

#define DIM 3
#define WORK 256

/* y1' = y2, y2' = -y1, y3' = y3 cos t: y = (sin t, cos t, exp(sin t)). */
static int f(void *ctx, double t, const double *y, double *d)
{
	(void)ctx;
	d[0] = y[1];
	d[1] = -y[0];
	d[2] = y[2] * cos(t);
	return 0;
}

static void exact(double t, double *y)
{
	y[0] = sin(t);
	y[1] = cos(t);
	y[2] = exp(sin(t));
}

static double max_diff(const double *a, const double *b)
{
	double m = 0;
	for (int i = 0; i < DIM; i++)
		m = fmax(m, fabs(a[i] - b[i]));
	return m;
}

/* Global error at t = 8 after n fixed steps. */
static double global_error(const nt_stepper_type *st, int n)
{
	double work[WORK], y[DIM], y_new[DIM], e[DIM], ex[DIM], h = 8.0 / n;
	nt_system sys = { f, NULL, DIM, NULL };
	exact(0, y);
	for (int i = 0; i < n; i++) {
		assert_int_equal(st->step(work, &sys, i * h, h, y, y_new, e), 0);
		memcpy(y, y_new, sizeof y);
	}
	exact(8, ex);
	return max_diff(y, ex);
}

/* Largest error of the interpolant over one step of h from the exact
 * state at t0 = 0.3 (local error of the dense output). */
static double dense_error(const nt_stepper_type *st, double h)
{
	double work[WORK], y[DIM], y_new[DIM], ym[DIM], ex[DIM], worst = 0;
	nt_system sys = { f, NULL, DIM, NULL };
	exact(0.3, y);
	assert_int_equal(st->step(work, &sys, 0.3, h, y, y_new, NULL), 0);
	if (st->prepare_dense)
		assert_int_equal(st->prepare_dense(work, &sys, 0.3), 0);
	for (int k = 1; k < 10; k++) {
		assert_int_equal(st->dense(work, &sys, k / 10.0, ym), 0);
		exact(0.3 + h * k / 10.0, ex);
		worst = fmax(worst, max_diff(ym, ex));
	}
	return worst;
}

static double observed_order(double e_coarse, double e_fine)
{
	return log2(e_coarse / e_fine);
}

static void test_dopri5_fifth_order(void **state)
{
	(void)state;
	double e32 = global_error(&nt_stepper_dopri5, 32);
	double e64 = global_error(&nt_stepper_dopri5, 64);
	double e128 = global_error(&nt_stepper_dopri5, 128);
	printf("dopri5: errors %.3e %.3e %.3e, orders %.3f %.3f\n", e32, e64,
	       e128, observed_order(e32, e64), observed_order(e64, e128));
	assert_true(fabs(observed_order(e32, e64) - 5) < 0.3);
	assert_true(fabs(observed_order(e64, e128) - 5) < 0.1);
}

static void test_dop853_eighth_order(void **state)
{
	(void)state;
	double e8 = global_error(&nt_stepper_dop853, 8);
	double e16 = global_error(&nt_stepper_dop853, 16);
	double e32 = global_error(&nt_stepper_dop853, 32);
	printf("dop853: errors %.3e %.3e %.3e, orders %.3f %.3f\n", e8, e16, e32,
	       observed_order(e8, e16), observed_order(e16, e32));
	/* still pre-asymptotic (above 8) before round-off takes over */
	assert_true(observed_order(e8, e16) > 7.8);
	assert_true(observed_order(e16, e32) > 7.8);
}

/* Local interpolation error O(h^(p+1)): dopri5's continuous extension is
 * of order 4, dop853's of order 7. */
static void test_dense_output_orders(void **state)
{
	(void)state;
	double a = dense_error(&nt_stepper_dopri5, 0.1);
	double b = dense_error(&nt_stepper_dopri5, 0.05);
	printf("dopri5 dense: %.3e %.3e order %.3f\n", a, b,
	       observed_order(a, b) - 1);
	assert_true(observed_order(a, b) > 4.7);
	double c = dense_error(&nt_stepper_dop853, 0.4);
	double d = dense_error(&nt_stepper_dop853, 0.2);
	printf("dop853 dense: %.3e %.3e order %.3f\n", c, d,
	       observed_order(c, d) - 1);
	assert_true(observed_order(c, d) > 7.7);
	/* the interpolant meets the step's ends */
	double work[WORK], y[DIM], y_new[DIM], ym[DIM];
	nt_system sys = { f, NULL, DIM, NULL };
	exact(0, y);
	nt_stepper_dopri5.step(work, &sys, 0, 0.5, y, y_new, NULL);
	nt_stepper_dopri5.dense(work, &sys, 1, ym);
	assert_true(max_diff(ym, y_new) < 1e-15);
	nt_stepper_dopri5.dense(work, &sys, 0, ym);
	assert_true(max_diff(ym, y) < 1e-15);
}

/* step_fsal with f(t, y) given is the same step, bit for bit, and
 * dopri5's end derivative is f at the new state. */
static void test_fsal(void **state)
{
	(void)state;
	const nt_stepper_type *const st[] = { &nt_stepper_dopri5,
					      &nt_stepper_dop853 };
	for (int k = 0; k < 2; k++) {
		double w1[WORK], w2[WORK], y[DIM], d[DIM], a[DIM], b[DIM];
		double ea[DIM], eb[DIM];
		nt_system sys = { f, NULL, DIM, NULL };
		exact(0.7, y);
		f(NULL, 0.7, y, d);
		st[k]->step(w1, &sys, 0.7, 0.3, y, a, ea);
		st[k]->step_fsal(w2, &sys, 0.7, 0.3, y, d, b, eb);
		assert_memory_equal(a, b, sizeof a);
		assert_memory_equal(ea, eb, sizeof ea);
	}
	double w[WORK], y[DIM], y1[DIM], d1[DIM];
	nt_system sys = { f, NULL, DIM, NULL };
	exact(0.7, y);
	nt_stepper_dopri5.step(w, &sys, 0.7, 0.3, y, y1, NULL);
	f(NULL, 1.0, y1, d1);
	assert_true(max_diff(nt_stepper_dopri5.end_derivative(w, DIM), d1) <
		    1e-15);
}

static void test_names_in_sync(void **state)
{
	(void)state;
	size_t i = 0;
	for (; nt_steppers[i]; i++) {
		assert_non_null(nt_stepper_names[i]);
		assert_string_equal(nt_steppers[i]->name, nt_stepper_names[i]);
		assert_ptr_equal(nt_stepper_find(nt_stepper_names[i]),
				 nt_steppers[i]);
		if (nt_steppers[i]->has_error)
			assert_true(nt_steppers[i]->error_order > 0);
	}
	assert_null(nt_stepper_names[i]);
	assert_non_null(nt_stepper_find("dopri5"));
	assert_non_null(nt_stepper_find("dop853"));
	assert_null(nt_stepper_find("euler"));
}

static void test_control(void **state)
{
	(void)state;
	nt_control c = nt_control_standard(&nt_stepper_dopri5, 1e-6);
	assert_true(fabs(c.exponent - 0.2) < 1e-15);
	/* atol_i = atol max(1, |y_i|) at entry */
	double y0[3] = { 6.4e6, 0.5, -3 }, atol_i[3];
	nt_control_atol(1e-8, 3, y0, atol_i);
	assert_true(fabs(atol_i[0] - 6.4e-2) < 1e-16);
	assert_true(fabs(atol_i[1] - 1e-8) < 1e-22);
	assert_true(fabs(atol_i[2] - 3e-8) < 1e-22);
	/* the max norm: component 1 at exactly its tolerance */
	double y[3] = { 6.4e6, 0.5, -3 }, e[3] = { 1e-3, 1e-8 + 5e-7, 0 };
	double err = nt_control_error(&c, 3, atol_i, y, y, e);
	assert_true(fabs(err - 1) < 1e-9);
	e[2] = NAN;
	assert_true(isinf(nt_control_error(&c, 3, atol_i, y, y, e)));
	/* factor limits: 0.2 to 5, at most 1 after a rejection */
	assert_true(nt_control_factor(&c, 1e-30, 1, 0) == 5);
	assert_true(nt_control_factor(&c, 1e-30, 1, 1) == 1);
	assert_true(nt_control_factor(&c, 1e30, 1, 0) == 0.2);
	assert_true(nt_control_factor(&c, INFINITY, 1, 0) == 0.2);
	assert_true(fabs(nt_control_factor(&c, 1, 1, 0) - 0.9) < 1e-15);
	assert_true(fabs(nt_control_factor(&c, 2, 0, 1) -
			 0.9 * pow(2, -0.2)) < 1e-15);
	/* PI: a larger previous error lets the step grow more */
	assert_true(nt_control_factor(&c, 0.5, 0.9, 0) >
		    nt_control_factor(&c, 0.5, 0.1, 0));
	assert_true(nt_control_clamp(3, 0.5, 2) == 2);
	assert_true(nt_control_clamp(0.1, 0.5, 2) == 0.5);
	assert_true(nt_control_clamp(0.1, 0, 0) == 0.1);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_dopri5_fifth_order),
		cmocka_unit_test(test_dop853_eighth_order),
		cmocka_unit_test(test_dense_output_orders),
		cmocka_unit_test(test_fsal),
		cmocka_unit_test(test_names_in_sync),
		cmocka_unit_test(test_control),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
