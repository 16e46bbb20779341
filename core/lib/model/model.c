/* model.c - building a run from a config: sections, plugins, guards. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "model.h"
#include "model_internal.h"
#include "simulation.h"
#include "splitting.h"
#include "suggest.h"
#include "units.h"

#define MAX_GUARDS 64
/* "[event." + name + ".NN]" of the summary within inih's 49 characters */
#define NT_GUARD_NAME_MAX 40

/* The plugin sections besides [formulation.NAME], in the guard owners'
 * order (NT_OWNER_*). */
static const char *const plugin_sections[] = { "atmosphere", "aero",
					       "policy", "mass" };
#define N_PLUGIN_SECTIONS (sizeof plugin_sections / sizeof *plugin_sections)
_Static_assert(N_PLUGIN_SECTIONS == NT_OWNERS,
	       "one plugin section a guard owner");

const char *nt_owner_section(int owner)
{
	return plugin_sections[owner];
}

nt_kind nt_plugin_section_kind(const char *name)
{
	static const nt_kind kinds[] = { NT_KIND_ATMOSPHERE, NT_KIND_AERO,
					 NT_KIND_POLICY, NT_KIND_MASS };
	_Static_assert(sizeof kinds / sizeof *kinds == N_PLUGIN_SECTIONS,
		       "one kind a plugin section");
	for (size_t i = 0; i < N_PLUGIN_SECTIONS; i++)
		if (strcmp(plugin_sections[i], name) == 0)
			return kinds[i];
	return model_section_matches(FORMULATION_PREFIX "*", name)
		       ? NT_KIND_FORMULATION
		       : (nt_kind)0;
}

const nt_slot *nt_model_owner_slot(const nt_model *m, int owner)
{
	return owner == NT_OWNER_ATMOSPHERE ? &m->atmosphere
	     : owner == NT_OWNER_AERO	    ? &m->aero
	     : owner == NT_OWNER_POLICY	    ? &m->policy
					    : &m->mass;
}

static int host_parse_quantity(const nt_host *h, const char *text,
			       const char *unit, double *si, const char **rest,
			       nt_err *err)
{
	(void)h;
	if (nt_quantity_parse(text, unit, si, 1, rest, err->msg,
			      sizeof err->msg))
		return NT_EINVAL;
	return 0;
}

static void host_log(const nt_host *h, int level, const char *plugin,
		     const char *fmt, ...)
{
	const nt_model *m = h->ctx;
	int max = !m ? -1
		  : m->log.max_level ? *m->log.max_level
		  : m->verbose	     ? NT_LOG_INFO
				     : NT_LOG_WARN;
	if (!m || !m->log.fn || level > max || level > NT_LOG_INFO)
		return;
	char msg[1024];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	m->log.fn(m->log.user, level < 0 ? 0 : level > 3 ? 3 : level,
		  plugin ? plugin : "plugin", msg);
}

/* A relative path a plugin reads is the config file's neighbour: a
 * config names its tables where it lies, wherever nutate runs from (a
 * config made from text, "<text>", has no directory: the current one). */
static const char *host_read_file(const nt_host *h, const char *path,
				  size_t limit, size_t *len, nt_err *err)
{
	nt_model *m = h->ctx;
	const char *config = m->ini.file, *slash = strrchr(config, '/');
	if (path[0] == '/' || !slash || config[0] == '<')
		return nt_registry_read_file(m->registry, path, limit, len,
					     err);
	size_t n = (size_t)(slash - config) + strlen(path) + 2;
	char *full = malloc(n);
	if (!full) {
		nt_err_set(err, "%s: out of memory", path);
		return NULL;
	}
	snprintf(full, n, "%.*s/%s", (int)(slash - config), config, path);
	const char *text = nt_registry_read_file(m->registry, full, limit, len,
						 err);
	free(full);
	return text;
}

