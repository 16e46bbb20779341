/* mc_csv.c - mc.csv (see mc.h, docs/monte-carlo.md, "The files"): its
 * header, a run's row as a line, a line read back, the rows of an earlier
 * campaign kept by --resume, and the file rewritten in run order.  The
 * statistics use the numbers as written, so that they do not depend on
 * how a row was obtained. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign.h"
#include "strlist.h"

#define DEG (180 / M_PI)

const char *mc_len_unit(const campaign *cp)
{
	return cp->imperial ? "ft" : "m";
}

static double len_out(const campaign *cp, double si)
{
	return cp->imperial ? si / 0.3048 : si;
}

const int mc_out_decimals[N_OUT] = { 6, 9, 9, 4, 4, 4 };

void mc_out_values(const campaign *cp, const nt_mc_row *r, double v[N_OUT])
{
	v[0] = r->time;
	v[1] = r->latitude * DEG;
	v[2] = r->longitude * DEG;
	v[3] = len_out(cp, r->downrange);
	v[4] = len_out(cp, r->crossrange);
	v[5] = len_out(cp, r->speed);
}

double mc_as_written(double v, int k)
{
	return nutate_round_f(v, mc_out_decimals[k]);
}

/* A row being written: text appended, growing as needed. */
typedef struct row_text {
	char *s;
	size_t n, cap;
} row_text;

static void text_room(row_text *l, size_t more)
{
	if (l->n + more + 1 <= l->cap)
		return;
	l->cap = 2 * (l->n + more + 1);
	l->s = xrealloc(l->s, l->cap);
}

static void text_add(row_text *l, const char *t, size_t len)
{
	text_room(l, len);
	memcpy(l->s + l->n, t, len);
	l->n += len;
	l->s[l->n] = '\0';
}

static void text_char(row_text *l, char c)
{
	text_room(l, 1);
	l->s[l->n++] = c;
	l->s[l->n] = '\0';
}

static void text_str(row_text *l, const char *t)
{
	text_add(l, t, strlen(t));
}

/* The number as nutate_format_f writes it with `decimals`, or, for
 * decimals < 0, as nutate_format_g with -decimals digits. */
static void text_number(row_text *l, double v, int decimals)
{
	text_room(l, 64);
	size_t room = l->cap - l->n;
	int n = decimals >= 0 ? nutate_format_f(l->s + l->n, room, v, decimals)
			      : nutate_format_g(l->s + l->n, room, v, -decimals);
	if ((size_t)n >= room) { /* a huge %f: printf's own length */
		text_room(l, (size_t)n);
		room = l->cap - l->n;
		n = decimals >= 0 ? nutate_format_f(l->s + l->n, room, v,
						    decimals)
				  : nutate_format_g(l->s + l->n, room, v,
						    -decimals);
	}
	l->n += (size_t)n;
}

static void text_unsigned(row_text *l, unsigned long long v)
{
	char b[24];
	size_t i = sizeof b;
	do
		b[--i] = (char)('0' + v % 10);
	while (v /= 10);
	text_add(l, b + i, sizeof b - i);
}

char *mc_csv_cell(const char *msg)
{
	/* One line a row: --resume reads mc.csv by lines. */
	char *t = xstrdup(msg);
	for (char *p = t; *p; p++)
		if (*p == '\n' || *p == '\r')
			*p = ' ';
	size_t len = strlen(t);
	int n = nutate_quote_csv(NULL, 0, t, len); /* t holds no NUL */
	char *q = xrealloc(NULL, (size_t)(n < 0 ? 0 : n) + 1);
	q[0] = '\0';
	if (n >= 0)
		nutate_quote_csv(q, (size_t)n + 1, t, len);
	free(t);
	return q;
}

/* "run,input,...," of run's drawn inputs vals, into a new line. */
static row_text row_prefix(const campaign *cp, uint64_t run,
			   const double *vals)
{
	row_text l = { xrealloc(NULL, 256), 0, 256 };
	text_unsigned(&l, (unsigned long long)run);
	text_char(&l, ',');
	for (size_t j = 0; j < cp->disp.n; j++) {
		text_number(&l, vals[j], -NT_DISPERSION_DIGITS);
		text_char(&l, ',');
	}
	return l;
}

