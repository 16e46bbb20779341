/* torque_free.h - the exact torque-free motion of a rigid body, header-only
 * (static inline: plugins may not link each other, and the tests include
 * it directly).  Used by the free-rigid-body formulation's free flow.
 *
 * The body angular momentum m (principal axes) obeys Euler's equations
 * m' = m x omega, omega = I^-1 m, and the attitude follows.  The solution
 * (Landau and Lifshitz, Mechanics, section 37; Celledoni, Fasso, Safstrom
 * and Zanna, SIAM J. Sci. Comput. 30, 2008):
 *
 *  - Of the two extreme principal axes, the polhode of m circles one, c;
 *    a is the other extreme axis and b the middle one, ordered so that
 *    (a, b, c) is right-handed (b's sign flipped when the permutation is
 *    odd).  With nu = (1/Ia - 1/Ib) / (1/Ib - 1/Ic) >= 0,
 *        A^2 = ma^2 + mb^2 / (1 + nu),  B^2 = (1 + nu) A^2,
 *        C^2 = mc^2 + mb^2 nu / (1 + nu),  k^2 = nu A^2 / C^2 < 1,
 *    m(t) = (A cn u, B sn u, C dn u | k^2), u = u0 + lambda t,
 *    lambda = sqrt(1 + nu) C (1/Ib - 1/Ic).
 *  - The attitude: T(t) = B(m(t))^T Z(dphi) B(m(t0)) T(t0) for the
 *    frame-to-body matrix T, where B(m) takes body axes to a frame whose
 *    z axis is m (rows (mb, -ma, 0)/mp, (mc ma, mc mb, -mp^2)/(|m| mp),
 *    m/|m|, mp = hypot(ma, mb)) and Z is the turn about that z axis by
 *        dphi = |m| dt / Ia + |m| (1 + nu) (1/Ib - 1/Ia) (J(u1) - J(u0)) / lambda,
 *        J(u) = int_0^u sn^2 / (1 + nu sn^2) du
 *             = (1/3) sn^3 R_J(cn^2, dn^2, 1, 1 + nu sn^2)   for |u| <= K,
 *    extended by J(u + 2K) = J(u) + 2 J(K).  (The integrand of dphi is
 *    |m| (ma^2/Ia + mb^2/Ib) / (ma^2 + mb^2), the rate at which the body
 *    turns about its constant inertial angular momentum.)
 *  - An axially symmetric body (Ia = Ib) has nu = k = 0: the transverse
 *    momentum turns in the body at lambda = (1 - Ic/Ia) omega_c and the
 *    body cones about the inertial angular momentum at |m| / Ia.
 *
 * Two evaluations of the closed form.  The general path (any k^2): one
 * atan2, two R_F, two R_J (none when Ia = Ib), one Jacobi sn cn dn (a few
 * Landen steps).  The series branch (k^2 <= 1e-4 and nu <= 0.03, as the
 * thesis body in flight; see "the series branch" below): the amplitude's
 * series, one Newton step and one sine and cosine, as straight-line code
 * where k^2 <= 1e-6 and few terms are needed (tf_elliptic_series).
 * tf_flow takes the series branch where it applies;
 * tf_flow_with(..., TF_CARLSON, ...) always the general path (the tests
 * compare the two).
 *
 * The constants that depend on the body only (the principal axes, nu,
 * lambda / C, the series' coefficients in nu) are computed once, by
 * tf_body_init.  The increment is assembled as a quaternion, the product
 * B(m1)^* Z(dphi) B(m0) of three with no trigonometry but the half turn
 * dphi / 2 (tf_align_quat), so a caller that carries a quaternion needs
 * no matrix.  Near the separatrix (k^2 > 1 - 1e-9: the middle axis) the
 * closed form is ill-conditioned; tf_flow() then integrates Euler's
 * equations with RK4 at steps of 1/200 of a turn instead (rounding-level
 * for the cases met).
 */
#ifndef NUTATE_TORQUE_FREE_H
#define NUTATE_TORQUE_FREE_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "nutate/rotation.h"

/* ---- Carlson's symmetric elliptic integrals (Carlson, Numer. Algorithms
 * 10, 1995, algorithms 1 and 3: duplication until the arguments agree,
 * then the fifth-order Taylor expansion; relative error below 1e-15). ---- */

static inline double tf_max3(double a, double b, double c)
{
	return fmax(a, fmax(b, c));
}

/* R_F(x, y, z), x, y, z >= 0, at most one zero. */
static inline double tf_rf(double x, double y, double z)
{
	double a0 = (x + y + z) / 3, a = a0, f = 1;
	double q = pow(3 * DBL_EPSILON, -1.0 / 6) *
		   tf_max3(fabs(a0 - x), fabs(a0 - y), fabs(a0 - z));
	double x0 = x, y0 = y;
	for (int m = 0; m < 60 && f * q >= fabs(a); m++) {
		double sx = sqrt(x), sy = sqrt(y), sz = sqrt(z);
		double lam = sx * sy + sx * sz + sy * sz;
		a = (a + lam) / 4, x = (x + lam) / 4, y = (y + lam) / 4,
		z = (z + lam) / 4, f /= 4;
	}
	double X = (a0 - x0) * f / a, Y = (a0 - y0) * f / a, Z = -X - Y;
	double e2 = X * Y - Z * Z, e3 = X * Y * Z;
	return (1 - e2 / 10 + e3 / 14 + e2 * e2 / 24 - 3 * e2 * e3 / 44) /
	       sqrt(a);
}

/* R_C(1, 1 + e), e > -1. */
static inline double tf_rc1(double e)
{
	if (fabs(e) < 1e-3) /* 1 - e/3 + e^2/5 - ..., to rounding */
		return 1 - e / 3 + e * e / 5 - e * e * e / 7 +
		       e * e * e * e / 9 - e * e * e * e * e / 11;
	double s = sqrt(fabs(e));
	return e > 0 ? atan(s) / s : atanh(s) / s;
}

