/* test_thesis.c - the thesis model end to end: the four corners against
 * the spec's converged reference, the formulations against each other,
 * the thesis' stability pattern, conservation in vacuum, the vertical
 * dive and the Ah = 0 singularity. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fly.h"
#include "nutate/rotation.h"

/* The spec's reference (docs/model.md, "Reference values"), ft, s. */
typedef struct reference {
	const char *corner;
	double t_turbulence, t_impact;
	double p_turbulence[3], p_impact[3];
} reference;

static const reference refs[] = {
	{ "steep-low", 33.059707, 40.917829,
	  { 20999719.1161, 0.0047, 102650.1194 },
	  { 20899583.4330, 6.4942, 127115.4145 } },
	{ "steep-high", 26.848896, 33.342101,
	  { 20999711.4006, 0.0043, 104216.5560 },
	  { 20899569.0420, 6.7152, 129459.8761 } },
	{ "shallow-low", 43.975653, 54.173547,
	  { 20996657.7090, 0.0071, 372967.8967 },
	  { 20894914.1771, -0.2673, 459681.9925 } },
	{ "shallow-high", 36.122389, 44.734550,
	  { 20996476.8813, 0.0075, 383012.4959 },
	  { 20894583.7619, 1.9758, 474463.2963 } },
};

static double ref_distance_ft(const double p_si[3], const double ref_ft[3])
{
	double r[3] = { ref_ft[0] * FT, ref_ft[1] * FT, ref_ft[2] * FT };
	return distance_ft(p_si, r);
}

static void config_of(char *buf, size_t len, const char *dir,
		      const char *corner, const char *formulation)
{
	if (formulation)
		snprintf(buf, len, "%s/%s-%s.ini", dir, formulation, corner);
	else
		snprintf(buf, len, "%s/%s.ini", dir, corner);
}

/* Issue 2: at 1/64 s all four corners land within 0.1 ft of the
 * reference impact point and 1e-5 s of its time; the 100,000 ft event is
 * there, within 1e-5 s. */
static void test_corners_unmodified(void **state)
{
	(void)state;
	for (size_t i = 0; i < 4; i++) {
		const reference *r = &refs[i];
		const char *ov[] = { "policy.step=1/64 s", NULL };
		char cfg[128];
		flight f;
		config_of(cfg, sizeof cfg, "thesis", r->corner, NULL);
		assert_int_equal(fly(&f, cfg, ov, 0), 0);
		assert_true(f.res.impacted);
		double d = ref_distance_ft(f.res.impact.state.P, r->p_impact);
		double dt = fabs(f.res.impact.t - r->t_impact);
		const nt_event_record *e = flight_event(&f, "turbulence");
		assert_non_null(e);
		double dte = fabs(e->t - r->t_turbulence);
		printf("%-13s impact %.4f ft, %.2e s off; turbulence %.2e s off\n",
		       r->corner, d, dt, dte);
		assert_true(d < 0.1);
		assert_true(dt < 1e-5);
		assert_true(dte < 1e-5);
		assert_true(fabs(e->env.altitude / FT - 100000) <= 1e-6);
		flight_free(&f);
	}
}

/* Issue 3: the transformed formulations at 1/64 s and quaternion at
 * 1/256 s agree with one another and with the reference at 100,000 ft
 * and at impact: position within 0.05 ft, attitude within 2e-3 deg. */
