/* fly.h - helpers for integration tests: fly a config from the source
 * tree with overrides, through the core library, collecting the result
 * and (optionally) every trajectory row. */
#ifndef NUTATE_TEST_FLY_H
#define NUTATE_TEST_FLY_H

#include <stddef.h>

#include "simulation.h"

#define FT 0.3048

typedef struct flight {
	nt_result res;
	nt_event_record *rows;
	size_t n_rows, cap_rows;
	int load_status;     /* nt_model_load's */
	char load_error[512];
} flight;

/* What fly() keeps of the trajectory: nothing, the rows of the config's
 * output interval, or a row at every accepted step. */
enum { FLY_NO_ROWS, FLY_ROWS, FLY_EVERY_STEP };

/* Fly configs/CONFIG (relative to $NUTATE_SOURCE_ROOT) with NULL-ended
 * overrides "section.key=value", keeping the rows keep_rows says.
 * Returns nt_simulate's status (0 ok), or -1 when the config did not
 * load. */
int fly(flight *f, const char *config, const char *const *overrides,
	int keep_rows);
void flight_free(flight *f);

/* The event named `name` in f, or NULL. */
const nt_event_record *flight_event(const flight *f, const char *name);

/* Angle between the attitudes of two quaternions, deg. */
double attitude_angle_deg(const double a[4], const double b[4]);

/* Distance between two positions given in SI, in ft. */
double distance_ft(const double a[3], const double b[3]);

#endif
