/* refuse_undeclared.c - a valid atmosphere (the thesis' [atmosphere]
 * keys) whose create() fails after asking the host to name what it
 * refuses wrongly (ABI 1.11, refuse_key): a key it does not declare, and
 * a second occurrence of a key given once.  Neither is a refusal (the
 * host says NT_EINVAL), so the host names the section's plugin key, as
 * for a plugin that never calls refuse_key. */
#include <string.h>

#include "common.h"

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	*out = NULL;
	int undeclared = NT_REFUSE_KEY(host, cfg, "no_such_key", 0);
	int beyond = NT_REFUSE_KEY(host, cfg, "density0", 1);
	snprintf(err->msg, sizeof err->msg, "deliberate failure (refuse_key: "
		 "%s)", undeclared == NT_EINVAL && beyond == NT_EINVAL
				? "both refused"
				: "took a key it should not");
	return NT_EINVAL;
}

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_ATMOSPHERE, "refuse-undeclared", tp_atmo_params,
		create, &tp_atmo_ops);

TP_ENTRY(desc)
