/* cmd_plot.c - `nutate plot [DIR]`: the quick look of a run already made
 * (DIR/trajectory.csv, as `nutate run --plot` draws it). */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "gnuplot.h"
#include "run_summary.h"
#include "trajectory_plot.h"

/* The picture's title: the config summary.ini names, else the directory. */
static void run_title(const char *dir, char *title, size_t len)
{
	nt_run_summary sum = { 0 };
	nutate_error err = { 0 };
	snprintf(title, len, "%s", dir);
	if (nt_run_summary_read(&sum, dir, &err))
		return;
	nt_run_summary_value(&sum, "run", "config", title, len);
	nt_run_summary_free(&sum);
}

int nt_cmd_plot_dir(const char *dir, const char *title)
{
	nutate_error err = { 0 };
	if (nt_trajectory_plot(dir, title, stderr, &err)) {
		fprintf(stderr, "nutate: plot: %s\n", err.msg);
		return NT_EXIT_FAILED;
	}
	printf("plot: %s/trajectory.gp%s\n", dir,
	       nt_gnuplot_found() ? ", trajectory.png, trajectory.svg" : "");
	return NT_EXIT_OK;
}

int nt_cmd_plot(int argc, char **argv)
{
	if (argc > 1 || (argc == 1 && argv[0][0] == '-'))
		return nt_cli_usage_error("plot", "takes one directory, not "
					  "'%s'", argv[argc - 1]);
	const char *dir = argc ? argv[0] : "nutate-out";
	int rc = nt_cli_run_dir("plot", dir);
	if (rc)
		return rc;
	char title[1024];
	run_title(dir, title, sizeof title);
	return nt_cmd_plot_dir(dir, title);
}
