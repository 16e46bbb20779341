/* required_default.c - a parameter both required and defaulted: the
 * default would make the key optional, whatever the flag says. */
#include "common.h"

static const nt_param params[] = {
	{ .key = "density0", .type = NT_P_REAL, .unit = "slug/ft^3",
	  .default_value = "2.5033163e-6 slug/ft^3", .flags = NT_P_REQUIRED,
	  .doc = "required, and yet defaulted" },
	{ .key = "halving_altitude", .type = NT_P_REAL, .unit = "ft",
	  .default_value = "13000 ft", .doc = "altitude" },
	{ 0 },
};

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_ATMOSPHERE, "required-default", params, tp_atmo_create,
		&tp_atmo_ops);

TP_ENTRY(desc)
