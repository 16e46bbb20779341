/* evaluation.c - what the integrators evaluate (see sim.h): a state to
 * canonical form, the rates of the forces there, and the formulation's
 * derivative of them; and the same problem split for the splitting
 * methods (the loads, the kick, the free flow).  The event loop that
 * calls them is simulation.c. */
#include <math.h>
#include <stdio.h>
#include <stddef.h>
#include <string.h>

#include "earth.h"
#include "error.h"
#include "finite.h"
#include "nutate/rotation.h"
#include "sim.h"
#include "splitting.h"

/* A state that is the canonical one (ABI 1.8) is copied as nt_canonical
 * and its derivative from the head of nt_canonical_rates. */
_Static_assert(sizeof(nt_canonical) == NT_CANONICAL_DIM * sizeof(double) &&
		       offsetof(nt_canonical_rates, P) ==
			       offsetof(nt_canonical, P) &&
		       offsetof(nt_canonical_rates, V) ==
			       offsetof(nt_canonical, V) &&
		       offsetof(nt_canonical_rates, q) ==
			       offsetof(nt_canonical, q) &&
		       offsetof(nt_canonical_rates, omega) ==
			       offsetof(nt_canonical, omega),
	       "nt_canonical leads nt_canonical_rates, without padding");

/* 1 when every v[i] is finite, by one sum: a NaN or an infinity makes it
 * NaN or infinite, and then its product with 0 is not 0.  (A sum that
 * overflows, of values beyond about 1e307, counts as not finite: for a
 * state that is instability all the same.)  Half the cost of testing
 * each value, twice at every step. */
static inline __attribute__((always_inline)) int
sum_finite(const double *v, size_t n, double sum)
{
	double odd = 0; /* two sums: half the chain of dependent adds */
	size_t i = 0;
	for (; i + 2 <= n; i += 2) {
		sum += v[i];
		odd += v[i + 1];
	}
	if (i < n)
		sum += v[i];
	return (sum + odd) * 0 == 0;
}

/* sum_finite of a state of the flight (sim_dim), the common length of
 * 13 numbers (the canonical state's, most formulations') unrolled. */
static inline __attribute__((always_inline)) int
state_finite(const sim *s, const double *y)
{
	size_t n = sim_dim(s);
	return n == NT_CANONICAL_DIM ? sum_finite(y, NT_CANONICAL_DIM, 0)
				     : sum_finite(y, n, 0);
}

static inline int canonical_finite(const nt_canonical *c)
{
	double sum = c->P[0] + c->V[0] + c->omega[0];
	double odd = c->P[1] + c->V[1] + c->omega[1];
	sum += c->P[2] + c->V[2] + c->omega[2];
	return sum_finite(c->q, 4, sum + odd);
}

int sim_unstable(sim *s, const char *why)
{
	nt_err_set(&s->err, "%s", why);
	return NT_UNSTABLE;
}

int sim_formulation_failed(sim *s, const char *call, int rc)
{
	const nt_formulation_slot *f = sim_active(s);
	const char *plugin = f->slot.plugin->desc->name;
	if (!s->err.msg[0]) { /* "call() failed ... and no message" */
		nt_err_no_message(&s->err, call, rc);
		nt_err_wrap(&s->err, "formulation '%s' (plugin '%s')", f->name,
			    plugin);
	} else {
		nt_err_wrap(&s->err, "formulation '%s' (plugin '%s'): %s",
			    f->name, plugin, call);
	}
	return rc;
}

/* The numbers of a canonical state, in the order of its finiteness
 * sum. */
static const nt_number_field canonical_numbers[] = {
	{ "P", "m", offsetof(nt_canonical, P), 3, NULL },
	{ "V", "m/s", offsetof(nt_canonical, V), 3, NULL },
	{ "q", "", offsetof(nt_canonical, q), 4, NULL },
	{ "omega", "rad/s", offsetof(nt_canonical, omega), 3, NULL },
};

