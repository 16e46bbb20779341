/* mc_support.c - what an application that flies one model many times
 * with values changed between flights needs of it (nutate.h): several
 * numbers set at once, the context the model was built in, and the state
 * its flights start from. */
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "call_scope.h"
#include "error.h"
#include "physics.h"
#include "simulation.h"

NUTATE_API nutate_context *nutate_model_context(const nutate_model *m)
{
	return m->ctx;
}

NUTATE_API void nutate_model_initial_state(const nutate_model *m,
					   nt_canonical *out)
{
	NT_CALL_SCOPE;
	nt_initial_state(&m->m.settings, out);
}

/* ---- several numbers at once ----
 * Each value's section is found once (its target).  Every value is then
 * stored in its section's validated view (range checked there), and each
 * section changed is applied once: a core section is read again
 * ([vehicle] and [planet] re-create the plugins that may keep what
 * changed of them, from views that already hold the new values, so their
 * sections need nothing more), and a plugin's section re-creates that
 * plugin. */

/* Where a value goes: a core section (core >= 0) or a plugin's slot. */
typedef struct target {
	int core;
	nt_slot *slot;
	nt_config *cfg;	     /* the section's view */
	unsigned generation; /* the slot's, before: whether [vehicle]
			      * re-created it meanwhile */
} target;

static int same_section(const target *a, const target *b)
{
	return a->cfg == b->cfg;
}

static int find_targets(nt_model *m, const nutate_real *values, size_t n,
			target *t, nt_err *err)
{
	for (size_t i = 0; i < n; i++) {
		int owner;
		t[i] = (target){ nt_core_section_index(values[i].section),
				 NULL, NULL, 0 };
		if (t[i].core >= 0) {
			t[i].cfg = m->core_cfg[t[i].core];
			continue;
		}
		t[i].slot = nt_model_find_slot(m, values[i].section, &owner);
		if (!t[i].slot)
			return nt_err_set(err, "%s: the model has no section "
					  "[%s] with numbers to set",
					  m->ini.file, values[i].section);
		t[i].cfg = t[i].slot->cfg;
		t[i].generation = t[i].slot->generation;
	}
	return 0;
}

/* Whether values[i] is the last of its section: the one that applies
 * it. */
static int applies(const target *t, size_t n, size_t i)
{
	for (size_t j = i + 1; j < n; j++)
		if (same_section(&t[j], &t[i]))
			return 0;
	return 1;
}

/* Every value into its section's view; *set gets how many went in. */
static int store(const nutate_real *values, const target *t, size_t n,
		 nt_real_undo *old, size_t *set, nt_err *err)
{
	for (*set = 0; *set < n; (*set)++) {
		const nutate_real *v = &values[*set];
		if (nt_config_set_real(t[*set].cfg, v->key, v->component, v->si,
				       &old[*set], err))
			return NT_EINVAL;
	}
	return 0;
}

/* Each section changed applied once: the core's first, so that [vehicle]
 * or [planet] re-creates the plugins once and for all; then each plugin
 * section they did not re-create. */
static int apply_all(nt_model *m, const target *t, size_t n,
		     unsigned char *applied, nt_err *err)
{
	for (int pass = 0; pass < 2; pass++)
		for (size_t i = 0; i < n; i++) {
			int core = t[i].core >= 0;
			if (core != (pass == 0) || !applies(t, n, i) ||
			    (!core && t[i].slot->generation != t[i].generation))
				continue;
			if (nt_model_apply(m, t[i].core, t[i].slot, err))
				return NT_EINVAL;
			applied[i] = 1;
		}
	return 0;
}

/* Back to the old numbers, in every view and in every section that was
 * applied with the new ones. */
static void roll_back(nt_model *m, const target *t, size_t n, size_t set,
		      const nt_real_undo *old, const unsigned char *applied)
{
	nt_err ignore;
	/* last first: a key set twice gets its first value back */
	for (size_t i = set; i-- > 0;)
		nt_config_undo_real(t[i].cfg, &old[i]);
	for (size_t i = 0; i < n; i++)
		if (applied[i])
			nt_model_apply(m, t[i].core, t[i].slot, &ignore);
}

NUTATE_API int nutate_model_set_reals(nutate_model *model,
				      const nutate_real *values, size_t n,
				      nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(model, err);
	nt_model *m = &model->m;
	/* a campaign's handful of values on the stack, more on the heap */
	enum { FEW = 16 };
	nt_real_undo old_few[FEW];
	target t_few[FEW];
	unsigned char applied_few[FEW] = { 0 };
	size_t set = 0;
	nt_real_undo *old = n <= FEW ? old_few : malloc(n * sizeof *old);
	target *t = n <= FEW ? t_few : malloc(n * sizeof *t);
	unsigned char *applied = n <= FEW ? applied_few : calloc(n, 1);
	if (!old || !t || !applied) {
		if (n > FEW) {
			free(old);
			free(t);
			free(applied);
		}
		return nt_err_set(err, "out of memory");
	}
	/* The checks before a flight, once for all the values. */
	m->checks_deferred = 1;
	int rc = find_targets(m, values, n, t, err);
	if (rc == 0)
		rc = store(values, t, n, old, &set, err);
	if (rc == 0)
		rc = apply_all(m, t, n, applied, err);
	m->checks_deferred = 0;
	if (rc == 0)
		rc = nt_simulate_check(m, err);
	if (rc)
		roll_back(m, t, n, set, old, applied);
	if (n > FEW) {
		free(old);
		free(t);
		free(applied);
	}
	return rc ? NT_EINVAL : 0;
}
