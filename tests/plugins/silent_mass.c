/* silent_mass.c - a mass plugin whose eval fails (NT_EFAIL) without
 * filling the message: the check before the flight must say that eval()
 * failed with that status and no message. */
#include "common.h"

static int eval(const nt_instance *self, const nt_mass_query *q,
		nt_mass_eval *out, nt_err *err)
{
	(void)self, (void)q, (void)out, (void)err;
	return NT_EFAIL;
}

TP_EVAL_PLUGIN(nt_mass_ops, NT_KIND_MASS,
	       "silent-mass", NULL, tp_bare_create, eval)