/* The canonical state c of the active formulation is not finite: which
 * number, off the path of a finite one. */
static int canonical_not_finite(sim *s, const nt_canonical *c)
{
	nt_number_refusal bad = { .why = NULL };
	char what[96] = "?"; /* not reached: the caller's sum failed */
	if (nt_number_refused(canonical_numbers,
			      sizeof canonical_numbers /
				      sizeof *canonical_numbers,
			      c, "too large: its numbers overflow when added",
			      &bad))
		nt_number_refusal_text(&bad, what, sizeof what);
	/* each finite, their sum not: say so */
	int overflow = bad.why && strcmp(bad.why, NT_NOT_FINITE) != 0;
	const nt_formulation_slot *f = sim_active(s);
	nt_err_set(&s->err, "formulation '%s' (plugin '%s'): non-finite "
		   "canonical state: %s%s%s", f->name,
		   f->slot.plugin->desc->name, what, overflow ? ", " : "",
		   overflow ? bad.why : "");
	return NT_UNSTABLE;
}

/* The derivative of formulation f is not finite: which number, by the
 * formulation's own name for it, and the rates it said it reads, whose
 * others the core left NaN (ABI 1.9).  Off the path of a finite one. */
static int derivative_not_finite(sim *s, const nt_formulation_slot *f,
				 const double *dydt)
{
	size_t i = 0;
	while (i < f->dim && isfinite(dydt[i]))
		i++;
	if (i == f->dim && s->n_aux && !isfinite(dydt[f->dim]))
		return sim_unstable(s, "non-finite derivative of the heat load");
	int overflow = i == f->dim; /* finite numbers, summed past 1e307 */
	if (overflow) /* the largest is named (the first of equals) */
		for (size_t j = i = 0; j < f->dim; j++)
			if (fabs(dydt[j]) > fabs(dydt[i]))
				i = j;
	const char *name = f->ops->state_name
				   ? f->ops->state_name(f->slot.inst, i)
				   : NULL;
	if (overflow) {
		nt_err_set(&s->err, "formulation '%s' (plugin '%s'): non-"
			   "finite derivative: its numbers sum past 1e307; "
			   "the largest is number %zu (%s) = %g", f->name,
			   f->slot.plugin->desc->name, i,
			   name ? name : "unnamed", dydt[i]);
		return NT_UNSTABLE;
	}
	char unread[64] = "";
	unsigned left = NT_RATES_ALL & ~s->rates_read;
	if (left)
		snprintf(unread, sizeof unread, "; its rates_read leaves%s%s%s "
			 "NaN", left & NT_RATE_H ? " H'" : "",
			 left & NT_RATE_OMEGA ? " omega'" : "",
			 left & NT_RATE_Q ? " q'" : "");
	nt_err_set(&s->err, "formulation '%s' (plugin '%s'): non-finite "
		   "derivative: number %zu (%s) is %g%s", f->name,
		   f->slot.plugin->desc->name, i, name ? name : "unnamed",
		   dydt[i], unread);
	return NT_UNSTABLE;
}

const nt_body *sim_body(const sim *s, const nt_body *b)
{
	return sim_body_varies(s) ? b : NULL;
}

double sim_heat_load(const sim *s, const double *y)
{
	return s->n_aux ? y[sim_active(s)->dim] : 0;
}

int sim_body_at(sim *s, double t, const double *y, nt_body *b)
{
	int rc = nt_body_eval(&s->ph, t, sim_heat_load(s, y), b, &s->err);
	return rc == NT_ERANGE ? NT_UNSTABLE : rc;
}

/* The canonical image of y by the layout (s->maps_itself): the numbers
 * the state holds and omega as the formulation's to_canonical computes
 * it, bit for bit (nt_omega_of_momentum, ABI 1.10), with T(q/|q|) into
 * T; tested as canonical_of tests it. */
