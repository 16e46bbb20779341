/* sensitivity_files.h - the state of a sensitivity analysis
 * (sensitivity.c) and what is made of it (sensitivity_files.c): the
 * predicted footprint, the files, the printed table. */
#ifndef NUTATE_SENSITIVITY_FILES_H
#define NUTATE_SENSITIVITY_FILES_H

#include "campaign.h"
#include "sensitivity.h"

/* The outputs: the impact on the nominal track, its time and speed, then
 * the same four of each event of the flight at the inputs' means (up to
 * NT_SENS_EVENTS of them): output NT_SENS_OUT + NT_SENS_OUT e + q is
 * quantity q (NT_SENS_DOWN ...) of event e. */
enum { NT_SENS_DOWN, NT_SENS_CROSS, NT_SENS_TIME, NT_SENS_SPEED,
       NT_SENS_OUT, NT_SENS_EVENTS = 8,
       NT_SENS_MAX_OUT = NT_SENS_OUT * (1 + NT_SENS_EVENTS) };

typedef struct nt_sens {
	const nt_sens_options *o;
	nutate_model *m;
	nt_dispersion d;
	mc_track trk;
	int imperial;
	char *dir;
	size_t kept_len;        /* of dir's leading part that was there */
	size_t flights;
	double mean[NT_DISPERSION_MAX], sigma[NT_DISPERSION_MAX]; /* units */
	size_t n_out;             /* NT_SENS_OUT for the impact and each event */
	char event[NT_SENS_EVENTS][64]; /* their names */
	double base[NT_SENS_MAX_OUT]; /* at the means */
	/* per input: d output / d input from +-sigma and from +-sigma/2,
	 * and the output's change at +-1 sigma; how far from linear (the
	 * two derivatives' difference times sigma, over the output's
	 * predicted sigma), and the worst of downrange and crossrange */
	double deriv[NT_DISPERSION_MAX][NT_SENS_MAX_OUT];
	double half_deriv[NT_DISPERSION_MAX][NT_SENS_MAX_OUT];
	double plus[NT_DISPERSION_MAX][NT_SENS_MAX_OUT];
	double minus[NT_DISPERSION_MAX][NT_SENS_MAX_OUT];
	double nonlinear[NT_DISPERSION_MAX][NT_SENS_MAX_OUT];
	double worst_nonlinear[NT_DISPERSION_MAX];
	/* predicted: the outputs' covariance; the 3-sigma ellipse and the
	 * CEPs about the mean of downrange and crossrange */
	double cov[NT_SENS_MAX_OUT][NT_SENS_MAX_OUT];
	double mean_shift[NT_SENS_MAX_OUT]; /* second order, the curvature */
	double semi_major, semi_minor, orientation, cep50, cep90;
} nt_sens;

/* The ellipse and CEPs of s->cov. */
void nt_sens_ellipse(nt_sens *s);
/* sensitivity.csv, linear-covariance.ini, tornado.dat and tornado.gp,
 * and the tornado's pictures with gnuplot: 0, or -1 with err. */
int nt_sens_write(nt_sens *s, nutate_error *err);
/* tornado.dat and tornado.gp, and with o->plot and gnuplot
 * tornado.svg and .png (sensitivity_plot.c): 0, or -1 with err. */
int nt_sens_tornado(const nt_sens *s, nutate_error *err);
/* The table and the prediction on o->out. */
void nt_sens_print(const nt_sens *s);

/* The radius about the mean within which a two-dimensional normal of
 * covariance (xx, xy, yy) falls with probability p. */
double nt_normal_cep(double xx, double xy, double yy, double p);

#endif