static void host_init(nt_model *m)
{
	m->host = (nt_host){
		.struct_size = sizeof m->host,
		.abi_minor = NT_ABI_MINOR,
		.ctx = m,
		.vehicle = &m->settings.vehicle,
		.planet = &m->settings.planet,
		.get_real = nt_config_get_real,
		.get_vector = nt_config_get_vector,
		.get_int = nt_config_get_int,
		.get_bool = nt_config_get_bool,
		.get_string = nt_config_get_string,
		.count = nt_config_count,
		.get_string_at = nt_config_get_string_at,
		.section = nt_config_section,
		.parse_quantity = host_parse_quantity,
		.log = host_log,
		.get_real_at = nt_config_get_real_at,
		.get_vector_at = nt_config_get_vector_at,
		.get_int_at = nt_config_get_int_at,
		.get_bool_at = nt_config_get_bool_at,
		.read_file = host_read_file,
		.get_plugin = nt_config_child_instance,
		.refuse_key = nt_config_refuse_key,
	};
}

/* name is s, or of the family "PREFIX.*" that s declares. */
int model_section_matches(const char *s, const char *name)
{
	size_t n = strlen(s);
	if (n > 2 && strcmp(s + n - 2, ".*") == 0)
		return strncmp(name, s, n - 1) == 0 && name[n - 1];
	return strcmp(s, name) == 0;
}

static const char *const default_app_sections[] = { "dispersion",
						    "dispersion.*", NULL };

const char *const *model_app_sections(const nt_model *m)
{
	return m->app_sections ? m->app_sections : default_app_sections;
}

/* [atmosphere.KEY] and the like: the section of a plugin another is
 * built on (checked once the plugins are made: used_child_sections). */
int model_child_section(const char *name)
{
	for (size_t i = 0; i < N_PLUGIN_SECTIONS; i++) {
		size_t n = strlen(plugin_sections[i]);
		if (strncmp(name, plugin_sections[i], n) == 0 &&
		    name[n] == '.' && name[n + 1])
			return 1;
	}
	return 0;
}

int nt_model_own_section(const char *name)
{
	if (nt_core_section_index(name) >= 0)
		return 1;
	for (size_t i = 0; i < N_PLUGIN_SECTIONS; i++)
		if (strcmp(plugin_sections[i], name) == 0)
			return 1;
	return model_child_section(name) ||
	       model_section_matches(FORMULATION_PREFIX "*", name);
}

int model_known_section(const nt_model *m, const char *name)
{
	if (nt_model_own_section(name))
		return 1;
	for (const char *const *a = model_app_sections(m); *a; a++)
		if (model_section_matches(*a, name))
			return 1;
	return 0;
}

/* "file:line" of section i, or of the override that named it. */
static void section_where(const nt_ini *ini, size_t i, char *where,
			  size_t len)
{
	const char *s = ini->sections[i];
	snprintf(where, len, "%s", ini->file);
	if (ini->section_lines[i]) {
		snprintf(where, len, "%s:%d", nt_ini_section_file(ini, s),
			 ini->section_lines[i]);
		return;
	}
	for (size_t k = 0; k < ini->n; k++) /* named only by an override */
		if (strcmp(ini->entries[k].section, s) == 0) {
			nt_config_where(ini, &ini->entries[k], where, len);
			return;
		}
}

static int check_sections(const nt_model *m, nt_err *err)
{
	const nt_ini *ini = &m->ini;
	const char *names[64];
	size_t n = 0;
	for (const nt_core_section *cs = nt_core_sections; cs->name; cs++)
		names[n++] = cs->name;
	for (size_t i = 0; i < N_PLUGIN_SECTIONS; i++)
		names[n++] = plugin_sections[i];
	names[n++] = "formulation.NAME";
	for (const char *const *a = model_app_sections(m); *a && n < 64; a++)
		names[n++] = *a;
	for (size_t i = 0; i < ini->n_sections; i++) {
		const char *s = ini->sections[i];
		if (model_known_section(m, s))
			continue;
		const char *near = nt_suggest(s, names, n);
		char where[300], hint[256];
		section_where(ini, i, where, sizeof where);
		return nt_err_set(err, "%s: unknown section [%s]%s", where, s,
				  nt_did_you_mean(hint, sizeof hint, "; ", '[',
						  near));
	}
	return 0;
}

void model_plugin_key_where(const nt_ini *ini, const char *section,
			    char *where, size_t len)
{
	nt_config_where(ini, nt_ini_get(ini, section, "plugin", 0), where,
			len);
	size_t n = strlen(where);
	snprintf(where + n, len - n, ": [%s]", section);
}

