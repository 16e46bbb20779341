/* cmd_mc.c - `nutate mc CONFIG [-n N] [-j J] [-o DIR] [-s section.key=value]...
 * [--resume] [--force] [--no-plot] [--no-mpi] [--chunk K] [-v]` (see mc.h,
 * docs/monte-carlo.md).
 *
 * In an MPI build (meson -Dmpi=true), a process started by mpirun or srun
 * (found from the launcher's environment) joins the MPI job and takes its
 * share of the runs; started alone, it runs as a serial build does.  A
 * build without MPI started as one of several ranks refuses to fly. */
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


/* A run number: digits only, below 2^63. */
static int parse_run(const char *s, unsigned long long *out)
{
	if (!*s || strspn(s, "0123456789") != strlen(s) || strlen(s) > 18)
		return -1;
	*out = strtoull(s, NULL, 10);
	return 0;
}

/* What the command line asks for. */
typedef struct mc_args {
	const char *file, *sets[MAX_ARGS];
	nt_mc_options o;
	int use_mpi, verbose, replay;
	unsigned long long replay_run;
	nt_mc_keep keep;
	nt_mc_until until;
} mc_args;

/* A count option's value into *out: 0, or the usage error's status. */
static int count_arg(const char *flag, const char *v, unsigned long long max,
		     const char *what, unsigned long long *out)
{
	if (nt_cli_count(v, max, out) == 0)
		return 0;
	char fmt[160];
	snprintf(fmt, sizeof fmt, "%s '%%s': expected %s", flag, what);
	return usage_error(fmt, v);
}

/* argv into *m: 0, or the usage error's exit status. */
static int parse_args(int argc, char **argv, mc_args *m)
{
	nt_mc_options *o = &m->o;
	unsigned long long v;
	for (int i = 0; i < argc; i++) {
		const char *a = argv[i];
		int more = i + 1 < argc, rc = 0;
		if (strcmp(a, "-n") == 0 && more) {
			rc = count_arg(a, argv[++i], 100000000, "a number of "
				       "runs from 1 to 100000000", &v);
			o->runs = (size_t)v;
		} else if (strcmp(a, "-j") == 0 && more) {
			rc = count_arg(a, argv[++i], 4096, "a number of "
				       "workers from 1 to 4096", &v);
			o->workers = (unsigned)v;
		} else if (strcmp(a, "--chunk") == 0 && more) {
			rc = count_arg(a, argv[++i], 1000000, "a number of "
				       "runs from 1 to 1000000", &v);
			o->chunk = (size_t)v;
		} else if (strcmp(a, "-o") == 0 && more) {
			o->output_dir = argv[++i];
		} else if (strcmp(a, "-s") == 0 && more &&
			   o->n_overrides < MAX_ARGS) {
			m->sets[o->n_overrides++] = argv[++i];
		} else if (strcmp(a, "--replay") == 0 && more) {
			m->replay = 1;
			if (parse_run(argv[++i], &m->replay_run))
				rc = usage_error("--replay '%s': expected a "
						 "run number from mc.csv (0, "
						 "1, ...)", argv[i]);
		} else if (strcmp(a, "--keep") == 0 && more) {
			nutate_error err = { 0 };
			if (nt_mc_keep_parse(argv[++i], &m->keep, &err))
				rc = usage_error("%s", err.msg);
			o->keep = &m->keep;
		} else if (strcmp(a, "--until") == 0 && more) {
			nutate_error err = { 0 };
			if (nt_mc_until_parse(argv[++i], &m->until, &err))
				rc = usage_error("%s", err.msg);
			o->until = &m->until;
		} else if (strcmp(a, "--linear") == 0) {
			o->linear = 1;
		} else if (strcmp(a, "--resume") == 0) {
			o->resume = 1;
		} else if (strcmp(a, "--force") == 0) {
			o->force = 1;
		} else if (strcmp(a, "--no-plot") == 0) {
			o->plot = 0;
		} else if (strcmp(a, "--no-mpi") == 0) {
			m->use_mpi = 0;
		} else if (strcmp(a, "-v") == 0) {
			m->verbose = 1;
		} else if (a[0] != '-' && !m->file) {
			m->file = a;
		} else {
			rc = usage_error("unexpected argument '%s'", a);
		}
		if (rc)
			return rc;
	}
	if (!m->file)
		return usage_error("%s", "needs a CONFIG file with a "
				   "[dispersion] section");
	return 0;
}

#ifndef NT_HAVE_MPI
/* Each rank of mpirun -n R would fly the whole campaign, the same one,
 * into the same directory: R times the work for one campaign's files. */
static int refuse_launcher(void)
{
	fprintf(stderr, "nutate: mc: started by an MPI launcher, but this "
		"nutate is built without MPI: build it with meson "
		"-Dmpi=true, or run it without the launcher\n");
	return NT_EXIT_USAGE;
}
#endif

/* --replay flies one run into one directory: under a launcher of R
 * ranks, in either build, each rank would fly it, into that directory. */
static int refuse_replay(void)
{
	fprintf(stderr, "nutate: mc: --replay flies one run of the campaign: "
		"run it without the MPI launcher (or with --no-mpi)\n");
	return NT_EXIT_USAGE;
}

int nt_cmd_mc(int argc, char **argv)
{
	mc_args m = { .use_mpi = 1 };
	m.o = (nt_mc_options){ .plot = 1, .progress = isatty(2),
			       .overrides = m.sets, .log = stderr,
			       .out = stdout, .stop = &nt_cli_stop };
	int bad = parse_args(argc, argv, &m);
	if (bad)
		return bad;
	nt_mc_options o = m.o;
	const char *file = m.file;
	int use_mpi = m.use_mpi, verbose = m.verbose;
	if (m.replay && use_mpi && nt_mc_launched_ranks() > 1)
		return refuse_replay();
	if (m.replay && o.runs && m.replay_run >= o.runs) {
		fprintf(stderr, "nutate: mc: --replay %llu: a campaign of %zu "
			"runs (-n) has the runs 0 to %zu\n", m.replay_run,
			o.runs, o.runs - 1);
		return NT_EXIT_USAGE;
	}
	if (m.replay)
		return nt_cli_mc_replay(file, m.sets, o.n_overrides,
					m.replay_run, o.output_dir, verbose);
	nutate_error err = { 0 };
	int rank = 0;
#ifdef NT_HAVE_MPI
	nt_mc_comm comm;
	int mpi = use_mpi && nt_mc_launched_ranks() > 0;
	if (mpi) {
		if (nt_mc_mpi_start(&comm, &err)) {
			fprintf(stderr, "nutate: mc: %s\n", err.msg);
			return NT_EXIT_FAILED;
		}
		o.comm = &comm;
		rank = comm.rank;
	}
#else
	if (use_mpi && nt_mc_launched_ranks() > 1)
		return refuse_launcher();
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
