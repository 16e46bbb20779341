/* outcome.c - see outcome.h. */
#include <stdio.h>
#include <string.h>

#include "outcome.h"

const char *nt_outcome_name(int outcome)
{
	static const char *const names[NT_OUTCOMES] = {
		"ok", "unstable", "failed", "error", "no-impact", "interrupted"
	};
	return outcome >= 0 && outcome < NT_OUTCOMES ? names[outcome]
						     : "unknown";
}

nt_outcome nt_outcome_of_flight(const nutate_flight *f)
{
	switch (f->status) {
	case NUTATE_COMPLETED:
		return f->impacted ? NT_OUTCOME_OK : NT_OUTCOME_NO_IMPACT;
	case NUTATE_UNSTABLE:
		return NT_OUTCOME_UNSTABLE;
	case NUTATE_INTERRUPTED:
		return NT_OUTCOME_INTERRUPTED;
	case NUTATE_FAILED:
		break;
	}
	return NT_OUTCOME_FAILED;
}

void nt_outcome_text(const char *name, const char *message, char *buf,
		     size_t len)
{
	size_t k = strlen(name);
	if (strncmp(message, name, k) == 0 && message[k] == ':')
		snprintf(buf, len, "%s", message);
	else
		snprintf(buf, len, "%s: %s", name, message);
}
