/* report.c - the table and details `nutate regress` prints (see
 * report.h; the columns are described in docs/regression.md). */
#include <dirent.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report.h"

static void fmt_value(char *buf, size_t len, const rg_dev *d, double v,
		      int sign)
{
	const rg_quantity *q = &rg_quantities[d->q];
	if (q->unit[0] == '\0') {
		snprintf(buf, len, sign ? "%+.0f" : "%.0f", v);
		return;
	}
	snprintf(buf, len, sign && !d->vector ? "%+.3g %s" : "%.3g %s",
		 v / q->scale, q->unit);
}

static void dev_cells(const rg_dev *d, char *deviation, size_t ld, char *tol,
		      size_t lt)
{
	if (d->q < 0) {
		snprintf(deviation, ld, "%s", d->text);
		tol[0] = '\0';
		return;
	}
	char v[64], t[64];
	fmt_value(v, sizeof v, d, d->d, 1);
	fmt_value(t, sizeof t, d, d->allowed, 0);
	if (isinf(d->ratio))
		snprintf(deviation, ld, "%s", v);
	else if (d->ratio >= 10 && d->ratio < 1e6)
		snprintf(deviation, ld, "%s (%.0fx tol)", v, d->ratio);
	else
		snprintf(deviation, ld, "%s (%.2gx tol)", v, d->ratio);
	snprintf(tol, lt, "%s", d->allowed > 0 ? t : "exact");
}

static void rstrip_line(FILE *f, char *line)
{
	size_t n = strlen(line);
	while (n && line[n - 1] == ' ')
		line[--n] = '\0';
	fprintf(f, "%s\n", line);
}

void rg_print_table(FILE *f, const rg_combo *c, const rg_verdict *v,
		    size_t n, int width)
{
	char head[800];
	snprintf(head, sizeof head, "%-*s  %-8s  %-32s  %-30s  %s", width,
		 "combination", "status", "worst quantity", "deviation",
		 "tolerance");
	rstrip_line(f, head);
	for (size_t i = 0; i < n; i++) {
		const rg_verdict *x = &v[i];
		char deviation[240], tol[64] = "";
		const char *worst = "-";
		if (x->worst != SIZE_MAX && x->status != NT_REGRESS_UNSTABLE) {
			const rg_dev *d = &x->devs[x->worst];
			worst = d->name;
			dev_cells(d, deviation, sizeof deviation, tol,
				  sizeof tol);
		} else {
			snprintf(deviation, sizeof deviation, "%.70s%s",
				 x->detail, strlen(x->detail) > 70 ? "..." : "");
		}
		char line[800];
		snprintf(line, sizeof line, "%-*s  %-8s  %-32s  %-30s  %s",
			 width, c[i].name, nt_regress_status_name(x->status),
			 worst, deviation, tol);
		rstrip_line(f, line);
	}
}

static void print_devs(FILE *f, const rg_verdict *x, int verbose)
{
	for (size_t k = 0; k < x->n_devs; k++) {
		const rg_dev *d = &x->devs[k];
		if (!verbose && !rg_beyond(d))
			continue;
		char deviation[240], tol[64];
		dev_cells(d, deviation, sizeof deviation, tol, sizeof tol);
		char line[800];
		snprintf(line, sizeof line, "  %-32s  %-30s  %s%s%s", d->name,
			 deviation, *tol ? "tolerance " : "", tol,
			 rg_beyond(d) ? "  BEYOND" : "");
		rstrip_line(f, line);
	}
}

void rg_print_details(FILE *f, const rg_combo *c, const rg_verdict *v,
		      size_t n, int verbose)
{
	int head = 0;
	for (size_t i = 0; i < n; i++) {
		const rg_verdict *x = &v[i];
		int show = verbose || x->status == NT_REGRESS_DRIFT ||
			   x->status == NT_REGRESS_ERROR ||
			   (x->status == NT_REGRESS_UNSTABLE && !x->expected);
		if (!show)
			continue;
		if (!head++)
			fprintf(f, "\n");
		fprintf(f, "%s %s:", nt_regress_status_name(x->status),
			c[i].name);
		if (x->message)
			fprintf(f, " %s", x->message);
		else if (!x->n_devs)
			fprintf(f, " %s", x->detail);
		fprintf(f, "\n");
		print_devs(f, x, verbose);
	}
}

void rg_note_stale_baselines(FILE *log, const char *dir, const rg_combo *c,
			     size_t n, const strlist *excluded)
{
	DIR *d = opendir(dir);
	if (!d)
		return;
	strlist names = { 0 };
	for (size_t i = 0; i < n; i++)
		sl_add(&names, c[i].name);
	sl_sort(&names);
	struct dirent *e;
	strlist stale = { 0 };
	while ((e = readdir(d))) {
		size_t l = strlen(e->d_name);
		if (l < 5 || strcmp(e->d_name + l - 4, ".ini") != 0)
			continue;
		char *stem = xprintf("%.*s", (int)(l - 4), e->d_name);
		if (!sl_has(&names, stem))
			sl_add(&stale, e->d_name);
		free(stem);
	}
	closedir(d);
	sl_sort(&stale);
	for (size_t i = 0; i < stale.n; i++) {
		char *stem = xprintf("%.*s", (int)(strlen(stale.v[i]) - 4),
				     stale.v[i]);
		fprintf(log, "nutate: note: %s/%s names no combination of "
			"the manifest%s (remove it with git rm)\n", dir,
			stale.v[i],
			sl_find(excluded, stem) >= 0 ? " (it is excluded)" : "");
		free(stem);
	}
	sl_free(&stale);
	sl_free(&names);
}
