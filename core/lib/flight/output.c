/* output.c - trajectory.csv and summary.ini. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "error.h"
#include "nutate/rotation.h"
#include "model.h"
#include "numtext.h"
#include "output.h"
#include "physics.h"
#include "quote.h"
#include "units.h"

#define FT 0.3048
#define DEG (180 / M_PI)

typedef struct units {
	const char *length, *speed, *pressure, *momentum;
	double length_f, speed_f, pressure_f, momentum_f; /* SI per unit */
	int imperial;
	int body; /* a [mass] plugin flies: each state says its body */
} units;

static units units_of(int imperial)
{
	return (units){ nt_out_column_unit(NT_COL_LENGTH, imperial),
			nt_out_column_unit(NT_COL_SPEED, imperial),
			nt_out_column_unit(NT_COL_PRESSURE, imperial),
			nt_out_column_unit(NT_COL_MOMENTUM, imperial),
			nt_out_column_scale(NT_COL_LENGTH, imperial),
			nt_out_column_scale(NT_COL_SPEED, imperial),
			nt_out_column_scale(NT_COL_PRESSURE, imperial),
			nt_out_column_scale(NT_COL_MOMENTUM, imperial),
			imperial, 0 };
}

/* ---- a row: text appended to the rows not yet written ----
 * Every number is written with the fewest digits that read back as the
 * double the flight holds (nutate_format_shortest): a trajectory file is
 * the flight's state exactly, and costs no multi-precision printf.  The
 * rows are written straight into out->rows and go to the file a few
 * dozen at a time (flush_rows): one fwrite a row was about 240
 * instructions, a fortieth of the row. */

enum { ROW_MAX = 4096, ROWS_BUFFER = 8 * ROW_MAX };

typedef struct row_text {
	char *s; /* ROW_MAX bytes of room */
	size_t n;
} row_text;

/* The number v at p as a row's cell (nt_write_cells); past it.  A
 * number's text is at most 24 bytes, and its writer may use 48: the room
 * is checked once, for the whole row, by ROW_MAX. */
static char *number_at(char *p, double v)
{
	return nt_write_cells(p, &v, 1);
}

static void row_number(row_text *r, double v)
{
	r->n = (size_t)(number_at(r->s + r->n, v) - r->s);
}

static void row_char(row_text *r, char c)
{
	r->s[r->n++] = c;
}

/* n numbers v[i] / scale, each after a comma. */
static void row_numbers(row_text *r, const double *v, size_t n, double scale)
{
	for (size_t i = 0; i < n; i++) {
		row_char(r, ',');
		row_number(r, v[i] / scale);
	}
}

/* Text as one CSV cell at p (names come from configs and plugins); past
 * it. */
static char *cell_at(char *p, const char *text)
{
	int n = nutate_quote_csv(p, 256, text, strlen(text));
	if (n < 0 || n >= 256) {
		memcpy(p, "?", 2);
		n = 1;
	}
	return p + n;
}

/* [output] columns = nesc: the columns of the NASA NESC check-case files
 * (tests/data/nesc: README.md, CASES.md section 4), in their order, names
 * and units, so that a trajectory diffs directly against them. */
#define NESC_LBF (0.45359237 * 9.80665)   /* N */
#define NESC_SLUG_FT3 (NESC_LBF / FT / (FT * FT * FT)) /* kg/m^3 */
#define NESC_PSF (NESC_LBF / (FT * FT))   /* Pa */
#define NESC_KNOT (1852.0 / 3600.0)       /* m/s */

