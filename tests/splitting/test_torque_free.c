/* test_torque_free.c - the closed-form torque-free motion of
 * plugins/formulation/torque_free.h, checked on its own:
 *  - Carlson's R_F and R_J against Gauss-Legendre quadrature of their
 *    defining integrals, and R_F(0, 1 - m, 1) against the AGM's K(m);
 *  - Jacobi's sn, cn, dn: sn^2 + cn^2 = 1, dn^2 + m sn^2 = 1, and
 *    d sn/du = cn dn by central differences;
 *  - the flow: the group property D(h2) D(h1) = D(h1 + h2) and
 *    D(-h) D(h) = I, |m| and the energy conserved, and agreement with
 *    Euler's equations integrated by RK4 at 1/4000 of a turn, for random
 *    states of the thesis body (8, 63.9, 64.1), the symmetric one
 *    (8, 64, 64), the NESC tumbling brick, an oblate body and a body with
 *    products of inertia;
 *  - the symmetric body against its textbook solution, coning about H at
 *    |H|/I_perp while turning about its axis at (1 - I_xx/I_perp) w1;
 *  - tf_sincos against long double sinl/cosl;
 *  - the series branch (small k^2 and nu) against the general Carlson/
 *    Landen path on 6000 random bodies (any axis order, rotated or not)
 *    and momenta in its domain, at its edges (nu = 0.03, k^2 = 1e-4, the
 *    k^2 where the number of terms changes, nu = 0) and on the thesis
 *    body, and the general path just outside the domain.
 * Exit status 0 when every number is within its bound. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "torque_free.h"

static int failures;

#define CHECK(cond, ...)                                                 \
	do {                                                             \
		if (!(cond)) {                                           \
			failures++;                                      \
			printf("FAIL %s:%d: ", __FILE__, __LINE__);      \
			printf(__VA_ARGS__);                             \
			printf("\n");                                    \
		}                                                        \
	} while (0)

static double urand(unsigned long *s)
{
	*s = *s * 6364136223846793005UL + 1442695040888963407UL;
	return (double)(*s >> 11) / 9007199254740992.0;
}

/* Gauss-Legendre, 20 points on [-1, 1], for the quadratures below. */
static const double gl_x[10] = {
	0.0765265211334973, 0.2277858511416451, 0.3737060887154195,
	0.5108670019508271, 0.6360536807265150, 0.7463319064601508,
	0.8391169718222188, 0.9122344282513259, 0.9639719272779138,
	0.9931285991850949 };
static const double gl_w[10] = {
	0.1527533871307258, 0.1491729864726037, 0.1420961093183820,
	0.1316886384491766, 0.1181945319615184, 0.1019301198172404,
	0.0832767415767048, 0.0626720483341091, 0.0406014298003869,
	0.0176140071391521 };

/* int_0^inf f(t) dt with t = s^2 / (1 - s)^2... by mapping t = u/(1-u)
 * on [0, 1), in 64 panels (the integrands are smooth in u). */
typedef double (*integrand)(double t, const double *a);

static double quad_0_inf(integrand f, const double *a)
{
	double sum = 0;
	int panels = 400;
	for (int p = 0; p < panels; p++) {
		double lo = (double)p / panels, hi = (double)(p + 1) / panels;
		double mid = (lo + hi) / 2, half = (hi - lo) / 2;
		for (int k = 0; k < 10; k++)
			for (int sg = -1; sg <= 1; sg += 2) {
				double u = mid + sg * half * gl_x[k];
				double t = u * u / ((1 - u) * (1 - u));
				double dt = 2 * u / ((1 - u) * (1 - u) * (1 - u));
				sum += gl_w[k] * half * f(t, a) * dt;
			}
	}
	return sum;
}

static double rf_integrand(double t, const double *a)
{
	return 0.5 / sqrt((t + a[0]) * (t + a[1]) * (t + a[2]));
}

