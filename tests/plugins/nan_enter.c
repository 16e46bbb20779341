/* nan_enter.c - the unmodified 13-state formulation (read as the
 * canonical state, as `quaternion` is) whose entry gives a state with a
 * NaN in it (its first velocity component).  The core must refuse the
 * state where it is entered, naming the formulation, before anything
 * reads it: no record, no evaluation. */
#define TP_ENTER nan_enter
#include "tp_formulation.h"

static int nan_enter(nt_instance *self, double t, const nt_canonical *c,
		     double *y, nt_err *err)
{
	int rc = tp_form_enter(self, t, c, y, err);
	y[TP_V] = NAN;
	return rc;
}

TP_FORMULATION_PLUGIN("nan-enter", tp_form_derivative,
		      tp_form_says_canonical, NULL)
