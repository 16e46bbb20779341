/* lying_layout.c - the unmodified 13-state formulation (V, P, omega, q)
 * whose state_layout (ABI 1.10) says P is where V is and V where P is.
 * Offsets inside the state pass every check of offsets; the core must
 * hold the promise to the formulation's own to_canonical at its entry
 * and refuse it there, not fly its step-end checks on the wrong numbers. */
#include "nutate/plugin.h"

static void says_p_at_v(const nt_instance *self, nt_state_layout *layout);
#define TP_LAYOUT says_p_at_v
#include "tp_formulation.h"

static void says_p_at_v(const nt_instance *self, nt_state_layout *layout)
{
	(void)self;
	layout->P = TP_V; /* P is at TP_P */
	layout->V = TP_P;
	layout->q = TP_Q;
}

TP_FORMULATION_PLUGIN("lying-layout", tp_form_derivative, NULL, NULL)
