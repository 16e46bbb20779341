/* repeat_real.c - the thesis atmosphere with a repeatable number key,
 * `layer` (an altitude, at least 0 ft), read with the ABI 1.2 getters.
 * create() fails, saying why, if the host misreads it: get_real on the
 * repeatable key must be refused, get_real_at must give every value. */
#include "../common.h"

static const nt_param params[] = {
	TP_ATMO_PARAMS,
	{ .key = "layer", .type = NT_P_REAL, .unit = "ft",
	  .flags = NT_P_REPEATABLE | NT_P_RANGE, .min = 0, .max = INFINITY,
	  .doc = "repeatable: an altitude (unused)" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	*out = NULL;
	if (!NT_HOST_HAS_AT(host)) {
		snprintf(err->msg, sizeof err->msg, "needs an ABI 1.2 host");
		return NT_EINVAL;
	}
	double v;
	size_t n = host->count(cfg, "layer");
	if (n > 0 && host->get_real(cfg, "layer", &v) == 0) {
		snprintf(err->msg, sizeof err->msg, "get_real accepted the "
			 "repeatable key 'layer' (%g)", v);
		return NT_EFAIL;
	}
	for (size_t i = 0; i < n; i++)
		if (host->get_real_at(cfg, "layer", i, &v) || !isfinite(v) ||
		    v < 0) {
			snprintf(err->msg, sizeof err->msg, "layer %zu misread",
				 i + 1);
			return NT_EFAIL;
		}
	if (host->get_real_at(cfg, "layer", n, &v) == 0) {
		snprintf(err->msg, sizeof err->msg, "layer %zu of %zu read",
			 n + 1, n);
		return NT_EFAIL;
	}
	return tp_atmo_create(host, cfg, out, err);
}

static const nt_plugin_desc desc =
	TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),
		NT_KIND_ATMOSPHERE, "repeat-real", params, create,
		&tp_atmo_ops);

TP_ENTRY(desc)
