/* table.c - aerodynamic coefficients tabulated over Mach and the total
 * angle of attack in a CSV file (docs/aero.md), for bodies of revolution
 * in the aerodynamic plane (the plane of the body x axis and the air
 * velocity):
 *
 *   force   qS (-CA x - CN n)          or  qS (-CD v + CL l)
 *   moment  qS L (Cl x + Cm e) + qS L (L / 2V) (Clp p, Cmq q, Cnr r)
 *
 * with, in body axes, the air velocity v = (cos a, sin a sin phi,
 * sin a cos phi), a the total angle of attack and phi = theta_v =
 * atan2(v2, v3); n = (0, sin phi, cos phi) the crossflow direction,
 * l = (sin a, -cos a sin phi, -cos a cos phi) the lift direction and
 * e = (0, cos phi, -sin phi) the nose-up axis (Cm < 0 restores).  The
 * rates p, q, r are relative to the air mass.  Multilinear interpolation
 * on the grid; outside it, clamp to the edge or fail (`outside`).  The
 * file is read and checked once, in create(); eval() only interpolates. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"
#include "table_csv.h"

#define DEG (180 / M_PI)

/* The coefficient columns a file may have; absent ones are zero. */
enum { C_CA, C_CN, C_CD, C_CL, C_CM, C_CL_ROLL, C_CLP, C_CMQ, C_CNR,
       N_COEF };
static const char *const coef_names[N_COEF] = {
	"CA", "CN", "CD", "CL", "Cm", "Cl", "Clp", "Cmq", "Cnr",
};

enum { OUTSIDE_CLAMP, OUTSIDE_ERROR };
static const char *const outside_choices[] = { "clamp", "error", NULL };

typedef struct axis {
	size_t n;
	double *x; /* strictly increasing; n = 1: no dependence */
} axis;

typedef struct table {
	nt_instance base;
	char file[256];
	double area, length, min_airspeed; /* m^2, m, m/s */
	int outside;
	int wind_axes;     /* CD, CL rather than CA, CN */
	axis mach, alpha;  /* alpha in deg */
	double *coef[N_COEF]; /* mach.n x alpha.n, alpha fastest; NULL: 0 */
} table;

static const nt_param params[] = {
	{ .key = "file", .type = NT_P_STRING, .flags = NT_P_REQUIRED,
	  .doc = "the CSV file of coefficients (docs/aero.md): a header row "
		 "naming the columns (alpha_deg, optional mach, and CA CN or "
		 "CD CL, Cm, Cl, Clp, Cmq, Cnr), then one row per grid point; "
		 "a relative path is relative to the config file's directory" },
	{ .key = "reference_area", .type = NT_P_REAL, .unit = "ft^2",
	  .flags = NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE,
	  .min = 0, .max = INFINITY, .doc = "reference area S" },
	{ .key = "reference_length", .type = NT_P_REAL, .unit = "ft",
	  .flags = NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE,
	  .min = 0, .max = INFINITY,
	  .doc = "reference length L: moments are qbar S L C, and the "
		 "damping derivatives are per radian of omega L / 2V" },
	{ .key = "outside", .type = NT_P_ENUM, .default_value = "clamp",
	  .choices = outside_choices,
	  .doc = "beyond the table's Mach or angle of attack: clamp (the "
		 "coefficients of the nearest edge) or error (the run fails, "
		 "naming Mach and alpha)" },
	{ .key = "min_airspeed", .type = NT_P_REAL, .unit = "ft/s",
	  .default_value = "0.5 ft/s", .flags = NT_P_RANGE, .min = 0,
	  .max = INFINITY,
	  .doc = "lower limit on the airspeed V in the damping terms' "
		 "L / 2V" },
	{ 0 },
};

static void destroy(nt_instance *base)
{
	table *self = (table *)base;
	if (!self)
		return;
	free(self->mach.x);
	free(self->alpha.x);
	for (int k = 0; k < N_COEF; k++)
		free(self->coef[k]);
	free(self);
}

