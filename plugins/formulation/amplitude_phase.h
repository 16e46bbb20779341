/* amplitude_phase.h - header-only code shared by the transformed
 * formulations (angular-momentum, quaternion-rate): amplitude/phase pairs,
 * the quaternion product, and the auxiliary inertial frame their attitude
 * is integrated in.  Plugins may not link each other, hence static inline.
 *
 * Amplitude/phase of the attitude (the spec's "alternative 1" and "2"):
 *     q = (A1 sin P1, A2 cos P2, A2 sin P2, A1 cos P1)
 * stored in a state as the four numbers {A1, A2, P1, P2}, in that order.
 *
 * Why an auxiliary frame: with unit q, A1^2 - A2^2 = T[0][0], the cosine of
 * the angle between the body x axis and the reference x axis.  A1 or A2 is
 * zero (its phase undefined, its phase rate infinite) exactly when the body
 * x axis is parallel to the reference x axis, and A1 = A2 = |q|/sqrt 2 when
 * it is perpendicular.  So the formulations integrate their attitude
 * relative to a constant rotation R of the geocentric frame whose x axis is
 * perpendicular to the body x axis at the moment of entry; see
 * ap_frame_choose() for which perpendicular.
 */
#ifndef NUTATE_AMPLITUDE_PHASE_H
#define NUTATE_AMPLITUDE_PHASE_H

#include <math.h>
#include <stdio.h>

#include "nutate/plugin.h"
#include "nutate/rotation.h"

/* Amplitudes are re-referenced when one falls below threshold * |q|.  The
 * range stops short of 1/sqrt 2 (the balanced value) so that a fresh frame
 * never asks for another at once. */
#define AP_THRESHOLD_PARAM                                                   \
	{ .key = "amplitude_threshold", .type = NT_P_REAL, .unit = "",       \
	  .default_value = "0.1",                                            \
	  .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0, .max = 0.7,   \
	  .doc = "re-reference the attitude to a new auxiliary frame when "  \
		 "A1 or A2 falls below this fraction of |q|" }

#define AP_DEG 57.295779513082323 /* deg per rad; M_PI is not C17 */

/* ---- quaternion product ------------------------------------------------ */

/* out = a (x) b with T(out) = T(a) T(b) for nt_quat_to_matrix's T (the
 * thesis' frame-to-body matrix): (a4 bv + b4 av - av x bv, a4 b4 - av.bv).
 * |out| = |a| |b|.  In this convention q' = Q(q) w / 2 = (w, 0) (x) q / 2,
 * so q (x) r obeys the same kinematics as q for any constant r. */
