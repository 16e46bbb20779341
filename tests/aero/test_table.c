/* test_table.c - the `table` aero plugin, through the real core (config
 * validation, the host) and the plugin's ABI.  Runs in tests/aero, so
 * that the CSV files there are found by their relative names, as a user's
 * would be (relative to the current directory).
 *
 *  - interpolation at and between the grid points of grid.csv against
 *    hand-computed values, and the geometry of the loads (aerodynamic
 *    plane, body and wind axes, damping);
 *  - outside = clamp (the edge's values) and outside = error (NT_ERANGE
 *    from eval, naming Mach and alpha);
 *  - each malformed table of tests/aero/bad_*.csv refused at create()
 *    with a message naming the file, the line and the column (also a
 *    NUL byte, a byte-order mark in a name, inf and overflows), and
 *    files that are not regular files (/dev/zero, a directory, a FIFO);
 *  - the file's own byte-order mark skipped (grid_bom.csv);
 *  - a flight: NESC case 06 with C_D = 0.1 from cd01.csv reproduces the
 *    constant plugin's trajectory to 1e-9 relative. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmocka.h>

#include "fly.h"
#include "model.h"

#define DEG (M_PI / 180)

static const char *const config_head =
	"[simulation]\nend_time = 1 s\nstop_altitude = -1000 ft\n"
	"max_time = 2 s\n"
	"[planet]\nmodel = wgs84\n"
	"[vehicle]\nmass = 1 slug\nlength = 0.5 ft\ndiameter = 0.5 ft\n"
	"inertia = 3.6 3.6 3.6 slug*ft^2\n"
	"[initial]\naltitude = 30000 ft\nvelocity_ned = 0 0 0 ft/s\n"
	"euler_angles = 0 0 0 deg\nbody_rates = 0 0 0 deg/s\n"
	"[atmosphere]\nplugin = us1976\n"
	"[formulation.main]\nplugin = quaternion\n"
	"[policy]\nplugin = fixed\nformulation = main\nstep = 1/64 s\n"
	"[aero]\nplugin = table\nreference_area = 2 m^2\n"
	"reference_length = 0.5 m\n";

static const double S_REF = 2, L_REF = 0.5; /* m^2, m, as configured */

typedef struct loaded {
	nt_model m;
	int rc;
	nt_err err;
} loaded;

static loaded *load(const char *aero_keys)
{
	loaded *l = calloc(1, sizeof *l);
	assert_non_null(l);
	size_t n = strlen(config_head) + strlen(aero_keys) + 1;
	char *text = malloc(n);
	assert_non_null(text);
	snprintf(text, n, "%s%s", config_head, aero_keys);
	nt_model_options opt = { .config_path = "table-test.ini",
				 .config_text = text };
	l->rc = nt_model_load(&l->m, &opt, &l->err);
	free(text);
	return l;
}

static loaded *load_ok(const char *aero_keys)
{
	loaded *l = load(aero_keys);
	if (l->rc)
		print_error("load: %s\n", l->err.msg);
	assert_int_equal(l->rc, 0);
	return l;
}

static void unload(loaded *l)
{
	if (l->rc == 0)
		nt_model_free(&l->m);
	free(l);
}

/* An air velocity of speed V at total angle of attack a (deg) in the
 * aerodynamic plane of roll angle phi (deg), and the query around it. */
static nt_aero_query query(double mach, double a_deg, double phi_deg)
{
	double a = a_deg * DEG, phi = phi_deg * DEG, V = 300;
	nt_aero_query q = {
		.velocity_body = { V * cos(a), V * sin(a) * sin(phi),
				   V * sin(a) * cos(phi) },
		.speed = V, .alpha = a, .theta_v = phi, .density = 0.5,
		.dynamic_pressure = 0.5 * 0.5 * V * V, .mach = mach,
	};
	return q;
}

static int eval(const loaded *l, const nt_aero_query *q, nt_aero_loads *out,
		nt_err *err)
{
	const nt_slot *s = &l->m.aero;
	const nt_aero_ops *ops = s->plugin->desc->ops;
	err->msg[0] = '\0';
	return ops->eval(s->inst, q, out, err);
}

typedef struct coefs {
	double ca, cn, cm, cl, clp, cmq, cnr;
} coefs;

