/* dispersion.h - the [dispersion] section(s) of a config: a distribution
 * for any numeric config value, and the draws of run i.
 *
 *     [dispersion]
 *     seed = 2024
 *     runs = 1000                          ; default for `nutate mc -n`
 *     initial.flight_path_angle = normal -75 deg 0.1 deg
 *     vehicle.mass = uniform 49 slug 51 slug
 *     atmosphere.density0 = truncated_normal 2.5e-6 slug/ft^3 1e-7 slug/ft^3 2.2e-6 slug/ft^3 2.8e-6 slug/ft^3
 *     initial.body_rates[0] = normal 20 rad/s 0.5 rad/s   ; one component
 *     correlation = initial.speed initial.flight_path_angle 0.5
 *
 * Values are drawn from a counter-based generator: the uniform variate of
 * parameter p in run i is a hash of (seed, i, stream of p), where the
 * stream is a hash of p's name.  Nothing depends on what was drawn before,
 * so run i's values do not depend on how the runs are split across
 * workers or machines, on the order in which they are flown, or on which
 * other parameters are dispersed (correlated ones aside).  Every variate is
 * transformed by the inverse cumulative distribution, so one variate makes
 * one value.  Correlations are imposed on the normal scores (a Gaussian
 * copula): for two normal parameters they are the Pearson correlation.
 *
 * A drawn value is applied as the number that the override
 * "section.key=VALUE UNIT" would give (VALUE as mc.csv writes it, times
 * the unit's factor), so it passes the same range checks as `-s`: a value
 * out of range makes the run an error, not the campaign. */
#ifndef NUTATE_DISPERSION_H
#define NUTATE_DISPERSION_H

#include <stddef.h>
#include <stdint.h>

#include "nutate/nutate.h"

/* At most this many dispersed values (components of a vector count one
 * each). */
#define NT_DISPERSION_MAX 64

/* The message for a config that disperses nothing: without a
 * [dispersion] section, or with one that has no SECTION.KEY line. */
#define NT_DISPERSION_NONE                                                     \
	"no value to disperse: a campaign needs a [dispersion] section with "  \
	"a line SECTION.KEY = DISTRIBUTION ..., e.g. initial.speed = normal "   \
	"12000 ft/s 20 ft/s (see docs/monte-carlo.md)"

/* ---- the generator (no state: a pure function of its arguments) ---- */

/* The splitmix64 finaliser (Steele, Lea and Flood 2014).  Inline: a
 * bootstrap draws millions. */
static inline uint64_t nt_rng_mix64(uint64_t z)
{
	z += 0x9E3779B97F4A7C15u;
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
	return z ^ (z >> 31);
}

/* 64 random bits keyed by (seed, run, stream, k). */
uint64_t nt_rng_bits(uint64_t seed, uint64_t run, uint64_t stream,
		     uint64_t k);

/* A uniform variate in the open interval (0, 1), 53 bits. */
double nt_rng_uniform(uint64_t seed, uint64_t run, uint64_t stream,
		      uint64_t k);

/* The same variates for many k of one (seed, run, stream): its key,
 * folded once, then nt_rng_uniform_at(key, k) ==
 * nt_rng_uniform(seed, run, stream, k), bit for bit. */
uint64_t nt_rng_key(uint64_t seed, uint64_t run, uint64_t stream);
static inline double nt_rng_uniform_at(uint64_t key, uint64_t k)
{
	uint64_t b = nt_rng_mix64(key ^ k ^ 0xA54FF53A5F1D36F1u) >> 11;
	/* b + 1/2 rounds to 2^53 for the largest b: that one is kept below
	 * 1, at 1 - 2^-53 (the normal quantile of 1 is inf) */
	double u = ((double)b + 0.5) * 0x1p-53;
	return u < 1 ? u : 0x1.fffffffffffffp-1;
}

/* The stream of a parameter name: FNV-1a 64 of the text. */
uint64_t nt_rng_stream(const char *name);

/* The standard normal distribution function, and its inverse (Wichura's
 * AS 241, relative accuracy about 1e-16), for 0 < p < 1. */
double nt_normal_cdf(double x);
double nt_normal_quantile(double p);

/* ---- distributions ---- */

typedef enum nt_dist_kind {
	NT_DIST_NORMAL = 0,       /* a = mean, b = sigma */
	NT_DIST_UNIFORM,          /* lo, hi */
	NT_DIST_TRUNCATED_NORMAL, /* a = mean, b = sigma, in [lo, hi] */
} nt_dist_kind;

