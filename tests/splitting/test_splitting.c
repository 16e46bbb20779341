/* test_splitting.c - the splitting integrators (strang, yoshida) and the
 * free-rigid-body formulation, flown through the core library:
 *
 *  1. exactness: no air (atmosphere.density0 = 0) and a symmetric body
 *     (inertia 8 64 64 slug ft^2): after 60 s the attitude is the closed
 *     form's, computed here from the initial state, to 1e-10 rad at every
 *     step from 0.1 s to 30 s; and the thesis body (63.9 vs 64.1) matches
 *     dop853 at rtol 1e-13 on the unmodified equations to 1e-9 rad;
 *  2. order: the thesis body in the tenfold regime, smooth (from 99,000 ft
 *     at 13,000 ft/s and a 3 deg angle of attack, 4 s, fixed steps): the
 *     least-squares slope of log error against log step is 2 for strang
 *     and 4 for yoshida, in position, velocity and attitude, against dop853
 *     at rtol = atol = 1e-13;
 *  3. the four thesis corners flown from configs/splitting/strang-*.ini
 *     land within 1 ft of the spec's reference with at most 1/50 of the
 *     evaluations that the unmodified formulation with RK4 needs (the
 *     issue's 2,620, 4,272, 3,472, 2,864: 52, 85, 69, 57 evaluations; and
 *     of our own count, 2,628, 2,548, 2,832, 2,520, too),
 *     every event located to the event tolerance, the nose within 1e-3 deg
 *     of the reference at 100,000 ft;
 *  4. free-rigid-body flies with dop853 too (on the reference at 1e-10);
 *     strang combines with the policies and plugins: the adaptive policy, and
 *     the US 1976 atmosphere (against RK4 on the unmodified equations;
 *     there the rate damping near the ground, not the spin, limits the
 *     explicit kicks: 1/8 s diverges, 1/32 s lands within 1 ft);
 *  5. the ABI: a formulation whose ops table has the 1.0 size (the
 *     legacy_formulation.so built here) flies with rk4 and is refused by
 *     the splitting integrators, as quaternion is, with the message;
 *     free-rigid-body built as ABI 1.9 sees it (free_rigid_body_1_9.so,
 *     without state_layout) flies what free-rigid-body flies bit for
 *     bit with strang, yoshida, rk4 and dopri5: the core's own kicks,
 *     maps and step-end checks (ABI 1.10) give the plugin's numbers, and
 *     a flight whose body rates grow past their limit, or whose speed
 *     does (NESC case 6 with thrust for drag), stops with the same
 *     message at the same step.
 * Usage: test_splitting LEGACY_PLUGIN.so FRB_1_9_PLUGIN.so */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "nutate/rotation.h"
#include "sched.h"

#define DEG (180 / 3.141592653589793)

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

static double distance_ft(const double a[3], const double b[3])
{
	double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
	return nt_norm3(d) / FT;
}

/* Rotation angle (rad) between the attitudes of frame-to-body matrices. */
static double angle_mat(double a[3][3], double b[3][3])
{
	double r[3][3];
	nt_mat_mul_t(NT_CMAT(a), NT_CMAT(b), r);
	double x = r[1][2] - r[2][1], y = r[2][0] - r[0][2],
	       z = r[0][1] - r[1][0];
	return atan2(sqrt(x * x + y * y + z * z),
		     r[0][0] + r[1][1] + r[2][2] - 1);
}

/* The frame-to-body matrix of an active rotation by a about unit n,
 * transposed: exp(-a [n]x). */
static void turn_t(const double n[3], double a, double r[3][3])
{
	double c = cos(a), s = sin(a), v = 1 - c;
	double m[3][3] = {
		{ c + v * n[0] * n[0], v * n[0] * n[1] + s * n[2],
		  v * n[0] * n[2] - s * n[1] },
		{ v * n[1] * n[0] - s * n[2], c + v * n[1] * n[1],
		  v * n[1] * n[2] + s * n[0] },
		{ v * n[2] * n[0] + s * n[1], v * n[2] * n[1] - s * n[0],
		  c + v * n[2] * n[2] },
	};
	memcpy(r, m, sizeof m);
}

/* The torque-free symmetric body (I1, Ip, Ip) from (q0, w0) after t: it
 * cones about its inertial angular momentum at |H| / Ip while it turns
 * about its own x axis at (1 - I1 / Ip) w1.  Frame-to-body matrix. */