/* The coefficients behind the loads at (mach, alpha): the static ones
 * with phi = 0 and no rates, the damping ones from unit rates. */
static coefs coefficients_at(const loaded *l, double mach, double a_deg)
{
	nt_aero_query q = query(mach, a_deg, 0);
	nt_aero_loads f, g;
	nt_err err;
	int rc = eval(l, &q, &f, &err);
	if (rc)
		print_error("eval at Mach %g, alpha %g: %s\n", mach, a_deg,
			    err.msg);
	assert_int_equal(rc, 0);
	double qs = q.dynamic_pressure * S_REF, qsl = qs * L_REF;
	coefs c = { -f.force[0] / qs, -f.force[2] / qs, f.moment[1] / qsl,
		    f.moment[0] / qsl, 0, 0, 0 };
	assert_true(f.force[1] == 0 && f.moment[2] == 0);
	q.omega_air[0] = 1, q.omega_air[1] = 2, q.omega_air[2] = 3;
	assert_int_equal(eval(l, &q, &g, &err), 0);
	double k = qsl * L_REF / (2 * q.speed);
	c.clp = (g.moment[0] - f.moment[0]) / k;
	c.cmq = (g.moment[1] - f.moment[1]) / (2 * k);
	c.cnr = (g.moment[2] - f.moment[2]) / (3 * k);
	for (int i = 0; i < 3; i++)
		assert_true(g.force[i] == f.force[i]);
	return c;
}

static void expect(const loaded *l, double mach, double a_deg, coefs want)
{
	coefs c = coefficients_at(l, mach, a_deg);
	const double *x = &c.ca, *w = &want.ca;
	static const char *const names[] = { "CA", "CN", "Cm", "Cl", "Clp",
					     "Cmq", "Cnr" };
	for (int i = 0; i < 7; i++) {
		if (fabs(x[i] - w[i]) > 1e-12 * fmax(1, fabs(w[i])))
			print_error("Mach %g, alpha %g: %s = %.15g, expected "
				    "%.15g\n", mach, a_deg, names[i], x[i], w[i]);
		assert_true(fabs(x[i] - w[i]) <= 1e-12 * fmax(1, fabs(w[i])));
	}
}

/* Damping of grid.csv at Mach m: linear in Mach between 0.5, 1 and 2. */
static coefs with_damping(double ca, double cn, double cm, double clp,
			  double cmq)
{
	return (coefs){ ca, cn, cm, 0.001, clp, cmq, cmq };
}

static void test_grid_points(void **state)
{
	(void)state;
	loaded *l = load_ok("file = grid.csv\n");
	expect(l, 0.5, 0, with_damping(0.30, 0, 0, -0.5, -10));
	expect(l, 1, 10, with_damping(0.52, 0.4, -0.02, -1, -20));
	expect(l, 2, 30, with_damping(0.50, 1.2, -0.06, -2, -30));
	expect(l, 0.5, 30, with_damping(0.40, 0.5, -0.03, -0.5, -10));
	expect(l, 2, 0, with_damping(0.40, 0, 0, -2, -30));
	unload(l);
}

static void test_between_points(void **state)
{
	(void)state;
	loaded *l = load_ok("file = grid.csv\n");
	/* cell centres: the mean of the four corners */
	expect(l, 0.75, 20, with_damping(0.465, 0.5, -0.0275, -0.75, -15));
	expect(l, 1.5, 5, with_damping(0.46, 0.175, -0.00875, -1.5, -25));
	/* (1.25, 25): weights 0.75*0.25, 0.75*0.75, 0.25*0.25, 0.25*0.75 */
	expect(l, 1.25, 25, with_damping(0.56625, 0.825, -0.0440625, -1.25,
					 -22.5));
	/* on an edge: linear along it */
	expect(l, 1, 20, with_damping(0.57, 0.65, -0.035, -1, -20));
	expect(l, 0.6, 0, with_damping(0.34, 0, 0, -0.6, -12));
	unload(l);
}

