/* constant_mass.c - the mass plugin `constant-mass`: the body of
 * [vehicle] (mass, inertia, the centre of mass at the reference point),
 * unchanging.  A config without [mass] flies this body; the plugin makes
 * it explicit, e.g. as one side of a comparison in `nutate regress`.  It
 * promises NT_MASS_CONSTANT, so the core never calls eval() inside the
 * integration; eval() still answers, for a host that asks. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"

typedef struct constant_mass {
	nt_instance base;
} constant_mass;

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	(void)cfg;
	if (!host->vehicle) {
		snprintf(err->msg, sizeof err->msg,
			 "constant-mass: the host gives no vehicle");
		return NT_EINVAL;
	}
	constant_mass *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *self)
{
	free(self);
}

/* [vehicle]'s values, read afresh (the host's may change between
 * flights); every derivative zero. */
static int eval(const nt_instance *self, const nt_mass_query *q,
		nt_mass_eval *out, nt_err *err)
{
	const nt_vehicle *v = self->host->vehicle;
	(void)q, (void)err;
	memset(out, 0, sizeof *out);
	out->value.mass = v->mass;
	memcpy(out->value.inertia, v->inertia, sizeof out->value.inertia);
	return NT_OK;
}

static const nt_mass_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_MASS,
	.eval = eval,
	.flags = NT_MASS_CONSTANT,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_MASS,
	.name = "constant-mass",
	.version = "1.0",
	.doc = "the [vehicle] body, unchanging (what a config without [mass] "
	       "flies)",
	.create = create,
	.destroy = destroy,
	.ops = &ops,
	.flags = NT_PLUGIN_NO_HOST_DATA, /* reads the vehicle at each eval */
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