static double rj_integrand(double t, const double *a)
{
	return 1.5 / ((t + a[3]) * sqrt((t + a[0]) * (t + a[1]) * (t + a[2])));
}

static void test_carlson(void)
{
	unsigned long s = 7;
	double worst_f = 0, worst_j = 0;
	for (int i = 0; i < 200; i++) {
		double a[4] = { urand(&s) * 2, 0.05 + urand(&s) * 2,
				0.05 + urand(&s) * 2, 0.05 + urand(&s) * 3 };
		if (i % 4 == 0)
			a[0] = 0; /* as in K and J(K) */
		double rf = tf_rf(a[0], a[1], a[2]);
		double rj = tf_rj(a[0], a[1], a[2], a[3]);
		double qf = quad_0_inf(rf_integrand, a);
		double qj = quad_0_inf(rj_integrand, a);
		worst_f = fmax(worst_f, fabs(rf - qf) / qf);
		worst_j = fmax(worst_j, fabs(rj - qj) / qj);
	}
	printf("Carlson: R_F within %.2e, R_J within %.2e of quadrature\n",
	       worst_f, worst_j);
	/* the quadrature itself is good to about 1e-12 with a zero argument */
	CHECK(worst_f < 1e-11, "R_F off by %g", worst_f);
	CHECK(worst_j < 1e-11, "R_J off by %g", worst_j);
	double worst_k = 0;
	for (int i = 0; i < 100; i++) {
		double m = i < 50 ? pow(10, -14 + 0.28 * i) : urand(&s) * 0.999;
		if (m >= 1)
			m = 0.999;
		double a = 1, b = sqrt(1 - m);
		for (int k = 0; k < 40; k++) {
			double an = (a + b) / 2;
			b = sqrt(a * b);
			a = an;
		}
		double K = 3.141592653589793 / (2 * a);
		worst_k = fmax(worst_k, fabs(tf_rf(0, 1 - m, 1) - K) / K);
	}
	printf("Carlson: R_F(0, 1 - m, 1) = K(m) within %.2e\n", worst_k);
	CHECK(worst_k < 1e-15, "K off by %g", worst_k);
}

static void test_jacobi(void)
{
	unsigned long s = 11;
	double worst_id = 0, worst_d = 0;
	for (int i = 0; i < 500; i++) {
		double m = i % 5 == 0 ? 0 : i % 5 == 1 ? 2e-12 : urand(&s) * 0.99;
		double K = tf_rf(0, 1 - m, 1);
		double u = (urand(&s) * 2 - 1) * K, e = 1e-5;
		double sn, cn, dn, s1, c1, d1, s2, c2, d2;
		tf_jacobi(u, m, &sn, &cn, &dn);
		tf_jacobi(u + e, m, &s1, &c1, &d1);
		tf_jacobi(u - e, m, &s2, &c2, &d2);
		worst_id = fmax(worst_id, fabs(sn * sn + cn * cn - 1));
		worst_id = fmax(worst_id, fabs(dn * dn + m * sn * sn - 1));
		worst_d = fmax(worst_d, fabs((s1 - s2) / (2 * e) - cn * dn));
		/* the amplitude is F^-1: F(am u) = u */
		double ph = atan2(sn, cn);
		double F = sin(ph) * tf_rf(cos(ph) * cos(ph),
					   1 - m * sin(ph) * sin(ph), 1);
		worst_id = fmax(worst_id, fabs(F - u));
	}
	printf("Jacobi: identities within %.2e, d sn/du = cn dn within %.2e\n",
	       worst_id, worst_d);
	CHECK(worst_id < 5e-14, "identities off by %g", worst_id);
	CHECK(worst_d < 1e-9, "derivative off by %g", worst_d);
}

/* Rotation angle of a b^T. */
static double angle(double a[3][3], double b[3][3])
{
	double r[3][3];
	nt_mat_mul_t(NT_CMAT(a), NT_CMAT(b), r);
	double x = r[1][2] - r[2][1], y = r[2][0] - r[0][2],
	       z = r[0][1] - r[1][0];
	return atan2(sqrt(x * x + y * y + z * z),
		     r[0][0] + r[1][1] + r[2][2] - 1);
}

