/* earth.h - the planet's geometry and gravity: a sphere (rotating or not)
 * or an oblate ellipsoid such as WGS-84, 1/r^2 or J2 gravity.  The
 * inertial frame coincides with the planet-fixed frame at t = 0, z along
 * the spin axis.  Latitudes here are geodetic (on a sphere they equal the
 * geocentric ones). */
#ifndef NUTATE_EARTH_H
#define NUTATE_EARTH_H

#include <math.h>

#include "nutate/plugin.h"
#include "nutate/rotation.h"

/* Planet-fixed components of inertial vector v at time t, and back. */
void nt_earth_to_fixed(const nt_planet *p, double t, const double v[3],
		       double out[3]);
void nt_earth_to_inertial(const nt_planet *p, double t, const double v[3],
			  double out[3]);

/* Geodetic latitude, longitude (rad) and height (m) of a planet-fixed
 * position, and back. */
void nt_geodetic_from_fixed(const nt_planet *p, const double r[3],
			    double *lat, double *lon, double *alt);
void nt_fixed_from_geodetic(const nt_planet *p, double lat, double lon,
			    double alt, double r[3]);

/* Local north, east and down unit vectors (planet-fixed components). */
void nt_ned_axes(double lat, double lon, double north[3], double east[3],
		 double down[3]);

/* Gravitational acceleration at inertial position r (no centrifugal
 * term): 1/r^2, plus J2 about the spin axis.  Inline: every evaluation
 * runs it, and each of the free flow's gravity calls. */
static inline void nt_gravity(const nt_planet *p, const double r[3],
			      double g[3])
{
	double rr = nt_dot3(r, r), rn = sqrt(rr);
	double k = -p->gm / (rr * rn);
	if (p->j2 == 0) {
		for (int i = 0; i < 3; i++)
			g[i] = k * r[i];
		return;
	}
	double j = 1.5 * p->j2 * p->radius * p->radius / rr;
	double z2 = r[2] * r[2] / rr;
	g[0] = k * r[0] * (1 - j * (5 * z2 - 1));
	g[1] = k * r[1] * (1 - j * (5 * z2 - 1));
	g[2] = k * r[2] * (1 - j * (5 * z2 - 3));
}

/* omega x r, the velocity of the planet-fixed point at inertial r. */
void nt_planet_velocity(const nt_planet *p, const double r[3], double out[3]);

#endif