static const char *const nesc_header =
	"time,eiPosition_ft_X,eiPosition_ft_Y,eiPosition_ft_Z,"
	"gePosition_ft_X,gePosition_ft_Y,gePosition_ft_Z,"
	"eiVelocity_ft_s_X,eiVelocity_ft_s_Y,eiVelocity_ft_s_Z,"
	"feVelocity_ft_s_X,feVelocity_ft_s_Y,feVelocity_ft_s_Z,"
	"altitudeMsl_ft,longitude_deg,latitude_deg,localGravity_ft_s2,"
	"eulerAngle_deg_Yaw,eulerAngle_deg_Pitch,eulerAngle_deg_Roll,"
	"bodyAngularRateWrtEi_deg_s_Roll,bodyAngularRateWrtEi_deg_s_Pitch,"
	"bodyAngularRateWrtEi_deg_s_Yaw,altitudeRateWrtMsl_ft_min,"
	"speedOfSound_ft_s,airDensity_slug_ft3,ambientPressure_lbf_ft2,"
	"ambientTemperature_dgR,aero_bodyForce_lbf_X,aero_bodyForce_lbf_Y,"
	"aero_bodyForce_lbf_Z,aero_bodyMoment_ftlbf_L,aero_bodyMoment_ftlbf_M,"
	"aero_bodyMoment_ftlbf_N,mach,dynamicPressure_lbf_ft2,"
	"trueAirspeed_nmi_h\n";

/* One row; aero loads that could not be evaluated, and what the
 * atmosphere does not give, are empty cells (a result file holds no
 * NaN). */
static void nesc_row(row_text *row, const nt_event_record *r)
{
	const nutate_conditions *e = &r->env;
	const nt_atmosphere *a = &e->air;
	row_number(row, r->t);
	row_numbers(row, r->state.P, 3, FT);
	row_numbers(row, e->position_fixed, 3, FT);
	row_numbers(row, r->state.V, 3, FT);
	row_numbers(row, e->velocity_ned, 3, FT);
	double geo[4] = { e->altitude / FT, e->longitude * DEG,
			  e->latitude * DEG, e->gravity / FT };
	row_numbers(row, geo, 4, 1);
	row_numbers(row, e->euler, 3, 1 / DEG);
	row_numbers(row, r->state.omega, 3, 1 / DEG);
	/* the atmosphere's 0 "has none" is an empty cell, as is Mach then */
	double air[5] = { -60 * e->velocity_ned[2] / FT, a->speed_of_sound / FT,
			  a->density / NESC_SLUG_FT3, a->pressure / NESC_PSF,
			  a->temperature * 1.8 };
	for (int i = 0; i < 5; i++) {
		row_char(row, ',');
		if (i == 0 || i == 2 || air[i] > 0)
			row_number(row, air[i]);
	}
	if (e->has_aero) {
		row_numbers(row, e->aero.force, 3, NESC_LBF);
		row_numbers(row, e->aero.moment, 3, NESC_LBF * FT);
	} else {
		for (int i = 0; i < 6; i++)
			row_char(row, ',');
	}
	row_char(row, ',');
	if (a->speed_of_sound > 0)
		row_number(row, e->mach);
	double flow[2] = { e->dynamic_pressure / NESC_PSF,
			   e->air_speed / NESC_KNOT };
	row_numbers(row, flow, 2, 1);
}

static int make_dirs(const char *dir, const char *what, nt_err *err)
{
	if (!*dir)
		return nt_err_set(err, "%s is empty: name a directory ('.' for "
				  "the current one)", what);
	char path[512];
	snprintf(path, sizeof path, "%s", dir);
	for (char *p = path + 1; *p; p++) {
		if (*p != '/')
			continue;
		*p = '\0';
		mkdir(path, 0777);
		*p = '/';
	}
	if (mkdir(path, 0777) && errno != EEXIST)
		return nt_err_set(err, "%s '%s': cannot create: %s", what, dir,
				  strerror(errno));
	return 0;
}

static void file_path(const nt_output *out, const char *name, char *buf,
		      size_t len)
{
	snprintf(buf, len, "%s/%s", out->dir, name);
}

/* Every file a run writes in its directory (nutate_output_file): the
 * lock last, as the run holds it while it removes the others, an earlier
 * run's. */
static const char *const run_files[] = { "trajectory.csv",
					 "trajectory.partial.csv",
					 "summary.ini", "summary.ini.tmp",
					 NT_OUTPUT_LOCK };
#define N_RUN_FILES (sizeof run_files / sizeof *run_files)

NUTATE_API const char *nutate_output_file(size_t i)
{
	return i < N_RUN_FILES ? run_files[i] : NULL;
}

/* The directory's lock, held from before the old results go until the
 * new ones are written, so that two runs into one directory never mix
 * their files: the second finds it held and is refused.  -1 with err
 * when another run holds it. */