/* Euler's equations and the attitude (frame-to-body increment) by RK4 at
 * n steps: T' = -[w]x T, m' = m x w, w = J^-1 m (body axes, any J). */
static void euler_rk4(const double J[3][3], const double m0[3], double h,
		      long n, double inc[3][3], double m1[3])
{
	double Ji[3][3], det;
	det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
	      J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
	      J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			int i1 = (j + 1) % 3, i2 = (j + 2) % 3;
			int j1 = (i + 1) % 3, j2 = (i + 2) % 3;
			Ji[i][j] = (J[i1][j1] * J[i2][j2] - J[i1][j2] * J[i2][j1]) /
				   det;
		}
	double q[4] = { 0, 0, 0, 1 }, m[3];
	memcpy(m, m0, sizeof m);
	double dt = h / (double)n;
	for (long s = 0; s < n; s++) {
		double km[4][3], kq[4][4], ms[3], qs[4];
		for (int st = 0; st < 4; st++) {
			double f = st == 0 ? 0 : st == 3 ? dt : dt / 2;
			for (int i = 0; i < 3; i++)
				ms[i] = m[i] + (st ? f * km[st - 1][i] : 0);
			for (int i = 0; i < 4; i++)
				qs[i] = q[i] + (st ? f * kq[st - 1][i] : 0);
			double w[3];
			nt_mat_vec(NT_CMAT(Ji), ms, w);
			nt_cross3(ms, w, km[st]);
			nt_quat_Q_mul(qs, w, kq[st]);
			for (int i = 0; i < 4; i++)
				kq[st][i] /= 2;
		}
		for (int i = 0; i < 3; i++)
			m[i] += dt / 6 * (km[0][i] + 2 * (km[1][i] + km[2][i]) +
					  km[3][i]);
		for (int i = 0; i < 4; i++)
			q[i] += dt / 6 * (kq[0][i] + 2 * (kq[1][i] + kq[2][i]) +
					  kq[3][i]);
	}
	nt_quat_to_matrix(q, inc);
	memcpy(m1, m, sizeof m);
}

typedef struct body_case {
	const char *name;
	double J[3][3];
} body_case;

