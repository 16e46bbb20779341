/* test_schedules.c - schedules flown end to end through the core library:
 * the thesis schedules on all four corners with every band edge an event
 * on its altitude; lossless switching; Dormand-Prince at tolerance 1e-10
 * against the spec's reference; the efficient schedule against the cost
 * of plain RK4; switches on time and on dynamic pressure located exactly;
 * the adaptive policy's step bounds; bad band lists refused. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sched.h"

#define EVENT_TOL_FT 1e-6 /* [simulation] event_tolerance of the configs */

static const char *const two_quaternions =
	"[formulation.q1]\nplugin = quaternion\n\n"
	"[formulation.q2]\nplugin = quaternion\n\n";

static const char *const angmom_and_quaternion =
	"[formulation.angmom]\nplugin = angular-momentum\n\n"
	"[formulation.quat]\nplugin = quaternion\n\n";

static void expect_edge(const flight *f, const char *name, double alt_ft)
{
	const nt_event_record *e = flight_event(f, name);
	if (!e)
		fail_msg("no event '%s'", name);
	double off = fabs(e->env.altitude / FT - alt_ft);
	if (off > EVENT_TOL_FT)
		fail_msg("event '%s' at %.9f ft", name, e->env.altitude / FT);
}

/* Each thesis schedule flies every corner; each band edge is an event
 * within the event tolerance of its altitude; one formulation switch. */
static void test_thesis_schedules(void **state)
{
	(void)state;
	static const char *const names[] = { "hybrid1", "hybrid2", "variable" };
	for (int k = 0; k < 3; k++)
		for (int c = 0; c < 4; c++) {
			char path[128];
			flight f;
			snprintf(path, sizeof path, "schedules/%s-%s.ini", names[k],
				 corners[c]);
			assert_int_equal(fly_file(&f, path, NULL, 0), 0);
			assert_true(f.res.impacted);
			expect_edge(&f, "band-100000ft", 100000);
			expect_edge(&f, "turbulence", 100000);
			if (k == 2) {
				expect_edge(&f, "band-400000ft", 400000);
				expect_edge(&f, "band-300000ft", 300000);
			}
			assert_int_equal(f.res.switches, 1);
			assert_string_equal(f.res.impact.formulation, "quat");
			printf("%-8s %-12s %5lu evaluations, impact %8.3f ft off\n",
			       names[k], corners[c], f.res.rhs_evaluations,
			       impact_error_ft(&f, corners[c]));
			flight_free(&f);
		}
}

/* Switching at 300,000 ft to another quaternion instance at the same step
 * is exact (the same as stopping there without switching), and lands
 * within 1e-4 ft of the flight with no edge at all (steep-low; the other
 * corners within 2e-4 ft: what remains is the step split at the edge). */
static void test_lossless_switch(void **state)
{
	(void)state;
	char with[512], same[512], none[512];
	snprintf(with, sizeof with, "%s[policy]\nplugin = altitude-bands\n"
		 "band = 300000 ft q1 1/64 s\nband = below q2 1/64 s\n",
		 two_quaternions);
	snprintf(same, sizeof same, "%s[policy]\nplugin = altitude-bands\n"
		 "band = 300000 ft q1 1/64 s\nband = below q1 1/64 s\n",
		 two_quaternions);
	snprintf(none, sizeof none, "%s[policy]\nplugin = altitude-bands\n"
		 "band = below q1 1/64 s\n", two_quaternions);
	for (int c = 0; c < 4; c++) {
		flight a, b, n;
		assert_int_equal(fly_corner(&a, corners[c], with, NULL, 0), 0);
		assert_int_equal(fly_corner(&b, corners[c], same, NULL, 0), 0);
		assert_int_equal(fly_corner(&n, corners[c], none, NULL, 0), 0);
		expect_edge(&a, "band-300000ft", 300000);
		assert_int_equal(a.res.switches, 1);
		assert_int_equal(b.res.switches, 0);
		assert_memory_equal(a.res.impact.state.P, b.res.impact.state.P,
				    sizeof a.res.impact.state.P);
		double d = 0;
		for (int i = 0; i < 3; i++)
			d += pow(a.res.impact.state.P[i] - n.res.impact.state.P[i], 2);
		d = sqrt(d) / FT;
		printf("%-12s switched vs no edge: %.2e ft\n", corners[c], d);
		assert_true(d < (c == 0 ? 1e-4 : 2e-4));
		flight_free(&a);
		flight_free(&b);
		flight_free(&n);
	}
}

