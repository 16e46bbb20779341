/* peers.c - the thesis model of model.h driven by what a C user would
 * otherwise pick: GSL's gsl_odeiv2 (rk4 at fixed steps; rkf45, rkck, rk8pd
 * and msadams under its standard error control), SUNDIALS CVODE (Adams with
 * the fixed-point nonlinear solver) and ARKODE's explicit pairs (ERKStep:
 * Dormand-Prince 5(4), Verner 6(5), Fehlberg 8(7)).  Built only with
 * -Dpeers=true: GSL is GPL and the product never links it.
 *
 * Every method stops exactly on 100,000 ft, flips the aero regime there and
 * restarts, and stops exactly on the ground, both to 1e-6 ft in altitude:
 *   - CVODE and ARKODE with their own rootfinding (the state at the root is
 *     their interpolant's), then CVodeReInit / ERKStepReInit;
 *   - GSL, which has no event location, by never stepping past an event:
 *     before each step the crossing time is predicted from the altitude, the
 *     radial speed and the radial acceleration (gravity, and the full
 *     acceleration from one extra evaluation when the crossing is within two
 *     steps), and the step is the driver's up to that time
 *     (gsl_odeiv2_evolve_apply ends a step exactly on t1), aiming 0.1%
 *     short of it, then 5e-7 ft above the event: the last step to it is a
 *     short Newton step.  A step
 *     that overshoots anyway is taken back (state restored, driver reset)
 *     and counted in the "rewinds" column; after the 100,000 ft event the
 *     driver is reset (msadams restarts its history).
 * Tolerances: rtol = atol = tol (GSL: gsl_odeiv2_control_y_new(tol, tol)),
 * swept 1e-1 .. 1e-13; GSL rk4 steps swept 4 s .. 1/1024 s.
 *
 * Usage: peers [CORNER|all] [METHOD|all] [FORM|all]   CSV on stdout
 *        peers --list                                 method names
 *        peers --pair CORNER TOOL-METHOD FORM PARAM CONFIG [SET]...
 *              one peer setting against a nutate config through the
 *              library, flight for flight (see pair() below) */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "common.h"
#include "nutate_model.h"

/* ---- GSL ----------------------------------------------------------------- */

static int gsl_rhs(double t, const double y[], double f[], void *params)
{
	(void)t;
	pm_rhs(params, y, f);
	return GSL_SUCCESS;
}

/* Smallest positive root of a + b tau + c tau^2 / 2 (a > 0), or INFINITY. */
static double first_root(double a, double b, double c)
{
	double best = INFINITY;
	if (c == 0)
		return b < 0 ? -a / b : INFINITY;
	double disc = b * b - 2 * a * c;
	if (disc < 0)
		return INFINITY;
	double q = -(b + copysign(sqrt(disc), b)) / 2; /* A tau^2 + b tau + a */
	double r1 = q / (c / 2), r2 = q != 0 ? a / q : INFINITY;
	if (r1 > 0)
		best = fmin(best, r1);
	if (r2 > 0)
		best = fmin(best, r2);
	return best;
}

/* The time at which the altitude is predicted to reach target + tol/2. */
static double predict(pm_ctx *m, double t, const double *y, double target,
		      double h)
{
	double a = pm_altitude(y) - target - PM_EVENT_TOL / 2;
	const double *V = y, *P = y + 3;
	double r = sqrt(pm_dot3(P, P)), rd = pm_dot3(P, V) / r;
	double v2 = pm_dot3(V, V);
	double rdd = (v2 - rd * rd) / r - PM_MU / (r * r);
	double tau = first_root(a, rd, rdd);
	if (tau < 2 * fabs(h)) {
		double dy[PM_DIM];
		pm_rhs(m, y, dy); /* V' at index 0..2 in both formulations */
		rdd = (v2 + pm_dot3(P, dy) - rd * rd) / r;
		tau = first_root(a, rd, rdd);
	}
	/* Far from it, aim 0.1% short: the step's own error (loose
	 * tolerances) and the cubic term would otherwise overshoot about half
	 * the time; the next step is a short Newton step onto it. */
	if (a > 1)
		tau *= 1 - 1e-3;
	return t + fmax(tau, 0);
}

