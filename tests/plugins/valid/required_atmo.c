/* required_atmo.c - the thesis atmosphere whose density0 has no default
 * (required): a plugin another is built on, whose section a config must
 * give, for the message of a config that misspells it. */
#include "../common.h"

static const nt_param params[] = {
	{ .key = "density0", .type = NT_P_REAL, .unit = "slug/ft^3",
	  .flags = NT_P_REQUIRED | NT_P_RANGE, .min = 0, .max = INFINITY,
	  .doc = "density at zero altitude" },
	{ .key = "halving_altitude", .type = NT_P_REAL, .unit = "ft",
	  .default_value = "13000 ft", .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE,
	  .min = 0, .max = INFINITY,
	  .doc = "altitude over which the density halves" },
	{ 0 },
};

static const nt_plugin_desc desc = TP_DESC(
	NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc), NT_KIND_ATMOSPHERE,
	"required-atmo", params, tp_atmo_create, &tp_atmo_ops);

TP_ENTRY(desc)
