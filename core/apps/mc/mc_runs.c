/* mc_runs.c - flying a campaign's runs (see mc.h, campaign.h).
 *
 * One run: run i's drawn values are set on the campaign's model, all at
 * once, as the numbers their text overrides would give
 * (nt_dispersion_reals, nutate_model_set_reals), and the model is flown.
 * When the model refuses a value (out of its range, say), run i is built
 * afresh from the config with its values as text overrides, exactly as
 * `nutate run -s` would: the run's row is then an error row with that
 * message, or the flight of that model.  Every run sets every dispersed
 * value, so no run depends on the one before.
 *
 * The runs: this rank's share of the pending runs is one list of jobs of
 * up to 32 runs for the worker pool (pool.h), forked once, after the
 * model was built, for the whole campaign (one worker: in this process,
 * one run a job).  The runs are taken in rounds of `chunk` runs per rank:
 * in round k, rank r flies positions k C R + r, k C R + r + R, ... of the
 * pending runs (C the chunk, R the ranks).  As the rows come back, those
 * of a complete round are gathered on rank 0, which appends them to
 * mc.csv in run order and flushes it, so that an interrupted campaign
 * leaves a file of complete rows.  The runs of a job whose worker died
 * are flown again at the end, one run a job, and their rounds wait for
 * them. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "campaign.h"
#include "pool.h"
#include "strlist.h"

#define DEFAULT_CHUNK 1024

int mc_stop_asked(const campaign *cp)
{
	return cp->opt->stop && *cp->opt->stop;
}

/* ---- one run ---- */

/* Cut to the cell's size in its middle: the end says why. */
static void set_message(nt_mc_row *row, const char *msg)
{
	nutate_text_fit(row->message, sizeof row->message, msg);
}

static void row_of_flight(const campaign *cp, uint64_t run,
			  const nutate_flight *f, nt_mc_row *row)
{
	memset(row, 0, sizeof *row);
	row->run = run;
	row->status = nt_outcome_of_flight(f);
	if (row->status == NT_OUTCOME_OK) {
		const nutate_event *e = &f->impact;
		row->time = e->t;
		row->latitude = e->env.latitude;
		row->longitude = e->env.longitude;
		row->speed = e->env.speed;
		mc_track_point(&cp->trk, e, &row->downrange, &row->crossrange);
	}
	row->rhs_evaluations = f->rhs_evaluations;
	row->cpu_time = f->cpu_time;
	set_message(row, f->message);
}

static void fly_model(const campaign *cp, nutate_model *m, uint64_t run,
		      const volatile sig_atomic_t *stop, nt_mc_row *row)
{
	/* a run's row reads the impact alone */
	nutate_fly_options fo = { .stop = stop, .skip_events = 1 };
	nutate_flight f;
	nutate_model_fly(m, &fo, &f, NULL);
	row_of_flight(cp, run, &f, row);
	nutate_flight_clear(&f);
}

/* Every dispersed value of the run set on the campaign's model, at once;
 * -1 when the model refuses one (it is then unchanged). */
static int set_values(campaign *cp, const double *vals)
{
	nutate_real v[NT_DISPERSION_MAX];
	nt_dispersion_reals(&cp->disp, vals, v);
	return nutate_model_set_reals(cp->model, v, cp->disp.n, NULL) ? -1
								      : 0;
}

int mc_model_of_run(const campaign *cp, uint64_t run, const double *vals,
		    nutate_model **m, nutate_error *err)
{
	size_t len = 1025 * (cp->disp.n ? cp->disp.n : 1), n = 0;
	char *buf = xrealloc(NULL, len);
	nutate_doc *doc = NULL;
	*m = NULL;
	int rc = nt_dispersion_overrides(&cp->disp, vals, buf, len, &n)
			 ? nutate_error_set(err, "the overrides of run %llu "
					    "are too long",
					    (unsigned long long)run)
			 : nutate_doc_copy(&doc, cp->doc, err);
	for (const char *p = buf; rc == 0 && n--; p += strlen(p) + 1)
		rc = nutate_doc_assign(doc, p, err);
	if (rc == 0)
		rc = nutate_model_new(m, cp->ctx, doc, err);
	nutate_doc_free(doc);
	free(buf);
	return rc;
}

/* The run built from the config with its values as text overrides. */
static void fly_from_text(const campaign *cp, uint64_t run,
			  const double *vals,
			  const volatile sig_atomic_t *stop, nt_mc_row *row)
{
	nutate_model *m = NULL;
	nutate_error err = { 0 };
	if (mc_model_of_run(cp, run, vals, &m, &err) == 0) {
		fly_model(cp, m, run, stop, row);
	} else {
		memset(row, 0, sizeof *row);
		row->run = run;
		row->status = NT_OUTCOME_ERROR;
		set_message(row, err.msg);
	}
	nutate_model_free(m);
}

