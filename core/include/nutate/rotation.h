/* nutate/rotation.h - small header-only vector, matrix and quaternion
 * helpers shared by the core and plugins (plugins may not link core
 * symbols, so these are static inline).
 *
 * Quaternion convention (the thesis'): q = (q1, q2, q3, q4), q4 scalar.
 * nt_quat_to_matrix gives the frame-to-body matrix T (body = T * frame),
 * exactly the spec's T_gc2m(q) for a unit quaternion.
 */
#ifndef NUTATE_ROTATION_H
#define NUTATE_ROTATION_H

#include <math.h>
#include <stddef.h>

/* C17 does not convert double (*)[3] to const double (*)[3] implicitly;
 * pass a non-const matrix to a const parameter through this. */
#define NT_CMAT(m) ((const double(*)[3])(m))

/* 1 when every v[i] is finite.  x * 0 is 0 for finite x and NaN for an
 * infinity or a NaN, so one branch-free pass decides (this runs at every
 * evaluation). */
static inline int nt_all_finite(const double *v, size_t n)
{
	double acc = 0, odd = 0; /* two sums: half the chain of adds */
	size_t i = 0;
	for (; i + 2 <= n; i += 2) {
		acc += v[i] * 0.0;
		odd += v[i + 1] * 0.0;
	}
	if (i < n)
		acc += v[i] * 0.0;
	return acc + odd == 0;
}

static inline double nt_dot3(const double a[3], const double b[3])
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline double nt_norm3(const double a[3])
{
	return sqrt(nt_dot3(a, a));
}

static inline void nt_cross3(const double a[3], const double b[3],
			     double out[3])
{
	double c0 = a[1] * b[2] - a[2] * b[1];
	double c1 = a[2] * b[0] - a[0] * b[2];
	double c2 = a[0] * b[1] - a[1] * b[0];
	out[0] = c0;
	out[1] = c1;
	out[2] = c2;
}

/* out = M a */
static inline void nt_mat_vec(const double m[3][3], const double a[3],
			      double out[3])
{
	double r[3];
	for (int i = 0; i < 3; i++)
		r[i] = m[i][0] * a[0] + m[i][1] * a[1] + m[i][2] * a[2];
	out[0] = r[0];
	out[1] = r[1];
	out[2] = r[2];
}

/* out = M^T a */
static inline void nt_mat_t_vec(const double m[3][3], const double a[3],
				double out[3])
{
	double r[3];
	for (int i = 0; i < 3; i++)
		r[i] = m[0][i] * a[0] + m[1][i] * a[1] + m[2][i] * a[2];
	out[0] = r[0];
	out[1] = r[1];
	out[2] = r[2];
}

/* out = A B (out may alias neither) */
static inline void nt_mat_mul(const double a[3][3], const double b[3][3],
			      double out[3][3])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] +
				    a[i][2] * b[2][j];
}

/* out = A B^T (out may alias neither) */
static inline void nt_mat_mul_t(const double a[3][3], const double b[3][3],
				double out[3][3])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			out[i][j] = a[i][0] * b[j][0] + a[i][1] * b[j][1] +
				    a[i][2] * b[j][2];
}

/* Inverse of a symmetric positive definite 3x3 matrix by cofactors;
 * returns -1 when it is not positive definite (Sylvester's criterion). */
static inline int nt_mat_invert_spd(const double m[3][3], double inv[3][3])
{
	double m1 = m[0][0];
	double m2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
	double c[3][3];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
			int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
			c[i][j] = m[i1][j1] * m[i2][j2] - m[i1][j2] * m[i2][j1];
		}
	double det = m[0][0] * c[0][0] + m[0][1] * c[0][1] + m[0][2] * c[0][2];
	if (!(m1 > 0 && m2 > 0 && det > 0))
		return -1;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			inv[i][j] = c[j][i] / det;
	return 0;
}

