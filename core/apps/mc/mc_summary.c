/* mc_summary.c - the statistics of a campaign's rows as mc.csv has them,
 * written to mc-summary.ini and printed (see mc.h, docs/monte-carlo.md,
 * "The files"). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "campaign.h"
#include "strlist.h"

#define DEG (180 / M_PI)

/* The writer of [impact], [cep] and [ellipse]: `inf` gets the first key
 * whose value is infinite, which fails the file (a result file holds no
 * inf); `why` says why a statistic is undefined (NaN): the key is
 * written empty, followed by the reason as a comment. */
typedef struct {
	FILE *f;
	const char *why;
	const char *inf;
} sum_out;

static void summary_num(sum_out *o, const char *key, double v,
			const char *unit)
{
	if (isinf(v) && !o->inf)
		o->inf = key;
	if (isnan(v))
		fprintf(o->f, "%s = ; undefined: %s\n", key, o->why);
	else
		fprintf(o->f, "%s = %.10g%s%s\n", key, v,
			unit && *unit ? " " : "", unit ? unit : "");
}

static void mean_sigma(const double *v, size_t n, double *m, double *s)
{
	*m = nt_mc_mean(v, n);
	double q = 0;
	for (size_t i = 0; i < n; i++)
		q += (v[i] - *m) * (v[i] - *m);
	*s = n > 1 ? sqrt(q / (double)(n - 1)) : NAN;
}

int mc_results_gather(const campaign *cp, mc_results *r)
{
	*r = (mc_results){ 0 };
	size_t n = cp->runs ? cp->runs : 1;
	r->x = malloc(n * sizeof *r->x);
	r->y = malloc(n * sizeof *r->y);
	r->t = malloc(n * sizeof *r->t);
	r->v = malloc(n * sizeof *r->v);
	r->run = malloc(n * sizeof *r->run);
	if (!r->x || !r->y || !r->t || !r->v || !r->run)
		return -1;
	for (size_t i = 0; i < cp->runs; i++) {
		int status;
		double v[N_OUT];
		if (!cp->lines[i] ||
		    mc_csv_parse(cp, cp->lines[i], &status, v))
			continue;
		r->n_rows++;
		r->count[status]++;
		if (status != NT_OUTCOME_OK)
			continue;
		r->run[r->n_ok] = i;
		r->t[r->n_ok] = v[0];
		r->x[r->n_ok] = v[3];
		r->y[r->n_ok] = v[4];
		r->v[r->n_ok++] = v[5];
	}
	if (cp->nominal.status == NT_OUTCOME_OK) {
		double v[N_OUT];
		mc_out_values(cp, &cp->nominal, v);
		r->nominal[0] = mc_as_written(v[3], 3);
		r->nominal[1] = mc_as_written(v[4], 4);
		r->has_nominal = 1;
	}
	mean_sigma(r->t, r->n_ok, &r->mt, &r->st_t);
	mean_sigma(r->v, r->n_ok, &r->mv, &r->st_v);
	return nt_mc_statistics(r->x, r->y, r->n_ok,
				r->has_nominal ? r->nominal : NULL, 3,
				&r->st) ||
	       nt_mc_bootstrap(r->x, r->y, r->n_ok, cp->disp.seed,
			       NT_MC_RESAMPLES, &r->ci);
}

static const char *const ci_keys[NT_MC_INTERVALS] = {
	"mean_downrange", "mean_crossrange", "cep50_mean", "cep90_mean",
	"semi_major", "semi_minor"
};

/* [confidence]: each interval as "LO HI UNIT". */
static void write_intervals(FILE *f, const campaign *cp, const mc_results *r)
{
	const nt_mc_intervals *ci = &r->ci;
	fprintf(f, "\n[confidence]         ; 95 %% intervals, %d bootstrap "
		"resamples of the ok impacts (seeded by the campaign)\n"
		"resamples = %d\n", ci->resamples, ci->resamples);
	if (cp->opt->until)
		fprintf(f, "until = %s\nuntil_met = %s\n", cp->opt->until->text,
			cp->until_met ? "yes" : "no");
	for (int q = 0; q < NT_MC_INTERVALS; q++)
		if (isnan(ci->lo[q]))
			fprintf(f, "%s = ; undefined: fewer than 2 ok "
				"impacts\n", ci_keys[q]);
		else
			fprintf(f, "%s = %.10g %.10g %s\n", ci_keys[q],
				ci->lo[q], ci->hi[q], mc_len_unit(cp));
}