static void symmetric_closed_form(double i1, double ip, const double q0[4],
				  const double w0[3], double t, double out[3][3])
{
	double T0[3][3], hb[3] = { i1 * w0[0], ip * w0[1], ip * w0[2] }, hi[3];
	nt_quat_to_matrix(q0, T0);
	nt_mat_t_vec(NT_CMAT(T0), hb, hi);
	double g = nt_norm3(hi), n[3] = { hi[0] / g, hi[1] / g, hi[2] / g };
	double e1[3] = { 1, 0, 0 }, A[3][3], B[3][3], BT0[3][3];
	turn_t(n, g / ip * t, A);		/* about H, inertial */
	turn_t(e1, (1 - i1 / ip) * w0[0] * t, B); /* about the body x axis */
	nt_mat_mul(NT_CMAT(B), NT_CMAT(T0), BT0);
	nt_mat_mul(NT_CMAT(BT0), NT_CMAT(A), out);
}

/* ---- 1. exactness ------------------------------------------------------ */

static const char *const vacuum[] = {
	"atmosphere.density0=0 slug/ft^3", "initial.flight_path_angle=0 deg",
	"simulation.end_time=60 s", "simulation.max_time=61 s",
	"formulation.unmodified.plugin=free-rigid-body",
};

static int fly_vacuum(flight *f, const char *integrator, double h,
		      const char *inertia, int rows)
{
	char in[64], st[64];
	const char *ov[16];
	size_t n = 0;
	for (size_t i = 0; i < sizeof vacuum / sizeof *vacuum; i++)
		ov[n++] = vacuum[i];
	snprintf(in, sizeof in, "simulation.integrator=%s", integrator);
	snprintf(st, sizeof st, "policy.step=%.17g s", h);
	ov[n++] = in;
	ov[n++] = st;
	ov[n++] = inertia;
	ov[n] = NULL;
	return fly_file(f, "thesis/steep-low.ini", ov, rows);
}

static void test_exactness(void)
{
	static const double steps[] = { 0.1, 0.2, 0.5, 1, 2, 3, 5, 7, 10, 15,
					20, 30 };
	static const char *const methods[] = { "strang", "yoshida" };
	const char *sym = "vehicle.inertia=8 64 64 slug*ft^2";
	for (int m = 0; m < 2; m++) {
		double worst = 0, worst_h = 0;
		for (size_t k = 0; k < sizeof steps / sizeof *steps; k++) {
			flight f;
			int rc = fly_vacuum(&f, methods[m], steps[k], sym, 1);
			CHECK(rc == 0 && f.n_rows > 1, "%s at %g s did not fly: %s",
			      methods[m], steps[k], f.res.message);
			if (rc || f.n_rows < 2) {
				flight_free(&f);
				continue;
			}
			const nt_event_record *r0 = &f.rows[0], *end = &f.res.final;
			double exact[3][3], T[3][3];
			symmetric_closed_form(8, 64, r0->state.q, r0->state.omega, end->t,
					      exact);
			nt_quat_to_matrix(end->state.q, T);
			double a = angle_mat(T, exact);
			CHECK(fabs(end->t - 60) < 1e-9, "%s at %g s ended at %.12f s",
			      methods[m], steps[k], end->t);
			CHECK(a <= 1e-10, "%s at %g s: attitude %.3e rad from the "
			      "closed form after 60 s", methods[m], steps[k], a);
			if (a > worst)
				worst = a, worst_h = steps[k];
			flight_free(&f);
		}
		printf("exactness: %s, 12 steps from 0.1 s to 30 s, symmetric "
		       "body, no air: worst %.2e rad after 60 s (at %g s)\n",
		       methods[m], worst, worst_h);
	}
	/* the thesis body: elliptic functions, against dop853 */
	const char *thesis = "vehicle.inertia=8 63.9 64.1 slug*ft^2";
	const char *ref_ov[] = { vacuum[0], vacuum[1], vacuum[2], vacuum[3],
				 "simulation.integrator=dop853",
				 "simulation.rtol=1e-13", "simulation.atol=1e-13",
				 "policy.step=1/64 s", NULL };
	flight ref;
	CHECK(fly_file(&ref, "thesis/steep-low.ini", ref_ov, 0) == 0,
	      "dop853 reference in vacuum did not fly");
	double worst = 0;
	for (int m = 0; m < 2; m++)
		for (int k = 0; k < 3; k++) {
			double h = k == 0 ? 0.1 : k == 1 ? 7 : 30;
			flight f;
			if (fly_vacuum(&f, methods[m], h, thesis, 0) == 0) {
				double a = attitude_deg(f.res.final.state.q,
							ref.res.final.state.q) / DEG;
				worst = fmax(worst, a);
				CHECK(a < 1e-9, "thesis body, %s at %g s: %.3e rad "
				      "from dop853", methods[m], h, a);
			} else
				CHECK(0, "thesis body, %s at %g s did not fly",
				      methods[m], h);
			flight_free(&f);
		}
	printf("exactness: thesis body (63.9 vs 64.1), no air, strang and "
	       "yoshida at 0.1, 7, 30 s: within %.2e rad of dop853 after 60 s\n",
	       worst);
	flight_free(&ref);
}

