/* baseline.c - a combination's baseline: written from a run, read back as
 * a document validated against the tables of sections.c, and compared
 * with a run, quantity by quantity, within the manifest's tolerances
 * (see baseline.h and docs/regression.md). */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "baseline.h"
#include "nutate/rotation.h"

/* Events are shown and stored as NAME, NAME#2, ... */
static void event_label(const nt_batch_record *r, size_t i, char *buf,
			size_t len)
{
	int seen = 1;
	for (size_t k = 0; k < i; k++)
		seen += strcmp(r->events[k].name, r->events[i].name) == 0;
	if (seen == 1)
		snprintf(buf, len, "%s", r->events[i].name);
	else
		snprintf(buf, len, "%s#%d", r->events[i].name, seen);
}

static unsigned long record_count(const nt_batch_record *r, int q)
{
	switch (q) {
	case Q_RHS: return r->rhs_evaluations;
	case Q_STEPS: return r->steps;
	case Q_REJECTED: return r->rejected_steps;
	case Q_REREFERENCES: return r->rereferences;
	default: return r->switches;
	}
}

static const nutate_event *stop_state(const nt_batch_record *r)
{
	return r->impacted ? &r->impact : r->has_final ? &r->final : NULL;
}

/* ---- writing ---- */

static void write_state(FILE *f, const nt_batch_record *r)
{
	const nutate_event *s = stop_state(r);
	const double *P = s->state.P, *V = s->state.V, *w = s->state.omega;
	fprintf(f, "\n[%s]\n", r->impacted ? "impact" : "final");
	fprintf(f, "time = %.17g s\n", s->t);
	fprintf(f, "position = %.17g %.17g %.17g ft\n", P[0] / RG_FT,
		P[1] / RG_FT, P[2] / RG_FT);
	fprintf(f, "velocity = %.17g %.17g %.17g ft/s\n", V[0] / RG_FT,
		V[1] / RG_FT, V[2] / RG_FT);
	fprintf(f, "quaternion = %.17g %.17g %.17g %.17g\n", s->state.q[0],
		s->state.q[1], s->state.q[2], s->state.q[3]);
	fprintf(f, "body_rates = %.17g %.17g %.17g rad/s\n", w[0], w[1], w[2]);
	fprintf(f, "; altitude %.6g ft, downrange %.12g ft, speed %.12g ft/s, "
		"angle of attack %.9g deg\n", s->env.altitude / RG_FT,
		s->downrange / RG_FT, s->env.speed / RG_FT,
		s->env.alpha / RG_RAD_PER_DEG);
	for (size_t i = 0; i < r->n_events; i++) {
		char label[80], quoted[400];
		event_label(r, i, label, sizeof label);
		/* Guard names are plain words: quoting leaves them as they
		 * are, and keeps anything else one value. */
		nutate_quote_ini(quoted, sizeof quoted, label, strlen(label));
		fprintf(f, "\n[event.%zu]\nname = %s\ntime = %.17g s\n"
			"altitude = %.17g ft\n", i + 1, quoted,
			r->events[i].t, r->events[i].env.altitude / RG_FT);
	}
	fprintf(f, "\n[cost]\n");
	for (int q = Q_FIRST_COUNT; q < Q_N; q++)
		fprintf(f, "%s = %lu\n", rg_quantities[q].key,
			record_count(r, q));
}

/* s as the text of a ';' comment line: a line break (or any control
 * character) would end the comment and start a line of keys. */
static const char *comment_text(const char *s, char *buf, size_t len)
{
	size_t k = 0;
	for (; s[k] && k + 1 < len; k++)
		buf[k] = (unsigned char)s[k] < 0x20 || s[k] == 0x7f ? ' ' : s[k];
	buf[k] = '\0';
	return buf;
}

int rg_write_baseline(const char *path, const char *name,
		      const char *manifest, const nt_batch_record *r,
		      nutate_error *err)
{
	char *tmp = xprintf("%s.tmp", path);
	FILE *f = fopen(tmp, "w");
	if (!f) {
		nutate_error_set(err, "cannot write %s: %s", tmp,
				 strerror(errno));
		free(tmp);
		return -1;
	}
	const char *base = strrchr(manifest, '/');
	char text[640];
	fprintf(f, "; nutate regress baseline: %s\n",
		comment_text(name, text, sizeof text));
	fprintf(f, "; written by 'nutate regress %s --update'; compared "
		"within the tolerances of the manifest\n",
		comment_text(base ? base + 1 : manifest, text, sizeof text));
	fprintf(f, "[run]\nstatus = %s\n",
		r->outcome == NT_OUTCOME_UNSTABLE ? "unstable" : "completed");
	if (r->outcome == NT_OUTCOME_UNSTABLE)
		/* The message is for reading only (and kept within inih's
		 * line length). */
		fprintf(f, "; %.180s\n",
			comment_text(r->message, text, sizeof text));
	else
		write_state(f, r);
	int bad = ferror(f);
	bad |= fclose(f) != 0;
	if (bad || rename(tmp, path)) {
		nutate_error_set(err, "cannot write %s: %s", path,
				 strerror(errno));
		unlink(tmp);
		free(tmp);
		return -1;
	}
	free(tmp);
	return 0;
}

