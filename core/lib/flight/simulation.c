/* simulation.c - the event loop (see simulation.h). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "control.h"
#include "error.h"
#include "finite.h"
#include "nutate/rotation.h"
#include "sim.h"
#include "splitting.h"
#include "text.h"


const char *nt_run_status_name(nt_run_status s)
{
	static const char *const names[] = { "completed", "unstable", "failed",
					     "interrupted" };
	return s <= NT_RUN_INTERRUPTED ? names[s] : "unknown";
}

/* One step of size h from (t, y), starting from the known f(t, y) when
 * the method can use it. */
static int one_step(sim *s, double h, double *y_out, double *y_err)
{
	const nt_stepper_type *st = s->st;
	if (!st->step_fsal)
		return st->step(s->work, &s->sys, s->t, h, s->y, y_out, y_err);
	if (!s->have_dydt) {
		int rc = st->start ? st->start(s->work, &s->sys, s->t, s->y,
					       s->dydt)
				   : s->sys.f(s->sys.ctx, s->t, s->y, s->dydt);
		if (rc)
			return rc;
		s->have_dydt = 1;
	}
	return st->step_fsal(s->work, &s->sys, s->t, h, s->y, s->dydt, y_out,
			     y_err);
}

/* The shortest step, 1e-12 of the time (or 1e-12 s before 1 s): below
 * it the error control has failed, not just been cautious, and a plugin
 * that still asks for a smaller step is not given one. */
static double step_floor(const sim *s)
{
	return 1e-12 * fmax(1.0, fabs(s->t));
}

/* A failure the flight goes on from (a retry, a rejected step, a
 * formulation's request to be re-entered) leaves no message: so s->err
 * is empty whenever a plugin is called, and one that fails without a
 * message is said to (nt_err_no_message), not given an older one. */
static void forget_failure(sim *s)
{
	s->err.msg[0] = '\0';
}

/* One step of size h from (t, y) into y_out (and its error estimate into
 * y_err, when not NULL), halving h after recoverable errors.  *h is the
 * step actually taken.  The halvings stop at the shortest step
 * (step_floor), which bounds them (below 80 for any step up to 1e12 s)
 * and the run: a plugin that asks for a smaller step wherever the flight
 * must go would otherwise be met by ever shorter steps, each closer to
 * that place, none reaching it, and the run would creep on in steps too
 * short to move the body. */
int sim_attempt(sim *s, double *h, double *y_out, double *y_err)
{
	for (int tries = 0;; tries++) {
		int rc = one_step(s, *h, y_out, y_err);
		if (rc <= 0)
			return rc;
		if (fabs(*h) / 2 < step_floor(s)) {
			nt_err_wrap(&s->err, "still recoverable (status %d) "
				    "after %d halvings of the step, to %g s "
				    "(the shortest step at t = %g s is %g s)",
				    rc, tries, *h, s->t, step_floor(s));
			return NT_EFAIL;
		}
		forget_failure(s);
		s->res->rejected_steps++;
		*h /= 2;
	}
}

/* The error norm of the step just taken into y_new (see control.h). */
static double step_error(const sim *s)
{
	return nt_control_error(&s->ctl, sim_active(s)->dim, s->atol_i, s->y,
				s->y_new, s->y_err);
}

/* An error-controlled step from the trial *h into y_new: shrink and retry
 * until the error norm is within tolerance, or *h is at the policy's
 * min_step (then the step is taken whatever its error: min_step is a bound
 * on the cost the policy accepts).  A non-finite trial state counts as an
 * infinite error, so that too large a trial step is only a rejection.
 * Sets s->h_next, the trial for the step after. */
static int controlled_step(sim *s, double *h)
{
	double floor = s->choice.min_step;
	for (int rejected = 0;; rejected = 1) {
		int rc = sim_attempt(s, h, s->y_new, s->y_err);
		if (rc < 0 && rc != NT_UNSTABLE)
			return rc;
		double err = rc ? INFINITY : step_error(s);
		if (err <= 1 || (floor > 0 && *h <= floor)) {
			if (rc == 0) {
				s->h_next = *h * nt_control_factor(&s->ctl, err,
								   s->err_prev,
								   rejected);
				s->err_prev = err;
			}
			return rc;
		}
		s->res->rejected_steps++;
		*h = nt_control_clamp(*h * nt_control_factor(&s->ctl, err, 0, 1),
				      floor, 0);
		if (*h < step_floor(s))
			return rc ? rc
				  : nt_err_set(&s->err, "error control: the "
					       "step fell to %g s", *h);
		forget_failure(s);
	}
}

/* The step to try next (s->h_next), within the policy's bounds when the
 * error is controlled; never past max_time. */
static double trial_step(const sim *s)
{
	double h = s->h_next;
	if (s->st->has_error)
		h = nt_control_clamp(h, s->choice.min_step, s->choice.max_step);
	double left = s->m->settings.max_time - s->t; /* both finite */
	return h < left ? h : left;
}

int sim_add_event(nt_result *res, const nt_event_record *ev)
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

