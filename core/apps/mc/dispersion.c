/* dispersion.c - distributions of config values and the counter-based
 * generator behind them (see dispersion.h); dispersion_read.c reads them
 * from a config. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dispersion.h"

/* The stride of the pairs' correlations and their lines, stored for
 * every parameter there may be until prepare() knows n. */
#define STRIDE NT_DISPERSION_MAX

/* ---- the generator ---- */

/* Each key word is folded in by its own mixing round, with a distinct
 * constant, so that (seed, run) and (run, seed) differ. */
uint64_t nt_rng_key(uint64_t seed, uint64_t run, uint64_t stream)
{
	uint64_t h = nt_rng_mix64(seed ^ 0x6A09E667F3BCC908u);
	h = nt_rng_mix64(h ^ run ^ 0xBB67AE8584CAA73Bu);
	return nt_rng_mix64(h ^ stream ^ 0x3C6EF372FE94F82Bu);
}

uint64_t nt_rng_bits(uint64_t seed, uint64_t run, uint64_t stream,
		     uint64_t k)
{
	return nt_rng_mix64(nt_rng_key(seed, run, stream) ^ k ^
			    0xA54FF53A5F1D36F1u);
}

double nt_rng_uniform(uint64_t seed, uint64_t run, uint64_t stream,
		      uint64_t k)
{
	return nt_rng_uniform_at(nt_rng_key(seed, run, stream), k);
}

uint64_t nt_rng_stream(const char *name)
{
	uint64_t h = 0xCBF29CE484222325u;
	for (const unsigned char *p = (const unsigned char *)name; *p; p++) {
		h ^= *p;
		h *= 0x100000001B3u;
	}
	return h;
}

double nt_normal_cdf(double x)
{
	return 0.5 * erfc(-x * M_SQRT1_2);
}

/* Wichura, M. J. (1988), Algorithm AS 241: The percentage points of the
 * normal distribution, Applied Statistics 37, 477-484 (PPND16). */
double nt_normal_quantile(double p)
{
	double q = p - 0.5, r, x;
	if (fabs(q) <= 0.425) {
		r = 0.180625 - q * q;
		return q * (((((((2509.0809287301226727 * r +
				  33430.575583588128105) * r +
				 67265.770927008700853) * r +
				45921.953931549871457) * r +
			       13731.693765509461125) * r +
			      1971.5909503065514427) * r +
			     133.14166789178437745) * r +
			    3.387132872796366608) /
		       (((((((5226.495278852545925 * r +
			      28729.085735721942674) * r +
			     39307.89580009271061) * r +
			    21213.794301586595867) * r +
			   5394.1960214247511077) * r +
			  687.1870074920579083) * r +
			 42.313330701600911252) * r + 1.0);
	}
	r = q < 0 ? p : 1 - p;
	if (r <= 0)
		return q < 0 ? -INFINITY : INFINITY;
	r = sqrt(-log(r));
	if (r <= 5) {
		r -= 1.6;
		x = (((((((7.7454501427834140764e-4 * r +
			   0.0227238449892691845833) * r +
			  0.24178072517745061177) * r +
			 1.27045825245236838258) * r +
			3.64784832476320460504) * r +
		       5.7694972214606914055) * r +
		      4.6303378461565452959) * r +
		     1.42343711074968357734) /
		    (((((((1.05075007164441684324e-9 * r +
			   5.475938084995344946e-4) * r +
			  0.0151986665636164571966) * r +
			 0.14810397642748007459) * r +
			0.68976733498510000455) * r +
		       1.6763848301838038494) * r +
		      2.05319162663775882187) * r + 1.0);
	} else {
		r -= 5;
		x = (((((((2.01033439929228813265e-7 * r +
			   2.71155556874348757815e-5) * r +
			  0.0012426609473880784386) * r +
			 0.026532189526576123093) * r +
			0.29656057182850489123) * r +
		       1.7848265399172913358) * r +
		      5.4637849111641143699) * r +
		     6.6579046435011037772) /
		    (((((((2.04426310338993978564e-15 * r +
			   1.4215117583164458887e-7) * r +
			  1.8463183175100546818e-5) * r +
			 7.868691311456132591e-4) * r +
			0.0148753612908506148525) * r +
		       0.13692988092273580531) * r +
		      0.59983220655588793769) * r + 1.0);
	}
	return q < 0 ? -x : x;
}

/* ---- distributions ---- */

/* The truncated normal's bounds as normal scores, flipped to the lower
 * tail when both are in the upper one (where Phi loses its digits). */
