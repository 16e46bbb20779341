/* huge_force.c - an aero plugin that takes the thesis-cone keys and
 * returns a finite force of 1e306 N: on a light body with a long step
 * the acceleration is finite, but a state the integrator forms from it
 * inside a step overflows.  The core must end the run as unstable (the
 * overflow reaches the canonical state the forces read), never
 * evaluate the plugins on it unnoticed. */
#include "tp_aero.h"

static int eval(const nt_instance *self, const nt_aero_query *q,
		nt_aero_loads *out, nt_err *err)
{
	(void)self, (void)q, (void)err;
	*out = (nt_aero_loads){ 0 };
	out->force[0] = -1e306;
	return NT_OK;
}

TP_AERO_PLUGIN("huge-force", eval)
