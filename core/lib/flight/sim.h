/* sim.h - the state of one flight, shared by the event loop
 * (simulation.c) and the event location (events.c): the library's own,
 * never installed. */
#ifndef NUTATE_SIM_H
#define NUTATE_SIM_H

#include <math.h>
#include <signal.h>
#include <stddef.h>
#include <string.h>

#include "control.h"
#include "integrator.h"
#include "simulation.h"

#define MAX_DIM 65 /* a formulation's 64 states at most, and the heat load */
#define MAX_GUARDS 64
#define MAX_LOCATE 100     /* iterations of the event root finder */
#define NT_UNSTABLE (-1000) /* internal: the state went non-finite */
#define NT_STOPPED (-1001)  /* internal: the stop flag was seen */

/* The core's own guards: the ground, and end_time when one is given. */
enum { OWNER_CORE = NT_OWNERS, ALL_OWNERS = NT_OWNERS + 1 };
enum { CORE_GROUND = 0, CORE_END = 1 };

/* A guard by its owner and its index among the owner's guards. */
typedef struct sim_guard_ref {
	unsigned char owner, index;
} sim_guard_ref;

typedef struct sim {
	nt_model *m;
	nt_physics ph;
	nt_result *res;
	const nt_observer *obs;
	nt_guard core[2];
	const nt_guard *guards[ALL_OWNERS];
	size_t n_guards[ALL_OWNERS];
	nt_formulation_slot *form; /* the formulation flying (sim_active) */
	nt_choice choice;
	double t, h;
	const nt_stepper_type *st;
	double *work;
	nt_system sys;
	/* The next step: the policy's fixed step, or the error control's
	 * trial (st->has_error); the absolute tolerances and the last step's
	 * error estimate are below. */
	nt_control ctl;
	double h_next, err_prev; /* err_prev: of the last accepted step */
	int have_dydt; /* dydt below is f(t, y) */
	int have_view; /* c_here below: VIEW_* */
	int have_keep, reuses_canonical;
	int have_loads; /* loads_here below */
	/* Whether sim_rhs tests each derivative: not when the method's stage
	 * states and step's end, each tested, carry every derivative it
	 * evaluates (st->stages_carry_derivatives); on for the replay that
	 * names a non-finite one (simulation.c, unstable_why). */
	int tests_derivatives;
	/* Whether split_flow tests the state a free flow gave: not in a step
	 * whose flows all start from its start (strang: st->flows_from_start),
	 * whose rates at the predicted end (canonical_of) or whose end test
	 * it in the same step; on for the replay that names it (simulation.c,
	 * unstable_why), for a method whose flows start from earlier flows'
	 * ends (yoshida), and for the other methods (which have no flows). */
	int tests_flows;
	/* The formulation flying has a state that is the canonical one
	 * (ABI 1.8, asked when it is entered): its evaluations are
	 * sim_canonical_rhs, which read y as it. */
	int canonical_state;
	/* The rates beyond P', V' and the moment that the formulation
	 * flying reads (NT_RATE_*, ABI 1.9, asked when it is entered): the
	 * only ones sim_rhs has computed. */
	unsigned rates_read;
	/* Where the formulation flying holds canonical numbers as they are
	 * (ABI 1.10, asked when it is entered, offsets checked): with
	 * layout_view a step's end is checked on them (sim_layout_view)
	 * and its whole image mapped only when something reads it (a
	 * constant body, a method that does not start its next step with
	 * an evaluation there). */
	nt_state_layout layout;
	int layout_view;
	/* The layout's omega_of_H, a constant body: the core maps the
	 * state to canonical itself (evaluation.c, mapped_by_core). */
	int maps_itself;
	/* The layout's plain_kick: where the splitting methods kick V, H
	 * and the heat load themselves; split.kicked points here then, and
	 * is NULL for a kick of the formulation's. */
	size_t kicked[3];
	/* |I^-1| (Frobenius, >= the largest 1/I) of the constant body, for
	 * the bound |omega| <= |I^-1| |H| (sim_layout_view). */
	double inertia_inv_norm;
	/* The layout's P, V, q and H are the formulation's whole state, so
	 * that their squares and P's sum test it all (sim_layout_view). */
	int layout_is_state;
	/* The divergence limits on |q|^2, |V|^2 and |H|^2 that
	 * sim_layout_view holds a step's end to, each a little inside the
	 * limit it stands for (simulation.c, within_limits). */
	double q_within2, v_within2, h_within2;
	/* The splitting methods' view of the problem (st->splitting). */
	nt_split split;
	nt_free_env free_env;
	nt_err err; /* why the last evaluation failed; empty until then
		       (simulation.c, forget_failure) */
	double q0_norm, w_limit, v_limit; /* divergence limits */
	double next_output;
	double p0[3];
	int started; /* a formulation holds a state */
	unsigned guard_needs; /* NT_NEED_*: what the guards read */
	unsigned guard_owners; /* bit o: owner o has guards (sim_guard_tables) */
	/* The core's own states after the formulation's, integrated with
	 * them: with [vehicle] nose_radius, the heat load (J/m^2) at
	 * y[dim], its rate the heating rate (1 state, else 0).  Not in the
	 * error norm: it follows the control of the state it is read from. */
	size_t n_aux;
	/* Polled at every evaluation and every root-finding iteration, so
	 * that a long step or event location stops too. */
	const volatile sig_atomic_t *stop;

	/* The current state and a step's end: accept() swaps them. */
	double *y, *y_new;

	/* ---- From state_room on, every number is written before it is
	 * read (the state by the formulation's enter, the sides of the
	 * guards that exist by sim_guard_tables), so a flight does not zero
	 * them (sim_clear): 5 kB at every run of a campaign. ---- */
	double state_room[2][MAX_DIM]; /* y and y_new point here */
	/* The absolute tolerance of each component (fixed when a formulation
	 * is entered, see control.h) and the last step's error estimate. */
	double atol_i[MAX_DIM], y_err[MAX_DIM];
	/* f(t, y) at the current state, when known (FSAL methods reuse it);
	 * forgotten whenever the state or a regime changes other than by a
	 * whole accepted step. */
	double dydt[MAX_DIM];
	/* The side of each guard (+1: at or above its threshold). */
	int side[ALL_OWNERS][MAX_GUARDS];
	/* 1 for a guard taken within its tolerance of its threshold and not
	 * beyond the tolerance since: reaching the threshold again from
	 * inside that band is the same event, not another (events.c,
	 * crossed_or_reached). */
	unsigned char in_band[ALL_OWNERS][MAX_GUARDS];
	/* While the altitude stays strictly between these (m), no guard on
	 * the altitude is crossed or reached: a step's end compares them
	 * alone (see altitude_window in events.c). */
	double altitude_low, altitude_high;
	/* The guards on any other quantity, by owner and index: inside the
	 * window, the only ones a step's end tests. */
	sim_guard_ref others[ALL_OWNERS * MAX_GUARDS];
	size_t n_others;
	/* The canonical image of the current state, when known (have_view):
	 * a step's end computes it for its checks and guards (the last trial
	 * of a located event, for a step it shortened), and whatever maps
	 * the current state again reads it instead (an evaluation there, the
	 * event location's bracket, a record, a new formulation's entry).
	 * Only for a body that does not vary (the image does not depend on
	 * the regime then); forgotten when a formulation is entered.
	 * VIEW_PARTIAL: only the numbers the layout holds (P, V, q; omega
	 * NaN), as a step's end checked them; sim_to_canonical completes
	 * it when a record or an entry reads the state.
	 * keep_here: what the formulation keeps of it (have_keep), after a
	 * whole step of a method whose steps begin with an evaluation there
	 * (reuses_canonical: not the first-same-as-last ones, not the
	 * splittings), for the next step's first evaluation. */
	nt_canonical c_here;
	double keep_here[NT_FORMULATION_KEEP_MAX];
	/* The loads at the current state, when its record assembled them
	 * (have_loads: a constant body, nt_loads_of_record), at the
	 * canonical state loads_c: an evaluation at exactly that state at
	 * time t (the first of an RK4 step after a trajectory row) reads
	 * them instead of querying the atmosphere and the aero again.
	 * Forgotten with the state (and so with t), at a formulation's
	 * entry and at any guard's flip (the regimes the plugins read). */
	nt_loads loads_here;
	nt_canonical loads_c;
} sim;

