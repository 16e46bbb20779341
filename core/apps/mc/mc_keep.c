/* mc_keep.c - `nutate mc --keep`: the trajectories of chosen runs, flown
 * again after the campaign (their values are a function of the seed and
 * the run alone) into DIR/runs/run-I, each a `nutate run` directory. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "campaign.h"
#include "strlist.h"
#include "trajectory_file.h"

static const char *const by_names[] = { NULL, "downrange", "crossrange",
					"time", "speed", "miss" };

/* "worst N QUANTITY". */
static int parse_worst(const char *spec, nt_mc_keep *k, nutate_error *err)
{
	char what[32] = "";
	unsigned long n = 0;
	int used = 0;
	if (sscanf(spec, "worst %lu %31s%n", &n, what, &used) != 2 ||
	    spec[used] || n == 0 || n > NT_MC_KEEP_MAX)
		return nutate_error_set(err, "--keep '%s': expected 'worst N "
					"QUANTITY' with N from 1 to %d", spec,
					NT_MC_KEEP_MAX);
	for (int b = NT_KEEP_DOWNRANGE; b <= NT_KEEP_MISS; b++)
		if (strcmp(what, by_names[b]) == 0) {
			k->by = (nt_mc_keep_by)b;
			k->n = n;
			return 0;
		}
	return nutate_error_set(err, "--keep '%s': no quantity '%s' (downrange, "
				"crossrange, time, speed or miss)", spec, what);
}

/* "3,17,250": digits, separated by single commas. */
static int run_list(const char *s)
{
	int digits = 0;
	for (; *s; s++) {
		if (*s >= '0' && *s <= '9')
			digits++;
		else if (*s == ',' && digits)
			digits = 0;
		else
			return 0;
	}
	return digits > 0;
}

int nt_mc_keep_parse(const char *spec, nt_mc_keep *k, nutate_error *err)
{
	*k = (nt_mc_keep){ NT_KEEP_LISTED, 0, { 0 } };
	if (strncmp(spec, "worst", 5) == 0)
		return parse_worst(spec, k, err);
	for (const char *p = spec; run_list(spec) && *p; k->n++) {
		char *end;
		errno = 0;
		unsigned long long v = strtoull(p, &end, 10);
		if (errno || k->n == NT_MC_KEEP_MAX) {
			k->n = 0;
			break;
		}
		k->runs[k->n] = v;
		p = *end ? end + 1 : end;
	}
	if (k->n == 0)
		return nutate_error_set(err, "--keep '%s': expected run numbers "
					"of mc.csv separated by commas (3,17,250, "
					"at most %d) or 'worst N QUANTITY'", spec,
					NT_MC_KEEP_MAX);
	/* each run has one directory: a run listed twice would be flown
	 * into it twice, and counted twice */
	for (size_t i = 1; i < k->n; i++)
		for (size_t j = 0; j < i; j++)
			if (k->runs[i] == k->runs[j])
				return nutate_error_set(
					err, "--keep '%s': run %llu is listed "
					"twice", spec,
					(unsigned long long)k->runs[i]);
	return 0;
}

/* How far ok row i is from the mean (or the nominal impact, for miss). */
static double badness(const mc_results *r, nt_mc_keep_by by, size_t i)
{
	switch (by) {
	case NT_KEEP_DOWNRANGE:
		return fabs(r->x[i] - r->st.mean[0]);
	case NT_KEEP_CROSSRANGE:
		return fabs(r->y[i] - r->st.mean[1]);
	case NT_KEEP_TIME:
		return fabs(r->t[i] - r->mt);
	case NT_KEEP_SPEED:
		return fabs(r->v[i] - r->mv);
	default: {
		double cx = r->has_nominal ? r->nominal[0] : r->st.mean[0];
		double cy = r->has_nominal ? r->nominal[1] : r->st.mean[1];
		return hypot(r->x[i] - cx, r->y[i] - cy);
	}
	}
}

/* The n ok rows farthest out, by run (ties: the lower run first). */
static size_t worst_runs(const mc_results *r, const nt_mc_keep *k,
			 uint64_t *runs)
{
	size_t n = k->n < r->n_ok ? k->n : r->n_ok;
	unsigned char *taken = calloc(r->n_ok ? r->n_ok : 1, 1);
	for (size_t j = 0; j < n && taken; j++) {
		size_t best = r->n_ok;
		for (size_t i = 0; i < r->n_ok; i++)
			if (!taken[i] && (best == r->n_ok ||
					  badness(r, k->by, i) >
						  badness(r, k->by, best)))
				best = i;
		taken[best] = 1;
		runs[j] = r->run[best];
	}
	free(taken);
	return taken ? n : 0;
}

