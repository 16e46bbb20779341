/* slow_aero.c - an aero plugin (the thesis-cone keys) with no loads that
 * takes 0.25 s per evaluation: one RK4 step lasts a second.  A signal
 * must still stop the run within a fraction of a second, and a second
 * run into the same directory meanwhile finds it in use. */
#include <time.h>

#include "../tp_aero.h"

static int eval(const nt_instance *self, const nt_aero_query *q,
		nt_aero_loads *out, nt_err *err)
{
	(void)self, (void)q, (void)err;
	struct timespec ts = { 0, 250000000 };
	while (nanosleep(&ts, &ts)) /* a signal's handler ran: go on */
		;
	*out = (nt_aero_loads){ 0 };
	return NT_OK;
}

TP_AERO_PLUGIN("slow-aero", eval)
