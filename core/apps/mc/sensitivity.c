/* sensitivity.c - see sensitivity.h.  The expansion point is the inputs'
 * means; every flight sets the inputs on one model (as `nutate mc`
 * sets a run's values) and measures the impact on the nominal track
 * (mc_track.c), so the derivatives and the Monte Carlo figures are of
 * the same quantities. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "campaign.h"
#include "sensitivity.h"
#include "sensitivity_files.h"
#include "strlist.h"

#define FT 0.3048

/* The four outputs of the impact or an event: its downrange and
 * crossrange on the nominal track and its speed in the file's units, and
 * its time. */
static void state_outputs(const nt_sens *s, const nutate_event *ev,
			  double *y)
{
	double down, cross, l = s->imperial ? FT : 1;
	mc_track_point(&s->trk, ev, &down, &cross);
	y[NT_SENS_DOWN] = down / l;
	y[NT_SENS_CROSS] = cross / l;
	y[NT_SENS_TIME] = ev->t;
	y[NT_SENS_SPEED] = ev->env.speed / l;
}

/* The flight's events into y[NT_SENS_OUT..]: the first flight (at the
 * means) names the events, the others must have them.  0, or 1. */
static int event_outputs(nt_sens *s, const nutate_flight *f, double *y,
			 nutate_error *err)
{
	if (s->n_out == 0) {
		s->n_out = NT_SENS_OUT;
		for (size_t i = 0; i < f->n_events && i < NT_SENS_EVENTS; i++) {
			snprintf(s->event[i], sizeof s->event[i], "%s",
				 f->events[i].name);
			s->n_out += NT_SENS_OUT;
		}
	}
	for (size_t e = 0; e < s->n_out / NT_SENS_OUT - 1; e++) {
		const nutate_event *ev = nutate_flight_event(f, s->event[e]);
		if (!ev)
			return nutate_error_set(err, "its flight has no event "
						"'%s': the input moves it out "
						"of the flight", s->event[e]) != 0;
		state_outputs(s, ev, y + NT_SENS_OUT * (e + 1));
	}
	return 0;
}

/* Set vals (each in its parameter's unit) on the model and fly it: the
 * impact's downrange and crossrange on the nominal track, time and speed,
 * in the file's units, and the same of each event.  0; 1 (with err) when it
 * did not land or lost an event. */
static int fly_at(nt_sens *s, const double *vals, double *y,
		  nutate_error *err)
{
	nutate_real r[NT_DISPERSION_MAX];
	nt_dispersion_reals(&s->d, vals, r);
	if (nutate_model_set_reals(s->m, r, s->d.n, err))
		return NT_EINVAL;
	nutate_fly_options fo = { .stop = s->o->stop };
	nutate_flight f;
	nutate_model_fly(s->m, &fo, &f, NULL);
	s->flights++;
	int landed = f.status == NUTATE_COMPLETED && f.impacted;
	if (landed) {
		state_outputs(s, &f.impact, y);
		landed = event_outputs(s, &f, y, err) == 0;
	} else {
		nutate_error_set(err, "a flight did not reach the ground (%s): "
				 "%s", nutate_status_name(f.status),
				 f.message);
	}
	nutate_flight_clear(&f);
	return landed ? 0 : 1;
}

/* Input j at mean + k sigma, the others at their means. */
static int fly_moved(nt_sens *s, size_t j, double k, double *y,
		     nutate_error *err)
{
	double v[NT_DISPERSION_MAX];
	memcpy(v, s->mean, s->d.n * sizeof *v);
	v[j] += k * s->sigma[j];
	int rc = fly_at(s, v, y, err);
	if (rc)
		nutate_error_wrap(err, "%s = %.12g %s (the mean %+g sigma)",
				  s->d.p[j].name, v[j], s->d.p[j].unit, k);
	return rc;
}

/* Input j's derivatives (per unit of the input) from +-sigma, the same
 * from +-sigma/2 for the linearity check, and what one sigma does each
 * way (for the tornado). */
