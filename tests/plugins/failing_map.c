/* failing_map.c - the unmodified 13-state formulation (not read as the
 * canonical state: it says nothing of it) whose map to the canonical
 * state fails, with its own message, from the start.  The run must fail
 * naming the formulation, its plugin and the call, with the altitude
 * said to be unknown (the state cannot be mapped to find it), not NaN. */
#define TP_TO_CANONICAL failing_to_canonical
#include "tp_formulation.h"

static int failing_to_canonical(const nt_instance *self, const double *y,
				nt_canonical *c, nt_err *err)
{
	(void)self, (void)y, (void)c;
	snprintf(err->msg, sizeof err->msg, "no canonical state here");
	return NT_EFAIL;
}

TP_FORMULATION_PLUGIN("failing-map", tp_form_derivative, NULL, NULL)