static void test_flow(void)
{
	static const body_case bodies[] = {
		{ "thesis 8 63.9 64.1", { { 8, 0, 0 }, { 0, 63.9, 0 }, { 0, 0, 64.1 } } },
		{ "symmetric 8 64 64", { { 8, 0, 0 }, { 0, 64, 0 }, { 0, 0, 64 } } },
		{ "NESC brick", { { 0.00189422, 0, 0 }, { 0, 0.006211019, 0 },
				  { 0, 0, 0.007194665 } } },
		{ "oblate 5 5 9", { { 5, 0, 0 }, { 0, 5, 0 }, { 0, 0, 9 } } },
		{ "products 3 2 4", { { 3, 0.3, -0.2 }, { 0.3, 2, 0.1 },
				      { -0.2, 0.1, 4 } } },
	};
	unsigned long s = 3;
	for (size_t b = 0; b < sizeof bodies / sizeof *bodies; b++) {
		tf_body bd;
		tf_body_init(bodies[b].J, &bd);
		double g_worst = 0, inv_worst = 0, ref_worst = 0, cons_worst = 0;
		for (int i = 0; i < 60; i++) {
			double m0[3], scale = bd.I[0] + bd.I[1] + bd.I[2];
			for (int k = 0; k < 3; k++)
				m0[k] = (urand(&s) * 2 - 1) * scale;
			if (i % 3 == 0) { /* the thesis' nearly pure roll */
				m0[0] = 20 * bodies[b].J[0][0];
				m0[1] *= 3e-3, m0[2] *= 3e-3;
			}
			double h1 = (urand(&s) * 2 - 1) * 4,
			       h2 = (urand(&s) * 2 - 1) * 4;
			tf_step a, c, d, e;
			tf_flow(&bd, m0, h1, &a);
			tf_flow(&bd, a.m1, h2, &c);
			tf_flow(&bd, m0, h1 + h2, &d);
			tf_flow(&bd, a.m1, -h1, &e);
			double comp[3][3], id[3][3] = { { 1, 0, 0 }, { 0, 1, 0 },
							{ 0, 0, 1 } };
			double ia[3][3], ic[3][3], id_[3][3], ie[3][3];
			tf_step_matrix(&a, ia);
			tf_step_matrix(&c, ic);
			tf_step_matrix(&d, id_);
			tf_step_matrix(&e, ie);
			nt_mat_mul(NT_CMAT(ic), NT_CMAT(ia), comp);
			g_worst = fmax(g_worst, angle(comp, id_));
			nt_mat_mul(NT_CMAT(ie), NT_CMAT(ia), comp);
			inv_worst = fmax(inv_worst, angle(comp, id));
			/* |m| and the kinetic energy */
			double w0[3], w1[3], g0 = nt_norm3(m0);
			nt_mat_vec(NT_CMAT(bd.U), m0, w0);
			nt_mat_vec(NT_CMAT(bd.U), a.m1, w1);
			double e0 = 0, e1 = 0;
			for (int k = 0; k < 3; k++)
				e0 += w0[k] * w0[k] / bd.I[k],
				e1 += w1[k] * w1[k] / bd.I[k];
			cons_worst = fmax(cons_worst,
					  fabs(nt_norm3(a.m1) - g0) / g0);
			cons_worst = fmax(cons_worst, fabs(e1 - e0) / e0);
			/* against Euler's equations, a few cases only */
			if (i < 12) {
				double inc[3][3], m1[3];
				double wmax = g0 / fmin(bd.I[0], fmin(bd.I[1],
								     bd.I[2]));
				long n = (long)(4000 * wmax * fabs(h1) / 6.28) + 100;
				euler_rk4(bodies[b].J, m0, h1, n, inc, m1);
				double dm = 0;
				for (int k = 0; k < 3; k++)
					dm = fmax(dm, fabs(m1[k] - a.m1[k]) / g0);
				ref_worst = fmax(ref_worst, fmax(angle(inc, ia), dm));
			}
		}
		printf("flow %-20s: group %.2e rad, inverse %.2e rad, |m| and "
		       "energy %.2e, against RK4 %.2e\n", bodies[b].name,
		       g_worst, inv_worst, cons_worst, ref_worst);
		CHECK(g_worst < 1e-13, "%s: group property off by %g rad",
		      bodies[b].name, g_worst);
		CHECK(inv_worst < 1e-13, "%s: D(-h) D(h) off by %g rad",
		      bodies[b].name, inv_worst);
		CHECK(cons_worst < 1e-13, "%s: invariants off by %g",
		      bodies[b].name, cons_worst);
		CHECK(ref_worst < 2e-12, "%s: off Euler's equations by %g",
		      bodies[b].name, ref_worst);
	}
}

/* The symmetric body (8, 64, 64) against the textbook closed form, with
 * no elliptic functions: T(t) = R_e1(W t) T0-frame... written as
 * frame-to-body increments: inc = turn(e1, -W t)^T-free form below. */
