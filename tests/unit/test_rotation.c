/* test_rotation.c - the quaternion helpers of nutate/rotation.h and the
 * spec's initial attitude (physics.h).
 *
 *  - q -> T(q) -> q round trips on 1000 deterministic random rotations,
 *    a quarter of them within 1e-3 rad of a half turn (q4 ~ 0, where a
 *    naive trace formula loses everything), plus exact half turns;
 *  - T(q) is orthonormal with determinant +1 and T(k q) = T(q);
 *  - T(q) v without the matrix (nt_quat_turn) is T(q) v;
 *  - Q(q)^T Q(q) = |q|^2 I and q . Q(q) w = 0;
 *  - the steep case's initial quaternion is (0, -0.991445, 0, 0.130526).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "nutate/rotation.h"
#include "physics.h"

#define N_RANDOM 1000
#define TOL 1e-12
#define FT 0.3048
#define DEG (M_PI / 180)

/* splitmix64: the same sequence on every platform. */
static uint64_t rng_state = 0x6e7574617465ULL; /* "nutate" */

static double uniform(void)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	z ^= z >> 31;
	return (double)(z >> 11) * 0x1.0p-53; /* [0, 1) */
}

/* A unit axis, uniform on the sphere. */
static void random_axis(double a[3])
{
	double z = 2 * uniform() - 1, phi = 2 * M_PI * uniform();
	double r = sqrt(1 - z * z);
	a[0] = r * cos(phi);
	a[1] = r * sin(phi);
	a[2] = z;
}

static void axis_angle(const double a[3], double angle, double q[4])
{
	double s = sin(angle / 2);
	q[0] = a[0] * s;
	q[1] = a[1] * s;
	q[2] = a[2] * s;
	q[3] = cos(angle / 2);
}

/* Rotation i of the test set: every fourth within 1e-3 rad of pi (some
 * exactly pi), the others uniform in angle. */
static void rotation(int i, double q[4])
{
	double a[3], angle;
	random_axis(a);
	if (i % 4 == 0) {
		double eps = i % 8 == 0 ? 0 : 1e-3 * pow(uniform(), 4);
		angle = M_PI - eps;
	} else {
		angle = 2 * M_PI * uniform() - M_PI;
	}
	axis_angle(a, angle, q);
}

/* |p - q| up to the sign of q (q and -q are the same rotation). */
static double quat_distance(const double p[4], const double q[4])
{
	double dm = 0, dp = 0;
	for (int i = 0; i < 4; i++) {
		dm += (p[i] - q[i]) * (p[i] - q[i]);
		dp += (p[i] + q[i]) * (p[i] + q[i]);
	}
	return sqrt(fmin(dm, dp));
}

