/* nan_derivative.c - the unmodified 13-state formulation whose
 * derivative turns NaN from t = 1 s on (its first velocity component).
 * The canonical state it gives stays finite until a stage state of the
 * integrator holds that NaN: the core must stop the run as unstable,
 * saying the derivative was not finite, wherever it tests it. */
#include "tp_formulation.h"

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	(void)self, (void)y, (void)c, (void)err;
	tp_form_rates(r, dydt);
	if (t >= 1)
		dydt[TP_V] = NAN;
	return NT_OK;
}

TP_FORMULATION_PLUGIN("nan-derivative", derivative, NULL, NULL)
