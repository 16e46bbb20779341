/* monolithic.c - the framework-free baseline: the thesis trajectory as
 * plain C loops, the model of model.h inlined, no plugin, no function
 * table.
 *
 *  - RK4 on the unmodified or the angular-momentum equations, at one fixed
 *    step;
 *  - Strang splitting on the free-rigid-body equations, as nutate's strang
 *    flies configs/splitting/strang-CORNER.ini: kick-drift-kick with one
 *    force assembly a step (at the predicted end, carried into the next
 *    step), the free flow exact (the translation under gravity by
 *    Nystrom's method at sub-steps of at most 2 s, the torque-free rotation
 *    by nutate's torque_free.h, called directly: what is measured is the
 *    framework around it), 8 s steps above 160,000 ft, 2 s to 100,000 ft,
 *    0.5 s to 50,000 ft and 0.25 s below.
 *
 * Events as nutate locates them without dense output: a step that crosses
 * an event (100,000 ft and the ground; for strang also the band edges) is
 * re-stepped to the crossing (cubic Hermite start on the altitude and its
 * radial rate, Newton steps, Illinois fallback) to 1e-6 ft; the regime
 * flips there, and strang evaluates the loads again (as nutate does after
 * an event).
 *
 * Usage: monolithic                      sweep: every corner, formulation
 *                                        and step (and strang at its
 *                                        bands), CSV on stdout
 *        monolithic CORNER FORM STEP     one flight, one CSV row (for
 *                                        callgrind: --toggle-collect=mono_fly)
 *        monolithic CORNER strang bands [FACTOR]
 *                                        the strang flight, one CSV row
 *                                        (--toggle-collect=mono_strang_fly),
 *                                        every band's step times FACTOR
 *                                        (default 1)
 * FORM is quaternion or angular-momentum; STEP in seconds. */
#include "common.h"
#include "torque_free.h"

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

/* One step of h from y into out, of the method being located. */
typedef void (*step_fn)(void *ctx, const double *y, double h, double *out);

/* The step x in (0, h) from y at which the altitude reaches target, the
 * state there into out. */
static inline int locate(step_fn step, void *ctx, const double *y, double h,
			 const double *y1, double target, double *x_out,
			 double *out)
{
	end a = { 0, pm_altitude(y) - target, pm_radial_speed(y) };
	end b = { h, pm_altitude(y1) - target, pm_radial_speed(y1) };
	double aw = 1, x = hermite_root(&a, &b);
	for (int it = 0; it < 100; it++) {
		if (!inside(x, a.x, b.x))
			x = b.x - b.g * (b.x - a.x) / (b.g - aw * a.g);
		if (!inside(x, a.x, b.x))
			x = (a.x + b.x) / 2;
		step(ctx, y, x, out);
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

static void rk4_step(void *ctx, const double *y, double h, double *out)
{
	rk4(ctx, y, h, out);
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
		    locate(rk4_step, m, y, hs, yn, target, &hs, yn))
			return pk_fail(r, "event not located", t);
		memcpy(y, yn, sizeof y);
		t += hs;
		r->steps++;
		if (g <= PM_EVENT_TOL && pk_event(m, r, t, y, &target))
			return 0;
	}
}

/* ---- Strang splitting on the free-rigid-body equations ----------------- */

enum { PS_V = 0, PS_P = 3, PS_H = 6, PS_Q = 9 };
#define PS_GRAVITY_SUBSTEP 2.0 /* s: free-rigid-body's gravity_substep */

/* The band edges of configs/splitting/strang-*.ini and their steps: edge
 * i ends band i. */
static const double ps_edge[4] = { 160000, PM_TURB_ALT, 50000, 0 };
static const double ps_step_of[4] = { 8, 2, 0.5, 0.25 };

/* One force assembly: the aerodynamic acceleration and moment at y, both
 * in inertial axes (b[0..2], b[3..5]). */
