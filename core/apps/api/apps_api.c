/* apps_api.c - the public entry points of libnutate-apps (nutate/apps.h):
 * thin wrappers over the applications the nutate program runs. */
#include <stdio.h>
#include <string.h>

#include "apps.h"
#include "mc.h"
#include "nutate/apps.h"

NUTATE_APPS_API int nutate_apps_declare(nutate_context *ctx,
					nutate_error *err)
{
	nutate_error scratch = { 0 };
	if (!err)
		err = &scratch;
	if (!ctx)
		return nutate_error_set(err, "nutate_apps_declare: no context");
	/* Declare on a context that may hold some sections already (a
	 * binding's own declarations): the sections it lacks only. */
	for (const nt_app_format *f = nt_apps_formats(); f->name; f++) {
		if (strcmp(f->name, "dispersion") != 0 || !f->sections)
			continue;
		for (const nutate_section_info *s = f->sections; s->name;
		     s++) {
			int known = 0;
			for (size_t i = 0; i < nutate_declared_count(ctx); i++)
				if (strcmp(nutate_declared_get(ctx, i)->name,
					   s->name) == 0)
					known = 1;
			if (!known && nutate_context_declare(ctx, s, err))
				return NT_EINVAL;
		}
	}
	return 0;
}

/* The campaign's files write numbers as nutate mc writes them, with a
 * decimal point, and its flights round as nutate mc's, whatever locale
 * and rounding the calling program set. */
typedef struct mc_call {
	const char *config;
	const nt_mc_options *opt;
	nutate_error *err;
} mc_call;

static int mc_in_library_scope(void *arg)
{
	const mc_call *c = arg;
	return nt_mc_run(c->config, c->opt, c->err);
}

NUTATE_APPS_API int nutate_mc_run(nutate_context *ctx, const char *config,
				  const nutate_mc_options *opt,
				  nutate_error *err)
{
	nutate_error scratch = { 0 };
	if (!err)
		err = &scratch;
	if (!ctx || !config || !opt)
		return nutate_error_set(err, "nutate_mc_run: needs a context, "
					"a config and options"), 2;
	if (!opt->output_dir || !*opt->output_dir)
		return nutate_error_set(err, "nutate_mc_run: needs an output "
					"directory"), 2;
	if (opt->n_overrides && !opt->overrides)
		return nutate_error_set(err, "nutate_mc_run: %zu overrides "
					"and no array", opt->n_overrides), 2;
	FILE *devnull = NULL;
	if (!opt->log || !opt->out) {
		devnull = fopen("/dev/null", "w");
		if (!devnull)
			return nutate_error_set(err, "/dev/null: cannot open "
						"it"), 2;
	}
	nt_mc_options o = {
		.ctx = ctx,
		.runs = opt->runs,
		.workers = opt->jobs ? opt->jobs : 1,
		.output_dir = opt->output_dir,
		.overrides = opt->overrides,
		.n_overrides = opt->n_overrides,
		.plot = 0,
		.progress = 0,
		.log = opt->log ? opt->log : devnull,
		.out = opt->out ? opt->out : devnull,
		.stop = opt->stop,
		.resume = opt->resume,
		.force = opt->force,
		.api = 1,
	};
	mc_call call = { config, &o, err };
	int rc = nutate_in_library_scope(mc_in_library_scope, &call);
	if (devnull)
		fclose(devnull);
	return rc;
}