static int lock_dir(nt_output *out, nt_err *err)
{
	char path[600];
	file_path(out, NT_OUTPUT_LOCK, path, sizeof path);
	int fd = open(path, O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0666);
	if (fd < 0)
		return nt_err_set(err, "%s '%s' is not writable: %s",
				  out->what, out->dir, strerror(errno));
	if (flock(fd, LOCK_EX | LOCK_NB) == 0) {
		out->lock_fd = fd;
		return 0;
	}
	int e = errno;
	if (e == ENOLCK || e == EOPNOTSUPP || e == ENOSYS) {
		out->lock_fd = fd; /* no locks on this file system */
		return 0;
	}
	close(fd);
	if (e == EWOULDBLOCK)
		return nt_err_set(err, "%s '%s' is in use by another run (it "
				  "holds %s): wait for it to end, or choose "
				  "another directory", out->what, out->dir,
				  path);
	return nt_err_set(err, "%s '%s': cannot lock %s: %s", out->what,
			  out->dir, path, strerror(e));
}

static void unlock_dir(nt_output *out)
{
	if (out->lock_fd >= 0)
		close(out->lock_fd);
	out->lock_fd = -1;
}

/* The header cell of column c: "name [unit]", "name" for text, and for
 * the formulation index its key, "formulation [0 NAME; 1 NAME]". */
static void header_cell(FILE *f, const nt_out_column *c, const nt_model *m,
			int imperial)
{
	if (c->kind == NT_COL_TEXT) {
		fputs(c->name, f);
		return;
	}
	if (c != &nt_out_columns[NT_COLUMN_FORMULATION]) {
		fprintf(f, "%s [%s]", c->name, nt_out_column_unit(c->kind,
								   imperial));
		return;
	}
	char key[1024];
	size_t n = (size_t)snprintf(key, sizeof key, "%s [", c->name);
	for (size_t i = 0; i < m->n_forms && n < sizeof key; i++)
		n += (size_t)snprintf(key + n, sizeof key - n, "%s%zu %s",
				      i ? "; " : "", i, m->forms[i].name);
	if (n < sizeof key)
		snprintf(key + n, sizeof key - n, "]");
	/* a formulation's name is the config's: one CSV cell whatever it
	 * holds */
	char cell[2100];
	int q = nutate_quote_csv(cell, sizeof cell, key, strlen(key));
	fputs(q > 0 && (size_t)q < sizeof cell ? cell : c->name, f);
}

static void number_runs(nt_output *out);

/* out's conversions of the chosen columns to the file's units (see
 * output.h).  A unit of 1 SI is left out: x / 1 is x, to the bit. */
static void column_units(nt_output *out)
{
	const nt_settings *s = out->settings;
	int any_text = 0;
	out->in_table_order = 1;
	for (size_t k = 0; k < s->n_columns; k++) {
		nt_column_kind kind = nt_out_columns[s->columns[k]].kind;
		double scale = nt_out_column_scale(kind, out->imperial);
		out->in_table_order &= s->columns[k] == k;
		out->unit_divisor[k / 2][k % 2] = 1;
		out->unit_factor[k / 2][k % 2] = 1;
		any_text |= kind == NT_COL_TEXT;
		if (kind == NT_COL_DEG) {
			out->in_degrees[out->n_in_degrees++] = (unsigned char)k;
			out->unit_factor[k / 2][k % 2] =
				nt_out_column_in_file(kind, 1, 1);
		} else if (kind != NT_COL_TEXT && scale != 1) {
			out->divisor[out->n_divided] = scale;
			out->divided[out->n_divided++] = (unsigned char)k;
			out->unit_divisor[k / 2][k % 2] = scale;
		}
	}
	/* a text column's place holds no number to convert */
	out->all_convert = !any_text &&
			   2 * (out->n_divided + out->n_in_degrees) > s->n_columns;
}

/* The n numbers x of a row to the file's units, each divided by its
 * divisor and multiplied by its factor, two at a time in the lanes of a
 * vector, four a turn of the loop. */
