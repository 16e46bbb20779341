/* lying_omega.c - the unmodified 13-state formulation (V, P, omega, q)
 * whose state_layout (ABI 1.10) says it holds H where it holds omega,
 * and that its omega is I^-1 T(q) H (omega_of_H): the core would map
 * its state itself and fly other body rates.  It must refuse it at the
 * formulation's entry, held to its own to_canonical. */
#include "nutate/plugin.h"

static void says_h_at_omega(const nt_instance *self, nt_state_layout *layout);
#define TP_LAYOUT says_h_at_omega
#include "tp_formulation.h"

static void says_h_at_omega(const nt_instance *self, nt_state_layout *layout)
{
	(void)self;
	layout->P = TP_P;
	layout->V = TP_V;
	layout->q = TP_Q;
	layout->H = TP_W; /* omega, not H = I omega */
	layout->omega_of_H = 1;
}

TP_FORMULATION_PLUGIN("lying-omega", tp_form_derivative, NULL, NULL)