static void test_clamp(void **state)
{
	(void)state;
	loaded *l = load_ok("file = grid.csv\noutside = clamp\n");
	expect(l, 3, 40, with_damping(0.50, 1.2, -0.06, -2, -30));
	expect(l, 0.2, 20, with_damping(0.36, 0.35, -0.02, -0.5, -10));
	expect(l, 0, 0, with_damping(0.30, 0, 0, -0.5, -10)); /* no Mach */
	expect(l, 1, 180, with_damping(0.62, 0.9, -0.05, -1, -20));
	expect(l, 1.5, 90, with_damping(0.56, 1.05, -0.055, -1.5, -25));
	unload(l);
}

static void test_error_outside(void **state)
{
	(void)state;
	loaded *l = load_ok("file = grid.csv\noutside = error\n");
	expect(l, 0.5, 0, with_damping(0.30, 0, 0, -0.5, -10)); /* corners */
	expect(l, 2, 30, with_damping(0.50, 1.2, -0.06, -2, -30));
	expect(l, 0.75, 20, with_damping(0.465, 0.5, -0.0275, -0.75, -15));
	static const double outside[][2] = { { 3, 20 }, { 0.3, 20 },
					     { 1, 40 }, { 0, 0 } };
	for (size_t i = 0; i < 4; i++) {
		nt_aero_query q = query(outside[i][0], outside[i][1], 0);
		nt_aero_loads f;
		nt_err err;
		assert_int_equal(eval(l, &q, &f, &err), NT_ERANGE);
		char mach[32], alpha[32];
		snprintf(mach, sizeof mach, "Mach %g,", outside[i][0]);
		snprintf(alpha, sizeof alpha, "alpha %g deg", outside[i][1]);
		if (!strstr(err.msg, mach) || !strstr(err.msg, alpha) ||
		    !strstr(err.msg, "grid.csv") ||
		    !strstr(err.msg, "outside = error"))
			print_error("message: %s\n", err.msg);
		assert_non_null(strstr(err.msg, mach));
		assert_non_null(strstr(err.msg, alpha));
		assert_non_null(strstr(err.msg, "grid.csv"));
		assert_non_null(strstr(err.msg, "Mach 0.5 to 2"));
		assert_non_null(strstr(err.msg, "alpha 0 to 30 deg"));
	}
	unload(l);
}

/* The loads leave the aerodynamic plane at its roll angle phi. */
static void test_aerodynamic_plane(void **state)
{
	(void)state;
	loaded *l = load_ok("file = grid.csv\n");
	nt_aero_query q = query(1, 10, 30);
	nt_aero_loads f;
	nt_err err;
	assert_int_equal(eval(l, &q, &f, &err), 0);
	double qs = q.dynamic_pressure * S_REF, qsl = qs * L_REF;
	double s = sin(30 * DEG), c = cos(30 * DEG);
	double want_f[3] = { -qs * 0.52, -qs * 0.4 * s, -qs * 0.4 * c };
	double want_m[3] = { qsl * 0.001, qsl * -0.02 * c, -qsl * -0.02 * s };
	for (int i = 0; i < 3; i++) {
		assert_true(fabs(f.force[i] - want_f[i]) <= 1e-12 * qs);
		assert_true(fabs(f.moment[i] - want_m[i]) <= 1e-12 * qsl);
	}
	/* Cm < 0 turns the nose towards the air velocity: d(e_x)/dt, along
	 * M x e_x, points along the crossflow n = (0, sin phi, cos phi). */
	double towards_v = f.moment[2] * s - f.moment[1] * c;
	assert_true(towards_v > 0);
	unload(l);
}

/* Wind axes: drag along -v, lift normal to it in the aerodynamic plane,
 * away from the crossflow; no mach column: the same at every Mach. */
static void test_wind_axes(void **state)
{
	(void)state;
	loaded *l = load_ok("file = wind_axes.csv\noutside = error\n");
	static const double phis[] = { 0, 30, -120 };
	for (size_t k = 0; k < 3; k++) {
		nt_aero_query q = query(k * 1.7, 45, phis[k]);
		nt_aero_loads f;
		nt_err err;
		assert_int_equal(eval(l, &q, &f, &err), 0);
		double qs = q.dynamic_pressure * S_REF, a = 45 * DEG;
		double p = phis[k] * DEG, v[3], lift[3] = { sin(a),
				-cos(a) * sin(p), -cos(a) * cos(p) };
		double drag = 0, lf = 0;
		for (int i = 0; i < 3; i++) {
			v[i] = q.velocity_body[i] / q.speed;
			drag -= f.force[i] * v[i];
			lf += f.force[i] * lift[i];
		}
		assert_true(fabs(drag / qs - 1.5) < 1e-12);
		assert_true(fabs(lf / qs - 0.25) < 1e-12);
		/* the force normal to v points away from the crossflow
		 * (0, sin phi, cos phi), towards the nose */
		double fn[3];
		for (int i = 0; i < 3; i++)
			fn[i] = f.force[i] + drag * v[i];
		assert_true(fn[1] * sin(p) + fn[2] * cos(p) < 0);
		assert_true(fn[0] > 0);
		for (int i = 0; i < 3; i++)
			assert_true(f.moment[i] == 0);
	}
	unload(l);
}