static int fail(nt_err *err, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

static int fail(nt_err *err, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
	return NT_EINVAL;
}

/* Which column is which; every column must be known. */
static int map_columns(table *self, const csv_table *t, long *mach,
		       long *alpha, long col[N_COEF], nt_err *err)
{
	const char *f = self->file;
	*mach = csv_column(t, "mach");
	*alpha = csv_column(t, "alpha_deg");
	int any = 0;
	for (int k = 0; k < N_COEF; k++)
		any |= (col[k] = csv_column(t, coef_names[k])) >= 0;
	for (size_t i = 0; i < t->n_cols; i++) {
		int known = (long)i == *mach || (long)i == *alpha;
		for (int k = 0; k < N_COEF; k++)
			known |= (long)i == col[k];
		if (!known)
			return fail(err, "%s:%zu: column %zu (%.64s): unknown "
				    "column (known: mach, alpha_deg, CA, CN, "
				    "CD, CL, Cm, Cl, Clp, Cmq, Cnr; case "
				    "matters)", f, t->header_line, i + 1,
				    t->names[i]);
	}
	if (*alpha < 0)
		return fail(err, "%s:%zu: no alpha_deg column (the total angle "
			    "of attack in deg: with mach, which is optional, "
			    "the table's independent variables)", f,
			    t->header_line);
	if (!any)
		return fail(err, "%s:%zu: no coefficient column (CA, CN, CD, "
			    "CL, Cm, Cl, Clp, Cmq, Cnr)", f, t->header_line);
	int body = col[C_CA] >= 0 || col[C_CN] >= 0;
	int wind = col[C_CD] >= 0 || col[C_CL] >= 0;
	if (body && wind)
		return fail(err, "%s:%zu: give the force as CA and CN (body "
			    "axes) or as CD and CL (wind axes), not both", f,
			    t->header_line);
	self->wind_axes = wind;
	return 0;
}

/* The grid: rows by increasing Mach, and within each Mach by strictly
 * increasing angle of attack, the same angles for every Mach. */
static int read_grid(table *self, const csv_table *t, long mach, long alpha,
		     nt_err *err)
{
	const char *f = self->file;
	size_t nc = t->n_cols, rows = t->n_rows, na = 0;
#define CELL(r, c) (t->v[(r) * nc + (size_t)(c)])
#define MACH(r) (mach >= 0 ? CELL(r, mach) : 0.0)
	for (size_t r = 0; r < rows; r++) {
		double a = CELL(r, alpha), m = MACH(r);
		if (!(a >= 0 && a <= 180))
			return fail(err, "%s:%zu: column %ld (alpha_deg): %.17g "
				    "is outside 0 to 180 deg (the total angle "
				    "of attack)", f, t->line[r], alpha + 1, a);
		if (!(m >= 0))
			return fail(err, "%s:%zu: column %ld (mach): %.17g is "
				    "negative", f, t->line[r], mach + 1, m);
	}
	while (na < rows && MACH(na) == MACH(0))
		na++;
	size_t nm = 1, start = 0; /* Mach blocks; the current one's first row */
	for (size_t r = 1; r <= rows; r++) {
		int new_block = r == rows || MACH(r) != MACH(r - 1);
		if (new_block && r - start != na)
			return fail(err, "%s:%zu: mach %.17g (lines %zu to %zu) "
				    "has %zu angle(s) of attack, but the first "
				    "Mach (%.17g, lines %zu to %zu) has %zu: the "
				    "grid is not rectangular", f, t->line[start],
				    MACH(start), t->line[start], t->line[r - 1],
				    r - start, MACH(0), t->line[0],
				    t->line[na - 1], na);
		if (r == rows)
			break;
		double m = MACH(r), a = CELL(r, alpha);
		if (new_block && !(m > MACH(r - 1)))
			return fail(err, "%s:%zu: mach %.17g is below the %.17g "
				    "of line %zu: list the rows by increasing "
				    "Mach, and within each Mach by increasing "
				    "alpha_deg", f, t->line[r], m, MACH(r - 1),
				    t->line[r - 1]);
		if (new_block) {
			start = r;
			nm++;
		} else if (!(a > CELL(r - 1, alpha))) {
			return fail(err, "%s:%zu: alpha_deg %.17g is not above "
				    "the %.17g of line %zu: the angles of attack "
				    "must increase strictly within each Mach", f,
				    t->line[r], a, CELL(r - 1, alpha),
				    t->line[r - 1]);
		}
		size_t j = r - start;
		if (start > 0 && j < na && a != CELL(j, alpha))
			return fail(err, "%s:%zu: alpha_deg %.17g at mach %.17g, "
				    "where the first Mach has %.17g (line %zu): "
				    "every Mach needs the same angles of attack "
				    "(the grid is not rectangular)", f,
				    t->line[r], a, m, CELL(j, alpha),
				    t->line[j]);
	}
	self->mach = (axis){ nm, malloc(nm * sizeof(double)) };
	self->alpha = (axis){ na, malloc(na * sizeof(double)) };
	if (!self->mach.x || !self->alpha.x)
		return fail(err, "out of memory");
	for (size_t i = 0; i < nm; i++)
		self->mach.x[i] = MACH(i * na);
	for (size_t j = 0; j < na; j++)
		self->alpha.x[j] = CELL(j, alpha);
#undef MACH
#undef CELL
	return 0;
}

/* The table's file, through the host when it keeps the files plugins
 * read (ABI 1.3: a campaign that re-creates this plugin at every run reads
 * it once), else from the file itself. */
static int read_table(const nt_host *host, const char *path, csv_table *t,
		      nt_err *err)
{
	char msg[sizeof err->msg];
	int rc;
	if (NT_HOST_HAS_READ_FILE(host)) {
		size_t n;
		const char *text = host->read_file(host, path, CSV_MAX_BYTES,
						   &n, err);
		if (!text)
			return NT_EINVAL;
		rc = csv_read_text(path, text, n, t, msg, sizeof msg);
	} else {
		rc = csv_read(path, t, msg, sizeof msg);
	}
	if (rc)
		memcpy(err->msg, msg, sizeof msg);
	return rc ? NT_EINVAL : 0;
}

static int load_file(const nt_host *host, table *self, nt_err *err)
{
	csv_table t;
	if (read_table(host, self->file, &t, err))
		return NT_EINVAL;
	long mach, alpha, col[N_COEF];
	int rc = map_columns(self, &t, &mach, &alpha, col, err);
	if (rc == 0)
		rc = read_grid(self, &t, mach, alpha, err);
	for (int k = 0; rc == 0 && k < N_COEF; k++) {
		if (col[k] < 0)
			continue;
		if (!(self->coef[k] = malloc(t.n_rows * sizeof(double)))) {
			rc = fail(err, "out of memory");
			break;
		}
		for (size_t r = 0; r < t.n_rows; r++)
			self->coef[k][r] = t.v[r * t.n_cols + (size_t)col[k]];
	}
	csv_free(&t);
	return rc;
}

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	table *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	const char *file = host->get_string(cfg, "file");
	const char *outside = host->get_string(cfg, "outside");
	if (!file || !outside ||
	    host->get_real(cfg, "reference_area", &self->area) ||
	    host->get_real(cfg, "reference_length", &self->length) ||
	    host->get_real(cfg, "min_airspeed", &self->min_airspeed)) {
		free(self);
		return fail(err, "cannot read parameters");
	}
	if (strlen(file) >= sizeof self->file) {
		free(self);
		(void)NT_REFUSE_KEY(host, cfg, "file", 0);
		return fail(err, "file: the path is longer than %zu characters",
			    sizeof self->file - 1);
	}
	strcpy(self->file, file);
	self->outside = strcmp(outside, "error") == 0 ? OUTSIDE_ERROR
						      : OUTSIDE_CLAMP;
	int rc = load_file(host, self, err);
	if (rc) { /* the file named by the key (its own lines in the message) */
		(void)NT_REFUSE_KEY(host, cfg, "file", 0);
		destroy(&self->base);
		return rc;
	}
	*out = &self->base;
	return NT_OK;
}

