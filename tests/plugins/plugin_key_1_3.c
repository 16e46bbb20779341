/* plugin_key_1_3.c - a plugin built on another (an NT_P_PLUGIN key, ABI
 * 1.4) that says ABI 1.3: a 1.3 host would take the key's type for an
 * unknown one, so it is refused here too, naming the minor it needs. */
#include "common.h"

static const nt_param params[] = {
	{ .key = "base", .type = NT_P_PLUGIN, .count = NT_KIND_ATMOSPHERE,
	  .flags = NT_P_REQUIRED, .doc = "the atmosphere built on" },
	{ 0 },
};

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, 3, NT_PLUGIN_DESC_SIZE_1_3, NT_KIND_ATMOSPHERE,
		"plugin-key-1-3", params, tp_atmo_create, &tp_atmo_ops);

TP_ENTRY(desc)
