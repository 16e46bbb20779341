/* model.c - building a run from a config: sections, plugins, guards. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "model.h"
#include "splitting.h"
#include "units.h"

#define FORMULATION_PREFIX "formulation."
#define MAX_GUARDS 64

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
	static const char *const names[] = { "error", "warning", "info",
					     "debug" };
	if (level > NT_LOG_WARN && !(m && m->verbose && level == NT_LOG_INFO))
		return;
	va_list ap;
	va_start(ap, fmt);
	fprintf(stderr, "nutate: %s: %s: ", plugin ? plugin : "plugin",
		names[level < 0 ? 0 : level > 3 ? 3 : level]);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
	va_end(ap);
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
	};
}

static int known_section(const char *name)
{
	for (const nt_core_section *cs = nt_core_sections; cs->name; cs++)
		if (strcmp(cs->name, name) == 0)
			return 1;
	for (size_t i = 0; i < 3; i++)
		if (strcmp(plugin_sections[i], name) == 0)
			return 1;
	/* [dispersion], [dispersion.NAME]: read by `nutate mc` (dispersion.c) */
	if (strncmp(name, "dispersion", 10) == 0 &&
	    (name[10] == '\0' || (name[10] == '.' && name[11])))
		return 1;
	return strncmp(name, FORMULATION_PREFIX, strlen(FORMULATION_PREFIX)) ==
		       0 &&
	       name[strlen(FORMULATION_PREFIX)];
}

static int check_sections(const nt_ini *ini, nt_err *err)
{
	const char *names[16];
	size_t n = 0;
	for (const nt_core_section *cs = nt_core_sections; cs->name; cs++)
		names[n++] = cs->name;
	for (size_t i = 0; i < 3; i++)
		names[n++] = plugin_sections[i];
	names[n++] = "formulation.NAME";
	names[n++] = "dispersion";
	for (size_t i = 0; i < ini->n_sections; i++) {
		const char *s = ini->sections[i];
		if (known_section(s))
			continue;
		const char *near = nt_suggest(s, names, n);
		char where[300];
		if (ini->section_lines[i])
			snprintf(where, sizeof where, "%s:%d", ini->file,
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

/* Create the plugin named by `plugin` in `section`, of `kind`. */
static int create_slot(nt_model *m, const char *section, nt_kind kind,
		       nt_slot *slot, nt_err *err)
{
	nt_ini_entry *e = nt_ini_get(&m->ini, section, "plugin", 0);
	char where[300], owner[128];
	if (!e)
		return nt_err_set(err, "%s: [%s] missing required key 'plugin' "
				  "(the %s plugin to use; 'nutate plugins' "
				  "lists them)", m->ini.file, section,
				  nt_kind_name(kind));
	nt_config_where(&m->ini, e, where, sizeof where);
	size_t len = strlen(where);
	snprintf(where + len, sizeof where - len, ": [%s]", section);
	if (nt_registry_find(&m->registry, e->value, kind, where,
			     &slot->plugin, err))
		return NT_EINVAL;
	const nt_plugin_desc *d = slot->plugin->desc;
	snprintf(owner, sizeof owner, "plugin '%s'", d->name);
	if (nt_config_build(&slot->cfg, &m->ini, section, d->params, owner,
			    "plugin", err))
		return NT_EINVAL;
	int rc = d->create(&m->host, slot->cfg, &slot->inst, err);
	if (rc || !slot->inst) {
		if (!rc)
			nt_err_set(err, "create() returned no instance");
		nt_err_wrap(err, "%s: plugin '%s' (%s) could not be created",
			    where, d->name, slot->plugin->file);
		slot->inst = NULL;
		return NT_EINVAL;
	}
	slot->inst->desc = d;
	slot->inst->host = &m->host;
	return 0;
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

static int collect_guards(nt_model *m, int owner, const nt_slot *slot,
			  nt_err *err)
{
	const nt_plugin_desc *d = slot->plugin->desc;
	nt_guard_set *set = &m->guards[owner];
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
		if (buf[i].quantity < NT_Q_TIME || buf[i].quantity > NT_Q_MACH ||
		    !isfinite(buf[i].threshold) || !buf[i].name)
			return nt_err_set(err, "plugin '%s': guard %zu is "
					  "invalid (quantity %d)", d->name, i,
					  (int)buf[i].quantity);
		set->guards[i] = buf[i];
	}
	set->n = n;
	return 0;
}

static int read_config(nt_model *m, const nt_model_options *opt, nt_err *err)
{
	if (nt_ini_read(&m->ini, opt->config_path, opt->config_text, err))
		return NT_EINVAL;
	for (size_t i = 0; i < opt->n_overrides; i++)
		if (nt_ini_override(&m->ini, opt->overrides[i], err))
			return NT_EINVAL;
	if (opt->output_dir) {
		char o[600];
		snprintf(o, sizeof o, "output.directory=%s", opt->output_dir);
		if (nt_ini_override(&m->ini, o, err))
			return NT_EINVAL;
	}
	if (check_sections(&m->ini, err))
		return NT_EINVAL;
	return nt_settings_read(&m->settings, &m->ini, err);
}

int nt_model_load(nt_model *m, const nt_model_options *opt, nt_err *err)
{
	*m = (nt_model){ .verbose = opt->verbose };
	host_init(m);
	int rc = nt_registry_init(&m->registry, err);
	if (rc == 0)
		rc = read_config(m, opt, err);
	if (rc == 0)
		rc = create_slot(m, "atmosphere", NT_KIND_ATMOSPHERE,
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
	free(m->forms);
	nt_registry_close(&m->registry);
	nt_ini_free(&m->ini);
	*m = (nt_model){ 0 };
}
