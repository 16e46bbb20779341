/* bad_kind.c - a descriptor of an unknown kind (42). */
#include "common.h"

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc), 42,
		"bad-kind", tp_atmo_params, tp_atmo_create, &tp_atmo_ops);

TP_ENTRY(desc)