static void fly_run(campaign *cp, uint64_t run,
		    const volatile sig_atomic_t *stop, nt_mc_row *row)
{
	double vals[NT_DISPERSION_MAX];
	nt_dispersion_draw(&cp->disp, run, vals);
	if (!cp->opt->text_overrides && set_values(cp, vals) == 0)
		fly_model(cp, cp->model, run, stop, row);
	else
		fly_from_text(cp, run, vals, stop, row);
	memcpy(row->inputs, vals, cp->disp.n * sizeof *vals);
}

void mc_fly_nominal(campaign *cp)
{
	fly_model(cp, cp->model, 0, cp->opt->stop, &cp->nominal);
}

/* ---- progress ---- */

double mc_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void clock_text(double s, char *buf, size_t len)
{
	if (!isfinite(s) || s < 0)
		snprintf(buf, len, "?");
	else if (s >= 3600)
		snprintf(buf, len, "%d:%02d:%02d", (int)(s / 3600),
			 (int)fmod(s / 60, 60), (int)fmod(s, 60));
	else
		snprintf(buf, len, "%d:%02d", (int)(s / 60), (int)fmod(s, 60));
}

void mc_show_progress(campaign *cp, int final)
{
	if (!cp->show || cp->rank != 0)
		return;
	double t = mc_now();
	if (!final && t - cp->last < 0.2)
		return;
	cp->last = t;
	size_t done = cp->received * (size_t)cp->size;
	if (done > cp->total)
		done = cp->total;
	double el = t - cp->t0, rate = el > 0 ? (double)done / el : 0;
	char left[32];
	clock_text(rate > 0 ? (double)(cp->total - done) / rate : NAN, left,
		   sizeof left);
	fprintf(cp->log, "\rnutate: mc: %zu/%zu runs, %.0f runs/s, %s left  ",
		cp->done_before + done, cp->done_before + cp->total, rate, left);
	if (final)
		fprintf(cp->log, "\r%*s\r", 72, "");
	fflush(cp->log);
}

/* ---- the rounds ---- */

/* This rank's runs are numbered in the order of the rounds: round k
 * holds its runs k C .. k C + C - 1 (fewer in the last round). */
typedef struct rounds {
	campaign *cp;
	const uint64_t *pending;
	size_t np, chunk, n_rounds;
	size_t mine;       /* this rank's runs, in all rounds */
	size_t next;       /* the first round not finished */
	size_t base;       /* this rank's first run in it */
	nt_mc_row *window; /* the rows of runs base, base + 1, ... */
	unsigned char *got;
	size_t ready;      /* got[0 .. ready) are all set */
	size_t cap;
	nt_mc_row *all, *sorted; /* rank 0: a round's rows of every rank */
	size_t *counts;
	int lost;   /* a run got no row (no worker process left) */
	int over;   /* the ranks agreed to stop */
	int failed; /* a round could not be gathered or written */
	nutate_error *err;
} rounds;

static size_t count_of(size_t a, size_t b, int r, int size)
{
	size_t n = b - a;
	return n > (size_t)r ? (n - (size_t)r + (size_t)size - 1) / (size_t)size
			     : 0;
}

/* Rank r's number of runs in round k. */
static size_t round_runs(const rounds *R, size_t k, int r)
{
	size_t per = R->chunk * (size_t)R->cp->size, a = k * per;
	return count_of(a, a + per < R->np ? a + per : R->np, r,
			R->cp->size);
}

/* The run (of the campaign) that is this rank's run j. */
static uint64_t run_of(const rounds *R, size_t j)
{
	size_t size = (size_t)R->cp->size, k = j / R->chunk, i = j % R->chunk;
	return R->pending[k * R->chunk * size + (size_t)R->cp->rank + i * size];
}

/* Room in the window for runs base .. base + n - 1. */
static void make_room(rounds *R, size_t n)
{
	if (n <= R->cap)
		return;
	size_t cap = 2 * R->cap > n ? 2 * R->cap : n;
	R->window = xrealloc(R->window, cap * sizeof *R->window);
	R->got = xrealloc(R->got, cap);
	memset(R->got + R->cap, 0, cap - R->cap);
	R->cap = cap;
}

