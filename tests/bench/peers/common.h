/* common.h - what the peers benchmark and the monolithic loop share: the
 * result of one flight, its CSV row, timing and the parameter sweeps. */
#ifndef PEERS_COMMON_H
#define PEERS_COMMON_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model.h"

/* One flight from 500,000 ft to the ground. */
typedef struct pk_result {
	int ok;
	char why[96];          /* why it failed */
	unsigned long nfe, steps;
	unsigned long rewinds; /* steps taken back after overshooting an event */
	double t100k, t_impact;
	double y[PM_DIM];      /* state at impact */
	double amp_min;        /* PM_ANGMOM: smallest A/|q| at the events */
	double wall, cpu;      /* s: the fastest of the repeats */
} pk_result;

typedef int (*pk_fly_fn)(const void *method, double param, pm_ctx *m,
			 const pm_corner *c, pk_result *r);

static inline double pk_clock(clockid_t id)
{
	struct timespec ts;
	clock_gettime(id, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline int pk_finite(const double *y, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(y[i]))
			return 0;
	return 1;
}

static inline int pk_fail(pk_result *r, const char *why, double t)
{
	r->ok = 0;
	snprintf(r->why, sizeof r->why, "%s at t = %.3f s", why, t);
	return 1;
}

/* One flight into *r, timed: its wall time (s), and its CPU time into
 * *cpu. */
static inline double pk_fly_once(pk_fly_fn fly, const void *method,
				 double param, pm_form form,
				 const pm_corner *c, pk_result *r, double *cpu)
{
	pm_ctx m;
	*r = (pk_result){ .ok = 1, .amp_min = 1 };
	pm_init(&m, form);
	double t0 = pk_clock(CLOCK_MONOTONIC);
	double c0 = pk_clock(CLOCK_PROCESS_CPUTIME_ID);
	fly(method, param, &m, c, r);
	double dt = pk_clock(CLOCK_MONOTONIC) - t0;
	*cpu = pk_clock(CLOCK_PROCESS_CPUTIME_ID) - c0;
	r->nfe = m.nfe;
	return dt;
}

/* Fly once, and again while less than budget seconds have passed, keeping
 * the fastest wall and CPU times; a failed flight ends it.  The counts do
 * not change between repeats, the times do: on a shared machine a few
 * flights in a row can all fall in a slow spell, and the fastest of
 * those spread over 50 ms (PK_BUDGET) is the flight's cost.  budget 0:
 * exactly once (callgrind). */
#define PK_BUDGET 0.05 /* s */

static inline void pk_timed(pk_fly_fn fly, const void *method, double param,
			    pm_form form, const pm_corner *c, double budget,
			    pk_result *r)
{
	double best = INFINITY, best_cpu = INFINITY, spent = 0, cpu;
	for (int rep = 0; rep == 0 || spent < budget; rep++) {
		double dt = pk_fly_once(fly, method, param, form, c, r, &cpu);
		spent += dt;
		best = fmin(best, dt);
		best_cpu = fmin(best_cpu, cpu);
		if (!r->ok)
			break;
	}
	r->wall = best;
	r->cpu = best_cpu;
}

/* Record the state at an event; returns 1 at the ground. */
static inline int pk_event(pm_ctx *m, pk_result *r, double t, const double *y,
			   double *target)
{
	r->amp_min = fmin(r->amp_min, pm_amplitude_ratio(m, y));
	if (*target > 0) {
		r->t100k = t;
		m->turb = 1;
		*target = 0;
		return 0;
	}
	r->t_impact = t;
	memcpy(r->y, y, sizeof r->y);
	return 1;
}

static inline void pk_header(FILE *f)
{
	fprintf(f, "corner,tool,method,formulation,kind,param,status,rhs,"
		   "steps,wall_s,cpu_s,t100k,t_impact,speed,x,y,z,err_ft,rewinds,"
		   "amp_min,note\n");
}

static inline const char *pk_form_name(pm_form f)
{
	return f == PM_QUAT ? "quaternion"
	       : f == PM_ANGMOM ? "angular-momentum"
				: "splitting"; /* PM_FRB, by Strang splitting */
}

/* One CSV row.  kind is "tol" (param a tolerance) or "step" (seconds). */
static inline void pk_row(FILE *f, const pm_corner *c, const char *tool,
			  const char *method, pm_form form, const char *kind,
			  double param, const pk_result *r)
{
	const double *y = r->y;
	if (!r->ok) {
		fprintf(f, "%s,%s,%s,%s,%s,%.6g,failed,%lu,%lu,%.6g,%.6g,,,,,,,,%lu,,"
			   "%s\n", c->name, tool, method, pk_form_name(form),
			kind, param, r->nfe, r->steps, r->wall, r->cpu, r->rewinds,
			r->why);
		return;
	}
	fprintf(f, "%s,%s,%s,%s,%s,%.6g,ok,%lu,%lu,%.6g,%.6g,%.9f,%.9f,%.6f,"
		   "%.6f,%.6f,%.6f,%.6g,%lu,%.4f,\n", c->name, tool, method,
		pk_form_name(form), kind, param, r->nfe, r->steps, r->wall,
		r->cpu, r->t100k, r->t_impact, sqrt(pm_dot3(y, y)), y[3], y[4], y[5],
		pm_impact_error(c, y), r->rewinds, r->amp_min);
}

/* The sweeps: tolerances 1e-1 .. 1e-13 and steps 4 s .. 1/1024 s, four
 * points a decade (tolerance) or an octave (step). */
enum { PK_NTOL = 49, PK_NSTEP = 49 };

static inline double pk_tol(int i)
{
	return pow(10, -1 - i / 4.0);
}

static inline double pk_step(int i)
{
	return pow(2, 2 - i / 4.0);
}

#endif