typedef struct gsl_method {
	const char *name;
	const gsl_odeiv2_step_type *const *type;
	int fixed;
} gsl_method;

static int gsl_fly(const void *method, double param, pm_ctx *m,
		   const pm_corner *c, pk_result *r)
{
	const gsl_method *gm = method;
	gsl_odeiv2_system sys = { gsl_rhs, NULL, PM_DIM, m };
	double y[PM_DIM], yprev[PM_DIM], yerr[PM_DIM], t = 0, target = PM_TURB_ALT;
	double h = gm->fixed ? param : 1e-3, cap = PM_TMAX;
	gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(
		&sys, *gm->type, h, gm->fixed ? 1 : param, gm->fixed ? 1 : param);
	int rc = 1;
	if (!d)
		return pk_fail(r, "gsl: cannot allocate the driver", 0);
	pm_initial(m, c, y);
	for (;;) {
		if (t >= PM_TMAX) {
			pk_fail(r, "no impact before max_time", t);
			break;
		}
		double t1 = fmin(predict(m, t, y, target, h), cap), tprev = t;
		double gprev = pm_altitude(y) - target;
		if (!(t1 > t)) {
			pk_fail(r, "no progress towards the event", t);
			break;
		}
		memcpy(yprev, y, sizeof y);
		int st;
		if (gm->fixed) {
			double hs = fmin(h, t1 - t);
			st = gsl_odeiv2_step_apply(d->s, t, hs, y, yerr, NULL,
						   NULL, &sys);
			t = hs < h ? t1 : t + hs;
		} else {
			st = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, &sys, &t,
						     t1, &h, y);
		}
		if (st != GSL_SUCCESS || !pk_finite(y, PM_DIM)) {
			pk_fail(r, st != GSL_SUCCESS ? "gsl: step failed"
						     : "non-finite state", t);
			break;
		}
		r->steps++;
		double g = pm_altitude(y) - target;
		if (g < -PM_EVENT_TOL) { /* overshot: take the step back */
			if (++r->rewinds > 50) {
				pk_fail(r, "event not reached", t);
				break;
			}
			cap = tprev + (t - tprev) * gprev / (gprev - g);
			t = tprev;
			memcpy(y, yprev, sizeof y);
			gsl_odeiv2_driver_reset(d);
			continue;
		}
		if (g > PM_EVENT_TOL) {
			if (t >= cap) /* the crossing is past the cap */
				cap = PM_TMAX;
			continue;
		}
		cap = PM_TMAX;
		if (pk_event(m, r, t, y, &target)) {
			rc = 0;
			break;
		}
		gsl_odeiv2_driver_reset(d); /* restart in the new regime */
	}
	gsl_odeiv2_driver_free(d);
	return rc;
}

/* ---- SUNDIALS -------------------------------------------------------------- */

typedef struct sun_user {
	pm_ctx *m;
	double target;
} sun_user;

static int sun_rhs(sunrealtype t, N_Vector y, N_Vector yd, void *ud)
{
	(void)t;
	pm_rhs(((sun_user *)ud)->m, N_VGetArrayPointer(y),
	       N_VGetArrayPointer(yd));
	return 0;
}

static int sun_root(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
	(void)t;
	g[0] = pm_altitude(N_VGetArrayPointer(y)) - ((sun_user *)ud)->target;
	return 0;
}

static void sun_quiet(int code, const char *module, const char *function,
		      char *msg, void *data)
{
	(void)code, (void)module, (void)function, (void)msg, (void)data;
}

typedef struct sun_method {
	const char *name;
	int cvode;               /* 1: CVODE Adams, fixed point; 0: ERKStep */
	ARKODE_ERKTableID table; /* ERKStep */
} sun_method;