/* The last band written with 0 ft is the same fallback as 'below'. */
static void test_floor_spellings(void **state)
{
	(void)state;
	char a[512], b[512];
	snprintf(a, sizeof a, "%s[policy]\nplugin = altitude-bands\n"
		 "band = 100000 ft angmom 1 s\nband = below quat 1/16 s\n",
		 angmom_and_quaternion);
	snprintf(b, sizeof b, "%s[policy]\nplugin = altitude-bands\n"
		 "band = 100000 ft angmom 1 s\nband = 0 ft quat 1/16 s\n",
		 angmom_and_quaternion);
	flight x, y;
	assert_int_equal(fly_corner(&x, "steep-low", a, NULL, 0), 0);
	assert_int_equal(fly_corner(&y, "steep-low", b, NULL, 0), 0);
	assert_memory_equal(x.res.impact.state.P, y.res.impact.state.P,
			    sizeof x.res.impact.state.P);
	assert_int_equal(x.res.n_events, y.res.n_events);
	flight_free(&x);
	flight_free(&y);
}

/* Dormand-Prince (and dop853) at rtol = atol = 1e-10 land within 0.01 ft
 * of the spec's reference impact points; events on the dense output cost
 * no evaluations (first same as last: 6 per step, 1 more per restart). */
static void test_tolerance_1e10(void **state)
{
	(void)state;
	static const char *const methods[] = { "simulation.integrator=dopri5",
					       "simulation.integrator=dop853" };
	for (int k = 0; k < 2; k++)
		for (int c = 0; c < 4; c++) {
			char path[128];
			const char *ov[] = { methods[k], "simulation.rtol=1e-10",
					     "simulation.atol=1e-10",
					     "policy.step=1/64 s", NULL };
			flight f;
			snprintf(path, sizeof path, "thesis/%s.ini", corners[c]);
			assert_int_equal(fly_file(&f, path, ov, 0), 0);
			double d = impact_error_ft(&f, corners[c]);
			printf("%s %-12s %6lu evaluations, %4lu rejected, impact "
			       "%.5f ft off\n", methods[k] + 22, corners[c],
			       f.res.rhs_evaluations, f.res.rejected_steps, d);
			assert_true(d < 0.01);
			assert_true(fabs(f.res.impact.env.altitude / FT) <=
				    EVENT_TOL_FT);
			if (k == 0)
				assert_true(f.res.rhs_evaluations <=
					    6 * (f.res.steps + f.res.rejected_steps) +
						    1 + f.res.n_events);
			flight_free(&f);
		}
}

/* Evaluations of the unmodified formulation with RK4 at the largest step
 * 1/N s that lands within 1 ft. */
static unsigned long rk4_within_1ft(const char *corner, int *n_out)
{
	char path[128], step[64];
	snprintf(path, sizeof path, "thesis/%s.ini", corner);
	for (int n = 8; n <= 64; n++) {
		const char *ov[] = { step, NULL };
		flight f;
		snprintf(step, sizeof step, "policy.step=1/%d s", n);
		int rc = fly_file(&f, path, ov, 0);
		double d = rc == 0 ? impact_error_ft(&f, corner) : INFINITY;
		unsigned long evals = f.res.rhs_evaluations;
		flight_free(&f);
		if (d < 1) {
			*n_out = n;
			return evals;
		}
	}
	return 0;
}