static void test_symmetric(void)
{
	tf_body bd = { .I = { 8, 64, 64 },
		       .U = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } },
		       .diagonal = 1 };
	tf_body_prepare(&bd);
	unsigned long s = 5;
	double worst = 0;
	for (int i = 0; i < 100; i++) {
		double w0[3] = { 20 * (urand(&s) * 2 - 1), urand(&s) - 0.5,
				 urand(&s) - 0.5 };
		double m0[3] = { 8 * w0[0], 64 * w0[1], 64 * w0[2] };
		double t = urand(&s) * 60, G = nt_norm3(m0);
		/* body-to-inertial: R(t) = Rot(h, G t / Ip) R0 Rot(e1, W t), with
		 * R0 = I (inertial axes = body axes at t0), h = m0 / G; the
		 * frame-to-body increment is R(t)^T. */
		double W = (1 - 8.0 / 64) * w0[0], hh[3] = { m0[0] / G,
							  m0[1] / G, m0[2] / G };
		double e1[3] = { 1, 0, 0 }, A[3][3], B[3][3], R[3][3], inc[3][3];
		/* tf_turn(n, a) is exp(-a [n]x), the transpose of the active
		 * rotation by a about n */
		tf_turn(hh, G * t / 64, A);
		tf_turn(e1, W * t, B);
		nt_mat_mul(NT_CMAT(B), NT_CMAT(A), R); /* (A_rot B_rot)^T */
		memcpy(inc, R, sizeof inc);
		tf_step st;
		tf_flow(&bd, m0, t, &st);
		double sinc[3][3];
		tf_step_matrix(&st, sinc);
		worst = fmax(worst, angle(sinc, inc));
	}
	printf("symmetric body against its closed form over 0 to 60 s: %.2e "
	       "rad\n", worst);
	CHECK(worst < 1e-11, "symmetric closed form off by %g rad", worst);
}

/* tf_sincos against long double sinl/cosl (and libm's sin/cos): the
 * absolute error over arguments in the ranges the flow meets and up to
 * the 8e5 where it hands over to libm. */
static void test_sincos(void)
{
	unsigned long s = 13;
	double worst = 0, worst_libm = 0;
	for (int i = 0; i < 400000; i++) {
		double span = i % 4 == 0 ? 1 : i % 4 == 1 ? 100 : i % 4 == 2 ? 1e4 : 8e5;
		double x = (urand(&s) * 2 - 1) * span, sn, cs;
		if (i % 1000 == 0) /* near multiples of pi/2 */
			x = floor(x / 1.5707963267948966) * 1.5707963267948966;
		tf_sincos(x, &sn, &cs);
		long double ls = sinl((long double)x), lc = cosl((long double)x);
		worst = fmax(worst, fmax(fabsl(sn - ls), fabsl(cs - lc)));
		worst_libm = fmax(worst_libm, fmax(fabsl(sin(x) - ls),
						   fabsl(cos(x) - lc)));
	}
	/* beyond 8e5 it is libm's */
	static const double big[] = { 8.000001e5, -3e6, 1e12, INFINITY, NAN };
	for (size_t i = 0; i < sizeof big / sizeof *big; i++) {
		double sn, cs;
		tf_sincos(big[i], &sn, &cs);
		CHECK((sn == sin(big[i]) || (isnan(sn) && isnan(sin(big[i])))) &&
			      (cs == cos(big[i]) ||
			       (isnan(cs) && isnan(cos(big[i])))),
		      "tf_sincos(%g) is not libm's", big[i]);
	}
	printf("tf_sincos: within %.2e of sinl/cosl (libm's sin/cos: %.2e)\n",
	       worst, worst_libm);
	CHECK(worst < 1.5 * DBL_EPSILON, "tf_sincos off by %g", worst);
}

/* Rotation angle between two increment quaternions (either sign). */
static double quat_angle(const double a[4], const double b[4])
{
	double d = fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
	double na = nt_quat_norm(a), nb = nt_quat_norm(b);
	d = fmin(1, d / (na * nb));
	/* 2 acos(d), without acos's loss near 1 */
	double x = a[3] * b[0] - a[0] * b[3] - (a[1] * b[2] - a[2] * b[1]);
	double y = a[3] * b[1] - a[1] * b[3] - (a[2] * b[0] - a[0] * b[2]);
	double z = a[3] * b[2] - a[2] * b[3] - (a[0] * b[1] - a[1] * b[0]);
	return 2 * atan2(sqrt(x * x + y * y + z * z) / (na * nb), d);
}

