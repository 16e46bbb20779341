/* bad_air.c - the thesis atmosphere with some of its numbers wrong below
 * 300,000 ft: each `field` (speed_of_sound when none is given) is set to
 * `value`: nan, inf, -inf, negative (-300 in SI: m/s, K, Pa, kg/m^3) or
 * huge (1e308: two of them overflow when added).  The run must fail
 * naming the plugin, the number and its value with its unit, not another
 * number of the air.  The value minus-zero (-0, which is 0) is not wrong:
 * that run flies as with 0 (zero_air.sh). */
#include <string.h>

#include "common.h"

#define BAD_BELOW (300000 * TP_FT)

static const char *const fields[] = { "density",    "temperature",
				      "pressure",   "speed_of_sound",
				      "wind_north", "wind_east",
				      "wind_down",  NULL };
static const char *const values[] = { "nan",      "inf",  "-inf",
				      "negative", "huge", "minus-zero",
				      NULL };

static const nt_param params[] = {
	TP_ATMO_PARAMS,
	{ .key = "field", .type = NT_P_ENUM, .flags = NT_P_REPEATABLE,
	  .choices = fields, .doc = "a number of the air made wrong" },
	{ .key = "value", .type = NT_P_ENUM, .default_value = "nan",
	  .choices = values, .doc = "what it is made" },
	{ 0 },
};

typedef struct bad_air {
	tp_atmo base;
	unsigned wrong; /* bit i: fields[i] */
	double value;
} bad_air;

static int index_of(const char *const *list, const char *s)
{
	int i = 0;
	while (list[i] && strcmp(list[i], s) != 0)
		i++;
	return i;
}

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	static const double as[] = { NAN, INFINITY, -INFINITY, -300, 1e308,
				     -0.0 };
	bad_air *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (tp_atmo_read(host, cfg, &self->base, err)) {
		free(self);
		return NT_EINVAL;
	}
	size_t n = host->count(cfg, "field");
	for (size_t i = 0; i < n; i++)
		self->wrong |= 1u << index_of(fields,
					      host->get_string_at(cfg, "field",
								  i));
	if (n == 0)
		self->wrong = 1u << index_of(fields, "speed_of_sound");
	self->value = as[index_of(values, host->get_string(cfg, "value"))];
	*out = &self->base.base;
	return NT_OK;
}

static int eval(const nt_instance *base, const nt_atmo_query *q,
		nt_atmosphere *out, nt_err *err)
{
	const bad_air *self = (const bad_air *)base;
	int rc = tp_atmo_eval(base, q, out, err);
	double *at[] = { &out->density,	 &out->temperature,
			 &out->pressure, &out->speed_of_sound,
			 &out->wind_ned[0], &out->wind_ned[1],
			 &out->wind_ned[2] };
	for (size_t i = 0; q->altitude < BAD_BELOW && i < 7; i++)
		if (self->wrong & (1u << i))
			*at[i] = self->value;
	return rc;
}

TP_EVAL_PLUGIN(nt_atmosphere_ops, NT_KIND_ATMOSPHERE,
	       "bad-air", params, create, eval)
