/* silent_policy.c - a policy (the keys of fixed) whose choose fails
 * (NT_EFAIL) without filling the message: the check before the flight
 * must say that choose() failed with that status and no message. */
#include "common.h"

static const nt_param params[] = {
	{ .key = "formulation", .type = NT_P_STRING,
	  .default_value = "unmodified",
	  .doc = "ignored: the formulation is unmodified" },
	{ .key = "step", .type = NT_P_REAL, .unit = "s",
	  .default_value = "1/16 s", .doc = "ignored" },
	{ 0 },
};

static const char *formulation_name(const nt_instance *self, size_t i)
{
	(void)self;
	return i == 0 ? "unmodified" : NULL;
}

static int choose(const nt_instance *self, double t, const int *side,
		  nt_choice *out, nt_err *err)
{
	(void)self, (void)t, (void)side, (void)out, (void)err;
	return NT_EFAIL;
}

TP_POLICY_PLUGIN("silent-policy", params, tp_bare_create, formulation_name,
		 choose)
