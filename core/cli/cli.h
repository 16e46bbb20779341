/* cli.h - the nutate program's commands.  This layer alone parses
 * arguments, prints to the terminal, installs signal handlers and chooses
 * exit statuses; everything else is the library's or an application's. */
#ifndef NUTATE_CLI_H
#define NUTATE_CLI_H

#include <signal.h>

#include "nutate/nutate.h"

/* Exit statuses. */
enum { NT_EXIT_OK = 0, NT_EXIT_FAILED = 1, NT_EXIT_USAGE = 2 };

int nt_cmd_run(int argc, char **argv);
int nt_cmd_check(int argc, char **argv);
int nt_cmd_plugins(int argc, char **argv);
int nt_cmd_describe(int argc, char **argv);
int nt_cmd_plot(int argc, char **argv);
int nt_cmd_sensitivity(int argc, char **argv);
/* What `nutate run` makes of a flight beside its files. */
enum { NT_FLY_PLOT = 1, /* --plot: the quick look (gnuplot) */
       NT_FLY_VIEW = 2  /* --view: DIR/view.html */ };
/* Fly m as `nutate run` does: the impact and events on stdout, its files
 * in its [output] directory, and what looks asks (NT_FLY_*); the exit
 * status (cmd_run.c). */
int nt_cli_fly(nutate_model *m, const char *config_name, int looks);
/* `nutate mc CONFIG --replay I`: run I of the campaign alone, as a plain
 * run with its trajectory (cmd_mc_replay.c). */
int nt_cli_mc_replay(const char *config, const char *const *sets, size_t n,
		     unsigned long long run, const char *output_dir,
		     int verbose);
/* The quick look of DIR/trajectory.csv, titled title (run --plot too). */
int nt_cmd_plot_dir(const char *dir, const char *title);
int nt_cmd_view(int argc, char **argv);
/* DIR/view.html of the runs in dirs (1 or 2), or the page at out; its
 * name on stdout; the exit status (cmd_view.c). */
int nt_cmd_view_dirs(const char *const *dirs, size_t n, const char *out);
/* DIR/view.html removed (an earlier run's page beside new results). */
void nt_cmd_view_page_remove(const char *dir);
int nt_cmd_regress(int argc, char **argv); /* argv after "regress" */

/* The built-in default config (configs/thesis/steep-low.ini). */
extern const char nt_default_config[];

/* The context every command works in: the default plugin search path,
 * plugin messages on stderr (INFO ones with verbose), and the sections
 * of the applications declared.  Prints why and returns NULL when it
 * cannot be made. */
nutate_context *nt_cli_context(int verbose);

/* An application's status (NT_APP_*, apps.h) as the exit status: 0, 1
 * for a run that flew and failed or whose results could not all be
 * written, 2 for input refused; for those two, err's message on stderr
 * when err is not NULL and holds one. */
int nt_cli_exit_status(int app_status, const nutate_error *err);

/* Set by SIGINT and SIGTERM once nt_cli_catch_signals() ran. */
extern volatile sig_atomic_t nt_cli_stop;
void nt_cli_catch_signals(void);

#endif