/* The numbers of a record: one list for the test and for naming what
 * failed it.  X(field, count, name, unit) for each (SI, angles in rad);
 * the aero loads, only when they were evaluated, by AERO, last. */
#define RECORD_NUMBERS(X)                                                     \
	X(t, 1, "time", "s") X(step, 1, "step", "s")                          \
	X(downrange, 1, "downrange", "m")                                     \
	X(heat_load, 1, "heat load", "J/m^2") X(body.mass, 1, "mass", "kg")   \
	X(body.inertia, 9, "inertia", "kg*m^2")                               \
	X(body.cm, 3, "centre of mass", "m") X(state.P, 3, "position", "m")   \
	X(state.V, 3, "velocity", "m/s") X(state.q, 4, "quaternion", "")      \
	X(state.omega, 3, "body rates", "rad/s")                              \
	X(env.altitude, 1, "altitude", "m")                                   \
	X(env.latitude, 1, "latitude", "rad")                                 \
	X(env.longitude, 1, "longitude", "rad")                               \
	X(env.speed, 1, "speed", "m/s")                                       \
	X(env.flight_path_angle, 1, "flight path angle", "rad")               \
	X(env.inertial_speed, 1, "inertial speed", "m/s")                     \
	X(env.velocity_ned, 3, "velocity north east down", "m/s")             \
	X(env.euler, 3, "Euler angles", "rad")                                \
	X(env.gravity, 1, "gravity", "m/s^2")                                 \
	X(env.position_fixed, 3, "earth-fixed position", "m")                 \
	X(env.air.temperature, 1, "temperature", "K")                         \
	X(env.air.pressure, 1, "pressure", "Pa")                              \
	X(env.air.density, 1, "density", "kg/m^3")                            \
	X(env.air.speed_of_sound, 1, "speed of sound", "m/s")                 \
	X(env.air.wind_ned, 3, "wind", "m/s")                                 \
	X(env.velocity_body, 3, "air-relative velocity", "m/s")               \
	X(env.air_speed, 1, "air speed", "m/s")                               \
	X(env.alpha, 1, "angle of attack", "rad")                             \
	X(env.theta_v, 1, "theta_v", "rad")                                   \
	X(env.dynamic_pressure, 1, "dynamic pressure", "Pa")                  \
	X(env.mach, 1, "Mach number", "")
#define RECORD_AERO_NUMBERS(X)                                                \
	X(env.aero.force, 3, "aerodynamic force", "N")                        \
	X(env.aero.moment, 3, "aerodynamic moment", "N*m")

/* A field's numbers from its address: each is a double or an array of
 * doubles (an inertia is 3 x 3). */
#define NUMBERS_OF(r, field) ((const double *)(const void *)&(r)->field)

/* sum plus the n numbers v, one at a time: one addition with its load
 * a number, where a sum of each field's own added to sum cost two more a
 * field. */
static inline double plus_all(double sum, const double *v, size_t n)
{
	for (size_t i = 0; i < n; i++)
		sum += v[i];
	return sum;
}

/* The same list, to name the number that failed the sum: the aero
 * loads' last, to leave out when they were not evaluated. */
#define FIELD(field, n, name, unit)                                           \
	{ name, unit, offsetof(nt_event_record, field), n, NULL },
static const nt_number_field record_numbers[] = {
	RECORD_NUMBERS(FIELD) RECORD_AERO_NUMBERS(FIELD)
};
#undef FIELD
#define COUNT(field, n, name, unit) +1
enum { N_RECORD_AERO_NUMBERS = 0 RECORD_AERO_NUMBERS(COUNT) };
#undef COUNT

int nt_event_finite(const nt_event_record *r, char *what, size_t len)
{
	/* one sum first, unrolled field by field (every row is tested):
	 * only a record that fails it is searched for the number to name,
	 * in the sum's order */
	double sum = 0;
#define ADD(field, n, name, unit) sum = plus_all(sum, NUMBERS_OF(r, field), n);
	RECORD_NUMBERS(ADD)
	if (r->env.has_aero) {
		RECORD_AERO_NUMBERS(ADD)
	}
#undef ADD
	if (sum * 0 == 0)
		return 0;
	size_t n = sizeof record_numbers / sizeof *record_numbers;
	nt_number_refusal bad;
	if (!nt_number_refused(record_numbers,
			       r->env.has_aero ? n : n - N_RECORD_AERO_NUMBERS,
			       r, "too large: its numbers overflow when added",
			       &bad))
		return 0; /* not reached: its sum is this one's, in order */
	nt_number_refusal_text(&bad, what, len);
	size_t used = strlen(what);
	snprintf(what + used, len - used, ", %s", bad.why);
	return -1;
}

/* The loads the record of the current state c assembled, for the next
 * evaluation there (see sim.h; a splitting method makes none there: its
 * loads are at the predicted end of each step). */
static void keep_loads(sim *s, const nt_canonical *c,
		       const nt_environment *env)
{
	s->have_loads = nt_loads_of_record(&s->ph, c, env, &s->loads_here);
	s->loads_c = *c;
	sim_choose_rhs(s);
}

