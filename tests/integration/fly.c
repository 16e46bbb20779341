/* fly.c - see fly.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fly.h"
#include "nutate/rotation.h"
#include "model.h"

static int keep_row(void *ctx, const nt_event_record *row, nt_err *err)
{
	flight *f = ctx;
	(void)err;
	if (f->n_rows == f->cap_rows) {
		size_t cap = f->cap_rows ? 2 * f->cap_rows : 256;
		nt_event_record *r = realloc(f->rows, cap * sizeof *r);
		if (!r)
			return -1;
		f->rows = r;
		f->cap_rows = cap;
	}
	f->rows[f->n_rows++] = *row;
	return 0;
}

int fly(flight *f, const char *config, const char *const *overrides,
	int keep_rows)
{
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	char path[1024];
	size_t n = 0;
	memset(f, 0, sizeof *f);
	snprintf(path, sizeof path, "%s/configs/%s", root ? root : ".", config);
	while (overrides && overrides[n])
		n++;
	nt_model_options opt = { .config_path = path, .overrides = overrides,
				 .n_overrides = n };
	nt_model m;
	nt_err err = { 0 };
	if ((f->load_status = nt_model_load(&m, &opt, &err))) {
		snprintf(f->load_error, sizeof f->load_error, "%s", err.msg);
		fprintf(stderr, "load failed: %s\n", err.msg);
		return -1;
	}
	nt_observer obs = { keep_row, f, 0, keep_rows == FLY_EVERY_STEP, 0 };
	int rc = nt_simulate(&m, keep_rows != FLY_NO_ROWS ? &obs : NULL, NULL,
			     &f->res);
	if (rc)
		fprintf(stderr, "%s: %s\n", config, f->res.message);
	nt_model_free(&m);
	return rc;
}

void flight_free(flight *f)
{
	nt_result_free(&f->res);
	free(f->rows);
	memset(f, 0, sizeof *f);
}

const nt_event_record *flight_event(const flight *f, const char *name)
{
	for (size_t i = 0; i < f->res.n_events; i++)
		if (strcmp(f->res.events[i].name, name) == 0)
			return &f->res.events[i];
	return NULL;
}

double attitude_angle_deg(const double a[4], const double b[4])
{
	return nt_attitude_angle(a, b) * 180 / M_PI;
}

double distance_ft(const double a[3], const double b[3])
{
	return nt_distance3(a, b) / FT;
}
