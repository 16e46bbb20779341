/* bad_params.c - a parameter table that declares the same key twice. */
#include "common.h"

static const nt_param params[] = {
	{ .key = "density0", .type = NT_P_REAL, .unit = "slug/ft^3",
	  .default_value = "2.5033163e-6 slug/ft^3", .doc = "first" },
	{ .key = "halving_altitude", .type = NT_P_REAL, .unit = "ft",
	  .default_value = "13000 ft", .doc = "altitude" },
	{ .key = "density0", .type = NT_P_REAL, .unit = "kg/m^3",
	  .default_value = "1.225 kg/m^3", .doc = "the same key again" },
	{ 0 },
};

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_ATMOSPHERE, "bad-params", params, tp_atmo_create,
		&tp_atmo_ops);

TP_ENTRY(desc)
