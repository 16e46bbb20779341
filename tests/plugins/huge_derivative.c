/* huge_derivative.c - the unmodified 13-state formulation whose
 * derivative holds the finite numbers 1e308 and 1.5e308 from t = 1 s on (its
 * second and third position rates): each is finite, their sum is not, so
 * the core's one-sum test refuses the derivative, and its message must
 * name the number at fault, not only that the numbers sum past 1e307. */
#include "tp_formulation.h"

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	(void)self, (void)y, (void)c, (void)err;
	tp_form_rates(r, dydt);
	if (t >= 1)
		dydt[TP_P + 1] = 1e308, dydt[TP_P + 2] = 1.5e308;
	return NT_OK;
}

TP_FORMULATION_PLUGIN("huge-derivative", derivative, NULL, NULL)
