/* cli.h - the nutate commands (run, check, plugins, describe). */
#ifndef NUTATE_CLI_H
#define NUTATE_CLI_H

/* Exit statuses. */
enum { NT_EXIT_OK = 0, NT_EXIT_FAILED = 1, NT_EXIT_USAGE = 2 };

int nt_cmd_run(int argc, char **argv, int check_only);
int nt_cmd_plugins(int argc, char **argv);
int nt_cmd_describe(int argc, char **argv);

/* The built-in default config (configs/thesis/steep-low.ini). */
extern const char nt_default_config[];

#endif
