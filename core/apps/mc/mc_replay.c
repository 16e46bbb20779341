/* mc_replay.c - one run of a campaign as a plain run (`nutate mc
 * --replay I`): the overrides that set its drawn values. */
#include <stdlib.h>
#include <string.h>

#include "dispersion.h"
#include "mc.h"

int nt_mc_run_overrides(const nutate_doc *doc, nutate_context *ctx,
			uint64_t run, char **text, size_t *n,
			nutate_error *err)
{
	nt_dispersion d;
	*text = NULL;
	*n = 0;
	if (nt_dispersion_read(&d, doc, ctx, err))
		return NT_EINVAL;
	int rc = 0;
	if (d.n == 0) {
		rc = nutate_error_set(err, "no run to replay: "
				      NT_DISPERSION_NONE);
	} else {
		double vals[NT_DISPERSION_MAX];
		size_t len = 1025 * d.n;
		nt_dispersion_draw(&d, run, vals);
		*text = malloc(len);
		if (!*text)
			rc = nutate_error_set(err, "out of memory");
		else if (nt_dispersion_overrides(&d, vals, *text, len, n))
			rc = nutate_error_set(err, "the overrides of run %llu "
					      "are too long",
					      (unsigned long long)run);
	}
	nt_dispersion_free(&d);
	if (rc) {
		free(*text);
		*text = NULL;
		*n = 0;
		return NT_EINVAL;
	}
	return 0;
}