void mc_results_free(mc_results *r)
{
	free(r->x), free(r->y), free(r->t), free(r->v), free(r->run);
}

static const char *const count_keys[NT_OUTCOME_INTERRUPTED] = {
	"ok", "unstable", "failed", "error", "no_impact"
};

/* s as one value of mc-summary.ini (nutate_quote_ini: written as it
 * is when inih reads it back unchanged, else in double quotes). */
static void ini_text(FILE *f, const char *s)
{
	size_t len = strlen(s);
	int n = nutate_quote_ini(NULL, 0, s, len);
	if (n < 0)
		return;
	char *q = xrealloc(NULL, (size_t)n + 1);
	nutate_quote_ini(q, (size_t)n + 1, s, len);
	fputs(q, f);
	free(q);
}

/* [campaign], [status] and [nominal]. */
static void write_runs(FILE *f, const campaign *cp, const mc_results *r)
{
	const char *l = mc_len_unit(cp);
	char lv[16];
	snprintf(lv, sizeof lv, "%s/s", l);
	fprintf(f, "; nutate mc: the statistics of mc.csv "
		"(docs/monte-carlo.md)\n");
	fprintf(f, "; downrange and crossrange: along and to the right of "
		"the nominal ground track\n\n[campaign]\n");
	fputs("config = ", f);
	ini_text(f, cp->config);
	fprintf(f, "\nruns = %zu\nseed = %llu\nrows = %zu\n", cp->runs,
		(unsigned long long)cp->disp.seed, r->n_rows);
	fprintf(f, "dispersed =");
	for (size_t j = 0; j < cp->disp.n; j++)
		fprintf(f, " %s", cp->disp.p[j].name);
	fprintf(f, "\nunits = %s\n\n[status]             ; failures by "
		"reason\n", cp->imperial ? "imperial" : "si");
	for (int k = 0; k < NT_OUTCOME_INTERRUPTED; k++)
		fprintf(f, "%s = %zu\n", count_keys[k], r->count[k]);
	fprintf(f, "not_run = %zu\n\n[nominal]            ; the "
		"undispersed run\n", cp->runs - r->n_rows);
	fprintf(f, "status = %s\n", nt_outcome_name(cp->nominal.status));
	if (cp->nominal.status == NT_OUTCOME_OK) {
		double v[N_OUT];
		mc_out_values(cp, &cp->nominal, v);
		static const char *const keys[N_OUT] = {
			"time", "latitude", "longitude", "downrange",
			"crossrange", "speed" };
		const char *units[N_OUT] = { "s", "deg", "deg", l, l, lv };
		for (int k = 0; k < N_OUT; k++) {
			char b[64];
			nutate_format_f(b, sizeof b, v[k], mc_out_decimals[k]);
			fprintf(f, "%s = %s %s\n", keys[k], b, units[k]);
		}
	} else {
		fputs("message = ", f);
		ini_text(f, cp->nominal.message);
		fputc('\n', f);
	}
}

/* [impact], [cep] and [ellipse]; the key of an infinite value, or NULL. */
static const char *write_impacts(FILE *f, const campaign *cp,
				 const mc_results *r)
{
	const char *l = mc_len_unit(cp);
	char l2[16], lv[16];
	snprintf(l2, sizeof l2, "%s^2", l);
	snprintf(lv, sizeof lv, "%s/s", l);
	const nt_mc_stats *s = &r->st;
	const char *few = s->n ? "fewer than 2 ok impacts" : "no ok impact";
	sum_out o = { f, few, NULL };
	fprintf(f, "\n[impact]             ; over the runs with status ok\n"
		"n = %zu\n", s->n);
	summary_num(&o, "mean_downrange", s->mean[0], l);
	summary_num(&o, "mean_crossrange", s->mean[1], l);
	summary_num(&o, "sigma_downrange", s->sigma[0], l);
	summary_num(&o, "sigma_crossrange", s->sigma[1], l);
	if (isnan(s->cov[0]))
		fprintf(f, "covariance = ; undefined: %s\n", few);
	else
		fprintf(f, "covariance = %.10g %.10g %.10g %s  ; xx xy yy\n",
			s->cov[0], s->cov[1], s->cov[2], l2);
	for (int k = 0; k < 3; k++)
		if (isinf(s->cov[k]) && !o.inf)
			o.inf = "covariance";
	if (s->n >= 2)
		o.why = "a sigma is 0";
	summary_num(&o, "correlation", s->correlation, "");
	o.why = few;
	summary_num(&o, "mean_time", r->mt, "s");
	summary_num(&o, "sigma_time", r->st_t, "s");
	summary_num(&o, "mean_speed", r->mv, lv);
	summary_num(&o, "sigma_speed", r->st_v, lv);
	fprintf(f, "\n[cep]                ; radius holding 50 %% and 90 %% "
		"of the impacts\n");
	summary_num(&o, "cep50_mean", s->cep50_mean, l);
	summary_num(&o, "cep90_mean", s->cep90_mean, l);
	if (s->n)
		o.why = "the nominal run has no impact";
	summary_num(&o, "cep50_nominal", s->cep50_nominal, l);
	summary_num(&o, "cep90_nominal", s->cep90_nominal, l);
	o.why = few;
	fprintf(f, "\n[ellipse]            ; the 3-sigma footprint about the "
		"mean\nsigmas = 3\n");
	summary_num(&o, "semi_major", s->semi_major, l);
	summary_num(&o, "semi_minor", s->semi_minor, l);
	if (s->n >= 2)
		o.why = "the impacts have no spread";
	summary_num(&o, "orientation", s->orientation * DEG, "deg");
	if (s->n >= 2)
		o.why = "the covariance is singular";
	summary_num(&o, "inside", s->inside, "");
	return o.inf;
}

