/* fly.c - flying the plan: every pending spec goes to the batch in one
 * go (the documents are built: no worker reads a file), then each
 * reference that has not converged gets more levels, round after round. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

const nt_batch_record *study_rec(const session *x, size_t spec)
{
	return &x->recs[spec];
}

int study_rec_ok(const nt_batch_record *r)
{
	return r->loaded && r->status == NUTATE_COMPLETED && r->impacted;
}

const task *study_main_task(const session *x, const study *st, size_t ci)
{
	return st->main_task[ci] == SIZE_MAX ? NULL
					     : &x->tasks[st->main_task[ci]];
}

const nt_batch_record *study_ref_rec(const session *x, const task *t)
{
	return t && t->best >= 0 ? study_rec(x, t->spec[t->best]) : NULL;
}

static int within(const refspec *r, const nt_state_error *d)
{
	return d->position <= r->pos_tol &&
	       (!(r->att_tol > 0) || d->attitude <= r->att_tol) &&
	       (!(r->vel_tol > 0) || d->velocity <= r->vel_tol);
}

/* Whether levels a and b flew the same run: the same state to the last
 * bit and the same work.  A refinement changes both; a key the config
 * does not use (simulation.rtol under a fixed step) changes neither. */
static int same_run(const nt_batch_record *a, const nt_batch_record *b,
		    const nt_state_error *d)
{
	return d->position == 0 && d->velocity == 0 && d->attitude == 0 &&
	       d->rates == 0 && a->rhs_evaluations == b->rhs_evaluations &&
	       a->steps == b->steps;
}

/* Whether t converged at the levels flown so far, and the level used. */
static void task_check(session *x, task *t)
{
	int prev = -1;
	for (size_t k = 0; k < t->n_levels; k++) {
		const nt_batch_record *b = study_rec(x, t->spec[k]);
		if (!b->loaded) { /* a config error: no level will load */
			t->done = 1;
			return;
		}
		if (!study_rec_ok(b))
			continue;
		if (prev >= 0) {
			const nt_batch_record *a = study_rec(x, t->spec[prev]);
			nt_state_compare(&a->impact, &b->impact, t->st->stop,
					 &t->diff);
			t->have_diff = 1;
			if ((size_t)prev + 1 == k && same_run(a, b, &t->diff)) {
				t->best = (int)k;
				t->done = t->unchanged = 1;
				return;
			}
			if ((size_t)prev + 1 == k && within(t->ref, &t->diff)) {
				t->best = (int)k;
				t->done = t->converged = 1;
				return;
			}
		}
		prev = (int)k;
	}
	t->best = prev;
	if (t->n_levels >= t->ref->max_levels)
		t->done = 1;
}

static void progress_line(const session *x, const nt_batch_record *r,
			  size_t spec, size_t n_done, size_t n_total)
{
	const char *st = r->loaded || r->status != NUTATE_FAILED
				 ? nutate_status_name(r->status)
				 : "not flown";
	int repeat = starts(r->message, st); /* "unstable: ..." */
	study_note(x, "nutate: [%zu/%zu] %s: %s%s%s (%lu evaluations, %.3g "
		   "ms CPU)\n", n_done, n_total, x->specs[spec].what,
		   repeat ? "" : st, r->message[0] && !repeat ? ": " : "",
		   r->message, r->rhs_evaluations, 1e3 * r->cpu_time);
}

static void progress(void *vx, const nt_batch_record *r, size_t n_done,
		     size_t n_total)
{
	session *x = vx;
	(void)n_total;
	/* kept as it ends: an interrupt loses only the runs in flight */
	char *key = x->journal.f ? study_run_key(x, x->map[r->job]) : NULL;
	int failed = x->journal.failed;
	study_journal_add(&x->journal, key, r);
	if (!failed && x->journal.failed)
		study_note(x, "nutate: study: cannot write the journal %s: %s; "
			   "a --resume flies the runs that end from now on "
			   "again\n", x->journal.path,
			   strerror(x->journal.failed));
	free(key);
	if (x->verbose)
		progress_line(x, r, x->map[r->job], x->n_before + n_done,
			      x->n_batch);
	else if (x->progress && x->log) /* a terminal's one line */
		fprintf(x->log, "\rnutate: study: %zu/%zu runs of this round"
			"%s", x->n_before + n_done, x->n_batch,
			x->n_before + n_done == x->n_batch ? "\n" : "");
}

