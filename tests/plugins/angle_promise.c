/* angle_promise.c - an aero plugin that promises NT_AERO_NO_ANGLES (ABI
 * 1.5) and reads alpha anyway, for a drag that follows cos(alpha): the
 * core gives it NaN there, so its loads are NaN and the run fails,
 * naming it.  (valid/aero_1_4.c is the same eval in an ABI 1.4 table,
 * which gets the angles and flies.) */
#include "tp_aero.h"

static const nt_aero_ops promising_ops = {
	.struct_size = sizeof promising_ops,
	.kind = NT_KIND_AERO,
	.eval = tp_cos_alpha_drag,
	.flags = NT_AERO_NO_ANGLES,
};

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_AERO, "broken-promise", tp_aero_params, tp_bare_create,
		&promising_ops);

TP_ENTRY(desc)