char *mc_csv_row(const campaign *cp, const nt_mc_row *r)
{
	double v[N_OUT];
	row_text l = row_prefix(cp, r->run, r->inputs);
	text_str(&l, nt_outcome_name(r->status));
	text_char(&l, ',');
	mc_out_values(cp, r, v);
	for (int k = 0; k < N_OUT; k++) {
		if (r->status == NT_OUTCOME_OK)
			text_number(&l, v[k], mc_out_decimals[k]);
		text_char(&l, ',');
	}
	text_unsigned(&l, (unsigned long long)r->rhs_evaluations);
	text_char(&l, ',');
	if (r->message[0]) { /* most rows have none */
		char *msg = mc_csv_cell(r->message);
		text_str(&l, msg);
		free(msg);
	}
	text_char(&l, '\n');
	return l.s;
}

void mc_csv_header(campaign *cp)
{
	size_t cap = 512 + 200 * cp->disp.n, n = 0;
	char *h = xrealloc(NULL, cap);
	n += (size_t)snprintf(h, cap, "run");
	for (size_t j = 0; j < cp->disp.n; j++) {
		const nt_dispersed *p = &cp->disp.p[j];
		n += (size_t)snprintf(h + n, cap - n, ",%s%s%s%s", p->name,
				      p->unit[0] ? " (" : "", p->unit,
				      p->unit[0] ? ")" : "");
	}
	const char *l = mc_len_unit(cp);
	snprintf(h + n, cap - n, ",status,time (s),latitude (deg),"
		 "longitude (deg),downrange (%s),crossrange (%s),"
		 "speed (%s/s),rhs_evaluations,message\n", l, l, l);
	cp->header = h;
}

/* Whether p is the line's break and its end. */
static int line_ends(const char *p)
{
	return p[0] == '\n' && p[1] == '\0';
}

/* The message cell at p, as mc_csv_cell writes it, ending the line:
 * the end of the line, or NULL. */
static const char *message_cell(const char *p)
{
	if (*p != '"') {
		size_t n = strcspn(p, ",\"\r\n");
		return line_ends(p + n) ? p + n : NULL;
	}
	for (p++; *p; p++)
		if (*p == '"' && p[1] == '"')
			p++;
		else if (*p == '"')
			return line_ends(p + 1) ? p + 1 : NULL;
		else if (*p == '\n' || *p == '\r')
			return NULL;
	return NULL;
}

/* The number of the n characters at p when they are exactly what
 * "%.*f" with `decimals` writes: -1 if not.  A text of at most 15 digits
 * is read exactly by one division (both operands exact), and is what
 * "%.*f" writes of the number read; longer ones go to strtod and are
 * written again to compare. */
static int fixed_number(const char *p, size_t n, int decimals, double *v)
{
	static const double tens[] = { 1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6,
				       1e7, 1e8, 1e9, 1e10, 1e11, 1e12,
				       1e13, 1e14, 1e15, 1e16, 1e17 };
	const char *s = p, *end = p + n, *c;
	int neg = s < end && *s == '-';
	s += neg;
	uint64_t digits = 0; /* exact while at most 15 digits matter */
	for (c = s; c < end && *c >= '0' && *c <= '9'; c++)
		digits = digits * 10 + (uint64_t)(*c - '0');
	size_t whole = (size_t)(c - s);
	if (whole == 0 || (whole > 1 && *s == '0') || decimals > 17)
		return -1;
	if (decimals > 0 && (c == end || *c++ != '.'))
		return -1;
	if (end - c != decimals)
		return -1;
	for (; c < end; c++) {
		if (*c < '0' || *c > '9')
			return -1;
		digits = digits * 10 + (uint64_t)(*c - '0');
	}
	if (whole + (size_t)decimals > 15) {
		char b[64], *e;
		*v = strtod(p, &e);
		return e == end && isfinite(*v) &&
			       nutate_format_f(b, sizeof b, *v, decimals) ==
				       (int)n &&
			       strncmp(b, p, n) == 0
			       ? 0
			       : -1;
	}
	*v = (double)digits / tens[decimals];
	*v = neg ? -*v : *v;
	return 0;
}

/* The length of the cell at p: up to its comma or the line's end. */
static size_t cell_length(const char *p)
{
	const char *q = p;
	while (*q && *q != ',' && *q != '\n')
		q++;
	return (size_t)(q - p);
}