/* What c_here holds (sim.have_view). */
enum { VIEW_NONE = 0, VIEW_FULL = 1, VIEW_PARTIAL = 2 };

/* A flight's sim before its setup: zero up to state_room (see there),
 * y and y_new pointing into it. */
static inline void sim_clear(sim *s)
{
	memset(s, 0, offsetof(sim, state_room));
	s->y = s->state_room[0];
	s->y_new = s->state_room[1];
}

/* ---- the loop's services (simulation.c) ---- */
/* Whether the stop flag is set. */
static inline int sim_stopped(const sim *s)
{
	return s->stop && *s->stop;
}
/* Whether (t, y) is the current state and its canonical image is known
 * (c_here). */
static inline int sim_in_view(const sim *s, double t, const double *y)
{
	return s->have_view == VIEW_FULL && y == s->y && t == s->t;
}
/* The formulation instance flying (read at every evaluation). */
static inline nt_formulation_slot *sim_active(const sim *s)
{
	return s->form;
}
/* NT_UNSTABLE with why in s->err. */
int sim_unstable(sim *s, const char *why);
/* A [mass] plugin makes the body vary (s->ph.mass set): every map of the
 * state to canonical reads the body at its time and heat load. */
static inline int sim_body_varies(const sim *s)
{
	return s->ph.mass != NULL;
}
/* The integrated states: the active formulation's and the core's (set
 * when a formulation is entered). */
