/* loaded_atmo.c - the thesis atmosphere with code of its own that writes
 * numbers as text where the program's locale could reach it
 * (test_call_scope.c: each with a point, whatever that locale): the
 * default of its key `mark` is text written when the file is loaded (as
 * a C++ plugin's static objects would be), destroy() logs a number, and
 * when the file is unloaded it writes one into the file
 * $NUTATE_TEST_UNLOADED names. */
#include "../common.h"

typedef struct loaded {
	tp_atmo air; /* first: tp_atmo_eval reads it */
	const nt_host *host;
} loaded;

static char mark_default[32];

__attribute__((constructor)) static void on_load(void)
{
	snprintf(mark_default, sizeof mark_default, "%.1f ft", 13000.0);
}

__attribute__((destructor)) static void on_unload(void)
{
	const char *path = getenv("NUTATE_TEST_UNLOADED");
	FILE *f = path ? fopen(path, "w") : NULL;
	if (f) {
		fprintf(f, "%.1f\n", 1.5);
		fclose(f);
	}
}

static const nt_param params[] = {
	TP_ATMO_PARAMS,
	{ .key = "mark", .type = NT_P_REAL, .unit = "ft",
	  .default_value = mark_default, .doc = "an altitude of no use" },
	{ 0 },
};

static int create(const nt_host *host, const nt_config *cfg,
		  nt_instance **out, nt_err *err)
{
	loaded *self = calloc(1, sizeof *self);
	if (!self)
		return snprintf(err->msg, sizeof err->msg, "out of memory"),
		       NT_ENOMEM;
	if (tp_atmo_read(host, cfg, &self->air, err))
		return free(self), NT_EINVAL;
	self->host = host;
	*out = &self->air.base;
	return NT_OK;
}

static void destroy(nt_instance *base)
{
	loaded *self = (loaded *)base;
	if (self)
		self->host->log(self->host, NT_LOG_INFO, "loaded-atmo",
				"destroyed; halving altitude %.1f ft",
				self->air.halving_altitude / TP_FT);
	free(self);
}

static const nt_plugin_desc desc = TP_ATMO_DESC_OF(
	"loaded-atmo", "the thesis atmosphere, numbers as text when loaded, "
		       "destroyed and unloaded", params, create, destroy);

TP_ENTRY(desc)