/* R_J(x, y, z, p), x, y, z >= 0 (at most one zero), p > 0. */
static inline double tf_rj(double x, double y, double z, double p)
{
	double a0 = (x + y + z + 2 * p) / 5, a = a0, f = 1, fe = 1, sum = 0;
	double delta = (p - x) * (p - y) * (p - z);
	double q = pow(DBL_EPSILON / 4, -1.0 / 6) *
		   fmax(tf_max3(fabs(a0 - x), fabs(a0 - y), fabs(a0 - z)),
			fabs(a0 - p));
	double x0 = x, y0 = y, z0 = z;
	for (int m = 0; m < 60 && f * q >= fabs(a); m++) {
		double sx = sqrt(x), sy = sqrt(y), sz = sqrt(z), sp = sqrt(p);
		double lam = sx * sy + sx * sz + sy * sz;
		double d = (sp + sx) * (sp + sy) * (sp + sz);
		sum += f * tf_rc1(fe * delta / (d * d)) / d;
		a = (a + lam) / 4, x = (x + lam) / 4, y = (y + lam) / 4,
		z = (z + lam) / 4, p = (p + lam) / 4, f /= 4, fe /= 64;
	}
	double X = (a0 - x0) * f / a, Y = (a0 - y0) * f / a,
	       Z = (a0 - z0) * f / a, P = (-X - Y - Z) / 2;
	double e2 = X * Y + X * Z + Y * Z - 3 * P * P;
	double e3 = X * Y * Z + 2 * e2 * P + 4 * P * P * P;
	double e4 = (2 * X * Y * Z + e2 * P + 3 * P * P * P) * P;
	double e5 = X * Y * Z * P * P;
	return f / (a * sqrt(a)) *
		       (1 - 3 * e2 / 14 + e3 / 6 + 9 * e2 * e2 / 88 -
			3 * e4 / 22 - 9 * e2 * e3 / 52 + 3 * e5 / 26) +
	       6 * sum;
}

/* ---- Jacobi's elliptic functions, parameter mk = k^2 in [0, 1): the
 * descending Landen transformation (Abramowitz and Stegun 16.4.3).  Best
 * for |u| <= K(mk); callers reduce u first. ---- */
static inline void tf_jacobi(double u, double mk, double *sn, double *cn,
			     double *dn)
{
	double a[24], c[24], b = sqrt(1 - mk);
	int n = 0;
	a[0] = 1, c[0] = sqrt(mk);
	while (n < 23 && c[n] > DBL_EPSILON * a[n]) {
		a[n + 1] = (a[n] + b) / 2;
		c[n + 1] = c[n] * c[n] / (4 * a[n + 1]); /* (a_n - b_n) / 2 */
		b = sqrt(a[n] * b);
		n++;
	}
	double phi = ldexp(a[n] * u, n);
	for (int i = n; i > 0; i--)
		phi = (phi + asin(c[i] / a[i] * sin(phi))) / 2;
	*sn = sin(phi);
	*cn = cos(phi);
	/* not the ratio cn / cos(phi1 - phi) of the transformation, which
	 * loses digits where cn is small: both terms here are positive */
	*dn = sqrt((1 - mk) + mk * *cn * *cn);
}

/* ---- the series branch: small k^2 and nu --------------------------------
 * The thesis body (8, 63.9, 64.1 slug ft^2) spinning at 20 rad/s has
 * nu ~ 4.5e-4 and k^2 = m ~ 2.4e-9: its elliptic functions are the circular
 * ones to nine digits, and Carlson's duplication and Landen's descent spend
 * most of their work rediscovering that.  In the amplitude
 * phi = am(u | m) (sn = sin phi, cn = cos phi, dn = sqrt(1 - m sin^2 phi))
 * both integrals of the flow are rapidly converging series:
 *
 *   u = F(phi | m) = int_0^phi (1 - m sin^2)^(-1/2) = sum_j a_j m^j S_j(phi),
 *   J = int_0^phi sin^2 / ((1 + nu sin^2) sqrt(1 - m sin^2))
 *     = sum_(j, i >= 0) a_j m^j (-nu)^i S_(j+i+1)(phi),
 *
 * with a_j = binom(2j, j) / 4^j (the coefficients of (1 - x)^(-1/2)), and
 * S_n(phi) = int_0^phi sin^(2n) = a_n phi + s_n(phi), whose periodic part
 * obeys s_0 = 0, s_n = (2n-1)/(2n) s_(n-1) - sin^(2n-1) phi cos phi / (2n),
 * i.e. s_n = -sum_(k <= n) (a_n / a_k) t_k / (2k), t_k = sin cos sin^(2k-2).
 * Summed by t_k, each integral is a secular part plus sin cos times a
 * polynomial in x = sin^2 phi whose coefficients are tails of the series:
 *
 *   F(phi) = Kc phi + f(phi),  Kc = sum_j a_j^2 m^j = 2 K / pi,
 *       f = sin cos sum_k fc_k x^(k-1),  fc_k = -(sum_(j>=k) a_j^2 m^j) / (2k a_k);
 *   J(phi) = Jc phi + j(phi),  Jc = sum_j a_j m^j D_j = 2 J(K) / pi,
 *       j = sin cos sum_j a_j m^j Q_j(x),
 *       D_j = sum_i (-nu)^i a_(j+i+1),
 *       Q_j = sum_k C_jk x^(k-1),  C_jk = -(sum_(n >= max(k, j+1)) (-nu)^(n-1-j) a_n) / (2k a_k),
 *
 * where D_j and C_jk depend on the body only (tf_body_init computes them
 * once per centre) and a flow combines them with the powers of its m.
 *
 * Truncation, below TF_SERIES_EPS = 1e-17 relative: the terms of F drop as
 * a_j^2 m^j and |s_j| <= 2 a_j, so F stops at nf with 4 a_(nf+1)^2 m^(nf+1)
 * <= 1e-17 (nf = 1 at m = 2.4e-9: F = phi (1 + m/4) - (m/8) sin 2 phi).  As
 * 0 <= S_n <= S_1 <= (1 + nu) J, the terms of J dropped beyond i = im or
 * j = jm are below 1.1 (nu^(im+1) + a_(jm+1) m^(jm+1)) of J for nu <= 0.03.
 * J only corrects the turn: its integrand, kappa sn^2 / (1 + nu sn^2)
 * against 1 / I_a, is at most rho = |kappa| I_a of the turn's rate, so J
 * needs the relative precision eps = 1e-17 / rho (1e-17 where rho >= 1)
 * for the turn's, and im (per body) and jm (per flow) make each part
 * <= eps / 4: rho = 3.1e-3, im = 4 and jm = 1 for the thesis body, whose
 * turn is then exact to about 1e-17 rad.  The branch is taken for
 * m <= 1e-4 and nu <= 0.03 (then nf, jm <= 4, im <= 11); outside, the
 * Carlson/Landen path above is used.
 *
 * The flow then needs no u at all.  phi0 is known by its sine and cosine,
 * s0 = mb / B, c0 = ma / A (no atan2).  The end amplitude solves
 * Kc (phi1 - phi0) + f(phi1) - f(phi0) = lambda h: its first guess
 * phi0 + v, v = (lambda h + f(phi0)) / Kc, is within |f| <= m/8 of it, and
 * Newton's method on d = phi1 - phi0 - v (G = Kc d + f(phi0 + v + d),
 * G' = 1 / dn) gains the factor (m/4) |step| per step: one step at the
 * thesis' m (the next would be below 1e-28 rad), two at m = 1e-4.  The sine
 * and cosine of phi0 + v come from one sin/cos of v by the addition
 * theorem, and those of phi0 + v + d from them with cos d = 1 - d^2/2,
 * sin d = d - d^3/6 (|d| <= m/8: the next terms are below 1e-21).  Finally
 * J(phi1) - J(phi0) = Jc (v + d) + j(phi1) - j(phi0): the secular part from
 * the phase difference itself, never from two large phases.  One sin/cos
 * for the whole elliptic part, where the general path takes two R_F, two
 * R_J, an atan2 and a Landen descent with its arcsines. */

