/* run_summary.c - see run_summary.h. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "run_summary.h"
#include "strlist.h"

int nt_run_summary_read(nt_run_summary *s, const char *dir,
			nutate_error *err)
{
	snprintf(s->path, sizeof s->path, "%s/summary.ini", dir);
	s->text = NULL;
	FILE *f = NULL;
	size_t cap = 0;
	int none = open_regular(s->path, &f, err); /* a FIFO is not waited on */
	if (none > 0)
		nutate_error_set(err, "cannot read %s: %s (a run's directory "
				 "has one)", s->path, strerror(ENOENT));
	if (none)
		return -1;
	ssize_t got = getdelim(&s->text, &cap, '\0', f);
	fclose(f);
	if (!s->text || got <= 0) {
		nt_run_summary_free(s);
		return nutate_error_set(err, "%s is empty", s->path), -1;
	}
	return 0;
}

void nt_run_summary_free(nt_run_summary *s)
{
	free(s->text);
	s->text = NULL;
}

const char *nt_run_summary_value(const nt_run_summary *s,
				 const char *section, const char *key,
				 char *buf, size_t len)
{
	size_t ns = strlen(section), nk = strlen(key);
	int in = 0;
	for (const char *p = s->text; *p; p += strcspn(p, "\n"), p += !!*p) {
		if (*p == '[') {
			in = strncmp(p + 1, section, ns) == 0 && p[1 + ns] == ']';
			continue;
		}
		if (in && strncmp(p, key, nk) == 0 &&
		    strncmp(p + nk, " = ", 3) == 0) {
			const char *v = p + nk + 3;
			snprintf(buf, len, "%.*s", (int)strcspn(v, "\r\n"), v);
			return buf;
		}
	}
	return NULL;
}

double nt_run_summary_number(const nt_run_summary *s, const char *section,
			     const char *key, int i)
{
	char buf[256];
	const char *v = nt_run_summary_value(s, section, key, buf, sizeof buf);
	if (!v)
		return NAN;
	char *end = (char *)v;
	double x = NAN;
	for (int k = 0; k <= i; k++) {
		const char *start = end;
		x = strtod(start, &end);
		if (end == start)
			return NAN;
	}
	return x;
}