/* configs/schedules/efficient-*.ini lands within 1 ft at no more than a
 * tenth of the evaluations RK4 needs on the unmodified formulation. */
static void test_efficient(void **state)
{
	(void)state;
	for (int c = 0; c < 4; c++) {
		int n = 0;
		unsigned long rk4 = rk4_within_1ft(corners[c], &n);
		assert_true(rk4 > 0);
		char path[128];
		flight f;
		snprintf(path, sizeof path, "schedules/efficient-%s.ini",
			 corners[c]);
		assert_int_equal(fly_file(&f, path, NULL, 0), 0);
		double d = impact_error_ft(&f, corners[c]);
		printf("%-12s RK4 1/%d s: %lu evaluations; efficient: %lu (%.3f "
		       "of it), impact %.3f ft off\n", corners[c], n, rk4,
		       f.res.rhs_evaluations,
		       (double)f.res.rhs_evaluations / (double)rk4, d);
		assert_true(d < 1);
		assert_true(10 * f.res.rhs_evaluations <= rk4);
		flight_free(&f);
	}
}

/* A switch on time lands exactly on its time, with a re-stepping and with
 * an interpolating integrator; one on dynamic pressure on its value. */
static void test_time_and_qbar_switches(void **state)
{
	(void)state;
	char text[512];
	snprintf(text, sizeof text, "%s[policy]\nplugin = altitude-bands\n"
		 "band = time < 20 s angmom 1/8 s\n"
		 "band = qbar < 50 psf angmom 1/16 s\n"
		 "band = otherwise quat 1/64 s\n", angmom_and_quaternion);
	static const char *const methods[] = { "simulation.integrator=rk4",
					       "simulation.integrator=dopri5" };
	for (int k = 0; k < 2; k++) {
		const char *ov[] = { methods[k], NULL };
		flight f;
		assert_int_equal(fly_corner(&f, "steep-low", text, ov, 0), 0);
		const nt_event_record *t = flight_event(&f, "band-time-20s");
		const nt_event_record *q = flight_event(&f, "band-qbar-50psf");
		assert_non_null(t);
		assert_non_null(q);
		double qbar = q->env.dynamic_pressure / (4.4482216152605 / (FT * FT));
		printf("%s: time event at %.15f s, qbar event at %.12f psf "
		       "(t = %.6f s)\n", methods[k] + 22, t->t, qbar, q->t);
		assert_true(fabs(t->t - 20) <= 1e-12 * 20);
		assert_true(fabs(qbar - 50) <= 1e-9 * 50);
		assert_string_equal(t->formulation, "angmom");
		assert_string_equal(f.res.impact.formulation, "quat");
		assert_int_equal(f.res.switches, 1);
		flight_free(&f);
	}
}

/* Steps of a flight above and below 100,000 ft.  The step cut short by
 * the event there (its row is on the edge) and event rows are left out. */
static void step_range(const flight *f, double *top, double *lo, double *hi)
{
	*top = 0, *lo = INFINITY, *hi = 0;
	for (size_t i = 1; i < f->n_rows; i++) {
		const nt_event_record *r = &f->rows[i];
		double alt_ft = r->env.altitude / FT;
		if (r->name[0] != '\0' || fabs(alt_ft - 100000) < 1)
			continue;
		if (alt_ft > 100000) {
			*top = fmax(*top, r->step);
		} else {
			*lo = fmin(*lo, r->step);
			*hi = fmax(*hi, r->step);
		}
	}
}

static void fly_adaptive(flight *f, const char *bands, const char *atol)
{
	char text[512];
	snprintf(text, sizeof text, "%s[policy]\nplugin = adaptive\n%s",
		 angmom_and_quaternion, bands);
	const char *ov[] = { "simulation.integrator=dopri5",
			     "simulation.rtol=1e-10", atol, NULL };
	if (fly_corner(f, "steep-low", text, ov, 1))
		fail_msg("%s", f->load_error);
}

