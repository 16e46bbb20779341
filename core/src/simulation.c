/* simulation.c - the event loop (see simulation.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "error.h"
#include "nutate/rotation.h"
#include "simulation.h"

#define MAX_DIM 64
#define MAX_GUARDS 64
#define MAX_RETRIES 40     /* halvings of a step after recoverable errors */
#define MAX_LOCATE 100     /* iterations of the event root finder */
#define NT_UNSTABLE (-1000) /* internal: the state went non-finite */

/* The core's own guard: the ground. */
enum { OWNER_CORE = NT_OWNERS, ALL_OWNERS = NT_OWNERS + 1 };

typedef struct sim {
	nt_model *m;
	nt_physics ph;
	nt_result *res;
	const nt_observer *obs;
	nt_guard ground;
	const nt_guard *guards[ALL_OWNERS];
	size_t n_guards[ALL_OWNERS];
	int side[ALL_OWNERS][MAX_GUARDS];
	int active; /* formulation index */
	nt_choice choice;
	double t, h;
	double y[MAX_DIM], y_new[MAX_DIM];
	double *work;
	nt_system sys;
	nt_err err;      /* why the last evaluation failed */
	double q0_norm, w_limit, v_limit; /* divergence limits */
	double next_output;
	double p0[3];
	int started; /* a formulation holds a state */
} sim;

const char *nt_run_status_name(nt_run_status s)
{
	static const char *const names[] = { "completed", "unstable", "failed",
					     "interrupted" };
	return s <= NT_RUN_INTERRUPTED ? names[s] : "unknown";
}

static nt_formulation_slot *active(const sim *s)
{
	return &s->m->forms[s->active];
}

static int finite_n(const double *v, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(v[i]))
			return 0;
	return 1;
}

static int canonical_finite(const nt_canonical *c)
{
	return finite_n(c->P, 3) && finite_n(c->V, 3) && finite_n(c->q, 4) &&
	       finite_n(c->omega, 3);
}

static int unstable(sim *s, const char *why)
{
	nt_err_set(&s->err, "%s", why);
	return NT_UNSTABLE;
}

static int to_canonical(sim *s, const double *y, nt_canonical *c)
{
	nt_formulation_slot *f = active(s);
	if (!finite_n(y, f->dim))
		return unstable(s, "non-finite state");
	int rc = f->ops->to_canonical(f->slot.inst, y, c, &s->err);
	if (rc) {
		nt_err_wrap(&s->err, "formulation '%s'", f->name);
		return rc;
	}
	if (!canonical_finite(c))
		return unstable(s, "non-finite canonical state");
	return 0;
}

/* dy/dt = f(t, y) for the integrator: the one place forces meet the
 * formulation.  No side effects beyond the evaluation counter. */
static int rhs(void *ctx, double t, const double *y, double *dydt)
{
	sim *s = ctx;
	nt_formulation_slot *f = active(s);
	nt_canonical c;
	nt_canonical_rates r;
	nt_environment env;
	s->res->rhs_evaluations++;
	int rc = to_canonical(s, y, &c);
	if (rc == 0)
		rc = nt_rates_eval(&s->ph, t, &c, &r, &env, &s->err);
	if (rc == 0)
		rc = f->ops->derivative(f->slot.inst, t, y, &c, &r, dydt,
					&s->err);
	if (rc == 0 && !finite_n(dydt, f->dim))
		return unstable(s, "non-finite derivative");
	return rc;
}

/* One step of size h from (t, y) into y_out, halving h after
 * recoverable errors.  *h is the step actually taken. */
static int attempt(sim *s, double *h, double *y_out)
{
	const nt_stepper_type *st = s->m->settings.integrator;
	for (int tries = 0;; tries++) {
		int rc = st->step(s->work, &s->sys, s->t, *h, s->y, y_out,
				  NULL);
		if (rc <= 0)
			return rc;
		if (tries == MAX_RETRIES)
			return NT_EFAIL;
		s->res->rejected_steps++;
		*h /= 2;
	}
}

static void guard_tables(sim *s)
{
	for (int o = 0; o < NT_OWNERS; o++) {
		s->guards[o] = s->m->guards[o].guards;
		s->n_guards[o] = s->m->guards[o].n;
	}
	s->ground = (nt_guard){ NT_Q_ALTITUDE, s->m->settings.stop_altitude,
				"impact" };
	s->guards[OWNER_CORE] = &s->ground;
	s->n_guards[OWNER_CORE] = 1;
}

