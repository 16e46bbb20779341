/* main.c - the nutate program: dispatch to a command.  Only main()
 * decides the process' exit status. */
#include <errno.h>
#include <stdio.h>
#include <stdio_ext.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"

#ifndef NT_HAVE_MPI
#define NT_HAVE_MPI 0
#endif

static int version(void)
{
	printf("nutate %s (libnutate %s, plugin ABI %d.%d; MPI %s)\n",
	       NT_PROGRAM_VERSION, nutate_version(), NT_ABI_MAJOR,
	       NT_ABI_MINOR, NT_HAVE_MPI ? "yes" : "no");
	return NT_EXIT_OK;
}

/* -h or --help among a command's arguments. */
static int asks_help(int argc, char **argv)
{
	for (int i = 0; i < argc; i++)
		if (strcmp(argv[i], "-h") == 0 ||
		    strcmp(argv[i], "--help") == 0)
			return 1;
	return 0;
}

static int unknown(const char *cmd)
{
	const char *names[16];
	size_t n = 0;
	for (const nt_cli_command *c = nt_cli_commands; c->name && n < 16;
	     c++)
		names[n++] = c->name;
	char hint[64];
	fprintf(stderr, "nutate: unknown command '%s'%s (see 'nutate help')\n",
		cmd, nutate_did_you_mean(hint, sizeof hint, "; ", '\'',
					 nutate_suggest(cmd, names, n)));
	return NT_EXIT_USAGE;
}

/* `nutate help [COMMAND | --man | --bash-completion]`. */
static int help(int argc, char **argv)
{
	if (argc == 0) {
		nt_cli_usage(stdout);
		return NT_EXIT_OK;
	}
	if (strcmp(argv[0], "--man") == 0) {
		nt_cli_man_page(stdout);
		return NT_EXIT_OK;
	}
	if (strcmp(argv[0], "--bash-completion") == 0) {
		nt_cli_bash_completion(stdout);
		return NT_EXIT_OK;
	}
	const nt_cli_command *c = nt_cli_find(argv[0]);
	if (!c)
		return unknown(argv[0]);
	nt_cli_help(stdout, c);
	return NT_EXIT_OK;
}

/* The command's status, unless what it wrote on the standard output was
 * lost (a full disk, a closed pipe): a report or a reference nobody got
 * is a failure, said here, never an exit status of 0.  A standard output
 * closed before the start and never written to loses nothing (as
 * coreutils' close_stdout). */
static int stdout_written(int rc)
{
	int pending = __fpending(stdout) != 0, failed = ferror(stdout) != 0;
	if (fclose(stdout) == 0 && !failed)
		return rc;
	if (!failed && !pending && errno == EBADF)
		return rc;
	fprintf(stderr, "nutate: cannot write the standard output: %s\n",
		failed && errno == 0 ? "a write failed" : strerror(errno));
	return rc == NT_EXIT_OK ? NT_EXIT_FAILED : rc;
}

static int dispatch(int argc, char **argv)
{
	if (argc < 2) {
		nt_cli_usage(stderr);
		return NT_EXIT_USAGE;
	}
	const char *cmd = argv[1];
	if (strcmp(cmd, "--version") == 0 || strcmp(cmd, "version") == 0)
		return version();
	if (strcmp(cmd, "-h") == 0 || strcmp(cmd, "--help") == 0 ||
	    strcmp(cmd, "help") == 0)
		return help(argc - 2, argv + 2);
	const nt_cli_command *c = nt_cli_find(cmd);
	if (!c)
		return unknown(cmd);
	if (asks_help(argc - 2, argv + 2)) {
		nt_cli_help(stdout, c);
		return NT_EXIT_OK;
	}
	char **args;
	int n = nt_cli_short_flags(c, argc - 2, argv + 2, &args);
	if (n < 0) {
		fprintf(stderr, "nutate: out of memory\n");
		return NT_EXIT_FAILED;
	}
	int rc = c->run(n, args);
	free(args);
	return rc;
}

int main(int argc, char **argv)
{
	return stdout_written(dispatch(argc, argv));
}
