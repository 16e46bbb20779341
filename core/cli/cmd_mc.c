/* cmd_mc.c - `nutate mc CONFIG [-n N] [-j J] [-o DIR] [-s section.key=value]...
 * [--resume] [--force] [--no-plot] [--no-mpi] [--chunk K] [-v]` (see mc.h,
 * docs/monte-carlo.md).
 *
 * In an MPI build (meson -Dmpi=true), a process started by mpirun or srun
 * (found from the launcher's environment) joins the MPI job and takes its
 * share of the runs; started alone, it runs as a serial build does. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"
#include "mc.h"

#define MAX_ARGS 256

static int usage_error(const char *fmt, const char *arg)
{
	return nt_cli_usage_error("mc", fmt, arg);
}


int nt_cmd_mc(int argc, char **argv)
{
	const char *file = NULL, *sets[MAX_ARGS];
	nt_mc_options o = { .plot = 1, .progress = isatty(2), .overrides = sets,
			    .log = stderr, .out = stdout,
			    .stop = &nt_cli_stop };
	int use_mpi = 1, verbose = 0;
	for (int i = 0; i < argc; i++) {
		const char *a = argv[i];
		int more = i + 1 < argc;
		unsigned long long v;
		if (strcmp(a, "-n") == 0 && more) {
			if (nt_cli_count(argv[++i], 100000000, &v))
				return usage_error("-n '%s': expected a number "
						   "of runs from 1 to 1e8",
						   argv[i]);
			o.runs = (size_t)v;
		} else if (strcmp(a, "-j") == 0 && more) {
			if (nt_cli_count(argv[++i], 4096, &v))
				return usage_error("-j '%s': expected a number "
						   "of workers >= 1", argv[i]);
			o.workers = (unsigned)v;
		} else if (strcmp(a, "--chunk") == 0 && more) {
			if (nt_cli_count(argv[++i], 1000000, &v))
				return usage_error("--chunk '%s': expected a "
						   "number of runs >= 1",
						   argv[i]);
			o.chunk = (size_t)v;
		} else if (strcmp(a, "-o") == 0 && more) {
			o.output_dir = argv[++i];
		} else if (strcmp(a, "-s") == 0 && more &&
			   o.n_overrides < MAX_ARGS) {
			sets[o.n_overrides++] = argv[++i];
		} else if (strcmp(a, "--resume") == 0) {
			o.resume = 1;
		} else if (strcmp(a, "--force") == 0) {
			o.force = 1;
		} else if (strcmp(a, "--no-plot") == 0) {
			o.plot = 0;
		} else if (strcmp(a, "--no-mpi") == 0) {
			use_mpi = 0;
		} else if (strcmp(a, "-v") == 0) {
			verbose = 1;
		} else if (a[0] != '-' && !file) {
			file = a;
		} else {
			return usage_error("unexpected argument '%s'", a);
		}
	}
	if (!file)
		return usage_error("%s", "needs a CONFIG file with a "
				   "[dispersion] section");
	nutate_error err = { 0 };
	int rank = 0;
#ifdef NT_HAVE_MPI
	nt_mc_comm comm;
	int mpi = use_mpi && nt_mc_mpi_launched();
	if (mpi) {
		if (nt_mc_mpi_start(&comm, &err)) {
			fprintf(stderr, "nutate: mc: %s\n", err.msg);
			return NT_EXIT_FAILED;
		}
		o.comm = &comm;
		rank = comm.rank;
	}
#else
	(void)use_mpi;
#endif
	nt_cli_catch_signals();
	o.ctx = nt_cli_context(verbose);
	int rc = o.ctx ? nt_mc_run(file, &o, &err) : 2;
	nutate_context_free(o.ctx);
#ifdef NT_HAVE_MPI
	if (mpi)
		nt_mc_mpi_end(&comm);
#endif
	/* Every MPI rank has the same error: rank 0 says it. */
	return nt_cli_exit_status(rc, rank == 0 ? &err : NULL);
}
