/* blank_key.c - a parameter key with a blank, which no config can set
 * with -s section.key=value or write in a column's name. */
#include "common.h"

static const nt_param params[] = {
	TP_ATMO_PARAMS,
	{ .key = "scale factor", .type = NT_P_REAL, .unit = "",
	  .default_value = "1", .doc = "a key with a blank" },
	{ 0 },
};

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_ATMOSPHERE, "blank-key", params, tp_atmo_create,
		&tp_atmo_ops);

TP_ENTRY(desc)
