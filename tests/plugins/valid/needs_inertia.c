/* needs_inertia.c - the unmodified 13-state formulation without the
 * flag that says its calls never read the inertia, and without
 * enter_body and to_canonical_body (ABI 1.6): it cannot fly a body whose
 * inertia varies, and a [mass] plugin's run must be refused before the
 * flight, saying what it lacks and what would do instead. */
#define TP_FLAGS 0u
#include "../tp_formulation.h"

TP_FORMULATION_PLUGIN("needs-inertia", tp_form_derivative, NULL, NULL)