/* The calls that differ between CVODE and ERKStep. */
static int sun_setup(const sun_method *sm, void *mem, sun_user *u, double tol)
{
	int down = -1, f = 0; /* CVODE and ARKODE copy the directions */
	if (sm->cvode) {
		f |= CVodeSetUserData(mem, u);
		f |= CVodeSStolerances(mem, tol, tol);
		f |= CVodeSetMaxNumSteps(mem, 100000000L);
		f |= CVodeRootInit(mem, 1, sun_root);
		f |= CVodeSetRootDirection(mem, &down);
		f |= CVodeSetNoInactiveRootWarn(mem);
		f |= CVodeSetErrHandlerFn(mem, sun_quiet, NULL);
	} else {
		f |= ERKStepSetUserData(mem, u);
		f |= ERKStepSStolerances(mem, tol, tol);
		f |= ERKStepSetMaxNumSteps(mem, 100000000L);
		f |= ERKStepRootInit(mem, 1, sun_root);
		f |= ERKStepSetRootDirection(mem, &down);
		f |= ERKStepSetNoInactiveRootWarn(mem);
		f |= ERKStepSetErrHandlerFn(mem, sun_quiet, NULL);
	}
	return f;
}

/* Steps since the last (re)initialisation. */
static unsigned long sun_steps(const sun_method *sm, void *mem)
{
	long steps = 0;
	if (sm->cvode)
		CVodeGetNumSteps(mem, &steps);
	else
		ERKStepGetNumSteps(mem, &steps);
	return (unsigned long)steps;
}

static int sun_fly(const void *method, double tol, pm_ctx *m,
		   const pm_corner *c, pk_result *r)
{
	const sun_method *sm = method;
	sun_user u = { m, PM_TURB_ALT };
	SUNContext ctx = NULL;
	N_Vector y = NULL;
	SUNNonlinearSolver nls = NULL;
	void *mem = NULL;
	int rc = 1;
	double t = 0;
	if (SUNContext_Create(NULL, &ctx) ||
	    !(y = N_VNew_Serial(PM_DIM, ctx))) {
		pk_fail(r, "sundials: cannot allocate", 0);
		goto out;
	}
	pm_initial(m, c, N_VGetArrayPointer(y));
	if (sm->cvode) {
		mem = CVodeCreate(CV_ADAMS, ctx);
		nls = SUNNonlinSol_FixedPoint(y, 0, ctx);
		if (!mem || !nls || CVodeInit(mem, sun_rhs, 0, y) ||
		    CVodeSetNonlinearSolver(mem, nls) ||
		    sun_setup(sm, mem, &u, tol)) {
			pk_fail(r, "cvode: setup failed", 0);
			goto out;
		}
	} else {
		mem = ERKStepCreate(sun_rhs, 0, y, ctx);
		if (!mem || ERKStepSetTableNum(mem, sm->table) ||
		    sun_setup(sm, mem, &u, tol)) {
			pk_fail(r, "arkode: setup failed", 0);
			goto out;
		}
	}
	for (;;) {
		int flag = sm->cvode ? CVode(mem, PM_TMAX, y, &t, CV_NORMAL)
				     : ERKStepEvolve(mem, PM_TMAX, y, &t,
						     ARK_NORMAL);
		const double *yy = N_VGetArrayPointer(y);
		if (flag < 0 || !pk_finite(yy, PM_DIM)) {
			pk_fail(r, flag < 0 ? "sundials: step failed"
					    : "non-finite state", t);
			break;
		}
		if (flag != CV_ROOT_RETURN) { /* ARK_ROOT_RETURN is the same 2 */
			pk_fail(r, "no impact before max_time", t);
			break;
		}
		if (fabs(pm_altitude(yy) - u.target) > PM_EVENT_TOL) {
			pk_fail(r, "root not within 1e-6 ft", t);
			break;
		}
		if (pk_event(m, r, t, yy, &u.target)) {
			rc = 0;
			break;
		}
		/* restart exactly on 100,000 ft in the new regime */
		r->steps += sun_steps(sm, mem);
		if (sm->cvode ? CVodeReInit(mem, t, y) || sun_setup(sm, mem, &u, tol)
			      : ERKStepReInit(mem, sun_rhs, t, y) ||
					sun_setup(sm, mem, &u, tol)) {
			pk_fail(r, "sundials: restart failed", t);
			break;
		}
	}
	r->steps += sun_steps(sm, mem);
out:
	if (mem && sm->cvode)
		CVodeFree(&mem);
	else if (mem)
		ERKStepFree(&mem);
	if (nls)
		SUNNonlinSolFree(nls);
	if (y)
		N_VDestroy(y);
	if (ctx)
		SUNContext_Free(&ctx);
	return rc;
}

