/* false_order.c - a formulation that says its state is the canonical one
 * (ABI 1.8) and has its 13 numbers, but in another order (V, P, omega,
 * q, where the canonical state is P, V, q, omega): read as it says, the
 * position would be the velocity.  The core must refuse it at its entry,
 * held to its own to_canonical, naming the promise. */
#include "tp_formulation.h"

TP_FORMULATION_PLUGIN("false-order", tp_form_derivative,
		      tp_form_says_canonical, NULL)
