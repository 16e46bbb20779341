/* cmd_study.c - `nutate study STUDY.ini [-j J] [-o DIR] [-c CASE]...
 * [-s section.key=value]... [--no-plot] [--resume] [-v]` (see study.h,
 * docs/study.md). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"
#include "study.h"

#define MAX_ARGS 256

static int usage_error(const char *fmt, const char *arg)
{
	return nt_cli_usage_error("study", fmt, arg);
}

int nt_cmd_study(int argc, char **argv)
{
	const char *file = NULL, *cases[MAX_ARGS], *sets[MAX_ARGS];
	nt_study_options o = { .plot = 1 };
	for (int i = 0; i < argc; i++) {
		const char *a = argv[i];
		int more = i + 1 < argc;
		unsigned long long j;
		if (strcmp(a, "-j") == 0 && more) {
			if (nt_cli_count(argv[++i], 4096, &j))
				return usage_error("-j '%s': expected a number "
						   "of workers from 1 to 4096", argv[i]);
			o.workers = (unsigned)j;
		} else if (strcmp(a, "-o") == 0 && more) {
			o.output_dir = argv[++i];
		} else if (strcmp(a, "-c") == 0 && more &&
			   o.n_cases < MAX_ARGS) {
			cases[o.n_cases++] = argv[++i];
		} else if (strcmp(a, "-s") == 0 && more &&
			   o.n_overrides < MAX_ARGS) {
			sets[o.n_overrides++] = argv[++i];
		} else if (strcmp(a, "--no-plot") == 0) {
			o.plot = 0;
		} else if (strcmp(a, "--resume") == 0) {
			o.resume = 1;
		} else if (strcmp(a, "-v") == 0) {
			o.verbose = 1;
		} else if (a[0] != '-' && !file) {
			file = a;
		} else {
			return usage_error("unexpected argument '%s'", a);
		}
	}
	if (!file)
		return usage_error("%s", "needs a STUDY.ini file");
	o.cases = cases;
	o.overrides = sets;
	o.log = stderr;
	o.progress = isatty(2); /* a line that redraws itself: terminals */
	o.ctx = nt_cli_context(o.verbose);
	if (!o.ctx)
		return NT_EXIT_FAILED;
	nt_cli_catch_signals();
	o.stop = &nt_cli_stop;
	nutate_error err = { 0 };
	int rc = nt_study_run(file, &o, &err);
	nutate_context_free(o.ctx);
	return nt_cli_exit_status(rc, &err);
}
