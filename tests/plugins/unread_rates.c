/* unread_rates.c - the unmodified 13-state formulation that says
 * (ABI 1.9, rates_read) its derivative reads omega' alone of the
 * rotational rates, but copies q' too.  The core computes only what a
 * formulation says it reads and leaves the rest NaN: the derivative
 * turns non-finite at the first evaluation, and the run must stop as
 * unstable, saying so, in the first step. */
#include "tp_formulation.h"

static int derivative(const nt_instance *self, double t, const double *y,
		      const nt_canonical *c, const nt_canonical_rates *r,
		      double *dydt, nt_err *err)
{
	(void)self, (void)t, (void)y, (void)c, (void)err;
	tp_form_rates(r, dydt); /* reads r->q as well */
	return NT_OK;
}

static unsigned says_omega_only(const nt_instance *self)
{
	(void)self;
	return NT_RATE_OMEGA;
}

TP_FORMULATION_PLUGIN("unread-rates", derivative, NULL, says_omega_only)