static inline __attribute__((always_inline)) int
mapped_by_core(sim *s, const double *y, nt_canonical *c, double T[3][3])
{
	const nt_state_layout *l = &s->layout;
	memcpy(c->P, y + l->P, sizeof c->P);
	memcpy(c->V, y + l->V, sizeof c->V);
	memcpy(c->q, y + l->q, sizeof c->q);
	nt_omega_of_momentum(y + l->q, y + l->H,
			     NT_CMAT(s->m->settings.vehicle.inertia_inv), T,
			     c->omega);
	if (!canonical_finite(c))
		return canonical_not_finite(s, c);
	return 0;
}

/* The canonical image of y at t (with the body there, into b, when it
 * varies); with keep, by the formulation's to_canonical_keep, which
 * writes into keep what its derivative_kept reads of y.  y is not tested
 * here: see sim_to_canonical and sim_rhs. */
static int canonical_of(sim *s, double t, const double *y, nt_canonical *c,
			nt_body *b, double *keep)
{
	nt_formulation_slot *f = sim_active(s);
	const nt_formulation_ops *ops = f->ops;
	const nt_vehicle *body = NULL;
	int rc = 0;
	if (s->maps_itself && !keep) {
		double T[3][3];
		return mapped_by_core(s, y, c, T);
	}
	if (sim_body_varies(s)) {
		if ((rc = sim_body_at(s, t, y, b))) {
			nt_err_wrap(&s->err, "formulation '%s'", f->name);
			return rc;
		}
		body = &b->v;
	}
	int with_body = body && NT_FORMULATION_HAS_BODY(ops);
	if (keep)
		rc = ops->to_canonical_keep(f->slot.inst, y, body, c, keep,
					    &s->err);
	else if (with_body)
		rc = ops->to_canonical_body(f->slot.inst, y, body, c, &s->err);
	else
		rc = ops->to_canonical(f->slot.inst, y, c, &s->err);
	if (rc) /* who, and which of its calls */
		return sim_formulation_failed(s, keep ? "to_canonical_keep"
						 : with_body ? "to_canonical_body"
							     : "to_canonical",
					      rc);
	if (!canonical_finite(c))
		return canonical_not_finite(s, c);
	return 0;
}

int sim_tested_canonical(sim *s, double t, const double *y,
			    nt_canonical *c, nt_body *b, double *keep)
{
	if (!state_finite(s, y))
		return sim_unstable(s, "non-finite state");
	return canonical_of(s, t, y, c, b, keep);
}

/* An offset of n numbers in a state of dim: -1 (not held) or inside. */
static int offset_fits(int offset, size_t n, size_t dim)
{
	return offset == -1 || (offset >= 0 && (size_t)offset + n <= dim);
}

/* Whether the offsets of l (all held) lay P, V, q and H over the 13
 * numbers of a canonical-sized state, each number once. */
static int layout_covers(const nt_state_layout *l)
{
	const struct { int at, n; } run[] = { { l->P, 3 }, { l->V, 3 },
					      { l->q, 4 }, { l->H, 3 } };
	int seen[NT_CANONICAL_DIM] = { 0 };
	for (size_t r = 0; r < sizeof run / sizeof *run; r++)
		for (int i = 0; i < run[r].n; i++) {
			int k = run[r].at + i;
			if (k < 0 || k >= NT_CANONICAL_DIM || seen[k]++)
				return 0;
		}
	return 1;
}

int sim_layout_of(const nt_formulation_slot *f, nt_state_layout *l,
		  nt_err *err)
{
	nt_formulation_layout(f->ops, f->slot.inst, l);
	if (!offset_fits(l->P, 3, f->dim) || !offset_fits(l->V, 3, f->dim) ||
	    !offset_fits(l->q, 4, f->dim) || !offset_fits(l->H, 3, f->dim))
		return nt_err_set(err, "formulation '%s' (plugin '%s') lays "
				  "out its state (state_layout) past its %zu "
				  "numbers: P at %d, V at %d, q at %d, H at %d",
				  f->name, f->slot.plugin->desc->name, f->dim,
				  l->P, l->V, l->q, l->H);
	return 0;
}