int sim_record(sim *s, const double *y, nt_event_record *ev,
		  const char *name)
{
	nt_environment env;
	*ev = (nt_event_record){ .t = s->t, .step = s->h,
				 .heat_load = sim_heat_load(s, y) };
	if (name) /* a row's stays "" */
		nt_text_copy(ev->name, sizeof ev->name, name);
	/* the name as the model holds it, zeros after it included (the
	 * model's formulations are zeroed before their names are copied in):
	 * one move of a fixed size, where its length was measured first */
	_Static_assert(sizeof ev->formulation == sizeof sim_active(s)->name,
		       "a record's formulation holds the model's name");
	memcpy(ev->formulation, sim_active(s)->name, sizeof ev->formulation);
	int rc = sim_full_environment(s, s->t, y, &ev->state, &env, &ev->body);
	nt_err aero_err; /* output only: a failure leaves NaN loads */
	aero_err.msg[0] = '\0'; /* nt_err_no_message reads it */
	if (rc == 0)
		nt_environment_aero(&s->ph, s->t, &ev->state, &env, &aero_err);
	if (rc == 0 && !sim_body_varies(s) && !s->st->splitting)
		keep_loads(s, &ev->state, &env);
	nt_conditions_of(&env, &ev->env);
	ev->downrange = nt_downrange(&s->m->settings, s->p0, s->t, ev->state.P);
	char what[96];
	if (rc == 0 && nt_event_finite(ev, what, sizeof what))
		return nt_err_set(&s->err, "the record of this state cannot "
				  "be written (%s): no result file holds such "
				  "a number", what);
	return rc;
}

int sim_emit_row(sim *s, const nt_event_record *ev)
{
	if (!s->obs || !s->obs->row)
		return 0;
	return s->obs->row(s->obs->ctx, ev, &s->err) ? NT_EFAIL : 0;
}

/* The state of formulation f from c into s->y, by its enter (or, with
 * a body that varies, enter_body). */
static int entered_state(sim *s, nt_formulation_slot *f,
			 const nt_canonical *c)
{
	nt_body b;
	int body = sim_body_varies(s) && NT_FORMULATION_HAS_BODY(f->ops);
	int rc = body ? sim_body_at(s, s->t, s->y, &b) : 0;
	if (rc)
		return rc;
	rc = body ? f->ops->enter_body(f->slot.inst, s->t, c, &b.v, s->y,
				       &s->err)
		  : f->ops->enter(f->slot.inst, s->t, c, s->y, &s->err);
	if (rc)
		nt_err_no_message(&s->err, body ? "enter_body" : "enter", rc);
	return rc;
}

/* Enter formulation f (one of the model's) from the canonical state c,
 * the core's own states (the heat load) carried over. */
static int enter(sim *s, nt_formulation_slot *f, const nt_canonical *c)
{
	double heat = s->started ? sim_heat_load(s, s->y) : 0;
	int again = s->started && s->form == f; /* a re-entry (NT_REENTER) */
	s->form = f;
	if (nt_split_check(s->st, f->name, f->slot.plugin->desc->name, f->ops,
			   &s->err))
		return NT_EINVAL;
	s->canonical_state = NT_FORMULATION_STATE_IS_CANONICAL(f->ops,
							      f->slot.inst);
	s->have_loads = 0;
	sim_choose_rhs(s);
	s->rates_read = NT_FORMULATION_RATES_READ(f->ops, f->slot.inst);
	if (sim_take_layout(s, f))
		return NT_EINVAL;
	if (s->canonical_state && f->dim != NT_CANONICAL_DIM)
		return nt_err_set(&s->err, "formulation '%s' (plugin '%s') "
				  "says its state is the canonical one "
				  "(state_is_canonical) but has %zu states, "
				  "not %d", f->name,
				  f->slot.plugin->desc->name, f->dim,
				  NT_CANONICAL_DIM);
	if (s->n_aux)
		s->y[f->dim] = heat;
	s->sys.dim = f->dim + s->n_aux;
	int rc = entered_state(s, f, c);
	s->have_dydt = s->have_keep = 0;
	s->have_view = VIEW_NONE;
	/* tested here, as a step's end is: the current state is always
	 * finite (records read it without testing it, sim_to_canonical) */
	if (rc == 0 && !nt_all_finite(s->y, f->dim))
		rc = nt_err_set(&s->err, "the state it gave is not finite");
	else if (rc == 0 && !again && (rc = sim_check_promises(s, f)))
		return rc; /* named the formulation itself */
	if (rc)
		nt_err_wrap(&s->err, "formulation '%s' (plugin '%s') cannot "
			    "represent the state", f->name,
			    f->slot.plugin->desc->name);
	else
		nt_control_atol(s->m->settings.atol, f->dim, s->y, s->atol_i);
	return rc;
}

/* What is wrong with the step and bounds of choice c, or NULL: a
 * positive finite step, bounds of 0 (none) or positive, ordered, and the
 * step within them. */
