/* altitude_bands.c - a schedule of fixed steps: an ordered list of bands
 * (see bands.h for the syntax), each naming the formulation instance and
 * the step to fly while its condition holds, e.g. the thesis' variable
 * step schedule
 *
 *     band = 400000 ft angmom 16 s
 *     band = 300000 ft angmom 12 s
 *     band = 100000 ft angmom 8 s
 *     band = below quat 1/8 s
 *
 * Each band edge is a guard; the core stops a step exactly on it, and
 * when the chosen formulation changes it passes the state through the
 * canonical form into the next one.  The steps are fixed even with an
 * error-controlled integrator (min_step = max_step = step): use the
 * adaptive policy to let the error control choose them. */
#include <stdlib.h>

#include "bands.h"

typedef struct altitude_bands {
	nt_instance base;
	band_list bands;
} altitude_bands;

static const nt_param params[] = {
	{ .key = "band", .type = NT_P_STRING,
	  .flags = NT_P_REQUIRED | NT_P_REPEATABLE,
	  .doc = "'[QUANTITY [>|<]] VALUE UNIT FORMULATION STEP', e.g. "
		 "'400000 ft angmom 16 s' (above 400,000 ft fly [formulation."
		 "angmom] at 16 s) or 'qbar > 500 psf quat 1/8 s'; bands are "
		 "tried in order, the first whose condition holds is flown, and "
		 "the last, written 'below FORMULATION STEP' or '0 ft ...', "
		 "applies when none does (QUANTITY: altitude, time, speed, qbar, "
		 "mach)" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	altitude_bands *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (bands_read(&self->bands, host, cfg, 0, err)) {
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
	const altitude_bands *self = (const altitude_bands *)base;
	return bands_guards(&self->bands, out, max);
}

static const char *formulation_name(const nt_instance *base, size_t i)
{
	const altitude_bands *self = (const altitude_bands *)base;
	return bands_formulation(&self->bands, i);
}

static int choose(const nt_instance *base, double t, const int *side,
		  nt_choice *out, nt_err *err)
{
	const altitude_bands *self = (const altitude_bands *)base;
	const band *b = bands_choose(&self->bands, side);
	(void)t, (void)err;
	*out = (nt_choice){ .formulation = b->formulation,
			    .step = b->step,
			    .min_step = b->step,
			    .max_step = b->step };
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
	.name = "altitude-bands",
	.version = "1.0",
	.doc = "a formulation and a fixed step per band of altitude (or time, "
	       "speed, dynamic pressure, Mach)",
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
