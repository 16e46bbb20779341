/* aero_1_4.c - an aero plugin as one built against the ABI 1.4 header
 * has it: a 1.4 descriptor and an ops table without the 1.5 flags.  Its
 * drag follows cos(alpha): the core must still compute the angles for
 * it, and it flies (tests/plugins/aero-1-4.sh). */
#include "../tp_aero.h"

static const nt_aero_ops ops = {
	.struct_size = NT_AERO_OPS_SIZE_1_0,
	.kind = NT_KIND_AERO,
	.eval = tp_cos_alpha_drag,
};

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, 4, NT_PLUGIN_DESC_SIZE_1_4, NT_KIND_AERO,
		"aero-1-4", tp_aero_params, tp_bare_create, &ops);

TP_ENTRY(desc)