static void tn_setup(const nt_dist *d, double *pa, double *pb, int *flip)
{
	double a = (d->lo - d->a) / d->b, b = (d->hi - d->a) / d->b;
	*flip = a > 0;
	if (*flip) {
		double t = -b;
		b = -a;
		a = t;
	}
	*pa = nt_normal_cdf(a);
	*pb = nt_normal_cdf(b);
}

static double clamp(double x, double lo, double hi)
{
	return x < lo ? lo : x > hi ? hi : x;
}

double nt_dist_at_u(const nt_dist *d, double u)
{
	switch (d->kind) {
	case NT_DIST_NORMAL:
		return d->a + d->b * nt_normal_quantile(u);
	case NT_DIST_UNIFORM:
		return d->lo + (d->hi - d->lo) * u;
	case NT_DIST_TRUNCATED_NORMAL: {
		double pa, pb;
		int flip;
		tn_setup(d, &pa, &pb, &flip);
		double z = nt_normal_quantile(pa + (flip ? 1 - u : u) *
						       (pb - pa));
		return clamp(d->a + d->b * (flip ? -z : z), d->lo, d->hi);
	}
	}
	return NAN;
}

double nt_dist_at_z(const nt_dist *d, double z)
{
	if (d->kind == NT_DIST_NORMAL)
		return d->a + d->b * z;
	if (d->kind == NT_DIST_UNIFORM)
		return d->lo + (d->hi - d->lo) * nt_normal_cdf(z);
	double u = nt_normal_cdf(z);
	if (u <= 0)
		return d->lo;
	if (u >= 1)
		return d->hi;
	return nt_dist_at_u(d, u);
}

void nt_dist_moments(const nt_dist *d, double *mean, double *sigma)
{
	switch (d->kind) {
	case NT_DIST_NORMAL:
		*mean = d->a;
		*sigma = d->b;
		return;
	case NT_DIST_UNIFORM:
		*mean = 0.5 * (d->lo + d->hi);
		*sigma = (d->hi - d->lo) / sqrt(12.0);
		return;
	case NT_DIST_TRUNCATED_NORMAL: {
		double a = (d->lo - d->a) / d->b, b = (d->hi - d->a) / d->b;
		double phia = exp(-0.5 * a * a) / sqrt(2 * M_PI);
		double phib = exp(-0.5 * b * b) / sqrt(2 * M_PI);
		double Z = nt_normal_cdf(b) - nt_normal_cdf(a);
		double m = (phia - phib) / Z;
		double v = 1 + (a * phia - b * phib) / Z - m * m;
		*mean = d->a + d->b * m;
		*sigma = d->b * sqrt(v > 0 ? v : 0);
		return;
	}
	}
	*mean = *sigma = NAN;
}

/* -1 with msg unless every draw of d is a finite number: a normal's
 * draws are within 8.3 sigma of its mean (nt_rng_uniform_at), the uniform takes lo + (hi - lo)
 * u, and the bounds of a truncated normal hold its draws.  A number of
 * the line can also overflow when it is converted to the unit of the
 * draws. */
static int draws_check(const nt_dist *d, char *msg, size_t len)
{
	const char *why = NULL;
	if (d->kind == NT_DIST_UNIFORM && !isfinite(d->hi - d->lo))
		why = "hi - lo";
	else if (d->kind == NT_DIST_NORMAL &&
		 !(isfinite(d->a - 9 * d->b) && isfinite(d->a + 9 * d->b)))
		why = "mean +- 9 sigma";
	else if (d->kind == NT_DIST_TRUNCATED_NORMAL &&
		 !(isfinite(d->a) && isfinite(d->b) && isfinite(d->hi - d->lo)))
		why = "a number, in the unit of the draws,";
	if (!why)
		return 0;
	snprintf(msg, len, "%s overflows: the draws would not be finite "
		 "numbers", why);
	return -1;
}

static int dist_check(const nt_dist *d, char *msg, size_t len)
{
	if (d->kind != NT_DIST_UNIFORM && !(d->b >= 0)) {
		snprintf(msg, len, "sigma must not be negative");
		return -1;
	}
	if (d->kind == NT_DIST_NORMAL)
		return 0;
	if (!(d->lo <= d->hi)) {
		snprintf(msg, len, "the lower bound must not be above the "
			 "upper one");
		return -1;
	}
	if (d->kind == NT_DIST_TRUNCATED_NORMAL) {
		if (!(d->b > 0) || !(d->lo < d->hi)) {
			snprintf(msg, len, "a truncated normal needs sigma > 0 "
				 "and lo < hi");
			return -1;
		}
		double pa, pb;
		int flip;
		tn_setup(d, &pa, &pb, &flip);
		if (!(pb - pa > 1e-12)) {
			snprintf(msg, len, "the bounds leave almost no "
				 "probability (more than 7 sigma from the "
				 "mean)");
			return -1;
		}
	}
	return 0;
}

