/* cmd_mc_replay.c - `nutate mc CONFIG --replay I [-s ...] [-o DIR] [-v]`:
 * run I of the campaign flown alone, as a plain run with its trajectory
 * and summary, after the `nutate run` command that flies it the same way
 * (mc_replay.c gives its drawn values as overrides). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "mc.h"
#include "run_args.h"

/* The command line that flies the same run, for the user to keep. */
static void print_command(const run_args *a, unsigned long long run,
			  const char *text, size_t n)
{
	printf("replay of run %llu: nutate run %s", run, a->config);
	for (size_t i = 0; i < a->n_overrides; i++)
		printf(" -s '%s'", a->overrides[i]);
	for (const char *p = text; n--; p += strlen(p) + 1)
		printf(" -s '%s'", p);
	printf("\n");
}

int nt_cli_mc_replay(const char *config, const char *const *sets, size_t n,
		     unsigned long long run, const char *output_dir,
		     int verbose)
{
	run_args a = { .config = config, .output_dir = output_dir,
		       .verbose = verbose };
	for (size_t i = 0; i < n && i < NT_MAX_OVERRIDES; i++)
		a.overrides[a.n_overrides++] = sets[i];
	nutate_context *ctx = nt_cli_context(verbose);
	nutate_doc *doc = ctx ? run_args_doc(&a) : NULL;
	nutate_model *m = NULL;
	nutate_error err = { 0 };
	char *text = NULL;
	size_t k = 0;
	int rc = NT_EXIT_USAGE;
	if (doc && nt_mc_run_overrides(doc, ctx, run, &text, &k, &err) == 0) {
		print_command(&a, run, text, k);
		int bad = 0;
		const char *p = text;
		for (size_t i = 0; !bad && i < k; i++, p += strlen(p) + 1)
			bad = nutate_doc_assign(doc, p, &err);
		if (!bad && nutate_model_new(&m, ctx, doc, &err) == 0)
			rc = nt_cli_fly(m, config, 0);
	}
	if (rc == NT_EXIT_USAGE && err.msg[0])
		fprintf(stderr, "nutate: mc --replay %llu: %s\n", run,
			err.msg);
	free(text);
	nutate_model_free(m);
	nutate_doc_free(doc);
	nutate_context_free(ctx);
	return rc;
}