/* A body whose momentum circles the principal axis c with parameter nu
 * about it (0 <= nu): moments (Ia, Ib, Ic) with Ib from nu. */
static void series_body(unsigned long *s, double nu, int about_hi,
			int rotate, double J[3][3], int *ax)
{
	double Ic = 1 + 9 * urand(s), r = 1.2 + 8 * urand(s);
	double Ia = about_hi ? Ic / r : Ic * r; /* c the lowest or highest */
	double Ib = Ia * Ic * (1 + nu) / (Ic + nu * Ia);
	double I[3];
	/* a random assignment of (a, b, c) to the body's axes */
	int perm = (int)(urand(s) * 6);
	static const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 },
					 { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
	for (int k = 0; k < 3; k++)
		ax[k] = perms[perm][k];
	I[ax[0]] = Ia, I[ax[1]] = Ib, I[ax[2]] = Ic;
	memset(J, 0, 9 * sizeof(double));
	for (int k = 0; k < 3; k++)
		J[k][k] = I[k];
	if (rotate) { /* J = R^T diag R for a random rotation R */
		double q[4], R[3][3], t[3][3];
		for (int k = 0; k < 4; k++)
			q[k] = urand(s) * 2 - 1;
		nt_quat_to_matrix(q, R);
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				t[i][j] = I[i] * R[i][j];
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				J[i][j] = R[0][i] * t[0][j] + R[1][i] * t[1][j] +
					  R[2][i] * t[2][j];
		for (int i = 0; i < 3; i++) /* exactly symmetric */
			for (int j = 0; j < i; j++)
				J[i][j] = J[j][i];
	}
}

/* The series branch against the general (Carlson/Landen) path on random
 * bodies and momenta inside the branch's domain (nu <= 0.03, k^2 <= 1e-4)
 * and at its edges: the same flow to rounding.  Rounding of either grows
 * with the angles turned, so the difference is also reported in units of
 * DBL_EPSILON (1 + the phase and the turn about H). */