static int derivatives(nt_sens *s, size_t j, nutate_error *err)
{
	double p1[NT_SENS_MAX_OUT], m1[NT_SENS_MAX_OUT], p2[NT_SENS_MAX_OUT],
		m2[NT_SENS_MAX_OUT];
	int rc = fly_moved(s, j, 1, p1, err) || fly_moved(s, j, -1, m1, err) ||
		 fly_moved(s, j, 0.5, p2, err) || fly_moved(s, j, -0.5, m2, err);
	if (rc)
		return rc;
	double h = s->sigma[j];
	for (size_t k = 0; k < s->n_out; k++) {
		s->deriv[j][k] = (p1[k] - m1[k]) / (2 * h);
		s->half_deriv[j][k] = (p2[k] - m2[k]) / h;
		s->plus[j][k] = p1[k] - s->base[k];
		s->minus[j][k] = m1[k] - s->base[k];
	}
	return 0;
}

/* How far from linear each input is, once the outputs' sigmas are known:
 * the change of its derivative from sigma/2 to sigma, times its sigma,
 * over the output's predicted sigma; and the second-order shift of the
 * outputs' means, half the sum of each input's y(+sigma) + y(-sigma) -
 * 2 y(mean), the curvature the same flights show. */
static void nonlinearity(nt_sens *s)
{
	for (size_t k = 0; k < s->n_out; k++) {
		double sd = sqrt(s->cov[k][k]), shift = 0;
		for (size_t j = 0; j < s->d.n; j++) {
			double dd = fabs(s->deriv[j][k] - s->half_deriv[j][k]);
			s->nonlinear[j][k] = sd > 0 ? dd * s->sigma[j] / sd : 0;
			shift += (s->plus[j][k] + s->minus[j][k]) / 2;
		}
		s->mean_shift[k] = shift;
	}
	for (size_t j = 0; j < s->d.n; j++)
		s->worst_nonlinear[j] = fmax(s->nonlinear[j][NT_SENS_DOWN],
					     s->nonlinear[j][NT_SENS_CROSS]);
}

/* The inputs' covariance, in their units: sigma_j sigma_k rho_jk, the
 * correlations those of their normal scores (exact for normal inputs). */
static double input_cov(const nt_sens *s, size_t j, size_t k)
{
	const nt_dispersion *d = &s->d;
	double rho = j == k;
	if (j != k && d->chol && d->p[j].correlated && d->p[k].correlated) {
		rho = 0;
		for (size_t m = 0; m <= (j < k ? j : k); m++)
			rho += d->chol[j * d->n + m] * d->chol[k * d->n + m];
	}
	return s->sigma[j] * s->sigma[k] * rho;
}

/* The outputs' covariance J S J^T. */
static void linear_covariance(nt_sens *s)
{
	for (size_t a = 0; a < s->n_out; a++)
		for (size_t b = 0; b < s->n_out; b++) {
			double c = 0;
			for (size_t j = 0; j < s->d.n; j++)
				for (size_t k = 0; k < s->d.n; k++)
					c += s->deriv[j][a] * input_cov(s, j, k) *
					     s->deriv[k][b];
			s->cov[a][b] = c;
		}
}

int nt_sens_check_inputs(const nt_dispersion *d, const char *config,
			 nutate_error *err)
{
	for (size_t j = 0; j < d->n; j++) {
		double mean, sigma;
		nt_dist_moments(&d->p[j].dist, &mean, &sigma);
		if (!(sigma > 0))
			return nutate_error_set(err, "%s:%d: [dispersion] %s: "
						"its sigma is 0: nothing to "
						"differentiate", config,
						d->p[j].line, d->p[j].name);
	}
	return 0;
}

/* How much of dir is there already: the length of its longest prefix,
 * ending before a '/', that exists (all of it when it does). */
