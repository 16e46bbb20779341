/* bad_layout.c - the unmodified 13-state formulation that says (ABI
 * 1.10, state_layout) its quaternion starts at number 12 of its 13: the
 * core would read past the state.  It must refuse the formulation before
 * the first step, naming it and the offsets. */
#include "nutate/plugin.h"

static void says_q_at_12(const nt_instance *self, nt_state_layout *layout);
#define TP_LAYOUT says_q_at_12
#include "tp_formulation.h"

static void says_q_at_12(const nt_instance *self, nt_state_layout *layout)
{
	(void)self;
	layout->P = TP_P;
	layout->V = TP_V;
	layout->q = 12; /* TP_Q is 9: q would run to number 15 */
}

TP_FORMULATION_PLUGIN("bad-layout", tp_form_derivative, NULL, NULL)