static void all_to_file_units(double *x, const nt_output *out, size_t n)
{
	const nt_pair *d = out->unit_divisor, *f = out->unit_factor;
	size_t j = 0;
	for (; 2 * j + 4 <= n; j += 2) {
		nt_pair a[2];
		memcpy(a, x + 2 * j, sizeof a);
		a[0] = a[0] / d[j] * f[j];
		a[1] = a[1] / d[j + 1] * f[j + 1];
		memcpy(x + 2 * j, a, sizeof a);
	}
	if (2 * j + 2 <= n) {
		nt_pair a;
		memcpy(&a, x + 2 * j, sizeof a);
		a = a / d[j] * f[j];
		memcpy(x + 2 * j, &a, sizeof a);
		j++;
	}
	if (2 * j < n)
		x[2 * j] = x[2 * j] / d[j][0] * f[j][0];
}

int nt_output_open(nt_output *out, const nt_settings *s, const nt_model *m,
		   nt_err *err)
{
	*out = (nt_output){ .imperial = s->imperial, .settings = s,
			    .model = m, .lock_fd = -1,
			    .what = strcmp(s->output_dir,
					   m->settings.output_dir)
					    ? "output directory"
					    : "[output] directory" };
	snprintf(out->dir, sizeof out->dir, "%s", s->output_dir);
	if (make_dirs(out->dir, out->what, err) || lock_dir(out, err))
		return NT_EINVAL;
	char path[600];
	for (size_t i = 0; i + 1 < N_RUN_FILES; i++) { /* the lock stays */
		file_path(out, run_files[i], path, sizeof path);
		if (unlink(path) && errno != ENOENT) {
			nt_err_set(err, "%s '%s': cannot remove the old %s: "
				   "%s", out->what, out->dir, path,
				   strerror(errno));
			unlock_dir(out);
			return NT_EINVAL;
		}
	}
	if (!(out->rows = malloc(ROWS_BUFFER))) {
		unlock_dir(out);
		return nt_err_set(err, "out of memory");
	}
	file_path(out, "trajectory.partial.csv", path, sizeof path);
	if (!(out->trajectory = fopen(path, "we"))) {
		free(out->rows);
		out->rows = NULL;
		nt_err_set(err, "%s '%s' is not writable: %s", out->what,
			   out->dir, strerror(errno));
		unlock_dir(out);
		return NT_EINVAL;
	}
	if (s->nesc_columns) {
		fputs(nesc_header, out->trajectory);
		return 0;
	}
	column_units(out);
	for (size_t k = 0; k < s->n_columns; k++) {
		const nt_out_column *c = &nt_out_columns[s->columns[k]];
		out->any_amplitude |= s->columns[k] >= NT_OUT_DEFAULT &&
				      s->columns[k] < NT_OUT_AMPLITUDES_END;
		out->any_reentry |= s->columns[k] >= NT_OUT_AMPLITUDES_END;
		if (k)
			fputc(',', out->trajectory);
		header_cell(out->trajectory, c, m, out->imperial);
	}
	fputc('\n', out->trajectory);
	number_runs(out);
	return 0;
}

/* The thesis' amplitudes and phases (spec, "Angular momentum
 * transformation") of the canonical state, in SI: the quaternion pairs
 * (q1, q4) and (q2, q3), and H = I omega in body axes. */
static void amplitudes(double v[7], const nt_event_record *r,
		       const nt_vehicle *veh)
{
	const double *q = r->state.q, *w = r->state.omega;
	double h[3];
	for (int i = 0; i < 3; i++)
		h[i] = veh->inertia[i][0] * w[0] + veh->inertia[i][1] * w[1] +
		       veh->inertia[i][2] * w[2];
	v[0] = hypot(q[0], q[3]);
	v[1] = atan2(q[0], q[3]);
	v[2] = hypot(q[1], q[2]);
	v[3] = atan2(q[2], q[1]);
	v[4] = h[0];
	v[5] = hypot(h[1], h[2]);
	v[6] = atan2(h[1], h[2]);
}

