/* bad_mass.c - a mass plugin that gives [vehicle]'s body until t = 1 s,
 * then one refused number, chosen by `fault`: spin_kept = 7 ("spin") or
 * value.inertia[1][2] = NaN ("inertia").  The core must name that very
 * number, not every cause at once. */
#include <string.h>

#include "common.h"

typedef struct bad_mass {
	nt_instance base;
	int inertia; /* the fault: 1 inertia, 0 spin_kept */
} bad_mass;

static const char *const faults[] = { "spin", "inertia", NULL };
static const nt_param params[] = {
	{ .key = "fault", .type = NT_P_ENUM, .default_value = "spin",
	  .choices = faults, .doc = "the number refused from t = 1 s" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	const char *fault = host->get_string(cfg, "fault");
	bad_mass *self = calloc(1, sizeof *self);
	if (!self || !fault) {
		free(self);
		snprintf(err->msg, sizeof err->msg, "cannot create");
		return NT_EINVAL;
	}
	self->inertia = strcmp(fault, "inertia") == 0;
	*out = &self->base;
	return NT_OK;
}

static int eval(const nt_instance *base, const nt_mass_query *q,
		nt_mass_eval *out, nt_err *err)
{
	const bad_mass *self = (const bad_mass *)base;
	const nt_vehicle *v = base->host->vehicle;
	(void)err;
	memset(out, 0, sizeof *out);
	out->value.mass = v->mass;
	memcpy(out->value.inertia, v->inertia, sizeof v->inertia);
	if (q->t >= 1 && self->inertia)
		out->value.inertia[1][2] = NAN;
	else if (q->t >= 1)
		out->spin_kept = 7;
	return NT_OK;
}

TP_EVAL_PLUGIN(nt_mass_ops, NT_KIND_MASS,
	       "bad-mass", params, create, eval)
