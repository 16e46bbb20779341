/* faint_sound.c - the thesis atmosphere with a speed of sound of
 * 1e-310 m/s (positive, so guards on Mach are allowed): the Mach number
 * overflows to infinity, which must end the run as a failure, never
 * reach a result file. */
#include "common.h"

static int eval(const nt_instance *self, const nt_atmo_query *q,
		nt_atmosphere *out, nt_err *err)
{
	int rc = tp_atmo_eval(self, q, out, err);
	out->speed_of_sound = 1e-310;
	return rc;
}

TP_EVAL_PLUGIN(nt_atmosphere_ops, NT_KIND_ATMOSPHERE,
	       "faint-sound", tp_atmo_params, tp_atmo_create, eval)
