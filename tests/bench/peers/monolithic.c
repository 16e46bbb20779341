/* monolithic.c - the framework-free baseline: the thesis trajectory with
 * classic RK4 written as one plain C loop, the right-hand side of model.h
 * inlined, no plugin, no function table.  Events as nutate locates them
 * with RK4: a step that crosses 100,000 ft or the ground is re-stepped to
 * the crossing (cubic Hermite start on the altitude and its radial rate,
 * Newton steps, Illinois fallback) to 1e-6 ft, and the regime flips there.
 *
 * Usage: monolithic                      sweep: every corner, formulation
 *                                        and step, CSV on stdout
 *        monolithic CORNER FORM STEP     one flight, one CSV row (for
 *                                        callgrind: --toggle-collect=mono_fly)
 * FORM is quaternion or angular-momentum; STEP in seconds. */
#include "common.h"

static inline void rk4(pm_ctx *m, const double *y, double h, double *out)
{
	double k1[PM_DIM], k2[PM_DIM], k3[PM_DIM], k4[PM_DIM], ys[PM_DIM];
	pm_rhs(m, y, k1);
	for (int i = 0; i < PM_DIM; i++)
		ys[i] = y[i] + h / 2 * k1[i];
	pm_rhs(m, ys, k2);
	for (int i = 0; i < PM_DIM; i++)
		ys[i] = y[i] + h / 2 * k2[i];
	pm_rhs(m, ys, k3);
	for (int i = 0; i < PM_DIM; i++)
		ys[i] = y[i] + h * k3[i];
	pm_rhs(m, ys, k4);
	for (int i = 0; i < PM_DIM; i++)
		out[i] = y[i] + h / 6 * (k1[i] + 2 * (k2[i] + k3[i]) + k4[i]);
}

typedef struct end {
	double x, g, rate;
} end;

/* Root of the cubic Hermite interpolant of the altitude on [a, b]. */
static double hermite_root(const end *a, const end *b)
{
	double d = b->x - a->x, lo = 0, hi = 1;
	for (int it = 0; it < 60; it++) {
		double u = (lo + hi) / 2, v = 1 - u;
		double p = a->g * v * v * (1 + 2 * u) + b->g * u * u * (3 - 2 * u) +
			   d * (a->rate * u * v * v - b->rate * u * u * v);
		if ((p > 0) == (a->g > 0))
			lo = u;
		else
			hi = u;
	}
	return a->x + d * (lo + hi) / 2;
}

static int inside(double x, double a, double b)
{
	return x > fmin(a, b) && x < fmax(a, b);
}

/* The step x in (0, h) from y at which the altitude reaches target, the
 * state there into out. */
static int locate(pm_ctx *m, const double *y, double h, const double *y1,
		  double target, double *x_out, double *out)
{
	end a = { 0, pm_altitude(y) - target, pm_radial_speed(y) };
	end b = { h, pm_altitude(y1) - target, pm_radial_speed(y1) };
	double aw = 1, x = hermite_root(&a, &b);
	for (int it = 0; it < 100; it++) {
		if (!inside(x, a.x, b.x))
			x = b.x - b.g * (b.x - a.x) / (b.g - aw * a.g);
		if (!inside(x, a.x, b.x))
			x = (a.x + b.x) / 2;
		rk4(m, y, x, out);
		end t = { x, pm_altitude(out) - target, pm_radial_speed(out) };
		if (fabs(t.g) <= PM_EVENT_TOL) {
			*x_out = x;
			return 0;
		}
		if ((t.g > 0) == (b.g > 0))
			aw /= 2;
		else
			a = b, aw = 1;
		b = t;
		x = t.x - t.g / t.rate;
	}
	return 1;
}

/* The whole flight: one loop. */
__attribute__((noinline)) static int mono_fly(const void *method, double h,
					      pm_ctx *m, const pm_corner *c,
					      pk_result *r)
{
	double y[PM_DIM], yn[PM_DIM], t = 0, target = PM_TURB_ALT;
	(void)method;
	pm_initial(m, c, y);
	for (;;) {
		if (t >= PM_TMAX)
			return pk_fail(r, "no impact before max_time", t);
		double hs = fmin(h, PM_TMAX - t);
		rk4(m, y, hs, yn);
		if (!pk_finite(yn, PM_DIM))
			return pk_fail(r, "non-finite state", t);
		double g = pm_altitude(yn) - target;
		if (g < -PM_EVENT_TOL &&
		    locate(m, y, hs, yn, target, &hs, yn))
			return pk_fail(r, "event not located", t);
		memcpy(y, yn, sizeof y);
		t += hs;
		r->steps++;
		if (g <= PM_EVENT_TOL && pk_event(m, r, t, y, &target))
			return 0;
	}
}

static int form_of(const char *s, pm_form *f)
{
	if (strcmp(s, "quaternion") == 0)
		*f = PM_QUAT;
	else if (strcmp(s, "angular-momentum") == 0)
		*f = PM_ANGMOM;
	else
		return 1;
	return 0;
}

int main(int argc, char **argv)
{
	pk_result r;
	if (argc == 4) {
		const pm_corner *c = pm_corner_find(argv[1]);
		pm_form f;
		double h = atof(argv[3]);
		if (!c || form_of(argv[2], &f) || !(h > 0)) {
			fprintf(stderr, "usage: monolithic [CORNER FORM STEP]\n");
			return 2;
		}
		pk_header(stdout);
		pk_timed(mono_fly, NULL, h, f, c, 1, &r); /* once: callgrind */
		pk_row(stdout, c, "plain-c", "rk4", f, "step", h, &r);
		return r.ok ? 0 : 1;
	}
	if (argc != 1) {
		fprintf(stderr, "usage: monolithic [CORNER FORM STEP]\n");
		return 2;
	}
	pk_header(stdout);
	for (int ci = 0; ci < 4; ci++)
		for (int f = PM_QUAT; f <= PM_ANGMOM; f++)
			for (int i = 0; i < PK_NSTEP; i++) {
				pk_timed(mono_fly, NULL, pk_step(i), (pm_form)f,
					 &pm_corners[ci], 5, &r);
				pk_row(stdout, &pm_corners[ci], "plain-c", "rk4",
				       (pm_form)f, "step", pk_step(i), &r);
			}
	return 0;
}
