/* events.c - the guards of a flight: their sides, their crossings in a
 * step, each located to its tolerance so that no step straddles one, and
 * the events taken where they are reached (see sim.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "error.h"
#include "nutate/rotation.h"
#include "sim.h"
#include "text.h"

void sim_guard_tables(sim *s)
{
	for (int o = 0; o < NT_OWNERS; o++) {
		s->guards[o] = s->m->guards[o].guards;
		s->n_guards[o] = s->m->guards[o].n;
	}
	const nt_settings *st = &s->m->settings;
	s->core[CORE_GROUND] = (nt_guard){ NT_Q_ALTITUDE, st->stop_altitude,
				"impact" };
	s->core[CORE_END] = (nt_guard){ NT_Q_TIME, st->end_time, "end" };
	s->guards[OWNER_CORE] = s->core;
	s->n_guards[OWNER_CORE] = st->end_time > 0 ? 2 : 1;
	s->guard_needs = 0;
	s->guard_owners = 0;
	s->n_others = 0;
	for (int o = 0; o < ALL_OWNERS; o++) {
		s->guard_owners |= s->n_guards[o] ? 1u << o : 0;
		/* unknown (0) until sim_initial_sides: a mass plugin reads its
		 * sides when the body is checked, before the flight */
		memset(s->side[o], 0, s->n_guards[o] * sizeof s->side[o][0]);
		memset(s->in_band[o], 0, sizeof s->in_band[o]);
		for (size_t i = 0; i < s->n_guards[o]; i++) {
			nt_quantity q = s->guards[o][i].quantity;
			if (q != NT_Q_ALTITUDE)
				s->others[s->n_others++] = (sim_guard_ref){
					(unsigned char)o, (unsigned char)i };
			s->guard_needs |= q == NT_Q_SPEED ? NT_NEED_SPEED
					: q == NT_Q_DYNAMIC_PRESSURE ||
							  q == NT_Q_MACH
						  ? NT_NEED_AIR
						  : 0u;
		}
	}
}

/* What the guards read of state y at time t: only the quantities the
 * declared guards need (see guard_needs). */
int sim_environment(sim *s, double t, const double *y, nt_canonical *c,
		       nt_environment *env)
{
	nt_body b;
	int rc = sim_to_canonical(s, t, y, c, &b);
	if (rc == 0)
		rc = nt_environment_guards(&s->ph, t, c, s->guard_needs, env,
					   &s->err);
	env->heat_load = sim_heat_load(s, y);
	return rc;
}

/* The whole environment of state y, for trajectory rows and messages. */
int sim_full_environment(sim *s, double t, const double *y,
			    nt_canonical *c, nt_environment *env,
			    nt_vehicle *body)
{
	nt_body b;
	int rc = sim_to_canonical(s, t, y, c, &b);
	*body = sim_body_varies(s) && rc == 0 ? b.v : s->m->settings.vehicle;
	if (rc == 0)
		rc = nt_environment_eval(&s->ph, t, c, env, &s->err);
	env->heat_load = sim_heat_load(s, y);
	return rc;
}

/* guard_value of a guard on any quantity but the altitude: the
 * quantity's value, computed from env. */
static int quantity_guard_value(sim *s, const nt_guard *g, double t,
				const nt_environment *env, double *out)
{
	double v = 0;
	if (nt_quantity_value(g->quantity, t, env, &v, &s->err)) {
		nt_err_wrap(&s->err, "guard '%s'", g->name);
		return NT_EINVAL;
	}
	*out = v - g->threshold;
	return 0;
}

/* The value of guard g (its quantity less its threshold) in env, at
 * time t.  Inline where every step reads it: most guards are
 * altitudes. */
static inline int guard_value(sim *s, const nt_guard *g, double t,
			      const nt_environment *env, double *out)
{
	if (g->quantity == NT_Q_ALTITUDE) {
		*out = env->altitude - g->threshold;
		return 0;
	}
	return quantity_guard_value(s, g, t, env, out);
}

/* The state at s->t + *x inside the step of h just taken: interpolated
 * when the method has dense output (no evaluations), else by stepping
 * again from the start (which may halve *x after recoverable errors). */
static int state_inside(sim *s, double *x, double h, double *y_out)
{
	if (s->st->has_dense)
		return s->st->dense(s->work, &s->sys, *x / h, y_out);
	return sim_attempt(s, x, y_out, NULL);
}

/* One end of a bracket of a guard's root: the step x from s->t, the
 * guard's value there and its rate (NAN when unknown). */
typedef struct bracket_end {
	double x, g, rate;
} bracket_end;

/* The rate of an altitude guard is the radial speed (exact on a sphere,
 * a good approximation on any planet: it only steers the root finder);
 * other quantities have none here. */