/* Whether inertia J (about the centre of mass) is a rigid body's: its
 * principal moments keep the triangle inequality (each at most the sum
 * of the other two), i.e. the body's second moment S = tr(J)/2 I - J
 * (the integral of r r^T dm) is positive semidefinite: every principal
 * minor of S at least 0, to a rounding of 1e-9 of J's scale (a flat
 * plate sits on the bound).  1 if it is, 0 if not. */
static inline int nt_mat_of_a_body(const double J[3][3])
{
	double h = (J[0][0] + J[1][1] + J[2][2]) / 2, S[3][3], e = 1e-9 * h;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			S[i][j] = (i == j ? h : 0) - J[i][j];
	for (int i = 0; i < 3; i++) {
		int a = (i + 1) % 3, b = (i + 2) % 3;
		if (S[i][i] < -e ||
		    S[a][a] * S[b][b] - S[a][b] * S[a][b] < -e * h)
			return 0;
	}
	double det = S[0][0] * (S[1][1] * S[2][2] - S[1][2] * S[2][1]) -
		     S[0][1] * (S[1][0] * S[2][2] - S[1][2] * S[2][0]) +
		     S[0][2] * (S[1][0] * S[2][1] - S[1][1] * S[2][0]);
	return det >= -e * h * h;
}

static inline double nt_quat_norm(const double q[4])
{
	return sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}

/* T(q/|q|): frame-to-body rotation matrix. */
static inline void nt_quat_to_matrix(const double qin[4], double t[3][3])
{
	double n = nt_quat_norm(qin);
	double q1 = qin[0] / n, q2 = qin[1] / n, q3 = qin[2] / n,
	       q4 = qin[3] / n;
	t[0][0] = q1 * q1 - q2 * q2 - q3 * q3 + q4 * q4;
	t[0][1] = 2 * (q1 * q2 + q3 * q4);
	t[0][2] = 2 * (q1 * q3 - q2 * q4);
	t[1][0] = 2 * (q1 * q2 - q3 * q4);
	t[1][1] = -q1 * q1 + q2 * q2 - q3 * q3 + q4 * q4;
	t[1][2] = 2 * (q2 * q3 + q1 * q4);
	t[2][0] = 2 * (q1 * q3 + q2 * q4);
	t[2][1] = 2 * (q2 * q3 - q1 * q4);
	t[2][2] = -q1 * q1 - q2 * q2 + q3 * q3 + q4 * q4;
}

/* T(q/|q|) v without the matrix, for one vector: with w = (q1, q2, q3)
 * and s = q4, ((s^2 - w.w) v + 2 (w.v) w - 2 s (w x v)) / |q|^2, two
 * thirds of the arithmetic of the matrix and its product. */
static inline void nt_quat_turn(const double q[4], const double v[3],
				double out[3])
{
	double s = q[3], ww = q[0] * q[0] + q[1] * q[1] + q[2] * q[2];
	double wv = q[0] * v[0] + q[1] * v[1] + q[2] * v[2];
	double in2 = 1 / (ww + s * s), c[3];
	nt_cross3(q, v, c);
	double f = (s * s - ww) * in2, e = 2 * wv * in2, k = 2 * s * in2;
	for (int i = 0; i < 3; i++)
		out[i] = f * v[i] + e * q[i] - k * c[i];
}

/* The body rates of a body whose angular momentum is H in the frame's
 * axes, at attitude q, of inverse inertia inertia_inv (body axes):
 * omega = I^-1 T(q/|q|) H, and T(q/|q|) into T.  A formulation whose
 * state holds H and q computes its canonical omega with this, so that
 * the core may compute the same numbers itself (nt_state_layout's
 * omega_of_H, ABI 1.10). */
static inline void nt_omega_of_momentum(const double q[4], const double H[3],
					const double inertia_inv[3][3],
					double T[3][3], double omega[3])
{
	double hb[3];
	nt_quat_to_matrix(q, T);
	nt_mat_vec((const double(*)[3])T, H, hb);
	nt_mat_vec(inertia_inv, hb, omega);
}