typedef struct bad {
	const char *file;
	const char *words[4];
} bad;

static const bad bad_tables[] = {
	{ "bad_number.csv", { "bad_number.csv:3:", "column 4 (CN)",
			      "'abc' is not a finite number" } },
	{ "bad_nan.csv", { "bad_nan.csv:3:", "column 3 (CA)",
			   "'nan' is not a finite number" } },
	{ "bad_ragged.csv", { "bad_ragged.csv:3:", "3 cells",
			      "the header (line 1) names 4 columns" } },
	{ "bad_no_alpha.csv", { "bad_no_alpha.csv:1:", "no alpha_deg column" } },
	{ "bad_unknown.csv", { "bad_unknown.csv:1:", "column 4 (Cx)",
			       "unknown column" } },
	{ "bad_duplicate.csv", { "bad_duplicate.csv:1:", "column 4 (CA)",
				 "given twice (also column 3)" } },
	{ "bad_no_coefficient.csv", { "bad_no_coefficient.csv:1:",
				      "no coefficient column" } },
	{ "bad_both_forces.csv", { "bad_both_forces.csv:1:", "CA and CN",
				   "CD and CL", "not both" } },
	{ "bad_alpha_order.csv", { "bad_alpha_order.csv:4:", "alpha_deg 10",
				   "is not above the 20 of line 3",
				   "increase strictly" } },
	{ "bad_mach_order.csv", { "bad_mach_order.csv:4:", "mach 0.5",
				  "below the 1 of line 3",
				  "increasing Mach" } },
	{ "bad_not_rectangular.csv", { "bad_not_rectangular.csv:5:",
				       "alpha_deg 20 at mach 1",
				       "first Mach has 10 (line 3)",
				       "not rectangular" } },
	{ "bad_short_block.csv", { "bad_short_block.csv:4:",
				   "mach 1 (lines 4 to 4) has 1 angle(s)",
				   "(0, lines 2 to 3) has 2",
				   "not rectangular" } },
	{ "bad_alpha_range.csv", { "bad_alpha_range.csv:3:", "column 2",
				   "200", "outside 0 to 180" } },
	{ "bad_empty.csv", { "bad_empty.csv:", "no header row" } },
	{ "bad_header_only.csv", { "bad_header_only.csv:",
				   "no data rows after the header (line 1)" } },
	{ "no-such-file.csv", { "no-such-file.csv: cannot read",
				"No such file" } },
	{ "bad_nul.csv", { "bad_nul.csv:3:", "a NUL byte at column 9",
			   "a table is text" } },
	{ "bad_bom_header.csv", { "bad_bom_header.csv:2:", "column 1",
				  "'\\xEF\\xBB\\xBFmach'",
				  "byte-order mark" } },
	{ "bad_inf.csv", { "bad_inf.csv:3:", "column 3 (CA)",
			   "'inf' is not a finite number" } },
	{ "bad_overflow.csv", { "bad_overflow.csv:3:", "column 3 (CA)",
				"'1e999' is not a finite number" } },
	{ "/dev/zero", { "/dev/zero: cannot read",
			 "not a regular file (a character device)" } },
	{ ".", { ".: cannot read", "Is a directory" } },
};

