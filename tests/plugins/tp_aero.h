/* tp_aero.h - an aero test plugin with the thesis-cone keys (so that a
 * thesis config can point at it with -s aero.plugin=PATH) and no loads:
 * each test plugin supplies its own eval(). */
#ifndef NUTATE_TEST_PLUGIN_AERO_H
#define NUTATE_TEST_PLUGIN_AERO_H

#include "common.h"

static const char *const tp_signs[] = { "restoring", "thesis", NULL };

static const nt_param tp_aero_params[] TP_UNUSED = {
	{ .key = "turbulence_altitude", .type = NT_P_REAL, .unit = "ft",
	  .default_value = "100000 ft", .doc = "ignored" },
	{ .key = "turbulence_factor", .type = NT_P_REAL, .unit = "",
	  .default_value = "10", .doc = "ignored" },
	{ .key = "yaw_moment_sign", .type = NT_P_ENUM,
	  .default_value = "restoring", .choices = tp_signs, .doc = "ignored" },
	{ 0 },
};

/* A drag that follows cos(alpha): for the plugins on what the core
 * gives of the angles (angle_promise.c, valid/aero_1_4.c). */
static TP_UNUSED int tp_cos_alpha_drag(const nt_instance *self,
				       const nt_aero_query *q,
				       nt_aero_loads *out, nt_err *err)
{
	(void)self, (void)err;
	*out = (nt_aero_loads){ 0 };
	out->force[0] = -1e-3 * q->dynamic_pressure * cos(q->alpha);
	return NT_OK;
}

/* The rest of an aero test plugin whose eval() is `eval_`: its ops
 * table, a descriptor with the thesis-cone keys, and the entry point. */
#define TP_AERO_PLUGIN(name_, eval_)                                        \
	static const nt_aero_ops ops = {                                    \
		.struct_size = sizeof ops,                                  \
		.kind = NT_KIND_AERO,                                       \
		.eval = (eval_),                                            \
	};                                                                  \
	static const nt_plugin_desc desc = TP_DESC(                         \
		NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),         \
		NT_KIND_AERO, name_, tp_aero_params, tp_bare_create, &ops); \
	TP_ENTRY(desc)

#endif
