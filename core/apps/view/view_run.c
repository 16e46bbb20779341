/* view_run.c - one run directory as the viewer's data: the trajectory's
 * columns it draws (copied as the file writes them, the flight's doubles
 * exactly), and from summary.ini the vehicle, the events and the impact. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "view.h"

const char *const nt_view_columns[] = {
	"time", "altitude", "downrange", "latitude", "longitude", "speed",
	"angle_of_attack", "Px", "Py", "q1", "q2", "q3", "q4", "omega1",
	"omega2", "omega3", "v_north", "v_east", "v_down", NULL
};
enum { N_COLUMNS = 19, C_TIME = 0, C_ALTITUDE = 1, C_ALPHA = 6 };

typedef struct run_table {
	int at[N_COLUMNS];       /* 0-based cell of each column, -1: absent */
	char length_unit[16];    /* the altitude's, as the header gives it */
	FILE *text[N_COLUMNS];   /* each column's JSON array, being written */
	char *buf[N_COLUMNS];
	size_t len[N_COLUMNS];
	size_t rows;
} run_table;

/* JSON string of s, safe inside <script> too (no "</" can appear). */
static void json_string(FILE *f, const char *s)
{
	fputc('"', f);
	for (; *s; s++) {
		unsigned char c = (unsigned char)*s;
		if (c == '"' || c == '\\')
			fprintf(f, "\\%c", c);
		else if (c < 0x20 || c == '<' || c == '>' || c == '&')
			fprintf(f, "\\u%04x", c);
		else
			fputc(c, f);
	}
	fputc('"', f);
}

/* The next cell of a CSV line at *p (quotes respected), NUL-terminated in
 * place; *p moves past its comma, NULL after the last cell. */
static char *next_cell(char **p)
{
	char *cell = *p, *end = cell;
	int quoted = 0;
	for (; *end && (quoted || (*end != ',' && *end != '\n' &&
				   *end != '\r')); end++)
		quoted ^= *end == '"';
	*p = *end == ',' ? end + 1 : NULL;
	*end = '\0';
	return cell;
}

static void find_columns(char *line, run_table *t)
{
	for (int c = 0; c < N_COLUMNS; c++)
		t->at[c] = -1;
	int i = 0;
	for (char *p = line; p; i++) {
		char *cell = next_cell(&p);
		char *unit = strstr(cell, " [");
		size_t n = unit ? (size_t)(unit - cell) : strlen(cell);
		for (int c = 0; c < N_COLUMNS; c++)
			if (strlen(nt_view_columns[c]) == n &&
			    strncmp(cell, nt_view_columns[c], n) == 0)
				t->at[c] = i;
		if (unit && n == strlen("altitude") &&
		    strncmp(cell, "altitude", n) == 0)
			snprintf(t->length_unit, sizeof t->length_unit, "%.*s",
				 (int)strcspn(unit + 2, "]"), unit + 2);
	}
}

static int missing_columns(const run_table *t, const char *file,
			   nutate_error *err)
{
	char missing[512] = "";
	for (int c = 0; c < N_COLUMNS; c++)
		if (t->at[c] < 0)
			snprintf(missing + strlen(missing),
				 sizeof missing - strlen(missing), "%s%s",
				 *missing ? ", " : "", nt_view_columns[c]);
	if (!*missing)
		return 0;
	nutate_error_set(err, "%s has no column %s, which the viewer needs "
			 "(the default [output] columns have all it reads)",
			 file, missing);
	return -1;
}

/* Append one row's cells to the columns' arrays: a number as written
 * (checked to be one, so nothing else reaches the page), an empty cell
 * (an angle of attack at no air speed) as null. */
static int add_row(char *line, run_table *t, const char *file, size_t row,
		   nutate_error *err)
{
	char *cells[256];
	size_t n = 0;
	for (char *p = line; p && n < 256;)
		cells[n++] = next_cell(&p);
	for (int c = 0; c < N_COLUMNS; c++) {
		const char *cell = (size_t)t->at[c] < n ? cells[t->at[c]] : NULL;
		char *end;
		double v = cell ? strtod(cell, &end) : NAN;
		const char *sep = t->rows ? "," : "";
		if (cell && !*cell && c == C_ALPHA) {
			fprintf(t->text[c], "%snull", sep);
			continue;
		}
		if (!cell || !*cell || *end || !isfinite(v))
			return nutate_error_set(err, "%s, row %zu, column %s: "
						"'%s' is not a finite number",
						file, row + 2,
						nt_view_columns[c],
						cell ? cell : "(missing)"),
			       -1;
		fprintf(t->text[c], "%s%s", sep, cell);
	}
	t->rows++;
	return 0;
}

/* DIR/trajectory.csv, or the partial file of a run that did not
 * complete: its name into path. */
static FILE *open_trajectory(const char *dir, char *path, size_t len)
{
	snprintf(path, len, "%s/trajectory.csv", dir);
	FILE *f = fopen(path, "r");
	if (!f) {
		snprintf(path, len, "%s/trajectory.partial.csv", dir);
		f = fopen(path, "r");
	}
	if (!f)
		snprintf(path, len, "%s/trajectory.csv", dir);
	return f;
}

static int read_rows(FILE *f, run_table *t, const char *path,
		     nutate_error *err)
{
	char *line = NULL;
	size_t cap = 0;
	int rc = 0;
	if (getline(&line, &cap, f) < 0) {
		free(line);
		return nutate_error_set(err, "%s is empty", path), -1;
	}
	find_columns(line, t);
	rc = missing_columns(t, path, err);
	for (size_t row = 0; rc == 0 && getline(&line, &cap, f) >= 0; row++)
		rc = add_row(line, t, path, row, err);
	free(line);
	if (rc == 0 && t->rows < 2)
		return nutate_error_set(err, "%s has %zu rows: the viewer needs "
					"two at least", path, t->rows), -1;
	return rc;
}