int sim_take_layout(sim *s, const nt_formulation_slot *f)
{
	nt_state_layout *l = &s->layout;
	if (sim_layout_of(f, l, &s->err))
		return NT_EINVAL;
	int holds_all = l->P >= 0 && l->V >= 0 && l->q >= 0 && l->H >= 0;
	s->maps_itself = holds_all && l->omega_of_H && !sim_body_varies(s);
	s->split.kicked = NULL;
	if (l->plain_kick && l->V >= 0 && l->H >= 0) {
		_Static_assert(NT_SPLIT_RATES == 6, "V, H, then the heat load");
		s->kicked[0] = (size_t)l->V;
		s->kicked[1] = (size_t)l->H;
		s->kicked[2] = f->dim; /* the heat load, when flown */
		s->split.kicked = s->kicked;
	}
	s->layout_view = holds_all && !sim_body_varies(s) &&
			 !s->reuses_canonical && !s->canonical_state;
	s->layout_is_state = holds_all && f->dim == NT_CANONICAL_DIM &&
			     layout_covers(l);
	return 0;
}

/* Whether the n numbers at y equal those at c, bit for bit as the
 * promises of plugin.h say (-0 and 0 alike; no NaN here: the entered
 * state and its image are tested finite). */
static int same_numbers(const double *y, const double *c, int n)
{
	for (int i = 0; i < n; i++)
		if (!(y[i] == c[i]))
			return 0;
	return 1;
}

static int broken_promise(sim *s, const nt_formulation_slot *f,
			  const char *promise, const char *what)
{
	return nt_err_set(&s->err, "formulation '%s' (plugin '%s') says %s, "
			  "but its own %s gives other numbers for the state "
			  "it entered (checked when it is entered)", f->name,
			  f->slot.plugin->desc->name, promise, what);
}

/* The plain kick's promise: its kick of the entered state by a test
 * perturbation is the core's (V += tau a, H += tau M, nothing else). */
static int kick_kept(sim *s, const nt_formulation_slot *f)
{
	const nt_state_layout *l = &s->layout;
	nt_perturbation p = { { 1, -2, 3 }, { 0.5, -0.25, 2 } };
	double tau = 0.125, mine[MAX_DIM], core[MAX_DIM];
	memcpy(core, s->y, f->dim * sizeof *core);
	for (int i = 0; i < 3; i++) {
		core[l->V + i] += tau * p.accel[i];
		core[l->H + i] += tau * p.moment[i];
	}
	int rc = f->ops->kick(f->slot.inst, s->t, s->y, &p, tau, mine,
			      &s->err);
	if (rc) {
		sim_formulation_failed(s, "kick", rc);
		return -1;
	}
	return same_numbers(mine, core, (int)f->dim);
}