static inline void ps_rates(pm_ctx *m, const double *y, double b[6])
{
	double t[3][3], w[3], mom[3];
	m->nfe++;
	pm_quat_to_matrix(y + PS_Q, t);
	for (int i = 0; i < 3; i++)
		w[i] = pm_dot3(t[i], y + PS_H) / pm_inertia[i];
	pm_aero(m, sqrt(pm_dot3(y + PS_P, y + PS_P)), y + PS_V,
		(const double(*)[3])t, w, b, mom);
	for (int i = 0; i < 3; i++)
		b[3 + i] = t[0][i] * mom[0] + t[1][i] * mom[1] + t[2][i] * mom[2];
}

static inline void ps_kick(double *y, const double b[6], double tau)
{
	for (int i = 0; i < 3; i++) {
		y[PS_V + i] += tau * b[i];
		y[PS_H + i] += tau * b[3 + i];
	}
}

/* The free flow over h: (P, V) under gravity by Nystrom's fourth-order
 * method, the attitude by the exact torque-free rotation; H stays. */
static inline void ps_flow(const tf_body *bd, double h, double *y)
{
	long n = (long)ceil(fabs(h) / PS_GRAVITY_SUBSTEP);
	double dt = h / (double)(n < 1 ? 1 : n), *p = y + PS_P, *v = y + PS_V;
	for (long s = 0; s < (n < 1 ? 1 : n); s++) {
		double k1[3], k2[3], k3[3], pt[3];
		pm_gravity(p, k1);
		for (int i = 0; i < 3; i++)
			pt[i] = p[i] + dt / 2 * v[i] + dt * dt / 8 * k1[i];
		pm_gravity(pt, k2);
		for (int i = 0; i < 3; i++)
			pt[i] = p[i] + dt * v[i] + dt * dt / 2 * k2[i];
		pm_gravity(pt, k3);
		for (int i = 0; i < 3; i++) {
			p[i] += dt * v[i] + dt * dt / 6 * (k1[i] + 2 * k2[i]);
			v[i] += dt / 6 * (k1[i] + 4 * k2[i] + k3[i]);
		}
	}
	double t[3][3], mb[3], q1[4], dot = 0;
	tf_step st;
	pm_quat_to_matrix(y + PS_Q, t);
	for (int i = 0; i < 3; i++)
		mb[i] = pm_dot3(t[i], y + PS_H);
	tf_flow(bd, mb, h, &st);
	pm_quat_mul(st.q, y + PS_Q, q1);
	for (int i = 0; i < 4; i++)
		dot += q1[i] * y[PS_Q + i];
	for (int i = 0; i < 4; i++) /* continuous across small steps */
		y[PS_Q + i] = dot < 0 ? -q1[i] : q1[i];
}

/* One Strang step K(h/2, b1) A(h) K(h/2, b0) from y with the loads b0 at
 * y; b1 those at the predicted end K(h/2, b0) A(h) K(h/2, b0) y. */
typedef struct ps_ctx {
	pm_ctx *m;
	const tf_body *bd;
	const double *b0;
	double b1[6];
} ps_ctx;

static inline void ps_step(ps_ctx *x, const double *y, double h, double *out)
{
	double yp[PM_DIM];
	memcpy(out, y, PM_DIM * sizeof *y);
	ps_kick(out, x->b0, h / 2);
	ps_flow(x->bd, h, out);
	memcpy(yp, out, sizeof yp);
	ps_kick(yp, x->b0, h / 2);
	ps_rates(x->m, yp, x->b1);
	ps_kick(out, x->b1, h / 2);
}

static void ps_step_fn(void *ctx, const double *y, double h, double *out)
{
	ps_step(ctx, y, h, out);
}

/* The whole strang flight: one loop.  method: the tf_body; every band's
 * step times scale. */