/* A new instance of slot's plugin from cfg into *inst. */
int model_instantiate(nt_model *m, const char *section, const nt_slot *slot,
		       const nt_config *cfg, nt_instance **inst, nt_err *err)
{
	const nt_plugin_desc *d = slot->plugin->desc;
	*inst = NULL;
	err->msg[0] = '\0';
	int rc = d->create(&m->host, cfg, inst, err);
	char where[sizeof err->msg];
	/* the key whose value create() refused (ABI 1.11), else the
	 * section's plugin key */
	int named = nt_config_take_refusal(cfg, where, sizeof where) != NULL;
	if (rc || !*inst) {
		if (!rc)
			nt_err_set(err, "create() returned no instance");
		else
			nt_err_no_message(err, "create", rc);
		if (!named)
			model_plugin_key_where(&m->ini, section, where,
					       sizeof where);
		nt_err_wrap(err, "%s: plugin '%s' (%s) could not be created",
			    where, d->name, slot->plugin->file);
		*inst = NULL;
		return NT_EINVAL;
	}
	(*inst)->desc = d;
	(*inst)->host = &m->host;
	return 0;
}

/* The validated view of a plugin's section, linked to the plugins it is
 * built on. */
int model_slot_config(nt_model *m, const char *section, const nt_slot *slot,
		       nt_config **cfg, nt_err *err)
{
	char owner[128];
	const nt_plugin_desc *d = slot->plugin->desc;
	snprintf(owner, sizeof owner, "plugin '%s'", d->name);
	int rc = nt_config_build(cfg, &m->ini, section, d->params, owner,
				 "plugin", err);
	if (rc == 0)
		nt_config_set_children(*cfg, slot->links, slot->n_children);
	return rc;
}

static void destroy_slot(nt_slot *slot);
static int create_children(nt_model *m, const char *section, nt_slot *slot,
			   int depth, nt_err *err);

/* The plugin of kind `kind` named `name` (where: for messages) in slot,
 * built on its own children, from `section`. */
static int build_slot(nt_model *m, const char *section, nt_kind kind,
		      const char *name, const char *where, int depth,
		      nt_slot *slot, nt_err *err)
{
	if (nt_registry_find(m->registry, name, kind, where, &slot->plugin,
			     err) ||
	    create_children(m, section, slot, depth, err) ||
	    model_slot_config(m, section, slot, &slot->cfg, err))
		return NT_EINVAL;
	return model_instantiate(m, section, slot, slot->cfg, &slot->inst, err);
}

/* A plugin built on failed and its section is not in the config: say
 * so, and name the config's nearest section, if one is near (a
 * misspelt [atmosphere.bse] is otherwise only an unknown section once
 * every plugin is made, and the failure names a section nobody wrote). */
static int no_child_section(const nt_model *m, const char *section,
			    const char *key, const char *child,
			    const char *key_where, nt_err *err)
{
	const char *near = nt_suggest(child, (const char *const *)m->ini.sections,
				      m->ini.n_sections);
	char msg[sizeof err->msg], hint[400] = "";
	snprintf(msg, sizeof msg, "%s", err->msg);
	for (size_t i = 0; near && i < m->ini.n_sections; i++) {
		char where[300];
		if (strcmp(m->ini.sections[i], near) != 0)
			continue;
		section_where(&m->ini, i, where, sizeof where);
		nt_did_you_mean_at(hint, sizeof hint, "; ", '[', near, where);
	}
	char named[400]; /* "F:26: [atmosphere] base", or the -s itself */
	if (strncmp(key_where, "-s ", 3) == 0)
		snprintf(named, sizeof named, "%s", key_where);
	else
		snprintf(named, sizeof named, "%s: [%s] %s", key_where,
			 section, key);
	return nt_err_set(err, "%s; the config has no section [%s] for the "
			  "parameters of the plugin named by %s%s", msg, child,
			  named, hint);
}

/* The NT_P_PLUGIN keys of slot's plugin: each plugin named there created
 * first, from [SECTION.KEY] (ABI 1.4, composition). */