int sim_check_promises(sim *s, const nt_formulation_slot *f)
{
	const nt_state_layout *l = &s->layout;
	int held = l->P >= 0 || l->V >= 0 || l->q >= 0 || l->H >= 0;
	if (!held && !s->canonical_state)
		return 0;
	nt_canonical c;
	nt_body b;
	int by_core = s->maps_itself;
	s->maps_itself = 0; /* the formulation's own to_canonical */
	int rc = canonical_of(s, s->t, s->y, &c, &b, NULL);
	s->maps_itself = by_core;
	if (rc)
		return rc;
	const double *y = s->y;
	if (s->canonical_state &&
	    !same_numbers(y, &c.P[0], NT_CANONICAL_DIM))
		return broken_promise(s, f, "its state is the canonical one "
				      "(state_is_canonical)", "to_canonical");
	if ((l->P >= 0 && !same_numbers(y + l->P, c.P, 3)) ||
	    (l->V >= 0 && !same_numbers(y + l->V, c.V, 3)) ||
	    (l->q >= 0 && !same_numbers(y + l->q, c.q, 4)))
		return broken_promise(s, f, "where its state holds P, V and q "
				      "(state_layout)", "to_canonical");
	if (by_core) { /* omega from H, bit for bit (plugin.h) */
		double T[3][3], w[3];
		nt_omega_of_momentum(y + l->q, y + l->H,
				     NT_CMAT(s->m->settings.vehicle.inertia_inv),
				     T, w);
		if (!same_numbers(w, c.omega, 3))
			return broken_promise(s, f, "its omega is I^-1 T(q) H "
					      "(state_layout omega_of_H)",
					      "to_canonical");
	}
	int kept = s->st->splitting && s->split.kicked &&
				   NT_FORMULATION_HAS_SPLIT(f->ops)
			   ? kick_kept(s, f)
			   : 1;
	if (kept < 0)
		return NT_EFAIL;
	return kept ? 0 : broken_promise(s, f, "its kick is plain "
					 "(state_layout plain_kick)", "kick");
}

int sim_layout_view(const sim *s, const double *y, nt_canonical *c)
{
	const nt_state_layout *l = &s->layout;
	const double *P = y + l->P, *V = y + l->V, *q = y + l->q, *H = y + l->H;
	double qq = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
	double vv = nt_dot3(V, V), hh = nt_dot3(H, H);
	/* omega = I^-1 T(q/|q|) H, T a rotation: |omega| <= |I^-1| |H|.  A
	 * square within its bound is finite, and so are the numbers in it:
	 * with P and the heat load tested too, the whole state is, when the
	 * layout holds all of it; q = 0 has no image */
	if (!(qq > 0 && qq <= s->q_within2 && vv <= s->v_within2 &&
	      hh <= s->h_within2))
		return 0;
	if (s->layout_is_state
		    ? !sum_finite(y + NT_CANONICAL_DIM, s->n_aux,
				  P[0] + P[1] + P[2])
		    : !state_finite(s, y))
		return 0;
	memcpy(c->P, P, sizeof c->P);
	memcpy(c->V, V, sizeof c->V);
	memcpy(c->q, q, sizeof c->q);
	c->omega[0] = c->omega[1] = c->omega[2] = NAN; /* not computed */
	return 1;
}

int sim_to_canonical(sim *s, double t, const double *y, nt_canonical *c,
		     nt_body *b)
{
	if (s->have_view == VIEW_PARTIAL && y == s->y && t == s->t) {
		/* a step's end checked on its layout: its whole image now */
		int rc = sim_tested_canonical(s, t, y, &s->c_here, b, NULL);
		if (rc)
			return rc;
		s->have_view = VIEW_FULL;
	}
	if (sim_in_view(s, t, y)) { /* a constant body: b is not read */
		*c = s->c_here;
		return 0;
	}
	if (s->canonical_state && y == s->y && t == s->t &&
	    !sim_body_varies(s)) {
		/* the current state, tested when it was reached, is its own
		 * image (ABI 1.8), as sim_canonical_rhs reads it */
		memcpy(c, y, sizeof *c);
		return 0;
	}
	return sim_tested_canonical(s, t, y, c, b, NULL);
}

/* The canonical image of (t, y) for an evaluation, with its body and
 * the formulation's keep (when *keep is not NULL): the known image of
 * the current state when (t, y) is it (c_here, and keep_here when it
 * was kept; see sim.h: the body is then the vehicle's), else
 * canonical_of into the rooms *c, *b and *keep point to. */
static inline __attribute__((always_inline)) int
evaluation_canonical(sim *s, double t, const double *y, nt_canonical **c,
		     nt_body **b, double **keep)
{
	if (sim_in_view(s, t, y) && (!*keep || s->have_keep)) {
		*c = &s->c_here;
		if (*keep)
			*keep = s->keep_here;
		return 0;
	}
	return canonical_of(s, t, y, *c, *b, *keep);
}