__attribute__((noinline)) static int mono_strang_fly(const void *method,
						     double scale, pm_ctx *m,
						     const pm_corner *c,
						     pk_result *r)
{
	double y[PM_DIM], yn[PM_DIM], b[6], t = 0;
	int band = 0;
	ps_ctx x = { m, method, b, { 0 } };
	pm_initial(m, c, y);
	ps_rates(m, y, b);
	for (;;) {
		if (t >= PM_TMAX)
			return pk_fail(r, "no impact before max_time", t);
		double hs = fmin(ps_step_of[band] * scale, PM_TMAX - t);
		ps_step(&x, y, hs, yn);
		if (!pk_finite(yn, PM_DIM))
			return pk_fail(r, "non-finite state", t);
		double g = pm_altitude(yn) - ps_edge[band];
		if (g < -PM_EVENT_TOL &&
		    locate(ps_step_fn, &x, y, hs, yn, ps_edge[band], &hs, yn))
			return pk_fail(r, "event not located", t);
		memcpy(y, yn, sizeof y);
		t += hs;
		r->steps++;
		if (g > PM_EVENT_TOL) { /* the end loads start the next step */
			memcpy(b, x.b1, sizeof b);
			continue;
		}
		if (ps_edge[band] == PM_TURB_ALT) {
			r->t100k = t;
			m->turb = 1;
		} else if (ps_edge[band] == 0) {
			r->t_impact = t;
			memcpy(r->y, y, sizeof r->y);
			return 0;
		}
		band++;
		ps_rates(m, y, b); /* a new regime, a new band: loads again */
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
	tf_body bd; /* as free-rigid-body's create: once, before the flights */
	double J[3][3] = { { pm_inertia[0], 0, 0 }, { 0, pm_inertia[1], 0 },
			   { 0, 0, pm_inertia[2] } };
	tf_body_init((const double(*)[3])J, &bd);
	if ((argc == 4 || argc == 5) && strcmp(argv[2], "strang") == 0) {
		const pm_corner *c = pm_corner_find(argv[1]);
		double scale = argc == 5 ? atof(argv[4]) : 1;
		if (!c || strcmp(argv[3], "bands") != 0 || !(scale > 0)) {
			fprintf(stderr,
				"usage: monolithic CORNER strang bands [FACTOR]\n");
			return 2;
		}
		pk_header(stdout);
		pk_timed(mono_strang_fly, &bd, scale, PM_FRB, c, 0, &r);
		pk_row(stdout, c, "plain-c", "strang", PM_FRB, "point", 0, &r);
		return r.ok ? 0 : 1;
	}
	if (argc == 4) {
		const pm_corner *c = pm_corner_find(argv[1]);
		pm_form f;
		double h = atof(argv[3]);
		if (!c || form_of(argv[2], &f) || !(h > 0)) {
			fprintf(stderr, "usage: monolithic [CORNER FORM STEP]\n");
			return 2;
		}
		pk_header(stdout);
		pk_timed(mono_fly, NULL, h, f, c, 0, &r); /* once: callgrind */
		pk_row(stdout, c, "plain-c", "rk4", f, "step", h, &r);
		return r.ok ? 0 : 1;
	}
	if (argc != 1) {
		fprintf(stderr, "usage: monolithic [CORNER FORM STEP]\n");
		return 2;
	}
	pk_header(stdout);
	for (int ci = 0; ci < 4; ci++) {
		for (int f = PM_QUAT; f <= PM_ANGMOM; f++)
			for (int i = 0; i < PK_NSTEP; i++) {
				pk_timed(mono_fly, NULL, pk_step(i), (pm_form)f,
					 &pm_corners[ci], PK_BUDGET, &r);
				pk_row(stdout, &pm_corners[ci], "plain-c", "rk4",
				       (pm_form)f, "step", pk_step(i), &r);
			}
		pk_timed(mono_strang_fly, &bd, 1, PM_FRB, &pm_corners[ci],
			 PK_BUDGET, &r);
		pk_row(stdout, &pm_corners[ci], "plain-c", "strang", PM_FRB,
		       "point", 0, &r);
	}
	return 0;
}
