/* sensitivity.h - `nutate sensitivity CONFIG`: the derivatives of the
 * impact with respect to every dispersed input of [dispersion], by
 * central differences on one built model, and the impact covariance
 * they predict with the inputs' covariance (linear covariance), beside
 * what `nutate mc` finds by flying them all (docs/monte-carlo.md). */
#ifndef NUTATE_SENSITIVITY_H
#define NUTATE_SENSITIVITY_H

#include <signal.h>
#include <stdio.h>

#include "dispersion.h"
#include "nutate/nutate.h"
#include "apps.h" /* NT_APP_*: how a run ends */

typedef struct nt_sens_options {
	nutate_context *ctx;    /* required: the plugins */
	const nutate_doc *doc;  /* the config with -s applied; required */
	const char *config;     /* its name, for titles and messages */
	const char *output_dir; /* NULL: "sensitivity-out" */
	int plot;               /* run gnuplot on tornado.gp when found */
	FILE *out, *log;        /* the table, notes; NULL: none */
	const volatile sig_atomic_t *stop; /* NULL: never */
} nt_sens_options;

/* What the analysis predicts, for a caller that shows it beside a
 * campaign (nutate mc --linear): in the file's length unit. */
typedef struct nt_sens_result {
	size_t flights;
	double mean[2];  /* downrange, crossrange at the inputs' means */
	double sigma[2];
	double semi_major, semi_minor, orientation; /* 3 sigma; rad */
	double cep50, cep90; /* about the mean */
} nt_sens_result;

/* Fly the inputs' means and, for each input, +-1 sigma and +-sigma/2;
 * write DIR/sensitivity.csv (the derivatives, the effect of one sigma,
 * how far from linear), DIR/linear-covariance.ini (the predicted impact
 * statistics) and the tornado plot.  0; 1 with err when a flight did not
 * reach the ground or was stopped; NT_EINVAL with err for a bad config or
 * [dispersion] (nothing flies); NT_APP_UNWRITTEN with err when the
 * flights flew but the files could not all be written.  result (NULL:
 * none) gets the prediction. */
int nt_sensitivity_run(const nt_sens_options *o, nt_sens_result *result,
		       nutate_error *err);

/* The files nt_sensitivity_run writes in DIR, gnuplot's log of a failed
 * plot among them, removed (an analysis removes an earlier one's before
 * it writes its own, and a campaign --force replaces may have them from
 * a --linear of its own). */
void nt_sens_remove(const char *dir);

/* Whether every dispersed input of d (read from config) can be
 * differentiated: a sigma above 0.  NT_EINVAL with err naming the
 * config's line of the first that cannot: `nutate mc --linear` asks
 * before it flies the campaign. */
int nt_sens_check_inputs(const nt_dispersion *d, const char *config,
			 nutate_error *err);

#endif
