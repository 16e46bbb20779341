/* adaptive.c - a schedule for error-controlled integrators: bands as in
 * altitude-bands (see bands.h), each naming the formulation instance to
 * fly while its condition holds and the first trial step after entering
 * the band, optionally with bounds on the step the error control may
 * choose, e.g.
 *
 *     band = 100000 ft angmom 8 s max_step 16 s
 *     band = below quat 1/8 s min_step 1e-4 s
 *
 * The steps themselves are chosen by the error control of [simulation]
 * integrator (dopri5, dop853) to [simulation] rtol and atol; with a
 * fixed-step integrator (rk4) each band flies its trial step. */
#include <stdlib.h>

#include "bands.h"

typedef struct adaptive {
	nt_instance base;
	band_list bands;
} adaptive;

static const nt_param params[] = {
	{ .key = "band", .type = NT_P_STRING,
	  .flags = NT_P_REQUIRED | NT_P_REPEATABLE,
	  .doc = "'[QUANTITY [>|<]] VALUE UNIT FORMULATION STEP [min_step "
		 "STEP] [max_step STEP]', e.g. '100000 ft angmom 8 s max_step "
		 "16 s' (above 100,000 ft fly [formulation.angmom], first trial "
		 "step 8 s, never more than 16 s); bands are "
		 "tried in order, the first whose condition holds is flown, and "
		 "the last, written 'below FORMULATION STEP' or '0 ft ...', "
		 "applies when none does (QUANTITY: altitude, time, speed, qbar, "
		 "mach)" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	adaptive *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (bands_read(&self->bands, host, cfg, 1, err)) {
		free(self);
		return NT_EINVAL;
	}
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *self)
{
	free(self);
}

static size_t guards(const nt_instance *base, nt_guard *out, size_t max)
{
	const adaptive *self = (const adaptive *)base;
	return bands_guards(&self->bands, out, max);
}

static const char *formulation_name(const nt_instance *base, size_t i)
{
	const adaptive *self = (const adaptive *)base;
	return bands_formulation(&self->bands, i);
}

static int choose(const nt_instance *base, double t, const int *side,
		  nt_choice *out, nt_err *err)
{
	const adaptive *self = (const adaptive *)base;
	const band *b = bands_choose(&self->bands, side);
	(void)t, (void)err;
	*out = (nt_choice){ .formulation = b->formulation,
			    .step = b->step,
			    .min_step = b->min_step,
			    .max_step = b->max_step };
	return NT_OK;
}

static const nt_policy_ops ops = {
	.struct_size = sizeof ops,
	.formulation_name = formulation_name,
	.choose = choose,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_POLICY,
	.name = "adaptive",
	.version = "1.0",
	.doc = "a formulation per band of altitude (or time, speed, dynamic "
	       "pressure, Mach), steps chosen by the error control",
	.params = params,
	.create = create,
	.destroy = destroy,
	.guards = guards,
	.ops = &ops,
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