typedef struct nt_dist {
	nt_dist_kind kind;
	double a, b, lo, hi;
} nt_dist;

/* The value at cumulative probability u (0 < u < 1), and the value of
 * normal score z (the same as at u = Phi(z)). */
double nt_dist_at_u(const nt_dist *d, double u);
double nt_dist_at_z(const nt_dist *d, double z);

/* The distribution's mean and standard deviation (analytic). */
void nt_dist_moments(const nt_dist *d, double *mean, double *sigma);

/* ---- a parsed [dispersion] ---- */

/* The most components of a vector value that can be dispersed. */
#define NT_DISPERSION_MAX_VECTOR 16

typedef struct nt_dispersed {
	char name[160];    /* "initial.speed", "vehicle.inertia[2]" */
	char section[96], key[64];
	int component;     /* -1: the whole (scalar) value */
	size_t count;      /* the parameter's number of components */
	nt_dist dist;      /* in `unit` */
	char unit[48];     /* the unit drawn values are written in ("" SI) */
	double factor;     /* SI per `unit` */
	uint64_t stream;
	int line;          /* in the config, for messages */
	/* a component of a vector: the other components as written */
	char vec_tokens[NT_DISPERSION_MAX_VECTOR][48];
	int correlated;
} nt_dispersed;

typedef struct nt_dispersion {
	uint64_t seed;
	long runs;           /* [dispersion] runs, 0 when absent */
	nt_dispersed *p;
	size_t n;
	double *chol;        /* n x n lower Cholesky factor of the
				correlation matrix, NULL when uncorrelated */
	int *corr_line;      /* until prepare(): each pair's correlation
				line in the config (64 x 64), 0 unknown */
	char notes[4][300];  /* e.g. "the mean differs from the config's" */
	size_t n_notes;
} nt_dispersion;

/* The keys of [dispersion] that are not dispersed values: seed, runs and
 * correlation (the table declared for `nutate describe dispersion`, see
 * apps.c).  Every other key is SECTION.KEY or SECTION.KEY[I] = DIST .... */
extern const nt_param nt_dispersion_params[];
/* What the section holds, for the declaration. */
extern const char nt_dispersion_doc[];

/* Read every [dispersion] and [dispersion.NAME] section of doc, checking
 * each name against the section's declared parameters (the core's
 * tables, or those of the plugin the section names, found in ctx), the
 * units' dimensions and the distributions' parameters.  Errors name the
 * file and line. */
int nt_dispersion_read(nt_dispersion *d, const nutate_doc *doc,
		       nutate_context *ctx, nutate_error *err);

/* The same, for a hand-made list (tests): adds one parameter. */
int nt_dispersion_add(nt_dispersion *d, const char *name, const nt_dist *dist,
		      const char *unit, nutate_error *err);
/* ... and one correlation, given at `line` of the config (0: none); then
 * nt_dispersion_prepare(). */
int nt_dispersion_correlate(nt_dispersion *d, const char *a, const char *b,
			    double rho, int line, nutate_error *err);
int nt_dispersion_prepare(nt_dispersion *d, nutate_error *err);

void nt_dispersion_free(nt_dispersion *d);

/* Run `run`'s values, one per parameter, in each parameter's unit. */
void nt_dispersion_draw(const nt_dispersion *d, uint64_t run, double *values);

/* The significant digits of a drawn value as it is applied and written
 * to mc.csv ("%.12g": the CSV value reproduces the run exactly). */
#define NT_DISPERSION_DIGITS 12

/* The text of a drawn value as it is applied and written to mc.csv. */
void nt_dispersion_value_text(double v, char *buf, size_t len);

/* The run's values as the numbers that their overrides give, one per
 * dispersed value, for nutate_model_set_reals: VALUE as mc.csv writes it
 * (nt_dispersion_value_text) read back (nutate_round_g, no text), times
 * the unit's factor, as the config's reader computes "VALUE UNIT".  The
 * names point into d. */
void nt_dispersion_reals(const nt_dispersion *d, const double *values,
			 nutate_real *out);

/* The overrides of one run, "section.key=VALUE UNIT", one per dispersed
 * key (components of one vector are joined into one override), into
 * buf, NUL-separated; *n gets their number.  Returns -1 when buf is too
 * small. */
int nt_dispersion_overrides(const nt_dispersion *d, const double *values,
			    char *buf, size_t len, size_t *n);

#endif