static void test_formulations_agree(void **state)
{
	(void)state;
	static const char *const forms[] = { "angular-momentum",
					     "quaternion-rate" };
	for (size_t i = 0; i < 4; i++) {
		const reference *r = &refs[i];
		char cfg[128];
		flight q, t;
		const char *ov_q[] = { "policy.step=1/256 s", NULL };
		config_of(cfg, sizeof cfg, "thesis", r->corner, NULL);
		assert_int_equal(fly(&q, cfg, ov_q, 0), 0);
		const nt_event_record *q100 = flight_event(&q, "turbulence");
		assert_non_null(q100);
		assert_true(ref_distance_ft(q.res.impact.state.P, r->p_impact) < 0.05);
		assert_true(ref_distance_ft(q100->state.P, r->p_turbulence) < 0.05);
		for (size_t k = 0; k < 2; k++) {
			const char *ov[] = { "policy.step=1/64 s", NULL };
			config_of(cfg, sizeof cfg, "formulations", r->corner,
				  forms[k]);
			assert_int_equal(fly(&t, cfg, ov, 0), 0);
			const nt_event_record *t100 = flight_event(&t, "turbulence");
			assert_non_null(t100);
			double dp_i = ref_distance_ft(t.res.impact.state.P, r->p_impact);
			double dp_t = ref_distance_ft(t100->state.P, r->p_turbulence);
			double da_i = attitude_angle_deg(t.res.impact.state.q,
							 q.res.impact.state.q);
			double da_t = attitude_angle_deg(t100->state.q, q100->state.q);
			printf("%-13s %-17s 100kft %.4f ft %.2e deg; impact "
			       "%.4f ft %.2e deg\n", r->corner, forms[k], dp_t,
			       da_t, dp_i, da_i);
			assert_true(dp_i < 0.05 && dp_t < 0.05);
			assert_true(da_i < 2e-3 && da_t < 2e-3);
			flight_free(&t);
		}
		flight_free(&q);
	}
}

static nt_run_status fly_to_100kft(const char *plugin, const char *step)
{
	char p[128], s[128];
	snprintf(p, sizeof p, "formulation.unmodified.plugin=%s", plugin);
	snprintf(s, sizeof s, "policy.step=%s", step);
	const char *ov[] = { p, s, "simulation.stop_altitude=100000 ft", NULL };
	flight f;
	fly(&f, "thesis/steep-low.ini", ov, 0);
	nt_run_status st = f.res.status;
	if (st == NT_RUN_UNSTABLE)
		assert_non_null(strstr(f.res.message, "unstable"));
	printf("%-17s %-8s %s\n", plugin, step, nt_run_status_name(st));
	flight_free(&f);
	return st;
}

/* Issue 3: the thesis' stability pattern on steep-low to 100,000 ft. */
static void test_stability_pattern(void **state)
{
	(void)state;
	assert_int_equal(fly_to_100kft("quaternion", "1/8 s"), NT_RUN_COMPLETED);
	assert_int_equal(fly_to_100kft("quaternion", "1 s"), NT_RUN_UNSTABLE);
	assert_int_equal(fly_to_100kft("quaternion-rate", "1 s"),
			 NT_RUN_COMPLETED);
	assert_int_equal(fly_to_100kft("quaternion-rate", "1.25 s"),
			 NT_RUN_UNSTABLE);
	static const char *const steps[] = { "1/16 s", "1/8 s", "1 s", "5/4 s",
					     "4 s", "8 s", "10 s", "16 s" };
	for (size_t i = 0; i < 8; i++)
		assert_int_equal(fly_to_100kft("angular-momentum", steps[i]),
				 NT_RUN_COMPLETED);
}

static void body_invariants(const nt_event_record *r, const double I[3],
			    double *h, double *ke, double *qn)
{
	double hv[3];
	for (int i = 0; i < 3; i++)
		hv[i] = I[i] * r->state.omega[i];
	*h = nt_norm3(hv);
	*ke = 0.5 * nt_dot3(hv, r->state.omega);
	*qn = nt_quat_norm(r->state.q);
}

/* Issue 3: above the atmosphere, angular-momentum at 1 s conserves |H|
 * to 1e-9 relative, rotational kinetic energy to 1e-7 and keeps |q|
 * within 1e-5 of one over 30 s. */
