/* int_unit.c - an integer parameter with a unit, which no integer value
 * takes: the unit would be shown nowhere and "3 m" refused. */
#include "common.h"

static const nt_param params[] = {
	TP_ATMO_PARAMS,
	{ .key = "layers", .type = NT_P_INT, .unit = "m", .default_value = "3",
	  .doc = "a count given a unit" },
	{ 0 },
};

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_ATMOSPHERE, "int-unit", params, tp_atmo_create,
		&tp_atmo_ops);

TP_ENTRY(desc)
