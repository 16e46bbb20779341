/* model.c - building a run from a config: sections, plugins, guards. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "model.h"
#include "simulation.h"
#include "splitting.h"
#include "units.h"

#define FORMULATION_PREFIX "formulation."
#define MAX_GUARDS 64
/* "[event." + name + ".NN]" of the summary within inih's 49 characters */
#define NT_GUARD_NAME_MAX 40

static const char *const plugin_sections[] = { "atmosphere", "aero",
					       "policy" };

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
	};
}

/* name is s, or of the family "PREFIX.*" that s declares. */
static int section_matches(const char *s, const char *name)
{
	size_t n = strlen(s);
	if (n > 2 && strcmp(s + n - 2, ".*") == 0)
		return strncmp(name, s, n - 1) == 0 && name[n - 1];
	return strcmp(s, name) == 0;
}

static const char *const default_app_sections[] = { "dispersion",
						    "dispersion.*", NULL };

static const char *const *app_sections(const nt_model *m)
{
	return m->app_sections ? m->app_sections : default_app_sections;
}

static int known_section(const nt_model *m, const char *name)
{
	if (nt_core_section_index(name) >= 0)
		return 1;
	for (size_t i = 0; i < 3; i++)
		if (strcmp(plugin_sections[i], name) == 0)
			return 1;
	for (const char *const *a = app_sections(m); *a; a++)
		if (section_matches(*a, name))
			return 1;
	return section_matches(FORMULATION_PREFIX "*", name);
}

static int check_sections(const nt_model *m, nt_err *err)
{
	const nt_ini *ini = &m->ini;
	const char *names[64];
	size_t n = 0;
	for (const nt_core_section *cs = nt_core_sections; cs->name; cs++)
		names[n++] = cs->name;
	for (size_t i = 0; i < 3; i++)
		names[n++] = plugin_sections[i];
	names[n++] = "formulation.NAME";
	for (const char *const *a = app_sections(m); *a && n < 64; a++)
		names[n++] = *a;
	for (size_t i = 0; i < ini->n_sections; i++) {
		const char *s = ini->sections[i];
		if (known_section(m, s))
			continue;
		const char *near = nt_suggest(s, names, n);
		char where[300];
		if (ini->section_lines[i])
			snprintf(where, sizeof where, "%s:%d",
				 nt_ini_section_file(ini, s),
				 ini->section_lines[i]);
		else /* named only by an override: show it */
			for (size_t k = 0; k < ini->n; k++)
				if (strcmp(ini->entries[k].section, s) == 0) {
					nt_config_where(ini, &ini->entries[k],
							where, sizeof where);
					break;
				}
		return nt_err_set(err, "%s: unknown section [%s]%s%s%s", where,
				  s, near ? "; did you mean [" : "",
				  near ? near : "", near ? "]?" : "");
	}
	return 0;
}

/* "file:line: [section]" of section's plugin key, for messages. */
static void slot_where(const nt_model *m, const char *section, char *where,
		       size_t len)
{
	nt_config_where(&m->ini, nt_ini_get(&m->ini, section, "plugin", 0),
			where, len);
	size_t n = strlen(where);
	snprintf(where + n, len - n, ": [%s]", section);
}

static const char *status_name(int rc)
{
	switch (rc) {
	case NT_RETRY: return "NT_RETRY";
	case NT_REENTER: return "NT_REENTER";
	case NT_EINVAL: return "NT_EINVAL";
	case NT_ENOMEM: return "NT_ENOMEM";
	case NT_ERANGE: return "NT_ERANGE";
	case NT_EFAIL: return "NT_EFAIL";
	case NT_ESINGULAR: return "NT_ESINGULAR";
	}
	return "an unknown status";
}

/* A new instance of slot's plugin from cfg into *inst. */
static int instantiate(nt_model *m, const char *section, const nt_slot *slot,
		       const nt_config *cfg, nt_instance **inst, nt_err *err)
{
	const nt_plugin_desc *d = slot->plugin->desc;
	*inst = NULL;
	err->msg[0] = '\0';
	int rc = d->create(&m->host, cfg, inst, err);
	err->msg[sizeof err->msg - 1] = '\0'; /* whatever the plugin did */
	if (rc || !*inst) {
		char where[300];
		if (!rc)
			nt_err_set(err, "create() returned no instance");
		else if (!err->msg[0])
			nt_err_set(err, "create() failed with status %d (%s) "
				   "and no message (the plugin did not fill "
				   "err->msg)", rc, status_name(rc));
		slot_where(m, section, where, sizeof where);
		nt_err_wrap(err, "%s: plugin '%s' (%s) could not be created",
			    where, d->name, slot->plugin->file);
		*inst = NULL;
		return NT_EINVAL;
	}
	(*inst)->desc = d;
	(*inst)->host = &m->host;
	return 0;
}

