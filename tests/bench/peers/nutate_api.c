/* nutate_api.c - nutate flown as a program embedding it flies it: through
 * the public API alone (nutate/nutate.h), the model built once from a
 * config and its overrides, then flown without output files or observer.
 * The timing rule of the peers (common.h, pk_timed): one flight, flown
 * again while less than 50 ms have passed, the fastest wall and CPU time
 * kept.
 * Prints the tail of a peers CSV row, as run.sh's summary_row does:
 *     status,rhs,steps,wall_s,cpu_s,t100k,t_impact,speed,x,y,z,
 * the impact position in ft and speed in ft/s, the units of the spec's
 * reference table.
 * Usage: nutate_api CONFIG [SECTION.KEY=VALUE]... */
#include <stdio.h>

#include "common.h" /* PK_BUDGET, the peers' timing rule */
#include "nutate_model.h"

#define FT 0.3048

static void print_row(const nutate_flight *f, double wall, double cpu)
{
	const nutate_event *ti = nutate_flight_event(f, "turbulence");
	int ok = f->status == NUTATE_COMPLETED && f->impacted;
	printf("%s,%lu,%lu,%.9g,%.9g,", ok ? "ok" : "failed",
	       f->rhs_evaluations, f->steps, wall, cpu);
	if (!ok) {
		printf(",,,,,,\n");
		return;
	}
	const double *P = f->impact.state.P;
	printf("%.9f,%.9f,%.9f,%.6f,%.6f,%.6f,\n", ti ? ti->t : 0.0,
	       f->impact.t, f->impact.env.speed / FT, P[0] / FT, P[1] / FT,
	       P[2] / FT);
}

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: nutate_api CONFIG [SECTION.KEY=VALUE]...\n");
		return 2;
	}
	nutate_context *ctx = NULL;
	nutate_model *m = NULL;
	nutate_error err = { 0 };
	if (pn_build(&ctx, &m, argv[1], argc - 2, argv + 2, &err)) {
		fprintf(stderr, "nutate_api: %s\n", err.msg);
		nutate_model_free(m);
		nutate_context_free(ctx);
		return 2;
	}
	nutate_flight f = { 0 };
	double wall = 0, cpu = 0, spent = 0;
	for (int i = 0; i == 0 || spent < PK_BUDGET; i++) {
		nutate_flight_clear(&f);
		nutate_model_fly(m, NULL, &f, NULL);
		if (i == 0 || f.wall_time < wall)
			wall = f.wall_time;
		if (i == 0 || f.cpu_time < cpu)
			cpu = f.cpu_time;
		spent += f.wall_time;
		if (f.status != NUTATE_COMPLETED)
			break;
	}
	print_row(&f, wall, cpu);
	nutate_flight_clear(&f);
	nutate_model_free(m);
	nutate_context_free(ctx);
	return 0;
}
