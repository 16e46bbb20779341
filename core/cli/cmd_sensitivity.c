/* cmd_sensitivity.c - `nutate sensitivity CONFIG [-s ...] [-o DIR]
 * [--no-plot] [-v]`: the impact's derivatives with respect to the
 * dispersed inputs of [dispersion], and the linear covariance they
 * predict (sensitivity.h, docs/monte-carlo.md). */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "run_args.h"
#include "sensitivity.h"

int nt_cmd_sensitivity(int argc, char **argv)
{
	run_args a = { 0 };
	int plot = 1;
	for (int i = 0; i < argc; i++) {
		const char *s = argv[i];
		int more = i + 1 < argc;
		if (strcmp(s, "-s") == 0 && more &&
		    a.n_overrides < NT_MAX_OVERRIDES)
			a.overrides[a.n_overrides++] = argv[++i];
		else if (strcmp(s, "-o") == 0 && more)
			a.output_dir = argv[++i];
		else if (strcmp(s, "--no-plot") == 0)
			plot = 0;
		else if (strcmp(s, "-v") == 0)
			a.verbose = 1;
		else if (s[0] != '-' && !a.config)
			a.config = s;
		else
			return nt_cli_usage_error("sensitivity", "unexpected "
						  "argument '%s'", s);
	}
	if (!a.config)
		return nt_cli_usage_error("sensitivity", "%s", "needs a CONFIG "
					  "file with a [dispersion] section");
	/* -o is the analysis's directory, not the config's [output] one */
	const char *dir = a.output_dir;
	a.output_dir = NULL;
	nutate_context *ctx = nt_cli_context(a.verbose);
	nutate_doc *doc = ctx ? run_args_doc(&a) : NULL;
	nutate_error err = { 0 };
	int rc = NT_EXIT_USAGE;
	if (doc) {
		nt_cli_catch_signals();
		nt_sens_options o = { .ctx = ctx, .doc = doc,
				      .config = a.config, .output_dir = dir,
				      .plot = plot, .out = stdout,
				      .log = stderr, .stop = &nt_cli_stop };
		rc = nt_sensitivity_run(&o, NULL, &err);
		if (rc)
			fprintf(stderr, "nutate: sensitivity: %s\n", err.msg);
		rc = nt_cli_exit_status(rc, NULL); /* said just above */
	}
	nutate_doc_free(doc);
	nutate_context_free(ctx);
	return rc;
}