/* [linear]: the prediction of --linear, in [impact]'s, [cep]'s and
 * [ellipse]'s names. */
static void write_linear(FILE *f, const campaign *cp, const mc_results *r)
{
	if (!r->has_linear)
		return;
	const nt_sens_result *L = &r->lin;
	const char *l = mc_len_unit(cp);
	fprintf(f, "\n[linear]             ; the footprint the inputs' "
		"covariance predicts through the derivatives (nutate "
		"sensitivity, %zu flights)\nflights = %zu\n", L->flights,
		L->flights);
	fprintf(f, "mean_downrange = %.10g %s\nmean_crossrange = %.10g %s\n"
		"sigma_downrange = %.10g %s\nsigma_crossrange = %.10g %s\n"
		"cep50_mean = %.10g %s\ncep90_mean = %.10g %s\n"
		"semi_major = %.10g %s\nsemi_minor = %.10g %s\n"
		"orientation = %.10g deg\n", L->mean[0], l, L->mean[1], l,
		L->sigma[0], l, L->sigma[1], l, L->cep50, l, L->cep90, l,
		L->semi_major, l, L->semi_minor, l, L->orientation * DEG);
}

/* [inputs]: correlations and slopes, numbers only (units in the
 * comment: the slopes are per unit of each input). */
static void write_inputs(FILE *f, const campaign *cp, const mc_results *r)
{
	mc_fit fit;
	mc_input_fit(cp, r, &fit);
	const char *l = mc_len_unit(cp);
	fprintf(f, "\n[inputs]             ; over the ok runs: each input's "
		"correlation with the downrange and the crossrange, then the "
		"slopes (%s per unit of the input) of a least-squares fit of "
		"each on all the inputs\n", l);
	if (!fit.n) {
		fprintf(f, "rows = ; undefined: fewer ok runs than inputs + 2\n");
		return;
	}
	fprintf(f, "rows = %zu\n", fit.n);
	for (size_t j = 0; j < cp->disp.n; j++) {
		fprintf(f, "%s =", cp->disp.p[j].name);
		double v[4] = { fit.corr[j][0], fit.corr[j][1], fit.slope[j][0],
				fit.slope[j][1] };
		for (int k = 0; k < 4; k++)
			fprintf(f, isnan(v[k]) ? " -" : " %.6g", v[k]);
		fprintf(f, "  ; per %s\n", *cp->disp.p[j].unit
						? cp->disp.p[j].unit : "1");
	}
	fprintf(f, "r2 =");
	for (int o = 0; o < 2; o++) /* none when that coordinate has no spread */
		fprintf(f, isnan(fit.r2[o]) ? " -" : " %.6f", fit.r2[o]);
	fprintf(f, "  ; of the downrange and crossrange fits\n");
}

int mc_write_summary(const campaign *cp, const mc_results *r,
		     nutate_error *err)
{
	char *path = xprintf("%s/mc-summary.ini", cp->dir), *tmp;
	FILE *f = mc_file_open(path, &tmp, err);
	if (!f) {
		free(path);
		return -1;
	}
	write_runs(f, cp, r);
	const char *inf = write_impacts(f, cp, r);
	write_intervals(f, cp, r);
	write_linear(f, cp, r);
	write_inputs(f, cp, r);
	if (cp->provenance)
		fputs(cp->provenance, f);
	if (inf) {
		mc_file_drop(f, &tmp);
		nutate_error_set(err, "cannot write '%s': its %s is not "
				 "finite (the impacts of mc.csv overflow); no "
				 "result file holds such a number", path, inf);
		free(path);
		return -1;
	}
	int rc = mc_file_done(f, &tmp, path, err);
	free(path);
	return rc;
}

