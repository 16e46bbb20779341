/* rk4.c - the classic fourth-order Runge-Kutta method, fixed step. */
#include "integrator.h"

/* work: k1 k2 k3 k4 and the stage state, dim each */
static size_t work_size(size_t dim)
{
	return 5 * dim;
}

static int step(double *work, const nt_system *sys, double t, double h,
		const double *y, double *y_out, double *y_err)
{
	size_t n = sys->dim;
	double *k1 = work, *k2 = k1 + n, *k3 = k2 + n, *k4 = k3 + n;
	double *ys = k4 + n;
	int rc;
	(void)y_err;
	if ((rc = sys->f(sys->ctx, t, y, k1)))
		return rc;
	for (size_t i = 0; i < n; i++)
		ys[i] = y[i] + h / 2 * k1[i];
	if ((rc = sys->f(sys->ctx, t + h / 2, ys, k2)))
		return rc;
	for (size_t i = 0; i < n; i++)
		ys[i] = y[i] + h / 2 * k2[i];
	if ((rc = sys->f(sys->ctx, t + h / 2, ys, k3)))
		return rc;
	for (size_t i = 0; i < n; i++)
		ys[i] = y[i] + h * k3[i];
	if ((rc = sys->f(sys->ctx, t + h, ys, k4)))
		return rc;
	for (size_t i = 0; i < n; i++)
		y_out[i] = y[i] + h / 6 * (k1[i] + 2 * (k2[i] + k3[i]) + k4[i]);
	return 0;
}

const nt_stepper_type nt_stepper_rk4 = {
	.name = "rk4",
	.doc = "classic 4th-order Runge-Kutta, fixed step",
	.order = 4,
	.work_size = work_size,
	.step = step,
	.stages_carry_derivatives = 1, /* k1..k3 in a stage, all in y_out */
};
