/* q_switch.c - an example policy plugin (docs/plugin-guide.md): one
 * formulation and step while the dynamic pressure is below `threshold`
 * (thin air: the transformed formulations take big steps), another from
 * there on.  The threshold is a guard on NT_Q_DYNAMIC_PRESSURE: the core
 * locates the crossing, flips the guard's side exactly there, and asks
 * choose() again. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nutate/plugin.h>

typedef struct q_switch {
	nt_instance base;
	double threshold; /* Pa */
	char below[64], above[64]; /* formulation instance NAMEs */
	double step_below, step_above; /* s */
} q_switch;

static const nt_param params[] = {
	{ .key = "threshold", .type = NT_P_REAL, .unit = "psf",
	  .default_value = "10 psf",
	  .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE, .min = 0, .max = INFINITY,
	  .doc = "dynamic pressure at which to switch (event 'q-switch')" },
	{ .key = "below", .type = NT_P_STRING, .flags = NT_P_REQUIRED,
	  .doc = "NAME of the [formulation.NAME] to fly below threshold" },
	{ .key = "above", .type = NT_P_STRING, .flags = NT_P_REQUIRED,
	  .doc = "NAME of the [formulation.NAME] to fly from threshold on" },
	{ .key = "step_below", .type = NT_P_REAL, .unit = "s",
	  .flags = NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE,
	  .min = 0, .max = INFINITY,
	  .doc = "integration step below threshold" },
	{ .key = "step_above", .type = NT_P_REAL, .unit = "s",
	  .flags = NT_P_REQUIRED | NT_P_RANGE | NT_P_MIN_EXCLUSIVE,
	  .min = 0, .max = INFINITY,
	  .doc = "integration step from threshold on" },
	{ 0 },
};

/* Copy formulation name `key` into buf; 0 or NT_EINVAL with err filled
 * (and the host told which key's value is refused, so that it names its
 * line or its -s). */
static int read_name(const nt_host *host, const nt_config *cfg,
		     const char *key, char *buf, size_t len, nt_err *err)
{
	const char *name = host->get_string(cfg, key);
	if (!name || strlen(name) >= len) {
		(void)NT_REFUSE_KEY(host, cfg, key, 0);
		snprintf(err->msg, sizeof err->msg,
			 "'%s' is missing or longer than %zu characters", key,
			 len - 1);
		return NT_EINVAL;
	}
	memcpy(buf, name, strlen(name) + 1);
	return NT_OK;
}

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	q_switch *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	int rc = read_name(host, cfg, "below", self->below,
			   sizeof self->below, err);
	if (rc == NT_OK)
		rc = read_name(host, cfg, "above", self->above,
			       sizeof self->above, err);
	if (rc == NT_OK &&
	    (host->get_real(cfg, "threshold", &self->threshold) ||
	     host->get_real(cfg, "step_below", &self->step_below) ||
	     host->get_real(cfg, "step_above", &self->step_above))) {
		snprintf(err->msg, sizeof err->msg, "cannot read parameters");
		rc = NT_EINVAL;
	}
	if (rc != NT_OK) {
		free(self);
		return rc;
	}
	*out = &self->base;
	return NT_OK;
}

static void destroy(nt_instance *self)
{
	free(self);
}

/* Every formulation the policy may choose, so the core can check that
 * each [formulation.NAME] exists before the run starts. */
static const char *formulation_name(const nt_instance *base, size_t i)
{
	const q_switch *self = (const q_switch *)base;
	return i == 0 ? self->below : i == 1 ? self->above : NULL;
}

static size_t guards(const nt_instance *base, nt_guard *out, size_t max)
{
	const q_switch *self = (const q_switch *)base;
	if (max >= 1)
		out[0] = (nt_guard){ .quantity = NT_Q_DYNAMIC_PRESSURE,
				     .threshold = self->threshold,
				     .name = "q-switch" };
	return 1;
}

/* side[0] is the side of our one guard: -1 below threshold, +1 above. */
static int choose(const nt_instance *base, double t, const int *side,
		  nt_choice *out, nt_err *err)
{
	const q_switch *self = (const q_switch *)base;
	(void)t, (void)err;
	if (side[0] < 0)
		*out = (nt_choice){ .formulation = self->below,
				    .step = self->step_below };
	else
		*out = (nt_choice){ .formulation = self->above,
				    .step = self->step_above };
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
	.name = "q-switch",
	.version = "1.0",
	.doc = "example: switch formulation and step at a dynamic pressure",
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