/* Rank 0: the round's rows of every rank, in run order, into mc.csv. */
static int write_round(rounds *R, size_t n)
{
	campaign *cp = R->cp;
	size_t off = 0, size = (size_t)cp->size;
	/* rank r's i-th row is run r + i size of the round; a single rank's
	 * rows are its window, in order */
	for (size_t r = 0; size > 1 && r < size; r++) {
		size_t k = R->counts[r] / sizeof *R->all;
		for (size_t i = 0; i < k; i++)
			R->sorted[r + i * size] = R->all[off + i];
		off += k;
	}
	const nt_mc_row *rows = size > 1 ? R->sorted : R->window;
	for (size_t i = 0; i < n; i++) {
		const nt_mc_row *row = &rows[i];
		if (row->status == NT_OUTCOME_INTERRUPTED)
			continue;
		char *line = mc_csv_row(cp, row);
		fputs(line, cp->csv);
		free(cp->lines[row->run]);
		cp->lines[row->run] = line;
		cp->flown++;
		cp->flight_cpu += row->cpu_time;
	}
	if (fflush(cp->csv) || ferror(cp->csv))
		return nutate_error_set(R->err, "cannot write '%s': %s",
					cp->csv_path, strerror(errno));
	return 0;
}

/* The round's m rows of this rank (window[0..m)) gathered on rank 0 and
 * written; then whether any rank wants to stop. */
static void finish_round(rounds *R, size_t m)
{
	campaign *cp = R->cp;
	const nt_mc_comm *c = cp->comm;
	size_t n = 0;
	for (int r = 0; r < cp->size; r++) {
		R->counts[r] = round_runs(R, R->next, r) * sizeof *R->window;
		n += R->counts[r] / sizeof *R->window;
	}
	/* a single rank has every row of the round in its window already */
	int failed = cp->size > 1 &&
		     c->gather(c->ctx, R->window, m * sizeof *R->window,
			       R->all, R->counts) != 0;
	if (failed)
		nutate_error_set(R->err, "the rows of a round could not be "
				 "gathered");
	if (cp->rank == 0 && !failed)
		failed = write_round(R, n) != 0;
	memmove(R->window, R->window + m, (R->cap - m) * sizeof *R->window);
	memmove(R->got, R->got + m, R->cap - m);
	memset(R->got + R->cap - m, 0, m);
	R->ready = 0;
	R->base += m;
	R->next++;
	mc_show_progress(cp, 0);
	int stop = c->any(c->ctx, failed || R->lost || mc_stop_asked(cp));
	if (failed)
		R->failed = 1;
	else if (stop)
		R->over = 1;
}

/* Finish the rounds whose rows are all here; with `force`, those whose
 * rows will never come too (as interrupted rows). */
static void finish_rounds(rounds *R, int force)
{
	while (!R->over && !R->failed && R->next < R->n_rounds) {
		size_t m = round_runs(R, R->next, R->cp->rank);
		make_room(R, m);
		/* from where the last look stopped: a look per arrival */
		size_t have = R->ready;
		while (have < m && R->got[have])
			have++;
		R->ready = have;
		if (have < m && !force)
			return;
		for (size_t i = have; i < m; i++)
			if (!R->got[i]) {
				memset(&R->window[i], 0, sizeof *R->window);
				R->window[i].run = run_of(R, R->base + i);
				R->window[i].status = NT_OUTCOME_INTERRUPTED;
				R->lost = 1;
			}
		finish_round(R, m);
	}
}

/* ---- the pool ---- */

/* A job of the pool: runs first .. first + n - 1 of this rank (or one
 * run of a retry list), flown one after the other in one worker; its
 * record is their rows.  A job whose worker died is flown again, one run
 * a job, so that only the run that killed its worker is a failed row. */
typedef struct mc_block {
	uint32_t n;    /* rows */
	uint32_t died; /* the worker died: fly these runs again one by one */
	nt_mc_row rows[];
} mc_block;

/* One nt_pool_run over this rank's runs, in jobs of per_job runs, or
 * over a list of them, one a job. */
typedef struct pass {
	rounds *R;
	size_t per_job;
	const size_t *list; /* NULL: every run of this rank */
	size_t n_jobs;
	size_t *retry;      /* the runs of jobs whose worker died */
	size_t n_retry, cap_retry;
} pass;

/* This rank's index of run i of job j. */
static size_t run_index(const pass *p, size_t job, size_t i)
{
	return p->list ? p->list[job] : job * p->per_job + i;
}

static uint32_t runs_of_job(const pass *p, size_t job)
{
	if (p->list)
		return 1;
	size_t first = job * p->per_job, left = p->R->mine - first;
	return (uint32_t)(left < p->per_job ? left : p->per_job);
}

/* In a worker (or this process): fly job j's runs. */
static void work(void *user, size_t job, const volatile sig_atomic_t *stop,
		 void *record)
{
	const pass *p = user;
	mc_block *b = record;
	b->n = runs_of_job(p, job);
	for (uint32_t i = 0; i < b->n; i++)
		fly_run(p->R->cp, run_of(p->R, run_index(p, job, i)), stop,
			&b->rows[i]);
}