/* Whether (t, c) is exactly the state whose loads its record assembled
 * (sim.h, loads_here). */
static inline int loads_known(const sim *s, double t, const nt_canonical *c)
{
	return t == s->t && memcmp(c, &s->loads_c, sizeof *c) == 0;
}

/* nt_rates_eval at (t, c) into r and env; with known, from the loads of
 * the current state's record when (t, c) is that state (the body is
 * then constant; env gets the heating rate alone, all the callers
 * read of it). */
static inline __attribute__((always_inline)) int
rates_at(sim *s, int known, double t, const nt_canonical *c,
	 const nt_body *b, unsigned rates, nt_canonical_rates *r,
	 nt_environment *env)
{
	if (known && loads_known(s, t, c)) {
		nt_rates_of_loads(&s->ph, c, rates, &s->loads_here, r);
		env->heating = s->loads_here.heating;
		return 0;
	}
	return nt_rates_eval(&s->ph, t, c, b, rates, r, env, &s->err);
}

/* rhs() failed with rc, in its own calls (which say why) or in the
 * formulation's derivative (or derivative_kept, with kept), which may
 * not have: off the path of every evaluation. */
__attribute__((cold, noinline)) static int
rhs_failed(sim *s, int kept, int rc)
{
	const char *call = kept ? "derivative_kept" : "derivative";
	if (rc < 0) /* a retry's message is the plugin's, wrapped if fatal */
		return sim_formulation_failed(s, call, rc);
	nt_err_no_message(&s->err, call, rc);
	return rc;
}

/* dy/dt = f(t, y) for the integrator: the one place forces meet the
 * formulation.  No side effects beyond the evaluation counter.  A
 * formulation with the 1.7 pair keeps what both its calls compute of y
 * (keep: computed in this evaluation, or by the step's end at the same
 * state, see evaluation_canonical).  The state an integrator evaluates
 * is a step's start (tested when it was accepted) plus multiples of
 * derivatives, so it is not tested again: a number that overflows in it
 * reaches the canonical state, or the derivative, or the step's end,
 * and each of them is tested.  The derivative is tested here unless
 * the method carries every one into a stage state or the step's end
 * (s->tests_derivatives, sim.h): then those tests find it, in the same
 * step, without a pass over it at each evaluation.  With known, while
 * the current state's record holds its loads (rhs_known), an evaluation
 * of that state reads them. */
static inline __attribute__((always_inline)) int
rhs(void *ctx, double t, const double *y, double *dydt, int known)
{
	sim *s = ctx;
	nt_formulation_slot *f = sim_active(s);
	nt_canonical c_room, *c = &c_room;
	nt_canonical_rates r;
	nt_environment env;
	nt_body b_room, *b = &b_room;
	double keep_room[NT_FORMULATION_KEEP_MAX];
	double *keep = f->keeps ? keep_room : NULL;
	if (sim_stopped(s))
		return NT_STOPPED;
	s->res->rhs_evaluations++;
	int rc = evaluation_canonical(s, t, y, &c, &b, &keep);
	if (rc == 0)
		rc = rates_at(s, known, t, c, sim_body(s, b), s->rates_read, &r,
			      &env);
	if (rc == 0)
		rc = keep ? f->ops->derivative_kept(f->slot.inst, t, y, c, &r,
						    keep, dydt, &s->err)
			  : f->ops->derivative(f->slot.inst, t, y, c, &r,
					       dydt, &s->err);
	if (s->n_aux)
		dydt[f->dim] = env.heating; /* the heat load's */
	if (rc == 0 && s->tests_derivatives && !state_finite(s, dydt))
		return derivative_not_finite(s, f, dydt);
	return rc ? rhs_failed(s, keep != NULL, rc) : 0;
}

int sim_rhs(void *ctx, double t, const double *y, double *dydt)
{
	return rhs(ctx, t, y, dydt, 0);
}

