/* retry_below.c - an aero plugin (the thesis-cone keys) that asks for a
 * smaller step (NT_RETRY) at every evaluation below 100,000 ft, where
 * every trajectory from above must go: each halved step then creeps
 * closer to that altitude and none crosses it, so the core must stop
 * the run at its shortest step, naming the plugin's message, not fly on
 * in steps too short to move the body. */
#include "tp_aero.h"

static int eval(const nt_instance *self, const nt_aero_query *q,
		nt_aero_loads *out, nt_err *err)
{
	(void)self;
	*out = (nt_aero_loads){ 0 };
	if (q->altitude >= 100000 * 0.3048)
		return NT_OK;
	snprintf(err->msg, sizeof err->msg,
		 "deliberate retry below 100000 ft");
	return NT_RETRY;
}

TP_AERO_PLUGIN("retry-below", eval)
