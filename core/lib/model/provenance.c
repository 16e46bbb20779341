/* provenance.c - what made a model's results (nt_model_provenance): the
 * nutate that flew it, when, the config by content ([run] config has its
 * path), the values
 * set on top of it, and every plugin by name, version, file and content,
 * as the [provenance] section of summary.ini and mc-summary.ini. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "loader.h"
#include "model.h"
#include "nutate/nutate.h"
#include "quote.h"

/* "NAME VERSION FILE SHA256" of the plugin in slot, under key. */
static void plugin_line(FILE *f, nt_model *m, const char *key,
			const nt_slot *slot)
{
	const nt_plugin_entry *e = slot->plugin;
	const char *sha = nt_registry_sha256(m->registry, e);
	size_t n = strlen(e->desc->name) + strlen(e->file) + 100;
	char *text = malloc(n);
	if (!text)
		return;
	snprintf(text, n, "%s %s %s %s", e->desc->name,
		 e->desc->version ? e->desc->version : "-", e->file,
		 sha[0] ? sha : "(unreadable)");
	nt_ini_line(f, key, text);
	free(text);
}

/* key = section.name, or section.name=value when value is not NULL. */
static void assignment_line(FILE *f, const char *key, const char *section,
			    const char *name, const char *value)
{
	size_t n = strlen(section) + strlen(name) +
		   (value ? strlen(value) + 1 : 0) + 2;
	char *text = malloc(n);
	if (text)
		snprintf(text, n, "%s.%s%s%s", section, name, value ? "=" : "",
			 value ? value : "");
	nt_ini_line(f, key, text ? text : "(out of memory)");
	free(text);
}

/* The keys of the text the model no longer has (removed_1, ...), which
 * a reader takes out before it sets the overrides. */
static void removed(FILE *f, const nt_ini *ini)
{
	for (size_t i = 0; i < ini->n_removed; i++) {
		char key[32];
		snprintf(key, sizeof key, "removed_%zu", i + 1);
		assignment_line(f, key, ini->removed[i].section,
				ini->removed[i].key, NULL);
	}
	if (ini->removed_lost)
		nt_ini_line(f, "removed_lost",
			    "out of memory: keys of the text were taken out "
			    "that the lines above do not name");
}

/* One key a value (override_1, override_2, ...): a reader such as
 * Python's configparser takes no key twice. */
static void overrides(FILE *f, const nt_ini *ini)
{
	unsigned k = 0;
	for (size_t i = 0; i < ini->n; i++) {
		const nt_ini_entry *e = &ini->entries[i];
		/* from the config's own text (its SHA-256 covers it), not set
		 * on top of it: an override, an assignment from another file,
		 * or a section an overlay replaced */
		if (nt_ini_entry_from_text(ini, e))
			continue;
		char key[32];
		snprintf(key, sizeof key, "override_%u", ++k);
		assignment_line(f, key, e->section, e->key, e->value);
	}
}

char *nt_model_provenance(nt_model *m)
{
	/* the numbers set as numbers into the text first, so that the
	 * overrides list every value the model flies with */
	nt_err ignore;
	if (nt_model_sync_doc(m, &ignore))
		return NULL;
	char *text = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&text, &len);
	if (!f)
		return NULL;
	char date[40];
	time_t now = time(NULL);
	struct tm utc;
	gmtime_r(&now, &utc);
	strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
	fprintf(f, "\n[provenance]\nnutate = %s\ndate = %s\n",
		nutate_version(), date);
	fprintf(f, "config_sha256 = %s\n",
		m->ini.sha256[0] ? m->ini.sha256 : "(no text)");
	removed(f, &m->ini);
	overrides(f, &m->ini);
	plugin_line(f, m, "plugin.atmosphere", &m->atmosphere);
	plugin_line(f, m, "plugin.aero", &m->aero);
	for (size_t i = 0; i < m->n_forms; i++) {
		char key[96];
		snprintf(key, sizeof key, "plugin.formulation.%s",
			 m->forms[i].name);
		plugin_line(f, m, key, &m->forms[i].slot);
	}
	plugin_line(f, m, "plugin.policy", &m->policy);
	if (m->mass.plugin)
		plugin_line(f, m, "plugin.mass", &m->mass);
	if (fclose(f)) {
		free(text);
		return NULL;
	}
	return text;
}