/* Run `run` flown again into dir: 1 when its files are there.  A run
 * whose model is refused (an error row of mc.csv) has none: said on the
 * log, not an error.  *rc gets -1, with err, when files could not be
 * written. */
static int keep_one(const campaign *cp, uint64_t run, const char *dir,
		    int *rc, nutate_error *err)
{
	double vals[NT_DISPERSION_MAX];
	nt_dispersion_draw(&cp->disp, run, vals);
	nutate_model *m = NULL;
	nutate_error merr = { 0 };
	if (mc_model_of_run(cp, run, vals, &m, &merr)) {
		fprintf(cp->log, "nutate: mc: --keep: run %llu has no files: "
			"its model is refused (%s)\n",
			(unsigned long long)run, merr.msg);
		return 0;
	}
	nutate_fly_options fo = { .stop = cp->opt->stop, .output_dir = dir };
	nutate_flight f;
	int frc = nutate_model_fly(m, &fo, &f, err);
	nutate_flight_clear(&f);
	nutate_model_free(m);
	/* a run that failed keeps its partial trajectory: that is its
	 * point; only files that could not be written are an error */
	if (frc == NT_EINVAL || frc == NT_EFAIL) {
		*rc = -1;
		return 0;
	}
	return 1;
}

int mc_keep_check(const campaign *cp, nutate_error *err)
{
	const nt_mc_keep *k = cp->opt->keep;
	for (size_t i = 0; k && k->by == NT_KEEP_LISTED && i < k->n; i++)
		if (k->runs[i] >= cp->runs)
			return nutate_error_set(err, "--keep: run %llu is not in "
						"this campaign of %zu runs (0 "
						"to %zu)",
						(unsigned long long)k->runs[i],
						cp->runs, cp->runs - 1);
	return 0;
}

int mc_keep_runs(const campaign *cp, const mc_results *r, nutate_error *err)
{
	const nt_mc_keep *k = cp->opt->keep;
	if (!k)
		return 0;
	uint64_t runs[NT_MC_KEEP_MAX];
	size_t n = k->by == NT_KEEP_LISTED ? k->n : worst_runs(r, k, runs);
	if (k->by == NT_KEEP_LISTED)
		memcpy(runs, k->runs, n * sizeof *runs);
	char *root = xprintf("%s/runs", cp->dir);
	mkdir(root, 0777);
	int rc = 0;
	size_t kept = 0;
	char *list = xstrdup("");
	for (size_t i = 0; rc == 0 && i < n; i++) {
		char *dir = xprintf("%s/run-%llu", root,
				    (unsigned long long)runs[i]);
		int got = keep_one(cp, runs[i], dir, &rc, err);
		if (got) { /* the line says which runs are there */
			char *more = xprintf("%s %llu", list,
					     (unsigned long long)runs[i]);
			free(list);
			list = more;
			kept++;
		}
		free(dir);
	}
	if (kept == 0) /* no run had files: no empty directory of them */
		rmdir(root);
	if (rc == 0 && kept)
		fprintf(cp->out, "kept: %zu run%s in %s/:%s\n", kept,
			kept == 1 ? "" : "s", root, list);
	else if (rc == 0)
		fprintf(cp->out, "kept: no run\n");
	free(list);
	free(root);
	return rc;
}

/* The run-N directories of DIR/runs (a replaced campaign's), and
 * DIR/runs when nothing else is in it; only the files a run writes go
 * (nutate_output_file). */
void mc_keep_clear(const campaign *cp)
{
	char *root = xprintf("%s/runs", cp->dir);
	DIR *d = opendir(root);
	for (struct dirent *e; d && (e = readdir(d));) {
		const char *n = e->d_name;
		if (strncmp(n, "run-", 4) || !n[4] ||
		    n[4 + strspn(n + 4, "0123456789")])
			continue;
		char *dir = xprintf("%s/%s", root, n);
		nt_flight_dir_remove(dir);
		free(dir);
	}
	if (d)
		closedir(d);
	rmdir(root);
	free(root);
}
