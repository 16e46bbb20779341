/* campaign.c - a Monte Carlo campaign through libnutate-apps, as
 * `nutate mc CONFIG -n RUNS -o DIR --no-plot` flies it (docs/embedding.md,
 * section 10).
 *
 *   cc campaign.c $(pkg-config --cflags --libs nutate-apps) -o campaign
 *   ./campaign configs/mc/steep-low.ini 20 mc-out
 */
#include <stdio.h>
#include <stdlib.h>

#include <nutate/apps.h>

int main(int argc, char **argv)
{
	if (argc != 4) {
		fprintf(stderr, "usage: %s CONFIG.ini RUNS DIR\n", argv[0]);
		return 2;
	}
	nutate_context *ctx = NULL;
	nutate_error err = { 0 };
	/* The plugins, and the sections the applications read
	 * ([dispersion]), declared before anything is built. */
	if (nutate_context_new(&ctx, NULL, &err) ||
	    nutate_apps_declare(ctx, &err)) {
		fprintf(stderr, "campaign: %s\n", err.msg);
		nutate_context_free(ctx);
		return 2;
	}
	/* Zeroed, then what is needed: the runs, the directory, the
	 * summary that `nutate mc` prints, printed here too. */
	nutate_mc_options opt = { 0 };
	opt.runs = strtoul(argv[2], NULL, 10);
	opt.jobs = 1;
	opt.output_dir = argv[3];
	opt.out = stdout;
	opt.force = 1; /* replace a campaign an earlier run left there */
	int rc = nutate_mc_run(ctx, argv[1], &opt, &err);
	if (rc >= 2) /* refused (nothing flew), or its files not written */
		fprintf(stderr, "campaign: %s\n", err.msg);
	else if (rc == 1)
		fprintf(stderr, "campaign: stopped, or the nominal run "
				"failed: see %s/mc.csv\n", argv[3]);
	nutate_context_free(ctx);
	return rc;
}