/* ---- 2. order ------------------------------------------------------------ */

static const char *const smooth[] = {
	"initial.altitude=99000 ft", "initial.speed=13000 ft/s",
	"initial.angle_of_attack=3 deg", "simulation.end_time=4 s",
	"simulation.max_time=5 s",
};

/* Least-squares slope of log e against log h. */
static double slope(const double *h, const double *e, int n)
{
	double sx = 0, sy = 0, sxx = 0, sxy = 0;
	for (int i = 0; i < n; i++) {
		double x = log(h[i]), y = log(e[i]);
		sx += x, sy += y, sxx += x * x, sxy += x * y;
	}
	return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

static void test_order(void)
{
	const char *ref_ov[] = { smooth[0], smooth[1], smooth[2], smooth[3],
				 smooth[4], "simulation.integrator=dop853",
				 "simulation.rtol=1e-13", "simulation.atol=1e-13",
				 "policy.step=1/64 s", NULL };
	flight ref;
	if (fly_file(&ref, "thesis/steep-low.ini", ref_ov, 0)) {
		CHECK(0, "order: the dop853 reference did not fly: %s",
		      ref.res.message);
		return;
	}
	static const struct {
		const char *name;
		unsigned order;
		double tol, h0;
		int levels;
	} methods[] = { { "strang", 2, 0.1, 0.25, 4 },
			{ "yoshida", 4, 0.3, 0.5, 4 } };
	for (int m = 0; m < 2; m++) {
		double h[8], e[3][8];
		printf("order: %s on the thesis body below 100,000 ft (tenfold "
		       "aerodynamics), 4 s:\n", methods[m].name);
		for (int l = 0; l < methods[m].levels; l++) {
			char in[64], st[64];
			h[l] = methods[m].h0 / (1 << l);
			snprintf(in, sizeof in, "simulation.integrator=%s",
				 methods[m].name);
			snprintf(st, sizeof st, "policy.step=%.17g s", h[l]);
			const char *ov[] = { smooth[0], smooth[1], smooth[2],
					     smooth[3], smooth[4], in, st,
					     "formulation.unmodified.plugin="
					     "free-rigid-body", NULL };
			flight f;
			CHECK(fly_file(&f, "thesis/steep-low.ini", ov, 0) == 0,
			      "%s at %g s did not fly", methods[m].name, h[l]);
			const nt_canonical *c = &f.res.final.state, *r = &ref.res.final.state;
			double dp = 0, dv = 0;
			for (int i = 0; i < 3; i++) {
				dp += (c->P[i] - r->P[i]) * (c->P[i] - r->P[i]);
				dv += (c->V[i] - r->V[i]) * (c->V[i] - r->V[i]);
			}
			e[0][l] = sqrt(dp) / FT;
			e[1][l] = sqrt(dv) / FT;
			e[2][l] = attitude_deg(c->q, r->q);
			printf("  h = %-7g position %.3e ft, velocity %.3e ft/s, "
			       "attitude %.3e deg, %lu evaluations\n", h[l],
			       e[0][l], e[1][l], e[2][l], f.res.rhs_evaluations);
			flight_free(&f);
		}
		static const char *const what[] = { "position", "velocity",
						    "attitude" };
		for (int q = 0; q < 3; q++) {
			double p = slope(h, e[q], methods[m].levels);
			printf("  observed order in %s: %.2f\n", what[q], p);
			CHECK(fabs(p - methods[m].order) <= methods[m].tol,
			      "%s: observed order %.2f in %s, expected %u +- %g",
			      methods[m].name, p, what[q], methods[m].order,
			      methods[m].tol);
		}
	}
	flight_free(&ref);
}

/* ---- 3. the thesis corners ----------------------------------------------- */

static double nose_deg(const double a[4], const double b[4])
{
	double ta[3][3], tb[3][3], x[3];
	nt_quat_to_matrix(a, ta);
	nt_quat_to_matrix(b, tb);
	nt_cross3(ta[0], tb[0], x);
	return atan2(nt_norm3(x), nt_dot3(ta[0], tb[0])) * DEG;
}

static void test_corners(void)
{
	/* RK4 on the unmodified equations to land within 1 ft: the counts
	 * the splitting is held against, and docs/performance.md's own
	 * measurement (the largest step 1/N s that lands within 1 ft), also
	 * met */
	static const unsigned long rk4[4] = { 2620, 4272, 3472, 2864 };
	static const unsigned long rk4_ours[4] = { 2628, 2548, 2832, 2520 };
	for (int c = 0; c < 4; c++) {
		char path[128];
		flight f, ref;
		snprintf(path, sizeof path, "splitting/strang-%s.ini", corners[c]);
		CHECK(fly_file(&f, path, NULL, 0) == 0, "%s did not fly: %s %s",
		      path, f.res.message, f.load_error);
		char rp[128];
		snprintf(rp, sizeof rp, "thesis/%s.ini", corners[c]);
		const char *ref_ov[] = { "simulation.integrator=dop853",
					 "simulation.rtol=1e-13",
					 "simulation.atol=1e-13",
					 "policy.step=1/64 s", NULL };
		CHECK(fly_file(&ref, rp, ref_ov, 0) == 0, "reference %s", rp);
		double d = impact_error_ft(&f, corners[c]);
		unsigned long budget = rk4[c] / 50;
		const nt_event_record *e = flight_event(&f, "turbulence"),
				      *er = flight_event(&ref, "turbulence");
		double nose = e && er ? nose_deg(e->state.q, er->state.q) : INFINITY;
		double att = e && er ? attitude_deg(e->state.q, er->state.q) : INFINITY;
		printf("corner %-12s strang: impact %.3f ft off, %lu evaluations "
		       "(%lu steps; budget %lu = %lu / 50: 1/%.0f of it, 1/%.0f "
		       "of our RK4's %lu), at 100,000 ft nose %.2e deg, attitude "
		       "%.2e deg off\n", corners[c], d, f.res.rhs_evaluations,
		       f.res.steps, budget, rk4[c],
		       (double)rk4[c] / (double)f.res.rhs_evaluations,
		       (double)rk4_ours[c] / (double)f.res.rhs_evaluations,
		       rk4_ours[c], nose, att);
		/* the configs' and docs/formulations.md's claim: within 0.25 ft
		 * (0.048 to 0.217 ft), inside the 1 ft the splitting is held to */
		CHECK(d < 0.25, "%s: impact %.3f ft off", corners[c], d);
		CHECK(f.res.rhs_evaluations <= budget, "%s: %lu evaluations, "
		      "budget %lu", corners[c], f.res.rhs_evaluations, budget);
		CHECK(50 * f.res.rhs_evaluations <= rk4_ours[c], "%s: %lu "
		      "evaluations, more than 1/50 of our own RK4 count %lu",
		      corners[c], f.res.rhs_evaluations, rk4_ours[c]);
		CHECK(nose < 1e-3, "%s: nose %.3e deg off at 100,000 ft",
		      corners[c], nose);
		CHECK(fabs(f.res.impact.env.altitude / FT) <= 1e-6 + 1e-9,
		      "%s: impact located at %.3e ft", corners[c],
		      f.res.impact.env.altitude / FT);
		for (size_t k = 0; k < f.res.n_events; k++) {
			/* band-160000ft, turbulence (100,000 ft), ... */
			const nt_event_record *ev = &f.res.events[k];
			double want = 100000;
			if (sscanf(ev->name, "band-%lfft", &want) != 1)
				want = 100000;
			CHECK(fabs(ev->env.altitude / FT - want) <= 1e-6 + 1e-9,
			      "%s: event %s at %.9f ft", corners[c], ev->name,
			      ev->env.altitude / FT);
		}
		CHECK(f.res.n_events == 4, "%s: %zu events, expected 4 (160,000, "
		      "100,000 twice, 50,000 ft)", corners[c], f.res.n_events);
		flight_free(&f);
		flight_free(&ref);
	}
}

/* ---- 4. policies and plugins ------------------------------------------- */

static void test_combinations(void)
{
	/* free-rigid-body is an ordinary formulation for the other
	 * integrators: dop853 at 1e-10 lands on the spec's reference */
	const char *dp[] = { "simulation.integrator=dop853",
			     "simulation.rtol=1e-10", "simulation.atol=1e-10",
			     "policy.step=1/64 s",
			     "formulation.unmodified.plugin=free-rigid-body", NULL };
	flight r;
	int rr = fly_file(&r, "thesis/steep-low.ini", dp, 0);
	double dr = rr == 0 ? impact_error_ft(&r, "steep-low") : INFINITY;
	printf("free-rigid-body with dop853 at 1e-10: impact %.5f ft from the "
	       "spec's reference, %lu evaluations\n", dr, r.res.rhs_evaluations);
	CHECK(dr < 0.01, "free-rigid-body with dop853: %.5f ft (%s)", dr,
	      r.res.message);
	flight_free(&r);
	/* the adaptive policy: without an error estimate the steps are the
	 * bands' first trials */
	const char *ad[] = { "simulation.integrator=strang",
			     "formulation.angmom.plugin=free-rigid-body", NULL };
	flight f;
	int rc = fly_file(&f, "schedules/adaptive-steep-low.ini", ad, 0);
	double d = rc == 0 ? impact_error_ft(&f, "steep-low") : INFINITY;
	printf("adaptive policy, strang at its 1 s trial steps: impact %.3f ft "
	       "off, %lu evaluations\n", d, f.res.rhs_evaluations);
	CHECK(rc == 0 && d < 20, "adaptive policy with strang: %s, %.3f ft",
	      f.res.message, d);
	flight_free(&f);
	/* the US 1976 atmosphere (the thesis cone below its 100,000 ft) */
	const char *us[] = { "simulation.integrator=strang",
			     "formulation.unmodified.plugin=free-rigid-body",
			     "policy.step=1/32 s", NULL };
	const char *us_ref[] = { "policy.step=1/256 s", NULL };
	const char *us_cfg = "../tests/atmosphere/steep-low-us1976.ini";
	flight a, b;
	int ra = fly_file(&a, us_cfg, us, 0);
	int rb = fly_file(&b, us_cfg, us_ref, 0);
	double dd = ra || rb ? INFINITY
			     : distance_ft(a.res.impact.state.P, b.res.impact.state.P);
	printf("us1976 atmosphere (1000 times the thesis' density near the "
	       "ground): strang at 1/32 s lands %.3f ft from RK4 unmodified at "
	       "1/256 s (%lu against %lu evaluations)\n", dd,
	       a.res.rhs_evaluations, b.res.rhs_evaluations);
	CHECK(dd < 1, "us1976: %.3f ft apart (%s %s %s %s)", dd, a.res.message,
	      a.load_error, b.res.message, b.load_error);
	flight_free(&a);
	flight_free(&b);
}

/* ---- 5. the ABI ----------------------------------------------------------- */

static void expect_refusal(const char *plugin_override, const char *integ,
			   const char *words)
{
	char in[64];
	snprintf(in, sizeof in, "simulation.integrator=%s", integ);
	const char *ov[] = { in, plugin_override, NULL };
	flight f;
	int rc = fly_file(&f, "thesis/steep-low.ini", ov, 0);
	printf("%s with %s: %s\n", integ, plugin_override, f.load_error);
	CHECK(rc == -1 && strstr(f.load_error, words),
	      "%s with %s: not refused as expected (rc %d): '%s'", integ,
	      plugin_override, rc, f.load_error);
	flight_free(&f);
}

static void test_abi(const char *legacy)
{
	char lp[1200], msg[1400];
	snprintf(lp, sizeof lp, "formulation.unmodified.plugin=%s", legacy);
	expect_refusal("formulation.unmodified.plugin=quaternion", "strang",
		       "formulation 'unmodified' (plugin 'quaternion') has no "
		       "free_flow: the splitting integrators need a formulation "
		       "that offers it, e.g. 'free-rigid-body'");
	expect_refusal("formulation.unmodified.plugin=angular-momentum",
		       "yoshida", "(plugin 'angular-momentum') has no free_flow");
	snprintf(msg, sizeof msg, "(plugin 'legacy-quaternion') has no "
		 "free_flow");
	expect_refusal(lp, "strang", msg);
	/* the 1.0-size table flies with every other integrator */
	const char *ov[] = { lp, "policy.step=1/16 s", NULL };
	flight f, g;
	int rc = fly_file(&f, "thesis/steep-low.ini", ov, 0);
	int rg = fly_file(&g, "thesis/steep-low.ini", ov + 1, 0);
	CHECK(rc == 0 && rg == 0, "legacy formulation with rk4: %s %s",
	      f.load_error, f.res.message);
	if (rc == 0 && rg == 0) {
		double d = distance_ft(f.res.impact.state.P, g.res.impact.state.P);
		printf("the ABI 1.0 formulation (ops table of %zu bytes, the 1.1 "
		       "table has %zu) flies with rk4: %.3g ft from quaternion\n",
		       (size_t)NT_FORMULATION_OPS_SIZE_1_0,
		       sizeof(nt_formulation_ops), d);
		CHECK(d == 0, "legacy and quaternion differ by %g ft", d);
	}
	flight_free(&f);
	flight_free(&g);
}

/* The same flight of configs/PATH, its formulation [formulation.FORM],
 * with free-rigid-body and with its ABI 1.9 build. */
static void expect_same(const char *path, const char *form,
			const char *frb_1_9, const char *integ,
			const char *extra)
{
	char stock[128], lp[1200], in[64];
	snprintf(stock, sizeof stock, "formulation.%s.plugin=free-rigid-body",
		 form);
	snprintf(lp, sizeof lp, "formulation.%s.plugin=%s", form, frb_1_9);
	snprintf(in, sizeof in, "simulation.integrator=%s", integ);
	const char *with[] = { in, stock, extra, NULL },
		   *without[] = { in, lp, extra, NULL };
	flight f, g;
	int rf = fly_file(&f, path, with, 0);
	int rg = fly_file(&g, path, without, 0);
	int same = rf == rg && rf >= 0 &&
		   memcmp(&f.res.impact.state, &g.res.impact.state,
			  sizeof f.res.impact.state) == 0 &&
		   f.res.steps == g.res.steps &&
		   f.res.rhs_evaluations == g.res.rhs_evaluations &&
		   f.res.status == g.res.status &&
		   strcmp(f.res.message, g.res.message) == 0;
	printf("%s %s%s%s: free-rigid-body %s after %lu steps and %lu "
	       "evaluations%s%s; its ABI 1.9 build %s after %lu and %lu: %s\n",
	       path, integ, extra ? " with " : "", extra ? extra : "",
	       nt_run_status_name(f.res.status), f.res.steps,
	       f.res.rhs_evaluations, f.res.message[0] ? ", " : "",
	       f.res.message, nt_run_status_name(g.res.status), g.res.steps,
	       g.res.rhs_evaluations,
	       same ? "the same to the last bit" : "DIFFERENT");
	CHECK(same, "%s %s: the 1.10 layout changed the flight (%s | %s %s)",
	      path, integ, f.load_error, g.load_error, g.res.message);
	flight_free(&f);
	flight_free(&g);
}

static void test_layout(const char *frb_1_9)
{
	static const char *const integ[] = { "strang", "yoshida", "rk4",
					     "dopri5" };
	for (int i = 0; i < 4; i++)
		expect_same("thesis/steep-low.ini", "unmodified", frb_1_9,
			    integ[i], NULL);
	/* the body rates past 10 times their start: the bound on |H| no
	 * longer holds them, and the exact test stops the run */
	expect_same("splitting/strang-steep-low.ini", "frb", frb_1_9,
		    "strang", "aero.turbulence_factor=1e5");
	/* thrust for drag: the speed past its limit, which the layout's
	 * check of |V|^2 hands to the exact test, which stops the run */
	expect_same("nesc/case06.ini", "main", frb_1_9, "strang",
		    "aero.cd=-1e3");
}

int main(int argc, char **argv)
{
	if (argc < 3) {
		fprintf(stderr, "usage: test_splitting LEGACY_PLUGIN.so "
			"FRB_1_9_PLUGIN.so\n");
		return 2;
	}
	test_exactness();
	test_order();
	test_corners();
	test_combinations();
	test_abi(argv[1]);
	test_layout(argv[2]);
	printf("%d failures\n", failures);
	return failures ? 1 : 0;
}