static double tolerance(const sim *s, const nt_guard *g)
{
	if (g->quantity == NT_Q_ALTITUDE)
		return s->m->settings.event_tolerance;
	if (g->quantity == NT_Q_TIME)
		return 1e-12 * fmax(fabs(g->threshold), 1);
	return 1e-10 * fmax(fabs(g->threshold), 1);
}

/* Environment of state y at time t (atmosphere queried, no aero). */
static int environment(sim *s, double t, const double *y, nt_canonical *c,
		       nt_environment *env)
{
	int rc = to_canonical(s, y, c);
	return rc ? rc : nt_environment_eval(&s->ph, t, c, env, &s->err);
}

static int guard_value(sim *s, const nt_guard *g, double t,
		       const nt_environment *env, double *out)
{
	double v = 0;
	if (nt_quantity_value(g->quantity, t, env, &v, &s->err))
		return NT_EINVAL;
	*out = v - g->threshold;
	return 0;
}

/* Value of guard g after a step of h from the current state. */
static int guard_after(sim *s, const nt_guard *g, double h, double *y_out,
		       double *out)
{
	nt_canonical c;
	nt_environment env;
	int rc = attempt(s, &h, y_out);
	if (rc == 0)
		rc = environment(s, s->t + h, y_out, &c, &env);
	return rc ? rc : guard_value(s, g, s->t + h, &env, out);
}

/* The step h* in (0, h] at which guard g reaches zero, by the Illinois
 * variant of regula falsi on re-stepped states.  g0 and g1 are the guard
 * at both ends; side is the side the guard is on at the start. */
static int locate(sim *s, const nt_guard *g, int side, double g0, double h,
		  double g1, double *h_star)
{
	double tol = tolerance(s, g);
	if (g->quantity == NT_Q_TIME) {
		*h_star = g->threshold - s->t;
		return 0;
	}
	double a = 0, ga = side * g0 > 0 ? g0 : side * tol / 2, b = h, gb = g1;
	double y_tmp[MAX_DIM];
	for (int it = 0; it < MAX_LOCATE; it++) {
		double x = b - gb * (b - a) / (gb - ga);
		if (!(x > fmin(a, b) && x < fmax(a, b)))
			x = (a + b) / 2;
		double gx;
		int rc = guard_after(s, g, x, y_tmp, &gx);
		if (rc)
			return rc;
		if (fabs(gx) <= tol) {
			*h_star = x;
			return 0;
		}
		if ((gx > 0) == (gb > 0))
			ga /= 2;
		else
			a = b, ga = gb;
		b = x, gb = gx;
	}
	return nt_err_set(&s->err, "could not locate event '%s' to %g in %d "
			  "iterations", g->name, tol, MAX_LOCATE);
}

static int side_of(double g)
{
	return g >= 0 ? 1 : -1;
}

/* Which guards the step of h into y_new crosses; the earliest crossing
 * time becomes *h (and y_new the state there). */
static int find_events(sim *s, double *h, int crossed[ALL_OWNERS][MAX_GUARDS],
		       int *any)
{
	nt_canonical c;
	nt_environment env;
	double h_min = *h;
	double g_start[ALL_OWNERS][MAX_GUARDS], g_end[ALL_OWNERS][MAX_GUARDS];
	int rc = environment(s, s->t + *h, s->y_new, &c, &env);
	*any = 0;
	for (int o = 0; rc == 0 && o < ALL_OWNERS; o++)
		for (size_t i = 0; rc == 0 && i < s->n_guards[o]; i++) {
			const nt_guard *g = &s->guards[o][i];
			rc = guard_value(s, g, s->t + *h, &env, &g_end[o][i]);
			crossed[o][i] = rc == 0 &&
					(side_of(g_end[o][i]) != s->side[o][i] ||
					 fabs(g_end[o][i]) <= tolerance(s, g));
			*any |= crossed[o][i];
		}
	if (rc || !*any)
		return rc;
	rc = environment(s, s->t, s->y, &c, &env);
	for (int o = 0; rc == 0 && o < ALL_OWNERS; o++)
		for (size_t i = 0; rc == 0 && i < s->n_guards[o]; i++) {
			const nt_guard *g = &s->guards[o][i];
			double hs = *h;
			if (!crossed[o][i] || fabs(g_end[o][i]) <= tolerance(s, g))
				continue;
			rc = guard_value(s, g, s->t, &env, &g_start[o][i]);
			if (rc == 0)
				rc = locate(s, g, s->side[o][i], g_start[o][i],
					    *h, g_end[o][i], &hs);
			if (rc == 0 && hs < h_min)
				h_min = hs;
		}
	if (rc || h_min == *h)
		return rc;
	*h = h_min;
	return attempt(s, h, s->y_new);
}

