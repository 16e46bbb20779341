/* view_run.c - one run directory as the viewer's data: the trajectory's
 * columns it draws (copied as the file writes them, the flight's doubles
 * exactly), and from summary.ini (view_summary.c) the vehicle, the
 * events and the impact. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "trajectory_file.h"
#include "view.h"
#include "view_summary.h"

const char *const nt_view_columns[] = {
	"time", "altitude", "downrange", "latitude", "longitude", "speed",
	"angle_of_attack", "Px", "Py", "q1", "q2", "q3", "q4", "omega1",
	"omega2", "omega3", "v_north", "v_east", "v_down", NULL
};
enum { N_COLUMNS = 19, C_TIME = 0, C_ALTITUDE = 1, C_ALPHA = 6 };

typedef struct run_table {
	int at[N_COLUMNS];       /* 0-based cell of each column, -1: absent */
	char length_unit[24];    /* the altitude's, as the header gives it */
	FILE *text[N_COLUMNS];   /* each column's JSON array, being written */
	char *buf[N_COLUMNS];
	size_t len[N_COLUMNS];
	size_t rows;
} run_table;

static void find_columns(char *line, run_table *t)
{
	char units[N_COLUMNS][24];
	nt_trajectory_columns(line, nt_view_columns, N_COLUMNS, t->at, units);
	snprintf(t->length_unit, sizeof t->length_unit, "%s",
		 units[C_ALTITUDE]);
}

static int missing_columns(const run_table *t, const char *file,
			   nutate_error *err)
{
	char missing[512];
	if (!*nt_trajectory_missing(nt_view_columns, N_COLUMNS, t->at, missing,
				    sizeof missing))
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
		cells[n++] = nt_csv_next_cell(&p);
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
	FILE *f = nt_trajectory_open(dir, path, sizeof path);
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

int nt_view_run_json(FILE *f, const char *dir, nutate_error *err)
{
	run_table t = { .rows = 0 };
	nt_run_summary sum = { 0 };
	if (view_summary_read(&sum, dir, err))
		return -1;
	int rc = read_table(dir, &t, err);
	if (rc == 0) {
		fprintf(f, "{\"dir\":");
		view_json_string(f, dir);
		fprintf(f, ",\"length_unit\":");
		view_json_string(f, t.length_unit);
		fprintf(f, ",");
		view_summary_json(f, &sum);
		fprintf(f, ",\"columns\":{");
		for (int c = 0; c < N_COLUMNS; c++)
			fprintf(f, "%s\"%s\":[%s]", c ? "," : "",
				nt_view_columns[c], t.buf[c]);
		fprintf(f, "}}");
	}
	for (int c = 0; c < N_COLUMNS; c++)
		free(t.buf[c]);
	nt_run_summary_free(&sum);
	return rc;
}