static double guard_rate(const nt_guard *g, const nt_canonical *c)
{
	if (g->quantity != NT_Q_ALTITUDE)
		return NAN;
	double r = nt_norm3(c->P);
	return (c->P[0] * c->V[0] + c->P[1] * c->V[1] + c->P[2] * c->V[2]) / r;
}

/* Guard g at s->t + *x inside the step of h just taken, the state there
 * into y_out and what the guards read of it into c and env (*x may
 * shrink, see state_inside). */
static int guard_inside(sim *s, const nt_guard *g, double *x, double h,
			double *y_out, nt_canonical *c, nt_environment *env,
			bracket_end *out)
{
	int rc = state_inside(s, x, h, y_out);
	if (rc == 0)
		rc = sim_environment(s, s->t + *x, y_out, c, env);
	if (rc == 0)
		rc = guard_value(s, g, s->t + *x, env, &out->g);
	out->x = *x;
	out->rate = rc ? NAN : guard_rate(g, c);
	return rc;
}

/* A root of the cubic Hermite interpolant of the guard between the ends
 * of a bracket (by bisection on the cubic: no evaluations), or NAN when
 * a rate is unknown.  For an altitude it is accurate to O(h^4). */
static double hermite_root(const bracket_end *a, const bracket_end *b)
{
	double d = b->x - a->x, lo = 0, hi = 1;
	if (!isfinite(a->rate) || !isfinite(b->rate) || (a->g > 0) == (b->g > 0))
		return NAN;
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

static int strictly_inside(double x, double a, double b)
{
	return x > fmin(a, b) && x < fmax(a, b);
}

/* The step h* in (0, b.x] at which guard g reaches zero, and the state
 * there into y_star.  Each trial state is one inside the step of h_full
 * just taken (see state_inside), so with re-stepping methods every trial
 * costs a step: when the guard's rate is known, the first trial is the
 * Hermite root and the next ones Newton steps (usually one or two trials
 * in all); otherwise, and whenever those leave the bracket, the Illinois
 * variant of regula falsi keeps the bracket shrinking.  side is the side
 * the guard is on at the start. */
static int locate(sim *s, const nt_guard *g, int side, bracket_end a,
		  bracket_end b, double h_full, double *h_star, double *y_star,
		  nt_canonical *c_star, nt_environment *e_star)
{
	double tol = sim_tolerance(s, g), a_weight = 1;
	if (g->quantity == NT_Q_TIME) {
		*h_star = g->threshold - s->t;
		int rc = state_inside(s, h_star, h_full, y_star);
		return rc ? rc : sim_environment(s, s->t + *h_star, y_star,
						 c_star, e_star);
	}
	if (!(side * a.g > 0))
		a.g = side * tol / 2; /* it just left the threshold */
	double x = hermite_root(&a, &b), y_tmp[MAX_DIM];
	for (int it = 0; it < MAX_LOCATE; it++) {
		if (sim_stopped(s))
			return NT_STOPPED;
		if (!strictly_inside(x, a.x, b.x))
			x = b.x - b.g * (b.x - a.x) / (b.g - a_weight * a.g);
		if (!strictly_inside(x, a.x, b.x))
			x = (a.x + b.x) / 2;
		bracket_end t;
		int rc = guard_inside(s, g, &x, h_full, y_tmp, c_star, e_star,
				      &t);
		if (rc)
			return rc;
		if (fabs(t.g) <= tol) {
			*h_star = x;
			memcpy(y_star, y_tmp, sim_dim(s) * sizeof *y_star);
			return 0;
		}
		if ((t.g > 0) == (b.g > 0))
			a_weight /= 2; /* Illinois: b moves, a stays */
		else
			a = b, a_weight = 1;
		b = t;
		x = t.x - t.g / t.rate; /* NAN without a rate */
	}
	static const char *const unit[] = { "", " s", " m", " m/s", " Pa",
					    "", " J/m^2" };
	size_t q = (size_t)g->quantity;
	return nt_err_set(&s->err, "could not locate event '%s' to %g%s in %d "
			  "iterations", g->name, tol,
			  q < sizeof unit / sizeof *unit ? unit[q] : "",
			  MAX_LOCATE);
}

int sim_side_of(double g)
{
	return g >= 0 ? 1 : -1;
}

/* The altitudes between which every guard on the altitude stays on its
 * side and outside its tolerance, so that a step's end inside them
 * crosses or reaches none (sim.h: altitude_low, altitude_high): above
 * the highest threshold below (plus its tolerance), below the lowest
 * above.  The margin of 1e-9 of the threshold keeps the shortcut on the
 * safe side of the exact test's rounding (crossings), which the few
 * steps ending in it, or outside, still make; an unknown side (0)
 * leaves no window at all. */
static void altitude_window(sim *s)
{
	double low = -INFINITY, high = INFINITY;
	for (int o = 0; o < ALL_OWNERS; o++)
		for (size_t i = 0; i < s->n_guards[o]; i++) {
			const nt_guard *g = &s->guards[o][i];
			if (g->quantity != NT_Q_ALTITUDE)
				continue;
			double a = g->threshold;
			double reach = sim_tolerance(s, g) + 1e-9 * (fabs(a) + 1);
			if (s->side[o][i] > 0)
				low = fmax(low, a + reach);
			else if (s->side[o][i] < 0)
				high = fmin(high, a - reach);
			else
				low = INFINITY;
		}
	s->altitude_low = low;
	s->altitude_high = high;
}

/* Whether guard g (of side `side`, in_band as s->in_band) at value v is
 * crossed or reached.  Within its tolerance of the threshold it is
 * reached, unless it was taken there and has not left the band since: a
 * tolerance wider than a step's change (event_tolerance = 1000 ft at
 * 800 ft a step) would otherwise take one crossing at every step inside
 * the band, flipping the side back and forth. */
static inline int crossed_or_reached(const sim *s, const nt_guard *g,
				     int side, int in_band, double v)
{
	int inside = fabs(v) <= sim_tolerance(s, g);
	if (inside)
		return !in_band;
	return sim_side_of(v) != side;
}

/* Whether guard i of owner o is crossed or reached in env at time t. */
static inline int test_guard(sim *s, int o, size_t i, double t,
			     const nt_environment *env, int *crossed)
{
	const nt_guard *g = &s->guards[o][i];
	double v = 0;
	int rc = guard_value(s, g, t, env, &v);
	*crossed = rc == 0 && crossed_or_reached(s, g, s->side[o][i],
						 s->in_band[o][i], v);
	if (rc == 0 && fabs(v) > sim_tolerance(s, g))
		s->in_band[o][i] = 0; /* out of the band it was taken in */
	return rc;
}

/* Which guards the step of h into y_new crosses (or reaches); inside
 * the altitude window (altitude_window) only those on other quantities,
 * the rest not crossed.  (The event loop does not call it for a step's
 * end that sim_crosses_nothing settles.) */
static int crossings(sim *s, double h, const nt_canonical *c_new,
		     int crossed[ALL_OWNERS][MAX_GUARDS], int *any,
		     nt_environment *env)
{
	*any = 0;
	int rc = nt_environment_guards(&s->ph, s->t + h, c_new, s->guard_needs,
				       env, &s->err);
	env->heat_load = sim_heat_load(s, s->y_new);
	if (rc == 0 && sim_in_altitude_window(s, env->altitude)) {
		for (size_t k = 0; rc == 0 && k < s->n_others; k++) {
			int o = s->others[k].owner, i = s->others[k].index;
			rc = test_guard(s, o, (size_t)i, s->t + h, env,
					&crossed[o][i]);
			*any |= crossed[o][i];
		}
		for (int o = 0; *any && o < ALL_OWNERS; o++)
			for (size_t i = 0; i < s->n_guards[o]; i++)
				if (s->guards[o][i].quantity == NT_Q_ALTITUDE)
					crossed[o][i] = 0;
		return rc;
	}
	/* the owners with guards only (most have none), in owner order */
	for (unsigned m = s->guard_owners; rc == 0 && m; m &= m - 1) {
		int o = __builtin_ctz(m);
		for (size_t i = 0; rc == 0 && i < s->n_guards[o]; i++) {
			rc = test_guard(s, o, i, s->t + h, env, &crossed[o][i]);
			*any |= crossed[o][i];
		}
	}
	return rc;
}

/* Shorten the step of *h (state y_new) to the earliest crossing.  The
 * crossed guards are located one after the other, each inside what is
 * left of the step: a guard that the earliest crossing so far has not
 * reached yet crosses in a later step, one within its tolerance there is
 * reached at the same instant (e.g. a band edge on the turbulence
 * boundary), and neither needs locating. */
static int earliest(sim *s, double *h, nt_canonical *c_end,
		    int crossed[ALL_OWNERS][MAX_GUARDS], nt_environment *e_end)
{
	double h_full = *h;
	nt_canonical c0, c1 = *c_end; /* c1, e1: of y_new as it is shortened */
	nt_environment e0, e1 = *e_end;
	int rc = sim_environment(s, s->t, s->y, &c0, &e0);
	for (int o = 0; rc == 0 && o < ALL_OWNERS; o++)
		for (size_t i = 0; rc == 0 && i < s->n_guards[o]; i++) {
			const nt_guard *g = &s->guards[o][i];
			double g0, g1, hs;
			if (!crossed[o][i] ||
			    (rc = guard_value(s, g, s->t + *h, &e1, &g1)) ||
			    fabs(g1) <= sim_tolerance(s, g) ||
			    sim_side_of(g1) == s->side[o][i])
				continue;
			if ((rc = guard_value(s, g, s->t, &e0, &g0)))
				continue;
			bracket_end a = { 0, g0, guard_rate(g, &c0) };
			bracket_end b = { *h, g1, guard_rate(g, &c1) };
			/* the located state's c1 and e1 are the trial's */
			rc = locate(s, g, s->side[o][i], a, b, h_full, &hs,
				    s->y_new, &c1, &e1);
			if (rc == 0)
				*h = hs;
		}
	if (rc == 0)
		*e_end = e1, *c_end = c1;
	return rc;
}

/* Which guards the step of h into y_new crosses; the earliest crossing
 * time becomes *h (and y_new the state there). */
int sim_find_events(sim *s, double *h, nt_canonical *c_new,
		    int crossed[ALL_OWNERS][MAX_GUARDS], int *any,
		    nt_environment *env_end)
{
	int rc = crossings(s, *h, c_new, crossed, any, env_end);
	if (rc || !*any)
		return rc;
	if (s->st->prepare_dense &&
	    (rc = s->st->prepare_dense(s->work, &s->sys, s->t)))
		return rc;
	return earliest(s, h, c_new, crossed, env_end);
}


/* Whether flipping a guard of owner o changes what a record of the same
 * state holds: the atmosphere's, the aero's and the mass plugin's
 * regimes do (the air, the loads, the body), the policy's and the
 * core's do not. */
static int changes_records(int o)
{
	return o == NT_OWNER_ATMOSPHERE || o == NT_OWNER_AERO ||
	       o == NT_OWNER_MASS;
}

/* Flip the sides of the guards reached at the current state and record
 * them; *done is set when the ground or end_time was reached. */
int sim_take_events(sim *s, int crossed[ALL_OWNERS][MAX_GUARDS],
		       const nt_environment *env, int *done,
		       int *policy_changed)
{
	int rc = 0;
	/* every event here is at the current state: its record is made
	 * once, and made again only after a regime it reads changed */
	nt_event_record ev;
	int have_record = 0;
	for (int o = 0; rc == 0 && o < ALL_OWNERS; o++)
		for (size_t i = 0; rc == 0 && i < s->n_guards[o]; i++) {
			const nt_guard *g = &s->guards[o][i];
			double v = 0;
			if (!crossed[o][i] ||
			    (rc = guard_value(s, g, s->t, env, &v)))
				continue;
			if (!crossed_or_reached(s, g, s->side[o][i],
						s->in_band[o][i], v))
				continue; /* crosses later, in another step */
			s->side[o][i] = -s->side[o][i];
			s->in_band[o][i] = fabs(v) <= sim_tolerance(s, g);
			/* the regime changed, and with it the derivative and
			 * the loads (the canonical image stays: the body does
			 * not vary, or it was not kept) */
			s->have_dydt = 0;
			sim_forget_loads(s);
			have_record &= !changes_records(o);
			int ground = o == OWNER_CORE && i == CORE_GROUND;
			*done |= o == OWNER_CORE;
			*policy_changed |= o == NT_OWNER_POLICY;
			if (!ground && s->obs && s->obs->skips_events)
				continue; /* taken, not recorded */
			if (have_record)
				nt_text_copy(ev.name, sizeof ev.name, g->name);
			else
				rc = sim_record(s, s->y, &ev, g->name);
			have_record = rc == 0;
			if (rc == 0 && ground) {
				s->res->impact = ev;
				s->res->impacted = 1;
			} else if (rc == 0 && sim_add_event(s->res, &ev))
				rc = nt_err_set(&s->err, "out of memory");
			if (rc == 0)
				rc = sim_emit_row(s, &ev);
		}
	altitude_window(s);
	return rc;
}

int sim_initial_sides(sim *s, const nt_canonical *c)
{
	nt_environment env; /* what the guards read, as at every step */
	int rc = nt_environment_guards(&s->ph, 0, c, s->guard_needs, &env,
				       &s->err);
	env.heat_load = 0; /* the flight starts cold */
	for (int o = 0; rc == 0 && o < ALL_OWNERS; o++)
		for (size_t i = 0; rc == 0 && i < s->n_guards[o]; i++) {
			double v = 0;
			rc = guard_value(s, &s->guards[o][i], 0, &env, &v);
			s->side[o][i] = sim_side_of(v);
		}
	altitude_window(s);
	if (rc == 0 && s->side[OWNER_CORE][0] < 0)
		rc = nt_err_set(&s->err, "the initial altitude %.3f m is below "
				"the stop altitude", env.altitude);
	return rc;
}