static void test_series(void)
{
	unsigned long s = 17;
	double worst_q = 0, worst_m = 0, worst_rel = 0, worst_at = 0;
	double worst_q100 = 0, worst_m100 = 0;
	int n_series = 0, n_cases = 0;
	for (int i = 0; i < 6000; i++) {
		double nu, k2;
		/* nu: log-uniform, 0 (axisymmetric) and the edge 0.03 */
		if (i % 10 == 0)
			nu = 0;
		else if (i % 10 == 1) /* the edge, less the rounding of nu */
			nu = TF_SERIES_NU_MAX * (1 - 1e-12);
		else
			nu = fmin(pow(10, -9 + 7.5 * urand(&s)),
				  TF_SERIES_NU_MAX * (1 - 1e-12));
		int about_hi = i % 2, ax[3];
		double J[3][3];
		series_body(&s, nu, about_hi, i % 3 == 0, J, ax);
		tf_body bd;
		tf_body_init(NT_CMAT(J), &bd);
		/* k^2: log-uniform to the edge 1e-4, with the edge itself and
		 * the thresholds where the number of terms (F's; J's, which are
		 * the body's) or the evaluation (straight-line below
		 * TF_FAST_M_MAX) changes */
		const double *mj = bd.cen[about_hi].mj;
		const double edges[] = { 1e-4, 7.6e-5, 2.9e-6, TF_FAST_M_MAX,
					 4.2e-9, 2.4e-9, 1e-17, mj[0], mj[1],
					 mj[2], mj[3] };
		k2 = i % 7 == 0 ? edges[(i / 7) % 11] : 1;
		if (k2 <= TF_SERIES_M_MAX) /* J's thresholds may lie beyond */
			k2 *= 1 + 1e-9 * (urand(&s) - 0.5);
		else
			k2 = pow(10, -18 + 14 * urand(&s));
		/* below the edge by more than the momentum below makes of k^2:
		 * B = sqrt(1 + nu) A keeps nu to about 1e-16 / nu (2e-7 at the
		 * smallest nu) */
		k2 = fmin(k2, TF_SERIES_M_MAX * (1 - 1e-6));
		/* the momentum on the polhode: (A cos phi, B sin phi, C dn) in
		 * (a, b, c), |m| such that the spin is 0.1 to 30 rad/s */
		double Ia = J[ax[0]][ax[0]], Ic = J[ax[2]][ax[2]];
		if (i % 3 == 0) { /* rotated: the moments as tf_body_init found */
			double lo = fmin(bd.I[0], fmin(bd.I[1], bd.I[2]));
			double hi = fmax(bd.I[0], fmax(bd.I[1], bd.I[2]));
			Ia = about_hi ? lo : hi, Ic = about_hi ? hi : lo;
		}
		double w = pow(10, -1 + 2.5 * urand(&s)), Cm = Ic * w;
		double A = nu > 0 ? Cm * sqrt(k2 / nu)
				  : Cm * pow(10, -9 + 8.5 * urand(&s));
		double B = sqrt(1 + nu) * A, ph = urand(&s) * 6.283185307179586;
		double mw[3] = { A * cos(ph), B * sin(ph),
				 Cm * sqrt(1 - (nu > 0 ? k2 : 0) * sin(ph) * sin(ph)) };
		if (urand(&s) < 0.5)
			mw[2] = -mw[2];
		if (urand(&s) < 0.5) /* the b sign of an odd permutation */
			mw[1] = -mw[1];
		double mp[3], m0[3];
		mp[ax[0]] = mw[0], mp[ax[1]] = mw[1], mp[ax[2]] = mw[2];
		if (bd.diagonal)
			memcpy(m0, mp, sizeof m0);
		else { /* the same momentum about the rotated body's axes: keep
			* it random but inside the domain by building it from
			* the principal axes tf_body_init found */
			double g = nt_norm3(mp), mq[3];
			int lo = bd.lo, hi = bd.hi, mid = bd.mid;
			int c = about_hi ? hi : lo, a = about_hi ? lo : hi;
			mq[a] = mw[0], mq[mid] = mw[1], mq[c] = mw[2];
			nt_mat_t_vec(NT_CMAT(bd.U), mq, m0);
			(void)g;
		}
		double h = (urand(&s) < 0.5 ? -1 : 1) *
			   pow(10, -6 + 7.8 * urand(&s));
		if (i % 97 == 0)
			h = 1e-12;
		tf_step sa, sc;
		int path = tf_flow_with(&bd, m0, h, TF_AUTO, &sa);
		int pc = tf_flow_with(&bd, m0, h, TF_CARLSON, &sc);
		n_cases++;
		if (path != TF_PATH_SERIES) {
			CHECK(0, "case %d (nu %g, k2 %g): the series branch was "
			      "not taken (path %d)", i, nu, k2, path);
			continue;
		}
		CHECK(pc == TF_PATH_CARLSON, "case %d: TF_CARLSON took path %d",
		      i, pc);
		n_series++;
		double g = nt_norm3(m0), dm = 0;
		for (int k = 0; k < 3; k++)
			dm = fmax(dm, fabs(sa.m1[k] - sc.m1[k]) / g);
		double dq = quat_angle(sa.q, sc.q);
		/* the angles turned: the nutation phase and the turn about H */
		double turned = fabs(h) * (w * 2 + g / fmin(Ia, Ic));
		double rel = fmax(dq, dm) / (DBL_EPSILON * (1 + turned));
		if (dq > worst_q)
			worst_q = dq, worst_at = turned;
		worst_m = fmax(worst_m, dm);
		worst_rel = fmax(worst_rel, rel);
		if (turned <= 100) {
			worst_q100 = fmax(worst_q100, dq);
			worst_m100 = fmax(worst_m100, dm);
		}
		CHECK(rel < 8, "case %d (nu %g, k2 %g, h %g): series and "
		      "Carlson differ by %.3e rad, %.3e in m (%.1f eps (1 + "
		      "%.3g rad))", i, nu, k2, h, dq, dm, rel, turned);
	}
	printf("series branch against Carlson/Landen, %d random bodies and "
	       "momenta (nu 0 to 0.03, k^2 0 to 1e-4, h 1e-6 to 60 s): "
	       "increments within %.2e rad (at %.3g rad turned), m within "
	       "%.2e of |m|; at most %.1f eps (1 + the angle turned); where "
	       "at most 100 rad are turned: %.2e rad, %.2e of |m|\n",
	       n_series, worst_q, worst_at, worst_m, worst_rel, worst_q100,
	       worst_m100);
	CHECK(n_series == n_cases, "%d of %d cases on the series branch",
	      n_series, n_cases);
	/* the thesis body (8, 63.9, 64.1) as it flies: a 20 rad/s roll with
	 * pitch and yaw rates up to 0.05 rad/s, at the bands' steps */
	{
		double J[3][3] = { { 8, 0, 0 }, { 0, 63.9, 0 }, { 0, 0, 64.1 } };
		tf_body bd;
		tf_body_init(NT_CMAT(J), &bd);
		double wq = 0, wm = 0;
		for (int i = 0; i < 2000; i++) {
			double m0[3] = { 8 * (19 + 2 * urand(&s)),
					 63.9 * 0.05 * (urand(&s) * 2 - 1),
					 64.1 * 0.05 * (urand(&s) * 2 - 1) };
			static const double hs[] = { 0.25, 0.5, 2, 8, 30 };
			double h = hs[i % 5] * (1 + 1e-3 * urand(&s));
			tf_step sa, sc;
			CHECK(tf_flow_with(&bd, m0, h, TF_AUTO, &sa) == TF_PATH_SERIES,
			      "thesis body: not on the series branch");
			tf_flow_with(&bd, m0, h, TF_CARLSON, &sc);
			double g = nt_norm3(m0);
			wq = fmax(wq, quat_angle(sa.q, sc.q));
			for (int k = 0; k < 3; k++)
				wm = fmax(wm, fabs(sa.m1[k] - sc.m1[k]) / g);
		}
		printf("series branch against Carlson/Landen, the thesis body "
		       "at 0.25 to 30 s: increments within %.2e rad, m within "
		       "%.2e of |m|\n", wq, wm);
		CHECK(wq < 1e-12 && wm < 1e-13, "thesis body: %g rad, %g", wq,
		      wm);
	}
	/* just outside the domain: the general path */
	{
		double J[3][3];
		int ax[3];
		series_body(&s, 0.031, 0, 0, J, ax);
		tf_body bd;
		tf_body_init(NT_CMAT(J), &bd);
		double m0[3] = { 0 };
		m0[ax[2]] = 10, m0[ax[0]] = 0.01;
		tf_step st;
		CHECK(tf_flow_with(&bd, m0, 1, TF_AUTO, &st) == TF_PATH_CARLSON,
		      "nu = 0.031 did not take the general path");
		series_body(&s, 0.01, 0, 0, J, ax);
		tf_body_init(NT_CMAT(J), &bd);
		double Ia = J[ax[0]][ax[0]], Ic = J[ax[2]][ax[2]];
		(void)Ia;
		m0[ax[2]] = Ic, m0[ax[0]] = Ic * sqrt(1.1e-4 / 0.01);
		CHECK(tf_flow_with(&bd, m0, 1, TF_AUTO, &st) == TF_PATH_CARLSON,
		      "k^2 = 1.1e-4 did not take the general path");
	}
}

int main(void)
{
	test_carlson();
	test_jacobi();
	test_flow();
	test_symmetric();
	test_sincos();
	test_series();
	printf("%d failures\n", failures);
	return failures ? 1 : 0;
}
