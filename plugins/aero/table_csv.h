/* table_csv.h - a small reader of numeric CSV tables, for the `table`
 * aero plugin (and anything else that tabulates): a header row naming
 * the columns, then rows of finite decimal numbers.
 *
 *  - cells are separated by commas; blanks around a cell are ignored;
 *  - blank lines, and lines whose first non-blank character is '#', are
 *    skipped anywhere (comments); the first other line is the header;
 *  - every column has a name, unique in the header (names are matched
 *    exactly: case matters, "Cl" is not "CL");
 *  - every data row has as many cells as the header;
 *  - a cell is a decimal number (strtod's syntax without hex, nan, inf)
 *    and finite;
 *  - the file is a regular file of at most CSV_MAX_BYTES, with at most
 *    CSV_MAX_COLUMNS columns; it is text: a NUL byte is refused, and a
 *    byte-order mark is skipped at the start of the file (anywhere else,
 *    and in names, invisible bytes are shown as \xHH in messages).
 *
 * Every failure fills msg with "FILE:LINE: column C (NAME): what" (or
 * "FILE: what" for the whole file), so a person can go straight to the
 * cell.  Header-only: static functions, no global state. */
#ifndef NUTATE_TABLE_CSV_H
#define NUTATE_TABLE_CSV_H

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#define CSV_MAX_BYTES (16u << 20) /* 16 MiB */
#define CSV_MAX_COLUMNS 1024

typedef struct csv_table {
	size_t n_cols, n_rows;
	char **names;   /* n_cols column names */
	double *v;      /* n_rows x n_cols, row by row */
	size_t *line;   /* the file line of each row (1-based) */
	size_t header_line;
} csv_table;

static inline void csv_free(csv_table *t)
{
	for (size_t i = 0; t->names && i < t->n_cols; i++)
		free(t->names[i]);
	free(t->names);
	free(t->v);
	free(t->line);
	*t = (csv_table){ 0 };
}

static inline int csv_fail(char *msg, size_t len, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));

static inline int csv_fail(char *msg, size_t len, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, len, fmt, ap);
	va_end(ap);
	return -1;
}

/* s for a message: at most 64 bytes, and every byte that is not
 * printable ASCII as \xHH (a byte-order mark shows as \xEF\xBB\xBF). */
static inline const char *csv_show(const char *s, char *buf, size_t len)
{
	size_t n = 0;
	for (size_t i = 0; i < 64 && s[i] && n + 5 < len; i++) {
		unsigned char c = (unsigned char)s[i];
		if (c >= 0x20 && c < 0x7F)
			buf[n++] = (char)c;
		else
			n += (size_t)snprintf(buf + n, len - n, "\\x%02X", c);
	}
	buf[n] = '\0';
	return buf;
}

/* The number of cells of a line: one more than its commas. */
static inline size_t csv_count(const char *text)
{
	size_t n = 1;
	for (; *text; text++)
		n += *text == ',';
	return n;
}

/* Cut text in place into trimmed cells at commas; returns their number
 * (at most max; more are counted but not stored). */
static inline size_t csv_split(char *text, char **cells, size_t max)
{
	size_t n = 0;
	char *p = text;
	for (;;) {
		char *end = strchr(p, ',');
		if (end)
			*end = '\0';
		while (*p == ' ' || *p == '\t')
			p++;
		size_t k = strlen(p);
		while (k > 0 && (p[k - 1] == ' ' || p[k - 1] == '\t'))
			p[--k] = '\0';
		if (n < max)
			cells[n] = p;
		n++;
		if (!end)
			return n;
		p = end + 1;
	}
}

/* A finite decimal number filling the whole cell. */
static inline int csv_number(const char *s, double *out)
{
	if (!*s)
		return -1;
	for (const char *c = s; *c; c++)
		if (!strchr("0123456789+-.eE", *c))
			return -1;
	char *end;
	errno = 0;
	*out = strtod(s, &end);
	return *end || !isfinite(*out) ? -1 : 0;
}

static inline int csv_is_skipped(const char *line)
{
	while (*line == ' ' || *line == '\t')
		line++;
	return *line == '\0' || *line == '#';
}