static int create_children(nt_model *m, const char *section, nt_slot *slot,
			   int depth, nt_err *err)
{
	const nt_plugin_desc *d = slot->plugin->desc;
	size_t n = 0;
	for (const nt_param *p = d->params; p && p->key; p++)
		n += p->type == NT_P_PLUGIN;
	if (!n)
		return 0;
	if (strncmp(section, FORMULATION_PREFIX, strlen(FORMULATION_PREFIX)) ==
	    0)
		return nt_err_set(err, "[%s]: plugin '%s' is built on other "
				  "plugins, which a formulation cannot be "
				  "(their sections would name formulations)",
				  section, d->name);
	if (depth >= 4)
		return nt_err_set(err, "[%s]: plugins built on plugins more than "
				  "4 deep", section);
	nt_config *own = NULL; /* the parent's names, before its links */
	char owner[128];
	snprintf(owner, sizeof owner, "plugin '%s'", d->name);
	if (nt_config_build(&own, &m->ini, section, d->params, owner, "plugin",
			    err))
		return NT_EINVAL;
	slot->children = calloc(n, sizeof *slot->children);
	slot->links = calloc(n, sizeof *slot->links);
	int rc = slot->children && slot->links ? 0
		 : nt_err_set(err, "out of memory");
	for (const nt_param *p = d->params; rc == 0 && p && p->key; p++) {
		const char *name = p->type == NT_P_PLUGIN
					   ? nt_config_get_string(own, p->key)
					   : NULL;
		if (!name)
			continue; /* an optional one not given: none */
		char child[160], where[300], named[500];
		snprintf(child, sizeof child, "%s.%s", section, p->key);
		nt_config_where(&m->ini, nt_ini_get(&m->ini, section, p->key, 0),
				where, sizeof where);
		/* a plugin not found is named by its key, as [s] plugin is */
		snprintf(named, sizeof named, "%s: [%s] %s", where, section,
			 p->key);
		size_t k = slot->n_children++;
		rc = build_slot(m, child, (nt_kind)p->count, name, named,
				depth + 1, &slot->children[k], err);
		/* found, but not made: its section may be what is missing */
		if (rc && slot->children[k].plugin &&
		    !nt_ini_has_section(&m->ini, child))
			rc = no_child_section(m, section, p->key, child, where,
					      err);
		slot->links[k] = (nt_config_child){ p->key,
						    slot->children[k].inst };
	}
	nt_config_free(own);
	return rc;
}

/* A key of section that is 'plugin' misspelt, or NULL. */
static const nt_ini_entry *plugin_misspelt(const nt_ini *ini,
					   const char *section)
{
	static const char *const plugin[] = { "plugin" };
	for (size_t i = 0; i < ini->n; i++)
		if (strcmp(ini->entries[i].section, section) == 0 &&
		    nt_suggest(ini->entries[i].key, plugin, 1))
			return &ini->entries[i];
	return NULL;
}

/* Create the plugin named by `plugin` in `section`, of `kind`. */
static int create_slot(nt_model *m, const char *section, nt_kind kind,
		       nt_slot *slot, nt_err *err)
{
	nt_ini_entry *e = nt_ini_get(&m->ini, section, "plugin", 0);
	char where[300];
	const nt_ini_entry *near = e ? NULL
				     : plugin_misspelt(&m->ini, section);
	char hint[64];
	if (near)
		return nt_err_set(err, "%s: [%s] unknown key '%s'%s (the %s "
				  "plugin to use)",
				  nt_config_where(&m->ini, near, where,
						  sizeof where),
				  section, near->key,
				  nt_did_you_mean(hint, sizeof hint, "; ", '\'',
						  "plugin"),
				  nt_kind_name(kind));
	if (!e)
		return nt_err_set(err, "%s: [%s] missing required key 'plugin' "
				  "(the %s plugin to use)",
				  nt_config_section_where(&m->ini, section,
							  where, sizeof where),
				  section, nt_kind_name(kind));
	model_plugin_key_where(&m->ini, section, where, sizeof where);
	return build_slot(m, section, kind, e->value, where, 0, slot, err);
}

/* The plugin, then the ones it is built on (they outlive it). */
static void destroy_slot(nt_slot *slot)
{
	if (slot->inst)
		slot->plugin->desc->destroy(slot->inst);
	nt_config_free(slot->cfg);
	for (size_t i = 0; i < slot->n_children; i++)
		destroy_slot(&slot->children[i]);
	free(slot->children);
	free(slot->links);
	*slot = (nt_slot){ 0 };
}

