/* cmd_regress.c - `nutate regress MANIFEST.ini [-j J] [--update |
 * --update-all] [--baselines DIR] [-c GLOB]... [-s section.key=value]...
 * [--list] [--config NAME] [-v]` (see regress.h, docs/regression.md). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "regress.h"

#define MAX_ARGS 256

static int usage_error(const char *fmt, const char *arg)
{
	return nt_cli_usage_error("regress", fmt, arg);
}

int nt_cmd_regress(int argc, char **argv)
{
	const char *file = NULL, *only[MAX_ARGS], *sets[MAX_ARGS];
	nt_regress_options o = { 0 };
	for (int i = 0; i < argc; i++) {
		const char *a = argv[i];
		int more = i + 1 < argc;
		unsigned long long j;
		if (strcmp(a, "-j") == 0 && more) {
			if (nt_cli_count(argv[++i], 4096, &j))
				return usage_error("-j '%s': expected a number "
						   "of workers from 1 to 4096", argv[i]);
			o.workers = (unsigned)j;
		} else if (strcmp(a, "--update") == 0) {
			o.update = o.update ? o.update : 1;
		} else if (strcmp(a, "--update-all") == 0) {
			o.update = 2;
		} else if (strcmp(a, "--baselines") == 0 && more) {
			o.baselines = argv[++i];
		} else if (strcmp(a, "-c") == 0 && more && o.n_only < MAX_ARGS) {
			only[o.n_only++] = argv[++i];
		} else if (strcmp(a, "-s") == 0 && more &&
			   o.n_overrides < MAX_ARGS) {
			sets[o.n_overrides++] = argv[++i];
		} else if (strcmp(a, "--list") == 0) {
			o.list = 1;
		} else if (strcmp(a, "--config") == 0 && more) {
			o.show = argv[++i];
		} else if (strcmp(a, "-v") == 0) {
			o.verbose = 1;
		} else if (a[0] != '-' && !file) {
			file = a;
		} else {
			return usage_error("unexpected argument '%s'", a);
		}
	}
	if (!file)
		return usage_error("%s", "needs a MANIFEST.ini file");
	o.only = only;
	o.overrides = sets;
	/* -v is the table's: plugin messages stay at their usual level. */
	o.ctx = nt_cli_context(0);
	if (!o.ctx)
		return NT_EXIT_USAGE;
	nt_cli_catch_signals();
	o.stop = &nt_cli_stop;
	nutate_error err = { 0 };
	int rc = nt_regress_run(file, &o, NULL, &err);
	nutate_context_free(o.ctx);
	return nt_cli_exit_status(rc, &err);
}