/* Inverse of nt_quat_to_matrix for a rotation matrix: the unit quaternion
 * with q4 >= 0 (Shepperd's method: divide by the largest component so the
 * result is accurate for every rotation). */
static inline void nt_matrix_to_quat(const double t[3][3], double q[4])
{
	double tr = t[0][0] + t[1][1] + t[2][2];
	double c[4] = { 1 + 2 * t[0][0] - tr, 1 + 2 * t[1][1] - tr,
			1 + 2 * t[2][2] - tr, 1 + tr }; /* 4 q_i^2 */
	int k = 0;
	for (int i = 1; i < 4; i++)
		if (c[i] > c[k])
			k = i;
	double s = 2 * sqrt(c[k]); /* 4 |q_k| */
	switch (k) {
	case 0:
		q[0] = s / 4;
		q[1] = (t[0][1] + t[1][0]) / s;
		q[2] = (t[0][2] + t[2][0]) / s;
		q[3] = (t[1][2] - t[2][1]) / s;
		break;
	case 1:
		q[0] = (t[0][1] + t[1][0]) / s;
		q[1] = s / 4;
		q[2] = (t[1][2] + t[2][1]) / s;
		q[3] = (t[2][0] - t[0][2]) / s;
		break;
	case 2:
		q[0] = (t[0][2] + t[2][0]) / s;
		q[1] = (t[1][2] + t[2][1]) / s;
		q[2] = s / 4;
		q[3] = (t[0][1] - t[1][0]) / s;
		break;
	default:
		q[0] = (t[1][2] - t[2][1]) / s;
		q[1] = (t[2][0] - t[0][2]) / s;
		q[2] = (t[0][1] - t[1][0]) / s;
		q[3] = s / 4;
		break;
	}
	if (q[3] < 0)
		for (int i = 0; i < 4; i++)
			q[i] = -q[i];
}

/* out = Q(q) w, the 4x3 matrix of the spec: q' = Q(q) omega / 2. */
static inline void nt_quat_Q_mul(const double q[4], const double w[3],
				 double out[4])
{
	double q1 = q[0], q2 = q[1], q3 = q[2], q4 = q[3];
	out[0] = q4 * w[0] - q3 * w[1] + q2 * w[2];
	out[1] = q3 * w[0] + q4 * w[1] - q1 * w[2];
	out[2] = -q2 * w[0] + q1 * w[1] + q4 * w[2];
	out[3] = -q1 * w[0] - q2 * w[1] - q3 * w[2];
}

/* out = Q(q)^T v, for v a 4-vector: omega = 2 Q^T q' / |q|^2. */
static inline void nt_quat_Qt_mul(const double q[4], const double v[4],
				  double out[3])
{
	double q1 = q[0], q2 = q[1], q3 = q[2], q4 = q[3];
	out[0] = q4 * v[0] + q3 * v[1] - q2 * v[2] - q1 * v[3];
	out[1] = -q3 * v[0] + q4 * v[1] + q1 * v[2] - q2 * v[3];
	out[2] = q2 * v[0] - q1 * v[1] + q4 * v[2] - q3 * v[3];
}

/* |a - b| */
static inline double nt_distance3(const double a[3], const double b[3])
{
	double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
	return nt_norm3(d);
}

/* Rotation angle (rad) between the attitudes of two quaternions of any
 * norm and either sign, accurate for small angles (unlike 2 acos). */
static inline double nt_attitude_angle(const double a[4], const double b[4])
{
	double na = nt_quat_norm(a), nb = nt_quat_norm(b), dot = 0;
	for (int i = 0; i < 4; i++)
		dot += a[i] * b[i];
	double sign = dot < 0 ? -1 : 1, diff = 0, sum = 0;
	for (int i = 0; i < 4; i++) {
		double u = a[i] / na, v = sign * b[i] / nb;
		diff += (u - v) * (u - v);
		sum += (u + v) * (u + v);
	}
	return 4 * atan2(sqrt(diff), sqrt(sum));
}

#endif
