/* cmd_check.c - `nutate check FILE`: a config's model built without
 * flying it (a [dispersion] section, which only `nutate mc` flies, is
 * checked too), or a study file or a regression manifest validated with
 * every run built. */
#include <stdio.h>

#include "cli.h"
#include "mc.h"
#include "regress.h"
#include "run_args.h"
#include "study.h"

static int check_model(const nutate_model *m, const char *config)
{
	size_t n = 0;
	nutate_error err = { 0 };
	if (nt_mc_check(m, &n, &err)) {
		fprintf(stderr, "nutate: %s\n", err.msg);
		return NT_EXIT_USAGE;
	}
	nutate_model_info info;
	nutate_model_info_get(m, &info);
	printf("%s: configuration is valid (%zu formulation instance%s, policy "
	       "'%s', %zu dispersed value%s)\n", config, info.n_formulations,
	       info.n_formulations == 1 ? "" : "s", info.policy, n,
	       n == 1 ? "" : "s");
	return NT_EXIT_OK;
}

/* A study file or a regression manifest: every run it would fly built. */
static int check_runs(nutate_context *ctx, const char *path, int study)
{
	nutate_error err = { 0 };
	int rc = study ? nt_study_check(ctx, path, &err)
		       : nt_regress_check(ctx, path, stderr, &err);
	if (rc) {
		fprintf(stderr, "nutate: %s\n", err.msg);
		return NT_EXIT_USAGE;
	}
	printf("%s: %s is valid (every run builds)\n", path,
	       study ? "study file" : "regression manifest");
	return NT_EXIT_OK;
}

int nt_cmd_check(int argc, char **argv)
{
	run_args a;
	if (run_args_parse(argc, argv, &a))
		return NT_EXIT_USAGE;
	if (!a.config) {
		fprintf(stderr, "nutate: check needs a CONFIG file\n");
		return NT_EXIT_USAGE;
	}
	nutate_context *ctx = nt_cli_context(a.verbose);
	nutate_doc *doc = ctx ? run_args_doc(&a) : NULL;
	nutate_model *m = NULL;
	nutate_error err = { 0 };
	int rc = NT_EXIT_USAGE;
	if (doc && (nutate_doc_has_section(doc, "study") ||
		    nutate_doc_has_section(doc, "regress")))
		rc = check_runs(ctx, a.config,
				nutate_doc_has_section(doc, "study"));
	else if (doc && nutate_model_new(&m, ctx, doc, &err))
		fprintf(stderr, "nutate: %s\n", err.msg);
	else if (doc)
		rc = check_model(m, a.config);
	nutate_model_free(m);
	nutate_doc_free(doc);
	nutate_context_free(ctx);
	return rc;
}