static void test_vacuum_conservation(void **state)
{
	(void)state;
	const char *ov[] = { "policy.step=1 s", "atmosphere.density0=0",
			     "simulation.max_time=30 s", "output.interval=1 s",
			     NULL };
	flight f;
	fly(&f, "formulations/angular-momentum-steep-low.ini", ov, 1);
	assert_int_equal(f.res.status, NT_RUN_FAILED);
	assert_non_null(strstr(f.res.message, "max_time"));
	assert_true(f.n_rows >= 30);
	const double I[3] = { 8.0, 63.9, 64.1 }; /* ratios are what matter */
	double h0, ke0, qn0, dh = 0, dke = 0, dq = 0;
	body_invariants(&f.rows[0], I, &h0, &ke0, &qn0);
	for (size_t i = 1; i < f.n_rows; i++) {
		double h, ke, qn;
		body_invariants(&f.rows[i], I, &h, &ke, &qn);
		dh = fmax(dh, fabs(h / h0 - 1));
		dke = fmax(dke, fabs(ke / ke0 - 1));
		dq = fmax(dq, fabs(qn - 1));
	}
	printf("over %.0f s: |H| %.2e, energy %.2e, |q| - 1 %.2e\n",
	       f.rows[f.n_rows - 1].t, dh, dke, dq);
	assert_true(dh < 1e-9);
	assert_true(dke < 1e-7);
	assert_true(dq < 1e-5);
	flight_free(&f);
}

/* Issue 3: a vertical dive over (0, 0) lands in all three formulations;
 * the transformed ones at 1/64 s agree with quaternion at 1/256 s. */
static void test_vertical_dive(void **state)
{
	(void)state;
	const char *ov_q[] = { "policy.step=1/256 s",
			       "initial.flight_path_angle=-90 deg", NULL };
	flight q, t;
	assert_int_equal(fly(&q, "thesis/steep-low.ini", ov_q, 0), 0);
	static const char *const forms[] = { "angular-momentum",
					     "quaternion-rate" };
	for (size_t k = 0; k < 2; k++) {
		char cfg[128];
		const char *ov[] = { "policy.step=1/64 s",
				     "initial.flight_path_angle=-90 deg", NULL };
		snprintf(cfg, sizeof cfg, "formulations/%s-steep-low.ini",
			 forms[k]);
		assert_int_equal(fly(&t, cfg, ov, 0), 0);
		double d = distance_ft(t.res.impact.state.P, q.res.impact.state.P);
		double a = attitude_angle_deg(t.res.impact.state.q, q.res.impact.state.q);
		printf("vertical dive %-17s %.2e ft, %.2e deg from quaternion\n",
		       forms[k], d, a);
		assert_true(d < 0.05);
		flight_free(&t);
	}
	flight_free(&q);
}

