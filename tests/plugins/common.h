/* common.h - pieces shared by the deliberately broken test plugins: a
 * working exponential atmosphere (the parameters of configs/thesis'
 * [atmosphere] section, so a thesis config can point at any of them with
 * `-s atmosphere.plugin=PATH`) and a descriptor macro whose every field a
 * broken plugin can get wrong.  Each test plugin uses only some of these,
 * hence the `unused` attributes (warnings are errors in this build). */
#ifndef NUTATE_TEST_PLUGIN_COMMON_H
#define NUTATE_TEST_PLUGIN_COMMON_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "nutate/plugin.h"

#define TP_UNUSED __attribute__((unused))
#define TP_FT 0.3048

typedef struct tp_atmo {
	nt_instance base;
	double density0;         /* kg/m^3 */
	double halving_altitude; /* m */
} tp_atmo;

/* The thesis atmosphere's two keys, for the tables of the plugins built
 * on it (each adds its own keys and the terminating { 0 }). */
#define TP_ATMO_PARAMS                                                     \
	{ .key = "density0", .type = NT_P_REAL, .unit = "slug/ft^3",         \
	  .default_value = "2.5033163e-6 slug/ft^3", .flags = NT_P_RANGE,    \
	  .min = 0, .max = INFINITY, .doc = "density at zero altitude" },    \
	{ .key = "halving_altitude", .type = NT_P_REAL, .unit = "ft",        \
	  .default_value = "13000 ft",                                       \
	  .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0,                \
	  .max = INFINITY, .doc = "altitude over which the density halves" }

static const nt_param tp_atmo_params[] TP_UNUSED = {
	TP_ATMO_PARAMS,
	{ 0 },
};

/* The two keys of TP_ATMO_PARAMS into self: 0, or NT_EINVAL with err
 * set. */
static TP_UNUSED int tp_atmo_read(const nt_host *host, const nt_config *cfg,
				  tp_atmo *self, nt_err *err)
{
	if (host->get_real(cfg, "density0", &self->density0) ||
	    host->get_real(cfg, "halving_altitude", &self->halving_altitude)) {
		snprintf(err->msg, sizeof err->msg, "cannot read parameters");
		return NT_EINVAL;
	}
	return NT_OK;
}

static TP_UNUSED int tp_atmo_create(const nt_host *host, const nt_config *cfg,
				    nt_instance **out, nt_err *err)
{
	tp_atmo *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (tp_atmo_read(host, cfg, self, err)) {
		free(self);
		return NT_EINVAL;
	}
	*out = &self->base;
	return NT_OK;
}

/* create() of a plugin that keeps nothing of its own: a bare instance. */
static TP_UNUSED int tp_bare_create(const nt_host *host, const nt_config *cfg,
				    nt_instance **out, nt_err *err)
{
	(void)host, (void)cfg;
	*out = calloc(1, sizeof **out);
	if (!*out) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	return NT_OK;
}

static TP_UNUSED void tp_destroy(nt_instance *self)
{
	free(self);
}

static TP_UNUSED double tp_density(const tp_atmo *self, double altitude)
{
	return self->density0 * exp2(-altitude / self->halving_altitude);
}

static TP_UNUSED int tp_atmo_eval(const nt_instance *base,
				  const nt_atmo_query *q, nt_atmosphere *out,
				  nt_err *err)
{
	(void)err;
	*out = (nt_atmosphere){ 0 };
	out->density = tp_density((const tp_atmo *)base, q->altitude);
	return NT_OK;
}

static const nt_atmosphere_ops tp_atmo_ops TP_UNUSED = {
	.struct_size = sizeof(nt_atmosphere_ops),
	.kind = NT_KIND_ATMOSPHERE,
	.eval = tp_atmo_eval,
};

/* A descriptor with every field given. */
#define TP_DESC(major, minor, size, kind_, name_, params_, create_, ops_) \
	{ .abi_major = (major), .abi_minor = (minor), .struct_size = (size), \
	  .kind = (nt_kind)(kind_), .name = (name_), .version = "0.0-test",  \
	  .doc = "deliberately broken test plugin", .params = (params_),     \
	  .create = (create_), .destroy = tp_destroy, .ops = (ops_) }

/* A good atmosphere descriptor of the current ABI, with a table and
 * functions of its own. */
#define TP_ATMO_DESC_OF(name_, doc_, params_, create_, destroy_)           \
	{ .abi_major = NT_ABI_MAJOR, .abi_minor = NT_ABI_MINOR,              \
	  .struct_size = sizeof(nt_plugin_desc),                             \
	  .kind = NT_KIND_ATMOSPHERE, .name = (name_), .version = "0.0-test", \
	  .doc = (doc_), .params = (params_), .create = (create_),           \
	  .destroy = (destroy_), .ops = &tp_atmo_ops }

/* A good atmosphere descriptor but for the name. */
#define TP_ATMO_DESC(name_)                                                \
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),          \
		NT_KIND_ATMOSPHERE, name_, tp_atmo_params, tp_atmo_create,   \
		&tp_atmo_ops)

/* The entry point returning the one descriptor `desc`. */
#define TP_ENTRY(desc)                                                     \
	NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)      \
	{                                                                  \
		return index == 0 ? &(desc) : NULL;                        \
	}


/* A plugin of the current ABI whose ops table (of type ops_type, kind
 * kind_) holds eval_ alone, an atmosphere's or a mass plugin's: the
 * table, its descriptor and its entry point. */
#define TP_EVAL_PLUGIN(ops_type, kind_, name_, params_, create_, eval_)    \
	static const ops_type tp_ops = { .struct_size = sizeof(ops_type),  \
					 .kind = (kind_),                  \
					 .eval = (eval_) };                \
	static const nt_plugin_desc tp_desc =                              \
		TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),  \
			(kind_), name_, params_, create_, &tp_ops);          \
	TP_ENTRY(tp_desc)

/* The same for a policy: its formulations' names and its choice. */
#define TP_POLICY_PLUGIN(name_, params_, create_, names_, choose_)         \
	static const nt_policy_ops tp_ops = {                              \
		.struct_size = sizeof(nt_policy_ops),                      \
		.kind = NT_KIND_POLICY,                                    \
		.formulation_name = (names_),                              \
		.choose = (choose_),                                       \
	};                                                                 \
	static const nt_plugin_desc tp_desc =                              \
		TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),  \
			NT_KIND_POLICY, name_, params_, create_, &tp_ops);   \
	TP_ENTRY(tp_desc)

#endif