static int add_event(nt_result *res, const nt_event_record *ev)
{
	if (res->n_events == res->cap_events) {
		size_t cap = res->cap_events ? 2 * res->cap_events : 8;
		nt_event_record *e = realloc(res->events, cap * sizeof *e);
		if (!e)
			return -1;
		res->events = e;
		res->cap_events = cap;
	}
	res->events[res->n_events++] = *ev;
	return 0;
}

static int record(sim *s, const double *y, nt_event_record *ev,
		  const char *name)
{
	*ev = (nt_event_record){ .t = s->t, .step = s->h };
	snprintf(ev->name, sizeof ev->name, "%s", name ? name : "");
	snprintf(ev->formulation, sizeof ev->formulation, "%s", active(s)->name);
	int rc = environment(s, s->t, y, &ev->c, &ev->env);
	ev->downrange = nt_downrange(&s->m->settings, s->p0, ev->c.P);
	return rc;
}

static int emit_row(sim *s, const nt_event_record *ev)
{
	if (!s->obs || !s->obs->row)
		return 0;
	return s->obs->row(s->obs->ctx, ev, &s->err) ? NT_EFAIL : 0;
}

/* Flip the sides of the guards reached at the current state and record
 * them; *ground is set when the ground was reached. */
static int take_events(sim *s, int crossed[ALL_OWNERS][MAX_GUARDS],
		       int *ground, int *policy_changed)
{
	nt_canonical c;
	nt_environment env;
	int rc = environment(s, s->t, s->y, &c, &env);
	for (int o = 0; rc == 0 && o < ALL_OWNERS; o++)
		for (size_t i = 0; rc == 0 && i < s->n_guards[o]; i++) {
			const nt_guard *g = &s->guards[o][i];
			double v = 0;
			if (!crossed[o][i] ||
			    (rc = guard_value(s, g, s->t, &env, &v)))
				continue;
			if (side_of(v) == s->side[o][i] &&
			    fabs(v) > tolerance(s, g))
				continue; /* crosses later, in another step */
			s->side[o][i] = -s->side[o][i];
			*ground |= o == OWNER_CORE;
			*policy_changed |= o == NT_OWNER_POLICY;
			nt_event_record ev;
			rc = record(s, s->y, &ev, g->name);
			if (rc == 0 && o == OWNER_CORE) {
				s->res->impact = ev;
				s->res->impacted = 1;
			} else if (rc == 0 && add_event(s->res, &ev))
				rc = nt_err_set(&s->err, "out of memory");
			if (rc == 0)
				rc = emit_row(s, &ev);
		}
	return rc;
}

static int initial_sides(sim *s, const nt_canonical *c)
{
	nt_environment env;
	int rc = nt_environment_eval(&s->ph, 0, c, &env, &s->err);
	for (int o = 0; rc == 0 && o < ALL_OWNERS; o++)
		for (size_t i = 0; rc == 0 && i < s->n_guards[o]; i++) {
			double v = 0;
			rc = guard_value(s, &s->guards[o][i], 0, &env, &v);
			s->side[o][i] = side_of(v);
		}
	if (rc == 0 && s->side[OWNER_CORE][0] < 0)
		rc = nt_err_set(&s->err, "the initial altitude %.3f m is below "
				"the stop altitude", env.altitude);
	return rc;
}

/* Enter formulation `index` from the canonical state c. */
static int enter(sim *s, int index, const nt_canonical *c)
{
	s->active = index;
	nt_formulation_slot *f = active(s);
	int rc = f->ops->enter(f->slot.inst, s->t, c, s->y, &s->err);
	if (rc)
		nt_err_wrap(&s->err, "formulation '%s' (plugin '%s') cannot "
			    "represent the state", f->name,
			    f->slot.plugin->desc->name);
	return rc;
}