static double det3(const double m[3][3])
{
	return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
	       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
	       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

static void expect_orthonormal(const double t[3][3], const char *what, int i)
{
	double p[3][3];
	nt_mat_mul_t(t, t, p); /* T T^T */
	for (int r = 0; r < 3; r++)
		for (int c = 0; c < 3; c++)
			if (fabs(p[r][c] - (r == c)) > TOL)
				fail_msg("%s %d: (T T^T)[%d][%d] = %.17g", what,
					 i, r, c, p[r][c]);
	double d = det3(t);
	if (fabs(d - 1) > TOL)
		fail_msg("%s %d: det T = %.17g", what, i, d);
}

static void test_round_trip(void **state)
{
	(void)state;
	double worst_q = 0, worst_t = 0;
	for (int i = 0; i < N_RANDOM; i++) {
		double q[4], back[4], t[3][3], t2[3][3];
		rotation(i, q);
		nt_quat_to_matrix(q, t);
		expect_orthonormal(NT_CMAT(t), "rotation", i);
		nt_matrix_to_quat(NT_CMAT(t), back);
		double dq = quat_distance(back, q);
		if (dq > TOL)
			fail_msg("rotation %d: q = (%.17g %.17g %.17g %.17g) "
				 "came back as (%.17g %.17g %.17g %.17g)", i,
				 q[0], q[1], q[2], q[3], back[0], back[1],
				 back[2], back[3]);
		if (back[3] < 0)
			fail_msg("rotation %d: q4 = %g < 0", i, back[3]);
		if (fabs(nt_quat_norm(back) - 1) > TOL)
			fail_msg("rotation %d: |q| = %.17g", i,
				 nt_quat_norm(back));
		/* ... and the matrix comes back too. */
		nt_quat_to_matrix(back, t2);
		for (int r = 0; r < 3; r++)
			for (int c = 0; c < 3; c++)
				worst_t = fmax(worst_t, fabs(t2[r][c] - t[r][c]));
		worst_q = fmax(worst_q, dq);
	}
	if (worst_t > TOL)
		fail_msg("T -> q -> T differs by %g", worst_t);
	print_message("worst |dq| %.3g, worst |dT| %.3g over %d rotations\n",
		      worst_q, worst_t, N_RANDOM);
}

/* Half turns about the axes and the diagonals: q4 = 0 exactly, the case
 * where only Shepperd's choice of the largest component works. */
static void test_half_turns(void **state)
{
	(void)state;
	static const double axes[][3] = {
		{ 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 },
		{ 1, 0, -1 }, { 0, 1, 1 }, { 1, 1, 1 }, { -1, 2, 3 },
	};
	for (size_t i = 0; i < sizeof axes / sizeof *axes; i++) {
		double a[3], q[4], back[4], t[3][3];
		double n = nt_norm3(axes[i]);
		for (int k = 0; k < 3; k++)
			a[k] = axes[i][k] / n;
		axis_angle(a, M_PI, q);
		nt_quat_to_matrix(q, t);
		expect_orthonormal(NT_CMAT(t), "half turn", (int)i);
		nt_matrix_to_quat(NT_CMAT(t), back);
		if (quat_distance(back, q) > TOL)
			fail_msg("half turn about axis %zu: |dq| = %g", i,
				 quat_distance(back, q));
	}
}

/* T(q/|q|) = T(q): the attitude of a non-unit quaternion. */
static void test_scale_invariance(void **state)
{
	(void)state;
	for (int i = 0; i < 100; i++) {
		double q[4], kq[4], t[3][3], tk[3][3];
		rotation(i, q);
		double k = 0.25 + 4 * uniform();
		for (int j = 0; j < 4; j++)
			kq[j] = k * q[j];
		nt_quat_to_matrix(q, t);
		nt_quat_to_matrix(kq, tk);
		for (int r = 0; r < 3; r++)
			for (int c = 0; c < 3; c++)
				if (fabs(t[r][c] - tk[r][c]) > TOL)
					fail_msg("T(%g q) != T(q) at %d", k, i);
	}
}

/* nt_quat_turn(q, v) = T(q/|q|) v, for unit and scaled quaternions and
 * for the half turns, to rounding of |v|. */
static void test_turn(void **state)
{
	(void)state;
	double worst = 0;
	for (int i = 0; i < N_RANDOM; i++) {
		double q[4], t[3][3], v[3], by_matrix[3], turned[3];
		rotation(i, q);
		double k = i % 2 ? 1 : 0.25 + 4 * uniform();
		for (int j = 0; j < 4; j++)
			q[j] *= k;
		random_axis(v);
		for (int j = 0; j < 3; j++)
			v[j] *= 160 * (0.5 + uniform());
		nt_quat_to_matrix(q, t);
		nt_mat_vec(NT_CMAT(t), v, by_matrix);
		nt_quat_turn(q, v, turned);
		for (int j = 0; j < 3; j++)
			worst = fmax(worst, fabs(turned[j] - by_matrix[j]) /
						    nt_norm3(v));
	}
	if (worst > 8 * 2.220446049250313e-16)
		fail_msg("nt_quat_turn differs from T(q) v by %.3g of |v|",
			 worst);
}

/* The frame-to-body convention: a rotation of the body by +theta about
 * the frame's z axis maps the frame x axis to (cos, -sin, 0) in body
 * axes (spec: T_gc2m). */
static void test_convention(void **state)
{
	(void)state;
	const double z[3] = { 0, 0, 1 }, x[3] = { 1, 0, 0 };
	double q[4], t[3][3], xb[3], th = 0.3;
	axis_angle(z, th, q);
	nt_quat_to_matrix(q, t);
	nt_mat_vec(NT_CMAT(t), x, xb);
	assert_true(fabs(xb[0] - cos(th)) < TOL);
	assert_true(fabs(xb[1] + sin(th)) < TOL);
	assert_true(fabs(xb[2]) < TOL);
}

/* Q(q)^T Q(q) = |q|^2 I, Q^T through nt_quat_Qt_mul agrees with the
 * transpose of Q through nt_quat_Q_mul, and q . Q(q) w = 0 (the rate
 * q' = Q omega / 2 keeps |q|). */
static void test_Q_matrix(void **state)
{
	(void)state;
	for (int i = 0; i < 200; i++) {
		double q[4], col[3][4];
		rotation(i, q);
		double k = 0.1 + 10 * uniform(); /* not of unit norm */
		for (int j = 0; j < 4; j++)
			q[j] *= k;
		double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] +
			    q[3] * q[3];
		for (int c = 0; c < 3; c++) {
			double e[3] = { 0, 0, 0 };
			e[c] = 1;
			nt_quat_Q_mul(q, e, col[c]); /* column c of Q */
		}
		for (int r = 0; r < 3; r++)
			for (int c = 0; c < 3; c++) {
				double g = 0;
				for (int j = 0; j < 4; j++)
					g += col[r][j] * col[c][j];
				double want = r == c ? n2 : 0;
				if (fabs(g - want) > TOL * n2)
					fail_msg("rotation %d: (Q^T Q)[%d][%d] "
						 "= %.17g, want %.17g", i, r,
						 c, g, want);
			}
		for (int c = 0; c < 3; c++) {
			double qc = 0, qt[3];
			for (int j = 0; j < 4; j++)
				qc += q[j] * col[c][j];
			if (fabs(qc) > TOL * n2)
				fail_msg("rotation %d: q . Q e%d = %g", i, c,
					 qc);
			/* Q^T applied to column c of Q: |q|^2 e_c. */
			nt_quat_Qt_mul(q, col[c], qt);
			for (int r = 0; r < 3; r++)
				if (fabs(qt[r] - (r == c ? n2 : 0)) > TOL * n2)
					fail_msg("rotation %d: Qt_mul disagrees "
						 "with Q_mul", i);
		}
	}
}

