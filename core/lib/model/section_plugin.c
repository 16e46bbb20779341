/* section_plugin.c - which plugin's parameters a section holds, as a
 * model built from the config would load it, without building the model:
 * the one rule that describing a section (the campaign's dispersion
 * checks, Python's declared keys) and building it share. */
#include <stdio.h>
#include <string.h>

#include "error.h"
#include "model.h"
#include "model_internal.h"

enum { MAX_DEPTH = 8 }; /* deeper than a model builds (it refuses those) */

static int find(nt_registry *reg, const nt_ini *ini, const char *section,
		int depth, const nt_plugin_entry **out, nt_err *err);

/* [section]'s own `plugin` key, of kind. */
static int find_named(nt_registry *reg, const nt_ini *ini,
		      const char *section, nt_kind kind,
		      const nt_plugin_entry **out, nt_err *err)
{
	const nt_ini_entry *e = nt_ini_get(ini, section, "plugin", 0);
	char where[300];
	if (!e)
		return nt_err_set(err, "%s: [%s] has no key 'plugin' (the %s "
				  "plugin to use)",
				  nt_config_section_where(ini, section, where,
							  sizeof where),
				  section, nt_kind_name(kind));
	model_plugin_key_where(ini, section, where, sizeof where);
	return nt_registry_find(reg, e->value, kind, where, out, err);
}

/* [PARENT.KEY]: the plugin that [PARENT]'s plugin's parameter KEY names
 * (its value in the config, or its default), of that parameter's kind. */
static int find_child(nt_registry *reg, const nt_ini *ini,
		      const char *section, size_t parent_len, int depth,
		      const nt_plugin_entry **out, nt_err *err)
{
	char parent[160];
	const char *key = section + parent_len + 1;
	if (parent_len >= sizeof parent)
		return nt_err_set(err, "[%s]: name too long", section);
	memcpy(parent, section, parent_len);
	parent[parent_len] = '\0';
	const nt_plugin_entry *owner;
	if (find(reg, ini, parent, depth + 1, &owner, err))
		return NT_EINVAL;
	const nt_param *p = owner->desc->params;
	while (p && p->key && (p->type != NT_P_PLUGIN || strcmp(p->key, key)))
		p++;
	if (!p || !p->key)
		return nt_err_set(err, "[%s]: plugin '%s' of [%s] is built on "
				  "no plugin called '%s' (no parameter of its "
				  "names a plugin so)", section,
				  owner->desc->name, parent, key);
	const nt_ini_entry *e = nt_ini_get(ini, parent, key, 0);
	const char *name = e ? e->value : p->default_value;
	char where[300];
	if (e)
		nt_config_where(ini, e, where, sizeof where);
	else
		nt_config_section_where(ini, parent, where, sizeof where);
	if (!name)
		return nt_err_set(err, "%s: [%s] gives no '%s': plugin '%s' is "
				  "built on no plugin there, so [%s] belongs "
				  "to none", where, parent, key,
				  owner->desc->name, section);
	size_t n = strlen(where);
	snprintf(where + n, sizeof where - n, ": [%s] %s", parent, key);
	return nt_registry_find(reg, name, (nt_kind)p->count, where, out, err);
}

static int find(nt_registry *reg, const nt_ini *ini, const char *section,
		int depth, const nt_plugin_entry **out, nt_err *err)
{
	nt_kind kind = nt_plugin_section_kind(section);
	if (kind)
		return find_named(reg, ini, section, kind, out, err);
	/* a child (nt_section_plugin checked): [PARENT.KEY] */
	const char *dot = strrchr(section, '.');
	if (depth >= MAX_DEPTH)
		return nt_err_set(err, "[%s]: plugins built on plugins more "
				  "than %d deep", section, MAX_DEPTH);
	return find_child(reg, ini, section, (size_t)(dot - section), depth,
			  out, err);
}

int nt_section_plugin(nt_registry *reg, const nt_ini *ini,
		      const char *section, const nt_plugin_entry **out,
		      nt_err *err)
{
	if (!nt_plugin_section_kind(section) && !model_child_section(section))
		return nt_err_set(err, "[%s] holds no plugin's parameters: "
				  "[atmosphere], [aero], [policy], [mass] and "
				  "[formulation.NAME] do, and [SECTION.KEY] "
				  "of a plugin built on another", section);
	return find(reg, ini, section, 0, out, err);
}