/* Ask the policy; switch formulation (through canonical) if it says so. */
static int consult_policy(sim *s, int first)
{
	const nt_policy_ops *ops = s->m->policy.plugin->desc->ops;
	int rc = ops->choose(s->m->policy.inst, s->t, s->side[NT_OWNER_POLICY],
			     &s->choice, &s->err);
	if (rc) {
		nt_err_wrap(&s->err, "policy '%s'",
			    s->m->policy.plugin->desc->name);
		return rc;
	}
	int next = s->choice.formulation
			   ? nt_model_find_formulation(s->m, s->choice.formulation)
			   : -1;
	if (next < 0 || !(s->choice.step > 0) || !isfinite(s->choice.step))
		return nt_err_set(&s->err, "policy '%s' chose formulation '%s' "
				  "with step %g s", s->m->policy.plugin->desc->name,
				  s->choice.formulation ? s->choice.formulation
							: "(none)",
				  s->choice.step);
	if (!first && next == s->active)
		return 0;
	nt_canonical c;
	if (!first && (rc = to_canonical(s, s->y, &c)))
		return rc;
	if (first)
		nt_initial_state(&s->m->settings, &c);
	if (!first)
		s->res->switches++;
	return enter(s, next, &c);
}

/* After each step: the formulation may ask to be re-entered. */
static int check_formulation(sim *s)
{
	nt_formulation_slot *f = active(s);
	if (!f->ops->check)
		return 0;
	int rc = f->ops->check(f->slot.inst, s->t, s->y, &s->err);
	if (rc == NT_REENTER) {
		nt_canonical c;
		s->res->rereferences++;
		rc = to_canonical(s, s->y, &c);
		return rc ? rc : enter(s, s->active, &c);
	}
	if (rc)
		nt_err_wrap(&s->err, "formulation '%s'", f->name);
	return rc;
}

/* Growth that only a numerically unstable integration produces. */
static int diverged(sim *s, const double *y)
{
	nt_canonical c;
	if (to_canonical(s, y, &c))
		return 1;
	if (nt_quat_norm(c.q) > 2 * s->q0_norm)
		return nt_err_set(&s->err, "quaternion norm %.3g grew past "
				  "twice its initial value", nt_quat_norm(c.q));
	if (nt_norm3(c.omega) > s->w_limit)
		return nt_err_set(&s->err, "body rates %.3g rad/s grew past "
				  "%.3g rad/s", nt_norm3(c.omega), s->w_limit);
	if (nt_norm3(c.V) > s->v_limit)
		return nt_err_set(&s->err, "speed %.3g m/s grew past %.3g m/s",
				  nt_norm3(c.V), s->v_limit);
	return 0;
}

static int output_due(sim *s, nt_event_record *ev)
{
	double dt = s->m->settings.output_interval;
	if (s->t + 1e-9 < s->next_output)
		return 0;
	while (dt > 0 && s->next_output <= s->t + 1e-9)
		s->next_output += dt;
	int rc = record(s, s->y, ev, NULL);
	return rc ? rc : emit_row(s, ev);
}

/* One accepted step, with events; *done at the ground. */
static int advance(sim *s, int *done)
{
	const nt_settings *st = &s->m->settings;
	int crossed[ALL_OWNERS][MAX_GUARDS];
	int any, ground = 0, policy_changed = 0;
	double h = fmin(s->choice.step, st->max_time - s->t);
	int rc = attempt(s, &h, s->y_new);
	if (rc == 0 && diverged(s, s->y_new))
		rc = NT_UNSTABLE;
	if (rc == 0)
		rc = find_events(s, &h, crossed, &any);
	if (rc)
		return rc;
	memcpy(s->y, s->y_new, active(s)->dim * sizeof *s->y);
	s->t += h;
	s->h = h;
	s->res->steps++;
	if (any && (rc = take_events(s, crossed, &ground, &policy_changed)))
		return rc;
	*done = ground;
	if (ground)
		return 0;
	if ((rc = check_formulation(s)))
		return rc;
	if (policy_changed && (rc = consult_policy(s, 0)))
		return rc;
	nt_event_record ev;
	return output_due(s, &ev);
}