/* Interval i and weight u of x on a: x = (1-u) a[i] + u a[i+1], clamped
 * to the ends.  1 when x is outside (and the axis has several values). */
static int locate(const axis *a, double x, size_t *i, double *u)
{
	size_t n = a->n;
	*i = 0;
	*u = 0;
	if (n == 1)
		return 0;
	if (!(x >= a->x[0]))
		return 1; /* below, or NaN */
	if (x >= a->x[n - 1]) {
		*i = n - 2;
		*u = 1;
		return x > a->x[n - 1];
	}
	size_t lo = 0, hi = n - 1; /* a[lo] <= x < a[hi] */
	while (hi - lo > 1) {
		size_t mid = lo + (hi - lo) / 2;
		if (a->x[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	*i = lo;
	*u = (x - a->x[lo]) / (a->x[lo + 1] - a->x[lo]);
	return 0;
}

/* The interpolated coefficients at (mach, alpha_deg). */
static int coefficients(const table *self, double mach, double alpha_deg,
			double c[N_COEF], nt_err *err)
{
	size_t i, j;
	double u, w;
	int out_m = locate(&self->mach, mach, &i, &u);
	int out_a = locate(&self->alpha, alpha_deg, &j, &w);
	if ((out_m || out_a) && self->outside == OUTSIDE_ERROR) {
		const axis *m = &self->mach, *a = &self->alpha;
		snprintf(err->msg, sizeof err->msg, "Mach %.6g, alpha %.6g deg: "
			 "outside the table %.200s (Mach %.6g to %.6g, alpha "
			 "%.6g to %.6g deg; outside = error)", mach, alpha_deg,
			 self->file, m->x[0], m->x[m->n - 1], a->x[0],
			 a->x[a->n - 1]);
		return NT_ERANGE;
	}
	size_t na = self->alpha.n;
	size_t i1 = self->mach.n > 1 ? i + 1 : i, j1 = na > 1 ? j + 1 : j;
	double w00 = (1 - u) * (1 - w), w01 = (1 - u) * w;
	double w10 = u * (1 - w), w11 = u * w;
	for (int k = 0; k < N_COEF; k++) {
		const double *t = self->coef[k];
		c[k] = t ? w00 * t[i * na + j] + w01 * t[i * na + j1] +
				   w10 * t[i1 * na + j] + w11 * t[i1 * na + j1]
			 : 0;
	}
	return 0;
}

static int eval(const nt_instance *base, const nt_aero_query *q,
		nt_aero_loads *out, nt_err *err)
{
	const table *self = (const table *)base;
	double c[N_COEF];
	int rc = coefficients(self, q->mach, q->alpha * DEG, c, err);
	if (rc)
		return rc;
	double qs = q->dynamic_pressure * self->area, L = self->length;
	double sa = sin(q->alpha), ca = cos(q->alpha);
	double sp = sin(q->theta_v), cp = cos(q->theta_v);
	const double *v = q->velocity_body;
	memset(out, 0, sizeof *out);
	if (self->wind_axes && q->speed > 0) {
		const double lift[3] = { sa, -ca * sp, -ca * cp };
		for (int i = 0; i < 3; i++)
			out->force[i] = qs * (-c[C_CD] * v[i] / q->speed +
					      c[C_CL] * lift[i]);
	} else if (!self->wind_axes) {
		out->force[0] = -qs * c[C_CA];
		out->force[1] = -qs * c[C_CN] * sp;
		out->force[2] = -qs * c[C_CN] * cp;
	}
	double vd = fmax(q->speed, self->min_airspeed); /* 0 only at rest */
	double k = vd > 0 ? qs * L * L / (2 * vd) : 0;
	const double *w = q->omega_air;
	out->moment[0] = qs * L * c[C_CL_ROLL] + k * c[C_CLP] * w[0];
	out->moment[1] = qs * L * c[C_CM] * cp + k * c[C_CMQ] * w[1];
	out->moment[2] = -qs * L * c[C_CM] * sp + k * c[C_CNR] * w[2];
	return NT_OK;
}

static const nt_aero_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_AERO,
	.eval = eval,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_AERO,
	.name = "table",
	.version = "1.0",
	.doc = "coefficients tabulated over Mach and total angle of attack in "
	       "a CSV file, multilinear interpolation, rate damping",
	.params = params,
	.create = create,
	.destroy = destroy,
	.ops = &ops,
	.flags = NT_PLUGIN_NO_HOST_DATA, /* reads no vehicle, no planet */
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
