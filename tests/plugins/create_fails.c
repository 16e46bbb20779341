/* create_fails.c - a valid atmosphere (it takes the thesis' [atmosphere]
 * keys) whose create() always fails with NT_EINVAL and the message
 * "deliberate failure". */
#include <string.h>

#include "common.h"

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	(void)host, (void)cfg;
	*out = NULL;
	snprintf(err->msg, sizeof err->msg, "deliberate failure");
	return NT_EINVAL;
}

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_ATMOSPHERE, "create-fails", tp_atmo_params, create,
		&tp_atmo_ops);

TP_ENTRY(desc)