void mc_print_summary(const campaign *cp, const mc_results *r, double wall)
{
	FILE *f = cp->out;
	const nt_mc_stats *s = &r->st;
	const char *l = mc_len_unit(cp);
	fprintf(f, "mc: %s: %zu runs (seed %llu): ", cp->config, cp->runs,
		(unsigned long long)cp->disp.seed);
	for (int k = 0; k < NT_OUTCOME_INTERRUPTED; k++)
		fprintf(f, "%s%zu %s", k ? ", " : "", r->count[k],
			nt_outcome_name(k));
	if (cp->runs > r->n_rows)
		fprintf(f, ", %zu not run", cp->runs - r->n_rows);
	fprintf(f, "\n");
	if (cp->flown)
		fprintf(f, "flown: %zu runs in %.2f s on %d x %u worker%s: "
			"%.1f runs/s (the flights alone: %.3f ms CPU a run)\n",
			cp->flown, wall, cp->size, cp->workers,
			cp->workers == 1 ? "" : "s",
			wall > 0 ? (double)cp->flown / wall : 0,
			1e3 * cp->flight_cpu / (double)cp->flown);
	if (r->has_nominal)
		fprintf(f, "nominal impact: downrange %.2f %s, crossrange %.2f "
			"%s\n", r->nominal[0], l, r->nominal[1], l);
	else {
		char text[sizeof cp->nominal.message + 40];
		nt_outcome_text(nt_outcome_name(cp->nominal.status),
				cp->nominal.message, text, sizeof text);
		fprintf(f, "nominal run: %s\n", text);
	}
	if (s->n == 0)
		return;
	if (s->n == 1) {
		fprintf(f, "impact: downrange %.2f %s, crossrange %.2f %s (one "
			"ok impact: no spread)\n", s->mean[0], l, s->mean[1],
			l);
		return;
	}
	fprintf(f, "impact mean: downrange %.2f %s, crossrange %.2f %s; sigma "
		"%.2f %s and %.2f %s, ", s->mean[0], l, s->mean[1], l,
		s->sigma[0], l, s->sigma[1], l);
	if (isfinite(s->correlation))
		fprintf(f, "correlation %.3f\n", s->correlation);
	else
		fprintf(f, "correlation undefined (a sigma is 0)\n");
	fprintf(f, "CEP50 %.2f %s, CEP90 %.2f %s about the mean", s->cep50_mean,
		l, s->cep90_mean, l);
	if (s->has_nominal)
		fprintf(f, "; CEP50 %.2f %s, CEP90 %.2f %s about the nominal",
			s->cep50_nominal, l, s->cep90_nominal, l);
	fprintf(f, "\n");
	if (isnan(s->semi_major))
		return;
	fprintf(f, "3-sigma ellipse: semi-axes %.2f %s and %.2f %s, ",
		s->semi_major, l, s->semi_minor, l);
	if (isfinite(s->orientation))
		fprintf(f, "major axis %.2f deg from downrange",
			s->orientation * DEG);
	else
		fprintf(f, "no major axis (no spread)");
	if (!isnan(s->inside))
		fprintf(f, "; %.1f %% of the impacts inside", 100 * s->inside);
	fprintf(f, "\n");
	if (r->has_linear)
		fprintf(f, "linear prediction (%zu flights): sigma %.2f %s and "
			"%.2f %s; CEP50 %.2f %s, CEP90 %.2f %s; 3-sigma "
			"semi-axes %.2f %s and %.2f %s\n", r->lin.flights,
			r->lin.sigma[0], l, r->lin.sigma[1], l, r->lin.cep50, l,
			r->lin.cep90, l, r->lin.semi_major, l,
			r->lin.semi_minor, l);
	const nt_mc_intervals *ci = &r->ci;
	if (!isnan(ci->lo[2]))
		fprintf(f, "95 %% intervals (%d bootstrap resamples): CEP50 "
			"%.2f to %.2f %s, CEP90 %.2f to %.2f %s, semi-major "
			"axis %.2f to %.2f %s\n", ci->resamples, ci->lo[2],
			ci->hi[2], l, ci->lo[3], ci->hi[3], l, ci->lo[4],
			ci->hi[4], l);
}