static inline void ap_quat_mul(const double a[4], const double b[4],
			       double out[4])
{
	double o[4];
	o[0] = a[3] * b[0] + b[3] * a[0] - (a[1] * b[2] - a[2] * b[1]);
	o[1] = a[3] * b[1] + b[3] * a[1] - (a[2] * b[0] - a[0] * b[2]);
	o[2] = a[3] * b[2] + b[3] * a[2] - (a[0] * b[1] - a[1] * b[0]);
	o[3] = a[3] * b[3] - (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
	for (int i = 0; i < 4; i++)
		out[i] = o[i];
}

/* ---- amplitude and phase of one pair (s, c) = A (sin P, cos P) ---------- */

static inline void ap_polar(double s, double c, double *amp, double *phase)
{
	*amp = hypot(s, c);
	*phase = atan2(s, c);
}

/* A' = (s s' + c c') / A,  P' = (c s' - s c') / A^2 (errata 6). */
static inline void ap_polar_rate(double s, double c, double ds, double dc,
				 double amp, double *damp, double *dphase)
{
	*damp = (s * ds + c * dc) / amp;
	*dphase = (c * ds - s * dc) / (amp * amp);
}

/* The spec's A'' and P'' of alternative 2, written for one pair. */
static inline void ap_polar_accel(double s, double c, double ds, double dc,
				  double dds, double ddc, double amp,
				  double damp, double *ddamp, double *ddphase)
{
	*ddamp = ((s * dds + ds * ds + c * ddc + dc * dc) * amp -
		  (s * ds + c * dc) * damp) / (amp * amp);
	*ddphase = ((c * dds - s * ddc) * amp - 2 * (c * ds - s * dc) * damp) /
		   (amp * amp * amp);
}

/* ---- the attitude as {A1, A2, P1, P2} ---------------------------------- */

/* Pairs: (q1, q4) = A1 (sin P1, cos P1), (q3, q2) = A2 (sin P2, cos P2). */
static inline void ap_from_quat(const double q[4], double a[4])
{
	ap_polar(q[0], q[3], &a[0], &a[2]);
	ap_polar(q[2], q[1], &a[1], &a[3]);
}

/* q from {A1, A2, P1, P2}: 4 transcendental calls. */
static inline void ap_to_quat(const double a[4], double q[4])
{
	double s1 = sin(a[2]), c1 = cos(a[2]), s2 = sin(a[3]), c2 = cos(a[3]);
	q[0] = a[0] * s1;
	q[1] = a[1] * c2;
	q[2] = a[1] * s2;
	q[3] = a[0] * c1;
}

/* q and q' from {A, P} and their rates {A1', A2', P1', P2'}: 4 calls. */
static inline void ap_to_quat_rate(const double a[4], const double da[4],
				   double q[4], double dq[4])
{
	double s1 = sin(a[2]), c1 = cos(a[2]), s2 = sin(a[3]), c2 = cos(a[3]);
	q[0] = a[0] * s1;
	q[1] = a[1] * c2;
	q[2] = a[1] * s2;
	q[3] = a[0] * c1;
	dq[0] = da[0] * s1 + a[0] * da[2] * c1;
	dq[1] = da[1] * c2 - a[1] * da[3] * s2;
	dq[2] = da[1] * s2 + a[1] * da[3] * c2;
	dq[3] = da[0] * c1 - a[0] * da[2] * s1;
}

/* {A1', A2', P1', P2'} from q, q' and the amplitudes a = {A1, A2, ...}. */
static inline void ap_rates(const double q[4], const double dq[4],
			    const double a[4], double da[4])
{
	ap_polar_rate(q[0], q[3], dq[0], dq[3], a[0], &da[0], &da[2]);
	ap_polar_rate(q[2], q[1], dq[2], dq[1], a[1], &da[1], &da[3]);
}

/* {A1'', A2'', P1'', P2''} from q, q', q'', a and da. */
static inline void ap_accels(const double q[4], const double dq[4],
			     const double ddq[4], const double a[4],
			     const double da[4], double dda[4])
{
	ap_polar_accel(q[0], q[3], dq[0], dq[3], ddq[0], ddq[3], a[0], da[0],
		       &dda[0], &dda[2]);
	ap_polar_accel(q[2], q[1], dq[2], dq[1], ddq[2], ddq[1], a[1], da[1],
		       &dda[1], &dda[3]);
}

/* The divisions above need nonzero amplitudes; the caller fails cleanly
 * (negative status, message) instead of returning Inf or NaN. */
static inline int ap_amplitudes_usable(const double a[4], const char *name,
				       nt_err *err)
{
	if (fabs(a[0]) > 0 && fabs(a[1]) > 0 && isfinite(a[0]) &&
	    isfinite(a[1]))
		return NT_OK;
	snprintf(err->msg, sizeof err->msg,
		 "%s: attitude amplitude A1 = %g or A2 = %g is zero or not "
		 "finite: the phases are undefined",
		 name, a[0], a[1]);
	return NT_ESINGULAR;
}

/* ---- the auxiliary inertial frame -------------------------------------- */

typedef struct ap_frame {
	/* Unit quaternion of R = T_gc2aux: q_gc = q_aux (x) r, i.e.
	 * T_gc2body = T_aux2body R.  (0, 0, 0, 1) is the geocentric frame. */
	double r[4];
	double threshold; /* amplitude_threshold */
} ap_frame;

static inline int ap_read_threshold(const nt_host *host, const nt_config *cfg,
				    const char *name, ap_frame *fr,
				    nt_err *err)
{
	fr->r[0] = fr->r[1] = fr->r[2] = 0;
	fr->r[3] = 1;
	int read = host->get_real(cfg, "amplitude_threshold",
				  &fr->threshold) == 0;
	if (!read || !(fr->threshold > 0 && fr->threshold <= 0.7)) {
		if (read)
			(void)NT_REFUSE_KEY(host, cfg, "amplitude_threshold", 0);
		snprintf(err->msg, sizeof err->msg,
			 "%s: cannot read 'amplitude_threshold' in (0, 0.7]",
			 name);
		return NT_EINVAL;
	}
	return NT_OK;
}

/* x - (x.b) b normalised, or 0 when that is shorter than 0.5 (x within
 * 30 deg of b: the projection would be poorly determined). */
static inline int ap_perp_unit(const double x[3], const double b[3],
			       double out[3])
{
	double xb = nt_dot3(x, b);
	for (int i = 0; i < 3; i++)
		out[i] = x[i] - xb * b[i];
	double n = nt_norm3(out);
	if (!(n >= 0.5))
		return 0;
	for (int i = 0; i < 3; i++)
		out[i] /= n;
	return 1;
}

/* Choose R from the canonical state and return a word for the log.
 *
 * Construction.  Let b be the body x axis in geocentric axes (the first row
 * of T_gc2body).  The auxiliary x axis x_aux must be perpendicular to b:
 * then A1 = A2 = |q|/sqrt 2.  Among those directions take the one that
 * stays perpendicular longest: the normal of the trajectory plane, P x V,
 * projected perpendicular to b.  The nose stays near the velocity and the
 * velocity turns within that plane (non-rotating earth, small side force),
 * so the amplitudes stay balanced for the whole flight instead of drifting
 * as the flight path bends.  When P x V is undefined (a vertical dive,
 * where P is parallel to V) or within 30 deg of b, use the geocentric axis
 * least aligned with b instead; for the vertical dive over longitude 0
 * (b = -x) that is y: the frame turned 90 deg about z that the thesis
 * proposes.  The sign of x_aux is free; pick x_aux1 >= 0.  R is then the
 * smallest rotation taking the geocentric x axis to x_aux (at most 90 deg),
 * whose quaternion needs no trigonometry:
 *     r = (0, -x3, x2, 1 + x1) / sqrt(2 (1 + x1)),
 * and the first row of T(r), the auxiliary x axis in geocentric axes, is
 * x_aux exactly (up to rounding).  Only the direction of q matters here;
 * its norm is preserved by the product with the unit r. */
static inline const char *ap_frame_choose(ap_frame *fr, const nt_canonical *c)
{
	double t[3][3], x[3], m[3];
	nt_quat_to_matrix(c->q, t);
	const double *b = t[0];
	const char *why = "trajectory-plane normal";
	nt_cross3(c->P, c->V, m);
	double mn = nt_norm3(m);
	int ok = mn > 1e-9 * nt_norm3(c->P) * nt_norm3(c->V);
	if (ok) {
		for (int i = 0; i < 3; i++)
			m[i] /= mn;
		ok = ap_perp_unit(m, b, x);
	}
	if (!ok) {
		int k = 0;
		for (int i = 1; i < 3; i++)
			if (fabs(b[i]) < fabs(b[k]))
				k = i;
		double e[3] = { 0, 0, 0 };
		e[k] = 1;
		ap_perp_unit(e, b, x); /* |b_k|^2 <= 1/3: always accepted */
		why = k == 0 ? "geocentric x axis" :
		      k == 1 ? "geocentric y axis" : "geocentric z axis";
	}
	if (x[0] < 0)
		for (int i = 0; i < 3; i++)
			x[i] = -x[i];
	double w = 1 + x[0], n = sqrt(x[1] * x[1] + x[2] * x[2] + w * w);
	fr->r[0] = 0;
	fr->r[1] = -x[2] / n;
	fr->r[2] = x[1] / n;
	fr->r[3] = w / n;
	return why;
}

/* q_aux = q_gc (x) r^-1 and back; r is unit, so |q| is kept. */
static inline void ap_frame_to_aux(const ap_frame *fr, const double q_gc[4],
				   double q_aux[4])
{
	const double rc[4] = { -fr->r[0], -fr->r[1], -fr->r[2], fr->r[3] };
	ap_quat_mul(q_gc, rc, q_aux);
}

static inline void ap_frame_to_gc(const ap_frame *fr, const double q_aux[4],
				  double q_gc[4])
{
	ap_quat_mul(q_aux, fr->r, q_gc);
}

/* The attitude part of enter(): pick a frame for c, write {A1, A2, P1, P2}
 * into a and the auxiliary quaternion into q_aux, and tell the host. */
static inline int ap_enter_attitude(ap_frame *fr, const nt_instance *self,
				    const char *name, double t,
				    const nt_canonical *c, double a[4],
				    double q_aux[4], nt_err *err)
{
	double qn = nt_quat_norm(c->q);
	if (!(qn > 0 && isfinite(qn))) {
		snprintf(err->msg, sizeof err->msg,
			 "%s: the quaternion is zero or not finite", name);
		return NT_ERANGE;
	}
	double a_gc[4];
	ap_from_quat(c->q, a_gc);
	const char *why = ap_frame_choose(fr, c);
	ap_frame_to_aux(fr, c->q, q_aux);
	ap_from_quat(q_aux, a);
	const nt_host *h = self->host;
	if (h && h->log && (fr->r[1] != 0 || fr->r[2] != 0))
		h->log(h, NT_LOG_INFO, name,
		       "re-referenced attitude at t = %.6f s: auxiliary x axis "
		       "= (%.6f, %.6f, %.6f) in geocentric axes (from the %s), "
		       "%.3f deg from geocentric x; A1, A2 = %.4f, %.4f |q| "
		       "(geocentric: %.4f, %.4f)",
		       t, 1 - 2 * (fr->r[1] * fr->r[1] + fr->r[2] * fr->r[2]),
		       2 * fr->r[2] * fr->r[3], -2 * fr->r[1] * fr->r[3], why,
		       2 * atan2(hypot(fr->r[1], fr->r[2]), fr->r[3]) *
			       AP_DEG,
		       a[0] / qn, a[1] / qn, a_gc[0] / qn, a_gc[1] / qn);
	return NT_OK;
}

/* check(): NT_REENTER when A1 or A2 < threshold |q| (|q| from the state,
 * so the test is relative to the unnormalised norm). */
static inline int ap_check_amplitudes(const ap_frame *fr, const double a[4],
				      const char *name, nt_err *err)
{
	double qn = hypot(a[0], a[1]);
	if (!isfinite(qn) || !isfinite(a[2]) || !isfinite(a[3])) {
		snprintf(err->msg, sizeof err->msg,
			 "%s: the attitude state is not finite", name);
		return NT_ERANGE;
	}
	if (fabs(a[0]) < fr->threshold * qn || fabs(a[1]) < fr->threshold * qn)
		return NT_REENTER;
	return NT_OK;
}

#endif
