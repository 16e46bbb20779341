/* bad_choice.c - a policy (the keys of fixed) whose choice is wrong in
 * the way `wrong` says: formulation (it chooses 'bogus', which it never
 * declared and the config has no section for), nan-step, negative-step
 * (-1/16 s), bounds (min_step 1 s above max_step 0.5 s) or outside (the
 * step 1/16 s below its own min_step 0.1 s).  The run must
 * fail saying what is wrong and what was expected, not only what was
 * chosen. */
#include <string.h>

#include "common.h"

static const char *const wrongs[] = { "formulation", "nan-step",
				      "negative-step", "bounds", "outside",
				      NULL };

static const nt_param params[] = {
	{ .key = "formulation", .type = NT_P_STRING,
	  .default_value = "unmodified", .doc = "the formulation declared" },
	{ .key = "step", .type = NT_P_REAL, .unit = "s",
	  .default_value = "1/16 s", .doc = "the step, when not wrong" },
	{ .key = "wrong", .type = NT_P_ENUM, .default_value = "formulation",
	  .choices = wrongs, .doc = "what of the choice is wrong" },
	{ 0 },
};

typedef struct bad_choice {
	nt_instance base;
	char name[64];
	nt_choice choice;
} bad_choice;

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	bad_choice *self = calloc(1, sizeof *self);
	const char *name = host->get_string(cfg, "formulation");
	const char *wrong = host->get_string(cfg, "wrong");
	if (!self || !name || !wrong || strlen(name) >= sizeof self->name ||
	    host->get_real(cfg, "step", &self->choice.step)) {
		free(self);
		snprintf(err->msg, sizeof err->msg, "cannot read parameters");
		return NT_EINVAL;
	}
	strcpy(self->name, name);
	self->choice.formulation = self->name;
	if (strcmp(wrong, "formulation") == 0)
		self->choice.formulation = "bogus";
	else if (strcmp(wrong, "nan-step") == 0)
		self->choice.step = NAN;
	else if (strcmp(wrong, "negative-step") == 0)
		self->choice.step = -1.0 / 16;
	else if (strcmp(wrong, "bounds") == 0)
		self->choice.min_step = 1, self->choice.max_step = 0.5;
	else
		self->choice.min_step = 0.1, self->choice.max_step = 1;
	*out = &self->base;
	return NT_OK;
}

static const char *formulation_name(const nt_instance *base, size_t i)
{
	return i == 0 ? ((const bad_choice *)base)->name : NULL;
}

static int choose(const nt_instance *base, double t, const int *side,
		  nt_choice *out, nt_err *err)
{
	(void)t, (void)side, (void)err;
	*out = ((const bad_choice *)base)->choice;
	return NT_OK;
}

TP_POLICY_PLUGIN("bad-choice", params, create, formulation_name, choose)