/* Heading, sideslip and bank of the flight (NaN where undefined). */
static void flight_angles(double v[3], const nutate_conditions *e)
{
	const double *n = e->velocity_ned, *b = e->velocity_body;
	double horizontal = hypot(n[0], n[1]);
	v[0] = v[1] = v[2] = NAN;
	if (horizontal > 1e-12 * e->speed && horizontal > 0)
		v[0] = atan2(n[1], n[0]) + (n[1] < 0 ? 2 * M_PI : 0);
	double va = nt_norm3(b);
	if (!(va > 0))
		return;
	v[1] = asin(fmax(-1, fmin(1, b[1] / va)));
	/* the wind axes in body axes: x along the air velocity, z in the
	 * body's x-z plane; then both in NED */
	double a = atan2(b[2], b[0]);
	double xw[3] = { b[0] / va, b[1] / va, b[2] / va };
	double zw[3] = { -sin(a), 0, cos(a) }, yw[3], m[3][3], x[3], y[3];
	nt_cross3(zw, xw, yw);
	nt_euler_to_matrix(e->euler, m);
	nt_mat_t_vec(NT_CMAT(m), xw, x);
	nt_mat_t_vec(NT_CMAT(m), yw, y);
	double h = hypot(x[0], x[1]);
	if (!(h > 1e-9))
		return;
	/* the zero-bank axes: y0 horizontal, z0 = x0 x y0 */
	double y0[3] = { -x[1] / h, x[0] / h, 0 }, z0[3];
	nt_cross3(x, y0, z0);
	v[2] = atan2(nt_dot3(y, z0), nt_dot3(y, y0));
}

/* The re-entry and body columns in SI (NaN for what the run cannot
 * give). */
static void reentry_values(double v[NT_OUT_REENTRY], const nt_event_record *r,
			   const nt_settings *s)
{
	const nutate_conditions *e = &r->env;
	v[0] = e->has_aero ? nt_norm3(e->aero.force) / r->body.mass : NAN;
	flight_angles(v + 1, e);
	v[4] = s->nose_radius > 0 ? nt_sutton_graves(s->heating_constant,
						     e->air.density,
						     e->air_speed,
						     s->nose_radius)
				  : NAN;
	v[5] = s->nose_radius > 0 ? r->heat_load : NAN;
	v[6] = r->body.mass;
	for (int i = 0; i < 3; i++)
		v[7 + i] = r->body.inertia[i][i];
	v[10] = r->body.cm[0];
}

void nt_column_values(double v[NT_OUT_COLUMNS], const nt_event_record *r,
		      const nt_model *m, int with_amplitudes,
		      int with_reentry)
{
	const nt_settings *s = &m->settings;
	const nt_vehicle *veh = &r->body;
	const nutate_conditions *e = &r->env;
	const nt_canonical *c = &r->state;
	double head[10] = { r->t, e->altitude, e->latitude, e->longitude,
			    r->downrange, e->speed, e->flight_path_angle,
			    e->alpha, e->dynamic_pressure, e->mach };
	memcpy(v, head, sizeof head);
	memcpy(v + 10, c->P, 3 * sizeof *v);
	memcpy(v + 13, c->V, 3 * sizeof *v);
	memcpy(v + 16, c->q, 4 * sizeof *v);
	memcpy(v + 20, c->omega, 3 * sizeof *v);
	v[23] = e->inertial_speed;
	memcpy(v + 24, e->velocity_ned, 3 * sizeof *v);
	memcpy(v + 27, e->euler, 3 * sizeof *v);
	v[30] = e->gravity;
	v[NT_COLUMN_FORMULATION] = nt_model_find_formulation(m, r->formulation);
	v[32] = r->step;
	v[NT_COLUMN_EVENT] = r->name[0] != '\0';
	if (with_amplitudes)
		amplitudes(v + NT_OUT_DEFAULT, r, veh);
	if (with_reentry)
		reentry_values(v + NT_OUT_AMPLITUDES_END, r, s);
}

void nt_column_unknowns(double v[NT_OUT_COLUMNS], const nt_event_record *r)
{
	if (!(r->env.air.speed_of_sound > 0))
		v[9] = NAN; /* mach */
	if (!(r->env.air_speed > 0))
		v[7] = NAN; /* angle_of_attack */
}

static int is_name_column(unsigned i)
{
	return i == NT_COLUMN_FORMULATION_NAME || i == NT_COLUMN_EVENT_NAME;
}

