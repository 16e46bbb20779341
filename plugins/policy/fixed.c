/* fixed.c - the simplest policy: one formulation instance, one step,
 * from start to ground. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/plugin.h"

typedef struct fixed {
	nt_instance base;
	char formulation[64];
	double step; /* s */
} fixed;

static const nt_param params[] = {
	{ .key = "formulation", .type = NT_P_STRING, .flags = NT_P_REQUIRED,
	  .doc = "NAME of the [formulation.NAME] section to fly" },
	{ .key = "step", .type = NT_P_REAL, .unit = "s",
	  .flags = NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE,
	  .min = 0, .max = INFINITY,
	  .doc = "integration step (first trial step for error-controlled "
		 "integrators)" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	const char *name = host->get_string(cfg, "formulation");
	fixed *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (!name || strlen(name) >= sizeof self->formulation ||
	    host->get_real(cfg, "step", &self->step)) {
		if (name && strlen(name) >= sizeof self->formulation)
			(void)NT_REFUSE_KEY(host, cfg, "formulation", 0);
		snprintf(err->msg, sizeof err->msg,
			 "formulation name missing or longer than %zu characters",
			 sizeof self->formulation - 1);
		free(self);
		return NT_EINVAL;
	}
	strcpy(self->formulation, name);
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *self)
{
	free(self);
}

static const char *formulation_name(const nt_instance *base, size_t i)
{
	const fixed *self = (const fixed *)base;
	return i == 0 ? self->formulation : NULL;
}

static int choose(const nt_instance *base, double t, const int *side,
		  nt_choice *out, nt_err *err)
{
	const fixed *self = (const fixed *)base;
	(void)t, (void)side, (void)err;
	*out = (nt_choice){ .formulation = self->formulation,
			    .step = self->step };
	return NT_OK;
}

static const nt_policy_ops ops = {
	.struct_size = sizeof ops,
	.kind = NT_KIND_POLICY,
	.formulation_name = formulation_name,
	.choose = choose,
};

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_POLICY,
	.name = "fixed",
	.version = "1.0",
	.doc = "one formulation instance and one step for the whole flight",
	.params = params,
	.create = create,
	.destroy = destroy,
	.ops = &ops,
	.flags = NT_PLUGIN_NO_HOST_DATA, /* reads no vehicle, no planet */
};

NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index)
{
	return index == 0 ? &desc : NULL;
}