/* Job j got no result: interrupted, never run, or its worker died. */
static void lost(void *user, size_t job, nutate_status status,
		 const char *why, void *record)
{
	const pass *p = user;
	mc_block *b = record;
	int died = status != NUTATE_INTERRUPTED &&
		   strncmp(why, "not run", 7) != 0;
	b->n = runs_of_job(p, job);
	b->died = died && !p->list;
	for (uint32_t i = 0; i < b->n; i++) {
		nt_mc_row *row = &b->rows[i];
		row->run = run_of(p->R, run_index(p, job, i));
		row->status = died ? NT_OUTCOME_FAILED : NT_OUTCOME_INTERRUPTED;
		if (died) { /* written to mc.csv: with its inputs */
			set_message(row, why);
			nt_dispersion_draw(&p->R->cp->disp, row->run,
					   row->inputs);
		}
	}
}

/* Row of this rank's run i, into the window. */
static void keep(rounds *R, size_t i, const nt_mc_row *row)
{
	if (row->status == NT_OUTCOME_INTERRUPTED && !mc_stop_asked(R->cp))
		R->lost = 1;
	make_room(R, i - R->base + 1);
	R->window[i - R->base] = *row;
	R->got[i - R->base] = 1;
	R->cp->received++;
}

/* In this process, as each job's rows arrive; non-zero stops the
 * workers. */
static int arrived(void *ctx, const void *record, size_t job, size_t n_done,
		   size_t n_total)
{
	(void)n_done, (void)n_total;
	pass *p = ctx;
	rounds *R = p->R;
	const mc_block *b = record;
	if (R->over || R->failed)
		return 1;
	for (uint32_t i = 0; i < b->n; i++) {
		size_t k = run_index(p, job, i);
		if (!b->died) {
			keep(R, k, &b->rows[i]);
			continue;
		}
		if (p->n_retry == p->cap_retry) {
			p->cap_retry = p->cap_retry ? 2 * p->cap_retry : 64;
			p->retry = xrealloc(p->retry, p->cap_retry *
						      sizeof *p->retry);
		}
		p->retry[p->n_retry++] = k;
	}
	mc_show_progress(R->cp, 0);
	finish_rounds(R, 0);
	return R->over || R->failed;
}

/* Runs a job: a few dozen, so that a worker sends back one message for
 * many runs; fewer when the runs are few, so that every worker gets its
 * share; one in this process. */
static size_t runs_a_job(const campaign *cp, size_t runs)
{
	if (cp->workers == 1)
		return 1;
	size_t n = runs / ((size_t)cp->workers * 32);
	return n < 1 ? 1 : n > 32 ? 32 : n;
}

/* Fly the pass; its rows reach the rounds as they come. */
static void fly_pass(pass *p)
{
	campaign *cp = p->R->cp;
	nt_pool pool = {
		.record_size = sizeof(mc_block) +
			       p->per_job * sizeof(nt_mc_row),
		.work = work,
		.lost = lost,
		.user = p,
		.workers = cp->workers,
		.in_process = cp->workers == 1,
		.progress = arrived,
		.progress_ctx = p,
		.stop = cp->opt->stop,
	};
	nutate_error err = { 0 };
	if (nt_pool_run(&pool, p->n_jobs, NULL, &err) && !p->R->over &&
	    !p->R->failed && !mc_stop_asked(cp))
		fprintf(cp->log, "nutate: mc: %s\n", err.msg);
}

int mc_fly_pending(campaign *cp, const uint64_t *pending, size_t np,
		   nutate_error *err)
{
	rounds R = { .cp = cp, .pending = pending, .np = np, .err = err };
	R.chunk = cp->opt->chunk ? cp->opt->chunk : DEFAULT_CHUNK;
	size_t per = R.chunk * (size_t)cp->size;
	R.n_rounds = (np + per - 1) / per;
	for (size_t k = 0; k < R.n_rounds; k++)
		R.mine += round_runs(&R, k, cp->rank);
	R.counts = xrealloc(NULL, (size_t)cp->size * sizeof *R.counts);
	if (cp->rank == 0) {
		R.all = xrealloc(NULL, per * sizeof *R.all);
		R.sorted = xrealloc(NULL, per * sizeof *R.sorted);
	}
	pass all = { .R = &R, .per_job = runs_a_job(cp, R.mine) };
	all.n_jobs = (R.mine + all.per_job - 1) / all.per_job;
	fly_pass(&all);
	if (all.n_retry && !R.over && !R.failed) {
		pass again = { .R = &R, .per_job = 1, .list = all.retry,
			       .n_jobs = all.n_retry };
		fly_pass(&again);
	}
	finish_rounds(&R, 1);
	free(all.retry);
	free(R.window), free(R.got), free(R.all), free(R.sorted);
	free(R.counts);
	return R.failed ? -1 : 0;
}
