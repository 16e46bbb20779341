/* null_create.c - a descriptor without a create() function. */
#include "common.h"

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_ATMOSPHERE, "null-create", tp_atmo_params, NULL,
		&tp_atmo_ops);

TP_ENTRY(desc)
