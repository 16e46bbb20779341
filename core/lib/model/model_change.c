/* model_change.c - changing a built model (nutate_model_set and the
 * numbers set between flights): the sections read again, and the plugins
 * the change reaches created again before the old ones go. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "model.h"
#include "model_internal.h"
#include "simulation.h"
#include "suggest.h"
#include "units.h"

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
	for (int o = 0; o < NT_OWNERS; o++) {
		if (strcmp(section, nt_owner_section(o)) != 0)
			continue;
		/* m is the caller's to change: its slot too */
		nt_slot *slot = (nt_slot *)nt_model_owner_slot(m, o);
		if (!slot->plugin) /* [mass] is optional */
			return NULL;
		*owner = o;
		return slot;
	}
	const size_t plen = strlen(FORMULATION_PREFIX);
	if (strncmp(section, FORMULATION_PREFIX, plen) != 0)
		return NULL;
	int k = nt_model_find_formulation(m, section + plen);
	return k < 0 ? NULL : &m->forms[k].slot;
}

/* Slots in creation order: atmosphere, aero, formulations, policy, and
 * mass when the model has one (model_slot_count). */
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
	if (i == 3 + m->n_forms && m->mass.plugin)
		return *owner = NT_OWNER_MASS, &m->mass;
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
		rc = model_check_policy_names(m, err);
	if (rc == 0 && names)
		rc = model_check_splitting(m, err);
	for (size_t i = 0; rc == 0 && i < n; i++) {
		nt_slot *slot = slot_at(m, i, &owner);
		if (fresh[i] && owner >= 0)
			rc = model_collect_guards(m, owner, slot, err);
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

/* A plugin another is built on is made once with the model: one that
 * may keep what changed of the vehicle or the planet cannot follow. */
static const nt_slot *stale_child(const nt_slot *slot, uint32_t spared)
{
	for (size_t i = 0; i < slot->n_children; i++) {
		const nt_slot *c = &slot->children[i];
		if (!(NT_PLUGIN_FLAGS(c->plugin->desc) & spared))
			return c;
		const nt_slot *deeper = stale_child(c, spared);
		if (deeper)
			return deeper;
	}
	return NULL;
}

/* Re-create the plugin of `only` (with cfg), or (only NULL, each with
 * its own view) every plugin that may keep what changed of the vehicle or
 * the planet: all but those promising one of the flags `spared`. */
static int recreate(nt_model *m, const nt_slot *only, const nt_config *cfg,
		    uint32_t spared, nt_err *err)
{
	int owner;
	for (size_t i = 0; !only && i < model_slot_count(m); i++) {
		const nt_slot *c = stale_child(slot_at(m, i, &owner), spared);
		if (c)
			return nt_err_set(err, "[%s]: plugin '%s' is built on, "
					  "and may keep what changed of the "
					  "vehicle or the planet: build the "
					  "model afresh for this change",
					  nt_config_section(c->cfg),
					  c->plugin->desc->name);
	}
	size_t n = model_slot_count(m), made = 0;
	nt_instance *few[16] = { 0 }; /* a model's slots, mostly */
	nt_instance **fresh = n <= 16 ? few : calloc(n, sizeof *fresh);
	if (!fresh)
		return nt_err_set(err, "out of memory");
	int rc = 0;
	for (size_t i = 0; rc == 0 && i < n; i++) {
		nt_slot *slot = slot_at(m, i, &owner);
		if ((only && slot != only) ||
		    (!only && (NT_PLUGIN_FLAGS(slot->plugin->desc) & spared)))
			continue;
		const nt_config *c = only ? cfg : slot->cfg;
		rc = model_instantiate(m, nt_config_section(c), slot, c, &fresh[i],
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
		rc = model_check_splitting(m, err);
	if (rc == 0 && !host && !m->checks_deferred)
		rc = nt_simulate_check(m, err); /* recreate() ran it */
	if (rc)
		m->settings = old;
	return rc;
}

static int is_app_section(const nt_model *m, const char *section)
{
	for (const char *const *a = model_app_sections(m); *a; a++)
		if (model_section_matches(*a, section))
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
			 : model_slot_config(m, section, slot, &cfg, err);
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
	for (size_t i = 0; i < model_slot_count(m); i++)
		nt_config_relink(slot_at(m, i, &owner)->cfg);
}

/* A text of the INI changed before the model is rebuilt from it. */
typedef struct text_change {
	nt_ini_entry *e; /* the entry changed, or NULL: one was added */
	char *old;       /* its text */
	int line;
	char *file;      /* and where it was written (nt_ini_entry) */
	int had_section;
} text_change;

/* Put `value` (malloc'ed; taken) as the one text of section.key;
 * undo_text() puts back what was there, keep_text() frees it. */
static int change_text(nt_model *m, const char *section, const char *key,
		       char *value, text_change *tc, nt_err *err)
{
	nt_ini_entry *e = nt_ini_get(&m->ini, section, key, 0);
	*tc = (text_change){ e, e ? e->value : NULL, e ? e->line : 0,
			     e ? e->file : NULL,
			     nt_ini_has_section(&m->ini, section) };
	if (e) {
		e->value = value; /* the old text stays alive until success */
		e->line = 0;
		e->file = NULL;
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
		tc->e->file = tc->file;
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
	free(tc->file);
	relink_views(m);
}

/* A section no slot has: that of a plugin built on (made once with the
 * model), one a config may have but the model's has not, or no section
 * of any config ([initial.speed], a key taken for a section), as the
 * config reader calls it. */
static int no_such_section(const nt_model *m, const char *where,
			   const char *section, nt_err *err)
{
	if (model_child_section(section))
		return nt_err_set(err, "%s: [%s] is the section of a plugin "
				  "another is built on, made once with the "
				  "model: set it in the document and build a "
				  "new model", where, section);
	/* the nearest of the sections the model's document has */
	const char *near = nt_suggest(section,
				      (const char *const *)m->ini.sections,
				      m->ini.n_sections);
	char hint[256];
	return nt_err_set(err, "%s: %s [%s]%s", where,
			  model_known_section(m, section) ?
				  "the model has no section" :
				  "unknown section",
			  section,
			  nt_did_you_mean(hint, sizeof hint, "; ", '[', near));
}

int nt_model_set(nt_model *m, const char *section, const char *key,
		 const char *value, nt_err *err)
{
	int owner, core = nt_core_section_index(section);
	nt_slot *slot = core < 0 ? nt_model_find_slot(m, section, &owner) : NULL;
	if (core < 0 && !slot && is_app_section(m, section))
		return nt_ini_set(&m->ini, section, key, value, err);
	if (core < 0 && !slot) {
		char where[1024];
		snprintf(where, sizeof where, "-s %s.%s=%s", section, key,
			 value);
		return no_such_section(m, where, section, err);
	}
	for (const nt_param *p = slot ? slot->plugin->desc->params : NULL;
	     p && p->key; p++)
		if (p->type == NT_P_PLUGIN && strcmp(p->key, key) == 0)
			return nt_err_set(err, "-s %s.%s=%s: [%s] %s: the plugin "
					  "it is built on makes another model: "
					  "set it in the document and build a new "
					  "model", section, key, value, section,
					  key);
	if (slot && strcmp(key, "plugin") == 0)
		return nt_err_set(err, "-s %s.plugin=%s: [%s] plugin: another "
				  "plugin makes another model: set it in the "
				  "document and build a new model", section,
				  value, section);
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
	char buf[NT_SI_TEXT_MAX];
	nt_si_text(p, v, buf, sizeof buf);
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
		if (key) /* the text replaced, and where it was written */
			free(tc.old), free(tc.file);
	}
	nt_config_clear_stale(cfg);
	return 0;
}

int nt_model_sync_doc(nt_model *m, nt_err *err)
{
	int rc = 0, owner;
	for (int i = 0; rc == 0 && i < NT_CORE_SECTIONS; i++)
		rc = sync_view(m, m->core_cfg[i], err);
	for (size_t i = 0; rc == 0 && i < model_slot_count(m); i++)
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
	if (core < 0 && !slot && is_app_section(m, section))
		return nt_err_set(err, "[%s] %s: the section is the "
				  "application's (nutate_context_declare), kept "
				  "as its text: set it with nutate_model_set",
				  section, key);
	if (core < 0 && !slot)
		return no_such_section(m, m->ini.file, section, err);
	if (slot && strcmp(key, "plugin") == 0) /* no parameter of its own */
		return nt_err_set(err, "[%s] plugin: another plugin makes "
				  "another model: set it in the document and "
				  "build a new model", section);
	nt_config *cfg = core >= 0 ? m->core_cfg[core] : slot->cfg;
	nt_real_undo undo;
	if (nt_config_set_real(cfg, key, component, si, &undo, err))
		return NT_EINVAL;
	/* The document learns the number when it is next read or rebuilt
	 * from (nt_model_sync_doc): no text made between two flights. */
	int rc = nt_model_apply(m, core, slot, err);
	if (rc) /* the old number, its text still the document's */
		nt_config_undo_real(cfg, &undo);
	return rc;
}