enum {
	TF_SERIES_JM = 4,  /* highest power of m in J (m <= 1e-4) */
	TF_SERIES_IM = 11, /* highest power of nu in J (nu <= 0.03) */
	TF_SERIES_NK = TF_SERIES_JM + TF_SERIES_IM + 1 /* highest k in Q_j */
};
#define TF_SERIES_M_MAX 1e-4
#define TF_SERIES_NU_MAX 0.03
#define TF_SERIES_EPS 1e-17

/* a_j = binom(2j, j) / 4^j, exact in binary */
static const double tf_ser_a[TF_SERIES_NK + 1] = {
	1, 1.0 / 2, 3.0 / 8, 5.0 / 16, 35.0 / 128, 63.0 / 256, 231.0 / 1024,
	429.0 / 2048, 6435.0 / 32768, 12155.0 / 65536, 46189.0 / 262144,
	88179.0 / 524288, 676039.0 / 4194304, 1300075.0 / 8388608,
	5014575.0 / 33554432, 9694845.0 / 67108864,
	300540195.0 / 2147483648.0
};

/* 1 / (2 k a_k) = 4^k / (2 k binom(2k, k)) */
static const double tf_ser_inv2ka[TF_SERIES_NK + 1] = {
	0, 1, 2.0 / 3, 8.0 / 15, 16.0 / 35, 128.0 / 315, 256.0 / 693,
	1024.0 / 3003, 2048.0 / 6435, 32768.0 / 109395, 65536.0 / 230945,
	262144.0 / 969969, 524288.0 / 2028117, 4194304.0 / 16900975,
	8388608.0 / 35102025, 33554432.0 / 145422675,
	67108864.0 / 300540195
};

/* How many powers of m F needs: nf = the number of thresholds below m,
 * each the m at which the first term left out, 4 a_(n+1)^2 m^(n+1), is
 * 1e-17, rounded down.  (J's, which depend on the body, are the centre's
 * mj.) */
static const double tf_ser_mf[TF_SERIES_JM] = { 1e-17, 4.2e-9, 2.9e-6, 7.6e-5 };

/* sum_(k = 1..n) c[k] x^(k-1) */
static inline double tf_series_poly(const double *c, int n, double x)
{
	double p = 0;
	for (int k = n; k >= 1; k--)
		p = p * x + c[k];
	return p;
}

/* Two doubles in one register (SSE2's on x86-64; elsewhere the compiler's
 * pair of scalars): each lane computes as a double alone would. */
typedef double tf_pair __attribute__((vector_size(16)));

/* sin x and cos x, for the series branch: within about one unit in the
 * last place of libm's, at a third of its instructions.  For |x| <= 8e5
 * (else libm's): x = k pi/2 + r, |r| <= pi/4, with pi/2 in two pieces, the
 * first of 33 bits so that k P1 and x - k P1 are exact for |k| < 2^20
 * (Cody and Waite), which leaves r within half an ulp plus |k| 7e-27 rad;
 * then the Taylor polynomials of sin r to r^17 and of cos r to r^16, whose
 * truncation errors (pi/4)^19/19! and (pi/4)^18/18! are below 2.1e-18. */
