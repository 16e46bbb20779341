/* heat_guard_1_5.c - a valid atmosphere (the thesis' keys) that says ABI
 * 1.5 and declares a guard on the heat load, a quantity of ABI 1.6: the
 * model is refused before any flight, naming the minor it needs. */
#include "common.h"

static size_t guards(const nt_instance *self, nt_guard *out, size_t max)
{
	(void)self;
	if (max > 0)
		out[0] = (nt_guard){ NT_Q_HEAT_LOAD, 1e7, "heat" };
	return 1;
}

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = 5,
	.struct_size = NT_PLUGIN_DESC_SIZE_1_5,
	.kind = NT_KIND_ATMOSPHERE,
	.name = "heat-guard-1-5",
	.version = "0.0-test",
	.doc = "deliberately broken test plugin: an ABI 1.6 guard at 1.5",
	.params = tp_atmo_params,
	.create = tp_atmo_create,
	.destroy = tp_destroy,
	.guards = guards,
	.ops = &tp_atmo_ops,
};

TP_ENTRY(desc)
