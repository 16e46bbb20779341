/* model.h - everything a run is built from: the validated config, the
 * core settings, the plugin instances (atmosphere, aero, policy and every
 * [formulation.NAME]) and the guards they declared.  Building a model
 * checks the whole config; nothing is flown until it has succeeded. */
#ifndef NUTATE_MODEL_H
#define NUTATE_MODEL_H

#include "config.h"
#include "ini_file.h"
#include "loader.h"
#include "settings.h"

typedef struct nt_slot {
	const nt_plugin_entry *plugin;
	nt_config *cfg;
	nt_instance *inst;
	unsigned generation; /* counts the instances swapped in: whether a
			      * change of [vehicle] re-created this one */
	/* The plugins it is built on (its NT_P_PLUGIN keys, ABI 1.4), each
	 * from the section [SECTION.KEY], and their links for get_plugin. */
	struct nt_slot *children;
	nt_config_child *links;
	size_t n_children;
} nt_slot;

typedef struct nt_formulation_slot {
	char name[64]; /* NAME of [formulation.NAME] */
	nt_slot slot;
	const nt_formulation_ops *ops;
	size_t dim;
	int keeps; /* NT_FORMULATION_HAS_KEEP(ops), read at every evaluation */
} nt_formulation_slot;

/* Who declared a guard; each owner has its own side array. */
enum { NT_OWNER_ATMOSPHERE = 0, NT_OWNER_AERO = 1, NT_OWNER_POLICY = 2,
       NT_OWNER_MASS = 3, NT_OWNERS = 4 };

typedef struct nt_guard_set {
	nt_guard *guards;
	size_t n;
} nt_guard_set;

/* Where plugin log messages go (the library never prints). */
typedef struct nt_log_sink {
	void (*fn)(void *user, int level, const char *plugin,
		   const char *message);
	void *user;
	/* When not NULL, the highest level passed on (read at each message);
	 * NULL: warnings, and information with verbose. */
	const int *max_level;
} nt_log_sink;

typedef struct nt_model {
	nt_ini ini; /* the model's own copy of the config */
	nt_settings settings;
	nt_config *core_cfg[NT_CORE_SECTIONS]; /* the core sections' views */
	nt_registry *registry; /* the context's, or own_registry */
	nt_registry own_registry;
	int owns_registry;
	nt_host host;
	nt_slot atmosphere, aero, policy;
	nt_slot mass; /* [mass]; empty (no plugin) without that section:
			 the constant body of [vehicle] */
	nt_formulation_slot *forms;
	size_t n_forms;
	nt_guard_set guards[NT_OWNERS];
	int verbose; /* plugin INFO messages reach the sink */
	nt_log_sink log;
	/* Sections that an application reads itself: names, or "NAME.*"
	 * for a family; NULL-terminated (NULL: [dispersion] only). */
	const char *const *app_sections;
	/* Set while several values are changed as one (the checks before a
	 * flight then run once, at the end, by the caller). */
	int checks_deferred;
} nt_model;

typedef struct nt_model_options {
	const char *config_path;  /* file name, used in messages */
	const char *config_text;  /* when not NULL, read instead of the file */
	const char *const *overrides; /* "section.key=value" */
	size_t n_overrides;
	const char *output_dir;   /* -o, or NULL */
	int verbose;
	/* When not NULL: build from this document (a copy is kept) instead
	 * of config_path/config_text, with the plugins of this registry
	 * (shared: it must outlive the model). */
	const nt_ini *ini;
	nt_registry *registry;
	nt_log_sink log;          /* none: plugin messages are dropped */
	const char *const *app_sections;
} nt_model_options;

int nt_model_load(nt_model *m, const nt_model_options *opt, nt_err *err);
void nt_model_free(nt_model *m);

/* Index of formulation instance NAME, or -1. */
int nt_model_find_formulation(const nt_model *m, const char *name);
/* Why m has no formulation instance NAME, into buf: "there is no
 * [formulation.NAME] section", and the name it has nearest to NAME or
 * else the names it has. */
void nt_model_no_formulation(const nt_model *m, const char *name,
			     char *buf, size_t len);

/* The slot of plugin section `section` ("atmosphere", "formulation.NAME"
 * ...), or NULL; *owner its guard owner (-1: a formulation, which
 * declares none). */
nt_slot *nt_model_find_slot(nt_model *m, const char *section, int *owner);

/* The section of guard owner `owner` (NT_OWNER_*: "atmosphere", "aero",
 * "policy", "mass"), and its slot in m (the mass slot is empty without
 * [mass]). */
const char *nt_owner_section(int owner);
/* 1 when name is a section the model reads itself: a core section, a
 * plugin section ([atmosphere], [formulation.NAME], ...) or one of a
 * plugin another is built on ([atmosphere.base]), or a family "NAME.*"
 * of such sections; 0 for any other (an application's). */
int nt_model_own_section(const char *name);

/* The kind of plugin a plugin section's `plugin` key names: [atmosphere],
 * [aero], [policy], [mass] and [formulation.NAME]; 0 for any other
 * section (a child such as [atmosphere.base] included). */
nt_kind nt_plugin_section_kind(const char *name);

/* The plugin whose parameters [section] of ini holds, found as a model
 * built from ini finds it (nutate.h, nutate_section_plugin), from reg. */
int nt_section_plugin(nt_registry *reg, const nt_ini *ini,
		      const char *section, const nt_plugin_entry **out,
		      nt_err *err);
const nt_slot *nt_model_owner_slot(const nt_model *m, int owner);

/* The [provenance] section of the model's result files, as INI text
 * starting with a blank line (malloc'ed; NULL when out of memory): this
 * nutate's version, the date (UTC), the config's SHA-256, every value set
 * on top of it (-s, nutate_doc_assign: `override_N = S.K=V`), and
 * each plugin's name, version, file and SHA-256 (`plugin.SECTION`).  The
 * digests of the plugin files are read once per context. */
char *nt_model_provenance(nt_model *m);

/* Core section `core` (an index of nt_core_sections), or for core < 0
 * the plugin of `slot`, applied again from its view: what a changed
 * value of it reaches is rebuilt (see nt_model_set_real). */
int nt_model_apply(nt_model *m, int core, nt_slot *slot, nt_err *err);

/* Between flights: section.key = value (text), or component `component`
 * of a number already in SI.  Only what the value reaches is rebuilt: a
 * core section is re-read ([vehicle] and [planet] also re-create every
 * plugin), a plugin's section re-creates that plugin.  The INI holds the
 * new value (nt_model_set_real's as SI text that reads back exactly).  On
 * failure the model and its INI are as before. */
int nt_model_set(nt_model *m, const char *section, const char *key,
		 const char *value, nt_err *err);
int nt_model_set_real(nt_model *m, const char *section, const char *key,
		      size_t component, double si, nt_err *err);

/* The numbers set with nt_model_set_real written into m->ini as SI text
 * that reads back exactly (done lazily: before the INI is read or a
 * section rebuilt from it). */
int nt_model_sync_doc(nt_model *m, nt_err *err);

#endif
