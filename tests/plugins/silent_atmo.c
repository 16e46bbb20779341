/* silent_atmo.c - the thesis atmosphere whose eval fails (NT_EFAIL)
 * below 300,000 ft without filling the message, as silent_create's
 * create() does.  Before that, at t = 1/32 s (a stage of the first
 * step, which is halved twice), it asks for a smaller step with a
 * message of its own.  The run must fail saying that eval() failed with
 * that status and no message: not on an empty message, and not on the
 * retry's. */
#include "common.h"

#define FAIL_BELOW (300000 * TP_FT)

static int eval(const nt_instance *base, const nt_atmo_query *q,
		nt_atmosphere *out, nt_err *err)
{
	if (q->t == 1.0 / 32) {
		snprintf(err->msg, sizeof err->msg, "deliberate retry");
		return NT_RETRY;
	}
	int rc = tp_atmo_eval(base, q, out, err);
	return q->altitude < FAIL_BELOW ? NT_EFAIL : rc;
}

TP_EVAL_PLUGIN(nt_atmosphere_ops, NT_KIND_ATMOSPHERE,
	       "silent-atmo", tp_atmo_params, tp_atmo_create, eval)
