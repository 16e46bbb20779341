/* commands.c - the program's commands and their options (commands.h). */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cli.h"
#include "commands.h"
#include "mc.h"
#include "study.h"

#define SET { "-s", "section.key=value", "override one value of the config " \
	      "(repeatable; the last of a key wins)", "--set" }
#define VERBOSE { "-v", NULL, "plugin information messages on stderr", \
		  "--verbose" }
#define JOBS { "-j", "J", "worker processes (default: the online CPUs)", \
	       "--jobs" }
#define HELP { "-h", NULL, "this help", "--help" }
#define END { NULL, NULL, NULL, NULL }

static const nt_cli_option run_options[] = {
	SET, { "-o", "DIR", "the output directory ([output] directory)",
	  "--output" },
	{ "--plot", NULL, "draw the flight: DIR/trajectory.png and .svg "
	  "(gnuplot)", NULL },
	{ "--view", NULL, "a row at every step ([output] interval = 0 s "
	  "unless -s sets it) and DIR/view.html, the 3-D replay", NULL },
	VERBOSE, HELP, END,
};
static const nt_cli_option view_options[] = {
	{ "-o", "FILE", "the page (default DIR/view.html, of the first "
	  "DIR)", "--output" },
	HELP, END,
};
static const nt_cli_option check_options[] = { SET, VERBOSE, HELP, END };
static const nt_cli_option study_options[] = {
	JOBS, { "-o", "DIR", "the output directory (default study-out)",
	  "--output" },
	{ "-c", "CASE", "only this case (repeatable)", "--case" }, SET,
	{ "--no-plot", NULL, "write the gnuplot scripts, do not run gnuplot",
	  NULL },
	{ "--resume", NULL, "take the runs DIR/study-runs.journal kept, fly "
	  "the others", NULL },
	{ "-v", NULL, "a line per finished run", "--verbose" }, HELP, END,
};
static const nt_cli_option regress_options[] = {
	JOBS,
	{ "--update", NULL, "write the baselines of every combination that "
	  "does not pass", NULL },
	{ "--update-all", NULL, "rewrite the baseline of every combination "
	  "that flew", NULL },
	{ "--baselines", "DIR", "the baselines' directory instead of the "
	  "manifest's", NULL },
	{ "-c", "GLOB", "only the combinations whose name matches "
	  "(repeatable)", "--combination" },
	SET,
	{ "--list", NULL, "print the combinations' names, fly nothing", NULL },
	{ "--config", "NAME", "print combination NAME's config, fly nothing",
	  NULL },
	{ "-v", NULL, "every quantity of every run", "--verbose" }, HELP,
	END,
};
static const nt_cli_option mc_options[] = {
	{ "-n", "N", "runs (default: [dispersion] runs)", "--runs" }, JOBS,
	{ "-o", "DIR", "the output directory (default mc-out)",
	  "--output" }, SET,
	{ "--resume", NULL, "keep the rows of DIR/mc.csv, fly the others",
	  NULL },
	{ "--force", NULL, "replace the campaign DIR holds (without it, "
	  "nutate mc refuses to)", NULL },
	{ "--until", "TARGET", "fly in steps until the 95 % interval of a "
	  "statistic is within P % of it, -n runs the most: 'cep90 rel 1%'",
	  NULL },
	{ "--linear", NULL, "also predict the footprint by linear covariance "
	  "(nutate sensitivity, 4N + 1 flights) and show it beside the "
	  "campaign's", NULL },
	{ "--keep", "RUNS", "also keep the trajectories of chosen runs in "
	  "DIR/runs/run-I: '3,17,250', or 'worst N downrange|crossrange|time|"
	  "speed|miss'", NULL },
	{ "--replay", "I", "fly run I of mc.csv alone, as nutate run does: "
	  "its trajectory and summary in DIR (default the config's), after "
	  "the nutate run command that flies it", NULL },
	{ "--no-plot", NULL, "write footprint.gp, do not run gnuplot", NULL },
	{ "--no-mpi", NULL, "ignore an MPI launcher: run alone, as if "
	  "started without it", NULL },
	{ "--chunk", "K", "runs a round per rank (default 1024)", NULL },
	VERBOSE,
	HELP, END,
};
static const nt_cli_option sensitivity_options[] = {
	SET, { "-o", "DIR", "the output directory (default sensitivity-out)",
	  "--output" },
	{ "--no-plot", NULL, "write tornado.gp, do not run gnuplot", NULL },
	VERBOSE, HELP, END,
};
static const nt_cli_option describe_options[] = {
	{ "--markdown", NULL, "the whole configuration reference", NULL },
	{ "--names", NULL, "every name it takes, one a line", NULL },
	{ "--keys", NULL, "every SECTION.KEY= that -s sets, one a line",
	  NULL },
	HELP,
	END,
};
static const nt_cli_option no_options[] = { HELP, END };

