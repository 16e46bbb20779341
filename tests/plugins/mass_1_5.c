/* mass_1_5.c - a mass plugin (a kind of ABI 1.6) that says ABI 1.5: no
 * 1.5 host has the kind, so it is refused, naming the minor it needs. */
#include <string.h>

#include "common.h"

static int mass_eval(const nt_instance *self, const nt_mass_query *q,
		     nt_mass_eval *out, nt_err *err)
{
	(void)q, (void)err;
	memset(out, 0, sizeof *out);
	out->value.mass = self->host->vehicle->mass;
	memcpy(out->value.inertia, self->host->vehicle->inertia,
	       sizeof out->value.inertia);
	return NT_OK;
}

static const nt_mass_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_MASS,
	.eval = mass_eval,
};

/* Never created: it is refused when loaded. */
static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, 5, NT_PLUGIN_DESC_SIZE_1_5, NT_KIND_MASS,
		"mass-1-5", NULL, tp_atmo_create, &ops);

TP_ENTRY(desc)
