/* sched.c - see sched.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "sched.h"

const char *const corners[4] = { "steep-low", "steep-high", "shallow-low",
				 "shallow-high" };

const reference refs[4] = {
	{ "steep-low", { 20999719.1161, 0.0047, 102650.1194 },
	  { 20899583.4330, 6.4942, 127115.4145 } },
	{ "steep-high", { 20999711.4006, 0.0043, 104216.5560 },
	  { 20899569.0420, 6.7152, 129459.8761 } },
	{ "shallow-low", { 20996657.7090, 0.0071, 372967.8967 },
	  { 20894914.1771, -0.2673, 459681.9925 } },
	{ "shallow-high", { 20996476.8813, 0.0075, 383012.4959 },
	  { 20894583.7619, 1.9758, 474463.2963 } },
};

static int keep_row(void *ctx, const nt_event_record *row, nt_err *err)
{
	flight *f = ctx;
	(void)err;
	if (f->n_rows == f->cap_rows) {
		size_t cap = f->cap_rows ? 2 * f->cap_rows : 256;
		nt_event_record *r = realloc(f->rows, cap * sizeof *r);
		if (!r)
			return -1;
		f->rows = r;
		f->cap_rows = cap;
	}
	f->rows[f->n_rows++] = *row;
	return 0;
}

static int fly_options(flight *f, nt_model_options *opt,
		       const char *const *overrides, int keep_rows)
{
	const char *rows_every_step[64];
	size_t n = 0;
	while (overrides && overrides[n] && n < 62) {
		rows_every_step[n] = overrides[n];
		n++;
	}
	if (keep_rows)
		rows_every_step[n++] = "output.interval=0 s";
	opt->overrides = rows_every_step;
	opt->n_overrides = n;
	nt_model m;
	nt_err err = { 0 };
	if (nt_model_load(&m, opt, &err)) {
		snprintf(f->load_error, sizeof f->load_error, "%s", err.msg);
		return -1;
	}
	nt_observer obs = { keep_row, f, 0, 0, 0 };
	int rc = nt_simulate(&m, keep_rows ? &obs : NULL, NULL, &f->res);
	if (rc)
		fprintf(stderr, "%s: %s\n", opt->config_path, f->res.message);
	nt_model_free(&m);
	return rc ? 1 : 0;
}

static void source_path(char *buf, size_t len, const char *rel)
{
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	snprintf(buf, len, "%s/configs/%s", root ? root : ".", rel);
}

int fly_file(flight *f, const char *path, const char *const *overrides,
	     int keep_rows)
{
	char full[1024];
	memset(f, 0, sizeof *f);
	source_path(full, sizeof full, path);
	nt_model_options opt = { .config_path = full };
	return fly_options(f, &opt, overrides, keep_rows);
}

/* Copy text without its [formulation.*] and [policy] sections. */
static size_t strip_sections(const char *text, char *out, size_t cap)
{
	size_t n = 0;
	int skip = 0;
	for (const char *line = text; *line;) {
		const char *end = strchr(line, '\n');
		size_t len = end ? (size_t)(end - line + 1) : strlen(line);
		if (line[0] == '[')
			skip = strncmp(line, "[formulation.", 13) == 0 ||
			       strncmp(line, "[policy]", 8) == 0;
		if (!skip && n + len < cap) {
			memcpy(out + n, line, len);
			n += len;
		}
		line += len;
	}
	out[n] = '\0';
	return n;
}

static char *read_file(const char *path)
{
	FILE *fp = fopen(path, "rb");
	if (!fp)
		return NULL;
	char *buf = calloc(1, 1 << 16);
	if (buf && fread(buf, 1, (1 << 16) - 1, fp) == 0) {
		free(buf);
		buf = NULL;
	}
	fclose(fp);
	return buf;
}

int fly_corner(flight *f, const char *corner, const char *sections,
	       const char *const *overrides, int keep_rows)
{
	char path[1024], rel[128];
	memset(f, 0, sizeof *f);
	snprintf(rel, sizeof rel, "thesis/%s.ini", corner);
	source_path(path, sizeof path, rel);
	char *base = read_file(path);
	size_t cap = (1 << 16) + strlen(sections) + 2;
	char *text = malloc(cap);
	if (!base || !text) {
		free(base);
		free(text);
		snprintf(f->load_error, sizeof f->load_error, "cannot read %.500s",
			 path);
		return -1;
	}
	size_t n = strip_sections(base, text, cap);
	snprintf(text + n, cap - n, "\n%s\n", sections);
	nt_model_options opt = { .config_path = path, .config_text = text };
	int rc = fly_options(f, &opt, overrides, keep_rows);
	free(base);
	free(text);
	return rc;
}

void flight_free(flight *f)
{
	nt_result_free(&f->res);
	free(f->rows);
	memset(f, 0, sizeof *f);
}

const nt_event_record *flight_event(const flight *f, const char *name)
{
	for (size_t i = 0; i < f->res.n_events; i++)
		if (strcmp(f->res.events[i].name, name) == 0)
			return &f->res.events[i];
	return NULL;
}

double impact_error_ft(const flight *f, const char *corner)
{
	for (size_t k = 0; k < 4; k++) {
		if (strcmp(refs[k].corner, corner) != 0)
			continue;
		double d = 0;
		for (int i = 0; i < 3; i++) {
			double e = f->res.impact.state.P[i] / FT - refs[k].p_impact[i];
			d += e * e;
		}
		return sqrt(d);
	}
	return INFINITY;
}

double attitude_deg(const double a[4], const double b[4])
{
	double na = 0, nb = 0, dot = 0, s = 0;
	for (int i = 0; i < 4; i++) {
		na += a[i] * a[i];
		nb += b[i] * b[i];
		dot += a[i] * b[i];
	}
	for (int i = 0; i < 4; i++) {
		double d = a[i] / sqrt(na) - (dot < 0 ? -1 : 1) * b[i] / sqrt(nb);
		s += d * d;
	}
	/* |u - v| = 2 sin(angle / 4) for unit quaternions u, v */
	return 4 * atan2(sqrt(s), sqrt(fmax(0, 4 - s))) * 180 / M_PI;
}