/* Run the nutate program; its combined output into buf. */
static int run_program(const char *args, char *buf, size_t len)
{
	const char *prog = getenv("NUTATE_PROGRAM");
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	char cmd[2048];
	assert_non_null(prog);
	snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s 2>&1", root, prog, args);
	FILE *p = popen(cmd, "r");
	assert_non_null(p);
	size_t n = fread(buf, 1, len - 1, p);
	buf[n] = '\0';
	int st = pclose(p);
	return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

static int file_contains(const char *path, const char *needle)
{
	FILE *f = fopen(path, "r");
	char line[4096];
	int found = 0;
	while (f && !found && fgets(line, sizeof line, f))
		found = strstr(line, needle) != NULL;
	if (f)
		fclose(f);
	return found;
}

/* Whether a line of path holds "nan" as a word (a number printed as NaN:
 * "nan", "-nan"), not inside one ("provenance"). */
static int file_has_nan(const char *path)
{
	FILE *f = fopen(path, "r");
	char line[4096];
	int found = 0;
	while (f && !found && fgets(line, sizeof line, f))
		for (const char *p = line; !found && (p = strstr(p, "nan"));
		     p++) {
			int before = p > line && isalpha((unsigned char)p[-1]);
			int after = isalpha((unsigned char)p[3]);
			found = !before && !after;
		}
	if (f)
		fclose(f);
	return found;
}

/* A fresh output directory of this run's own (a fixed name in /tmp
 * would belong to whoever ran the tests first), and its removal. */
static void scratch_dir(char *dir, size_t len)
{
	snprintf(dir, len, "/tmp/nutate-test-thesis-XXXXXX");
	assert_non_null(mkdtemp(dir));
}

static void remove_dir(const char *dir)
{
	char cmd[256];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	assert_int_equal(system(cmd), 0);
}

/* The log shows that the vertical dive's attitude was re-referenced. */
static void test_vertical_dive_rereferences(void **state)
{
	(void)state;
	static char out[1 << 16];
	char dir[64], args[512];
	scratch_dir(dir, sizeof dir);
	snprintf(args, sizeof args, "run configs/formulations/angular-momentum-"
		 "steep-low.ini -v -s 'initial.flight_path_angle=-90 deg' "
		 "-o %s", dir);
	int st = run_program(args, out, sizeof out);
	remove_dir(dir);
	assert_int_equal(st, 0);
	assert_non_null(strstr(out, "re-referenced"));
}

/* Zero pitch and yaw rate in angular-momentum: a clear message, exit
 * status 1, no NaN anywhere in the outputs. */
static void test_zero_transverse_rate(void **state)
{
	(void)state;
	static char out[1 << 16];
	char dir[64], args[512], summary[128], partial[128];
	scratch_dir(dir, sizeof dir);
	snprintf(args, sizeof args, "run configs/formulations/angular-momentum-"
		 "steep-low.ini -s 'initial.body_rates=20 0 0 rad/s' -o %s",
		 dir);
	snprintf(summary, sizeof summary, "%s/summary.ini", dir);
	snprintf(partial, sizeof partial, "%s/trajectory.partial.csv", dir);
	int st = run_program(args, out, sizeof out);
	printf("%s", out);
	int failed = file_contains(summary, "status = failed");
	int nan_summary = file_has_nan(summary);
	int nan_partial = file_has_nan(partial);
	remove_dir(dir);
	assert_int_equal(st, 1);
	assert_non_null(strstr(out, "Ah = 0"));
	assert_null(strstr(out, "nan"));
	assert_true(failed);
	assert_false(nan_summary);
	assert_false(nan_partial);
}

/* A trajectory row leaves the flight as it was: the impact bit for bit,
 * the same steps and evaluations, with a row at every step or none.  The
 * first evaluation after a row reads the loads the row's record
 * assembled, so this holds only if those are exactly the evaluation's:
 * the unmodified equations (the state the canonical one), the
 * angular-momentum ones (their own map to it), dopri5 (which evaluates
 * the state after each event), and NESC case 5, a turning sphere with an
 * altitude-only atmosphere, where a record's geodetic altitude can differ
 * in its last bit from an evaluation's |P| - radius. */
static void test_rows_leave_the_flight(void **state)
{
	(void)state;
	static const char *const dopri5[] = {
		"simulation.integrator=dopri5", "simulation.rtol=1e-8",
		"simulation.atol=1e-8", NULL
	};
	static const struct {
		const char *config;
		const char *const *overrides;
	} cases[] = {
		{ "thesis/steep-low.ini", NULL },
		{ "formulations/angular-momentum-steep-low.ini", NULL },
		{ "thesis/steep-low.ini", dopri5 },
		{ "nesc/case05.ini", NULL },
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		flight plain, rows;
		assert_int_equal(fly(&plain, cases[i].config,
				     cases[i].overrides, FLY_NO_ROWS), 0);
		assert_int_equal(fly(&rows, cases[i].config,
				     cases[i].overrides, FLY_EVERY_STEP), 0);
		const nt_result *a = &plain.res, *b = &rows.res;
		assert_true(rows.n_rows > b->steps);
		assert_int_equal(a->impacted, b->impacted);
		nt_event_record last_a = a->impacted ? a->impact : a->final;
		nt_event_record last_b = b->impacted ? b->impact : b->final;
		if (memcmp(&last_a.state, &last_b.state, sizeof last_a.state) ||
		    last_a.t != last_b.t)
			fail_msg("%s: with a row at every step the last state "
				 "differs (t = %.17g s; %.17g s without rows)",
				 cases[i].config, last_b.t, last_a.t);
		assert_int_equal(a->steps, b->steps);
		assert_int_equal(a->rhs_evaluations, b->rhs_evaluations);
		flight_free(&plain);
		flight_free(&rows);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_corners_unmodified),
		cmocka_unit_test(test_formulations_agree),
		cmocka_unit_test(test_stability_pattern),
		cmocka_unit_test(test_vacuum_conservation),
		cmocka_unit_test(test_vertical_dive),
		cmocka_unit_test(test_vertical_dive_rereferences),
		cmocka_unit_test(test_zero_transverse_rate),
		cmocka_unit_test(test_rows_leave_the_flight),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
