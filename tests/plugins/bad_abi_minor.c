/* bad_abi_minor.c - built against a newer minor ABI (1.99) than the host
 * supports: it may use members the host does not know of. */
#include "common.h"

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, 99, sizeof(nt_plugin_desc), NT_KIND_ATMOSPHERE,
		"bad-abi-minor", tp_atmo_params, tp_atmo_create, &tp_atmo_ops);

TP_ENTRY(desc)