/* ---- the generator applied ---- */

void nt_dispersion_draw(const nt_dispersion *d, uint64_t run, double *values)
{
	double z[NT_DISPERSION_MAX], u;
	for (size_t j = 0; j < d->n; j++) {
		u = nt_rng_uniform(d->seed, run, d->p[j].stream, 0);
		if (!d->chol || !d->p[j].correlated) {
			values[j] = nt_dist_at_u(&d->p[j].dist, u);
			continue;
		}
		z[j] = nt_normal_quantile(u);
	}
	if (!d->chol)
		return;
	for (size_t j = 0; j < d->n; j++) {
		if (!d->p[j].correlated)
			continue;
		double s = 0;
		for (size_t k = 0; k <= j; k++)
			if (d->p[k].correlated)
				s += d->chol[j * d->n + k] * z[k];
		values[j] = nt_dist_at_z(&d->p[j].dist, s);
	}
}

void nt_dispersion_value_text(double v, char *buf, size_t len)
{
	nutate_format_g(buf, len, v, NT_DISPERSION_DIGITS);
}

void nt_dispersion_reals(const nt_dispersion *d, const double *values,
			 nutate_real *out)
{
	for (size_t j = 0; j < d->n; j++) {
		const nt_dispersed *p = &d->p[j];
		out[j] = (nutate_real){
			.section = p->section,
			.key = p->key,
			.component = p->component < 0 ? 0
						      : (size_t)p->component,
			.si = nutate_round_g(values[j],
					     NT_DISPERSION_DIGITS) * p->factor,
		};
	}
}

static int same_key(const nt_dispersed *a, const nt_dispersed *b)
{
	return strcmp(a->section, b->section) == 0 &&
	       strcmp(a->key, b->key) == 0;
}

int nt_dispersion_overrides(const nt_dispersion *d, const double *values,
			    char *buf, size_t len, size_t *n)
{
	size_t used = 0;
	*n = 0;
	for (size_t j = 0; j < d->n; j++) {
		const nt_dispersed *p = &d->p[j];
		size_t first = 0;
		while (!same_key(&d->p[first], p))
			first++;
		if (first != j)
			continue; /* joined into the first one's override */
		char text[1024], v[64];
		int w = snprintf(text, sizeof text, "%s.%s=", p->section,
				 p->key);
		if (p->component < 0) {
			nt_dispersion_value_text(values[j], v, sizeof v);
			w += snprintf(text + w, sizeof text - (size_t)w, "%s",
				      v);
		} else {
			for (size_t c = 0; c < p->count; c++) {
				const char *tok = p->vec_tokens[c];
				for (size_t k = j; k < d->n; k++)
					if (same_key(&d->p[k], p) &&
					    d->p[k].component == (int)c) {
						nt_dispersion_value_text(
							values[k], v, sizeof v);
						tok = v;
					}
				w += snprintf(text + w, sizeof text - (size_t)w,
					      "%s%s", c ? " " : "", tok);
			}
		}
		if (p->unit[0])
			w += snprintf(text + w, sizeof text - (size_t)w, " %s",
				      p->unit);
		if (w < 0 || (size_t)w >= sizeof text ||
		    used + (size_t)w + 1 > len)
			return -1;
		memcpy(buf + used, text, (size_t)w + 1);
		used += (size_t)w + 1;
		(*n)++;
	}
	return 0;
}

/* ---- building the list ---- */

static int add_param(nt_dispersion *d, nt_dispersed **out, nutate_error *err)
{
	if (d->n >= NT_DISPERSION_MAX)
		return nutate_error_set(err, "at most %d values can be "
					"dispersed", NT_DISPERSION_MAX);
	nt_dispersed *p = realloc(d->p, (d->n + 1) * sizeof *p);
	if (!p)
		return nutate_error_set(err, "out of memory");
	d->p = p;
	*out = &p[d->n++];
	memset(*out, 0, sizeof **out);
	return 0;
}

static int find_param(const nt_dispersion *d, const char *name)
{
	for (size_t j = 0; j < d->n; j++)
		if (strcmp(d->p[j].name, name) == 0)
			return (int)j;
	return -1;
}