int mc_csv_parse(const campaign *cp, const char *line, int *status,
		 double v[N_OUT])
{
	/* One line: its only break at its end (messages have none). */
	const char *brk = strchr(line, '\n');
	if (!brk || !line_ends(brk) || strchr(line, '\r'))
		return -1;
	const char *p = line;
	for (size_t k = 0; k < cp->disp.n + 1; k++) {
		p = strchr(p, ',');
		if (!p)
			return -1;
		p++;
	}
	size_t len = cell_length(p);
	*status = -1;
	for (int s = 0; s < NT_OUTCOME_INTERRUPTED; s++) {
		const char *name = nt_outcome_name(s);
		if (name[0] == p[0] && strlen(name) == len &&
		    strncmp(p, name, len) == 0)
			*status = s;
	}
	if (*status < 0 || p[len] != ',')
		return -1;
	p += len + 1;
	/* The numbers exactly as mc_csv_row writes them: finite, in their
	 * format, for an ok run; empty for the others. */
	for (int k = 0; k < N_OUT; k++) {
		size_t n = cell_length(p);
		if (p[n] != ',')
			return -1;
		v[k] = NAN;
		if (*status != NT_OUTCOME_OK) {
			if (n)
				return -1;
			p += 1;
			continue;
		}
		if (fixed_number(p, n, mc_out_decimals[k], &v[k]))
			return -1;
		p += n + 1;
	}
	/* rhs_evaluations, then the message and the end of the line. */
	size_t n = strspn(p, "0123456789");
	if (n == 0 || n > 20 || p[n] != ',' || (n > 1 && *p == '0'))
		return -1;
	return message_cell(p + n + 1) ? 0 : -1;
}

FILE *mc_file_open(const char *path, char **tmp, nutate_error *err)
{
	*tmp = xprintf("%s.tmp", path);
	FILE *f = fopen(*tmp, "w");
	if (!f) {
		nutate_error_set(err, "cannot write '%s': %s", *tmp,
				 strerror(errno));
		free(*tmp);
		*tmp = NULL;
	}
	return f;
}

void mc_file_drop(FILE *f, char **tmp)
{
	if (f)
		fclose(f);
	remove(*tmp);
	free(*tmp);
	*tmp = NULL;
}

int mc_file_done(FILE *f, char **tmp, const char *path, nutate_error *err)
{
	int bad = ferror(f);
	bad |= fclose(f) != 0;
	if (!bad && rename(*tmp, path) == 0) {
		free(*tmp);
		*tmp = NULL;
		return 0;
	}
	/* errno: of the write or close that failed, else of the rename */
	nutate_error_set(err, "cannot write '%s': %s", path, strerror(errno));
	mc_file_drop(NULL, tmp);
	return -1;
}

int mc_pair_open(mc_pair *p, const char *dir, const char *first,
		 const char *second, nutate_error *err)
{
	*p = (mc_pair){ .path = { xprintf("%s/%s", dir, first),
				  xprintf("%s/%s", dir, second) },
			.tmp = { NULL, NULL }, .f = { NULL, NULL } };
	for (int i = 0; i < 2; i++)
		if (!(p->f[i] = mc_file_open(p->path[i], &p->tmp[i], err))) {
			if (i) /* the first is left as it was */
				mc_file_drop(p->f[0], &p->tmp[0]);
			free(p->path[0]), free(p->path[1]);
			return -1;
		}
	return 0;
}

int mc_pair_done(mc_pair *p, nutate_error *err)
{
	int rc = mc_file_done(p->f[0], &p->tmp[0], p->path[0], err);
	if (rc) /* the second goes too */
		mc_file_drop(p->f[1], &p->tmp[1]);
	else
		rc = mc_file_done(p->f[1], &p->tmp[1], p->path[1], err);
	free(p->path[0]), free(p->path[1]);
	return rc;
}

int mc_csv_write(campaign *cp, nutate_error *err)
{
	char *tmp;
	FILE *f = mc_file_open(cp->csv_path, &tmp, err);
	if (!f)
		return -1;
	fputs(cp->header, f);
	for (size_t i = 0; i < cp->runs; i++)
		if (cp->lines[i])
			fputs(cp->lines[i], f);
	return mc_file_done(f, &tmp, cp->csv_path, err);
}

/* Line `lineno` of the file to resume: run `run`'s row, of this
 * campaign, not yet seen.  0; 1 (no message yet) for a run at or beyond
 * the campaign's number of runs; NT_EINVAL with err. */