/* The adaptive policy: the error control chooses the steps within each
 * band's bounds (a loose tolerance runs into max_step, a tight one into
 * min_step); a first trial step too large is rejected, and counted. */
static void test_adaptive_bounds(void **state)
{
	(void)state;
	flight f;
	double top, lo, hi;
	fly_adaptive(&f, "band = 100000 ft angmom 1 s max_step 1.5 s\n"
		     "band = below angmom 1/4 s max_step 0.5 s\n",
		     "simulation.atol=1e-3");
	step_range(&f, &top, &lo, &hi);
	printf("atol 1e-3: %lu steps, %lu rejected, steps above 100,000 ft up "
	       "to %.4f s, below %.4f..%.4f s\n", f.res.steps,
	       f.res.rejected_steps, top, lo, hi);
	assert_true(fabs(top - 1.5) < 1e-12);
	assert_true(fabs(hi - 0.5) < 1e-12);
	flight_free(&f);
	fly_adaptive(&f, "band = 100000 ft angmom 1 s\n"
		     "band = below angmom 1/2 s min_step 0.3 s\n",
		     "simulation.atol=1e-8");
	step_range(&f, &top, &lo, &hi);
	printf("atol 1e-8: %lu steps, %lu rejected, steps above 100,000 ft up "
	       "to %.4f s, below %.4f..%.4f s\n", f.res.steps,
	       f.res.rejected_steps, top, lo, hi);
	assert_true(top < 0.3);
	assert_true(lo >= 0.3 - 1e-12);
	assert_true(f.res.rejected_steps > 0); /* the 1 s trial, at least */
	flight_free(&f);
}

static void expect_refused(const char *bands, const char *needle)
{
	char text[512];
	flight f;
	snprintf(text, sizeof text, "%s[policy]\nplugin = %s\n",
		 angmom_and_quaternion, bands);
	assert_int_equal(fly_corner(&f, "steep-low", text, NULL, 0), -1);
	printf("refused: %s\n", f.load_error);
	if (!strstr(f.load_error, needle))
		fail_msg("expected '%s' in: %s", needle, f.load_error);
	flight_free(&f);
}

static void test_bad_bands_refused(void **state)
{
	(void)state;
	expect_refused("altitude-bands\nband = 100000 ft angmom 8 s\n"
		       "band = 300000 ft angmom 12 s\nband = below quat 1/8 s",
		       "[policy] band = 300000 ft angmom 12 s (occurrence 2 "
		       "of 3): plugin 'altitude-bands'");
	expect_refused("altitude-bands\nband = 100000 ft angmom 8 s\n"
		       "band = 300000 ft angmom 12 s\nband = below quat 1/8 s",
		       "could not be created: can never be chosen: band 1 "
		       "('100000 ft angmom 8 s') comes first");
	expect_refused("altitude-bands\nband = 100000 ft angmom 8 s\n"
		       "band = 50000 ft quat 1/8 s",
		       "[policy] band = 50000 ft quat 1/8 s (occurrence 2 of "
		       "2): plugin 'altitude-bands' (");
	expect_refused("altitude-bands\nband = 100000 ft angmom 8 s\n"
		       "band = 50000 ft quat 1/8 s",
		       "could not be created: the last band");
	expect_refused("altitude-bands\nband = below quat 1/8 s\n"
		       "band = 0 ft quat 1/8 s", "only the last band");
	expect_refused("altitude-bands\nband = 100000 ft angmom 8 s min_step "
		       "1 s\nband = below quat 1/8 s", "adaptive policy");
	expect_refused("adaptive\nband = 100000 ft angmom 8 s min_step 9 s\n"
		       "band = below quat 1/8 s", "min_step <= step");
	expect_refused("altitude-bands\nband = 100000 s angmom 8 s\n"
		       "band = below quat 1/8 s",
		       "[policy] band = 100000 s angmom 8 s (occurrence 1 of "
		       "2)");
	expect_refused("altitude-bands\nband = 100000 ft angmom 8 s\n"
		       "band = below quart 1/8 s", "quart");
}

