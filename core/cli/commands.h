/* commands.h - the table of the program's commands and their options:
 * the one place `nutate help`, `nutate CMD --help` and the usage lines
 * read them from. */
#ifndef NUTATE_COMMANDS_H
#define NUTATE_COMMANDS_H

#include <stdio.h>

typedef struct nt_cli_option {
	const char *flag; /* "-s" */
	const char *arg;  /* "section.key=value", or NULL: takes none */
	const char *doc;
	const char *long_flag; /* "--set": the same option, GNU style
				* (--set X or --set=X); NULL: none */
} nt_cli_option;

typedef struct nt_cli_command {
	const char *name;     /* "run" */
	const char *operands; /* "[CONFIG]" */
	const char *summary;  /* one line */
	int (*run)(int argc, char **argv); /* argv after the name */
	const nt_cli_option *options; /* ended by a NULL flag */
} nt_cli_command;

/* Every command, ended by an entry whose name is NULL. */
extern const nt_cli_command nt_cli_commands[];

/* The command called name, or NULL. */
const nt_cli_command *nt_cli_find(const char *name);

/* The general usage: one line a command. */
void nt_cli_usage(FILE *f);

/* "nutate: NAME: " + fmt (with arg) + the command's synopsis, on
 * stderr; returns NT_EXIT_USAGE. */
int nt_cli_usage_error(const char *name, const char *fmt, const char *arg);
/* 0 when dir holds a run's trajectory (complete or not), else the message
 * on stderr and NT_EXIT_USAGE: for commands that read a run (plot,
 * view). */
int nt_cli_run_dir(const char *name, const char *dir);

/* s as a count from 1 to max (digits only): 0, or -1. */
int nt_cli_count(const char *s, unsigned long long max,
		 unsigned long long *out);

/* One command's help: synopsis, summary and every option. */
void nt_cli_help(FILE *f, const nt_cli_command *c);

/* argv (argc arguments after the command's name) with every long option
 * of c's table made its short flag ("--set=X" and "--set X" become "-s"
 * "X"), into a new array (*out, its count the return; free(*out)); -1
 * when out of memory.  The commands parse short flags alone. */
int nt_cli_short_flags(const nt_cli_command *c, int argc, char **argv,
		       char ***out);

/* The manual page nutate(1), in troff, from the same tables. */
void nt_cli_man_page(FILE *f);

/* A bash completion script for the commands, their options, plugin
 * names and config keys, from the same tables. */
void nt_cli_bash_completion(FILE *f);

#endif
