/* model_api.c - nutate_model: a document built once and flown many
 * times, with values changed between flights. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "call_scope.h"
#include "error.h"
#include "output.h"
#include "simulation.h"
#include "units.h"

/* Plugin log messages to the context's callback. */
static void to_context_log(void *user, int level, const char *plugin,
			   const char *message)
{
	const nutate_context *c = user;
	if (c->log) {
		nt_callers_scope mine = nt_callers_scope_enter();
		c->log(c->log_user, level, plugin, message);
		nt_callers_scope_leave(&mine);
	}
}

NUTATE_API int nutate_model_new(nutate_model **out, nutate_context *ctx,
				const nutate_doc *doc, nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(out, err);
	NT_NEED(ctx, err);
	NT_NEED(doc, err);
	*out = NULL;
	nutate_model *m = calloc(1, sizeof *m);
	if (!m)
		return nt_err_set(err, "out of memory");
	nt_model_options opt = {
		.config_path = doc->ini->file,
		.ini = doc->ini,
		.registry = &ctx->registry,
		.log = { to_context_log, ctx, &ctx->log_level },
		.app_sections = ctx->declared_names,
	};
	if (nt_model_load(&m->m, &opt, err)) {
		free(m);
		return NT_EINVAL;
	}
	m->ctx = ctx;
	m->view.ini = &m->m.ini;
	*out = m;
	return 0;
}

NUTATE_API void nutate_model_free(nutate_model *m)
{
	NT_CALL_SCOPE; /* the plugins' destroy() run */
	if (!m)
		return;
	nt_model_free(&m->m);
	free(m);
}

NUTATE_API const nutate_doc *nutate_model_doc(const nutate_model *m)
{
	/* Numbers set as numbers reach the text only now: the model is one
	 * thread's, and its document a cache of what it holds. */
	nt_err ignore;
	nt_model_sync_doc((nt_model *)&m->m, &ignore);
	return &m->view;
}

NUTATE_API int nutate_model_set(nutate_model *m, const char *section,
				const char *key, const char *value,
				nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(m, err);
	NT_NEED(section, err);
	NT_NEED(key, err);
	NT_NEED(value, err);
	return nt_model_set(&m->m, section, key, value, err);
}

NUTATE_API int nutate_model_set_real(nutate_model *m, const char *section,
				     const char *key, size_t component,
				     double si, nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(m, err);
	NT_NEED(section, err);
	NT_NEED(key, err);
	return nt_model_set_real(&m->m, section, key, component, si, err);
}

NUTATE_API char *nutate_model_provenance(nutate_model *m)
{
	NT_CALL_SCOPE;
	return nt_model_provenance(&m->m);
}

NUTATE_API void nutate_model_info_get(const nutate_model *m,
				      nutate_model_info *out)
{
	const nt_settings *s = &m->m.settings;
	*out = (nutate_model_info){
		.config = m->m.ini.file,
		.integrator = s->integrator->name,
		.policy = m->m.policy.plugin->desc->name,
		.n_formulations = m->m.n_forms,
		.output_dir = s->output_dir,
		.imperial = s->imperial,
		.stop_altitude = s->stop_altitude,
		.planet = s->planet,
		.vehicle = s->vehicle,
	};
}

NUTATE_API const char *nutate_model_formulation(const nutate_model *m,
						size_t i)
{
	return i < m->m.n_forms ? m->m.forms[i].name : NULL;
}

NUTATE_API const char *nutate_status_name(nutate_status s)
{
	return nt_run_status_name(s);
}

NUTATE_API const nutate_event *nutate_flight_event(const nutate_flight *f,
						   const char *name)
{
	for (size_t i = 0; i < f->n_events; i++)
		if (strcmp(f->events[i].name, name) == 0)
			return &f->events[i];
	return NULL;
}

NUTATE_API void nutate_flight_clear(nutate_flight *f)
{
	nt_result_free(f);
}

/* ---- the trajectory observer ---- */