/* The chosen columns of row r (trajectory.csv's header): their numbers
 * in the file's units first, then the text, each run of numbers between
 * the name cells by one call of the cell writer, which runs the number
 * writer inline. */
static void chosen_row(row_text *row, const nt_event_record *r,
		       const nt_output *out)
{
	const nt_settings *s = out->settings;
	double v[NT_OUT_COLUMNS], chosen[NT_OUT_COLUMNS], *file = v;
	nt_column_values(v, r, out->model, out->any_amplitude,
			 out->any_reentry);
	nt_column_unknowns(v, r);
	size_t n = s->n_columns;
	if (!out->in_table_order) {
		for (size_t k = 0; k < n; k++)
			chosen[k] = v[s->columns[k]];
		file = chosen;
	}
	/* to the file's units (as nt_out_column_in_file converts them) */
	if (out->all_convert) {
		all_to_file_units(file, out, n);
	} else {
		for (size_t j = 0; j < out->n_divided; j++)
			file[out->divided[j]] /= out->divisor[j];
		for (size_t j = 0; j < out->n_in_degrees; j++) {
			double *x = &file[out->in_degrees[j]];
			*x = nt_out_column_in_file(NT_COL_DEG, *x, 1);
		}
	}
	char *p = row->s + row->n;
	for (size_t k = 0; k < n;) {
		if (k)
			*p++ = ',';
		size_t end = out->run_end[k];
		if (end == 0) { /* a name column */
			p = cell_at(p, s->columns[k] == NT_COLUMN_EVENT_NAME
					       ? r->name
					       : r->formulation);
			k++;
			continue;
		}
		p = nt_write_cells(p, file + k, end - k);
		k = end;
	}
	row->n = (size_t)(p - row->s);
}

/* out->run_end of the chosen columns (see output.h), from the last: a
 * number column's run ends where the next column's does, unless that is
 * a name column or there is none. */
static void number_runs(nt_output *out)
{
	const nt_settings *s = out->settings;
	for (size_t k = s->n_columns; k-- > 0;) {
		size_t next = k + 1;
		int goes_on = next < s->n_columns && out->run_end[next];
		if (is_name_column(s->columns[k]))
			out->run_end[k] = 0;
		else
			out->run_end[k] = goes_on ? out->run_end[next]
						  : (unsigned char)next;
	}
}

/* The rows held in out->rows to the trajectory file. */
static int flush_rows(nt_output *out, nt_err *err)
{
	FILE *f = out->trajectory;
	size_t n = out->rows_used;
	out->rows_used = 0;
	if (fwrite(out->rows, 1, n, f) != n || ferror(f))
		return nt_err_set(err, "cannot write %s/trajectory.partial.csv: "
				  "%s", out->dir, strerror(errno));
	return 0;
}

static int write_row(void *ctx, const nt_event_record *r, nt_err *err)
{
	nt_output *out = ctx;
	/* every record a flight hands on was found finite as it was made
	 * (sim_record), so it is not tested again here; at most 48 numbers
	 * of 24 bytes and two cells of 256 fit ROW_MAX */
	if (out->rows_used > ROWS_BUFFER - ROW_MAX && flush_rows(out, err))
		return NT_EFAIL;
	row_text row = { out->rows + out->rows_used, 0 };
	if (out->settings->nesc_columns)
		nesc_row(&row, r);
	else
		chosen_row(&row, r, out);
	row_char(&row, '\n');
	out->rows_used += row.n;
	return 0;
}

nt_observer nt_output_observer(nt_output *out)
{
	return (nt_observer){ write_row, out, 0, 0, 0 };
}

static void vector_line(FILE *f, const char *key, const double *v, size_t n,
			double scale, const char *unit)
{
	fprintf(f, "%s =", key);
	for (size_t i = 0; i < n; i++)
		fprintf(f, " %.15g", v[i] / scale);
	fprintf(f, "%s%s\n", *unit ? " " : "", unit);
}

/* The body of a state whose mass properties vary: its mass, moments of
 * inertia and centre of mass along body x. */