/* ---- reading ---- */

typedef struct bevent {
	char label[80];
	double t, h; /* s, ft */
} bevent;

typedef struct baseline {
	int unstable;
	int impacted; /* the state is [impact], else [final] */
	/* as written: s, ft, ft/s, -, rad/s */
	double t, P[3], V[3], q[4], w[3];
	bevent *ev;
	size_t n_ev;
	int has_count[N_COUNTS];
	double count[N_COUNTS];
} baseline;

/* N of [event.N] (1, 2, ...: digits, no leading zero), else 0. */
static size_t event_number(const char *section)
{
	const char *n = section + strlen("event.");
	if (*n < '1' || *n > '9' || n[strspn(n, "0123456789")] != '\0' ||
	    strlen(n) > 9)
		return 0;
	return (size_t)strtoul(n, NULL, 10);
}

/* Every section of a baseline known, and its keys those of its table. */
static int check_sections(const nutate_doc *d, nutate_error *err)
{
	for (size_t i = 0; i < nutate_doc_section_count(d); i++) {
		const char *s = nutate_doc_section_name(d, i);
		const nt_param *table = NULL;
		if (strcmp(s, "run") == 0)
			table = rg_run_params;
		else if (strcmp(s, "impact") == 0 || strcmp(s, "final") == 0)
			table = rg_state_params;
		else if (starts(s, "event.") && event_number(s) > 0)
			table = rg_event_params;
		else if (strcmp(s, "cost") == 0)
			table = rg_cost_params;
		else
			return nutate_error_set(
				err, "%s:%d: unknown section [%s] (a baseline "
				"has [run], [impact] or [final], [event.N] "
				"with N = 1, 2, ... and [cost])",
				nutate_doc_name(d),
				nutate_doc_section_line(d, i), s);
		if (nutate_doc_check(d, s, table, RG_BASELINE_OWNER, err))
			return NT_EINVAL;
	}
	return 0;
}

/* count numbers and a unit.  In the unit the baseline is written in
 * (`unit`) the numbers are kept as written, so that a run compares
 * identical with the baseline it wrote; any other unit of the same kind
 * (a hand-edited file) is converted. */
static int bl_get(const nutate_doc *d, const char *sec, const char *key,
		  const char *si, const char *unit, double scale, double *out,
		  size_t count, nutate_error *err)
{
	const char *value = nutate_doc_get(d, sec, key, 0);
	if (!value)
		return nutate_error_set(err, "%s: [%s] has no %s",
					nutate_doc_name(d), sec, key);
	const char *p = value;
	size_t k = 0;
	for (; k < count; k++) {
		char *end;
		errno = 0;
		out[k] = strtod(p, &end);
		if (end == p || errno || !isfinite(out[k]))
			break;
		p = end;
	}
	p += strspn(p, " \t");
	if (k == count && strcmp(p, unit) == 0)
		return 0;
	nutate_error e = { 0 };
	if (nutate_quantity_parse(value, si, out, count, NULL, &e)) {
		char where[600];
		return nutate_error_set(err, "%s: [%s] %s = '%s': %s",
					nutate_doc_where(d, sec, key, where,
							 sizeof where),
					sec, key, value, e.msg);
	}
	for (k = 0; k < count; k++)
		out[k] /= scale;
	return 0;
}

static int read_state(const nutate_doc *d, baseline *b, nutate_error *err)
{
	b->impacted = nutate_doc_has_section(d, "impact");
	const char *sec = b->impacted ? "impact" : "final";
	if (!nutate_doc_has_section(d, sec))
		return nutate_error_set(err, "%s: no [impact] or [final] "
					"section", nutate_doc_name(d));
	if (bl_get(d, sec, "time", "s", "s", 1, &b->t, 1, err) ||
	    bl_get(d, sec, "position", "m", "ft", RG_FT, b->P, 3, err) ||
	    bl_get(d, sec, "velocity", "m/s", "ft/s", RG_FT, b->V, 3, err) ||
	    bl_get(d, sec, "quaternion", "", "", 1, b->q, 4, err) ||
	    bl_get(d, sec, "body_rates", "rad/s", "rad/s", 1, b->w, 3, err))
		return NT_EINVAL;
	return 0;
}

