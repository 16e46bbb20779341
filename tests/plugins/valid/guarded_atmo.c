/* guarded_atmo.c - the thesis atmosphere with a guard of its own: an
 * altitude `boundary` named "boundary", whose side changes nothing of
 * the air.  Put at the aero's turbulence altitude, its event and the
 * turbulence are taken at the same state, the atmosphere's first; the
 * turbulence's record must then hold the loads of the regime after it,
 * as it does when the boundary is elsewhere (coincident_events.sh). */
#include "../common.h"

typedef struct guarded {
	tp_atmo air; /* first: tp_atmo_eval reads it */
	double boundary; /* m */
} guarded;

static const nt_param params[] = {
	TP_ATMO_PARAMS,
	{ .key = "boundary", .type = NT_P_REAL, .unit = "ft",
	  .default_value = "100000 ft", .flags = NT_P_RANGE, .min = 0,
	  .max = INFINITY, .doc = "altitude of the event 'boundary'" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	guarded *self = calloc(1, sizeof *self);
	if (!self) {
		snprintf(err->msg, sizeof err->msg, "out of memory");
		return NT_ENOMEM;
	}
	if (tp_atmo_read(host, cfg, &self->air, err) ||
	    host->get_real(cfg, "boundary", &self->boundary)) {
		snprintf(err->msg, sizeof err->msg, "cannot read parameters");
		free(self);
		return NT_EINVAL;
	}
	*out = &self->air.base;
	return NT_OK;
}

static size_t guards(const nt_instance *base, nt_guard *out, size_t max)
{
	const guarded *self = (const guarded *)base;
	if (max > 0)
		out[0] = (nt_guard){ NT_Q_ALTITUDE, self->boundary, "boundary" };
	return 1;
}

static const nt_plugin_desc desc = {
	.abi_major = NT_ABI_MAJOR,
	.abi_minor = NT_ABI_MINOR,
	.struct_size = sizeof desc,
	.kind = NT_KIND_ATMOSPHERE,
	.name = "guarded-atmo",
	.version = "0.0-test",
	.doc = "the thesis atmosphere with an event that changes nothing",
	.params = params,
	.create = create,
	.destroy = tp_destroy,
	.guards = guards,
	.ops = &tp_atmo_ops,
};

TP_ENTRY(desc)