static int rhs_known(void *ctx, double t, const double *y, double *dydt)
{
	return rhs(ctx, t, y, dydt, 1);
}

/* sim_rhs for a formulation whose state is the canonical one (ABI 1.8,
 * s->canonical_state): y is read as the canonical state and the rates
 * the core computes are dy/dt, without the formulation's two calls.  The
 * integrator is given this one instead when such a formulation is
 * entered, so that sim_rhs carries no test for it. */
static inline __attribute__((always_inline)) int
canonical_rhs(void *ctx, double t, const double *y, double *dydt, int known)
{
	sim *s = ctx;
	nt_canonical c;
	nt_canonical_rates r;
	nt_environment env;
	nt_body b;
	if (sim_stopped(s))
		return NT_STOPPED;
	s->res->rhs_evaluations++;
	memcpy(&c, y, sizeof c); /* the layout: see the assertion above */
	int rc = sim_body_varies(s) ? sim_body_at(s, t, y, &b) : 0;
	if (rc == 0 && !canonical_finite(&c))
		rc = canonical_not_finite(s, &c);
	if (rc == 0)
		rc = rates_at(s, known, t, &c, sim_body(s, &b), NT_RATES_ALL,
			      &r, &env);
	if (rc)
		return rc;
	memcpy(dydt, &r, NT_CANONICAL_DIM * sizeof *dydt);
	if (s->n_aux)
		dydt[NT_CANONICAL_DIM] = env.heating; /* the heat load's */
	if (s->tests_derivatives && !state_finite(s, dydt))
		return sim_unstable(s, "non-finite derivative");
	return 0;
}

int sim_canonical_rhs(void *ctx, double t, const double *y, double *dydt)
{
	return canonical_rhs(ctx, t, y, dydt, 0);
}

static int canonical_rhs_known(void *ctx, double t, const double *y,
			       double *dydt)
{
	return canonical_rhs(ctx, t, y, dydt, 1);
}

void sim_choose_rhs(sim *s)
{
	if (s->canonical_state)
		s->sys.f = s->have_loads ? canonical_rhs_known
					 : sim_canonical_rhs;
	else
		s->sys.f = s->have_loads ? rhs_known : sim_rhs;
}

/* ---- the problem split for the splitting methods (splitting.c) ----
 * The free flow and the kick are the formulation's (ABI 1.1); the core
 * supplies the perturbation: the aerodynamic loads of one force assembly
 * (counted as one evaluation), as an acceleration and a moment, both in
 * inertial axes, so that a frozen moment stays fixed in space when the
 * body turns under it (the predictor of splitting.c applies the rates of
 * a step's start after its free flow). */
static int split_rates(void *ctx, double t, const double *y, double *b)
{
	sim *s = ctx;
	nt_canonical c_room, *c = &c_room;
	nt_environment env;
	nt_body body_room, *body = &body_room;
	double moment[3], iw[3], *no_keep = NULL;
	if (sim_stopped(s))
		return NT_STOPPED;
	s->res->rhs_evaluations++;
	/* y is a step's start (tested) or what a kick gave: not tested
	 * here, as a stage's state is not (see sim_rhs), but its canonical
	 * state is, and the rest of it with the step's end */
	double T_room[3][3], (*T)[3] = NULL; /* T(q/|q|), when mapped */
	int rc;
	if (s->maps_itself && !sim_in_view(s, t, y))
		rc = mapped_by_core(s, y, c, T = T_room);
	else
		rc = evaluation_canonical(s, t, y, &c, &body, &no_keep);
	if (rc == 0) /* the loads alone: the kicks need no rates */
		rc = nt_loads_eval(&s->ph, t, c, NT_CMAT(T), sim_body(s, body),
				   moment, iw, &env, &s->err);
	if (rc)
		return rc;
	double mass = sim_body_varies(s) ? body->v.mass
					  : s->m->settings.vehicle.mass;
	nt_mat_t_vec(NT_CMAT(env.T), env.aero.force, b);
	nt_mat_t_vec(NT_CMAT(env.T), moment, b + 3);
	for (int i = 0; i < 3; i++)
		b[i] /= mass;
	if (s->n_aux)
		b[NT_SPLIT_RATES] = env.heating; /* kicks the heat load */
	/* the six loads by a sum of known length, then the heating rate */
	int finite = sum_finite(b, NT_SPLIT_RATES, 0) &&
		     sum_finite(b + NT_SPLIT_RATES, s->n_aux, 0);
	return finite ? 0 : sim_unstable(s, "non-finite aerodynamic loads");
}

