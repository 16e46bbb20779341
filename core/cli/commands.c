/* commands.c - the program's commands and their options (commands.h). */
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "mc.h"
#include "study.h"

#define SET { "-s", "section.key=value", "override one value of the config " \
	      "(repeatable; the last of a key wins)" }
#define VERBOSE { "-v", NULL, "plugin information messages on stderr" }
#define JOBS { "-j", "J", "worker processes (default: the online CPUs)" }
#define HELP { "-h, --help", NULL, "this help" }
#define END { NULL, NULL, NULL }

static const nt_cli_option run_options[] = {
	SET, { "-o", "DIR", "the output directory ([output] directory)" },
	VERBOSE, HELP, END,
};
static const nt_cli_option check_options[] = { SET, VERBOSE, HELP, END };
static const nt_cli_option study_options[] = {
	JOBS, { "-o", "DIR", "the output directory (default study-out)" },
	{ "-c", "CASE", "only this case (repeatable)" }, SET,
	{ "--no-plot", NULL, "write the gnuplot scripts, do not run gnuplot" },
	{ "-v", NULL, "a line per finished run" }, HELP, END,
};
static const nt_cli_option regress_options[] = {
	JOBS,
	{ "--update", NULL, "write the baselines of every combination that "
	  "does not pass" },
	{ "--update-all", NULL, "rewrite the baseline of every combination "
	  "that flew" },
	{ "--baselines", "DIR", "the baselines' directory instead of the "
	  "manifest's" },
	{ "-c", "GLOB", "only the combinations whose name matches "
	  "(repeatable)" },
	SET, { "--list", NULL, "print the combinations' names, fly nothing" },
	{ "--config", "NAME", "print combination NAME's config, fly nothing" },
	{ "-v", NULL, "every quantity of every run" }, HELP, END,
};
static const nt_cli_option mc_options[] = {
	{ "-n", "N", "runs (default: [dispersion] runs)" }, JOBS,
	{ "-o", "DIR", "the output directory (default mc-out)" }, SET,
	{ "--resume", NULL, "keep the rows of DIR/mc.csv, fly the others" },
	{ "--force", NULL, "replace the campaign DIR holds (without it, "
	  "nutate mc refuses to)" },
	{ "--no-plot", NULL, "write footprint.gp, do not run gnuplot" },
	{ "--no-mpi", NULL, "in an MPI build, do not join an MPI job" },
	{ "--chunk", "K", "runs a round per rank (default 1024)" }, VERBOSE,
	HELP, END,
};
static const nt_cli_option describe_options[] = {
	{ "--markdown", NULL, "the whole configuration reference" }, HELP,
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
	{ "plugins", "", "the plugins found, the broken files, the search "
	  "path", nt_cmd_plugins, no_options },
	{ "describe", "PLUGIN|SECTION|FORMAT", "the parameters of a plugin "
	  "or a section", nt_cmd_describe, describe_options },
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
		if (o->flag[0] == '-' && !strchr(o->flag, ','))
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
		char head[64];
		snprintf(head, sizeof head, "%s%s%s", o->flag,
			 o->arg ? " " : "", o->arg ? o->arg : "");
		fprintf(f, "  %-24s %s\n", head, o->doc);
	}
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
