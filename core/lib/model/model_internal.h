/* model_internal.h - what building a model (model.c) shares with
 * changing one (model_change.c); not for the rest of the library. */
#ifndef NUTATE_MODEL_INTERNAL_H
#define NUTATE_MODEL_INTERNAL_H

#include "model.h"

#define FORMULATION_PREFIX "formulation."

/* name is s, or of the family "PREFIX.*" that s declares. */
int model_section_matches(const char *s, const char *name);
/* [atmosphere.KEY] and the like: the name of the section of a plugin
 * another is built on. */
int model_child_section(const char *name);
/* A section a config may have: a core, plugin, formulation or
 * application section, or a plugin's built on. */
int model_known_section(const nt_model *m, const char *name);
/* The sections the applications read themselves (NULL-terminated). */
const char *const *model_app_sections(const nt_model *m);
/* "file:line: [section]" of section's plugin key, for messages (the file
 * alone when it has none). */
void model_plugin_key_where(const nt_ini *ini, const char *section,
			    char *where, size_t len);
/* A new instance of slot's plugin from cfg into *inst (messages name
 * section). */
int model_instantiate(nt_model *m, const char *section, const nt_slot *slot,
		      const nt_config *cfg, nt_instance **inst, nt_err *err);
/* The validated view of a plugin's section, linked to the plugins it is
 * built on. */
int model_slot_config(nt_model *m, const char *section, const nt_slot *slot,
		      nt_config **cfg, nt_err *err);
/* The policy names only formulation instances that exist. */
int model_check_policy_names(nt_model *m, nt_err *err);
/* A splitting integrator has formulations that offer it. */
int model_check_splitting(nt_model *m, nt_err *err);
/* How many plugin slots the model holds (model_change.c's slot_at):
 * atmosphere, aero, the formulations, policy, and mass when given. */
size_t model_slot_count(const nt_model *m);
/* The guards of slot's instance into m's set of owner. */
int model_collect_guards(nt_model *m, int owner, const nt_slot *slot,
			 nt_err *err);

#endif