static void test_malformed(void **state)
{
	(void)state;
	for (size_t i = 0; i < sizeof bad_tables / sizeof *bad_tables; i++) {
		const bad *b = &bad_tables[i];
		char keys[256];
		snprintf(keys, sizeof keys, "file = %s\n", b->file);
		loaded *l = load(keys);
		if (l->rc == 0)
			print_error("%s was accepted\n", b->file);
		assert_int_not_equal(l->rc, 0);
		/* the core names the config and the plugin, then our words */
		int ok = strstr(l->err.msg, "table-test.ini") &&
			 strstr(l->err.msg, "plugin 'table'");
		for (int k = 0; k < 4 && b->words[k]; k++)
			ok = ok && strstr(l->err.msg, b->words[k]);
		if (!ok)
			print_error("%s: message: %s\n", b->file, l->err.msg);
		assert_true(ok);
		unload(l);
	}
}

/* A FIFO as the table: refused at once (opening it for reading would
 * wait for a writer). */
static void test_fifo(void **state)
{
	(void)state;
	char dir[] = "/tmp/nutate-test-table-XXXXXX", keys[300];
	assert_non_null(mkdtemp(dir));
	snprintf(keys, sizeof keys, "file = %s/t.csv\n", dir);
	char path[256];
	snprintf(path, sizeof path, "%s/t.csv", dir);
	assert_int_equal(mkfifo(path, 0600), 0);
	loaded *l = load(keys);
	assert_int_not_equal(l->rc, 0);
	assert_non_null(strstr(l->err.msg, "not a regular file (a FIFO)"));
	unload(l);
	unlink(path);
	rmdir(dir);
}

/* The file's own byte-order mark is skipped: the same table. */
static void test_byte_order_mark(void **state)
{
	(void)state;
	loaded *l = load_ok("file = grid_bom.csv\n");
	expect(l, 0.5, 0, with_damping(0.30, 0, 0, -0.5, -10));
	expect(l, 2, 30, with_damping(0.50, 1.2, -0.06, -2, -30));
	unload(l);
}

static double rel(const double *a, const double *b, size_t n)
{
	double d = 0, m = 0;
	for (size_t i = 0; i < n; i++) {
		d = fmax(d, fabs(a[i] - b[i]));
		m = fmax(m, fabs(b[i]));
	}
	return m > 0 ? d / m : d;
}

/* NESC case 06 flown with cd01.csv against the constant plugin. */
static void test_cannonball_flight(void **state)
{
	(void)state;
	flight ref, tab;
	assert_int_equal(fly(&ref, "nesc/case06.ini", NULL, 1), 0);
	assert_int_equal(fly(&tab, "../tests/aero/case06-table.ini", NULL, 1),
			 0);
	assert_int_equal(ref.n_rows, tab.n_rows);
	assert_true(ref.n_rows == 31);
	double worst[5] = { 0 };
	for (size_t i = 0; i < ref.n_rows; i++) {
		const nt_event_record *a = &tab.rows[i], *b = &ref.rows[i];
		assert_true(a->t == b->t);
		double fall[1] = { 30000 * FT - b->env.altitude };
		double da[1] = { fall[0] + (b->env.altitude - a->env.altitude) };
		worst[0] = fmax(worst[0], rel(a->state.P, b->state.P, 3));
		worst[1] = fmax(worst[1], rel(a->state.V, b->state.V, 3));
		worst[2] = fmax(worst[2], rel(a->env.velocity_ned,
					      b->env.velocity_ned, 3));
		if (fall[0] > 0)
			worst[3] = fmax(worst[3], rel(da, fall, 1));
		worst[4] = fmax(worst[4], rel(a->env.aero.force,
					      b->env.aero.force, 3));
	}
	printf("table vs constant, NESC case 06, 31 rows: relative "
	       "differences: position %.3g, inertial velocity %.3g, "
	       "earth-relative velocity %.3g, fall distance %.3g, aero force "
	       "%.3g\n", worst[0], worst[1], worst[2], worst[3], worst[4]);
	for (int k = 0; k < 5; k++)
		assert_true(worst[k] <= 1e-9);
	flight_free(&ref);
	flight_free(&tab);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_grid_points),
		cmocka_unit_test(test_between_points),
		cmocka_unit_test(test_clamp),
		cmocka_unit_test(test_error_outside),
		cmocka_unit_test(test_aerodynamic_plane),
		cmocka_unit_test(test_wind_axes),
		cmocka_unit_test(test_malformed),
		cmocka_unit_test(test_fifo),
		cmocka_unit_test(test_byte_order_mark),
		cmocka_unit_test(test_cannonball_flight),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
