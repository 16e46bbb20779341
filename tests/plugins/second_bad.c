/* second_bad.c - a file of two plugins: a good atmosphere and, after
 * it, a descriptor without a create() function.  The file is refused,
 * and neither plugin of it is registered: the first is not usable by
 * name, as if the file had held it alone. */
#include "common.h"

static const nt_plugin_desc descs[2] = {
	TP_ATMO_DESC("second-bad-good"),
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_ATMOSPHERE, "second-bad", tp_atmo_params, NULL,
		&tp_atmo_ops),
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index < 2 ? &descs[index] : NULL;
}