/* The validated view of a plugin's section. */
static int slot_config(nt_model *m, const char *section, const nt_slot *slot,
		       nt_config **cfg, nt_err *err)
{
	char owner[128];
	const nt_plugin_desc *d = slot->plugin->desc;
	snprintf(owner, sizeof owner, "plugin '%s'", d->name);
	return nt_config_build(cfg, &m->ini, section, d->params, owner,
			       "plugin", err);
}

/* Create the plugin named by `plugin` in `section`, of `kind`. */
static int create_slot(nt_model *m, const char *section, nt_kind kind,
		       nt_slot *slot, nt_err *err)
{
	nt_ini_entry *e = nt_ini_get(&m->ini, section, "plugin", 0);
	char where[300];
	if (!e)
		return nt_err_set(err, "%s: [%s] missing required key 'plugin' "
				  "(the %s plugin to use; 'nutate plugins' "
				  "lists them)", m->ini.file, section,
				  nt_kind_name(kind));
	slot_where(m, section, where, sizeof where);
	if (nt_registry_find(m->registry, e->value, kind, where,
			     &slot->plugin, err))
		return NT_EINVAL;
	if (slot_config(m, section, slot, &slot->cfg, err))
		return NT_EINVAL;
	return instantiate(m, section, slot, slot->cfg, &slot->inst, err);
}

static void destroy_slot(nt_slot *slot)
{
	if (slot->inst)
		slot->plugin->desc->destroy(slot->inst);
	nt_config_free(slot->cfg);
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

static int check_policy_names(nt_model *m, nt_err *err)
{
	const nt_policy_ops *ops = m->policy.plugin->desc->ops;
	for (size_t i = 0; i < 256; i++) {
		const char *name = ops->formulation_name(m->policy.inst, i);
		if (!name)
			return 0;
		if (nt_model_find_formulation(m, name) >= 0)
			continue;
		const char *names[64];
		size_t n = 0;
		for (size_t k = 0; k < m->n_forms && n < 64; k++)
			names[n++] = m->forms[k].name;
		const char *near = nt_suggest(name, names, n);
		return nt_err_set(err, "%s: [policy] names formulation '%s', "
				  "but there is no [formulation.%s] section%s%s%s",
				  m->ini.file, name, name,
				  near ? "; did you mean '" : "",
				  near ? near : "", near ? "'?" : "");
	}
	return nt_err_set(err, "[policy]: too many formulation names");
}

/* A splitting integrator flies only formulations with the ABI 1.1 free
 * flow and kick: refuse the others here, before any run. */
static int check_splitting(nt_model *m, nt_err *err)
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
			nt_err_wrap(err, "%s: [simulation] integrator = %s",
				    m->ini.file, m->settings.integrator->name);
			return NT_EINVAL;
		}
	}
	return 0;
}

/* Whether printable c may stand in a guard's name (not one of
 * [],;#="\ that would break its section name or CSV cell). */
static int name_char(unsigned char c)
{
	switch (c) {
	case '[': case ']': case ',': case ';': case '#': case '=': case '"':
	case '\\':
		return 0;
	default:
		return 1;
	}
}

/* What is wrong with a guard, or NULL.  Its name becomes an event's
 * name: an [event.NAME] section of the summary and a trajectory cell. */
static const char *guard_problem(const nt_guard *g, char *buf, size_t len)
{
	if (g->quantity < NT_Q_TIME || g->quantity > NT_Q_MACH)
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
	for (const char *p = g->name; *p; p++) {
		unsigned char c = (unsigned char)*p;
		if (c <= ' ' || c == 0x7F || !name_char(c))
			return snprintf(buf, len, "has a name with %s%c%s "
					"(0x%02X): '%s' would not stay one "
					"section name or CSV cell",
					c > ' ' && c != 0x7F ? "'" : "",
					c > ' ' && c != 0x7F ? c : '?',
					c > ' ' && c != 0x7F ? "'" : "", c,
					c >= ' ' && c != 0x7F ? g->name : "?"),
			       buf;
	}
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
		set->guards[i] = buf[i];
	}
	set->n = n;
	return 0;
}