static inline void tf_sincos(double x, double *s, double *c)
{
	if (!(fabs(x) <= 8e5)) {
		*s = sin(x), *c = cos(x);
		return;
	}
	const double shift = 0x1.8p52; /* adding it rounds to an integer */
	double k = (x * 0x1.45f306dc9c883p-1 + shift) - shift; /* x 2/pi */
	double r = (x - k * 0x1.921fb544p+0) - k * 0x1.0b4611a626331p-34;
	double z = r * r;
	/* sin r = r + r z P(z), cos r = 1 + z Q(z): P and Q by Horner's rule
	 * side by side, one in each lane of a pair */
	static const tf_pair coef[8] = {
		{ 1.0 / 355687428096000.0, 1.0 / 20922789888000.0 },
		{ -1.0 / 1307674368000.0, -1.0 / 87178291200.0 },
		{ 1.0 / 6227020800.0, 1.0 / 479001600 },
		{ -1.0 / 39916800, -1.0 / 3628800 },
		{ 1.0 / 362880, 1.0 / 40320 },
		{ -1.0 / 5040, -1.0 / 720 },
		{ 1.0 / 120, 1.0 / 24 },
		{ -1.0 / 6, -0.5 },
	};
	tf_pair zz = { z, z }, pq = coef[0];
	for (int i = 1; i < 8; i++)
		pq = pq * zz + coef[i];
	pq = (tf_pair){ r, 1 } + (tf_pair){ r * z, z } * pq;
	/* the quadrant k mod 4 (two's complement: for k < 0 too): odd ones
	 * swap sine and cosine, and the signs flip by the sign bits of a
	 * table (sin, cos of r + k pi/2 = sin, cos; cos, -sin; -sin, -cos;
	 * -cos, sin) */
	typedef uint64_t tf_bits __attribute__((vector_size(16)));
	static const tf_bits flip[4] = {
		{ 0, 0 },
		{ 0, UINT64_C(1) << 63 },
		{ UINT64_C(1) << 63, UINT64_C(1) << 63 },
		{ UINT64_C(1) << 63, 0 },
	};
	long quadrant = (long)k;
	tf_pair sc = quadrant & 1 ? (tf_pair){ pq[1], pq[0] } : pq;
	tf_bits bits;
	memcpy(&bits, &sc, sizeof bits);
	bits ^= flip[quadrant & 3];
	memcpy(&sc, &bits, sizeof sc);
	*s = sc[0], *c = sc[1];
}

/* ---- the flow ----------------------------------------------------------- */

/* Per-body constants of the closed form about centre axis c (a, b the
 * other two), computed once by tf_body_init. */
typedef struct tf_centre {
	int ok;            /* I_c != I_b and nu finite, >= 0 */
	int a, b, c;       /* principal axes */
	double sign_b;     /* +1, or -1 when (a, b, c) is an odd permutation */
	double nu;         /* (1/Ia - 1/Ib) / (1/Ib - 1/Ic) */
	double sq;         /* sqrt(1 + nu) */
	double lam;        /* (I_c - I_b) / (I_b I_c): lambda = sq C lam */
	double kappa;      /* (1 + nu) (I_a - I_b) / (I_a I_b) */
	double inv_ia;     /* 1 / I_a */
	/* the series branch (nu <= TF_SERIES_NU_MAX; series = 0 outside) */
	int series, im;    /* im: the highest power of nu kept */
	double mj[TF_SERIES_JM]; /* jm = the number of these below m */
	double fast_max;   /* the straight-line series up to this m (or < 0) */
	double D[TF_SERIES_JM + 1];
	double C[TF_SERIES_JM + 1][TF_SERIES_NK + 1];
} tf_centre;

/* Principal moments and how to reach the principal axes from body axes,
 * with the constants of the flow that depend on the body only.  Fill it
 * with tf_body_init (or set I, U, diagonal and call tf_body_prepare). */
typedef struct tf_body {
	double I[3];       /* principal moments, kg m^2 */
	double U[3][3];    /* principal = U body (rows: principal axes) */
	int diagonal;      /* U is the identity */
	int lo, mid, hi;   /* principal axes by moment */
	tf_centre cen[2];  /* centre lo (a = hi) and centre hi (a = lo) */
} tf_body;

/* One flow: the frame-to-body increment T(t + h) = T(q) T(t) as a unit
 * quaternion q (sign arbitrary), and m at t + h. */
typedef struct tf_step {
	double q[4];
	double m1[3]; /* body axes */
} tf_step;

