/* cmd_run.c - `nutate run`: fly a config, print the impact, write the
 * trajectory and the summary, with --plot draw the flight and with --view
 * write its 3-D replay. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "run_args.h"
#include "trajectory_plot.h"

#define DEG 57.29577951308232

static void print_impact(const nutate_flight *res, int imperial)
{
	/* A run that ends at end_time has no impact: show where it ended. */
	const nutate_event *r = res->impacted ? &res->impact : &res->final;
	double f = imperial ? 0.3048 : 1;
	const char *l = imperial ? "ft" : "m";
	if (!res->impacted)
		printf("end: t = %.6f s, altitude %.4f %s\n", r->t,
		       r->env.altitude / f, l);
	printf("%s: t = %.6f s, latitude %.6f deg, longitude %.6f deg, "
	       "downrange %.3f %s, speed %.4f %s/s, angle of attack %.4f deg\n",
	       res->impacted ? "impact" : "final", r->t, r->env.latitude * DEG,
	       r->env.longitude * DEG, r->downrange / f, l, r->env.speed / f, l,
	       r->env.alpha * DEG);
	for (size_t i = 0; i < res->n_events; i++)
		printf("event %s: t = %.6f s, altitude %.6f %s\n",
		       res->events[i].name, res->events[i].t,
		       res->events[i].env.altitude / f, l);
}

/* What `nutate run --plot`, `--view` and `nutate plot` and `view` of
 * an earlier run wrote beside its results in dir: of another flight once
 * this one's results are there, drawn again below if asked for. */
static void remove_looks(const char *dir)
{
	nt_trajectory_plot_remove(dir);
	nt_cmd_view_page_remove(dir);
}

int nt_cli_fly(nutate_model *m, const char *config_name, int looks)
{
	nutate_model_info info;
	nutate_model_info_get(m, &info);
	nutate_flight res;
	nutate_error err = { 0 };
	nt_cli_catch_signals();
	nutate_fly_options fo = { .stop = &nt_cli_stop,
				  .output_dir = info.output_dir };
	int rc = nutate_model_fly(m, &fo, &res, &err);
	if (rc == NT_EINVAL) {
		fprintf(stderr, "nutate: %s: %s\n", config_name, err.msg);
		return NT_EXIT_USAGE;
	}
	remove_looks(info.output_dir);
	if (res.status == NUTATE_COMPLETED)
		print_impact(&res, info.imperial);
	else
		fprintf(stderr, "nutate: %s\n", res.message);
	if (rc == NT_EFAIL)
		fprintf(stderr, "nutate: output: %s\n", err.msg);
	printf("cost: %lu right-hand-side evaluations, %lu steps, %lu rejected, "
	       "%.3f s wall; results in %s/\n", res.rhs_evaluations, res.steps,
	       res.rejected_steps, res.wall_time, info.output_dir);
	int ok = rc == 0;
	nutate_flight_clear(&res);
	/* a failed run is drawn too, from the rows it kept: where it went
	 * wrong is what its user wants to see */
	if ((looks & NT_FLY_PLOT) &&
	    nt_cmd_plot_dir(info.output_dir, config_name))
		ok = 0;
	const char *dir = info.output_dir;
	if ((looks & NT_FLY_VIEW) && nt_cmd_view_dirs(&dir, 1, NULL))
		ok = 0;
	return ok ? NT_EXIT_OK : NT_EXIT_FAILED;
}

int nt_cmd_run(int argc, char **argv)
{
	run_args a;
	if (run_args_parse(argc, argv, &a))
		return NT_EXIT_USAGE;
	nutate_context *ctx = nt_cli_context(a.verbose);
	nutate_doc *doc = ctx ? run_args_doc(&a) : NULL;
	nutate_model *m = NULL;
	nutate_error err = { 0 };
	int rc = NT_EXIT_USAGE;
	if (doc && nutate_model_new(&m, ctx, doc, &err))
		fprintf(stderr, "nutate: %s\n", err.msg);
	else if (doc)
		rc = nt_cli_fly(m, run_args_name(&a),
				(a.plot ? NT_FLY_PLOT : 0) |
					(a.view ? NT_FLY_VIEW : 0));
	nutate_model_free(m);
	nutate_doc_free(doc);
	nutate_context_free(ctx);
	return rc;
}
