/* scaled_density.c - an atmosphere built on another (plugin ABI 1.4): the
 * plugin named by `base`, whose own parameters are in [atmosphere.base],
 * with its density times `factor`.  The host creates the base first and
 * hands it over; this plugin only calls it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <nutate/plugin.h>

typedef struct scaled {
	nt_instance base;
	const nt_instance *under; /* the host's, not ours to destroy */
	double factor;
} scaled;

static const nt_param params[] = {
	{ .key = "base", .type = NT_P_PLUGIN, .count = NT_KIND_ATMOSPHERE,
	  .flags = NT_P_REQUIRED,
	  .doc = "the atmosphere scaled (its parameters in [atmosphere.base])" },
	{ .key = "factor", .type = NT_P_REAL, .unit = "", .default_value = "1",
	  .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0, .max = INFINITY,
	  .doc = "the base's density times this" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	if (!NT_HOST_HAS_GET_PLUGIN(host)) {
		snprintf(err->msg, sizeof err->msg, "needs a host of plugin "
			 "ABI 1.4 (get_plugin)");
		return NT_EINVAL;
	}
	scaled *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	self->under = host->get_plugin(cfg, "base");
	if (!self->under || host->get_real(cfg, "factor", &self->factor)) {
		snprintf(err->msg, sizeof err->msg, "no base, or no factor");
		free(self);
		return NT_EINVAL;
	}
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *self)
{
	free(self); /* the base is the host's */
}

/* The base's guards are this plugin's, and their sides pass through. */
static size_t guards(const nt_instance *base, nt_guard *out, size_t max)
{
	const scaled *self = (const scaled *)base;
	const nt_plugin_desc *d = self->under->desc;
	return d->guards ? d->guards(self->under, out, max) : 0;
}

static int eval(const nt_instance *base, const nt_atmo_query *q,
		nt_atmosphere *out, nt_err *err)
{
	const scaled *self = (const scaled *)base;
	const nt_atmosphere_ops *ops = self->under->desc->ops;
	int rc = ops->eval(self->under, q, out, err);
	out->density *= self->factor;
	return rc;
}

static const nt_atmosphere_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_ATMOSPHERE,
	.eval = eval, /* no flags: the base may read the whole query */
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_ATMOSPHERE,
	.name = "scaled-density",
	.version = "1.0",
	.doc = "example: another atmosphere's density times a factor",
	.params = params,
	.create = create,
	.destroy = destroy,
	.guards = guards,
	.ops = &ops,
	.flags = NT_PLUGIN_NO_HOST_DATA,
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