/* out = a (x) b, with T(out) = T(a) T(b) (q4 scalar); out may alias. */
static inline void tf_quat_mul(const double a[4], const double b[4],
			       double out[4])
{
	double o0 = a[3] * b[0] + b[3] * a[0] - (a[1] * b[2] - a[2] * b[1]);
	double o1 = a[3] * b[1] + b[3] * a[1] - (a[2] * b[0] - a[0] * b[2]);
	double o2 = a[3] * b[2] + b[3] * a[2] - (a[0] * b[1] - a[1] * b[0]);
	double o3 = a[3] * b[3] - (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
	out[0] = o0, out[1] = o1, out[2] = o2, out[3] = o3;
}

/* The increment as a matrix: T(t + h) = inc T(t). */
static inline void tf_step_matrix(const tf_step *st, double inc[3][3])
{
	nt_quat_to_matrix(st->q, inc);
}

/* Rodrigues: the frame-to-body increment of a turn by angle a (rad) about
 * the body axis n (unit): exp(-a [n]x). */
static inline void tf_turn(const double n[3], double ang, double r[3][3])
{
	double c = cos(ang), s = sin(ang), v = 1 - c;
	r[0][0] = c + v * n[0] * n[0];
	r[0][1] = v * n[0] * n[1] + s * n[2];
	r[0][2] = v * n[0] * n[2] - s * n[1];
	r[1][0] = v * n[1] * n[0] - s * n[2];
	r[1][1] = c + v * n[1] * n[1];
	r[1][2] = v * n[1] * n[2] + s * n[0];
	r[2][0] = v * n[2] * n[0] + s * n[1];
	r[2][1] = v * n[2] * n[1] - s * n[0];
	r[2][2] = c + v * n[2] * n[2];
}

/* The quaternion of the turn by angle a (rad) about the body axis n
 * (unit): T(q) = exp(-a [n]x). */
static inline void tf_turn_quat(const double n[3], double ang, double q[4])
{
	double s = sin(ang / 2);
	q[0] = n[0] * s, q[1] = n[1] * s, q[2] = n[2] * s, q[3] = cos(ang / 2);
}

/* B(m), the frame whose rows are (mb, -ma, 0)/mp, (mc ma, mc mb,
 * -mp^2)/(g mp) and m/g, as a quaternion: B = R1(-theta) R3(alpha - pi/2)
 * for m/g = (sin theta cos alpha, sin theta sin alpha, cos theta), R1 and
 * R3 the frame turns about x and z, so with half angles
 * q = (-s_t c_p, -s_t s_p, c_t s_p, c_t c_p), theta/2 and
 * psi/2 = (alpha - pi/2)/2.  Each (cos, sin) pair of a half angle is taken
 * up to a positive factor from its full angle, without cancellation:
 * e^(i x/2) ~ 1 + e^(i x) when cos x >= 0, ~ (sin x, 1 - cos x) otherwise.
 * So q is B's quaternion times a positive factor; u = m/g, mp > 0. */
static inline void tf_align_quat(const double u[3], double q[4])
{
	double up = sqrt(u[0] * u[0] + u[1] * u[1]), iu = 1 / up;
	double ca = u[0] * iu, sa = u[1] * iu; /* cos, sin alpha */
	double big = 1 + fabs(u[2]), ct, st, cp, sp;
	if (u[2] >= 0)
		ct = big, st = up;
	else
		ct = up, st = big;
	if (sa >= 0) /* cos psi = sin alpha, sin psi = -cos alpha */
		cp = 1 + sa, sp = -ca;
	else
		cp = -ca, sp = 1 - sa;
	q[0] = -st * cp, q[1] = -st * sp, q[2] = ct * sp, q[3] = ct * cp;
}

/* J(u) of the header, for |u| <= K, from sn, cn, dn at u. */
static inline double tf_j(double sn, double cn, double dn, double nu)
{
	return sn * sn * sn *
	       tf_rj(cn * cn, dn * dn, 1, 1 + nu * sn * sn) / 3;
}

/* Euler's equations and the attitude by RK4 (the separatrix fallback):
 * m in principal axes, the increment as a quaternion integrated from 1. */
static inline void tf_rk4_rates(const double I[3], const double m[3],
				const double q[4], double dm[3], double dq[4])
{
	double w[3] = { m[0] / I[0], m[1] / I[1], m[2] / I[2] };
	nt_cross3(m, w, dm);
	nt_quat_Q_mul(q, w, dq);
	for (int i = 0; i < 4; i++)
		dq[i] /= 2;
}

static inline void tf_numeric(const double I[3], const double m0[3], double h,
			      double qout[4], double m1[3])
{
	double m[3], q[4] = { 0, 0, 0, 1 };
	double wmax = fmax(fabs(m0[0]) / I[0],
			   fmax(fabs(m0[1]) / I[1], fabs(m0[2]) / I[2]));
	double turns = nt_norm3(m0) / fmin(I[0], fmin(I[1], I[2])) * fabs(h);
	long n = (long)ceil(200 * fmax(turns, wmax * fabs(h)) / 6.283185307179586);
	if (n < 1)
		n = 1;
	if (n > 10000000)
		n = 10000000;
	double dt = h / (double)n;
	memcpy(m, m0, sizeof m);
	for (long s = 0; s < n; s++) {
		double k[4][7], ms[3], qs[4];
		tf_rk4_rates(I, m, q, k[0], k[0] + 3);
		for (int st = 1; st < 4; st++) {
			double f = st == 3 ? dt : dt / 2;
			for (int i = 0; i < 3; i++)
				ms[i] = m[i] + f * k[st - 1][i];
			for (int i = 0; i < 4; i++)
				qs[i] = q[i] + f * k[st - 1][3 + i];
			tf_rk4_rates(I, ms, qs, k[st], k[st] + 3);
		}
		for (int i = 0; i < 7; i++) {
			double d = dt / 6 *
				   (k[0][i] + 2 * (k[1][i] + k[2][i]) + k[3][i]);
			if (i < 3)
				m[i] += d;
			else
				q[i - 3] += d;
		}
	}
	double nq = nt_quat_norm(q);
	for (int i = 0; i < 4; i++)
		qout[i] = q[i] / nq;
	memcpy(m1, m, sizeof m);
}

/* The polhode of one flow about centre cn: A^2, C^2 and k^2; 0 when it is
 * not usable (cn not ok, or m not on a polhode around c). */
typedef struct tf_polhode {
	const tf_centre *cn;
	double nu, A2, C2, k2;
} tf_polhode;

static inline int tf_polhode_of(const tf_centre *cn, const double m[3],
				tf_polhode *p)
{
	if (!cn->ok)
		return 0;
	double nu = cn->nu;
	int a = cn->a, b = cn->b, c = cn->c;
	double A2 = m[a] * m[a] + m[b] * m[b] / (1 + nu);
	double C2 = m[c] * m[c] + m[b] * m[b] * nu / (1 + nu);
	if (!(C2 > 0))
		return 0;
	double k2 = nu * A2 / C2;
	if (!(k2 < 1))
		return 0;
	*p = (tf_polhode){ cn, nu, A2, C2, k2 };
	return 1;
}

/* The general path: the end momentum mw1 (working axes (a, b, c)) and the
 * turn dphi about the angular momentum, by Carlson's R_F and R_J and the
 * Landen descent, for any k^2 < 1 - 1e-9. */
static inline void tf_elliptic_carlson(const double I[3], const tf_polhode *p,
				       const double mw0[3], double g, double h,
				       double mw1[3], double *dphi)
{
	const tf_centre *cn = p->cn;
	double ia = I[cn->a], ib = I[cn->b], ic = I[cn->c], nu = p->nu;
	double A = sqrt(p->A2), sq = sqrt(1 + nu), B = sq * A;
	double C = copysign(sqrt(p->C2), mw0[2]), k2 = p->k2;
	double lambda = sq * C * (ic - ib) / (ib * ic);
	double K = tf_rf(0, 1 - k2, 1);
	double JK = nu > 0 ? tf_rj(0, 1 - k2, 1, 1 + nu) / 3 : 0;
	/* u0 from the amplitude am(u0) = atan2(mb / B, ma / A) */
	double ph = atan2(mw0[1] / sq, mw0[0]), n0 = 0;
	if (ph > 1.5707963267948966)
		ph -= 3.141592653589793, n0 = 1;
	else if (ph < -1.5707963267948966)
		ph += 3.141592653589793, n0 = -1;
	double s0 = sin(ph), c0 = cos(ph), d0 = sqrt(1 - k2 * s0 * s0);
	double u0 = 2 * K * n0 + s0 * tf_rf(c0 * c0, d0 * d0, 1);
	double u1 = u0 + lambda * h;
	double n1 = floor(u1 / (2 * K) + 0.5), r1 = u1 - 2 * K * n1;
	double sn, cnu, dn;
	tf_jacobi(r1, k2, &sn, &cnu, &dn);
	double sgn = fmod(fabs(n1), 2) == 1 ? -1 : 1;
	mw1[0] = A * sgn * cnu, mw1[1] = B * sgn * sn, mw1[2] = C * dn;
	double dph = g * h / ia;
	if (nu > 0) {
		double j0 = 2 * n0 * JK + tf_j(s0, c0, d0, nu);
		double j1 = 2 * n1 * JK + tf_j(sn, cnu, dn, nu);
		dph += g * (1 + nu) * (ia - ib) / (ia * ib) * (j1 - j0) /
		       lambda;
	}
	*dphi = dph;
}

/* The series branch (see above) with at most nf_max powers of m in F,
 * jm_max in J, nk_max coefficients of J's polynomial and it_max Newton
 * steps.  The powers past the flow's nf and jm are zero, as are the
 * coefficients past the centre's, so the sums and polynomials are those
 * of the flow's own counts, number for number.  Inline twice: with small
 * constant bounds, for a nearly symmetric body (the thesis body's flows),
 * as straight-line code; and with the flow's own counts. */
static inline __attribute__((always_inline)) void
tf_series_eval(const tf_polhode *p, const double mw0[3], double g, double h,
	       int nf, int jm, int nf_max, int jm_max, int nk_max, int it_max,
	       double mw1[3], double *dphi)
{
	const tf_centre *cn = p->cn;
	const double *a = tf_ser_a;
	double m = p->k2;
	/* the powers of m kept in F and in J */
	double mf[TF_SERIES_JM + 1] = { 0 }, mj[TF_SERIES_JM + 1] = { 0 }, pw = 1;
	for (int j = 1; j <= (nf_max > jm_max ? nf_max : jm_max); j++) {
		pw *= m;
		mf[j] = j <= nf ? pw : 0;
		mj[j] = j <= jm ? pw : 0;
	}
	/* F: Kc and the coefficients fc of f */
	double fc[TF_SERIES_JM + 1], tail = 0;
	for (int k = nf_max; k >= 1; k--) {
		tail += a[k] * a[k] * mf[k];
		fc[k] = -tail * tf_ser_inv2ka[k];
	}
	double kc = 1 + tail;
	double A = sqrt(p->A2), B = cn->sq * A;
	double C = copysign(sqrt(p->C2), mw0[2]);
	double lambda = cn->sq * C * cn->lam;
	double s0 = mw0[1] / B, c0 = mw0[0] / A, x0 = s0 * s0;
	double v = (lambda * h + s0 * c0 * tf_series_poly(fc, nf_max, x0)) / kc;
	double sv, cv;
	tf_sincos(v, &sv, &cv);
	double sa = s0 * cv + c0 * sv, ca = c0 * cv - s0 * sv; /* at phi0 + v */
	double d = 0, sn = sa, cs = ca;
	for (int it = 0; nf > 0 && it < it_max; it++) {
		double x = sn * sn;
		double G = kc * d + sn * cs * tf_series_poly(fc, nf_max, x);
		double step = -G * sqrt(1 - m * x);
		d += step;
		double d2 = d * d;
		if (d2 <= 0x1p-53) { /* cos d = 1 and sin d = d, both rounded */
			sn = sa + ca * d;
			cs = ca - sa * d;
		} else {
			double cd = 1 - d2 / 2, sd = d - d * d2 / 6;
			sn = sa * cd + ca * sd;
			cs = ca * cd - sa * sd;
		}
		if (it_max > 1 && m * step * step <= 4 * (1 - m) * 1e-18)
			break; /* the next step would be below 1e-18 rad */
	}
	double x1 = sn * sn;
	mw1[0] = A * cs, mw1[1] = B * sn, mw1[2] = C * sqrt(1 - m * x1);
	double dph = g * h * cn->inv_ia;
	if (cn->kappa != 0) {
		/* J's coefficients for this m, jc = sum_j a_j m^j C_j, and its
		 * polynomial at x0 and x1 side by side */
		double Jc = cn->D[0];
		double w[TF_SERIES_JM + 1];
		for (int j = 1; j <= jm_max; j++) {
			w[j] = a[j] * mj[j];
			Jc += w[j] * cn->D[j];
		}
		tf_pair jx = { 0, 0 }, x = { x0, x1 };
		for (int k = nk_max; k >= 1; k--) {
			double c = cn->C[0][k];
			for (int j = 1; j <= jm_max; j++)
				c += w[j] * cn->C[j][k];
			jx = jx * x + (tf_pair){ c, c };
		}
		double dj = Jc * (v + d) + sn * cs * jx[1] - s0 * c0 * jx[0];
		dph += g * cn->kappa * dj / lambda;
	}
	*dphi = dph;
}

/* The bounds of the straight-line series: F to m^2, J to m and nu^4,
 * one Newton step (m <= 1e-6: the step is at most m/8 and the next below
 * (m/4) step^2 < 4e-21 rad). */
enum { TF_FAST_NF = 2, TF_FAST_JM = 1, TF_FAST_IM = 4,
       TF_FAST_NK = TF_FAST_JM + 1 + TF_FAST_IM };
#define TF_FAST_M_MAX 1e-6

/* The series branch: mw1 and dphi for small m and nu; 0, and nothing
 * written, outside its domain. */
static inline int tf_elliptic_series(const tf_polhode *p, const double mw0[3],
				     double g, double h, double mw1[3],
				     double *dphi)
{
	const tf_centre *cn = p->cn;
	double m = p->k2;
	/* the thresholds rise: counting those below m is the loop that
	 * stops at the first above it (below fast_max, only the first two
	 * of F's and the first of J's can be; fast_max < 0 off the
	 * branch) */
	if (m <= cn->fast_max) {
		int nf = (m > tf_ser_mf[0]) + (m > tf_ser_mf[1]);
		tf_series_eval(p, mw0, g, h, nf, m > cn->mj[0], TF_FAST_NF,
			       TF_FAST_JM, TF_FAST_NK, 1, mw1, dphi);
		return 1;
	}
	if (!cn->series || !(m <= TF_SERIES_M_MAX))
		return 0;
	int nf = (m > tf_ser_mf[0]) + (m > tf_ser_mf[1]) +
		 (m > tf_ser_mf[2]) + (m > tf_ser_mf[3]);
	int jm = (m > cn->mj[0]) + (m > cn->mj[1]) + (m > cn->mj[2]) +
		 (m > cn->mj[3]);
	tf_series_eval(p, mw0, g, h, nf, jm, nf, jm, jm + 1 + cn->im, 8, mw1,
		       dphi);
	return 1;
}

/* How tf_flow_with evaluates the closed form, and which path it took. */
enum { TF_AUTO = 0, TF_CARLSON = 1 };
enum { TF_PATH_STILL, TF_PATH_SPIN, TF_PATH_NUMERIC, TF_PATH_CARLSON,
       TF_PATH_SERIES };

/* The flow over h of the torque-free body bd from body angular momentum
 * m0 (body axes): the increment of the attitude and m(h).  method TF_AUTO
 * takes the series branch where it applies, TF_CARLSON always the general
 * path; returns the TF_PATH_ taken. */
static inline int tf_flow_with(const tf_body *bd, const double m0b[3],
			       double h, int method, tf_step *out)
{
	double m0[3];
	const double *I = bd->I;
	int path;
	if (bd->diagonal)
		memcpy(m0, m0b, sizeof m0);
	else
		nt_mat_vec(bd->U, m0b, m0);
	double g = nt_norm3(m0), qp[4], m1p[3];
	tf_polhode p = { 0 }, p2;
	int ok = 0;
	if (bd->lo != bd->hi) {
		/* k^2 about one extreme axis is 1/k^2 about the other (both
		 * are (a/c) (e - I_c^-1)/(I_a^-1 - e), e = 2E/|m|^2, with a
		 * and c swapped): a k^2 <= 1/2 about the first rules out the
		 * second */
		int ok1 = tf_polhode_of(&bd->cen[0], m0, &p);
		int ok2 = ok1 && p.k2 <= 0.5 ? 0
					     : tf_polhode_of(&bd->cen[1], m0, &p2);
		if (ok2 && (!ok1 || p2.k2 < p.k2))
			p = p2;
		ok = (ok1 || ok2) && p.k2 <= 1 - 1e-9;
	}
	if (g == 0) {
		qp[0] = qp[1] = qp[2] = 0, qp[3] = 1;
		memcpy(m1p, m0, sizeof m1p);
		path = TF_PATH_STILL;
	} else if (bd->lo == bd->hi || (ok && p.A2 == 0)) {
		/* a sphere, or a pure spin about a principal axis: omega is
		 * constant, along m */
		double w[3] = { m0[0] / I[0], m0[1] / I[1], m0[2] / I[2] };
		double wn = nt_norm3(w), n[3] = { w[0] / wn, w[1] / wn,
						  w[2] / wn };
		tf_turn_quat(n, wn * h, qp);
		memcpy(m1p, m0, sizeof m1p);
		path = TF_PATH_SPIN;
	} else if (!ok) {
		tf_numeric(I, m0, h, qp, m1p);
		path = TF_PATH_NUMERIC;
	} else {
		/* working axes: (a, b, c) right-handed */
		const tf_centre *cn = p.cn;
		double mw0[3] = { m0[cn->a], cn->sign_b * m0[cn->b], m0[cn->c] };
		double mw1[3], dphi;
		path = TF_PATH_SERIES;
		if (method == TF_CARLSON ||
		    !tf_elliptic_series(&p, mw0, g, h, mw1, &dphi)) {
			tf_elliptic_carlson(I, &p, mw0, g, h, mw1, &dphi);
			path = TF_PATH_CARLSON;
		}
		/* the increment B(m1)^T Z(dphi) B(m0), Z the turn about the
		 * third axis: as quaternions, conj(b1) (x) z (x) b0, with b0,
		 * b1 up to positive factors: normalised once at the end */
		double ig = 1 / g, u0[3], u1[3], b0[4], b1[4], t[4], qw[4];
		for (int i = 0; i < 3; i++)
			u0[i] = mw0[i] * ig, u1[i] = mw1[i] * ig;
		tf_align_quat(u0, b0);
		tf_align_quat(u1, b1);
		double sz, cz;
		if (path == TF_PATH_SERIES)
			tf_sincos(dphi / 2, &sz, &cz);
		else
			sz = sin(dphi / 2), cz = cos(dphi / 2);
		t[0] = cz * b0[0] + sz * b0[1], t[1] = cz * b0[1] - sz * b0[0];
		t[2] = cz * b0[2] + sz * b0[3], t[3] = cz * b0[3] - sz * b0[2];
		b1[0] = -b1[0], b1[1] = -b1[1], b1[2] = -b1[2];
		tf_quat_mul(b1, t, qw);
		double in = 1 / nt_quat_norm(qw);
		/* back to principal axes, principal = S^T working with S a
		 * signed permutation of determinant 1: the axis turns, the
		 * angle stays */
		const int ax[3] = { cn->a, cn->b, cn->c };
		const double sg[3] = { in, cn->sign_b * in, in };
		for (int i = 0; i < 3; i++) {
			m1p[ax[i]] = (i == 1 ? cn->sign_b : 1) * mw1[i];
			qp[ax[i]] = sg[i] * qw[i];
		}
		qp[3] = in * qw[3];
	}
	if (bd->diagonal) {
		memcpy(out->q, qp, sizeof out->q);
		memcpy(out->m1, m1p, sizeof out->m1);
		return path;
	}
	/* body axes, body = U^T principal (U a rotation): the axis turns */
	nt_mat_t_vec(NT_CMAT(bd->U), qp, out->q);
	out->q[3] = qp[3];
	nt_mat_t_vec(NT_CMAT(bd->U), m1p, out->m1);
	return path;
}

static inline void tf_flow(const tf_body *bd, const double m0b[3], double h,
			   tf_step *out)
{
	(void)tf_flow_with(bd, m0b, h, TF_AUTO, out);
}

/* The constants of centre c (a, b the others) of principal moments I. */
static inline void tf_centre_init(const double I[3], int a, int b, int c,
				  tf_centre *cn)
{
	const double *as = tf_ser_a;
	memset(cn, 0, sizeof *cn);
	cn->fast_max = -1;
	cn->a = a, cn->b = b, cn->c = c;
	cn->sign_b = (b == (a + 1) % 3) && (c == (b + 1) % 3) ? 1 : -1;
	if (!(fabs(I[c] - I[b]) > 0))
		return;
	/* nu = (1/Ia - 1/Ib) / (1/Ib - 1/Ic), written without cancellation */
	double nu = (I[b] - I[a]) * I[c] / (I[a] * (I[c] - I[b]));
	if (!(nu >= 0) || !isfinite(nu))
		return;
	cn->ok = 1;
	cn->nu = nu;
	cn->sq = sqrt(1 + nu);
	cn->lam = (I[c] - I[b]) / (I[b] * I[c]);
	cn->kappa = (1 + nu) * (I[a] - I[b]) / (I[a] * I[b]);
	cn->inv_ia = 1 / I[a];
	if (!(nu <= TF_SERIES_NU_MAX))
		return;
	/* J enters the turn weighted by kappa against 1 / I_a: its share of
	 * the turn's rate is at most rho = |kappa| I_a, so J needs a relative
	 * precision of eps / rho (eps where rho >= 1) */
	double rho = fabs(cn->kappa) * I[a];
	double eps = TF_SERIES_EPS / (rho < 1 ? fmax(rho, 1e-300) : 1);
	/* im: nu^(im+1) <= eps/4 (im <= 11 for nu <= 0.03) */
	double pw = nu;
	while (pw > eps / 4 && cn->im < TF_SERIES_IM)
		cn->im++, pw *= nu;
	if (pw > eps / 4)
		return;
	/* jm: the m at which a_(j+1) m^(j+1), the first term left out, is
	 * eps / 4, a little below */
	for (int j = 0; j < TF_SERIES_JM; j++)
		cn->mj[j] = (1 - 1e-9) * pow(eps / 4 / as[j + 1], 1.0 / (j + 1));
	/* the straight-line series: m <= TF_FAST_M_MAX, jm <= TF_FAST_JM
	 * and im <= TF_FAST_IM (-1: never) */
	cn->fast_max = cn->im > TF_FAST_IM ? -1
		       : fmin(TF_FAST_M_MAX, cn->mj[TF_FAST_JM]);
	cn->series = 1;
	/* D_j = sum_(i <= im) (-nu)^i a_(j+i+1);
	 * C_jk = -(sum over n = max(k, j+1) .. j+1+im of (-nu)^(n-1-j) a_n)
	 *        / (2k a_k), summed from the small end */
	for (int j = 0; j <= TF_SERIES_JM; j++) {
		double tail = 0;
		int top = j + 1 + cn->im;
		for (int n = top; n >= 1; n--) {
			if (n >= j + 1)
				tail += pow(-nu, n - 1 - j) * as[n];
			cn->C[j][n] = -tail * tf_ser_inv2ka[n];
		}
		cn->D[j] = tail;
	}
}

/* The body-only constants of bd from its principal moments bd->I. */
static inline void tf_body_prepare(tf_body *bd)
{
	const double *I = bd->I;
	int lo = 0, hi = 0;
	for (int i = 1; i < 3; i++) {
		if (I[i] < I[lo])
			lo = i;
		if (I[i] > I[hi])
			hi = i;
	}
	bd->lo = lo, bd->hi = hi, bd->mid = 3 - lo - hi;
	memset(bd->cen, 0, sizeof bd->cen);
	if (lo == hi) /* a sphere */
		return;
	tf_centre_init(I, hi, bd->mid, lo, &bd->cen[0]);
	tf_centre_init(I, lo, bd->mid, hi, &bd->cen[1]);
}

/* Principal axes of a symmetric inertia matrix by Jacobi rotations, and
 * the constants of the flow. */
static inline void tf_body_init(const double J[3][3], tf_body *bd)
{
	double a[3][3], v[3][3] = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
	memcpy(a, J, sizeof a);
	bd->diagonal = a[0][1] == 0 && a[0][2] == 0 && a[1][2] == 0;
	for (int sweep = 0; sweep < 50 && !bd->diagonal; sweep++) {
		double off = fabs(a[0][1]) + fabs(a[0][2]) + fabs(a[1][2]);
		if (off <= 1e-300 ||
		    off <= DBL_EPSILON * 1e-3 *
				   (fabs(a[0][0]) + fabs(a[1][1]) + fabs(a[2][2])))
			break;
		for (int p = 0; p < 2; p++)
			for (int q = p + 1; q < 3; q++) {
				if (a[p][q] == 0)
					continue;
				double th = (a[q][q] - a[p][p]) / (2 * a[p][q]);
				double t = copysign(1, th) /
					   (fabs(th) + sqrt(th * th + 1));
				double c = 1 / sqrt(t * t + 1), s = t * c;
				for (int k = 0; k < 3; k++) { /* a = R^T a R */
					double akp = a[k][p], akq = a[k][q];
					a[k][p] = c * akp - s * akq;
					a[k][q] = s * akp + c * akq;
				}
				for (int k = 0; k < 3; k++) {
					double apk = a[p][k], aqk = a[q][k];
					a[p][k] = c * apk - s * aqk;
					a[q][k] = s * apk + c * aqk;
				}
				for (int k = 0; k < 3; k++) { /* v = v R */
					double vkp = v[k][p], vkq = v[k][q];
					v[k][p] = c * vkp - s * vkq;
					v[k][q] = s * vkp + c * vkq;
				}
			}
	}
	for (int i = 0; i < 3; i++) {
		bd->I[i] = a[i][i];
		for (int j = 0; j < 3; j++)
			bd->U[i][j] = v[j][i]; /* rows: eigenvectors */
	}
	tf_body_prepare(bd);
}

#endif
