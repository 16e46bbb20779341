/* mc_until.c - `nutate mc --until 'STAT rel P%'`: fly the campaign in
 * steps and stop once the 95 % bootstrap interval of STAT is within P %
 * of its value (see mc.h).  The steps end at fixed run counts (1000,
 * 2000, ... 10,000, then 10 % more each, rounded to 1000), and each
 * check reads only the rows below its count, so where a campaign stops
 * depends on its seed and rows alone: not on -j, ranks or a resume. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign.h"

static const char *const stat_names[NT_MC_INTERVALS] = {
	"mean_downrange", "mean_crossrange", "cep50", "cep90", "semi_major",
	"semi_minor"
};

int nt_mc_until_parse(const char *spec, nt_mc_until *u, nutate_error *err)
{
	char stat[32] = "";
	double p = 0;
	int used = 0;
	*u = (nt_mc_until){ 0 };
	if (sscanf(spec, "%31s rel %lf%%%n", stat, &p, &used) != 2 ||
	    spec[used] || !(p > 0 && p < 100))
		return nutate_error_set(err, "--until '%s': expected 'STAT rel "
					"P%%' with P above 0 and below 100, "
					"e.g. 'cep90 rel 1%%'", spec);
	for (int q = 0; q < NT_MC_INTERVALS; q++)
		if (strcmp(stat, stat_names[q]) == 0) {
			u->stat = q;
			u->rel = p / 100;
			snprintf(u->text, sizeof u->text, "%s rel %g %%",
				 stat_names[q], p);
			return 0;
		}
	return nutate_error_set(err, "--until '%s': no statistic '%s' (cep50, "
				"cep90, semi_major, semi_minor, "
				"mean_downrange or mean_crossrange)", spec,
				stat);
}

/* The run count of the step after b. */
static size_t next_step(size_t b)
{
	if (b < 10000)
		return b + 1000;
	size_t n = (size_t)ceil((double)b * 1.1 / 1000) * 1000;
	return n > b ? n : b + 1000;
}

/* Rank 0: the interval's half width over the statistic's value, from the
 * rows below runs (NAN when undefined: fewer than 2 ok impacts). */
static double relative_width(campaign *cp, size_t runs, double *value)
{
	size_t all = cp->runs;
	cp->runs = runs; /* the rows below the step only */
	mc_results r;
	int bad = mc_results_gather(cp, &r);
	cp->runs = all;
	const nt_mc_until *u = cp->opt->until;
	double v[NT_MC_INTERVALS] = { r.st.mean[0], r.st.mean[1],
				      r.st.cep50_mean, r.st.cep90_mean,
				      r.st.semi_major, r.st.semi_minor };
	double w = bad ? NAN : (r.ci.hi[u->stat] - r.ci.lo[u->stat]) / 2;
	*value = v[u->stat];
	mc_results_free(&r);
	return w / fabs(*value);
}

/* Drop the rows from runs on: the campaign ends there. */
static void truncate_runs(campaign *cp, size_t runs)
{
	for (size_t i = runs; cp->lines && i < cp->runs; i++) {
		free(cp->lines[i]);
		cp->lines[i] = NULL;
	}
	cp->runs = runs;
}

int mc_fly_until(campaign *cp, const uint64_t *pending, size_t np,
		 nutate_error *err)
{
	const nt_mc_comm *c = cp->comm;
	size_t done = 0;
	for (size_t b = 1000;; b = next_step(b)) {
		size_t step = b < cp->runs ? b : cp->runs, k = done;
		while (k < np && pending[k] < step)
			k++;
		if (mc_fly_pending(cp, pending + done, k - done, err))
			return -1;
		done = k;
		int met = 0;
		double value = NAN, rel = NAN;
		if (cp->rank == 0) {
			rel = relative_width(cp, step, &value);
			met = rel <= cp->opt->until->rel;
		}
		if (c->bcast(c->ctx, &met, sizeof met))
			return nutate_error_set(err, "MPI broadcast failed");
		if (met || step == cp->runs || mc_stop_asked(cp)) {
			cp->until_met = met;
			cp->until_rel = rel;
			truncate_runs(cp, step);
			return 0;
		}
	}
}