/* The record of a run whose document could not be made: failed, as the
 * batch records a job whose model cannot be built. */
static void unbuilt(session *x, size_t i)
{
	nt_batch_record *r = &x->recs[i];
	memset(r, 0, sizeof *r);
	r->job = i;
	r->status = NUTATE_FAILED;
	r->outcome = NT_OUTCOME_ERROR;
	snprintf(r->message, sizeof r->message, "%s", x->specs[i].error);
}

/* The jobs of the specs not flown yet (the others get their record);
 * map[k] is job k's spec.  Returns how many. */
static size_t pending_jobs(session *x, nt_batch_job *jobs, size_t *map)
{
	size_t k = 0, first = x->n_flown;
	x->n_batch = x->n_specs - first;
	x->n_before = 0;
	for (size_t i = first; i < x->n_specs; i++) {
		const spec *s = &x->specs[i];
		if (!s->doc) {
			unbuilt(x, i);
			if (x->verbose)
				progress_line(x, &x->recs[i], i, ++x->n_before,
					      x->n_batch);
			continue;
		}
		char *key = x->journal.n ? study_run_key(x, i) : NULL;
		const nt_batch_record *kept = study_journal_find(&x->journal,
								 key);
		free(key);
		if (kept) { /* flown before this --resume */
			x->recs[i] = *kept;
			x->recs[i].job = i;
			x->n_reused++;
			if (x->verbose)
				progress_line(x, &x->recs[i], i, ++x->n_before,
					      x->n_batch);
			continue;
		}
		jobs[k] = (nt_batch_job){
			.doc = s->doc,
			.output_dir = s->output_dir,
			.repeat = s->repeat,
			.repeat_budget = REPEAT_BUDGET,
		};
		map[k++] = i;
	}
	return k;
}

/* Fly the specs added since the last batch. */
static int fly_pending(session *x, const nt_batch_options *base,
		       nutate_error *err)
{
	size_t n = x->n_specs - x->n_flown;
	if (!n)
		return 0;
	x->recs = xrealloc(x->recs, x->n_specs * sizeof *x->recs);
	nt_batch_job *jobs = xrealloc(NULL, n * sizeof *jobs);
	size_t *map = xrealloc(NULL, n * sizeof *map);
	size_t k = pending_jobs(x, jobs, map);
	nt_batch_record *out = xrealloc(NULL, (k ? k : 1) * sizeof *out);
	nt_batch_options bo = *base;
	bo.progress = progress;
	bo.progress_ctx = x;
	x->map = map;
	int rc = nt_batch_run(jobs, k, &bo, out, err);
	for (size_t i = 0; i < k; i++) {
		x->recs[map[i]] = out[i];
		x->recs[map[i]].job = map[i];
	}
	x->n_flown = x->n_specs;
	x->map = NULL;
	free(out), free(jobs), free(map);
	return rc;
}

int study_fly(session *x, const nt_batch_options *base, nutate_error *err)
{
	for (size_t round = 0;; round++) {
		int pending = 0;
		for (size_t i = 0; i < x->n_tasks; i++) {
			task *t = &x->tasks[i];
			if (t->done)
				continue;
			/* the first round's levels were planned, and their
			 * models built, with the runs (study_plan_first) */
			size_t want = round ? t->n_levels + LATER_ROUND_LEVELS
					    : FIRST_ROUND_LEVELS;
			while (t->n_levels < want &&
			       t->n_levels < t->ref->max_levels)
				study_plan_level(x, t);
			pending = 1;
		}
		if (!pending && x->n_flown == x->n_specs)
			return 0;
		if (fly_pending(x, base, err))
			return -1;
		for (size_t i = 0; i < x->n_tasks; i++)
			if (!x->tasks[i].done)
				task_check(x, &x->tasks[i]);
	}
}