/* ---- the methods ---------------------------------------------------------- */

typedef struct method {
	const char *tool, *name;
	pk_fly_fn fly;
	const void *desc;
	int fixed;
} method;

static const gsl_method g_rk4 = { "rk4", &gsl_odeiv2_step_rk4, 1 };
static const gsl_method g_rkf45 = { "rkf45", &gsl_odeiv2_step_rkf45, 0 };
static const gsl_method g_rkck = { "rkck", &gsl_odeiv2_step_rkck, 0 };
static const gsl_method g_rk8pd = { "rk8pd", &gsl_odeiv2_step_rk8pd, 0 };
static const gsl_method g_msadams = { "msadams", &gsl_odeiv2_step_msadams, 0 };
static const sun_method s_cvode = { "adams", 1, ARKODE_ERK_NONE };
static const sun_method s_dp5 = { "dp5", 0, ARKODE_DORMAND_PRINCE_7_4_5 };
static const sun_method s_verner6 = { "verner6", 0, ARKODE_VERNER_8_5_6 };
static const sun_method s_fehlberg8 = { "fehlberg8", 0, ARKODE_FEHLBERG_13_7_8 };

static const method methods[] = {
	{ "gsl", "rk4", gsl_fly, &g_rk4, 1 },
	{ "gsl", "rkf45", gsl_fly, &g_rkf45, 0 },
	{ "gsl", "rkck", gsl_fly, &g_rkck, 0 },
	{ "gsl", "rk8pd", gsl_fly, &g_rk8pd, 0 },
	{ "gsl", "msadams", gsl_fly, &g_msadams, 0 },
	{ "cvode", "adams", sun_fly, &s_cvode, 0 },
	{ "arkode", "dp5", sun_fly, &s_dp5, 0 },
	{ "arkode", "verner6", sun_fly, &s_verner6, 0 },
	{ "arkode", "fehlberg8", sun_fly, &s_fehlberg8, 0 },
};
enum { NMETHODS = sizeof methods / sizeof *methods };

static int matches(const char *want, const char *have)
{
	return strcmp(want, "all") == 0 || strcmp(want, have) == 0;
}

/* ---- side by side: one peer and nutate, flight for flight -------------
 * The sweeps time each method in its own stretch of the run, and a shared
 * machine has slow spells of seconds (a third slower): two methods timed
 * minutes apart may fall in different ones.  Here the two alternate in
 * rounds, PAIR_BLOCK flights of one then as many of the other (the order
 * alternating), so that both see the same spells and each flies with its
 * own code and data warm, as in the sweeps. */

enum { PAIR_MAX = 5000, PAIR_MIN = 20, PAIR_BLOCK = 10 };
#define PAIR_BUDGET 1.0 /* s of flights, both together */

/* A sweep's own value nearest p (the CSV prints six digits). */
static double sweep_value(const method *me, double p)
{
	int n = me->fixed ? PK_NSTEP : PK_NTOL;
	double best = p;
	for (int i = 0; i < n; i++) {
		double v = me->fixed ? pk_step(i) : pk_tol(i);
		if (fabs(v - p) <= 1e-5 * p)
			best = v;
	}
	return best;
}

