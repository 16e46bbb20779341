/* view_summary.c - summary.ini read line by line, as nutate writes it:
 * "[section]" and "key = value".  Not through nutate_doc_read, which
 * reads configs: a failed run's message can be longer than a config
 * line may be, and the viewer shows failed runs too. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "view_summary.h"

void view_json_string(FILE *f, const char *s)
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

/* The value of the first section.key into buf (to the end of its line),
 * or NULL. */
static const char *value_of(const view_summary *s, const char *section,
			    const char *key, char *buf, size_t len)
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

/* The i-th number of section.key ("8 63.9 64.1 slug*ft^2"), or NAN. */
static double number_of(const view_summary *s, const char *section,
			const char *key, int i)
{
	char buf[256];
	const char *v = value_of(s, section, key, buf, sizeof buf);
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

int view_summary_read(view_summary *s, const char *dir, nutate_error *err)
{
	snprintf(s->path, sizeof s->path, "%s/summary.ini", dir);
	s->text = NULL;
	FILE *f = fopen(s->path, "r");
	size_t cap = 0, n = 0;
	if (!f)
		return nutate_error_set(err, "cannot read %s: %s (a run's "
					"directory has one)", s->path,
					strerror(errno)),
		       -1;
	ssize_t got = getdelim(&s->text, &cap, '\0', f);
	n = got > 0 ? (size_t)got : 0;
	fclose(f);
	if (!s->text || n == 0) {
		view_summary_free(s);
		return nutate_error_set(err, "%s is empty", s->path), -1;
	}
	if (!(number_of(s, "vehicle", "length", 0) > 0 &&
	      number_of(s, "vehicle", "diameter", 0) > 0 &&
	      number_of(s, "vehicle", "inertia", 0) > 0 &&
	      number_of(s, "vehicle", "inertia", 2) > 0)) {
		nutate_error_set(err, "%s: [vehicle] needs length, diameter "
				 "and inertia above 0 (a summary of nutate "
				 "0.1.0 or later)", s->path);
		view_summary_free(s);
		return -1;
	}
	return 0;
}

void view_summary_free(view_summary *s)
{
	free(s->text);
	s->text = NULL;
}

/* The -s overrides tell two runs of one config apart; the output's own
 * are left out. */
static void overrides_json(FILE *f, const view_summary *s)
{
	char key[32], buf[1024];
	fprintf(f, ",\"overrides\":[");
	for (int i = 1, n = 0; i < 1000; i++) {
		snprintf(key, sizeof key, "override_%d", i);
		const char *v = value_of(s, "provenance", key, buf, sizeof buf);
		if (!v)
			break;
		if (strncmp(v, "output.", 7) == 0)
			continue;
		fprintf(f, "%s", n++ ? "," : "");
		view_json_string(f, v);
	}
	fprintf(f, "]");
}

/* The impact and every [event.NAME] (or [event.NAME.2]), in file order. */
static void events_json(FILE *f, const view_summary *s)
{
	fprintf(f, ",\"events\":[");
	int first = 1;
	for (const char *p = s->text; *p; p += strcspn(p, "\n"), p += !!*p) {
		if (*p != '[')
			continue;
		char section[160];
		snprintf(section, sizeof section, "%.*s",
			 (int)strcspn(p + 1, "]\r\n"), p + 1);
		int impact = strcmp(section, "impact") == 0;
		if (!impact && strncmp(section, "event.", 6) != 0)
			continue;
		const char *name = section + 6 * !impact;
		fprintf(f, "%s{\"name\":", first ? "" : ",");
		char shown[128];
		snprintf(shown, sizeof shown, "%.*s", (int)strcspn(name, "."),
			 name);
		view_json_string(f, shown);
		fprintf(f, ",\"time\":%.17g,\"altitude\":%.17g,"
			"\"downrange\":%.17g}",
			number_of(s, section, "time", 0),
			number_of(s, section, "altitude", 0),
			number_of(s, section, "downrange", 0));
		first = 0;
	}
	fprintf(f, "]");
}

void view_summary_json(FILE *f, const view_summary *s)
{
	char config[1024], status[64];
	fprintf(f, "\"config\":");
	view_json_string(f, value_of(s, "run", "config", config,
				     sizeof config) ? config : "");
	fprintf(f, ",\"status\":");
	view_json_string(f, value_of(s, "run", "status", status,
				     sizeof status) ? status : "");
	overrides_json(f, s);
	fprintf(f, ",\"vehicle\":{\"length\":%.17g,\"diameter\":%.17g,"
		"\"inertia\":[%.17g,%.17g,%.17g]}",
		number_of(s, "vehicle", "length", 0),
		number_of(s, "vehicle", "diameter", 0),
		number_of(s, "vehicle", "inertia", 0),
		number_of(s, "vehicle", "inertia", 1),
		number_of(s, "vehicle", "inertia", 2));
	events_json(f, s);
}
