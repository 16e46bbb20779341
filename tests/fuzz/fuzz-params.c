/* fuzz-params.c - plugin parameter validation with the real plugins.
 *
 * The plugins are dlopen()ed once, as nutate does (nt_registry_init and
 * nt_registry_scan: $NUTATE_PLUGIN_PATH first).  Input: key = value
 * lines, read as the body of a section "[s]" (further "[NAME]" lines open
 * more sections).  Every section is validated with nt_config_build against
 * every plugin's declared table, exactly as model.c does for the section
 * that names the plugin ("plugin" being the extra key); when it passes and
 * the section's "plugin" key names that plugin, the plugin's create() runs
 * on it through a host table like the core's, and the instance is
 * destroyed again.  (Creating only the named plugin keeps the expensive
 * ones, such as us1976's table building, out of most executions.)
 *
 * Invariants, besides the sanitizers' memory and UB checks:
 *  - a failure of validation or of create() comes with a message;
 *  - a validated REAL or VECTOR value is finite and in its declared range;
 *  - create() either fails with no instance or succeeds with one;
 *  - with no plugin found, the target aborts: replaying the corpus against
 *    nothing must not pass. */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <math.h>
#include <stdarg.h>
#include <string.h>

#include "config.h"
#include "ini_file.h"
#include "loader.h"
#include "units.h"

#include "fuzz.h"

#define MAX_INPUT (16 * 1024)

static nt_registry registry;
static nt_vehicle vehicle;
static nt_planet planet;
static nt_host host;

static int host_parse_quantity(const nt_host *h, const char *text,
			       const char *unit, double *si, const char **rest,
			       nt_err *err)
{
	(void)h;
	int rc = nt_quantity_parse(text, unit, si, 1, rest, err->msg,
				   sizeof err->msg);
	if (rc)
		FUZZ_CHECK(err->msg[0]);
	else
		FUZZ_CHECK(isfinite(*si));
	return rc ? NT_EINVAL : 0;
}

static void host_log(const nt_host *h, int level, const char *plugin,
		     const char *fmt, ...)
{
	char buf[1024];
	va_list ap;
	(void)h, (void)level, (void)plugin;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
}

/* The thesis body and planet (configs/thesis/steep-low.ini), in SI. */
static void init_host(void)
{
	const double ft = 0.3048, slug = 14.593902937206364;
	const double i_diag[3] = { 8.0, 63.9, 64.1 };
	vehicle.mass = 50 * slug;
	vehicle.length = 8 * ft;
	vehicle.diameter = 2 * ft;
	for (int i = 0; i < 3; i++) {
		vehicle.inertia[i][i] = i_diag[i] * slug * ft * ft;
		vehicle.inertia_inv[i][i] = 1 / vehicle.inertia[i][i];
	}
	planet.radius = 2.089997e7 * ft;
	planet.gm = 1.4115668498e16 * ft * ft * ft;
	host = (nt_host){
		.struct_size = sizeof host,
		.abi_minor = NT_ABI_MINOR,
		.vehicle = &vehicle,
		.planet = &planet,
		.get_real = nt_config_get_real,
		.get_vector = nt_config_get_vector,
		.get_int = nt_config_get_int,
		.get_bool = nt_config_get_bool,
		.get_string = nt_config_get_string,
		.count = nt_config_count,
		.get_string_at = nt_config_get_string_at,
		.get_real_at = nt_config_get_real_at,
		.get_vector_at = nt_config_get_vector_at,
		.get_int_at = nt_config_get_int_at,
		.get_bool_at = nt_config_get_bool_at,
		.section = nt_config_section,
		.parse_quantity = host_parse_quantity,
		.log = host_log,
		.refuse_key = nt_config_refuse_key,
	};
}

static void init_registry(void)
{
	nt_err err = { { 0 } };
	if (nt_registry_init(&registry, &err) ||
	    nt_registry_scan(&registry, &err)) {
		fprintf(stderr, "fuzz-params: %s\n", err.msg);
		abort();
	}
	if (registry.n == 0) {
		fprintf(stderr, "fuzz-params: no plugin found; set "
			"NUTATE_PLUGIN_PATH to the built plugins\n");
		abort();
	}
	for (size_t i = 0; i < registry.n_broken; i++)
		fprintf(stderr, "fuzz-params: skipped %s\n", registry.broken[i]);
	init_host();
}

static void check_values(const nt_config *c, const nt_param *params)
{
	for (size_t k = 0; params && params[k].key; k++) {
		const nt_param *p = &params[k];
		double v[NT_MAX_VECTOR];
		size_t n = p->type == NT_P_VECTOR ? p->count : 1;
		if (p->type == NT_P_REAL ? nt_config_get_real(c, p->key, v)
		    : p->type == NT_P_VECTOR
			    ? nt_config_get_vector(c, p->key, v, n)
			    : 1)
			continue;
		for (size_t i = 0; i < n; i++) {
			FUZZ_CHECK(isfinite(v[i]));
			if (p->flags & NT_P_RANGE)
				FUZZ_CHECK(v[i] >= p->min && v[i] <= p->max);
		}
	}
}

static void try_plugin(nt_ini *ini, const char *section,
		       const nt_plugin_entry *pe)
{
	const nt_plugin_desc *d = pe->desc;
	nt_config *cfg;
	nt_err err = { { 0 } };
	char owner[128];
	snprintf(owner, sizeof owner, "plugin '%s'", d->name);
	if (nt_config_build(&cfg, ini, section, d->params, owner, "plugin",
			    &err)) {
		FUZZ_CHECK(err.msg[0] && !cfg);
		return;
	}
	check_values(cfg, d->params);
	const nt_ini_entry *named = nt_ini_get(ini, section, "plugin", 0);
	if (!named || strcmp(named->value, d->name) != 0) {
		nt_config_free(cfg);
		return;
	}
	nt_instance *inst = NULL;
	err.msg[0] = '\0';
	int rc = d->create(&host, cfg, &inst, &err);
	if (rc) {
		FUZZ_CHECK(err.msg[0]);
		FUZZ_CHECK(inst == NULL);
	} else {
		FUZZ_CHECK(inst != NULL);
		inst->desc = d;
		inst->host = &host;
		if (d->guards) {
			nt_guard g[64];
			size_t n = d->guards(inst, g, 64);
			for (size_t i = 0; i < n && i < 64; i++)
				FUZZ_CHECK(g[i].name && isfinite(g[i].threshold));
		}
		d->destroy(inst);
	}
	nt_config_free(cfg);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	if (!registry.dirs)
		init_registry();
	if (size > MAX_INPUT)
		return 0;
	char *body = fuzz_strdup(data, size);
	size_t len = strlen(body);
	char *text = malloc(len + 5);
	if (!text)
		abort();
	memcpy(text, "[s]\n", 4);
	memcpy(text + 4, body, len + 1);
	free(body);
	nt_ini ini;
	nt_err err = { { 0 } };
	if (nt_ini_read(&ini, "fuzz.ini", text, &err) == 0) {
		for (size_t s = 0; s < ini.n_sections; s++)
			for (size_t i = 0; i < registry.n; i++)
				try_plugin(&ini, ini.sections[s],
					   registry.plugins[i]);
	} else {
		FUZZ_CHECK(err.msg[0]);
	}
	nt_ini_free(&ini);
	free(text);
	return 0;
}