static int by_value(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

/* peers --pair CORNER TOOL-METHOD FORMULATION PARAM CONFIG [SET]...:
 * corner,peer,formulation,param,peer_wall_s,nutate_wall_s,
 * fastest_ratio,median_ratio,rounds: the fastest flight of each, their
 * ratio nutate / peer, and the median over the rounds of the ratio of the
 * round's fastest flights. */
static int pair(int argc, char **argv)
{
	const pm_corner *c = pm_corner_find(argv[2]);
	const method *me = NULL;
	for (int i = 0; i < NMETHODS; i++) {
		char full[64];
		snprintf(full, sizeof full, "%s-%s", methods[i].tool,
			 methods[i].name);
		if (strcmp(full, argv[3]) == 0)
			me = &methods[i];
	}
	pm_form form = strcmp(argv[4], "quaternion") == 0 ? PM_QUAT : PM_ANGMOM;
	nutate_context *ctx = NULL;
	nutate_model *model = NULL;
	nutate_error err = { 0 };
	if (!c || !me ||
	    pn_build(&ctx, &model, argv[6], argc - 7, argv + 7, &err)) {
		fprintf(stderr, "peers --pair: %s\n",
			!c ? "no such corner" : !me ? "no such method" : err.msg);
		nutate_model_free(model);
		nutate_context_free(ctx);
		return 2;
	}
	double p = sweep_value(me, atof(argv[5])), cpu;
	static double ratio[PAIR_MAX];
	double fast_p = INFINITY, fast_n = INFINITY, spent = 0;
	int n = 0, ok = 1;
	nutate_flight f = { 0 };
	gsl_set_error_handler_off();
	for (; ok && n < PAIR_MAX && (n < PAIR_MIN || spent < PAIR_BUDGET); n++) {
		pk_result r = { .ok = 1 };
		double wp = INFINITY, wn = INFINITY; /* the round's fastest */
		for (int k = 0; k < 2; k++) /* the order alternates */
			for (int i = 0; i < PAIR_BLOCK && ok; i++)
				if ((k == 0) == (n % 2 == 0)) {
					double w = pk_fly_once(me->fly, me->desc,
							       p, form, c, &r,
							       &cpu);
					wp = fmin(wp, w);
					spent += w;
					ok = r.ok;
				} else {
					nutate_flight_clear(&f);
					nutate_model_fly(model, NULL, &f, NULL);
					wn = fmin(wn, f.wall_time);
					spent += f.wall_time;
					ok = f.status == NUTATE_COMPLETED;
				}
		fast_p = fmin(fast_p, wp);
		fast_n = fmin(fast_n, wn);
		ratio[n] = wn / wp;
	}
	qsort(ratio, (size_t)n, sizeof *ratio, by_value);
	if (ok)
		printf("%s,%s,%s,%.6g,%.6g,%.6g,%.4f,%.4f,%d\n", c->name,
		       argv[3], argv[4], p, fast_p, fast_n, fast_n / fast_p,
		       ratio[n / 2], n);
	else
		printf("%s,%s,%s,%.6g,,,,,%d\n", c->name, argv[3], argv[4], p, n);
	nutate_flight_clear(&f);
	nutate_model_free(model);
	nutate_context_free(ctx);
	return ok ? 0 : 1;
}

int main(int argc, char **argv)
{
	if (argc > 6 && strcmp(argv[1], "--pair") == 0)
		return pair(argc, argv);
	if (argc > 1 && strcmp(argv[1], "--list") == 0) {
		for (int i = 0; i < NMETHODS; i++)
			printf("%s-%s\n", methods[i].tool, methods[i].name);
		return 0;
	}
	const char *want_c = argc > 1 ? argv[1] : "all";
	const char *want_m = argc > 2 ? argv[2] : "all";
	const char *want_f = argc > 3 ? argv[3] : "all";
	gsl_set_error_handler_off();
	pk_header(stdout);
	for (int ci = 0; ci < 4; ci++) {
		const pm_corner *c = &pm_corners[ci];
		if (!matches(want_c, c->name))
			continue;
		for (int mi = 0; mi < NMETHODS; mi++) {
			const method *me = &methods[mi];
			char full[64];
			snprintf(full, sizeof full, "%s-%s", me->tool, me->name);
			if (!matches(want_m, full))
				continue;
			for (int f = PM_QUAT; f <= PM_ANGMOM; f++) {
				if (!matches(want_f, pk_form_name((pm_form)f)))
					continue;
				int n = me->fixed ? PK_NSTEP : PK_NTOL;
				for (int i = 0; i < n; i++) {
					double p = me->fixed ? pk_step(i) : pk_tol(i);
					pk_result r;
					pk_timed(me->fly, me->desc, p, (pm_form)f, c,
						 PK_BUDGET, &r);
					pk_row(stdout, c, me->tool, me->name,
					       (pm_form)f,
					       me->fixed ? "step" : "tol", p, &r);
					fflush(stdout);
				}
			}
		}
	}
	return 0;
}