static int split_kick(void *ctx, double t, const double *y, const double *b,
		      double tau, double *y_out)
{
	sim *s = ctx;
	nt_formulation_slot *f = sim_active(s);
	nt_perturbation p;
	memcpy(p.accel, b, sizeof p.accel);
	memcpy(p.moment, b + 3, sizeof p.moment);
	int rc = f->ops->kick(f->slot.inst, t, y, &p, tau, y_out, &s->err);
	if (s->n_aux)
		y_out[f->dim] = y[f->dim] + tau * b[NT_SPLIT_RATES];
	/* y_out is tested where it is read: by the free flow, by the rates
	 * (canonical_of) or with the step's end, each in this step */
	return rc ? sim_formulation_failed(s, "kick", rc) : 0;
}

/* Whether what a plain kick changes of y is finite: the runs the
 * splitting methods kick (s->kicked: V, H, the heat load). */
static inline int kicked_finite(const sim *s, const double *y)
{
	const double *v = y + s->kicked[0], *m = y + s->kicked[1];
	double sum = (v[0] + v[1]) + (v[2] + m[0]) + (m[1] + m[2]);
	return sum_finite(y + s->kicked[2], s->n_aux, sum);
}

static int split_flow(void *ctx, double t, double h, const double *y,
		      double *y_out)
{
	sim *s = ctx;
	nt_formulation_slot *f = sim_active(s);
	nt_body b;
	/* y is a kick's: a flow is never given a non-finite state.  After a
	 * plain kick only the kicked numbers are new: the rest is the step's
	 * start or an earlier flow's end, both tested (tests_flows). */
	if (!(s->split.kicked ? kicked_finite(s, y) : state_finite(s, y)))
		return sim_unstable(s, "non-finite state after a kick");
	/* A varying body is held at its middle over the flow: time t + h/2
	 * and the heat load after the opening half kick (Q + h/2 q).  The
	 * adjoint step reads the same body, so the base step stays
	 * symmetric: strang of second order, yoshida of fourth. */
	int rc = sim_body_varies(s) ? sim_body_at(s, t + h / 2, y, &b) : 0;
	if (rc)
		return rc;
	s->free_env.body = sim_body_varies(s) ? &b.v : NULL;
	rc = f->ops->free_flow(f->slot.inst, t, h, y, y_out, &s->free_env,
			       &s->err);
	s->free_env.body = NULL;
	if (s->n_aux)
		y_out[f->dim] = y[f->dim]; /* heated in the kicks only */
	if (rc)
		return sim_formulation_failed(s, "free_flow", rc);
	if (s->tests_flows && !state_finite(s, y_out))
		return sim_unstable(s, "non-finite state after the free flow");
	return 0;
}

static void free_gravity(const nt_free_env *env, const double P[3],
			 double g[3])
{
	const sim *s = env->ctx;
	nt_gravity(&s->m->settings.planet, P, g);
}

void sim_split_problem(sim *s)
{
	s->split = (nt_split){ NT_SPLIT_RATES + s->n_aux, split_rates,
			       split_kick, split_flow, NULL };
	s->free_env = (nt_free_env){ sizeof s->free_env, s, free_gravity,
				     NULL };
	s->sys.split = &s->split;
}
