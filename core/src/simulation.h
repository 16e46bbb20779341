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
#include "physics.h"

typedef enum nt_run_status {
	NT_RUN_COMPLETED = 0,
	NT_RUN_UNSTABLE,
	NT_RUN_FAILED,
	NT_RUN_INTERRUPTED,
} nt_run_status;

/* A located event, or the state at impact. */
typedef struct nt_event_record {
	char name[64];
	double t;
	nt_canonical c;
	nt_environment env;
	double downrange; /* m */
	char formulation[64];
	double step;
} nt_event_record;

typedef struct nt_result {
	nt_run_status status;
	char message[600];
	int impacted;
	nt_event_record impact;
	nt_event_record final; /* the last accepted state */
	int has_final;         /* 0 when the run failed before it started */
	nt_event_record *events;
	size_t n_events, cap_events;
	unsigned long rhs_evaluations, steps, rejected_steps;
	unsigned long rereferences, switches;
	double wall_time, cpu_time; /* s */
} nt_result;

/* Called for each trajectory row (at the output interval and at every
 * event).  A non-zero return stops the run as failed with err. */
typedef struct nt_observer {
	int (*row)(void *ctx, const nt_event_record *row, nt_err *err);
	void *ctx;
} nt_observer;

const char *nt_run_status_name(nt_run_status s);

/* Fly m.  obs may be NULL; stop, when not NULL, is polled once a step
 * (set from a signal handler).  Returns 0 when the run completed, 1
 * otherwise; res says why. */
int nt_simulate(nt_model *m, const nt_observer *obs,
		const volatile sig_atomic_t *stop, nt_result *res);

void nt_result_free(nt_result *res);

#endif