int nt_dispersion_add(nt_dispersion *d, const char *name, const nt_dist *dist,
		      const char *unit, nutate_error *err)
{
	nt_dispersed *p = NULL;
	char msg[200];
	if (dist_check(dist, msg, sizeof msg) ||
	    draws_check(dist, msg, sizeof msg))
		return nutate_error_set(err, "%s: %s", name, msg);
	if (find_param(d, name) >= 0)
		return nutate_error_set(err, "%s is dispersed twice", name);
	if (add_param(d, &p, err))
		return NT_EINVAL;
	snprintf(p->name, sizeof p->name, "%s", name);
	const char *dot = strrchr(name, '.');
	size_t sl = dot ? (size_t)(dot - name) : 0;
	snprintf(p->section, sizeof p->section, "%.*s", (int)sl, name);
	snprintf(p->key, sizeof p->key, "%s", dot ? dot + 1 : name);
	p->component = -1;
	p->count = 1;
	p->dist = *dist;
	snprintf(p->unit, sizeof p->unit, "%s", unit ? unit : "");
	p->factor = 1;
	p->stream = nt_rng_stream(name);
	return 0;
}

/* Pending correlations, kept in the matrix until prepare(). */
static int ensure_matrix(nt_dispersion *d, nutate_error *err)
{
	if (d->chol)
		return 0;
	d->chol = calloc(STRIDE * STRIDE, sizeof *d->chol);
	d->corr_line = calloc(STRIDE * STRIDE, sizeof *d->corr_line);
	if (!d->chol || !d->corr_line)
		return nutate_error_set(err, "out of memory");
	return 0;
}

int nt_dispersion_correlate(nt_dispersion *d, const char *a, const char *b,
			    double rho, int line, nutate_error *err)
{
	int i = find_param(d, a), j = find_param(d, b);
	if (i < 0 || j < 0)
		return nutate_error_set(err, "correlation: '%s' is not "
					"dispersed (correlate two dispersed "
					"values)", i < 0 ? a : b);
	if (i == j)
		return nutate_error_set(err, "correlation: '%s' with itself",
					a);
	if (!(rho >= -1 && rho <= 1))
		return nutate_error_set(err, "correlation: %g is not in "
					"[-1, 1]", rho);
	if (ensure_matrix(d, err))
		return NT_EINVAL;
	/* Stored at STRIDE x STRIDE until prepare() knows n. */
	if (d->chol[i * STRIDE + j] != 0)
		return nutate_error_set(err, "correlation of '%s' and '%s' "
					"given twice", a, b);
	d->chol[i * STRIDE + j] = d->chol[j * STRIDE + i] = rho;
	d->corr_line[i * STRIDE + j] = d->corr_line[j * STRIDE + i] = line;
	d->p[i].correlated = d->p[j].correlated = 1;
	return 0;
}

/* The correlations fail at parameter j: named by the last correlation
 * (in the file) of j with a parameter before it, the one that cannot
 * hold with those before it, or, without lines, by j's own line. */
static int inconsistent(const nt_dispersion *d, size_t j, nutate_error *err)
{
	size_t with = j;
	int line = 0;
	for (size_t k = 0; k < j; k++)
		if (d->corr_line[j * STRIDE + k] > line) {
			line = d->corr_line[j * STRIDE + k];
			with = k;
		}
	if (with == j)
		return nutate_error_set(err, "%d: [dispersion] correlation: the "
					"correlations are not consistent (the "
					"matrix is not positive definite, at "
					"'%s')", d->p[j].line, d->p[j].name);
	return nutate_error_set(err, "%d: [dispersion] correlation of '%s' "
				"and '%s': the correlations up to this one are "
				"not consistent (the matrix is not positive "
				"definite, at '%s'; with a correlation of "
				"exactly -1 or 1 it never is)", line,
				d->p[with].name, d->p[j].name, d->p[j].name);
}

int nt_dispersion_prepare(nt_dispersion *d, nutate_error *err)
{
	if (!d->chol)
		return 0;
	size_t n = d->n;
	double *c = calloc(n * n, sizeof *c), *l = calloc(n * n, sizeof *l);
	if (!c || !l) {
		free(c), free(l);
		return nutate_error_set(err, "out of memory");
	}
	for (size_t i = 0; i < n; i++)
		for (size_t j = 0; j < n; j++)
			c[i * n + j] = i == j ? 1 : d->chol[i * STRIDE + j];
	for (size_t j = 0; j < n; j++) {
		for (size_t k = 0; k <= j; k++) {
			double s = c[j * n + k];
			for (size_t m = 0; m < k; m++)
				s -= l[j * n + m] * l[k * n + m];
			if (k < j) {
				l[j * n + k] = s / l[k * n + k];
			} else if (s > 1e-12) {
				l[j * n + j] = sqrt(s);
			} else {
				free(c), free(l);
				return inconsistent(d, j, err);
			}
		}
	}
	free(c);
	free(d->chol);
	free(d->corr_line);
	d->corr_line = NULL;
	d->chol = l;
	return 0;
}

void nt_dispersion_free(nt_dispersion *d)
{
	free(d->p);
	free(d->chol);
	free(d->corr_line);
	*d = (nt_dispersion){ 0 };
}
