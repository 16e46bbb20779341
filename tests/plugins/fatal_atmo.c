/* fatal_atmo.c - the thesis atmosphere above 300,000 ft, a fatal NT_EFAIL
 * below.  Its message deliberately does not name the plugin: naming it is
 * the core's job. */
#include "common.h"

#define FAIL_BELOW (300000 * TP_FT)

static int eval(const nt_instance *base, const nt_atmo_query *q,
		nt_atmosphere *out, nt_err *err)
{
	*out = (nt_atmosphere){ 0 };
	if (q->altitude < FAIL_BELOW) {
		snprintf(err->msg, sizeof err->msg,
			 "deliberate fatal error below 300000 ft (asked for "
			 "%.1f m)", q->altitude);
		return NT_EFAIL;
	}
	out->density = tp_density((const tp_atmo *)base, q->altitude);
	return NT_OK;
}

TP_EVAL_PLUGIN(nt_atmosphere_ops, NT_KIND_ATMOSPHERE,
	       "fatal-atmo", tp_atmo_params, tp_atmo_create, eval)
