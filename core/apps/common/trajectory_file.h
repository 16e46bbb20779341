/* trajectory_file.h - a run's trajectory.csv as the applications read it
 * back (the quick look's plot, the viewer): the file, or the partial one
 * a failed run kept, and its columns found by name in the header; and a
 * flight's directory cleared when the application is done with it. */
#ifndef NUTATE_TRAJECTORY_FILE_H
#define NUTATE_TRAJECTORY_FILE_H

#include <stddef.h>
#include <stdio.h>

/* DIR/trajectory.csv, else DIR/trajectory.partial.csv (the rows a failed
 * or interrupted run kept), its path into path; NULL when neither opens
 * (path then names trajectory.csv). */
FILE *nt_trajectory_open(const char *dir, char *path, size_t len);

/* The next cell of a CSV line at *p (quotes respected), NUL-terminated in
 * place; *p moves past its comma, and is NULL after the last cell. */
char *nt_csv_next_cell(char **p);

/* For each of names[0..n): its 0-based cell in the header line (each
 * cell "name [unit]" or "name"), -1 when absent, into at[], and its unit
 * into units[] ("" without one).  line is cut up in place. */
void nt_trajectory_columns(char *line, const char *const *names, int n,
			   int *at, char (*units)[24]);

/* The names whose at[] is below 0, joined by ", ", into buf ("" when
 * all are there). */
const char *nt_trajectory_missing(const char *const *names, int n,
				  const int *at, char *buf, size_t len);

/* DIR emptied of every file a flight may leave there (nutate_output_file:
 * the results, their partial names and the lock), then removed; what
 * else DIR holds stays, and with it DIR. */
void nt_flight_dir_remove(const char *dir);

#endif