const nt_cli_command nt_cli_commands[] = {
	{ "run", "[CONFIG]", "fly a config (the built-in steep-low case if "
	  "none is given)", nt_cmd_run, run_options },
	{ "check", "FILE", "validate a config, a study file or a regression "
	  "manifest without flying", nt_cmd_check, check_options },
	{ "study", "STUDY.ini", "a grid of runs against a converged "
	  "reference: tables and plots", nt_cmd_study, study_options },
	{ "regress", "MANIFEST.ini", "plugin combinations against stored "
	  "baselines", nt_cmd_regress, regress_options },
	{ "mc", "CONFIG", "a Monte Carlo campaign of a config's [dispersion]",
	  nt_cmd_mc, mc_options },
	{ "sensitivity", "CONFIG", "the impact's derivatives with respect "
	  "to each dispersed input, and the footprint they predict",
	  nt_cmd_sensitivity, sensitivity_options },
	{ "plot", "[DIR]", "draw a run's trajectory.csv (default "
	  "nutate-out) with gnuplot, as run --plot does", nt_cmd_plot,
	  no_options },
	{ "view", "[DIR] [DIR2]", "replay a run (default nutate-out) in "
	  "3-D in a browser, or two overlaid: writes DIR/view.html",
	  nt_cmd_view, view_options },
	{ "plugins", "", "the plugins found, the broken files, the search "
	  "path", nt_cmd_plugins, no_options },
	{ "describe", "PLUGIN|FILE.so|SECTION|FORMAT", "the parameters of a "
	  "plugin (by name, or those of a .so file named by a path with a "
	  "'/') or a section", nt_cmd_describe, describe_options },
	{ NULL, NULL, NULL, NULL, NULL },
};

const nt_cli_command *nt_cli_find(const char *name)
{
	for (const nt_cli_command *c = nt_cli_commands; c->name; c++)
		if (strcmp(c->name, name) == 0)
			return c;
	return NULL;
}

/* "[-s section.key=value]... [-o DIR]" */
static void synopsis(FILE *f, const nt_cli_command *c)
{
	fprintf(f, "nutate %s%s%s", c->name, *c->operands ? " " : "",
		c->operands);
	for (const nt_cli_option *o = c->options; o->flag; o++)
		if (strcmp(o->flag, "-h") != 0)
			fprintf(f, " [%s%s%s]%s", o->flag, o->arg ? " " : "",
				o->arg ? o->arg : "",
				strcmp(o->flag, "-s") == 0 ||
						strcmp(o->flag, "-c") == 0
					? "..."
					: "");
}

void nt_cli_usage(FILE *f)
{
	const char *lead = "usage:";
	for (const nt_cli_command *c = nt_cli_commands; c->name; c++) {
		fprintf(f, "%-6s ", lead);
		synopsis(f, c);
		fputc('\n', f);
		lead = "";
	}
	fprintf(f, "       nutate help COMMAND | nutate COMMAND --help | "
		"nutate --version\n"
		"       nutate help --man | nutate help --bash-completion\n"
		"With no CONFIG, 'run' flies the thesis' steep, low-velocity "
		"case.\nExit status: 0 success, 1 the simulation failed, 2 "
		"usage or configuration error.\n");
}

void nt_cli_help(FILE *f, const nt_cli_command *c)
{
	fprintf(f, "usage: ");
	synopsis(f, c);
	fprintf(f, "\n%s.\n\noptions:\n", c->summary);
	for (const nt_cli_option *o = c->options; o->flag; o++) {
		char head[96];
		snprintf(head, sizeof head, "%s%s%s%s%s", o->flag,
			 o->long_flag ? ", " : "",
			 o->long_flag ? o->long_flag : "", o->arg ? " " : "",
			 o->arg ? o->arg : "");
		fprintf(f, "  %-32s %s\n", head, o->doc);
	}
}

/* The option of c whose long flag is the start of a (up to '=' or its
 * end), or NULL. */
static const nt_cli_option *long_option(const nt_cli_command *c,
					 const char *a, size_t n)
{
	for (const nt_cli_option *o = c->options; o->flag; o++)
		if (o->long_flag && strlen(o->long_flag) == n &&
		    strncmp(o->long_flag, a, n) == 0)
			return o;
	return NULL;
}

int nt_cli_short_flags(const nt_cli_command *c, int argc, char **argv,
		       char ***out)
{
	/* at most one more argument for each (--set=X is two) */
	char **v = malloc(((size_t)argc * 2 + 1) * sizeof *v);
	if (!v)
		return -1;
	int n = 0;
	for (int i = 0; i < argc; i++) {
		const char *a = argv[i], *eq = strchr(a, '=');
		size_t len = eq ? (size_t)(eq - a) : strlen(a);
		const nt_cli_option *o =
			a[0] == '-' && a[1] == '-' ? long_option(c, a, len)
						   : NULL;
		if (!o) {
			v[n++] = argv[i];
			continue;
		}
		v[n++] = (char *)o->flag;
		if (eq && o->arg)
			v[n++] = (char *)eq + 1;
		else if (eq) /* --verbose=x: left for the command to refuse */
			v[n - 1] = argv[i];
	}
	v[n] = NULL;
	*out = v;
	return n;
}

int nt_cli_usage_error(const char *name, const char *fmt, const char *arg)
{
	fprintf(stderr, "nutate: %s: ", name);
	fprintf(stderr, fmt, arg);
	fprintf(stderr, "\nusage: ");
	const nt_cli_command *c = nt_cli_find(name);
	if (c)
		synopsis(stderr, c);
	fputc('\n', stderr);
	return NT_EXIT_USAGE;
}

int nt_cli_run_dir(const char *name, const char *dir)
{
	char path[4200];
	snprintf(path, sizeof path, "%s/trajectory.csv", dir);
	if (access(path, F_OK) == 0)
		return 0;
	snprintf(path, sizeof path, "%s/trajectory.partial.csv", dir);
	if (access(path, F_OK) == 0)
		return 0;
	fprintf(stderr, "nutate: %s: %s holds no trajectory.csv (nor a failed "
		"run's trajectory.partial.csv): not the directory of a run\n",
		name, dir);
	return NT_EXIT_USAGE;
}

int nt_cli_count(const char *s, unsigned long long max,
		 unsigned long long *out)
{
	char *end;
	if (*s < '0' || *s > '9')
		return -1;
	unsigned long long v = strtoull(s, &end, 10);
	if (end == s || *end || v < 1 || v > max)
		return -1;
	*out = v;
	return 0;
}