static inline int csv_grow(csv_table *t, size_t *cap)
{
	if (t->n_rows < *cap)
		return 0;
	size_t c = *cap ? 2 * *cap : 64;
	double *v = realloc(t->v, c * t->n_cols * sizeof *v);
	if (v)
		t->v = v;
	size_t *l = realloc(t->line, c * sizeof *l);
	if (l)
		t->line = l;
	if (!v || !l)
		return -1;
	*cap = c;
	return 0;
}

static inline int csv_header(csv_table *t, char *text, const char *path,
			     size_t line, char *msg, size_t len)
{
	size_t n = csv_count(text);
	if (n > CSV_MAX_COLUMNS)
		return csv_fail(msg, len, "%s:%zu: %zu columns in the header, "
				"more than the %d a table may have", path, line,
				n, CSV_MAX_COLUMNS);
	char **cells = calloc(n, sizeof *cells);
	t->names = calloc(n, sizeof *t->names);
	if (!cells || !t->names) {
		free(cells);
		return csv_fail(msg, len, "%s: out of memory", path);
	}
	csv_split(text, cells, n);
	t->n_cols = n;
	t->header_line = line;
	int rc = 0;
	for (size_t i = 0; i < n && rc == 0; i++) {
		if (!*cells[i]) {
			rc = csv_fail(msg, len, "%s:%zu: column %zu of the "
				      "header has no name", path, line, i + 1);
			break;
		}
		char shown[300];
		int invisible = strstr(cells[i], "\xEF\xBB\xBF") != NULL;
		for (const char *c = cells[i]; *c; c++)
			invisible |= (unsigned char)*c < 0x20 || *c == 0x7F;
		if (invisible)
			rc = csv_fail(msg, len, "%s:%zu: column %zu ('%s'): the "
				      "name holds an invisible character (shown "
				      "as \\x..; \\xEF\\xBB\\xBF is a "
				      "byte-order mark)", path, line, i + 1,
				      csv_show(cells[i], shown, sizeof shown));
		for (size_t j = 0; j < i && rc == 0; j++)
			if (strcmp(cells[i], cells[j]) == 0) {
				rc = csv_fail(msg, len, "%s:%zu: column %zu "
					      "(%s): the name is given "
					      "twice (also column %zu)", path,
					      line, i + 1,
					      csv_show(cells[i], shown,
						       sizeof shown), j + 1);
				break;
			}
		if (rc)
			break;
		if (!(t->names[i] = strdup(cells[i])))
			rc = csv_fail(msg, len, "%s: out of memory", path);
	}
	free(cells);
	return rc;
}

static inline int csv_row(csv_table *t, char *text, char **cells,
			  const char *path, size_t line, char *msg, size_t len)
{
	size_t n = csv_split(text, cells, t->n_cols);
	if (n != t->n_cols)
		return csv_fail(msg, len, "%s:%zu: %zu cells, but the header "
				"(line %zu) names %zu columns", path, line, n,
				t->header_line, t->n_cols);
	double *row = t->v + t->n_rows * t->n_cols;
	for (size_t i = 0; i < n; i++)
		if (csv_number(cells[i], &row[i])) {
			char shown[300];
			return csv_fail(msg, len, "%s:%zu: column %zu (%.64s): "
					"'%s' is not a finite number", path,
					line, i + 1, t->names[i],
					csv_show(cells[i], shown, sizeof shown));
		}
	t->line[t->n_rows++] = line;
	return 0;
}

static inline const char *csv_kind(mode_t m)
{
	return S_ISDIR(m)    ? "a directory"
	       : S_ISFIFO(m) ? "a FIFO"
	       : S_ISCHR(m)  ? "a character device"
	       : S_ISBLK(m)  ? "a block device"
	       : S_ISSOCK(m) ? "a socket"
			     : "not a regular file";
}

/* path opened for reading if it is a regular file of at most
 * CSV_MAX_BYTES (a FIFO is opened without waiting, then refused). */
static inline FILE *csv_open(const char *path, char *msg, size_t len)
{
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
	if (fd < 0) {
		csv_fail(msg, len, "%s: cannot open: %s", path, strerror(errno));
		return NULL;
	}
	struct stat st;
	const char *why = NULL;
	if (fstat(fd, &st))
		why = strerror(errno);
	else if (!S_ISREG(st.st_mode))
		why = csv_kind(st.st_mode);
	if (why) {
		close(fd);
		csv_fail(msg, len, "%s: cannot open: not a regular file (%s)",
			 path, why);
		return NULL;
	}
	if ((unsigned long long)st.st_size > CSV_MAX_BYTES) {
		close(fd);
		csv_fail(msg, len, "%s: %llu bytes, more than the %u bytes (%u "
			 "MiB) a table may have", path,
			 (unsigned long long)st.st_size, CSV_MAX_BYTES,
			 CSV_MAX_BYTES >> 20);
		return NULL;
	}
	FILE *f = fdopen(fd, "r");
	if (!f) {
		csv_fail(msg, len, "%s: cannot open: %s", path, strerror(errno));
		close(fd);
	}
	return f;
}