static size_t existing_len(const char *dir)
{
	char *p = xstrdup(dir);
	size_t n = strlen(p);
	while (n > 0 && access(p, F_OK) != 0) {
		while (n > 0 && p[n - 1] != '/')
			n--;
		while (n > 1 && p[n - 1] == '/')
			n--;
		p[n] = '\0';
	}
	free(p);
	return n;
}

/* An analysis that wrote nothing leaves no directory it made: each one
 * of dir's components past kept_len is removed while it is empty. */
static void remove_made_dirs(const nt_sens *s)
{
	char *p = xstrdup(s->dir);
	for (size_t n = strlen(p); n > s->kept_len && rmdir(p) == 0;) {
		while (n > s->kept_len && p[n - 1] != '/')
			n--;
		while (n > s->kept_len && p[n - 1] == '/')
			n--;
		p[n] = '\0';
	}
	free(p);
}

static int setup(nt_sens *s, const nt_sens_options *o, nutate_error *err)
{
	*s = (nt_sens){ .o = o };
	if (nutate_model_new(&s->m, o->ctx, o->doc, err) ||
	    nt_dispersion_read(&s->d, o->doc, o->ctx, err) ||
	    mc_track_init(&s->trk, s->m, err))
		return NT_EINVAL;
	if (s->d.n == 0)
		return nutate_error_set(err, "%s: " NT_DISPERSION_NONE,
					o->config);
	nutate_model_info info;
	nutate_model_info_get(s->m, &info);
	s->imperial = info.imperial;
	if (nt_sens_check_inputs(&s->d, o->config, err))
		return NT_EINVAL;
	for (size_t j = 0; j < s->d.n; j++)
		nt_dist_moments(&s->d.p[j].dist, &s->mean[j], &s->sigma[j]);
	s->dir = xstrdup(o->output_dir ? o->output_dir : "sensitivity-out");
	struct stat st;
	s->kept_len = existing_len(s->dir);
	if (mkdir_p(s->dir, err))
		return NT_EINVAL;
	if (stat(s->dir, &st) || !S_ISDIR(st.st_mode))
		return nutate_error_set(err, "cannot create directory '%s': "
					"it is not a directory", s->dir);
	return 0;
}

static void result_of(const nt_sens *s, nt_sens_result *r)
{
	*r = (nt_sens_result){
		.flights = s->flights,
		.mean = { s->base[NT_SENS_DOWN], s->base[NT_SENS_CROSS] },
		.sigma = { sqrt(s->cov[NT_SENS_DOWN][NT_SENS_DOWN]),
			   sqrt(s->cov[NT_SENS_CROSS][NT_SENS_CROSS]) },
		.semi_major = s->semi_major, .semi_minor = s->semi_minor,
		.orientation = s->orientation, .cep50 = s->cep50,
		.cep90 = s->cep90,
	};
}

int nt_sensitivity_run(const nt_sens_options *o, nt_sens_result *result,
		       nutate_error *err)
{
	nt_sens *s = calloc(1, sizeof *s);
	if (!s)
		return nutate_error_set(err, "out of memory");
	int rc = setup(s, o, err);
	if (rc == 0 && (rc = fly_at(s, s->mean, s->base, err)))
		nutate_error_wrap(err, "the inputs' means");
	for (size_t j = 0; rc == 0 && j < s->d.n; j++)
		rc = derivatives(s, j, err);
	if (rc == 0) {
		linear_covariance(s);
		nonlinearity(s);
		nt_sens_ellipse(s);
		rc = nt_sens_write(s, err) ? NT_APP_UNWRITTEN : 0;
	}
	if (rc != 0 && rc != NT_APP_UNWRITTEN && s->dir)
		remove_made_dirs(s); /* nothing was written in them */
	if (rc == 0)
		nt_sens_print(s);
	if (rc == 0 && result)
		result_of(s, result);
	nutate_model_free(s->m);
	nt_dispersion_free(&s->d);
	free(s->dir);
	free(s);
	return rc;
}