static const char *choice_wrong(const nt_choice *c)
{
	if (!(c->step > 0 && isfinite(c->step)))
		return "a step must be finite and above 0";
	if (!(c->min_step >= 0 && c->max_step >= 0 &&
	      isfinite(c->min_step) && isfinite(c->max_step)))
		return "min_step and max_step must be finite, 0 (no bound) "
		       "or above";
	if (!(c->max_step == 0 || c->min_step <= c->max_step))
		return "min_step must be at most max_step (unless that is 0)";
	/* the step is the first trial of an error-controlled integrator and
	 * the step of a fixed one, which has no other bound to keep */
	if (c->step < c->min_step || (c->max_step > 0 && c->step > c->max_step))
		return "the step must be within min_step and max_step (a bound "
		       "of 0 is none)";
	return NULL;
}

/* The policy's choice (into s->choice) refused: a formulation the
 * model does not have, or a step or bound no flight takes. */
static int choice_refused(sim *s, int next)
{
	const nt_choice *c = &s->choice;
	const char *policy = s->m->policy.plugin->desc->name;
	char why[400];
	if (!c->formulation)
		return nt_err_set(&s->err, "policy '%s' chose no formulation "
				  "(its choice's formulation is NULL)", policy);
	if (next < 0) {
		nt_model_no_formulation(s->m, c->formulation, why, sizeof why);
		return nt_err_set(&s->err, "policy '%s' chose formulation "
				  "'%s', but %s", policy, c->formulation, why);
	}
	return nt_err_set(&s->err, "policy '%s' chose formulation '%s' with "
			  "step %g s (min_step %g s, max_step %g s): %s",
			  policy, c->formulation, c->step, c->min_step,
			  c->max_step, choice_wrong(c));
}

/* Ask the policy; switch formulation (through canonical) if it says so. */
static int consult_policy(sim *s, int first)
{
	const nt_policy_ops *ops = s->m->policy.plugin->desc->ops;
	int rc = ops->choose(s->m->policy.inst, s->t, s->side[NT_OWNER_POLICY],
			     &s->choice, &s->err);
	if (rc) {
		nt_err_no_message(&s->err, "choose", rc);
		nt_err_wrap(&s->err, "policy '%s'",
			    s->m->policy.plugin->desc->name);
		return rc;
	}
	int next = s->choice.formulation
			   ? nt_model_find_formulation(s->m, s->choice.formulation)
			   : -1;
	if (next < 0 || choice_wrong(&s->choice))
		return choice_refused(s, next);
	s->h_next = s->choice.step; /* a new band's (first trial) step */
	s->err_prev = 0;
	if (!first && &s->m->forms[next] == s->form)
		return 0;
	nt_canonical c;
	nt_body b;
	if (!first && (rc = sim_to_canonical(s, s->t, s->y, &c, &b)))
		return rc;
	if (first)
		nt_initial_state(&s->m->settings, &c);
	if (!first)
		s->res->switches++;
	return enter(s, &s->m->forms[next], &c);
}

/* After each step: the formulation may ask to be re-entered. */
static int check_formulation(sim *s)
{
	nt_formulation_slot *f = sim_active(s);
	if (!f->ops->check)
		return 0;
	int rc = f->ops->check(f->slot.inst, s->t, s->y, &s->err);
	if (rc == NT_REENTER) {
		nt_canonical c;
		nt_body b;
		forget_failure(s);
		s->res->rereferences++;
		rc = sim_to_canonical(s, s->t, s->y, &c, &b);
		return rc ? rc : enter(s, f, &c);
	}
	return rc ? sim_formulation_failed(s, "check", rc) : 0;
}

/* Growth that only a numerically unstable integration produces, in the
 * canonical state c of a step's end (one the layout did not settle:
 * sim_layout_view holds its own to every limit). */
static int diverged(sim *s, const nt_canonical *c)
{
	if (nt_quat_norm(c->q) > 2 * s->q0_norm)
		return nt_err_set(&s->err, "quaternion norm %.3g grew past "
				  "twice its initial value", nt_quat_norm(c->q));
	if (nt_norm3(c->omega) > s->w_limit)
		return nt_err_set(&s->err, "body rates %.3g rad/s grew past "
				  "%.3g rad/s", nt_norm3(c->omega), s->w_limit);
	if (nt_norm3(c->V) > s->v_limit)
		return nt_err_set(&s->err, "speed %.3g m/s grew past %.3g m/s",
				  nt_norm3(c->V), s->v_limit);
	return 0;
}

/* The time between rows: the observer's, else [output] interval (0:
 * every accepted step). */
static double row_interval(const sim *s)
{
	if (s->obs && s->obs->every_step)
		return 0;
	if (s->obs && s->obs->interval > 0)
		return s->obs->interval;
	return s->m->settings.output_interval;
}

static int takes_rows(const sim *s)
{
	return s->obs && s->obs->row;
}

double nt_next_row_time(double next, double dt, double t)
{
	for (int k = 0; next <= t + 1e-9; k++)
		if (k < 64) {
			next += dt;
		} else {
			double jump = dt * (floor((t + 1e-9) / dt) + 1);
			next = jump > next ? jump
					   : nextafter(t + 1e-9, INFINITY);
		}
	return next;
}

