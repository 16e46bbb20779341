/* bad_abi_major.c - built for a plugin ABI major version (99) the host
 * does not have: the loader must refuse it before calling anything. */
#include "common.h"

static const nt_plugin_desc desc =
	TP_DESC(99, 0, sizeof(nt_plugin_desc), NT_KIND_ATMOSPHERE,
		"bad-abi-major", tp_atmo_params, tp_atmo_create, &tp_atmo_ops);

TP_ENTRY(desc)
