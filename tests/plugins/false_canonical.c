/* false_canonical.c - a formulation that says its state is the
 * canonical one (ABI 1.8) but holds 14 numbers: the unmodified state and
 * one more, always 0 (it is not: 14 numbers, in another order).  The
 * core must refuse to read such a state as the canonical one, naming the
 * formulation, before it flies. */
#define TP_DIM 14
#include "tp_formulation.h"

TP_FORMULATION_PLUGIN("false-canonical", tp_form_derivative,
		      tp_form_says_canonical, NULL)