static void body_lines(FILE *f, const nt_vehicle *b, units u)
{
	const char *mass = u.imperial ? "slug" : "kg";
	const char *inertia = u.imperial ? "slug*ft^2" : "kg*m^2";
	double m = b->mass, d[3];
	nt_unit_from_si(mass, b->mass, &m);
	for (int i = 0; i < 3; i++)
		nt_unit_from_si(inertia, b->inertia[i][i], &d[i]);
	fprintf(f, "mass = %.12g %s\n", m, mass);
	vector_line(f, "inertia", d, 3, 1, inertia);
	fprintf(f, "cm_x = %.12g %s\n", b->cm[0] / u.length_f, u.length);
}

static void state_section(FILE *f, const char *section,
			  const nt_event_record *r, units u)
{
	const nutate_conditions *e = &r->env;
	fprintf(f, "\n[%s]\n", section);
	fprintf(f, "time = %.12g s\n", r->t);
	fprintf(f, "altitude = %.12g %s\n", e->altitude / u.length_f, u.length);
	fprintf(f, "latitude = %.12g deg\n", e->latitude * DEG);
	fprintf(f, "longitude = %.12g deg\n", e->longitude * DEG);
	fprintf(f, "downrange = %.12g %s\n", r->downrange / u.length_f,
		u.length);
	fprintf(f, "speed = %.12g %s\n", e->speed / u.speed_f, u.speed);
	fprintf(f, "flight_path_angle = %.12g deg\n",
		e->flight_path_angle * DEG);
	fprintf(f, "angle_of_attack = %.12g deg\n", e->alpha * DEG);
	fprintf(f, "dynamic_pressure = %.12g %s\n",
		e->dynamic_pressure / u.pressure_f, u.pressure);
	fprintf(f, "inertial_speed = %.12g %s\n", e->inertial_speed / u.speed_f,
		u.speed);
	vector_line(f, "velocity_ned", e->velocity_ned, 3, u.speed_f, u.speed);
	double euler_deg[3] = { e->euler[0] * DEG, e->euler[1] * DEG,
				e->euler[2] * DEG };
	vector_line(f, "euler_angles", euler_deg, 3, 1, "deg");
	vector_line(f, "position", r->state.P, 3, u.length_f, u.length);
	vector_line(f, "velocity", r->state.V, 3, u.speed_f, u.speed);
	vector_line(f, "quaternion", r->state.q, 4, 1, "");
	vector_line(f, "body_rates", r->state.omega, 3, 1, "rad/s");
	nt_ini_line(f, "formulation", r->formulation);
	fprintf(f, "step = %.12g s\n", r->step);
	if (u.body)
		body_lines(f, &r->body, u);
}

/* Event sections are [event.NAME], [event.NAME.2], ... */
static void event_sections(FILE *f, const nt_result *res, units u)
{
	for (size_t i = 0; i < res->n_events; i++) {
		int seen = 1;
		for (size_t k = 0; k < i; k++)
			seen += strcmp(res->events[k].name, res->events[i].name) == 0;
		char name[128];
		if (seen == 1)
			snprintf(name, sizeof name, "event.%s", res->events[i].name);
		else
			snprintf(name, sizeof name, "event.%s.%d",
				 res->events[i].name, seen);
		state_section(f, name, &res->events[i], u);
	}
}

/* [vehicle]: the body flown, in the run's units, for what reads a run
 * without its config (the viewer draws the cone and interpolates the
 * attitude with its inertia). */
static void vehicle_section(FILE *f, const nt_vehicle *veh, int imperial)
{
	const char *mass = imperial ? "slug" : "kg";
	const char *inertia = imperial ? "slug*ft^2" : "kg*m^2";
	units u = units_of(imperial);
	double m = veh->mass, d[3], p[3];
	nt_unit_from_si(mass, veh->mass, &m);
	for (int i = 0; i < 3; i++) {
		nt_unit_from_si(inertia, veh->inertia[i][i], &d[i]);
		nt_unit_from_si(inertia, veh->inertia[i / 2][1 + (i + 1) / 2],
				&p[i]); /* I12, I13, I23 */
	}
	fprintf(f, "\n[vehicle]\nmass = %.12g %s\n", m, mass);
	fprintf(f, "length = %.12g %s\n", veh->length / u.length_f, u.length);
	fprintf(f, "diameter = %.12g %s\n", veh->diameter / u.length_f,
		u.length);
	vector_line(f, "inertia", d, 3, 1, inertia);
	vector_line(f, "inertia_products", p, 3, 1, inertia);
}

