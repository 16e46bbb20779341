/* view_summary.c - what the viewer takes of a run's summary.ini
 * (read by run_summary.c): the vehicle it draws, the config, status and
 * overrides it names the run by, the impact and the events. */
#include <math.h>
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

int view_summary_read(nt_run_summary *s, const char *dir, nutate_error *err)
{
	if (nt_run_summary_read(s, dir, err))
		return -1;
	if (!(nt_run_summary_number(s, "vehicle", "length", 0) > 0 &&
	      nt_run_summary_number(s, "vehicle", "diameter", 0) > 0 &&
	      nt_run_summary_number(s, "vehicle", "inertia", 0) > 0 &&
	      nt_run_summary_number(s, "vehicle", "inertia", 2) > 0)) {
		nutate_error_set(err, "%s: [vehicle] needs length, diameter "
				 "and inertia above 0 (a summary of nutate "
				 "0.1.0 or later)", s->path);
		nt_run_summary_free(s);
		return -1;
	}
	return 0;
}

/* The -s overrides tell two runs of one config apart; the output's own
 * are left out. */
static void overrides_json(FILE *f, const nt_run_summary *s)
{
	char key[32], buf[1024];
	fprintf(f, ",\"overrides\":[");
	for (int i = 1, n = 0; i < 1000; i++) {
		snprintf(key, sizeof key, "override_%d", i);
		const char *v = nt_run_summary_value(s, "provenance", key, buf, sizeof buf);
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
static void events_json(FILE *f, const nt_run_summary *s)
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
			nt_run_summary_number(s, section, "time", 0),
			nt_run_summary_number(s, section, "altitude", 0),
			nt_run_summary_number(s, section, "downrange", 0));
		first = 0;
	}
	fprintf(f, "]");
}

void view_summary_json(FILE *f, const nt_run_summary *s)
{
	char config[1024], status[64];
	fprintf(f, "\"config\":");
	view_json_string(f, nt_run_summary_value(s, "run", "config", config,
				     sizeof config) ? config : "");
	fprintf(f, ",\"status\":");
	view_json_string(f, nt_run_summary_value(s, "run", "status", status,
				     sizeof status) ? status : "");
	overrides_json(f, s);
	fprintf(f, ",\"vehicle\":{\"length\":%.17g,\"diameter\":%.17g,"
		"\"inertia\":[%.17g,%.17g,%.17g]}",
		nt_run_summary_number(s, "vehicle", "length", 0),
		nt_run_summary_number(s, "vehicle", "diameter", 0),
		nt_run_summary_number(s, "vehicle", "inertia", 0),
		nt_run_summary_number(s, "vehicle", "inertia", 1),
		nt_run_summary_number(s, "vehicle", "inertia", 2));
	events_json(f, s);
}
