/* mc_provenance.c - DIR/mc-provenance.ini: what made a campaign (the
 * [provenance] of its nominal model: nutate's version, the config's
 * SHA-256, each -s, each plugin's name, version and SHA-256), written
 * when the campaign starts, so that --resume can tell that the rows it
 * keeps were flown by the same model, whether the campaign was stopped
 * by a signal or its machine was killed. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign.h"
#include "strlist.h"

#define PROVENANCE_FILE "mc-provenance.ini"

/* The lines of text that say which model flew: not the date, and of a
 * plugin not the path its file was found at (a build moved elsewhere
 * flies the same file, by its SHA-256). */
static void model_lines(const char *text, strlist *out)
{
	char *copy = xstrdup(text ? text : "");
	for (char *line = strtok(copy, "\n"); line; line = strtok(NULL, "\n")) {
		if (!*line || line[0] == '[' || starts(line, "date = "))
			continue;
		if (!starts(line, "plugin.")) {
			sl_add(out, line);
			continue;
		}
		/* plugin.SECTION = NAME VERSION FILE SHA-256 */
		char key[200], name[200], version[100], file[4096], sha[100];
		if (sscanf(line, "%199s = %199s %99s %4095s %99s", key, name,
			   version, file, sha) == 5) {
			char *l = xprintf("%s = %s %s %s", key, name, version,
					  sha);
			sl_add(out, l);
			free(l);
		} else {
			sl_add(out, line);
		}
	}
	free(copy);
}

int mc_provenance_write(const campaign *cp, nutate_error *err)
{
	char *path = xprintf("%s/%s", cp->dir, PROVENANCE_FILE), *tmp;
	FILE *f = mc_file_open(path, &tmp, err);
	int rc = -1;
	if (f) {
		fprintf(f, "; what made the campaign in this directory: "
			"nutate mc --resume checks it\n");
		fputs(cp->provenance ? cp->provenance : "", f);
		rc = mc_file_done(f, &tmp, path, err);
	}
	free(path);
	return rc;
}

/* The first line of a that b lacks, as text for a message. */
static const char *first_missing(const strlist *a, const strlist *b)
{
	for (size_t i = 0; i < a->n; i++)
		if (sl_find(b, a->v[i]) < 0)
			return a->v[i];
	return NULL;
}

int mc_provenance_check(const campaign *cp, nutate_error *err)
{
	char *path = xprintf("%s/%s", cp->dir, PROVENANCE_FILE);
	FILE *f;
	int none = open_regular(path, &f, err);
	if (none) {
		if (none == 1) /* a campaign of an older nutate */
			fprintf(cp->log, "nutate: mc: no %s: the rows kept are "
				"not checked to be of this model\n", path);
		free(path);
		return none == 1 ? 0 : NT_EINVAL;
	}
	char *text = NULL, *line = NULL;
	size_t len = 0, cap = 0;
	FILE *m = open_memstream(&text, &len);
	while (m && getline(&line, &cap, f) > 0)
		if (line[0] != ';')
			fputs(line, m);
	free(line);
	fclose(f);
	if (m)
		fclose(m);
	strlist then = { 0 }, now = { 0 };
	model_lines(text, &then);
	model_lines(cp->provenance, &now);
	free(text);
	const char *gone = first_missing(&then, &now);
	const char *added = first_missing(&now, &then);
	int rc = 0;
	if (gone || added)
		rc = nutate_error_set(err, "%s: the campaign in %s was started "
				      "by another model (then: %s; now: %s): "
				      "resume it with the config, %s and "
				      "plugins it was started with, or start "
				      "it again with %s", path, cp->dir,
				      gone ? gone : "-", added ? added : "-",
				      nt_mc_option(cp->opt, "set"),
				      nt_mc_option(cp->opt, "force"));
	sl_free(&then), sl_free(&now);
	free(path);
	return rc;
}
