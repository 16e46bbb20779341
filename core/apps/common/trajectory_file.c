/* trajectory_file.c - see trajectory_file.h. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "strlist.h"
#include "trajectory_file.h"

/* dir/name as a regular file (a FIFO there is not waited on), or NULL. */
static FILE *open_in(const char *dir, const char *name, char *path,
		     size_t len)
{
	FILE *f = NULL;
	nutate_error ignore;
	snprintf(path, len, "%s/%s", dir, name);
	return open_regular(path, &f, &ignore) == 0 ? f : NULL;
}

FILE *nt_trajectory_open(const char *dir, char *path, size_t len)
{
	FILE *f = open_in(dir, "trajectory.csv", path, len);
	if (!f)
		f = open_in(dir, "trajectory.partial.csv", path, len);
	if (!f)
		snprintf(path, len, "%s/trajectory.csv", dir);
	return f;
}

char *nt_csv_next_cell(char **p)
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

void nt_trajectory_columns(char *line, const char *const *names, int n,
			   int *at, char (*units)[24])
{
	for (int c = 0; c < n; c++) {
		at[c] = -1;
		units[c][0] = '\0';
	}
	int i = 0;
	for (char *p = line; p; i++) {
		char *cell = nt_csv_next_cell(&p);
		char *unit = strstr(cell, " [");
		size_t len = unit ? (size_t)(unit - cell) : strlen(cell);
		for (int c = 0; c < n; c++) {
			if (strlen(names[c]) != len ||
			    strncmp(cell, names[c], len) != 0)
				continue;
			at[c] = i;
			if (unit)
				snprintf(units[c], sizeof units[c], "%.*s",
					 (int)strcspn(unit + 2, "]"), unit + 2);
		}
	}
}

const char *nt_trajectory_missing(const char *const *names, int n,
				  const int *at, char *buf, size_t len)
{
	size_t used = 0;
	buf[0] = '\0';
	for (int c = 0; c < n && used < len; c++)
		if (at[c] < 0)
			used += (size_t)snprintf(buf + used, len - used, "%s%s",
						 used ? ", " : "", names[c]);
	return buf;
}

void nt_flight_dir_remove(const char *dir)
{
	const char *file;
	for (size_t i = 0; (file = nutate_output_file(i)); i++) {
		char *p = xprintf("%s/%s", dir, file);
		unlink(p);
		free(p);
	}
	rmdir(dir);
}