static int output_due(sim *s, nt_event_record *ev)
{
	double dt = row_interval(s);
	if (s->t + 1e-9 < s->next_output)
		return 0;
	if (dt > 0)
		s->next_output = nt_next_row_time(s->next_output, dt, s->t);
	if (!takes_rows(s))
		return 0; /* a row nobody takes is not computed */
	int rc = sim_record(s, s->y, ev, NULL);
	return rc ? rc : sim_emit_row(s, ev);
}

/* Make y_new after a step of h the current state.  When the step was
 * taken whole, a first-same-as-last method's end derivative is f at the
 * new state (events taken afterwards forget it again). */
static void accept(sim *s, double h, int whole)
{
	size_t n = sim_dim(s);
	double *y_old = s->y; /* the new state in place, the old one free */
	s->y = s->y_new;
	s->y_new = y_old;
	s->t += h;
	s->h = h;
	s->res->steps++;
	const double *(*end)(const double *, size_t) =
		s->st->carry ? s->st->carry : s->st->end_derivative;
	s->have_dydt = whole && end;
	if (s->have_dydt)
		nt_state_copy(s->dydt, end(s->work, n), n);
	s->have_view = VIEW_NONE;
	s->have_keep = 0;
	sim_forget_loads(s);
}

/* The canonical image c of the state a step just reached (partial: the
 * layout's part of it), and what the formulation keeps of it (or NULL),
 * for whatever maps that state again (see sim.h). */
static void keep_view(sim *s, const nt_canonical *c, int partial,
		      const double *keep)
{
	if (sim_body_varies(s) || s->canonical_state)
		return; /* the image may change; y is its own image */
	s->c_here = *c;
	s->have_view = partial ? VIEW_PARTIAL : VIEW_FULL;
	if (keep)
		memcpy(s->keep_here, keep, sizeof s->keep_here);
	s->have_keep = keep != NULL;
}

/* A step of h from the current state went non-finite with derivatives
 * or free flows untested (see tests_derivatives, tests_flows): the step
 * again, from the same start (a splitting method's carried rates),
 * every one tested, so that the message names a non-finite derivative
 * or flow as the test at each would have (else the first message
 * stays).  The replay's evaluations are not counted: the run ends
 * here. */
__attribute__((cold, noinline)) static int unstable_why(sim *s, double h)
{
	nt_err first = s->err;
	unsigned long evaluations = s->res->rhs_evaluations;
	int derivatives = s->tests_derivatives, flows = s->tests_flows;
	double y[MAX_DIM];
	s->tests_derivatives = s->tests_flows = 1;
	/* rk4 carries no derivative out of a step (integrator.h) */
	int rc = s->st->step_fsal && s->have_dydt
			 ? s->st->step_fsal(s->work, &s->sys, s->t, h, s->y,
					    s->dydt, y, NULL)
			 : s->st->step(s->work, &s->sys, s->t, h, s->y, y,
				       NULL);
	if (rc != NT_UNSTABLE)
		s->err = first;
	s->tests_derivatives = derivatives;
	s->tests_flows = flows;
	s->res->rhs_evaluations = evaluations;
	return NT_UNSTABLE;
}

/* One accepted step, with events; *done at the ground or end_time. */
static int advance(sim *s, int *done)
{
	int crossed[ALL_OWNERS][MAX_GUARDS];
	int any, end = 0, policy_changed = 0;
	double h = trial_step(s);
	int rc = s->st->has_error ? controlled_step(s, &h)
				  : sim_attempt(s, &h, s->y_new, NULL);
	/* the step's end as canonical once, for the divergence check, the
	 * guards and the next step's first evaluation */
	nt_canonical c_new;
	nt_body b_new;
	double keep_new[NT_FORMULATION_KEEP_MAX];
	double *keep = s->reuses_canonical && sim_active(s)->keeps ? keep_new
								    : NULL;
	int partial = rc == 0 && s->layout_view &&
		      sim_layout_view(s, s->y_new, &c_new);
	if (rc == 0 && !partial &&
	    (sim_tested_canonical(s, s->t + h, s->y_new, &c_new, &b_new,
				  keep) ||
	     diverged(s, &c_new)))
		rc = NT_UNSTABLE;
	if (rc == NT_UNSTABLE && !(s->tests_derivatives && s->tests_flows))
		rc = unstable_why(s, h);
	double h_taken = h;
	nt_environment env_end; /* what the guards read at the step's end */
	any = 0;
	if (rc == 0 && !sim_crosses_nothing(s, &c_new))
		rc = sim_find_events(s, &h, &c_new, crossed, &any, &env_end);
	if (rc)
		return rc;
	if (!any && s->t + h == s->t)
		return nt_err_set(&s->err, "a step of %g s no longer advances "
				  "the time (%.17g s): below its resolution",
				  h, s->t);
	accept(s, h, h == h_taken);
	/* c_new is the image of the state reached, located or not; keep
	 * that of the whole step's end */
	keep_view(s, &c_new, partial && h == h_taken,
		  h == h_taken ? keep : NULL);
	if (any && (rc = sim_take_events(s, crossed, &env_end, &end,
					 &policy_changed)))
		return rc;
	*done = end;
	if (end)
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
	/* NaN where the state does not map; else the position's altitude,
	 * set before the air is asked for, so known when the air failed */
	env.altitude = NAN;
	nt_err keep = s->err;
	/* Before a formulation holds a state, report the initial one. */
	if (!s->started)
		nt_initial_state(&s->m->settings, &c);
	nt_vehicle body;
	/* what fails again here is the failure reported, kept in keep */
	if (s->started)
		(void)sim_full_environment(s, s->t, s->y, &c, &env, &body);
	else
		(void)nt_environment_eval(&s->ph, s->t, &c, &env, &s->err);
	double alt = env.altitude;
	s->err = keep;
	res->status = rc == NT_UNSTABLE ? NT_RUN_UNSTABLE : NT_RUN_FAILED;
	/* the altitude of a state that cannot be mapped is not known */
	char where[64] = "altitude unknown";
	if (isfinite(alt))
		snprintf(where, sizeof where, "altitude %.1f m (%.0f ft)", alt,
			 alt / 0.3048);
	nt_msg_format(res->message, sizeof res->message,
		 "%s: formulation '%s' at t = %.6f s, %s, step %g s: %s",
		 rc == NT_UNSTABLE ? "unstable" : "failed", sim_active(s)->name,
		 s->t, where, s->choice.step, s->err.msg);
}

