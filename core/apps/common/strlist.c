/* strlist.c - see strlist.h. */
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "nutate/nutate.h"
#include "strlist.h"

void *xrealloc(void *p, size_t n)
{
	void *q = realloc(p, n ? n : 1);
	if (!q) {
		fputs("nutate: out of memory\n", stderr);
		exit(1);
	}
	return q;
}

char *xstrdup(const char *s)
{
	size_t n = strlen(s) + 1;
	return memcpy(xrealloc(NULL, n), s, n);
}

char *xprintf(const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	char *s = NULL;
	if (vasprintf(&s, fmt, ap) < 0)
		s = NULL;
	va_end(ap);
	if (!s) {
		fputs("nutate: out of memory\n", stderr);
		exit(1);
	}
	return s;
}

void sl_add(strlist *l, const char *s)
{
	sl_add_at(l, s, NULL, 0);
}

/* Room for the places of l's strings, from its first place on. */
static void make_places(strlist *l)
{
	l->file = xrealloc(l->file, l->cap * sizeof *l->file);
	l->line = xrealloc(l->line, l->cap * sizeof *l->line);
}

void sl_add_at(strlist *l, const char *s, const char *file, int line)
{
	if (l->n == l->cap) {
		l->cap = l->cap ? 2 * l->cap : 8;
		l->v = xrealloc(l->v, l->cap * sizeof *l->v);
		if (l->file)
			make_places(l);
	}
	if (file && !l->file) { /* the first place: the earlier have none */
		make_places(l);
		for (size_t i = 0; i < l->n; i++)
			l->file[i] = NULL, l->line[i] = 0;
	}
	if (l->file) {
		l->file[l->n] = file ? xstrdup(file) : NULL;
		l->line[l->n] = file ? line : 0;
	}
	l->v[l->n++] = xstrdup(s);
}

const char *sl_file(const strlist *l, size_t i)
{
	return l->file ? l->file[i] : NULL;
}

int sl_line(const strlist *l, size_t i)
{
	return l->line ? l->line[i] : 0;
}

void sl_add_all(strlist *l, const strlist *from)
{
	for (size_t i = 0; i < from->n; i++)
		sl_add_at(l, from->v[i], sl_file(from, i), sl_line(from, i));
}

void sl_free(strlist *l)
{
	for (size_t i = 0; i < l->n; i++) {
		free(l->v[i]);
		if (l->file)
			free(l->file[i]);
	}
	free(l->v);
	free(l->file);
	free(l->line);
	*l = (strlist){ 0 };
}

/* Split on blanks and commas. */
void sl_split(strlist *l, const char *s)
{
	while (s && *s) {
		s += strspn(s, " \t,");
		size_t k = strcspn(s, " \t,");
		if (k) {
			char *w = xprintf("%.*s", (int)k, s);
			sl_add(l, w);
			free(w);
		}
		s += k;
	}
}

int sl_find(const strlist *l, const char *s)
{
	for (size_t i = 0; i < l->n; i++)
		if (strcmp(l->v[i], s) == 0)
			return (int)i;
	return -1;
}

static int cmp_str(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

void sl_sort(strlist *l)
{
	if (l->n > 1)
		qsort(l->v, l->n, sizeof *l->v, cmp_str);
}

/* In a sorted list. */
int sl_has(const strlist *l, const char *s)
{
	return l->n && bsearch(&s, l->v, l->n, sizeof *l->v, cmp_str);
}

int doc_entry_nth(const nutate_doc *d, const char *section, const char *key,
		  size_t i, nutate_doc_entry *out)
{
	for (size_t k = 0; nutate_doc_entry_get(d, k, out) == 0; k++)
		if (strcmp(out->section, section) == 0 &&
		    strcmp(out->key, key) == 0 && i-- == 0)
			return 1;
	return 0;
}

char *doc_file_error(const nutate_doc *d, const char *section,
		     const char *key, const char *why)
{
	char at[512];
	nutate_doc_where(d, section, key, at, sizeof at);
	return xprintf("%s: [%s] %s: %s", at, section, key, why);
}

int starts(const char *s, const char *prefix)
{
	return strncmp(s, prefix, strlen(prefix)) == 0;
}

char *path_dir(const char *path)
{
	const char *slash = strrchr(path, '/');
	if (!slash)
		return xstrdup(".");
	if (slash == path)
		return xstrdup("/");
	return xprintf("%.*s", (int)(slash - path), path);
}

char *path_beside(const char *dir, const char *path)
{
	if (path[0] == '/' || strcmp(dir, ".") == 0)
		return xstrdup(path);
	return xprintf("%s/%s", dir, path);
}

int mkdir_p(const char *dir, nt_err *err)
{
	char *p = xstrdup(dir);
	for (char *s = p + 1;; s++) {
		char c = *s;
		if (c == '/' || c == '\0') {
			*s = '\0';
			if (mkdir(p, 0777) && errno != EEXIST) {
				nutate_error_set(err, "cannot create directory "
						 "'%s': %s", p, strerror(errno));
				free(p);
				return -1;
			}
			*s = c;
		}
		if (c == '\0')
			break;
	}
	free(p);
	return 0;
}

void remove_files_in(const char *dir, const char *const *names, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		char *p = xprintf("%s/%s", dir, names[i]);
		remove(p);
		free(p);
	}
}

int open_regular(const char *path, FILE **f, nt_err *err)
{
	*f = NULL;
	/* O_NONBLOCK: a FIFO is not waited on; fstat then says what was
	 * opened */
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
	if (fd < 0 && errno == ENOENT)
		return 1;
	struct stat st;
	const char *why = fd < 0 || fstat(fd, &st) ? strerror(errno)
			  : S_ISDIR(st.st_mode)	   ? strerror(EISDIR)
			  : !S_ISREG(st.st_mode)   ? "not a regular file"
						   : NULL;
	if (!why && !(*f = fdopen(fd, "r")))
		why = strerror(errno);
	if (!why)
		return 0;
	nutate_error_set(err, "cannot read '%s': %s", path, why);
	if (fd >= 0)
		close(fd);
	return -1;
}

int in_list(const char *const *l, const char *s)
{
	for (; *l; l++)
		if (strcmp(*l, s) == 0)
			return 1;
	return 0;
}

