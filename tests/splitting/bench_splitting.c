/* bench_splitting.c - a benchmark, not a test: for each thesis corner,
 * the splitting schedule (configs/splitting/strang-CORNER.ini) against the
 * unmodified formulation with RK4 at the largest step 1/N s that lands
 * within 1 ft (docs/performance.md: 1/16, 1/19, 1/13, 1/14 s), and the
 * angular-momentum schedule of configs/schedules/efficient-CORNER.ini:
 * evaluations, impact error and wall time per trajectory measured in the
 * same run (the mean over RUNS flights of each, interleaved, model loaded
 * once, no output files).  Prints a Markdown table with the machine.
 * Usage: bench_splitting [RUNS] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model.h"
#include "sched.h"
#include "simulation.h"

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void cpu_name(char *buf, size_t len)
{
	FILE *f = fopen("/proc/cpuinfo", "r");
	char line[512];
	snprintf(buf, len, "unknown CPU");
	while (f && fgets(line, sizeof line, f))
		if (strncmp(line, "model name", 10) == 0) {
			char *colon = strchr(line, ':');
			const char *name = colon ? colon + 2 : line;
			size_t n = strcspn(name, "\n");
			if (n >= len)
				n = len - 1;
			memcpy(buf, name, n);
			buf[n] = '\0';
			break;
		}
	if (f)
		fclose(f);
}

typedef struct subject {
	const char *label;
	char path[1024];
	const char *overrides[4];
	nt_model m;
	double wall;
	unsigned long evals;
	double impact_ft;
} subject;

static int load(subject *s, const char *corner)
{
	nt_model_options opt = { .config_path = s->path };
	size_t n = 0;
	while (s->overrides[n])
		n++;
	opt.overrides = s->overrides;
	opt.n_overrides = n;
	nt_err err = { 0 };
	if (nt_model_load(&s->m, &opt, &err)) {
		fprintf(stderr, "bench: %s: %s\n", s->path, err.msg);
		return -1;
	}
	nt_result res;
	if (nt_simulate(&s->m, NULL, NULL, &res)) {
		fprintf(stderr, "bench: %s: %s\n", s->path, res.message);
		return -1;
	}
	s->evals = res.rhs_evaluations;
	flight f = { .res = res };
	s->impact_ft = impact_error_ft(&f, corner);
	nt_result_free(&res);
	return 0;
}

static int fly_once(subject *s)
{
	nt_result res;
	double t0 = now();
	int rc = nt_simulate(&s->m, NULL, NULL, &res);
	s->wall += now() - t0;
	nt_result_free(&res);
	return rc;
}

int main(int argc, char **argv)
{
	int runs = argc > 1 ? atoi(argv[1]) : 20;
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	static const char *const rk4_step[4] = { "policy.step=1/16 s",
						 "policy.step=1/19 s",
						 "policy.step=1/13 s",
						 "policy.step=1/14 s" };
	char cpu[256];
	cpu_name(cpu, sizeof cpu);
	if (runs < 1)
		runs = 1;
	printf("| corner | method | RHS evaluations | impact error (ft) | wall "
	       "per trajectory (s) | wall ratio to RK4 | evaluation ratio to "
	       "RK4 |\n|---|---|---:|---:|---:|---:|---:|\n");
	for (int c = 0; c < 4; c++) {
		subject s[3] = {
			{ .label = "unmodified, RK4", .overrides = { rk4_step[c] } },
			{ .label = "angular-momentum, RK4, efficient bands" },
			{ .label = "free-rigid-body, strang bands" },
		};
		snprintf(s[0].path, sizeof s[0].path, "%s/configs/thesis/%s.ini",
			 root ? root : ".", corners[c]);
		snprintf(s[1].path, sizeof s[1].path,
			 "%s/configs/schedules/efficient-%s.ini", root ? root : ".",
			 corners[c]);
		snprintf(s[2].path, sizeof s[2].path,
			 "%s/configs/splitting/strang-%s.ini", root ? root : ".",
			 corners[c]);
		for (int k = 0; k < 3; k++)
			if (load(&s[k], corners[c]))
				return 1;
		/* interleaved, the cheap ones flown more often for resolution */
		for (int r = 0; r < runs; r++) {
			if (fly_once(&s[0]))
				return 1;
			for (int j = 0; j < 10; j++)
				if (fly_once(&s[1]) || fly_once(&s[2]))
					return 1;
		}
		double per[3] = { s[0].wall / runs, s[1].wall / (10.0 * runs),
				  s[2].wall / (10.0 * runs) };
		for (int k = 0; k < 3; k++) {
			printf("| %s | %s | %lu | %.3f | %.3e | %.4f | %.4f |\n",
			       corners[c], s[k].label, s[k].evals, s[k].impact_ft,
			       per[k], per[k] / per[0],
			       (double)s[k].evals / (double)s[0].evals);
			nt_model_free(&s[k].m);
		}
	}
	printf("\n%d RK4 flights and %d of each schedule per corner, on %s\n",
	       runs, 10 * runs, cpu);
	return 0;
}
