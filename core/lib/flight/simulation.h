/* simulation.h - flying a model: the event loop.  The loop asks the
 * policy for a formulation and step, advances the formulation's state
 * with the integrator, locates every guard crossing (ground, regime
 * boundaries, band edges) to the event tolerance so that no step
 * straddles one, passes the state through the canonical form when the
 * formulation changes, and stops on the ground, on max_time, on
 * instability, on a fatal plugin status, or when asked to. */
#ifndef NUTATE_SIMULATION_H
#define NUTATE_SIMULATION_H

#include <signal.h>

#include "model.h"
#include "nutate/nutate.h"
#include "physics.h"

/* How a flight ended, an event record, a flight's result and the
 * trajectory observer are the public API's (nutate.h). */
typedef nutate_status nt_run_status;
#define NT_RUN_COMPLETED NUTATE_COMPLETED
#define NT_RUN_UNSTABLE NUTATE_UNSTABLE
#define NT_RUN_FAILED NUTATE_FAILED
#define NT_RUN_INTERRUPTED NUTATE_INTERRUPTED
typedef nutate_event nt_event_record;
typedef nutate_flight nt_result;

/* Called for each trajectory row (at the output interval, or at every
 * accepted step, and at every event).  A non-zero return stops the run
 * as failed with err. */
typedef struct nt_observer {
	int (*row)(void *ctx, const nt_event_record *row, nt_err *err);
	void *ctx;
	double interval; /* s between rows; 0: [output] interval */
	int every_step;  /* a row at every accepted step */
	/* The caller reads no located event but the impact: without rows
	 * (row NULL) the others are taken but not recorded. */
	int skips_events;
} nt_observer;

const char *nt_run_status_name(nt_run_status s);

/* Fly m.  obs may be NULL; stop, when not NULL, is polled once a step
 * (set from a signal handler).  Returns 0 when the run completed, 1
 * otherwise; res says why. */
int nt_simulate(nt_model *m, const nt_observer *obs,
		const volatile sig_atomic_t *stop, nt_result *res);

void nt_result_free(nt_result *res);

/* The time of the row after one at t, for rows dt apart (dt > 0) that
 * were next due at `next` (at most t + 1e-9): the first multiple past t.
 * A step usually passes one multiple of dt; far behind (a small dt, a
 * long step), it jumps there instead of counting up, and always moves
 * past t, however small dt is against t. */
double nt_next_row_time(double next, double dt, double t);

/* What a flight of m would refuse at t = 0, found before it: the first
 * policy choice and formulation entry as a flight makes them, guards on
 * Mach without a speed of sound at the start, and (fixed steps, a
 * policy that never switches) a step max_steps cannot carry to max_time.
 * 0, or NT_EINVAL with "FILE: before the flight: why" (FILE:LINE of
 * [simulation] max_steps for a step it cannot carry). */
int nt_simulate_check(nt_model *m, nt_err *err);

/* 0 when every number of r that a result file shows is finite; else -1
 * and the first that is not, with its value and unit, in what ("Mach
 * number = inf, not a finite number"), or, when each is but their sum
 * is not, the largest ("... too large: its numbers overflow when
 * added"). */
int nt_event_finite(const nt_event_record *r, char *what, size_t len);

#endif
