/* silent_aero.c - an aero plugin (the thesis-cone keys) with no loads
 * above 300,000 ft whose eval fails (NT_EFAIL) below without filling the
 * message: the run must fail saying that eval() failed with that status
 * and no message, not end on an empty one. */
#include "tp_aero.h"

#define FAIL_BELOW (300000 * TP_FT)

static int eval(const nt_instance *self, const nt_aero_query *q,
		nt_aero_loads *out, nt_err *err)
{
	(void)self, (void)err;
	*out = (nt_aero_loads){ 0 };
	return q->altitude < FAIL_BELOW ? NT_EFAIL : NT_OK;
}

TP_AERO_PLUGIN("silent-aero", eval)