static const nutate_column columns[] = {
	{ "time", "s", "time since the start" },
	{ "altitude", "m", "geodetic altitude" },
	{ "latitude", "rad", "geodetic latitude" },
	{ "longitude", "rad", "longitude, earth-fixed" },
	{ "downrange", "m", "over the surface from the start" },
	{ "speed", "m/s", "relative to the earth" },
	{ "flight_path_angle", "rad", "of the earth-relative velocity" },
	{ "angle_of_attack", "rad", "total angle of attack" },
	{ "dynamic_pressure", "Pa", "air-relative" },
	{ "mach", "1", "0 without a speed of sound" },
	{ "Px", "m", "position, geocentric inertial" },
	{ "Py", "m", "" },
	{ "Pz", "m", "" },
	{ "Vx", "m/s", "velocity, geocentric inertial" },
	{ "Vy", "m/s", "" },
	{ "Vz", "m/s", "" },
	{ "q1", "1", "attitude quaternion, q4 scalar" },
	{ "q2", "1", "" },
	{ "q3", "1", "" },
	{ "q4", "1", "" },
	{ "omega1", "rad/s", "body rates relative to the inertial frame" },
	{ "omega2", "rad/s", "" },
	{ "omega3", "rad/s", "" },
	{ "inertial_speed", "m/s", "" },
	{ "v_north", "m/s", "earth-relative velocity, north east down" },
	{ "v_east", "m/s", "" },
	{ "v_down", "m/s", "" },
	{ "yaw", "rad", "3-2-1 Euler angles from north east down" },
	{ "pitch", "rad", "" },
	{ "roll", "rad", "" },
	{ "gravity", "m/s^2", "|g| without the centrifugal term" },
	{ "formulation", "1",
	  "index of the formulation instance (nutate_model_formulation)" },
	{ "step", "s", "the step that ended here" },
	{ "event", "1", "1 on an event's row (its name in nutate_event)" },
};
#define N_COLUMNS (sizeof columns / sizeof *columns)
_Static_assert(N_COLUMNS == NT_OUT_DEFAULT,
	       "the observer's columns are trajectory.csv's default ones");

NUTATE_API const nutate_column *nutate_columns(size_t *n)
{
	*n = N_COLUMNS;
	return columns;
}

NUTATE_API const char *nutate_trajectory_column(size_t i, int imperial,
						const char **unit,
						const char **doc)
{
	if (i >= NT_OUT_COLUMNS)
		return NULL;
	const nt_out_column *c = &nt_out_columns[i];
	*unit = nt_out_column_unit(c->kind, imperial);
	*doc = c->what;
	return c->name;
}

NUTATE_API void nutate_event_values(const nutate_model *m,
				    const nutate_event *r, double *v)
{
	double all[NT_OUT_COLUMNS];
	nt_column_values(all, r, &m->m, 0, 0);
	memcpy(v, all, N_COLUMNS * sizeof *v);
}

NUTATE_API void nutate_trajectory_values(const nutate_model *m,
					 const nutate_event *r, double *v)
{
	/* computed as the file's were, rounding to nearest: the same
	 * numbers to the last bit */
	NT_CALL_SCOPE;
	const nt_settings *s = &m->m.settings;
	nt_column_values(v, r, &m->m, 1, 1);
	nt_column_unknowns(v, r);
	for (size_t i = 0; i < NT_OUT_COLUMNS; i++) {
		nt_column_kind k = nt_out_columns[i].kind;
		v[i] = k == NT_COL_TEXT ? NAN
		     : nt_out_column_in_file(k, v[i], nt_out_column_scale(
							 k, s->imperial));
	}
}

/* ---- flying ---- */

/* The rows one consumer asked for, chosen as the flight chooses them:
 * every event, and the first step end at or after each multiple of dt
 * (0: every step).  The files and the caller's observer may differ: the
 * flight then yields a row at every step, and each keeps its own. */
typedef struct cadence {
	double dt, next;
} cadence;

static int due(cadence *c, const nt_event_record *row)
{
	if (row->name[0])
		return 1;
	if (row->t + 1e-9 < c->next)
		return 0;
	if (c->dt > 0)
		c->next = nt_next_row_time(c->next, c->dt, row->t);
	return 1;
}

typedef struct fly_ctx {
	const nutate_model *model;
	const nutate_observer *user;
	nt_output *out; /* NULL: no files */
	cadence files, rows;
} fly_ctx;

/* An observer's callback returned rc != 0: its message, or one that
 * says it left none. */
static int observer_stopped(nt_err *err, const char *callback, int rc)
{
	err->msg[sizeof err->msg - 1] = '\0'; /* whatever it wrote */
	if (!err->msg[0])
		nt_err_set(err, "the observer's %s callback returned %d and no "
			   "message (it did not fill err->msg)", callback, rc);
	return NT_EFAIL;
}

static int on_row(void *ctx, const nt_event_record *row, nt_err *err)
{
	fly_ctx *f = ctx;
	nt_observer files;
	if (f->out && due(&f->files, row)) {
		files = nt_output_observer(f->out);
		if (files.row(files.ctx, row, err))
			return NT_EFAIL;
	}
	const nutate_observer *u = f->user;
	if (!u || !due(&f->rows, row))
		return 0;
	err->msg[0] = '\0'; /* the callback's message, or none */
	double v[N_COLUMNS];
	if (u->values)
		nutate_event_values(f->model, row, v);
	/* the program's code, in the program's locale and rounding */
	nt_callers_scope mine = nt_callers_scope_enter();
	int rc = u->event ? u->event(u->user, row, err) : 0;
	const char *which = "event";
	if (!rc && u->values) {
		rc = u->values(u->user, v, N_COLUMNS, err);
		which = "values";
	}
	nt_callers_scope_leave(&mine);
	return rc ? observer_stopped(err, which, rc) : 0;
}