static int create_formulations(nt_model *m, nt_err *err)
{
	const size_t plen = strlen(FORMULATION_PREFIX);
	m->forms = calloc(m->ini.n_sections + 1, sizeof *m->forms);
	if (!m->forms)
		return nt_err_set(err, "out of memory");
	for (size_t i = 0; i < m->ini.n_sections; i++) {
		const char *s = m->ini.sections[i];
		if (strncmp(s, FORMULATION_PREFIX, plen) != 0)
			continue;
		nt_formulation_slot *f = &m->forms[m->n_forms];
		if (strlen(s + plen) >= sizeof f->name)
			return nt_err_set(err, "%s: [%s]: name too long",
					  m->ini.file, s);
		strcpy(f->name, s + plen);
		m->n_forms++;
		if (create_slot(m, s, NT_KIND_FORMULATION, &f->slot, err))
			return NT_EINVAL;
		f->ops = f->slot.plugin->desc->ops;
		f->keeps = NT_FORMULATION_HAS_KEEP(f->ops);
		f->dim = f->ops->dimension(f->slot.inst);
		if (f->dim < 13 || f->dim > 64)
			return nt_err_set(err, "[%s]: formulation '%s' has %zu "
					  "states (13 to 64 supported)", s,
					  f->slot.plugin->desc->name, f->dim);
	}
	if (m->n_forms == 0)
		return nt_err_set(err, "%s: no [formulation.NAME] section: "
				  "name at least one formulation instance",
				  m->ini.file);
	return 0;
}

int nt_model_find_formulation(const nt_model *m, const char *name)
{
	for (size_t i = 0; i < m->n_forms; i++)
		if (strcmp(m->forms[i].name, name) == 0)
			return (int)i;
	return -1;
}

/* The [policy] entry whose value names formulation `name` (the policy
 * reads its names from its keys: `formulation = X`, a band's line), or
 * NULL. */
static const nt_ini_entry *policy_entry_naming(const nt_ini *ini,
					       const char *name)
{
	size_t n = strlen(name);
	for (size_t i = 0; i < ini->n; i++) {
		const nt_ini_entry *e = &ini->entries[i];
		const char *at = strcmp(e->section, "policy") == 0
					 ? strstr(e->value, name) : NULL;
		for (; at; at = strstr(at + 1, name)) /* a whole word */
			if ((at == e->value || strchr(" \t,", at[-1])) &&
			    strchr(" \t,", at[n]))
				return e;
	}
	return NULL;
}

void nt_model_no_formulation(const nt_model *m, const char *name,
			     char *buf, size_t len)
{
	const char *names[64] = { NULL };
	size_t n = 0;
	for (size_t k = 0; k < m->n_forms && n < 64; k++)
		names[n++] = m->forms[k].name;
	const char *near = nt_suggest(name, names, n);
	size_t at = (size_t)snprintf(buf, len, "there is no [formulation.%s] "
				     "section", name);
	if (near && at < len)
		nt_did_you_mean(buf + at, len - at, "; ", '\'', near);
	for (size_t k = 0; !near && k < n && at < len; k++) {
		const char *sep = k == 0 ? ": the config has "
				  : k + 1 == n ? " and " : ", ";
		at += (size_t)snprintf(buf + at, len - at, "%s[formulation.%s]",
				       sep, names[k]);
	}
}

int model_check_policy_names(nt_model *m, nt_err *err)
{
	const nt_policy_ops *ops = m->policy.plugin->desc->ops;
	for (size_t i = 0; i < 256; i++) {
		const char *name = ops->formulation_name(m->policy.inst, i);
		if (!name)
			return 0;
		if (nt_model_find_formulation(m, name) >= 0)
			continue;
		char where[512], why[512];
		nt_config_where(&m->ini, policy_entry_naming(&m->ini, name),
				where, sizeof where);
		nt_model_no_formulation(m, name, why, sizeof why);
		return nt_err_set(err, "%s: [policy] names formulation '%s', "
				  "but %s", where, name, why);
	}
	return nt_err_set(err, "[policy]: too many formulation names");
}

/* A splitting integrator flies only formulations with the ABI 1.1 free
 * flow and kick: refuse the others here, before any run. */
