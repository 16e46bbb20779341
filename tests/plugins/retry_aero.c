/* retry_aero.c - an aero plugin (the thesis-cone keys) that asks for a
 * smaller step at every evaluation (NT_RETRY): the core must give up
 * after a bounded number of halvings and say so. */
#include "tp_aero.h"

static int eval(const nt_instance *self, const nt_aero_query *q,
		nt_aero_loads *out, nt_err *err)
{
	(void)self, (void)q;
	*out = (nt_aero_loads){ 0 };
	snprintf(err->msg, sizeof err->msg, "deliberate retry");
	return NT_RETRY;
}

TP_AERO_PLUGIN("retry-aero", eval)