/* A step that ends within the event tolerance above a band edge reaches
 * it there: the event is that step's end, not a located crossing in the
 * next step.  At 1/16 s the steep dive falls about 725 ft a step, so
 * with a tolerance of 1000 ft some step ends inside it; the shortcut
 * that skips the altitude guards far from their thresholds must not
 * skip that one. */
static void test_edge_reached_within_tolerance(void **state)
{
	(void)state;
	const double edge_ft = 300000, tol_ft = 1000;
	char bands[512];
	snprintf(bands, sizeof bands, "%s[policy]\nplugin = altitude-bands\n"
		 "band = 300000 ft q1 1/16 s\nband = below q2 1/16 s\n",
		 two_quaternions);
	const char *ov[] = { "simulation.event_tolerance=1000 ft", NULL };
	flight f;
	assert_int_equal(fly_corner(&f, "steep-low", bands, ov, 1), 0);
	const nt_event_record *e = flight_event(&f, "band-300000ft");
	assert_non_null(e);
	double alt_ft = e->env.altitude / FT, steps = e->t * 16;
	if (!(alt_ft >= edge_ft && alt_ft <= edge_ft + tol_ft))
		fail_msg("edge taken at %.3f ft", alt_ft);
	if (fabs(steps - round(steps)) > 1e-9)
		fail_msg("edge taken at t = %.9f s, inside a step", e->t);
	/* and at the first step's end within the tolerance */
	for (size_t i = 0; i < f.n_rows && f.rows[i].t < e->t; i++)
		assert_true(f.rows[i].env.altitude / FT > edge_ft + tol_ft);
	flight_free(&f);
}

/* The nutate program writes each band edge into summary.ini. */
static void test_summary_has_edges(void **state)
{
	(void)state;
	const char *prog = getenv("NUTATE_PROGRAM");
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	if (!prog || !root)
		skip();
	char cmd[2048], line[512], dir[] = "/tmp/nutate-schedules-XXXXXX";
	assert_non_null(mkdtemp(dir));
	snprintf(cmd, sizeof cmd, "%s run %s/configs/schedules/"
		 "variable-steep-low.ini -o %s > /dev/null", prog, root, dir);
	assert_int_equal(system(cmd), 0);
	snprintf(cmd, sizeof cmd, "%s/summary.ini", dir);
	FILE *fp = fopen(cmd, "r");
	assert_non_null(fp);
	static const char *const edges[] = { "band-400000ft", "band-300000ft",
					     "band-100000ft" };
	static const double alts[] = { 400000, 300000, 100000 };
	int found = 0, section = -1;
	while (fgets(line, sizeof line, fp)) {
		double alt;
		if (line[0] == '[') {
			section = -1;
			for (int i = 0; i < 3; i++) {
				char want[64];
				snprintf(want, sizeof want, "[event.%s]", edges[i]);
				if (strncmp(line, want, strlen(want)) == 0)
					section = i;
			}
		} else if (section >= 0 &&
			   sscanf(line, "altitude = %lf ft", &alt) == 1) {
			assert_true(fabs(alt - alts[section]) <= EVENT_TOL_FT);
			found |= 1 << section;
		}
	}
	fclose(fp);
	snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
	assert_int_equal(system(cmd), 0);
	assert_int_equal(found, 7);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_thesis_schedules),
		cmocka_unit_test(test_lossless_switch),
		cmocka_unit_test(test_floor_spellings),
		cmocka_unit_test(test_tolerance_1e10),
		cmocka_unit_test(test_efficient),
		cmocka_unit_test(test_time_and_qbar_switches),
		cmocka_unit_test(test_adaptive_bounds),
		cmocka_unit_test(test_bad_bands_refused),
		cmocka_unit_test(test_edge_reached_within_tolerance),
		cmocka_unit_test(test_summary_has_edges),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