/* The physics and the guard tables (no allocation). */
static int setup_physics(sim *s)
{
	nt_model *m = s->m;
	s->ph = (nt_physics){
		.settings = &m->settings,
		.atmosphere = m->atmosphere.inst,
		.atmosphere_ops = m->atmosphere.plugin->desc->ops,
		.atmosphere_altitude_only = NT_ATMO_IS_ALTITUDE_ONLY(
			(const nt_atmosphere_ops *)m->atmosphere.plugin->desc->ops),
		.atmosphere_side = s->side[NT_OWNER_ATMOSPHERE],
		.aero = m->aero.inst,
		.aero_ops = m->aero.plugin->desc->ops,
		.aero_side = s->side[NT_OWNER_AERO],
		.aero_no_angles = NT_AERO_IS_NO_ANGLES(
			(const nt_aero_ops *)m->aero.plugin->desc->ops),
		.mass_side = s->side[NT_OWNER_MASS],
	};
	const nt_mass_ops *mass = m->mass.plugin ? m->mass.plugin->desc->ops
						 : NULL;
	if (mass && !(mass->flags & NT_MASS_CONSTANT)) {
		s->ph.mass = m->mass.inst;
		s->ph.mass_ops = mass;
	}
	s->n_aux = m->settings.nose_radius > 0;
	sim_guard_tables(s);
	return 0;
}

static double frobenius(const double m[3][3])
{
	double sum = 0;
	for (int i = 0; i < 3; i++)
		sum += nt_dot3(m[i], m[i]);
	return sqrt(sum);
}

/* The squares sim_layout_view holds a step's end to: |q| <= 2 |q0|,
 * |V| <= v_limit and |I^-1| |H| <= w_limit (which bounds the body
 * rates), each squared and taken a little inside (1e-12 of the square;
 * for the bound 2e-9, its 1e-9 on the norm as before, as the rounding of
 * the exact body rates is larger), so that a square within it is within
 * the exact test too; the rest goes to the exact tests. */
static void within_limits(sim *s)
{
	double q = 2 * s->q0_norm, h = s->w_limit / s->inertia_inv_norm;
	s->q_within2 = q * q * (1 - 1e-12);
	s->v_within2 = s->v_limit * s->v_limit * (1 - 1e-12);
	s->h_within2 = h * h * (1 - 2e-9);
}