static void write_summary(FILE *f, const nt_result *res, const char *config,
			  const char *provenance, const nt_output *out)
{
	units u = units_of(out->imperial);
	u.body = out->model && out->model->mass.plugin;
	fprintf(f, "; nutate run summary\n[run]\n");
	fprintf(f, "status = %s\n", nt_run_status_name(res->status));
	if (res->message[0])
		nt_ini_line(f, "message", res->message);
	nt_ini_line(f, "config", config);
	fprintf(f, "rereferences = %lu\n", res->rereferences);
	fprintf(f, "formulation_switches = %lu\n", res->switches);
	vehicle_section(f, &out->settings->vehicle, out->imperial);
	if (res->impacted)
		state_section(f, "impact", &res->impact, u);
	event_sections(f, res, u);
	if (res->has_final)
		state_section(f, "final", &res->final, u);
	fprintf(f, "\n[cost]\n");
	fprintf(f, "rhs_evaluations = %lu\n", res->rhs_evaluations);
	fprintf(f, "steps = %lu\n", res->steps);
	fprintf(f, "rejected_steps = %lu\n", res->rejected_steps);
	fprintf(f, "wall_time = %.6f s\n", res->wall_time);
	fprintf(f, "cpu_time = %.6f s\n", res->cpu_time);
	if (provenance)
		fputs(provenance, f);
}

static int close_trajectory(nt_output *out, const nt_result *res, nt_err *err)
{
	char partial[600], final[600];
	file_path(out, "trajectory.partial.csv", partial, sizeof partial);
	file_path(out, "trajectory.csv", final, sizeof final);
	nt_err flush_err;
	int bad = flush_rows(out, &flush_err) != 0;
	free(out->rows);
	out->rows = NULL;
	bad |= fclose(out->trajectory) != 0;
	out->trajectory = NULL;
	if (bad)
		return nt_err_set(err, "cannot write %s: %s", partial,
				  strerror(errno));
	if (res->status == NT_RUN_COMPLETED && rename(partial, final))
		return nt_err_set(err, "cannot rename %s: %s", partial,
				  strerror(errno));
	return 0;
}

static int summary_file(nt_output *out, const nt_result *res,
			const char *config, const char *provenance,
			nt_err *err)
{
	char tmp[600], final[600];
	file_path(out, "summary.ini.tmp", tmp, sizeof tmp);
	file_path(out, "summary.ini", final, sizeof final);
	FILE *f = fopen(tmp, "we");
	if (!f)
		return nt_err_set(err, "cannot write %s: %s", tmp,
				  strerror(errno));
	write_summary(f, res, config, provenance, out);
	int bad = ferror(f);
	bad |= fclose(f) != 0;
	if (bad) {
		int e = errno;
		unlink(tmp);
		return nt_err_set(err, "cannot write %s: %s", final,
				  strerror(e));
	}
	if (rename(tmp, final))
		return nt_err_set(err, "cannot rename %s: %s", tmp,
				  strerror(errno));
	return 0;
}

int nt_output_finish(nt_output *out, nt_result *res, const char *config,
		     const char *provenance, nt_err *err)
{
	int rc = out->trajectory ? close_trajectory(out, res, err) : 0;
	/* (the lock is released below, once the summary is in place) */
	if (rc && res->status == NT_RUN_COMPLETED) {
		res->status = NT_RUN_FAILED;
		nt_msg_format(res->message, sizeof res->message, "output: %s",
			 err->msg);
	}
	nt_err err2 = { 0 };
	int rc2 = summary_file(out, res, config, provenance, &err2);
	if (rc2 && !rc)
		*err = err2;
	else if (rc2) /* both failed (disk full): say both */
		nt_err_wrap(err, "%s; also", err2.msg);
	unlock_dir(out);
	return rc || rc2 ? NT_EFAIL : 0;
}
