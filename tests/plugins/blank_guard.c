/* blank_guard.c - a valid atmosphere (the thesis' keys) whose one guard
 * has a blank in its name, which an [event.NAME] section cannot hold:
 * the model is refused before any flight, naming the character. */
#include "common.h"

static size_t guards(const nt_instance *self, nt_guard *out, size_t max)
{
	(void)self;
	if (max > 0)
		out[0] = (nt_guard){ NT_Q_ALTITUDE, 200000 * TP_FT,
				     "upper layer" };
	return 1;
}

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_ATMOSPHERE,
	.name = "blank-guard",
	.version = "0.0-test",
	.doc = "deliberately broken test plugin: a guard name with a blank",
	.params = tp_atmo_params,
	.create = tp_atmo_create,
	.destroy = tp_destroy,
	.guards = guards,
	.ops = &tp_atmo_ops,
};

TP_ENTRY(desc)