static void fail(sim *s, int rc)
{
	nt_result *res = s->res;
	nt_canonical c;
	nt_environment env;
	double alt = NAN;
	nt_err keep = s->err;
	/* Before a formulation holds a state, report the initial one. */
	if (!s->started)
		nt_initial_state(&s->m->settings, &c);
	int rc_env = s->started ? environment(s, s->t, s->y, &c, &env)
				: nt_environment_eval(&s->ph, s->t, &c, &env,
						      &s->err);
	if (rc_env == 0)
		alt = env.altitude;
	s->err = keep;
	res->status = rc == NT_UNSTABLE ? NT_RUN_UNSTABLE : NT_RUN_FAILED;
	snprintf(res->message, sizeof res->message,
		 "%s: formulation '%s' at t = %.6f s, altitude %.1f m "
		 "(%.0f ft), step %g s: %s",
		 rc == NT_UNSTABLE ? "unstable" : "failed", active(s)->name,
		 s->t, alt, alt / 0.3048, s->choice.step, s->err.msg);
}

static int setup(sim *s)
{
	nt_model *m = s->m;
	const nt_settings *st = &m->settings;
	nt_canonical c0;
	s->ph = (nt_physics){
		.settings = st,
		.atmosphere = m->atmosphere.inst,
		.atmosphere_ops = m->atmosphere.plugin->desc->ops,
		.atmosphere_side = s->side[NT_OWNER_ATMOSPHERE],
		.aero = m->aero.inst,
		.aero_ops = m->aero.plugin->desc->ops,
		.aero_side = s->side[NT_OWNER_AERO],
	};
	guard_tables(s);
	s->work = calloc(st->integrator->work_size(MAX_DIM) + 1,
			 sizeof *s->work);
	if (!s->work)
		return nt_err_set(&s->err, "out of memory");
	s->sys = (nt_system){ rhs, s, 0 };
	nt_initial_state(st, &c0);
	memcpy(s->p0, c0.P, sizeof s->p0);
	s->q0_norm = nt_quat_norm(c0.q);
	s->w_limit = 10 * fmax(nt_norm3(c0.omega), 1);
	s->v_limit = 10 * fmax(nt_norm3(c0.V), 1000);
	int rc = initial_sides(s, &c0);
	if (rc == 0)
		rc = consult_policy(s, 1);
	s->started = rc == 0;
	return rc;
}

static double now(clockid_t id)
{
	struct timespec ts;
	clock_gettime(id, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int fly(sim *s, const volatile sig_atomic_t *stop)
{
	nt_event_record ev;
	int rc = record(s, s->y, &ev, NULL);
	if (rc == 0)
		rc = emit_row(s, &ev);
	s->next_output = s->m->settings.output_interval;
	for (int done = 0; rc == 0 && !done;) {
		s->sys.dim = active(s)->dim;
		if (stop && *stop) {
			s->res->status = NT_RUN_INTERRUPTED;
			snprintf(s->res->message, sizeof s->res->message,
				 "interrupted at t = %.6f s", s->t);
			return 1;
		}
		if (s->t >= s->m->settings.max_time) {
			nt_err_set(&s->err, "no ground impact before max_time "
				   "= %g s", s->m->settings.max_time);
			return NT_EFAIL;
		}
		rc = advance(s, &done);
	}
	return rc;
}

int nt_simulate(nt_model *m, const nt_observer *obs,
		const volatile sig_atomic_t *stop, nt_result *res)
{
	*res = (nt_result){ 0 };
	sim *s = calloc(1, sizeof *s);
	if (!s) {
		res->status = NT_RUN_FAILED;
		snprintf(res->message, sizeof res->message, "out of memory");
		return 1;
	}
	double wall0 = now(CLOCK_MONOTONIC), cpu0 = now(CLOCK_PROCESS_CPUTIME_ID);
	*s = (sim){ .m = m, .res = res, .obs = obs };
	int rc = setup(s);
	if (rc == 0)
		s->sys.dim = active(s)->dim;
	if (rc == 0)
		rc = fly(s, stop);
	if (rc && res->status != NT_RUN_INTERRUPTED)
		fail(s, rc);
	if (s->started)
		res->has_final = record(s, s->y, &res->final, "final") == 0;
	res->wall_time = now(CLOCK_MONOTONIC) - wall0;
	res->cpu_time = now(CLOCK_PROCESS_CPUTIME_ID) - cpu0;
	free(s->work);
	free(s);
	return res->status == NT_RUN_COMPLETED ? 0 : 1;
}

void nt_result_free(nt_result *res)
{
	free(res->events);
	*res = (nt_result){ 0 };
}