/* An observer's interval: 0 (the model's), or a positive time. */
static int check_observer(const nutate_observer *u, nutate_error *err)
{
	if (!u || u->interval >= 0)
		return 0;
	return nt_err_set(err, "observer interval = %g s: expected 0 (the "
			  "model's [output] interval) or a positive number of "
			  "seconds", u->interval);
}

NUTATE_API int nutate_model_fly(nutate_model *m,
				const nutate_fly_options *opt,
				nutate_flight *out, nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	/* Cleared before any refusal, so that nutate_flight_clear is safe
	 * after every return, as for a flight that was flown. */
	if (out)
		*out = (nutate_flight){ .status = NUTATE_FAILED };
	NT_NEED(m, err);
	NT_NEED(out, err);
	nutate_fly_options o = opt ? *opt : (nutate_fly_options){ 0 };
	nt_settings files; /* with the flight's directory: copied only then */
	nt_output output;
	fly_ctx f = { .model = m, .user = o.observer };
	if (check_observer(o.observer, err))
		return NT_EINVAL;
	if (o.output_dir) {
		if (strlen(o.output_dir) >= sizeof files.output_dir)
			return nt_err_set(err, "output directory '%s': name "
					  "too long", o.output_dir);
		files = m->m.settings;
		strcpy(files.output_dir, o.output_dir);
		if (nt_output_open(&output, &files, &m->m, err))
			return NT_EINVAL;
		f.out = &output;
	}
	const nutate_observer *u = o.observer;
	double dt = m->m.settings.output_interval;
	f.files.dt = dt;
	f.rows.dt = !u ? dt : u->every_step ? 0 : u->interval > 0 ? u->interval
								  : dt;
	/* One cadence for both, or every step and each picks its own. */
	double common = !f.out || !u || f.rows.dt == dt ? f.rows.dt : 0;
	int use = f.out || (u && (u->event || u->values));
	nt_observer obs = { use ? on_row : NULL, &f, common, use && common == 0,
			    !use && o.skip_events };
	nt_simulate(&m->m, use || obs.skips_events ? &obs : NULL, o.stop, out);
	if (f.out) {
		char *prov = nt_model_provenance(&m->m);
		int rc = nt_output_finish(&output, out, m->m.ini.file, prov, err);
		free(prov);
		if (rc)
			return NT_EFAIL;
	}
	return out->status == NUTATE_COMPLETED ? 0 : 1;
}

/* ---- units ---- */

/* A unit expression of the API: "1", the unit nutate_columns() gives a
 * plain number, is that plain number's, as "" is (no config writes a
 * unit "1", and the config reader takes it for a number). */
static const char *api_unit(const char *unit)
{
	return !unit || strcmp(unit, "1") == 0 ? "" : unit;
}

NUTATE_API int nutate_quantity_parse(const char *text, const char *unit,
				     double *si, size_t n, const char **rest,
				     nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	if (nt_quantity_parse(text, api_unit(unit), si, n, rest, err->msg,
			      sizeof err->msg))
		return NT_EINVAL;
	return 0;
}

NUTATE_API const char *nutate_unit_name(size_t i)
{
	return nt_unit_name(i);
}

NUTATE_API int nutate_unit_factor(const char *unit, double *si_per_unit,
				  nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	nt_unit u;
	if (nt_unit_parse(api_unit(unit), &u, err->msg, sizeof err->msg))
		return NT_EINVAL;
	*si_per_unit = u.factor;
	return 0;
}

NUTATE_API int nutate_unit_si(const char *unit, char *buf, size_t cap,
			      nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	nt_unit u;
	char si[64];
	if (nt_unit_parse(api_unit(unit), &u, err->msg, sizeof err->msg))
		return -1;
	nt_dim_si_unit(u.dim, si, sizeof si);
	return snprintf(buf, cap, "%s", si);
}

NUTATE_API int nutate_unit_factor_like(const char *unit, const char *like,
				       double *si_per_unit, nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	nt_unit u, w;
	char a[64], b[64];
	if (nt_unit_parse(api_unit(unit), &u, err->msg, sizeof err->msg) ||
	    nt_unit_parse(api_unit(like), &w, err->msg, sizeof err->msg))
		return NT_EINVAL;
	if (!nt_dim_equal(u.dim, w.dim))
		return nt_err_set(err, "'%s' is %s, expected %s", unit,
				  nt_dim_name(u.dim, a, sizeof a),
				  nt_dim_name(w.dim, b, sizeof b));
	*si_per_unit = u.factor;
	return 0;
}

NUTATE_API const char *nutate_unit_dimension(const char *unit, char *buf,
					     size_t len)
{
	NT_CALL_SCOPE;
	nt_unit u;
	char msg[256];
	if (nt_unit_parse(api_unit(unit), &u, msg, sizeof msg))
		return NULL;
	return nt_dim_name(u.dim, buf, len);
}
