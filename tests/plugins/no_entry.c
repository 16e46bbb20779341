/* no_entry.c - a shared object that does not export nt_plugin_query (its
 * entry point is misspelt), e.g. a library dropped in the plugin dir. */
#include "common.h"

static const nt_plugin_desc desc = TP_ATMO_DESC("no-entry");

NT_EXPORT const nt_plugin_desc *nt_plugin_querry(uint32_t index);

NT_EXPORT const nt_plugin_desc *nt_plugin_querry(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
