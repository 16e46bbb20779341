/* bench_throughput.c - a benchmark, not a test: right-hand-side
 * evaluations per second and trajectories per second for a config
 * (default: the steep-low case at its configured step), through the
 * whole core (plugins, event location, no output files).  Prints a
 * Markdown table row with the machine it ran on.
 * Usage: bench_throughput [CONFIG] [RUNS] */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model.h"
#include "simulation.h"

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

int main(int argc, char **argv)
{
	const char *config = argc > 1 ? argv[1] : "configs/thesis/steep-low.ini";
	int runs = argc > 2 ? atoi(argv[2]) : 200;
	nt_model_options opt = { .config_path = config };
	nt_model m;
	nt_err err = { 0 };
	if (nt_model_load(&m, &opt, &err)) {
		fprintf(stderr, "bench: %s\n", err.msg);
		return 2;
	}
	unsigned long rhs = 0;
	struct timespec t0, t1;
	clock_gettime(CLOCK_MONOTONIC, &t0);
	for (int i = 0; i < runs; i++) {
		nt_result res;
		if (nt_simulate(&m, NULL, NULL, &res)) {
			fprintf(stderr, "bench: %s\n", res.message);
			return 1;
		}
		rhs += res.rhs_evaluations;
		nt_result_free(&res);
	}
	clock_gettime(CLOCK_MONOTONIC, &t1);
	double wall = (double)(t1.tv_sec - t0.tv_sec) +
		      1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
	char cpu[256];
	cpu_name(cpu, sizeof cpu);
	printf("| config | runs | RHS evaluations per run | RHS evaluations/s | "
	       "trajectories/s | machine |\n|---|---|---|---|---|---|\n");
	printf("| %s | %d | %lu | %.3g | %.1f | %s |\n", config, runs,
	       rhs / (unsigned long)runs, (double)rhs / wall, runs / wall, cpu);
	nt_model_free(&m);
	return 0;
}