/* The spec's steep case: gamma = -75 deg, everything else zero, gives
 * q = (0, -0.991445, 0, 0.130526). */
static void test_initial_quaternion(void **state)
{
	(void)state;
	nt_settings s;
	memset(&s, 0, sizeof s);
	s.planet.radius = 2.089997e7 * FT;
	s.planet.gm = 1.4115668498e16 * FT * FT * FT;
	s.initial.altitude = 500000 * FT;
	s.initial.flight_path_angle = -75 * DEG;
	s.initial.speed = 12000 * FT;
	nt_canonical c;
	nt_initial_state(&s, &c);
	const double want[4] = { 0, -0.991445, 0, 0.130526 };
	for (int i = 0; i < 4; i++)
		if (fabs(c.q[i] - want[i]) > 1e-6)
			fail_msg("q = (%.9f %.9f %.9f %.9f), want (0 -0.991445 0 "
				 "0.130526)", c.q[0], c.q[1], c.q[2], c.q[3]);
	/* Position on the x axis, velocity -75 deg below the horizon
	 * towards north (azimuth 0). */
	double r = s.planet.radius + s.initial.altitude;
	assert_true(fabs(c.P[0] - r) < 1e-6 && fabs(c.P[1]) < 1e-6 &&
		    fabs(c.P[2]) < 1e-6);
	double v = s.initial.speed;
	assert_true(fabs(c.V[0] - v * sin(-75 * DEG)) < 1e-9 * v);
	assert_true(fabs(c.V[1]) < 1e-9 * v);
	assert_true(fabs(c.V[2] - v * cos(-75 * DEG)) < 1e-9 * v);
	/* With alpha = 0 the body x axis is along the velocity. */
	double t[3][3], vb[3];
	nt_quat_to_matrix(c.q, t);
	nt_mat_vec(NT_CMAT(t), c.V, vb);
	assert_true(fabs(vb[0] - v) < 1e-9 * v);
	assert_true(fabs(vb[1]) < 1e-9 * v && fabs(vb[2]) < 1e-9 * v);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_round_trip),
		cmocka_unit_test(test_half_turns),
		cmocka_unit_test(test_scale_invariance),
		cmocka_unit_test(test_turn),
		cmocka_unit_test(test_convention),
		cmocka_unit_test(test_Q_matrix),
		cmocka_unit_test(test_initial_quaternion),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