int model_check_splitting(nt_model *m, nt_err *err)
{
	const nt_policy_ops *ops = m->policy.plugin->desc->ops;
	for (size_t i = 0; i < 256; i++) {
		const char *name = ops->formulation_name(m->policy.inst, i);
		int k = name ? nt_model_find_formulation(m, name) : -1;
		if (k < 0)
			return 0;
		const nt_formulation_slot *f = &m->forms[k];
		if (nt_split_check(m->settings.integrator, f->name,
				   f->slot.plugin->desc->name, f->ops, err)) {
			char where[600];
			nt_config_key_where(
				m->core_cfg[nt_core_section_index("simulation")],
				"integrator", where, sizeof where);
			nt_err_wrap(err, "%s: [simulation] integrator = %s",
				    where, m->settings.integrator->name);
			return NT_EINVAL;
		}
	}
	return 0;
}

/* What is wrong with a guard, or NULL.  Its name becomes an event's
 * name: an [event.NAME] section of the summary and a trajectory cell. */
static const char *guard_problem(const nt_guard *g, char *buf, size_t len)
{
	if (g->quantity < NT_Q_TIME || g->quantity > NT_Q_HEAT_LOAD)
		return snprintf(buf, len, "has unknown quantity %d (expected an "
				"NT_Q_* of nutate/plugin.h)", (int)g->quantity),
		       buf;
	if (!isfinite(g->threshold))
		return snprintf(buf, len, "has a non-finite threshold (%g)",
				g->threshold),
		       buf;
	if (!g->name)
		return "has no name (its nt_guard.name is NULL): name it after "
		       "what it marks, e.g. \"turbulence\"";
	size_t n = strlen(g->name);
	if (n == 0)
		return "has an empty name";
	if (n > NT_GUARD_NAME_MAX)
		return snprintf(buf, len, "has a name of %zu characters "
				"('%.32s...'); at most %d, so that its "
				"[event.NAME.N] section stays within inih's 49",
				n, g->name, NT_GUARD_NAME_MAX),
		       buf;
	char why[120];
	if (nt_name_problem(g->name, NULL, why, sizeof why))
		return snprintf(buf, len, "has a name that would not stay one "
				"section name or CSV cell: %s", why),
		       buf;
	return NULL;
}

/* The guards slot's instance declares, into set (freed first). */
static int collect_guards_into(const nt_slot *slot, nt_guard_set *set,
			       nt_err *err)
{
	const nt_plugin_desc *d = slot->plugin->desc;
	free(set->guards);
	*set = (nt_guard_set){ 0 };
	if (!d->guards)
		return 0;
	nt_guard buf[MAX_GUARDS];
	size_t n = d->guards(slot->inst, buf, MAX_GUARDS);
	if (n > MAX_GUARDS)
		return nt_err_set(err, "plugin '%s' declares %zu guards (at most "
				  "%d)", d->name, n, MAX_GUARDS);
	set->guards = calloc(n + 1, sizeof *set->guards);
	if (!set->guards)
		return nt_err_set(err, "out of memory");
	for (size_t i = 0; i < n; i++) {
		char why[200];
		const char *bad = guard_problem(&buf[i], why, sizeof why);
		if (bad)
			return nt_err_set(err, "plugin '%s': guard %zu of %zu %s",
					  d->name, i + 1, n, bad);
		if (buf[i].quantity == NT_Q_HEAT_LOAD &&
		    nt_desc_needs_minor(d, 6, "a guard on the heat load "
					"(NT_Q_HEAT_LOAD)", err))
			return NT_EINVAL;
		set->guards[i] = buf[i];
	}
	set->n = n;
	return 0;
}

int model_collect_guards(nt_model *m, int owner, const nt_slot *slot,
			  nt_err *err)
{
	if (collect_guards_into(slot, &m->guards[owner], err) == 0)
		return 0;
	char where[300];
	model_plugin_key_where(&m->ini, plugin_sections[owner], where,
			       sizeof where);
	nt_err_wrap(err, "%s", where);
	return NT_EINVAL;
}

static int read_config(nt_model *m, const nt_model_options *opt, nt_err *err)
{
	if (opt->ini) {
		if (nt_ini_copy(&m->ini, opt->ini, err))
			return NT_EINVAL;
	} else if (nt_ini_read(&m->ini, opt->config_path, opt->config_text,
			       err))
		return NT_EINVAL;
	for (size_t i = 0; i < opt->n_overrides; i++)
		if (nt_ini_override(&m->ini, opt->overrides[i], err))
			return NT_EINVAL;
	if (opt->output_dir &&
	    nt_ini_set(&m->ini, "output", "directory", opt->output_dir, err))
		return NT_EINVAL;
	if (check_sections(m, err))
		return NT_EINVAL;
	return nt_settings_read_keep(&m->settings, &m->ini, m->core_cfg, err);
}

