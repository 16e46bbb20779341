/* manual.c - the manual page nutate(1) and the bash completion script,
 * written from the table of commands and options (commands.h), so that
 * neither can drift from what the program takes.  `nutate help --man`
 * and `nutate help --bash-completion` print them; the build installs
 * both, and a test holds the committed copies to the program's. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"

/* s for troff: a leading '.' or '\'' made literal, '-' and '\\' escaped. */
static void roff(FILE *f, const char *s)
{
	if (*s == '.' || *s == '\'')
		fputs("\\&", f);
	for (; *s; s++) {
		if (*s == '-')
			fputs("\\-", f);
		else if (*s == '\\')
			fputs("\\e", f);
		else
			fputc(*s, f);
	}
}

static void man_option(FILE *f, const nt_cli_option *o)
{
	fputs(".TP\n.B ", f);
	roff(f, o->flag);
	if (o->long_flag) {
		fputs(", ", f);
		roff(f, o->long_flag);
	}
	if (o->arg) {
		fputs(" \\fI", f);
		roff(f, o->arg);
		fputs("\\fR", f);
	}
	fputc('\n', f);
	roff(f, o->doc);
	fputs(".\n", f);
}

static void man_command(FILE *f, const nt_cli_command *c)
{
	fputs(".SS ", f);
	roff(f, c->name);
	if (*c->operands) {
		fputs(" \\fI", f);
		roff(f, c->operands);
		fputs("\\fR", f);
	}
	fputc('\n', f);
	roff(f, c->summary);
	fputs(".\n", f);
	for (const nt_cli_option *o = c->options; o->flag; o++)
		man_option(f, o);
}

void nt_cli_man_page(FILE *f)
{
	fputs(".\\\" nutate(1), written by `nutate help --man` from the "
	      "program's\n.\\\" table of commands: do not edit.\n"
	      ".TH NUTATE 1 \"\" \"nutate\" \"User Commands\"\n"
	      ".SH NAME\nnutate \\- six-degree-of-freedom trajectories of "
	      "spinning bodies re-entering the atmosphere\n.SH SYNOPSIS\n",
	      f);
	for (const nt_cli_command *c = nt_cli_commands; c->name; c++) {
		fputs(".B nutate ", f);
		roff(f, c->name);
		fputc('\n', f);
		if (*c->operands) {
			fputs(".I ", f);
			roff(f, c->operands);
			fputc('\n', f);
		}
		fputs("[\\fIOPTION\\fR]...\n.br\n", f);
	}
	fputs(".B nutate help\n[\\fICOMMAND\\fR]\n.br\n"
	      ".B nutate \\-\\-version\n"
	      ".SH DESCRIPTION\n"
	      "nutate flies a config: an INI file naming the formulation of "
	      "the equations of motion, the atmosphere, the aerodynamics and "
	      "the policy that switches between formulations and steps, each "
	      "a plugin chosen by name, and the initial state, the vehicle "
	      "and the planet.  Every dimensional value takes a unit "
	      "(\\fB152.4 km\\fR, \\fB\\-75 deg\\fR, \\fB1/16 s\\fR); a bare "
	      "number is taken only for a plain value or 0.  \\fBnutate "
	      "describe\\fR lists every key of every section and plugin.\n"
	      ".PP\nLong options take their value after a blank or an "
	      "equals sign (\\fB\\-\\-set=initial.speed=12000\\ ft/s\\fR).\n"
	      ".SH COMMANDS\n", f);
	for (const nt_cli_command *c = nt_cli_commands; c->name; c++)
		man_command(f, c);
	fputs(".SH EXIT STATUS\n"
	      ".TP\n.B 0\nsuccess.\n"
	      ".TP\n.B 1\nthe simulation failed (unstable, a plugin's fatal "
	      "status, no impact before max_time, interrupted, the results "
	      "could not be written), or what a command wrote on the "
	      "standard output was lost (a full disk).\n"
	      ".TP\n.B 2\na usage or configuration error: nothing was flown.\n"
	      ".SH ENVIRONMENT\n.TP\n.B NUTATE_PLUGIN_PATH\n"
	      "directories searched for plugins before the build tree and the "
	      "installed ones, colon-separated.\n"
	      ".SH FILES\n.TP\n.I DIR/trajectory.csv\n"
	      "a row per output interval and event, each number with the "
	      "fewest digits that read back exactly.\n"
	      ".TP\n.I DIR/summary.ini\n"
	      "the status, the impact, every event, the final state, the "
	      "cost, and the provenance (version, date, the config's and the "
	      "plugins' SHA\\-256).\n"
	      ".SH SEE ALSO\nThe documentation in the source tree: README.md, "
	      "docs/config\\-reference.md, docs/monte\\-carlo.md, "
	      "docs/plugin\\-guide.md, docs/embedding.md, docs/python.md.\n",
	      f);
}