/* An [event.N] beyond the events read (one before it is missing): an
 * error naming it, else 0. */
static int event_after_gap(const nutate_doc *d, size_t n_ev,
			   nutate_error *err)
{
	for (size_t i = 0; i < nutate_doc_section_count(d); i++) {
		const char *s = nutate_doc_section_name(d, i);
		if (starts(s, "event.") && event_number(s) > n_ev)
			return nutate_error_set(
				err, "%s:%d: [%s] without [event.%zu] before "
				"it: the events are [event.1], [event.2], ... "
				"with none left out", nutate_doc_name(d),
				nutate_doc_section_line(d, i), s, n_ev + 1);
	}
	return 0;
}

/* [event.1], [event.2], ... up to the first one missing, and none after
 * it. */
static int read_events(const nutate_doc *d, baseline *b, nutate_error *err)
{
	for (size_t k = 1;; k++) {
		char es[40];
		snprintf(es, sizeof es, "event.%zu", k);
		if (!nutate_doc_has_section(d, es))
			return event_after_gap(d, b->n_ev, err);
		b->ev = xrealloc(b->ev, k * sizeof *b->ev);
		bevent *e = &b->ev[k - 1];
		b->n_ev = k;
		snprintf(e->label, sizeof e->label, "%s",
			 nutate_doc_get(d, es, "name", 0));
		if (bl_get(d, es, "time", "s", "s", 1, &e->t, 1, err) ||
		    bl_get(d, es, "altitude", "m", "ft", RG_FT, &e->h, 1, err))
			return NT_EINVAL;
	}
}

/* The counts (validated: integers >= 0, which may be written 1e3, so
 * read as numbers); a counter the baseline predates is not compared. */
static void read_counts(const nutate_doc *d, baseline *b)
{
	for (int q = Q_FIRST_COUNT; q < Q_N; q++) {
		const char *v = nutate_doc_get(d, "cost", rg_quantities[q].key,
					       0);
		if (!v)
			continue;
		b->has_count[q - Q_FIRST_COUNT] = 1;
		b->count[q - Q_FIRST_COUNT] = strtod(v, NULL);
	}
}

static int read_baseline(const char *path, baseline *b, nutate_error *err)
{
	*b = (baseline){ 0 };
	nutate_doc *d;
	if (nutate_doc_read(&d, path, err))
		return NT_EINVAL;
	int rc = check_sections(d, err);
	const char *st = nutate_doc_get(d, "run", "status", 0);
	if (rc == 0 && !st)
		rc = nutate_error_set(err, "%s: [run] status must be completed "
				      "or unstable", path);
	b->unstable = st && strcmp(st, "unstable") == 0;
	if (rc == 0 && !b->unstable)
		rc = read_state(d, b, err);
	if (rc == 0 && !b->unstable)
		rc = read_events(d, b, err);
	if (rc == 0 && !b->unstable)
		read_counts(d, b);
	nutate_doc_free(d);
	return rc;
}

int rg_baseline_missing(const char *path)
{
	return access(path, F_OK) != 0 && errno == ENOENT;
}

int rg_check_baseline(const char *path, nutate_error *err)
{
	baseline b;
	int rc = read_baseline(path, &b, err);
	free(b.ev);
	return rc;
}

/* ---- comparing ---- */

typedef struct tolerance {
	double abs[Q_N], rel[Q_N];
} tolerance;

static void tolerance_of(const rg_manifest *m, const rg_combo *c,
			 tolerance *tol)
{
	for (int q = 0; q < Q_N; q++) {
		tol->abs[q] = rg_quantities[q].abs;
		tol->rel[q] = rg_quantities[q].rel;
	}
	for (size_t i = 0; i < m->n_tol; i++) {
		const rg_tolset *t = &m->tol[i];
		if (t->m.n && !rg_matches(m, &t->m, c))
			continue;
		for (int q = 0; q < Q_N; q++)
			if (t->given[q]) {
				tol->abs[q] = t->abs[q];
				tol->rel[q] = t->rel[q];
			}
	}
}