static int read_table(const char *dir, run_table *t, nutate_error *err)
{
	char path[1200];
	FILE *f = open_trajectory(dir, path, sizeof path);
	if (!f)
		return nutate_error_set(err, "cannot read %s: no trajectory "
					"to show", path), -1;
	int rc = 0;
	for (int c = 0; c < N_COLUMNS; c++)
		if (!(t->text[c] = open_memstream(&t->buf[c], &t->len[c])))
			rc = -1;
	if (rc == 0)
		rc = read_rows(f, t, path, err);
	fclose(f);
	for (int c = 0; c < N_COLUMNS; c++)
		if (!t->text[c] || fclose(t->text[c]))
			rc = rc ? rc : (nutate_error_set(err, "out of memory "
							 "reading %s", path),
					-1);
	return rc;
}

/* The leading number of summary.ini's section.key ("33.05 s"), or NAN. */
static double summary_number(const nutate_doc *d, const char *section,
			     const char *key, int i)
{
	const char *v = nutate_doc_get(d, section, key, 0);
	char *end;
	double x = v ? strtod(v, &end) : NAN;
	for (; v && i > 0; i--)
		x = strtod(end, &end);
	return v && end != v ? x : NAN;
}

static void summary_json(FILE *f, const nutate_doc *d)
{
	const char *config = nutate_doc_get(d, "run", "config", 0);
	const char *status = nutate_doc_get(d, "run", "status", 0);
	fprintf(f, "\"config\":");
	json_string(f, config ? config : "");
	fprintf(f, ",\"status\":");
	json_string(f, status ? status : "");
	/* the -s overrides tell two runs of one config apart; the output's
	 * own are left out */
	fprintf(f, ",\"overrides\":[");
	int n = 0;
	for (int i = 1; i < 1000; i++) {
		char key[32];
		snprintf(key, sizeof key, "override_%d", i);
		const char *v = nutate_doc_get(d, "provenance", key, 0);
		if (!v)
			break;
		if (strncmp(v, "output.", 7) == 0)
			continue;
		fprintf(f, "%s", n++ ? "," : "");
		json_string(f, v);
	}
	fprintf(f, "]");
	fprintf(f, ",\"vehicle\":{\"length\":%.17g,\"diameter\":%.17g,"
		"\"inertia\":[%.17g,%.17g,%.17g]},\"events\":[",
		summary_number(d, "vehicle", "length", 0),
		summary_number(d, "vehicle", "diameter", 0),
		summary_number(d, "vehicle", "inertia", 0),
		summary_number(d, "vehicle", "inertia", 1),
		summary_number(d, "vehicle", "inertia", 2));
	int first = 1;
	for (size_t i = 0; i < nutate_doc_section_count(d); i++) {
		const char *s = nutate_doc_section_name(d, i);
		int impact = strcmp(s, "impact") == 0;
		if (!impact && strncmp(s, "event.", 6) != 0)
			continue;
		char name[128];
		snprintf(name, sizeof name, "%.*s", (int)strcspn(s + 6 * !impact,
							      "."),
			 s + 6 * !impact);
		fprintf(f, "%s{\"name\":", first ? "" : ",");
		json_string(f, name);
		fprintf(f, ",\"time\":%.17g,\"altitude\":%.17g,"
			"\"downrange\":%.17g}", summary_number(d, s, "time", 0),
			summary_number(d, s, "altitude", 0),
			summary_number(d, s, "downrange", 0));
		first = 0;
	}
	fprintf(f, "]");
}

/* summary.ini, checked for what the viewer cannot do without. */
static int read_summary(const char *dir, nutate_doc **d, nutate_error *err)
{
	char path[1200];
	snprintf(path, sizeof path, "%s/summary.ini", dir);
	FILE *f = fopen(path, "r");
	if (!f)
		return nutate_error_set(err, "cannot read %s: %s (a run's "
					"directory has one)", path,
					strerror(errno)),
		       -1;
	fclose(f);
	if (nutate_doc_read(d, path, err))
		return -1;
	double length = summary_number(*d, "vehicle", "length", 0);
	double diameter = summary_number(*d, "vehicle", "diameter", 0);
	double ixx = summary_number(*d, "vehicle", "inertia", 0);
	double iyy = summary_number(*d, "vehicle", "inertia", 2);
	if (!(length > 0 && diameter > 0 && ixx > 0 && iyy > 0))
		return nutate_error_set(err, "%s: [vehicle] needs length, "
					"diameter and inertia above 0 (a "
					"summary of nutate 0.1.0 or later)",
					path),
		       -1;
	return 0;
}

int nt_view_run_json(FILE *f, const char *dir, nutate_error *err)
{
	run_table t = { .rows = 0 };
	nutate_doc *d = NULL;
	int rc = read_summary(dir, &d, err);
	if (rc == 0)
		rc = read_table(dir, &t, err);
	if (rc == 0) {
		fprintf(f, "{\"dir\":");
		json_string(f, dir);
		fprintf(f, ",\"length_unit\":");
		json_string(f, t.length_unit);
		fprintf(f, ",");
		summary_json(f, d);
		fprintf(f, ",\"columns\":{");
		for (int c = 0; c < N_COLUMNS; c++)
			fprintf(f, "%s\"%s\":[%s]", c ? "," : "",
				nt_view_columns[c], t.buf[c]);
		fprintf(f, "}}");
	}
	for (int c = 0; c < N_COLUMNS; c++)
		free(t.buf[c]);
	nutate_doc_free(d);
	return rc;
}
