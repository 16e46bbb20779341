/* cmd_run.c - `nutate run` and `nutate check`. */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "dispersion.h"
#include "model.h"
#include "output.h"
#include "simulation.h"

#define MAX_OVERRIDES 256

static volatile sig_atomic_t stop_requested;

static void on_signal(int sig)
{
	(void)sig;
	stop_requested = 1;
}

typedef struct run_args {
	const char *config;
	const char *overrides[MAX_OVERRIDES];
	size_t n_overrides;
	const char *output_dir;
	int verbose;
} run_args;

static int parse_args(int argc, char **argv, run_args *a)
{
	*a = (run_args){ 0 };
	for (int i = 0; i < argc; i++) {
		const char *arg = argv[i];
		int has_value = i + 1 < argc;
		if (strcmp(arg, "-s") == 0 && has_value &&
		    a->n_overrides < MAX_OVERRIDES)
			a->overrides[a->n_overrides++] = argv[++i];
		else if (strcmp(arg, "-o") == 0 && has_value)
			a->output_dir = argv[++i];
		else if (strcmp(arg, "-v") == 0)
			a->verbose = 1;
		else if (arg[0] != '-' && !a->config)
			a->config = arg;
		else {
			fprintf(stderr, "nutate: unexpected argument '%s' "
				"(see 'nutate --help')\n", arg);
			return -1;
		}
	}
	return 0;
}

static void print_impact(const nt_result *res, int imperial)
{
	/* A run that ends at end_time has no impact: show where it ended. */
	const nt_event_record *r = res->impacted ? &res->impact : &res->final;
	double f = imperial ? 0.3048 : 1;
	const char *l = imperial ? "ft" : "m";
	if (!res->impacted)
		printf("end: t = %.6f s, altitude %.4f %s\n", r->t,
		       r->env.altitude / f, l);
	printf("%s: t = %.6f s, latitude %.6f deg, longitude %.6f deg, "
	       "downrange %.3f %s, speed %.4f %s/s, angle of attack %.4f deg\n",
	       res->impacted ? "impact" : "final", r->t,
	       r->env.latitude * 57.29577951308232,
	       r->env.longitude * 57.29577951308232, r->downrange / f, l,
	       r->env.speed / f, l, r->env.alpha * 57.29577951308232);
	for (size_t i = 0; i < res->n_events; i++)
		printf("event %s: t = %.6f s, altitude %.6f %s\n",
		       res->events[i].name, res->events[i].t,
		       res->events[i].env.altitude / f, l);
}

static int fly(nt_model *m, const char *config_name)
{
	nt_output out;
	nt_result res;
	nt_err err = { 0 };
	if (nt_output_open(&out, &m->settings, &err)) {
		fprintf(stderr, "nutate: %s: %s\n", config_name, err.msg);
		return NT_EXIT_USAGE;
	}
	struct sigaction sa = { .sa_handler = on_signal };
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	nt_observer obs = nt_output_observer(&out);
	nt_simulate(m, &obs, &stop_requested, &res);
	int out_rc = nt_output_finish(&out, &res, config_name, &err);
	if (res.status == NT_RUN_COMPLETED)
		print_impact(&res, m->settings.imperial);
	else
		fprintf(stderr, "nutate: %s\n", res.message);
	if (out_rc)
		fprintf(stderr, "nutate: output: %s\n", err.msg);
	printf("cost: %lu right-hand-side evaluations, %lu steps, %lu rejected, "
	       "%.3f s wall; results in %s/\n", res.rhs_evaluations, res.steps,
	       res.rejected_steps, res.wall_time, out.dir);
	int ok = res.status == NT_RUN_COMPLETED && !out_rc;
	nt_result_free(&res);
	return ok ? NT_EXIT_OK : NT_EXIT_FAILED;
}

/* `nutate check`: the model loaded; a [dispersion] section, which only
 * `nutate mc` flies, is checked here too. */
static int check(const nt_model *m, const char *config)
{
	nt_dispersion d = { 0 };
	nt_err err = { 0 };
	if (nt_dispersion_read(&d, m, &err)) {
		fprintf(stderr, "nutate: %s\n", err.msg);
		nt_dispersion_free(&d);
		return NT_EXIT_USAGE;
	}
	printf("%s: configuration is valid (%zu formulation instance%s, policy "
	       "'%s', %zu dispersed value%s)\n", config, m->n_forms,
	       m->n_forms == 1 ? "" : "s", m->policy.plugin->desc->name, d.n,
	       d.n == 1 ? "" : "s");
	nt_dispersion_free(&d);
	return NT_EXIT_OK;
}

int nt_cmd_run(int argc, char **argv, int check_only)
{
	run_args a;
	if (parse_args(argc, argv, &a))
		return NT_EXIT_USAGE;
	if (check_only && !a.config) {
		fprintf(stderr, "nutate: check needs a CONFIG file\n");
		return NT_EXIT_USAGE;
	}
	nt_model_options opt = {
		.config_path = a.config ? a.config : "<built-in steep-low>",
		.config_text = a.config ? NULL : nt_default_config,
		.overrides = a.overrides,
		.n_overrides = a.n_overrides,
		.output_dir = a.output_dir,
		.verbose = a.verbose,
	};
	nt_model m;
	nt_err err = { 0 };
	if (nt_model_load(&m, &opt, &err)) {
		fprintf(stderr, "nutate: %s\n", err.msg);
		return NT_EXIT_USAGE;
	}
	int rc = NT_EXIT_OK;
	if (check_only)
		rc = check(&m, opt.config_path);
	else
		rc = fly(&m, opt.config_path);
	nt_model_free(&m);
	return rc;
}
