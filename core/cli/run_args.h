/* run_args.h - the arguments `nutate run` and `nutate check` share: a
 * config file, -s overrides, -o and -v, and the document they make. */
#ifndef NUTATE_RUN_ARGS_H
#define NUTATE_RUN_ARGS_H

#include <stddef.h>

#include "nutate/nutate.h"

#define NT_MAX_OVERRIDES 256

typedef struct run_args {
	const char *config; /* NULL: the built-in steep-low case */
	const char *overrides[NT_MAX_OVERRIDES];
	size_t n_overrides;
	const char *output_dir;
	int verbose;
	int plot; /* --plot: trajectory.gp, and its pictures with gnuplot */
	int view; /* --view: a row at every step, and DIR/view.html */
} run_args;

/* Fill a from argv; prints why and returns -1 on a bad argument. */
int run_args_parse(int argc, char **argv, run_args *a);

/* The name messages give the config. */
const char *run_args_name(const run_args *a);

/* The config with -s and -o applied (after --view's interval, so that
 * -s output.interval wins), or NULL after printing why. */
nutate_doc *run_args_doc(const run_args *a);

#endif
