/* small_struct.c - a descriptor claiming to be 8 bytes long, as if built
 * against a header where nt_plugin_desc had only its first members. */
#include "common.h"

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, 8, NT_KIND_ATMOSPHERE,
		"small-struct", tp_atmo_params, tp_atmo_create, &tp_atmo_ops);

TP_ENTRY(desc)