static inline size_t sim_dim(const sim *s)
{
	return s->sys.dim;
}
/* One step of *h from (t, y), halving *h after recoverable errors. */
int sim_attempt(sim *s, double *h, double *y_out, double *y_err);
int sim_add_event(nt_result *res, const nt_event_record *ev);
/* The record of state y at s->t (full environment, aero loads). */
int sim_record(sim *s, const double *y, nt_event_record *ev, const char *name);
/* ev to the observer, if any. */
int sim_emit_row(sim *s, const nt_event_record *ev);

/* ---- the evaluations (evaluation.c) ---- */
/* y at time t of the active formulation to canonical, checked finite;
 * with a varying body, b is the body there (else untouched); with keep,
 * what the formulation keeps of y for its derivative (ABI 1.7). */
int sim_tested_canonical(sim *s, double t, const double *y, nt_canonical *c,
			 nt_body *b, double *keep);
/* With s->layout_view: whether the step's end y is finite and within
 * every divergence limit on the numbers the layout holds (the body rates
 * by the bound |I^-1| |H| alone, each limit with a margin for rounding);
 * then the numbers the layout holds into c (P, V, q; omega NaN) and 1.
 * 0: the whole image is needed, and the exact tests (sim_tested_canonical
 * and diverged). */
int sim_layout_view(const sim *s, const double *y, nt_canonical *c);
/* A call of the active formulation failed with rc: the message names
 * the formulation, its plugin and the call ("formulation 'frb' (plugin
 * 'free-rigid-body'): free_flow: ..."), or says the call left none.
 * Returns rc. */
int sim_formulation_failed(sim *s, const char *call, int rc);
/* The layout of formulation f (ABI 1.10) into l, its offsets checked
 * against f's state (an error naming f when one is past it). */
int sim_layout_of(const nt_formulation_slot *f, nt_state_layout *l,
		  nt_err *err);
/* The layout of formulation f checked and taken into s (ABI 1.10). */
int sim_take_layout(sim *s, const nt_formulation_slot *f);
/* What the entered formulation f promised of its state s->y, held to
 * its own calls once, at its entry: the numbers state_layout says it
 * holds as they are (and omega from H), the kick it says is plain, a
 * state it says is the canonical one.  An error naming f and the first
 * promise its calls break. */
