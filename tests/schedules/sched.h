/* sched.h - helpers for the schedule tests: fly a config file of the
 * source tree, or a thesis corner with its [formulation.*] and [policy]
 * sections replaced, through the core library; the spec's reference. */
#ifndef NUTATE_TEST_SCHED_H
#define NUTATE_TEST_SCHED_H

#include <stddef.h>

#include "simulation.h"

#define FT 0.3048

extern const char *const corners[4];

/* The spec's reference impact and 100,000 ft positions, ft. */
typedef struct reference {
	const char *corner;
	double p_turbulence[3], p_impact[3];
} reference;

extern const reference refs[4];

typedef struct flight {
	nt_result res;
	nt_event_record *rows; /* every step's end, when asked for */
	size_t n_rows, cap_rows;
	char load_error[600];
} flight;

/* Fly configs/PATH (relative to $NUTATE_SOURCE_ROOT) with NULL-ended
 * overrides.  0: completed, 1: the run failed, -1: the config did not
 * load (f->load_error says why). */
int fly_file(flight *f, const char *path, const char *const *overrides,
	     int keep_rows);

/* Fly configs/thesis/CORNER.ini with its [formulation.*] and [policy]
 * sections replaced by `sections` (INI text). */
int fly_corner(flight *f, const char *corner, const char *sections,
	       const char *const *overrides, int keep_rows);

void flight_free(flight *f);

const nt_event_record *flight_event(const flight *f, const char *name);

/* Distance of the impact from the reference, ft. */
double impact_error_ft(const flight *f, const char *corner);

/* Rotation angle between two attitudes, deg. */
double attitude_deg(const double a[4], const double b[4]);

#endif