static int open_registry(nt_model *m, const nt_model_options *opt,
			 nt_err *err)
{
	if (opt->registry) {
		m->registry = opt->registry;
		return 0;
	}
	m->registry = &m->own_registry;
	m->owns_registry = 1;
	return nt_registry_init(m->registry, err);
}

/* Every plugin, in the order they depend on each other, and the checks
 * across them. */
/* Whether section is that of slot or of a plugin it is built on. */
static int slot_has_section(const nt_slot *slot, const char *section)
{
	if (slot->cfg && strcmp(nt_config_section(slot->cfg), section) == 0)
		return 1;
	for (size_t i = 0; i < slot->n_children; i++)
		if (slot_has_section(&slot->children[i], section))
			return 1;
	return 0;
}

/* Every [atmosphere.KEY]-like section belongs to a plugin built on by
 * another: else it is an unknown section, named with its place. */
static int used_child_sections(const nt_model *m, nt_err *err)
{
	for (size_t i = 0; i < m->ini.n_sections; i++) {
		const char *s = m->ini.sections[i];
		if (!model_child_section(s))
			continue;
		int used = 0;
		for (int o = 0; o < NT_OWNERS && !used; o++)
			used = slot_has_section(nt_model_owner_slot(m, o), s);
		char where[300];
		section_where(&m->ini, i, where, sizeof where);
		if (!used)
			return nt_err_set(err, "%s: unknown section [%s]: no "
					  "plugin parameter of this config names "
					  "a plugin with these parameters",
					  where, s);
	}
	return 0;
}

static int create_plugins(nt_model *m, nt_err *err)
{
	int rc = create_slot(m, "atmosphere", NT_KIND_ATMOSPHERE,
			     &m->atmosphere, err);
	if (rc == 0)
		rc = create_slot(m, "aero", NT_KIND_AERO, &m->aero, err);
	if (rc == 0)
		rc = create_formulations(m, err);
	if (rc == 0)
		rc = create_slot(m, "policy", NT_KIND_POLICY, &m->policy, err);
	if (rc == 0 && nt_ini_has_section(&m->ini, "mass"))
		rc = create_slot(m, "mass", NT_KIND_MASS, &m->mass, err);
	if (rc == 0)
		rc = used_child_sections(m, err);
	if (rc == 0)
		rc = model_check_policy_names(m, err);
	if (rc == 0)
		rc = model_check_splitting(m, err);
	for (int o = 0; rc == 0 && o < NT_OWNERS; o++) {
		const nt_slot *slot = nt_model_owner_slot(m, o);
		if (slot->plugin) /* [mass] is optional */
			rc = model_collect_guards(m, o, slot, err);
	}
	if (rc == 0)
		rc = nt_simulate_check(m, err);
	return rc;
}

int nt_model_load(nt_model *m, const nt_model_options *opt, nt_err *err)
{
	*m = (nt_model){ .verbose = opt->verbose, .log = opt->log,
			 .app_sections = opt->app_sections };
	host_init(m);
	int rc = open_registry(m, opt, err);
	if (rc == 0)
		rc = read_config(m, opt, err);
	if (rc == 0)
		rc = create_plugins(m, err);
	if (rc)
		nt_model_free(m);
	return rc ? NT_EINVAL : 0;
}

size_t model_slot_count(const nt_model *m)
{
	return m->n_forms + 3 + (m->mass.plugin != NULL);
}

void nt_model_free(nt_model *m)
{
	destroy_slot(&m->mass);
	destroy_slot(&m->policy);
	for (size_t i = 0; m->forms && i < m->n_forms; i++)
		destroy_slot(&m->forms[i].slot);
	destroy_slot(&m->aero);
	destroy_slot(&m->atmosphere);
	for (int i = 0; i < NT_OWNERS; i++)
		free(m->guards[i].guards);
	for (int i = 0; i < NT_CORE_SECTIONS; i++)
		nt_config_free(m->core_cfg[i]);
	free(m->forms);
	if (m->owns_registry)
		nt_registry_close(m->registry);
	nt_ini_free(&m->ini);
	*m = (nt_model){ 0 };
}

