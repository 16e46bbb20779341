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
} nt_slot;

typedef struct nt_formulation_slot {
	char name[64]; /* NAME of [formulation.NAME] */
	nt_slot slot;
	const nt_formulation_ops *ops;
	size_t dim;
} nt_formulation_slot;

/* Who declared a guard; each owner has its own side array. */
enum { NT_OWNER_ATMOSPHERE = 0, NT_OWNER_AERO = 1, NT_OWNER_POLICY = 2,
       NT_OWNERS = 3 };

typedef struct nt_guard_set {
	nt_guard *guards;
	size_t n;
} nt_guard_set;

typedef struct nt_model {
	nt_ini ini;
	nt_settings settings;
	nt_registry registry;
	nt_host host;
	nt_slot atmosphere, aero, policy;
	nt_formulation_slot *forms;
	size_t n_forms;
	nt_guard_set guards[NT_OWNERS];
	int verbose; /* print plugin INFO messages */
} nt_model;

typedef struct nt_model_options {
	const char *config_path;  /* file name, used in messages */
	const char *config_text;  /* when not NULL, read instead of the file */
	const char *const *overrides; /* "section.key=value" */
	size_t n_overrides;
	const char *output_dir;   /* -o, or NULL */
	int verbose;
} nt_model_options;

int nt_model_load(nt_model *m, const nt_model_options *opt, nt_err *err);
void nt_model_free(nt_model *m);

/* Index of formulation instance NAME, or -1. */
int nt_model_find_formulation(const nt_model *m, const char *name);

#endif
