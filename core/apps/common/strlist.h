/* strlist.h - small string helpers shared by the commands that read
 * their own files (study, regress): a growable list of strings, allocation
 * that cannot fail quietly, paths and directory creation.
 *
 * The x* allocators end the process with a message on out-of-memory: they
 * serve command-level code (a study or a regression manifest) where no
 * partial result is worth keeping.  The simulation library proper (model,
 * simulation, physics, output) never uses them and never exits. */
#ifndef NUTATE_STRLIST_H
#define NUTATE_STRLIST_H

#include <stddef.h>
#include <stdio.h>

#include "nutate/nutate.h"
#include "nutate/plugin.h"

typedef struct strlist {
	char **v;
	size_t n, cap;
	/* Where each string was read (sl_add_at), for messages: its file
	 * and line, NULL and 0 for one from the command line or made by
	 * the program; both NULL while no string has a place. */
	char **file;
	int *line;
} strlist;

void *xrealloc(void *p, size_t n);
char *xstrdup(const char *s);
char *xprintf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

void sl_add(strlist *l, const char *s);
/* s, read at file:line (file NULL: no place). */
void sl_add_at(strlist *l, const char *s, const char *file, int line);
/* The i-th string's place: its file (NULL for none) and line. */
const char *sl_file(const strlist *l, size_t i);
int sl_line(const strlist *l, size_t i);
/* The strings of from at the end of l, with their places. */
void sl_add_all(strlist *l, const strlist *from);
void sl_free(strlist *l);
/* Append the words of s, split on blanks and commas. */
void sl_split(strlist *l, const char *s);
/* Index of s in l, or -1. */
int sl_find(const strlist *l, const char *s);
/* Sorts the strings of a list without places (names). */
void sl_sort(strlist *l);
/* Whether s is in l, which sl_sort sorted. */
int sl_has(const strlist *l, const char *s);

/* s begins with prefix. */
int starts(const char *s, const char *prefix);
/* The i-th section.key of the file d was read from (its value, file and
 * line), into out: 1, or 0 when there is none. */
int doc_entry_nth(const nutate_doc *d, const char *section, const char *key,
		  size_t i, nutate_doc_entry *out);
/* Why a file that d's section.key names (its first occurrence) cannot be
 * read, as a study and a regression manifest both say it: "FILE:LINE:
 * [section] key: why", where why is nutate_doc_read's "PATH: cannot read
 * file: ..." (malloc'ed). */
char *doc_file_error(const nutate_doc *d, const char *section,
		     const char *key, const char *why);

/* s is one of the NULL-terminated l. */
int in_list(const char *const *l, const char *s);

/* The directory of path ("." without a slash, "/" for the root),
 * malloc'ed. */
char *path_dir(const char *path);
/* path as a file in directory dir names it: path itself when it is
 * absolute or dir is ".", else "dir/path" (malloc'ed). */
char *path_beside(const char *dir, const char *path);

/* Create dir and its parents; 0, or -1 with err naming the directory. */
int mkdir_p(const char *dir, nt_err *err);
/* dir/names[i] removed for i < n, those that are there: the files an
 * application writes, before it writes them again or not at all. */
void remove_files_in(const char *dir, const char *const *names, size_t n);

/* Open path for reading when it is a regular file (symbolic links
 * followed): a FIFO is not waited on, a device or a directory not read.
 * 0 with *f, 1 when there is no such file, -1 with err ("cannot read
 * 'PATH': WHY"). */
int open_regular(const char *path, FILE **f, nt_err *err);

#endif
