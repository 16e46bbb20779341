/* earth.c - planet geometry and gravity (see earth.h). */
#include <math.h>

#include "earth.h"
#include "nutate/rotation.h"

void nt_earth_to_fixed(const nt_planet *p, double t, const double v[3],
		       double out[3])
{
	if (p->rotation_rate == 0) { /* the common case: no trigonometry */
		out[0] = v[0], out[1] = v[1], out[2] = v[2];
		return;
	}
	double th = p->rotation_rate * t, c = cos(th), s = sin(th);
	double x = c * v[0] + s * v[1], y = -s * v[0] + c * v[1];
	out[0] = x;
	out[1] = y;
	out[2] = v[2];
}

void nt_earth_to_inertial(const nt_planet *p, double t, const double v[3],
			  double out[3])
{
	if (p->rotation_rate == 0) {
		out[0] = v[0], out[1] = v[1], out[2] = v[2];
		return;
	}
	double th = p->rotation_rate * t, c = cos(th), s = sin(th);
	double x = c * v[0] - s * v[1], y = s * v[0] + c * v[1];
	out[0] = x;
	out[1] = y;
	out[2] = v[2];
}

/* Height above the ellipsoid at geodetic latitude phi, from whichever of
 * rho = hypot(x, y) and z is better conditioned there. */
static double height(double rho, double z, double phi, double n, double e2)
{
	return fabs(phi) < M_PI / 4 ? rho / cos(phi) - n
				    : z / sin(phi) - n * (1 - e2);
}

/* On an ellipsoid, iterate on the latitude with the height: converges to
 * round-off in a few passes from the geocentric guess at any altitude a
 * trajectory reaches.  On a sphere this is the closed form. */
void nt_geodetic_from_fixed(const nt_planet *p, const double r[3],
			    double *lat, double *lon, double *alt)
{
	double a = p->radius, f = p->flattening, e2 = f * (2 - f);
	double rho = hypot(r[0], r[1]);
	*lon = atan2(r[1], r[0]);
	if (f == 0) {
		*lat = atan2(r[2], rho);
		*alt = nt_norm3(r) - a;
		return;
	}
	double phi = atan2(r[2], rho * (1 - e2)), n = a;
	for (int i = 0; i < 20; i++) {
		double s = sin(phi);
		n = a / sqrt(1 - e2 * s * s);
		double h = height(rho, r[2], phi, n, e2);
		double next = atan2(r[2], rho * (1 - e2 * n / (n + h)));
		int done = fabs(next - phi) < 1e-15;
		phi = next;
		if (done)
			break;
	}
	double s = sin(phi);
	n = a / sqrt(1 - e2 * s * s);
	*lat = phi;
	*alt = height(rho, r[2], phi, n, e2);
}

void nt_fixed_from_geodetic(const nt_planet *p, double lat, double lon,
			    double alt, double r[3])
{
	double a = p->radius, e2 = p->flattening * (2 - p->flattening);
	double s = sin(lat), c = cos(lat), n = a / sqrt(1 - e2 * s * s);
	r[0] = (n + alt) * c * cos(lon);
	r[1] = (n + alt) * c * sin(lon);
	r[2] = (n * (1 - e2) + alt) * s;
}

void nt_ned_axes(double lat, double lon, double north[3], double east[3],
		 double down[3])
{
	double sp = sin(lat), cp = cos(lat), sl = sin(lon), cl = cos(lon);
	north[0] = -sp * cl, north[1] = -sp * sl, north[2] = cp;
	east[0] = -sl, east[1] = cl, east[2] = 0;
	down[0] = -cp * cl, down[1] = -cp * sl, down[2] = -sp;
}

void nt_planet_velocity(const nt_planet *p, const double r[3], double out[3])
{
	double w = p->rotation_rate;
	out[0] = -w * r[1];
	out[1] = w * r[0];
	out[2] = 0;
}