/* The table in the stream f (closed here), read from path, into t.  0,
 * or -1 with msg filled and t empty. */
static inline int csv_parse(FILE *f, const char *path, csv_table *t,
			    char *msg, size_t len)
{
	char *text = NULL, **cells = NULL;
	size_t text_cap = 0, cap = 0, line = 0, total = 0;
	ssize_t got;
	int rc = 0;
	while (rc == 0 && (got = getline(&text, &text_cap, f)) >= 0) {
		line++;
		total += (size_t)got;
		if (total > CSV_MAX_BYTES) { /* it grew while being read */
			rc = csv_fail(msg, len, "%s: more than the %u bytes a "
				      "table may have", path, CSV_MAX_BYTES);
			break;
		}
		const char *nul = memchr(text, '\0', (size_t)got);
		if (nul) {
			rc = csv_fail(msg, len, "%s:%zu: a NUL byte at column "
				      "%zu: a table is text (is this a binary "
				      "file?)", path, line,
				      (size_t)(nul - text) + 1);
			break;
		}
		while (got > 0 && (text[got - 1] == '\n' || text[got - 1] == '\r'))
			text[--got] = '\0';
		if (line == 1 && (unsigned char)text[0] == 0xEF &&
		    (unsigned char)text[1] == 0xBB &&
		    (unsigned char)text[2] == 0xBF) {
			memmove(text, text + 3, (size_t)got - 2);
			got -= 3; /* the file's byte-order mark */
		}
		if (csv_is_skipped(text))
			continue;
		if (!t->names) {
			rc = csv_header(t, text, path, line, msg, len);
			if (rc == 0 &&
			    !(cells = calloc(t->n_cols, sizeof *cells)))
				rc = csv_fail(msg, len, "%s: out of memory", path);
			continue;
		}
		if (csv_grow(t, &cap))
			rc = csv_fail(msg, len, "%s: out of memory", path);
		else
			rc = csv_row(t, text, cells, path, line, msg, len);
	}
	if (rc == 0 && ferror(f))
		rc = csv_fail(msg, len, "%s: read error: %s", path,
			      strerror(errno));
	else if (rc == 0 && !t->names)
		rc = csv_fail(msg, len, "%s: no header row (the file is empty "
			      "or holds only comments)", path);
	else if (rc == 0 && t->n_rows == 0)
		rc = csv_fail(msg, len, "%s: no data rows after the header "
			      "(line %zu)", path, t->header_line);
	free(text);
	free(cells);
	fclose(f);
	if (rc)
		csv_free(t);
	return rc;
}

/* Read path into t.  0, or -1 with msg filled and t empty. */
static inline int csv_read(const char *path, csv_table *t, char *msg,
			   size_t len)
{
	*t = (csv_table){ 0 };
	FILE *f = csv_open(path, msg, len);
	return f ? csv_parse(f, path, t, msg, len) : -1;
}

/* The table of the n bytes at text (the file at path, read by the host:
 * nt_host.read_file) into t, as csv_read. */
static inline int csv_read_text(const char *path, const char *text,
				size_t n, csv_table *t, char *msg, size_t len)
{
	*t = (csv_table){ 0 };
	if (n == 0)
		return csv_fail(msg, len, "%s: no header row (the file is "
				"empty or holds only comments)", path);
	/* "r": fmemopen only reads the buffer, which it cannot take const */
	FILE *f = fmemopen((void *)(uintptr_t)text, n, "r");
	if (!f)
		return csv_fail(msg, len, "%s: cannot read: %s", path,
				strerror(errno));
	return csv_parse(f, path, t, msg, len);
}

/* Index of the column named name, or -1. */
static inline long csv_column(const csv_table *t, const char *name)
{
	for (size_t i = 0; i < t->n_cols; i++)
		if (strcmp(t->names[i], name) == 0)
			return (long)i;
	return -1;
}

#endif