static int check_line(const campaign *cp, const char *line, size_t lineno,
		      unsigned long long *run, nutate_error *err)
{
	const char *path = cp->csv_path;
	char *end;
	int status;
	double v[N_OUT];
	*run = strtoull(line, &end, 10);
	if (end == line || *end != ',' || mc_csv_parse(cp, line, &status, v))
		return nutate_error_set(err, "%s:%zu: not a row of mc.csv as "
					"nutate writes it (a cell changed, "
					"missing or added, a status or number "
					"not in its format): delete the line to "
					"fly that run again", path, lineno);
	if (*run >= cp->runs) /* refused by beyond_runs(), which reads on */
		return 1;
	if (cp->lines[*run])
		return nutate_error_set(err, "%s:%zu: run %llu appears twice",
					path, lineno, *run);
	double vals[NT_DISPERSION_MAX];
	nt_dispersion_draw(&cp->disp, *run, vals);
	row_text prefix = row_prefix(cp, *run, vals);
	int same = strncmp(line, prefix.s, prefix.n) == 0;
	free(prefix.s);
	if (!same)
		return nutate_error_set(err, "%s:%zu: run %llu's inputs are "
					"not the draws of seed %llu (another "
					"seed, other distributions or another "
					"config?); remove the file, or start "
					"the campaign again with %s instead "
					"of %s", path, lineno, *run,
					(unsigned long long)cp->disp.seed,
					nt_mc_option(cp->opt, "force"),
					nt_mc_option(cp->opt, "resume"));
	return 0;
}

/* Line `lineno` holds run `run`, at or beyond the campaign's number of
 * runs: refused, with the number the file's rows need (the largest run
 * of this line and those after it, plus one), so that the remedy the
 * message gives is one that works. */
static int beyond_runs(const campaign *cp, FILE *f, size_t lineno,
		       unsigned long long run, nutate_error *err)
{
	unsigned long long most = run;
	char *line = NULL;
	size_t cap = 0;
	while (getline(&line, &cap, f) > 0) {
		char *end;
		unsigned long long r = strtoull(line, &end, 10);
		if (end != line && *end == ',' && r > most)
			most = r;
	}
	free(line);
	return nutate_error_set(err, "%s:%zu: run %llu, but the campaign has "
				"%zu runs (%s): a campaign grows, never "
				"shrinks; resume it with %s %llu or more",
				cp->csv_path, lineno, run, cp->runs,
				nt_mc_option(cp->opt, "runs"),
				nt_mc_option(cp->opt, "runs"), most + 1);
}

int mc_csv_read(campaign *cp, nutate_error *err)
{
	FILE *f;
	int none = open_regular(cp->csv_path, &f, err);
	if (none == 1) {
		fprintf(cp->log, "nutate: mc: no %s to resume: starting the "
			"campaign\n", cp->csv_path);
		return 0;
	}
	if (none)
		return NT_EINVAL;
	char *line = NULL;
	size_t cap = 0, lineno = 0, kept = 0, dropped = 0;
	ssize_t len;
	int rc = 0;
	while (rc == 0 && (len = getline(&line, &cap, f)) > 0) {
		lineno++;
		unsigned long long run;
		if (line[len - 1] != '\n') { /* cut off: flown again */
			dropped++;
			break;
		}
		const char *nul = memchr(line, '\0', (size_t)len);
		if (nul) {
			rc = nutate_error_set(err, "%s:%zu: a NUL byte at column "
					      "%zu: not a row of mc.csv",
					      cp->csv_path, lineno,
					      (size_t)(nul - line) + 1);
			break;
		}
		if (lineno == 1 && strcmp(line, cp->header) != 0)
			rc = nutate_error_set(err, "%s: its columns are not "
					      "those of this campaign's "
					      "[dispersion] (or [output] "
					      "units); remove it, or start "
					      "the campaign again with %s "
					      "instead of %s", cp->csv_path,
					      nt_mc_option(cp->opt, "force"),
					      nt_mc_option(cp->opt, "resume"));
		else if (lineno > 1 &&
			 !(rc = check_line(cp, line, lineno, &run, err))) {
			cp->lines[run] = xstrdup(line);
			kept++;
		} else if (rc == 1)
			rc = beyond_runs(cp, f, lineno, run, err);
	}
	free(line);
	fclose(f);
	if (!rc)
		fprintf(cp->log, "nutate: mc: resuming: %zu of %zu runs are in "
			"%s%s\n", kept, cp->runs, cp->csv_path,
			dropped ? " (a cut-off last row is flown again)" : "");
	return rc;
}