static int collect_guards(nt_model *m, int owner, const nt_slot *slot,
			  nt_err *err)
{
	if (collect_guards_into(slot, &m->guards[owner], err) == 0)
		return 0;
	char where[300];
	slot_where(m, plugin_sections[owner], where, sizeof where);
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
	if (rc == 0)
		rc = check_policy_names(m, err);
	if (rc == 0)
		rc = check_splitting(m, err);
	if (rc == 0)
		rc = collect_guards(m, NT_OWNER_ATMOSPHERE, &m->atmosphere, err);
	if (rc == 0)
		rc = collect_guards(m, NT_OWNER_AERO, &m->aero, err);
	if (rc == 0)
		rc = collect_guards(m, NT_OWNER_POLICY, &m->policy, err);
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

void nt_model_free(nt_model *m)
{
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

/* ---- changing a built model ---------------------------------------------
 * A plugin keeps what create() read, so a changed section re-creates its
 * plugin; [vehicle] and [planet] reach every plugin through the host
 * table, so they re-create every plugin that may keep what changed of
 * them (NT_PLUGIN_NO_HOST_DATA, and NT_PLUGIN_NO_HOST_MASS for a new mass
 * alone, spare the others).  New instances are made before the old ones
 * go, so that a failure leaves the model as it was. */

nt_slot *nt_model_find_slot(nt_model *m, const char *section, int *owner)
{
	*owner = -1;
	if (strcmp(section, "atmosphere") == 0)
		return *owner = NT_OWNER_ATMOSPHERE, &m->atmosphere;
	if (strcmp(section, "aero") == 0)
		return *owner = NT_OWNER_AERO, &m->aero;
	if (strcmp(section, "policy") == 0)
		return *owner = NT_OWNER_POLICY, &m->policy;
	const size_t plen = strlen(FORMULATION_PREFIX);
	if (strncmp(section, FORMULATION_PREFIX, plen) != 0)
		return NULL;
	int k = nt_model_find_formulation(m, section + plen);
	return k < 0 ? NULL : &m->forms[k].slot;
}

/* Slots in creation order: atmosphere, aero, formulations, policy. */
static nt_slot *slot_at(nt_model *m, size_t i, int *owner)
{
	*owner = -1;
	if (i == 0)
		return *owner = NT_OWNER_ATMOSPHERE, &m->atmosphere;
	if (i == 1)
		return *owner = NT_OWNER_AERO, &m->aero;
	if (i < 2 + m->n_forms)
		return &m->forms[i - 2].slot;
	if (i == 2 + m->n_forms)
		return *owner = NT_OWNER_POLICY, &m->policy;
	return NULL;
}

/* What depends on the instances swapped in (fresh[i] non-NULL for
 * slot_at(i), of n): the formulations' dimensions, the policy's names of
 * them, the guards of the plugins that declare them. */
static int check_instances(nt_model *m, nt_instance *const *fresh, size_t n,
			   nt_err *err)
{
	int names = 0, rc = 0, owner;
	for (size_t i = 0; i < n; i++) {
		if (!fresh[i])
			continue;
		slot_at(m, i, &owner);
		names |= owner < 0 || owner == NT_OWNER_POLICY;
	}
	for (size_t i = 0; i < m->n_forms; i++) {
		nt_formulation_slot *f = &m->forms[i];
		if (!fresh[2 + i])
			continue;
		f->dim = f->ops->dimension(f->slot.inst);
		if (f->dim < 13 || f->dim > 64)
			return nt_err_set(err, "[formulation.%s]: formulation "
					  "'%s' has %zu states (13 to 64 "
					  "supported)", f->name,
					  f->slot.plugin->desc->name, f->dim);
	}
	if (names)
		rc = check_policy_names(m, err);
	if (rc == 0 && names)
		rc = check_splitting(m, err);
	for (size_t i = 0; rc == 0 && i < n; i++) {
		nt_slot *slot = slot_at(m, i, &owner);
		if (fresh[i] && owner >= 0)
			rc = collect_guards(m, owner, slot, err);
	}
	if (rc == 0 && !m->checks_deferred)
		rc = nt_simulate_check(m, err);
	return rc;
}

/* The instances of fresh[i] and slot_at(i) (of n) exchanged, for the
 * non-NULL ones. */
static void exchange(nt_model *m, nt_instance **fresh, size_t n, int sign)
{
	int owner;
	for (size_t i = 0; i < n; i++)
		if (fresh[i]) {
			nt_slot *slot = slot_at(m, i, &owner);
			nt_instance *t = slot->inst;
			slot->inst = fresh[i];
			slot->generation += (unsigned)sign;
			fresh[i] = t;
		}
}

/* Swap in the instances fresh[i] for slot_at(i) (NULL: keep); check; on
 * failure swap back.  The instances that lost are destroyed. */
static int swap_instances(nt_model *m, nt_instance **fresh, size_t n,
			  nt_err *err)
{
	exchange(m, fresh, n, 1);
	int rc = check_instances(m, fresh, n, err);
	if (rc) {
		exchange(m, fresh, n, -1);
		nt_err keep = *err;
		check_instances(m, fresh, n, err); /* as it was: cannot fail */
		*err = keep;
	}
	int owner;
	for (size_t i = 0; i < n; i++) {
		nt_slot *slot = slot_at(m, i, &owner);
		if (fresh[i])
			slot->plugin->desc->destroy(fresh[i]);
		fresh[i] = NULL;
	}
	return rc;
}

/* Re-create the plugin of `only` (with cfg), or (only NULL, each with
 * its own view) every plugin that may keep what changed of the vehicle or
 * the planet: all but those promising one of the flags `spared`. */
static int recreate(nt_model *m, const nt_slot *only, const nt_config *cfg,
		    uint32_t spared, nt_err *err)
{
	size_t n = m->n_forms + 3, made = 0;
	nt_instance *few[16] = { 0 }; /* a model's slots, mostly */
	nt_instance **fresh = n <= 16 ? few : calloc(n, sizeof *fresh);
	if (!fresh)
		return nt_err_set(err, "out of memory");
	int rc = 0, owner;
	for (size_t i = 0; rc == 0 && i < n; i++) {
		nt_slot *slot = slot_at(m, i, &owner);
		if ((only && slot != only) ||
		    (!only && (NT_PLUGIN_FLAGS(slot->plugin->desc) & spared)))
			continue;
		const nt_config *c = only ? cfg : slot->cfg;
		rc = instantiate(m, nt_config_section(c), slot, c, &fresh[i],
				 err);
		made++;
	}
	if (rc == 0 && made == 0) /* nothing to swap in: the flight's check */
		rc = m->checks_deferred ? 0 : nt_simulate_check(m, err);
	else if (rc == 0)
		rc = swap_instances(m, fresh, n, err);
	for (size_t i = 0; rc && i < n; i++)
		if (fresh[i])
			slot_at(m, i, &owner)->plugin->desc->destroy(fresh[i]);
	if (fresh != few)
		free(fresh);
	return rc;
}

/* The promises that spare a plugin re-creation after the core's values
 * went from `old` to `now`: keeping nothing of the vehicle and the planet
 * always; keeping nothing of the mass when nothing else changed. */
static uint32_t spared_by(const nt_settings *old, const nt_settings *now)
{
	nt_vehicle v = old->vehicle;
	v.mass = now->vehicle.mass;
	int mass_only = memcmp(&v, &now->vehicle, sizeof v) == 0 &&
			memcmp(&old->planet, &now->planet, sizeof old->planet) ==
				0;
	return NT_PLUGIN_NO_HOST_DATA | (mass_only ? NT_PLUGIN_NO_HOST_MASS : 0);
}

/* Core section `index` read again from cfg. */
static int apply_core(nt_model *m, int index, const nt_config *cfg,
		      nt_err *err)
{
	const char *name = nt_core_sections[index].name;
	nt_settings old = m->settings;
	err->msg[0] = '\0';
	int rc = nt_settings_apply(&m->settings, name, cfg, err);
	nt_config *views[NT_CORE_SECTIONS];
	for (int i = 0; i < NT_CORE_SECTIONS; i++)
		views[i] = i == index ? (nt_config *)cfg : m->core_cfg[i];
	if (rc == 0)
		rc = nt_settings_check(&m->settings, views, err);
	/* what plugins read of the host: [vehicle] and [planet] */
	int host = strcmp(name, "vehicle") == 0 || strcmp(name, "planet") == 0;
	if (rc == 0 && host)
		rc = recreate(m, NULL, NULL, spared_by(&old, &m->settings),
			      err);
	else if (rc == 0 && strcmp(name, "simulation") == 0)
		rc = check_splitting(m, err);
	if (rc == 0 && !host && !m->checks_deferred)
		rc = nt_simulate_check(m, err); /* recreate() ran it */
	if (rc)
		m->settings = old;
	return rc;
}

static int is_app_section(const nt_model *m, const char *section)
{
	for (const char *const *a = app_sections(m); *a; a++)
		if (section_matches(*a, section))
			return 1;
	return 0;
}

/* The section's view rebuilt from the INI, and applied. */
static int rebuild_section(nt_model *m, const char *section, int core,
			   nt_slot *slot, nt_err *err)
{
	nt_config *cfg = NULL;
	int rc = core >= 0
			 ? nt_settings_section_config(&cfg, &m->ini, core, err)
			 : slot_config(m, section, slot, &cfg, err);
	if (rc == 0)
		rc = core >= 0 ? apply_core(m, core, cfg, err)
			       : recreate(m, slot, cfg, 0, err);
	if (rc) {
		nt_config_free(cfg);
		return NT_EINVAL;
	}
	nt_config **keep = core >= 0 ? &m->core_cfg[core] : &slot->cfg;
	nt_config_free(*keep);
	*keep = cfg;
	return 0;
}

/* Every view's texts at the INI's entries again (after one was added or
 * its text replaced). */
static void relink_views(nt_model *m)
{
	for (int i = 0; i < NT_CORE_SECTIONS; i++)
		nt_config_relink(m->core_cfg[i]);
	int owner;
	for (size_t i = 0; i < m->n_forms + 3; i++)
		nt_config_relink(slot_at(m, i, &owner)->cfg);
}

/* A text of the INI changed before the model is rebuilt from it. */
typedef struct text_change {
	nt_ini_entry *e; /* the entry changed, or NULL: one was added */
	char *old;       /* its text */
	int line;
	int had_section;
} text_change;

/* Put `value` (malloc'ed; taken) as the one text of section.key;
 * undo_text() puts back what was there, keep_text() frees it. */
static int change_text(nt_model *m, const char *section, const char *key,
		       char *value, text_change *tc, nt_err *err)
{
	nt_ini_entry *e = nt_ini_get(&m->ini, section, key, 0);
	*tc = (text_change){ e, e ? e->value : NULL, e ? e->line : 0,
			     nt_ini_has_section(&m->ini, section) };
	if (e) {
		e->value = value; /* the old text stays alive until success */
		e->line = 0;
		return 0;
	}
	int rc = nt_ini_add(&m->ini, section, key, value, err);
	free(value);
	return rc ? NT_EINVAL : 0;
}

static void undo_text(nt_model *m, const char *section, const char *key,
		      const text_change *tc)
{
	if (tc->e) {
		free(tc->e->value);
		tc->e->value = tc->old;
		tc->e->line = tc->line;
		return;
	}
	nt_ini_remove(&m->ini, section, key);
	if (!tc->had_section)
		nt_ini_remove(&m->ini, section, NULL);
	relink_views(m);
}

static void keep_text(nt_model *m, const text_change *tc)
{
	free(tc->old);
	relink_views(m);
}

int nt_model_set(nt_model *m, const char *section, const char *key,
		 const char *value, nt_err *err)
{
	int owner, core = nt_core_section_index(section);
	nt_slot *slot = core < 0 ? nt_model_find_slot(m, section, &owner) : NULL;
	if (core < 0 && !slot && is_app_section(m, section))
		return nt_ini_set(&m->ini, section, key, value, err);
	if (core < 0 && !slot)
		return nt_err_set(err, "%s: the model has no section [%s]",
				  m->ini.file, section);
	if (slot && strcmp(key, "plugin") == 0)
		return nt_err_set(err, "[%s] plugin: another plugin makes "
				  "another model: set it in the document and "
				  "build a new model", section);
	if (nt_ini_count(&m->ini, section, key) > 1)
		return nt_err_set(err, "[%s] %s appears several times in %s: "
				  "change the document and build a new model",
				  section, key, m->ini.file);
	/* The section is rebuilt from its text: numbers set before must be
	 * in it. */
	if (nt_model_sync_doc(m, err))
		return NT_EINVAL;
	char *fresh = strdup(value);
	text_change tc;
	if (!fresh)
		return nt_err_set(err, "out of memory");
	if (change_text(m, section, key, fresh, &tc, err))
		return NT_EINVAL;
	int rc = rebuild_section(m, section, core, slot, err);
	if (rc)
		undo_text(m, section, key, &tc);
	else
		keep_text(m, &tc);
	return rc;
}

/* The value of key in c as SI text ("3688.08 m/s", "8 70 64.1 kg*m^2")
 * that reads back as exactly the numbers c holds (malloc'ed). */
static char *si_text(const nt_config *c, const char *key)
{
	const nt_param *p = nt_config_params(c);
	while (p->key && strcmp(p->key, key) != 0)
		p++;
	size_t n = p->type == NT_P_VECTOR ? p->count : 1;
	double v[NT_MAX_VECTOR];
	if (!p->key || (p->type == NT_P_VECTOR
				? nt_config_get_vector(c, key, v, n)
				: nt_config_get_real(c, key, v)))
		return NULL;
	char buf[NT_MAX_VECTOR * 26 + 80], unit[64] = "", msg[256];
	nt_unit u;
	if (nt_unit_parse(p->unit ? p->unit : "", &u, msg, sizeof msg) == 0)
		nt_dim_si_unit(u.dim, unit, sizeof unit);
	size_t len = 0;
	for (size_t i = 0; i < n; i++)
		len += (size_t)snprintf(buf + len, sizeof buf - len, "%s%.17g",
					i ? " " : "", v[i]);
	if (*unit) /* the SI unit: factor 1, so the text reads back exactly */
		snprintf(buf + len, sizeof buf - len, " %s", unit);
	return strdup(buf);
}

/* The numbers set in cfg (of section) written into the INI. */
static int sync_view(nt_model *m, nt_config *cfg, nt_err *err)
{
	for (size_t k = 0; k < nt_config_param_count(cfg); k++) {
		const char *key = nt_config_stale_key(cfg, k);
		char *text = key ? si_text(cfg, key) : NULL;
		text_change tc;
		if (key && (!text || change_text(m, nt_config_section(cfg),
						  key, text, &tc, err)))
			return text ? NT_EINVAL
				    : nt_err_set(err, "out of memory");
		if (key)
			free(tc.old);
	}
	nt_config_clear_stale(cfg);
	return 0;
}

int nt_model_sync_doc(nt_model *m, nt_err *err)
{
	int rc = 0, owner;
	for (int i = 0; rc == 0 && i < NT_CORE_SECTIONS; i++)
		rc = sync_view(m, m->core_cfg[i], err);
	for (size_t i = 0; rc == 0 && i < m->n_forms + 3; i++)
		rc = sync_view(m, slot_at(m, i, &owner)->cfg, err);
	relink_views(m);
	return rc;
}

int nt_model_apply(nt_model *m, int core, nt_slot *slot, nt_err *err)
{
	return core >= 0 ? apply_core(m, core, m->core_cfg[core], err)
			 : recreate(m, slot, slot->cfg, 0, err);
}

int nt_model_set_real(nt_model *m, const char *section, const char *key,
		      size_t component, double si, nt_err *err)
{
	int owner, core = nt_core_section_index(section);
	nt_slot *slot = core < 0 ? nt_model_find_slot(m, section, &owner) : NULL;
	if (core < 0 && !slot)
		return nt_err_set(err, "%s: the model has no section [%s] with "
				  "numbers to set", m->ini.file, section);
	nt_config *cfg = core >= 0 ? m->core_cfg[core] : slot->cfg;
	double old;
	if (nt_config_set_real(cfg, key, component, si, &old, err))
		return NT_EINVAL;
	/* The document learns the number when it is next read or rebuilt
	 * from (nt_model_sync_doc): no text made between two flights. */
	int rc = nt_model_apply(m, core, slot, err);
	if (rc) {
		nt_err ignore = { 0 };
		nt_config_set_real(cfg, key, component, old, NULL, &ignore);
	}
	return rc;
}