int sim_check_promises(sim *s, const nt_formulation_slot *f);
/* sim_tested_canonical without keep; the known image when (t, y) is the
 * current state (see c_here). */
int sim_to_canonical(sim *s, double t, const double *y, nt_canonical *c,
		     nt_body *b);
/* The body of a varying-mass run at (t, y), into b. */
int sim_body_at(sim *s, double t, const double *y, nt_body *b);
/* The heat load of state y (J/m^2; 0 when the flight integrates none). */
double sim_heat_load(const sim *s, const double *y);
/* b when the body varies, else NULL (nt_rates_eval's constant body). */
const nt_body *sim_body(const sim *s, const nt_body *b);
/* dy/dt = f(t, y) for the integrators (nt_system's f, ctx the sim);
 * sim_canonical_rhs when the formulation's state is the canonical one
 * (s->canonical_state). */
int sim_rhs(void *ctx, double t, const double *y, double *dydt);
int sim_canonical_rhs(void *ctx, double t, const double *y, double *dydt);
/* s->sys.f for the formulation flying: sim_rhs or sim_canonical_rhs,
 * or while the current state's loads are known (have_loads) the same
 * with a first look at them; an evaluation that never can read them
 * pays no test for them. */
void sim_choose_rhs(sim *s);
/* The current state's loads are no longer its (sim.h, loads_here). */
static inline void sim_forget_loads(sim *s)
{
	if (s->have_loads) {
		s->have_loads = 0;
		sim_choose_rhs(s);
	}
}
/* The flight's problem split for a splitting method: s->split,
 * s->free_env and s->sys.split. */
void sim_split_problem(sim *s);

/* ---- guards and events (events.c) ---- */
void sim_guard_tables(sim *s);
/* How close to its threshold a guard counts as reached (inline: every
 * guard, after every step). */
static inline double sim_tolerance(const sim *s, const nt_guard *g)
{
	if (g->quantity == NT_Q_ALTITUDE)
		return s->m->settings.event_tolerance;
	if (g->quantity == NT_Q_TIME)
		return 1e-12 * fmax(fabs(g->threshold), 1);
	return 1e-10 * fmax(fabs(g->threshold), 1);
}
int sim_environment(sim *s, double t, const double *y, nt_canonical *c,
	nt_environment *env);
/* The whole environment of y at t, and its body into *body (the
 * constant one's when the body does not vary). */
int sim_full_environment(sim *s, double t, const double *y, nt_canonical *c,
	nt_environment *env, nt_vehicle *body);
int sim_side_of(double g);
/* Whether a step's end at this altitude lies inside the window, where
 * no guard on the altitude is crossed or reached (events.c,
 * altitude_window). */
static inline int sim_in_altitude_window(const sim *s, double altitude)
{
	return altitude > s->altitude_low && altitude < s->altitude_high;
}

/* Whether the step's end c_new crosses no guard, by the shortcut that
 * settles most steps: every guard on the altitude, on a sphere, and the
 * altitude inside their window (then sim_find_events is not needed).
 * Inline in the event loop, every step. */
static inline int sim_crosses_nothing(const sim *s, const nt_canonical *c_new)
{
	double altitude;
	return s->n_others == 0 && s->guard_needs == 0 &&
	       nt_guard_altitude(&s->ph, c_new->P, &altitude) &&
	       sim_in_altitude_window(s, altitude);
}

/* Which guards the step of *h into y_new (c_new: its canonical state)
 * crosses, the step shortened to the earliest crossing; what the guards
 * read at the step's end, shortened or not, into env_end, and its
 * canonical state into c_new. */
int sim_find_events(sim *s, double *h, nt_canonical *c_new,
	int crossed[ALL_OWNERS][MAX_GUARDS], int *any,
	nt_environment *env_end);
/* The crossed guards reached at the state just accepted, env what the
 * guards read there (sim_find_events' env_end). */
int sim_take_events(sim *s, int crossed[ALL_OWNERS][MAX_GUARDS],
	const nt_environment *env, int *done, int *policy_changed);
int sim_initial_sides(sim *s, const nt_canonical *c);

#endif