static int setup(sim *s)
{
	nt_model *m = s->m;
	const nt_settings *st = &m->settings;
	nt_canonical c0;
	if (!s->ph.settings)
		setup_physics(s);
	s->st = st->integrator;
	s->ctl = nt_control_standard(s->st, st->rtol);
	s->form = &m->forms[0]; /* until the policy's first choice */
	/* room for the largest formulation the flight may switch to (the
	 * methods lay their work out by the current dimension) */
	size_t dim = 0;
	for (size_t i = 0; i < m->n_forms; i++)
		dim = m->forms[i].dim > dim ? m->forms[i].dim : dim;
	dim = (dim ? dim : MAX_DIM - 1) + s->n_aux;
	s->work = calloc(s->st->work_size(dim) + 1, sizeof *s->work);
	if (!s->work)
		return nt_err_set(&s->err, "out of memory");
	s->sys = (nt_system){ sim_rhs, s, 0, NULL };
	s->reuses_canonical = !s->st->step_fsal && !s->st->splitting &&
			      !sim_body_varies(s);
	s->tests_derivatives = !s->st->stages_carry_derivatives;
	s->tests_flows = !s->st->splitting || !s->st->flows_from_start;
	if (s->st->splitting)
		sim_split_problem(s);
	nt_initial_state(st, &c0);
	memcpy(s->p0, c0.P, sizeof s->p0);
	s->q0_norm = nt_quat_norm(c0.q);
	s->w_limit = 10 * fmax(nt_norm3(c0.omega), 1);
	s->inertia_inv_norm = frobenius(st->vehicle.inertia_inv);
	s->v_limit = 10 * fmax(nt_norm3(c0.V), 1000);
	within_limits(s);
	int rc = sim_initial_sides(s, &c0);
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

static void interrupted(sim *s)
{
	s->res->status = NT_RUN_INTERRUPTED;
	snprintf(s->res->message, sizeof s->res->message,
		 "interrupted at t = %.6f s", s->t);
}

static int fly(sim *s)
{
	nt_event_record ev;
	const nt_settings *st = &s->m->settings;
	int rc = 0;
	if (takes_rows(s))
		rc = sim_record(s, s->y, &ev, NULL);
	if (rc == 0 && takes_rows(s))
		rc = sim_emit_row(s, &ev);
	s->next_output = row_interval(s);
	for (int done = 0; rc == 0 && !done;) {
		if (sim_stopped(s))
			return NT_STOPPED;
		if (s->t >= st->max_time) {
			if (st->stop_altitude == 0)
				nt_err_set(&s->err, "no ground impact before "
					   "max_time = %g s", st->max_time);
			else /* the stop is no ground: name it */
				nt_err_set(&s->err, "the stop altitude %.1f m "
					   "(%.0f ft) not reached before "
					   "max_time = %g s", st->stop_altitude,
					   st->stop_altitude / 0.3048,
					   st->max_time);
			return NT_EFAIL;
		}
		if (s->res->steps >= st->max_steps) {
			nt_err_set(&s->err, "stopped after %lu steps, the "
				   "[simulation] max_steps", st->max_steps);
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
	/* on the stack, as nt_simulate_check's (5.7 kB, of which the head
	 * is zeroed): a flight of a few hundred thousand instructions spent
	 * 2,000 of them in malloc and free for it */
	sim scratch, *s = &scratch;
	sim_clear(s);
	double wall0 = now(CLOCK_MONOTONIC), cpu0 = now(CLOCK_THREAD_CPUTIME_ID);
	s->m = m, s->res = res, s->obs = obs, s->stop = stop;
	int rc = setup(s);
	if (rc == 0)
		rc = fly(s);
	if (rc == NT_STOPPED)
		interrupted(s);
	else if (rc)
		fail(s, rc);
	if (s->started && rc == 0 && res->impacted) {
		/* the flight stopped at the impact: its record is the final one */
		res->final = res->impact;
		nt_text_copy(res->final.name, sizeof res->final.name, "final");
		res->has_final = 1;
	} else if (s->started) {
		res->has_final = sim_record(s, s->y, &res->final, "final") == 0;
	}
	res->wall_time = now(CLOCK_MONOTONIC) - wall0;
	res->cpu_time = now(CLOCK_THREAD_CPUTIME_ID) - cpu0;
	free(s->work);
	return res->status == NT_RUN_COMPLETED ? 0 : 1;
}

/* The plugin of guard owner o. */
static const char *owner_plugin(const nt_model *m, int o)
{
	return nt_model_owner_slot(m, o)->plugin->desc->name;
}

/* The first guard on quantity q, and its owner; NULL when none. */
static const nt_guard *guard_on(const sim *s, nt_quantity q, int *owner)
{
	for (int o = 0; o < NT_OWNERS; o++)
		for (size_t i = 0; i < s->n_guards[o]; i++)
			if (s->guards[o][i].quantity == q)
				return *owner = o, &s->guards[o][i];
	return NULL;
}

/* Guards on Mach need a speed of sound where the flight starts, guards
 * on the heat load a nose radius. */
static int check_guard_quantities(sim *s)
{
	int owner = 0;
	const nt_guard *g = guard_on(s, NT_Q_HEAT_LOAD, &owner);
	if (g && !(s->m->settings.nose_radius > 0))
		return nt_err_set(&s->err, "[%s] plugin '%s' declares guard '%s' "
				  "on the heat load: give [vehicle] nose_radius",
				  nt_owner_section(owner),
				  owner_plugin(s->m, owner), g->name);
	if (!(g = guard_on(s, NT_Q_MACH, &owner)))
		return 0;
	nt_canonical c;
	nt_environment env;
	nt_initial_state(&s->m->settings, &c);
	int rc = nt_environment_eval(&s->ph, 0, &c, &env, &s->err);
	if (rc || env.air.speed_of_sound > 0)
		return rc;
	return nt_err_set(&s->err, "[%s] plugin '%s' declares guard '%s' on "
			  "the Mach number, but atmosphere plugin '%s' gives no "
			  "speed of sound (0 at the start, altitude %.1f m)",
			  nt_owner_section(owner), owner_plugin(s->m, owner),
			  g->name, s->m->atmosphere.plugin->desc->name,
			  env.altitude);
}

/* With a fixed-step integrator and a policy without guards (it is asked
 * once), every step is the first choice's: one that max_steps cannot
 * carry to max_time (or end_time), or that time cannot resolve there,
 * is refused before the flight; `where` then gets the place of
 * max_steps (its line, or [simulation]'s when it is not written), or
 * that of the policy's plugin line. */
static int check_step_count(const sim *s, char *where, size_t len,
			    nt_err *err)
{
	const nt_settings *st = &s->m->settings;
	if (s->st->has_error || s->n_guards[NT_OWNER_POLICY] > 0)
		return 0;
	double t_end = st->end_time > 0 ? fmin(st->end_time, st->max_time)
					: st->max_time;
	double h = s->choice.step, steps = t_end / h;
	const char *policy = s->m->policy.plugin->desc->name;
	if (t_end + h == t_end) { /* the policy's choice: its plugin's line */
		nt_config_where(&s->m->ini,
				nt_ini_get(&s->m->ini, "policy", "plugin", 0),
				where, len);
		return nt_err_set(err, "[policy] plugin '%s' chose a step of %g "
				  "s, below the resolution of time at %g s: the "
				  "flight could not get there", policy, h,
				  t_end);
	}
	if (!(steps > (double)st->max_steps))
		return 0;
	nt_config_key_where(s->m->core_cfg[nt_core_section_index("simulation")],
			    "max_steps", where, len);
	return nt_err_set(err, "[simulation] max_steps = %lu: the [policy] "
			  "plugin '%s' chose a step of %g s, and %g s of flight "
			  "(%s) would take %.3g steps; take a larger step, or "
			  "raise max_steps", st->max_steps, policy, h, t_end,
			  st->end_time > 0 && st->end_time < st->max_time
				  ? "end_time" : "max_time",
			  steps);
}

/* A varying body ([mass] other than constant): the heat load it reads,
 * formulations that can fly it, and its properties where it starts. */
static int check_body(sim *s, nt_err *err)
{
	const nt_model *m = s->m;
	if (!sim_body_varies(s))
		return 0;
	const char *name = m->mass.plugin->desc->name;
	if ((s->ph.mass_ops->flags & NT_MASS_USES_HEAT) &&
	    !(m->settings.nose_radius > 0))
		return nt_err_set(err, "[mass] plugin '%s' reads the heat load: "
				  "give [vehicle] nose_radius (the heating "
				  "rate needs it)", name);
	for (size_t i = 0; i < m->n_forms; i++) {
		const nt_formulation_slot *f = &m->forms[i];
		if (!NT_FORMULATION_HAS_BODY(f->ops) &&
		    !(NT_FORMULATION_FLAGS(f->ops) & NT_FORMULATION_NO_INERTIA))
			return nt_err_set(err, "[formulation.%s]: plugin '%s' "
					  "cannot fly a body whose inertia "
					  "varies ([mass] plugin '%s'): it has "
					  "no enter_body and to_canonical_body "
					  "(plugin ABI 1.6), and does not say "
					  "that its calls never read the "
					  "inertia (NT_FORMULATION_NO_INERTIA)",
					  f->name,
					  f->slot.plugin->desc->name, name);
	}
	nt_body b;
	return nt_body_eval(&s->ph, 0, 0, &b, err) ? NT_EINVAL : 0;
}

int nt_simulate_check(nt_model *m, nt_err *err)
{
	nt_result res = { 0 };
	/* on the stack (5.7 kB, of which the head is zeroed): a campaign
	 * checks before every run */
	sim scratch, *s = &scratch;
	sim_clear(s);
	s->m = m, s->res = &res;
	/* What a flight does first, without entering a formulation (whether
	 * one can represent the initial state is the flight's to find; its
	 * layout is checked here as entering it checks it). */
	nt_canonical c0;
	nt_initial_state(&m->settings, &c0);
	int rc = setup_physics(s);
	if (rc == 0)
		rc = check_body(s, &s->err);
	if (rc == 0)
		rc = check_guard_quantities(s);
	/* each formulation's layout, as entering it checks it */
	for (size_t i = 0; rc == 0 && i < m->n_forms; i++) {
		nt_state_layout layout;
		rc = sim_layout_of(&m->forms[i], &layout, &s->err);
	}
	if (rc == 0)
		rc = sim_initial_sides(s, &c0);
	const nt_policy_ops *ops = m->policy.plugin->desc->ops;
	if (rc == 0 &&
	    (rc = ops->choose(m->policy.inst, 0, s->side[NT_OWNER_POLICY],
			      &s->choice, &s->err))) {
		nt_err_no_message(&s->err, "choose", rc);
		nt_err_wrap(&s->err, "policy '%s'", m->policy.plugin->desc->name);
	}
	s->st = m->settings.integrator;
	char where[600]; /* the file, or a line of it */
	snprintf(where, sizeof where, "%s", m->ini.file);
	if (rc == 0 && !choice_wrong(&s->choice))
		rc = check_step_count(s, where, sizeof where, &s->err);
	if (rc) {
		*err = s->err;
		nt_err_wrap(err, "%s: before the flight", where);
	}
	nt_result_free(&res);
	return rc ? NT_EINVAL : 0;
}

void nt_result_free(nt_result *res)
{
	if (!res) /* as every free function of the library */
		return;
	free(res->events);
	*res = (nt_result){ 0 };
}