static void add_dev(rg_verdict *o, const char *name, int q, int vector,
		    double d, double ref, const tolerance *tol)
{
	o->devs = xrealloc(o->devs, (o->n_devs + 1) * sizeof *o->devs);
	rg_dev *x = &o->devs[o->n_devs++];
	*x = (rg_dev){ .q = q, .vector = vector, .d = d };
	snprintf(x->name, sizeof x->name, "%s", name);
	x->allowed = tol->abs[q] + tol->rel[q] * fabs(ref);
	double ad = fabs(d);
	if (!(ad == ad))
		x->ratio = INFINITY; /* NaN */
	else if (x->allowed > 0)
		x->ratio = ad / x->allowed;
	else
		x->ratio = ad > 0 ? INFINITY : 0;
}

static void add_struct(rg_verdict *o, const char *name, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
static void add_struct(rg_verdict *o, const char *name, const char *fmt, ...)
{
	o->devs = xrealloc(o->devs, (o->n_devs + 1) * sizeof *o->devs);
	rg_dev *x = &o->devs[o->n_devs++];
	*x = (rg_dev){ .q = -1, .ratio = INFINITY };
	snprintf(x->name, sizeof x->name, "%s", name);
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(x->text, sizeof x->text, fmt, ap);
	va_end(ap);
}

int rg_beyond(const rg_dev *d)
{
	return d->q < 0 || !(fabs(d->d) <= d->allowed);
}

/* The worst deviation is shown: a structural difference (the events, the
 * run's status), then the quantity furthest beyond a non-zero tolerance,
 * then a count beyond an exact one, then the one closest to its
 * tolerance. */
static int dev_class(const rg_dev *d)
{
	if (d->q < 0)
		return 3;
	if (!rg_beyond(d))
		return 0;
	return d->allowed > 0 ? 2 : 1;
}

static int worse(const rg_dev *a, const rg_dev *b)
{
	int ca = dev_class(a), cb = dev_class(b);
	if (ca != cb)
		return ca > cb;
	return ca != 1 && ca != 3 && a->ratio > b->ratio;
}

/* The state where the run stopped. */
static void compare_state(const nt_batch_record *r, const baseline *b,
			  const tolerance *tol, rg_verdict *o)
{
	const nutate_event *s = stop_state(r);
	const char *sec = r->impacted ? "impact" : "final";
	char name[112];
	if (b->impacted != r->impacted)
		add_struct(o, "stop", "the baseline stops at %s, the run at "
			   "%s", b->impacted ? "the ground" : "its end",
			   r->impacted ? "the ground" : "its end");
	snprintf(name, sizeof name, "%s.time", sec);
	add_dev(o, name, Q_TIME, 0, s->t - b->t, b->t, tol);
	double P[3], V[3];
	for (int i = 0; i < 3; i++) {
		P[i] = s->state.P[i] / RG_FT; /* as the baseline was written */
		V[i] = s->state.V[i] / RG_FT;
	}
	snprintf(name, sizeof name, "%s.position", sec);
	add_dev(o, name, Q_POSITION, 1, RG_FT * nt_distance3(P, b->P),
		RG_FT * nt_norm3(b->P), tol);
	snprintf(name, sizeof name, "%s.velocity", sec);
	add_dev(o, name, Q_VELOCITY, 1, RG_FT * nt_distance3(V, b->V),
		RG_FT * nt_norm3(b->V), tol);
	snprintf(name, sizeof name, "%s.attitude", sec);
	add_dev(o, name, Q_ATTITUDE, 1, nt_attitude_angle(s->state.q, b->q), 0,
		tol);
	snprintf(name, sizeof name, "%s.body_rates", sec);
	add_dev(o, name, Q_BODY_RATES, 1, nt_distance3(s->state.omega, b->w),
		nt_norm3(b->w), tol);
}

/* The same events in the same order, then each one's time and altitude. */
static void compare_events(const nt_batch_record *r, const baseline *b,
			   const tolerance *tol, rg_verdict *o)
{
	int same = r->n_events == b->n_ev && !r->events_dropped;
	char label[80], name[112];
	for (size_t i = 0; same && i < r->n_events; i++) {
		event_label(r, i, label, sizeof label);
		same = strcmp(label, b->ev[i].label) == 0;
	}
	if (!same) {
		char run[300] = "", base[300] = "";
		for (size_t i = 0; i < r->n_events; i++) {
			event_label(r, i, label, sizeof label);
			snprintf(run + strlen(run), sizeof run - strlen(run),
				 "%s%s", i ? " " : "", label);
		}
		for (size_t i = 0; i < b->n_ev; i++)
			snprintf(base + strlen(base), sizeof base - strlen(base),
				 "%s%s", i ? " " : "", b->ev[i].label);
		add_struct(o, "events", "the baseline has (%s), the run (%s)",
			   *base ? base : "none", *run ? run : "none");
		return;
	}
	for (size_t i = 0; i < r->n_events; i++) {
		const nutate_event *e = &r->events[i];
		snprintf(name, sizeof name, "event.%s.time", b->ev[i].label);
		add_dev(o, name, Q_EVENT_TIME, 0, e->t - b->ev[i].t, b->ev[i].t,
			tol);
		snprintf(name, sizeof name, "event.%s.altitude",
			 b->ev[i].label);
		add_dev(o, name, Q_EVENT_ALTITUDE, 0,
			RG_FT * (e->env.altitude / RG_FT - b->ev[i].h),
			RG_FT * b->ev[i].h, tol);
	}
}

static void compare(const rg_manifest *m, const rg_combo *c,
		    const nt_batch_record *r, const baseline *b, rg_verdict *o)
{
	tolerance tol;
	tolerance_of(m, c, &tol);
	compare_state(r, b, &tol, o);
	compare_events(r, b, &tol, o);
	char name[112];
	for (int q = Q_FIRST_COUNT; q < Q_N; q++) {
		if (!b->has_count[q - Q_FIRST_COUNT])
			continue;
		double base = b->count[q - Q_FIRST_COUNT];
		snprintf(name, sizeof name, "cost.%s", rg_quantities[q].key);
		add_dev(o, name, q, 0, (double)record_count(r, q) - base, base,
			&tol);
	}
}

/* The run against baseline b: unstable, drift or pass, and the worst
 * deviation. */
static void judge(const rg_manifest *m, const rg_combo *c,
		  const nt_batch_record *r, const baseline *b, rg_verdict *o)
{
	if (r->outcome == NT_OUTCOME_UNSTABLE) {
		o->status = NT_REGRESS_UNSTABLE;
		o->expected = b->unstable;
		snprintf(o->detail, sizeof o->detail, "%s",
			 b->unstable ? "as the baseline"
				     : "the baseline completed");
	} else if (b->unstable) {
		o->status = NT_REGRESS_DRIFT;
		add_struct(o, "run.status", "the baseline is unstable, the "
			   "run completed");
	} else {
		compare(m, c, r, b, o);
		o->status = NT_REGRESS_PASS;
	}
	for (size_t i = 0; i < o->n_devs; i++) {
		if (rg_beyond(&o->devs[i]))
			o->status = NT_REGRESS_DRIFT;
		if (o->devs[i].ratio > 0 &&
		    (o->worst == SIZE_MAX ||
		     worse(&o->devs[i], &o->devs[o->worst])))
			o->worst = i;
	}
	if (o->status == NT_REGRESS_PASS && o->worst == SIZE_MAX)
		snprintf(o->detail, sizeof o->detail, "identical");
}

/* Whether the run flew to a state that can be compared: to the ground,
 * to its end (end_time), or until it was found unstable. */
static int flew(const nt_batch_record *r)
{
	switch (r->outcome) {
	case NT_OUTCOME_OK:
	case NT_OUTCOME_NO_IMPACT:
		return stop_state(r) != NULL;
	case NT_OUTCOME_UNSTABLE:
		return 1;
	default:
		return 0;
	}
}

void rg_evaluate(const rg_manifest *m, const rg_combo *c,
		 const nt_batch_record *r, const char *bpath, rg_verdict *o)
{
	*o = (rg_verdict){ .worst = SIZE_MAX };
	if (!flew(r)) {
		o->status = NT_REGRESS_ERROR;
		o->message = xstrdup(r->message[0] ? r->message
						   : nutate_status_name(r->status));
		snprintf(o->detail, sizeof o->detail, "%s", o->message);
		return;
	}
	int unstable = r->outcome == NT_OUTCOME_UNSTABLE;
	if (unstable)
		o->message = xstrdup(r->message);
	if (rg_baseline_missing(bpath)) {
		o->status = NT_REGRESS_NEW;
		snprintf(o->detail, sizeof o->detail, "no baseline%s",
			 unstable ? " (the run is unstable)" : "");
		return;
	}
	o->has_baseline = 1;
	baseline b;
	nutate_error err = { 0 };
	if (read_baseline(bpath, &b, &err)) {
		o->status = NT_REGRESS_ERROR;
		free(o->message);
		o->message = xprintf("baseline: %s", err.msg);
		snprintf(o->detail, sizeof o->detail, "%s", o->message);
	} else {
		judge(m, c, r, &b, o);
	}
	free(b.ev);
}

void rg_verdict_free(rg_verdict *v)
{
	free(v->devs);
	free(v->message);
}
