/* silent_derivative.c - the unmodified 13-state formulation whose
 * derivative fails (NT_EFAIL) from t = 1 s on without filling the
 * message: the run must fail saying that derivative() failed with that
 * status and no message, not end on an empty one. */
#include "tp_formulation.h"

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	(void)self, (void)y, (void)c, (void)err;
	tp_form_rates(r, dydt);
	return t >= 1 ? NT_EFAIL : NT_OK;
}

TP_FORMULATION_PLUGIN("silent-derivative", derivative, NULL, NULL)
