/* false_canonical.c - a formulation that says its state is the
 * canonical one (ABI 1.8) but holds 14 numbers: the unmodified state and
 * one more, always 0.  The core must refuse to read such a state as the
 * canonical one, naming the formulation, before it flies. */
#define TP_DIM 14
#include "tp_formulation.h"

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	(void)self, (void)t, (void)y, (void)c, (void)err;
	tp_form_rates(r, dydt);
	return NT_OK;
}

static int says_canonical(const nt_instance *self)
{
	(void)self;
	return 1; /* it is not: 14 numbers, in another order */
}

TP_FORMULATION_PLUGIN("false-canonical", derivative, says_canonical, NULL)
