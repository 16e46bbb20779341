/* mc_bootstrap.c - confidence intervals of a footprint's statistics by
 * the bootstrap (see mc.h): each resample draws n impacts with
 * replacement, its draws a function of (seed, resample, k) alone, so
 * the intervals are the same for any split of the campaign. */
#include <math.h>
#include <stdlib.h>

#include "mc.h"

int nt_mc_bootstrap(const double *x, const double *y, size_t n,
		    uint64_t seed, int resamples, nt_mc_intervals *ci)
{
	*ci = (nt_mc_intervals){ .resamples = resamples };
	for (int q = 0; q < NT_MC_INTERVALS; q++)
		ci->lo[q] = ci->hi[q] = NAN;
	if (n < 2 || resamples < 2)
		return 0;
	double *xb = malloc(n * sizeof *xb), *yb = malloc(n * sizeof *yb);
	double *r2 = malloc(2 * n * sizeof *r2); /* scratch */
	double *v = malloc((size_t)resamples * NT_MC_INTERVALS * sizeof *v);
	int rc = xb && yb && r2 && v ? 0 : -1;
	uint64_t stream = nt_rng_stream("bootstrap");
	nt_mc_windows win;
	if (rc == 0)
		nt_mc_interval_windows(x, y, n, r2, &win);
	for (int b = 0; rc == 0 && b < resamples; b++) {
		/* the resample's key folded once, its n draws from it */
		uint64_t key = nt_rng_key(seed, (uint64_t)b, stream);
		for (size_t k = 0; k < n; k++) {
			double u = nt_rng_uniform_at(key, k);
			size_t i = (size_t)(u * (double)n);
			i = i < n ? i : n - 1;
			xb[k] = x[i], yb[k] = y[i];
		}
		double w[NT_MC_INTERVALS];
		nt_mc_interval_statistics(xb, yb, n, r2, &win, w);
		for (int q = 0; q < NT_MC_INTERVALS; q++)
			v[(size_t)q * (size_t)resamples + (size_t)b] = w[q];
	}
	/* the 2.5 % and 97.5 % points of each statistic's resamples */
	for (int q = 0; rc == 0 && q < NT_MC_INTERVALS; q++) {
		double *vq = v + (size_t)q * (size_t)resamples;
		ci->lo[q] = nt_mc_quantile(vq, (size_t)resamples, 0.025);
		ci->hi[q] = nt_mc_quantile(vq, (size_t)resamples, 0.975);
	}
	free(xb), free(yb), free(r2), free(v);
	return rc;
}