/* The words of c's options, blank-separated. */
static void option_words(FILE *f, const nt_cli_command *c)
{
	for (const nt_cli_option *o = c->options; o->flag; o++) {
		fprintf(f, " %s", o->flag);
		if (o->long_flag)
			fprintf(f, " %s", o->long_flag);
	}
}

void nt_cli_bash_completion(FILE *f)
{
	fputs("# bash completion for nutate, written by `nutate help "
	      "--bash-completion`\n# from the program's table of commands: "
	      "do not edit.\n_nutate()\n{\n"
	      "\tlocal cur=${COMP_WORDS[COMP_CWORD]} "
	      "prev=${COMP_WORDS[COMP_CWORD-1]}\n"
	      "\tlocal cmd=${COMP_WORDS[1]} opts\n"
	      "\tif [ \"$COMP_CWORD\" -eq 1 ]; then\n"
	      "\t\tCOMPREPLY=($(compgen -W \"", f);
	for (const nt_cli_command *c = nt_cli_commands; c->name; c++)
		fprintf(f, "%s ", c->name);
	fputs("help --version --help\" -- \"$cur\"))\n\t\treturn\n\tfi\n"
	      "\tcase $prev in\n"
	      "\t-s | --set)\n"
	      "\t\tCOMPREPLY=($(compgen -W \"$(\"${COMP_WORDS[0]}\" describe "
	      "--keys 2>/dev/null | sort -u)\" -- \"$cur\"))\n"
	      "\t\tcompopt -o nospace 2>/dev/null\n\t\treturn ;;\n"
	      "\t-o | --output | --baselines)\n"
	      "\t\tCOMPREPLY=($(compgen -d -- \"$cur\"))\n\t\treturn ;;\n"
	      "\t-j | --jobs | -n | --runs | --chunk | -c | --case | "
	      "--combination | --config)\n\t\treturn ;;\n"
	      "\tesac\n\tcase $cmd in\n", f);
	for (const nt_cli_command *c = nt_cli_commands; c->name; c++) {
		fprintf(f, "\t%s) opts=\"", c->name);
		option_words(f, c);
		fputs("\" ;;\n", f);
	}
	fputs("\thelp)\n\t\tCOMPREPLY=($(compgen -W \"", f);
	for (const nt_cli_command *c = nt_cli_commands; c->name; c++)
		fprintf(f, "%s ", c->name);
	fputs("\" -- \"$cur\"))\n\t\treturn ;;\n\tesac\n"
	      "\tif [[ $cur == -* ]]; then\n"
	      "\t\tCOMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
	      "\telif [ \"$cmd\" = describe ]; then\n"
	      "\t\tCOMPREPLY=($(compgen -W \"$(\"${COMP_WORDS[0]}\" describe "
	      "--names 2>/dev/null)\" -- \"$cur\"))\n"
	      "\telif [ \"$cmd\" != plugins ]; then\n"
	      "\t\tCOMPREPLY=($(compgen -f -X '!*.ini' -- \"$cur\") "
	      "$(compgen -d -- \"$cur\"))\n"
	      "\tfi\n}\ncomplete -F _nutate nutate\n", f);
}
