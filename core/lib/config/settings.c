/* settings.c - declared parameters of the core's sections, and reading
 * them.  The same tables drive validation, 'nutate describe' and the
 * generated configuration reference. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "error.h"
#include "nutate/rotation.h"
#include "output_columns.h"
#include "settings.h"

#define RANGE NT_P_RANGE
#define POSITIVE (NT_P_RANGE | NT_P_MIN_EXCLUSIVE)
#define REQ NT_P_REQUIRED

static const nt_param simulation[] = {
	{ "integrator", NT_P_ENUM, NULL, "rk4", 0, 0, 0, 0, nt_stepper_names,
	  "one-step method: rk4 (classic fourth order, the policy's fixed "
	  "step), dopri5 and dop853 (Dormand-Prince, steps by rtol and atol; "
	  "see docs/policies.md), strang and yoshida (second- and fourth-order "
	  "splittings around a formulation's exact free flow; see "
	  "docs/formulations.md)" },
	{ "stop_altitude", NT_P_REAL, "ft", "0 ft", 0, 0, 0, 0, NULL,
	  "altitude of the ground event that ends the flight" },
	{ "max_time", NT_P_REAL, "s", "1000 s", POSITIVE, 0, 0, INFINITY, NULL,
	  "the run fails if it has not reached the ground (or end_time) by "
	  "then" },
	{ "end_time", NT_P_REAL, "s", NULL, POSITIVE, 0, 0, INFINITY, NULL,
	  "when given, the run completes at this time (an event named 'end'), "
	  "as in the NESC check cases; without it, only the ground ends a run" },
	{ "max_steps", NT_P_INT, NULL, "100000000", RANGE, 0, 1, 1e15, NULL,
	  "the run fails after this many accepted steps; with a fixed step "
	  "and a policy that never switches, a step so small that max_time "
	  "(or end_time) would need more is refused before the flight" },
	{ "event_tolerance", NT_P_REAL, "ft", "1e-6 ft", POSITIVE, 0, 0,
	  INFINITY, NULL, "events are located to this altitude tolerance; "
	  "it must be at least 16 times the spacing of doubles at the "
	  "planet's radius (about 5e-8 ft on the earth), and less than the "
	  "initial altitude's height above stop_altitude" },
	{ "rtol", NT_P_REAL, "", "1e-8", POSITIVE, 0, 0, 1, NULL,
	  "relative tolerance of error-controlled integrators" },
	{ "atol", NT_P_REAL, "", "1e-8", POSITIVE, 0, 0, INFINITY, NULL,
	  "absolute tolerance of error-controlled integrators, scaled per "
	  "state component by its size when its formulation was entered: "
	  "component i is within tolerance when its error is at most "
	  "atol*max(1, |y_i at entry|) + rtol*|y_i| (see docs/policies.md)" },
	{ 0 },
};

static const char *const planet_models[] = { "sphere", "wgs84", NULL };

/* The largest planet radius, 1e10 ft (3.048e9 m): more than four times
 * the Sun's (2.28e9 ft) and over forty times Jupiter's, so no body a
 * vehicle enters is near it; far above it (1e300 ft) no event could be
 * located, and the message would have blamed the event tolerance. */
#define MAX_PLANET_RADIUS 3.048e9 /* m */

/* The largest gravitational parameter, 1e23 ft^3/s^2 (2.83e21 m^3/s^2):
 * over twenty times the Sun's (1.33e20 m^3/s^2), so no body a vehicle
 * enters is near it; far above it (1e300 ft^3/s^2) gravity overflows at
 * the first step, a message that names no key. */
#define MAX_PLANET_GM 2.8316846592e21 /* m^3/s^2 */

/* With model = wgs84 every other key defaults to WGS-84; with sphere,
 * radius and gm are required and the rest default to zero. */
static const nt_param planet[] = {
	{ "model", NT_P_ENUM, NULL, "sphere", 0, 0, 0, 0, planet_models,
	  "sphere: radius, gm, optional rotation_rate; wgs84: the rotating "
	  "WGS-84 ellipsoid with J2 gravity (each value may be overridden)" },
	{ "radius", NT_P_REAL, "ft", NULL, POSITIVE, 0, 0, MAX_PLANET_RADIUS,
	  NULL, "sphere radius, or the ellipsoid's semi-major axis (wgs84: "
	  "6378137 m); at most 1e10 ft, over four times the Sun's" },
	{ "gm", NT_P_REAL, "ft^3/s^2", NULL, POSITIVE, 0, 0, MAX_PLANET_GM,
	  NULL, "gravitational parameter G*M (wgs84: 3.986004418e14 "
	  "m^3/s^2); at most 1e23 ft^3/s^2, over twenty times the Sun's" },
	{ "flattening", NT_P_REAL, "", NULL, RANGE | NT_P_MAX_EXCLUSIVE, 0, 0,
	  1, NULL, "ellipsoid flattening f (sphere: 0; wgs84: 1/298.257223563)" },
	{ "j2", NT_P_REAL, "", NULL, RANGE, 0, -1, 1, NULL,
	  "second zonal harmonic about the spin axis (sphere: 0; wgs84: "
	  "1.08262998905e-3)" },
	{ "rotation_rate", NT_P_REAL, "rad/s", NULL, RANGE, 0, -1, 1, NULL,
	  "spin rate about the z axis (sphere: 0; wgs84: 7.292115e-5 rad/s)" },
	{ 0 },
};

static const nt_param vehicle[] = {
	{ "mass", NT_P_REAL, "slug", NULL, REQ | POSITIVE, 0, 0, INFINITY,
	  NULL, "mass (constant)" },
	{ "length", NT_P_REAL, "ft", NULL, REQ | POSITIVE, 0, 0, INFINITY,
	  NULL, "body length" },
	{ "diameter", NT_P_REAL, "ft", NULL, REQ | POSITIVE, 0, 0, INFINITY,
	  NULL, "base diameter" },
	{ "inertia", NT_P_VECTOR, "slug*ft^2", NULL, REQ, 3, 0, 0, NULL,
	  "I11 I22 I33, the diagonal of the inertia matrix in body axes; "
	  "with inertia_products, positive definite and a rigid body's (no "
	  "principal moment above the sum of the other two)" },
	{ "inertia_products", NT_P_VECTOR, "slug*ft^2", "0 0 0", 0, 3, 0, 0,
	  NULL, "I12 I13 I23, the off-diagonal entries of the inertia matrix" },
	{ "nose_radius", NT_P_REAL, "ft", NULL, POSITIVE, 0, 0, INFINITY, NULL,
	  "radius of the nose at the stagnation point, for the heating_rate "
	  "column of [output] columns (optional)" },
	{ "heating_constant", NT_P_REAL, "kg^0.5/m", "1.7415e-4 kg^0.5/m",
	  POSITIVE, 0, 0, INFINITY, NULL,
	  "Sutton-Graves constant k of the heating_rate column, k sqrt(rho / "
	  "nose_radius) V^3: of the atmosphere's gas (1.7415e-4 kg^0.5/m "
	  "for air; about 1.9e-4 for Mars' CO2)" },
	{ 0 },
};

static const char *const frames[] = { "inertial", "earth", NULL };

static const nt_param initial[] = {
	{ "altitude", NT_P_REAL, "ft", NULL, REQ | RANGE, 0, 0, INFINITY, NULL,
	  "height above the sphere or ellipsoid" },
	{ "latitude", NT_P_REAL, "deg", "0 deg", RANGE, 0, -M_PI / 2, M_PI / 2,
	  NULL, "geodetic latitude (geocentric on a sphere)" },
	{ "longitude", NT_P_REAL, "deg", "0 deg", RANGE, 0, -2 * M_PI,
	  2 * M_PI, NULL, "longitude" },
	{ "azimuth", NT_P_REAL, "deg", "0 deg", RANGE, 0, -2 * M_PI, 2 * M_PI,
	  NULL, "heading of the velocity, from north towards east" },
	{ "flight_path_angle", NT_P_REAL, "deg", NULL, RANGE, 0, -M_PI / 2,
	  M_PI / 2, NULL, "angle of the velocity above the local horizontal "
	  "(negative: diving); required unless velocity_ned is given" },
	{ "speed", NT_P_REAL, "ft/s", NULL, POSITIVE, 0, 0, INFINITY, NULL,
	  "speed; required unless velocity_ned is given" },
	{ "velocity_frame", NT_P_ENUM, NULL, "inertial", 0, 0, 0, 0, frames,
	  "whether speed, flight_path_angle and azimuth are relative to the "
	  "inertial frame or to the rotating earth" },
	{ "velocity_ned", NT_P_VECTOR, "ft/s", NULL, 0, 3, 0, 0, NULL,
	  "velocity relative to the earth in local north, east, down "
	  "(instead of speed, flight_path_angle and azimuth)" },
	{ "angle_of_attack", NT_P_REAL, "deg", "0 deg", RANGE, 0, -M_PI, M_PI,
	  NULL, "rotation of the body about its y axis from the velocity "
		"frame (positive: nose above the velocity)" },
	{ "euler_angles", NT_P_VECTOR, "deg", NULL, 0, 3, 0, 0, NULL,
	  "yaw pitch roll, 3-2-1 from local north-east-down to body axes "
	  "(instead of the velocity frame and angle_of_attack)" },
	{ "body_rates", NT_P_VECTOR, "rad/s", NULL, REQ, 3, 0, 0, NULL,
	  "body rates omega1 omega2 omega3 in body axes" },
	{ "body_rates_frame", NT_P_ENUM, NULL, "inertial", 0, 0, 0, 0, frames,
	  "whether body_rates are relative to the inertial frame or to the "
	  "rotating earth" },
	{ 0 },
};

static const char *const output_units[] = { "si", "imperial", NULL };

static const nt_param output[] = {
	{ "directory", NT_P_STRING, NULL, "nutate-out", 0, 0, 0, 0, NULL,
	  "where `nutate run` writes trajectory.csv and summary.ini (its -o "
	  "overrides it); a program on the library names its flights' "
	  "directory itself (nutate_fly_options.output_dir)" },
	{ "interval", NT_P_REAL, "s", "1 s", RANGE, 0, 0, INFINITY, NULL,
	  "time between trajectory rows (0: every step); rows are written at "
	  "the first step end at or after each multiple, and at every event; "
	  "it must not be below the resolution of time at max_time" },
	{ "units", NT_P_ENUM, NULL, "si", 0, 0, 0, 0, output_units,
	  "units of the trajectory and summary: si (m, m/s, kg) or imperial "
	  "(ft, ft/s, slug); angles are always in degrees" },
	{ "columns", NT_P_STRING, NULL, "default", 0, 0, 0, 0, NULL,
	  "columns of trajectory.csv: default (nutate's, in `units`), nesc "
	  "(the 37 columns of the NASA NESC check cases, with their names and "
	  "units, whatever `units` says; see docs/verification.md), or column "
	  "names in the order wanted, separated by commas or blanks (the "
	  "columns nutate_columns() gives, which `nutate describe output` "
	  "lists)" },
	{ "amplitudes", NT_P_BOOL, NULL, "false", 0, 0, 0, 0, NULL,
	  "also write the attitude as the thesis' amplitudes and phases: A1, "
	  "P1, A2, P2 of the geocentric-to-body quaternion and H1, Ah, Ph of "
	  "the body angular momentum H = I omega (seven columns after "
	  "`event`; see docs/study.md, \"Histories\")" },
	{ 0 },
};

const nt_core_section nt_core_sections[] = {
	{ "simulation", simulation, "time, integrator and stopping" },
	{ "planet", planet, "the planet: sphere or WGS-84 ellipsoid, gravity, "
	  "rotation" },
	{ "vehicle", vehicle, "the rigid body" },
	{ "initial", initial, "the state at t = 0" },
	{ "output", output, "what is written where" },
	{ NULL, NULL, NULL },
};

/* An absent optional key keeps *out. */
static int optional_real(const nt_config *c, const char *key, double *out)
{
	return nt_config_count(c, key) ? nt_config_get_real(c, key, out) : 0;
}

static int read_simulation(nt_settings *s, const nt_config *c)
{
	long max_steps = 0;
	s->integrator = nt_stepper_find(nt_config_get_string(c, "integrator"));
	int rc = !s->integrator ||
		 nt_config_get_int(c, "max_steps", &max_steps);
	s->max_steps = (unsigned long)max_steps;
	return rc ||
	       nt_config_get_real(c, "stop_altitude", &s->stop_altitude) ||
	       nt_config_get_real(c, "max_time", &s->max_time) ||
	       optional_real(c, "end_time", &s->end_time) ||
	       nt_config_get_real(c, "event_tolerance", &s->event_tolerance) ||
	       nt_config_get_real(c, "rtol", &s->rtol) ||
	       nt_config_get_real(c, "atol", &s->atol);
}

static int read_planet(nt_settings *s, const nt_config *c, nt_err *err)
{
	nt_planet *p = &s->planet;
	const char *model = nt_config_get_string(c, "model");
	int wgs84 = model && strcmp(model, "wgs84") == 0;
	*p = wgs84 ? (nt_planet){ 6378137.0, 3.986004418e14,
				  1 / 298.257223563, 1.08262998905e-3,
				  7.292115e-5 }
		   : (nt_planet){ 0 };
	const char *missing = !nt_config_count(c, "radius") ? "radius"
			      : !nt_config_count(c, "gm")   ? "gm"
							    : NULL;
	char where[256];
	if (!wgs84 && missing)
		return nt_err_set(err, "%s: [planet] missing required key '%s' "
				  "(model = sphere needs radius and gm)",
				  nt_config_key_where(c, "model", where,
						      sizeof where), missing);
	return optional_real(c, "radius", &p->radius) ||
	       optional_real(c, "gm", &p->gm) ||
	       optional_real(c, "flattening", &p->flattening) ||
	       optional_real(c, "j2", &p->j2) ||
	       optional_real(c, "rotation_rate", &p->rotation_rate);
}

static int is_earth(const nt_config *c, const char *key)
{
	const char *v = nt_config_get_string(c, key);
	return v && strcmp(v, "earth") == 0;
}

/* The velocity: speed and flight_path_angle, or velocity_ned. */
static int read_velocity(nt_initial *i, const nt_config *c, nt_err *err)
{
	i->has_velocity_ned = nt_config_count(c, "velocity_ned") > 0;
	int polar = nt_config_count(c, "speed") + nt_config_count(c,
				"flight_path_angle");
	char where[256]; /* made only for an error: a flight's cost */
	if (i->has_velocity_ned && polar)
		return nt_err_set(err, "%s: [initial] give either velocity_ned "
				  "or speed and flight_path_angle, not both",
				  nt_config_key_where(c, "velocity_ned", where,
						      sizeof where));
	if (i->has_velocity_ned)
		return nt_config_get_vector(c, "velocity_ned", i->velocity_ned,
					    3);
	if (polar != 2)
		return nt_err_set(err, "%s: [initial] missing required key "
				  "'%s' (or give velocity_ned)",
				  nt_config_key_where(c, "velocity_ned", where,
						      sizeof where),
				  nt_config_count(c, "speed") ? "flight_path_angle"
							      : "speed");
	i->velocity_earth = is_earth(c, "velocity_frame");
	return nt_config_get_real(c, "speed", &i->speed) ||
	       nt_config_get_real(c, "flight_path_angle",
				  &i->flight_path_angle);
}

static int read_initial(nt_settings *s, const nt_config *c, nt_err *err)
{
	nt_initial *i = &s->initial;
	i->has_euler = nt_config_count(c, "euler_angles") > 0;
	char where[256];
	if (i->has_euler && nt_config_count(c, "angle_of_attack"))
		return nt_err_set(err, "%s: [initial] give either euler_angles "
				  "or angle_of_attack, not both",
				  nt_config_key_where(c, "euler_angles", where,
						      sizeof where));
	i->rates_earth = is_earth(c, "body_rates_frame");
	return read_velocity(i, c, err) ||
	       nt_config_get_real(c, "altitude", &i->altitude) ||
	       nt_config_get_real(c, "latitude", &i->latitude) ||
	       nt_config_get_real(c, "longitude", &i->longitude) ||
	       nt_config_get_real(c, "azimuth", &i->azimuth) ||
	       nt_config_get_real(c, "angle_of_attack", &i->angle_of_attack) ||
	       (i->has_euler &&
		nt_config_get_vector(c, "euler_angles", i->euler_angles, 3)) ||
	       nt_config_get_vector(c, "body_rates", i->body_rates, 3);
}

static int read_output(nt_settings *s, const nt_config *c, nt_err *err)
{
	const char *dir = nt_config_get_string(c, "directory");
	const char *units = nt_config_get_string(c, "units");
	const char *columns = nt_config_get_string(c, "columns");
	if (!dir || !units || !columns || strlen(dir) >= sizeof s->output_dir)
		return 1;
	strcpy(s->output_dir, dir);
	s->imperial = strcmp(units, "imperial") == 0;
	s->nesc_columns = strcmp(columns, "nesc") == 0;
	int amplitudes;
	if (nt_config_get_bool(c, "amplitudes", &amplitudes) ||
	    nt_config_get_real(c, "interval", &s->output_interval))
		return 1;
	char msg[300], where[256];
	if (!s->nesc_columns &&
	    nt_out_columns_choose(columns, amplitudes, s->columns,
				  &s->n_columns, msg, sizeof msg))
		return nt_err_set(err, "%s: [output] columns: %s",
				  nt_config_key_where(c, "columns", where,
						      sizeof where),
				  msg) != 0;
	return 0;
}

static int read_vehicle(nt_settings *s, const nt_config *c, nt_err *err)
{
	nt_vehicle *v = &s->vehicle;
	double d[3], p[3];
	if (nt_config_get_real(c, "mass", &v->mass) ||
	    nt_config_get_real(c, "length", &v->length) ||
	    nt_config_get_real(c, "diameter", &v->diameter) ||
	    nt_config_get_vector(c, "inertia", d, 3) ||
	    nt_config_get_vector(c, "inertia_products", p, 3))
		return 1;
	s->nose_radius = 0;
	if (nt_config_count(c, "nose_radius") &&
	    nt_config_get_real(c, "nose_radius", &s->nose_radius))
		return 1;
	if (nt_config_get_real(c, "heating_constant", &s->heating_constant))
		return 1;
	double m[3][3] = { { d[0], p[0], p[1] },
			   { p[0], d[1], p[2] },
			   { p[1], p[2], d[2] } };
	memcpy(v->inertia, m, sizeof m);
	if (nt_mat_invert_spd(NT_CMAT(m), v->inertia_inv)) {
		char where[256];
		/* Blame the products when they were given: the diagonal alone
		 * was checked positive by its range. */
		const char *key = nt_config_count(c, "inertia_products")
					  ? "inertia_products"
					  : "inertia";
		return nt_err_set(err, "%s: [vehicle] %s: the inertia matrix "
				  "(inertia and inertia_products) is not "
				  "positive definite", nt_config_key_where(c, key,
				  where, sizeof where), key);
	}
	if (!nt_mat_of_a_body(NT_CMAT(m))) {
		char where[256];
		int k = d[0] >= d[1] && d[0] >= d[2] ? 0 : d[1] >= d[2] ? 1 : 2;
		return nt_err_set(err, "%s: [vehicle] inertia: no rigid body has "
				  "this inertia matrix: a principal moment is "
				  "above the sum of the other two (%s%.6g kg*m^2 "
				  "against %.6g kg*m^2)", nt_config_key_where(c,
				  "inertia", where, sizeof where),
				  p[0] || p[1] || p[2] ? "with the products; "
						       "the diagonal's "
						     : "",
				  d[k], d[(k + 1) % 3] + d[(k + 2) % 3]);
	}
	return 0;
}

/* The spacing of doubles at x (its unit in the last place). */
static double ulp(double x)
{
	return nextafter(fabs(x), INFINITY) - fabs(x);
}

int nt_settings_check(const nt_settings *s, nt_config *const cfg[],
		      nt_err *err)
{
	const nt_config *sim = cfg[0], *init = cfg[3], *out = cfg[4];
	char where[256];
	if (s->initial.altitude <= s->stop_altitude)
		return nt_err_set(err, "%s: [simulation] stop_altitude = %.9g m "
				  "is not below [initial] altitude = %.9g m: "
				  "the flight would end before it starts",
				  nt_config_key_where(sim, "stop_altitude", where,
						      sizeof where),
				  s->stop_altitude, s->initial.altitude);
	if (!(s->stop_altitude > -s->planet.radius))
		return nt_err_set(err, "%s: [simulation] stop_altitude = %.9g m "
				  "is at or below the planet's centre (its "
				  "radius is %.9g m)",
				  nt_config_key_where(sim, "stop_altitude", where,
						      sizeof where),
				  s->stop_altitude, s->planet.radius);
	if (s->initial.altitude > 1000 * s->planet.radius)
		return nt_err_set(err, "%s: [initial] altitude = %.9g m is more "
				  "than 1000 times the planet's radius (%.9g "
				  "m): not a re-entry",
				  nt_config_key_where(init, "altitude", where,
						      sizeof where),
				  s->initial.altitude, s->planet.radius);
	/* A flight that starts within the tolerance of the ground has
	 * reached it: it would end at its first step. */
	if (s->initial.altitude - s->stop_altitude <= s->event_tolerance)
		return nt_err_set(err, "%s: [simulation] event_tolerance = %.9g "
				  "m reaches from the stop altitude (%.9g m) "
				  "to [initial] altitude (%.9g m): the flight "
				  "would end at its first step",
				  nt_config_key_where(sim, "event_tolerance",
						      where, sizeof where),
				  s->event_tolerance, s->stop_altitude,
				  s->initial.altitude);
	/* Altitudes are |P| - R to a few ulps of the radius: a tolerance
	 * below that is never reached, and every event would fail to be
	 * located at the first crossing. */
	double r = s->planet.radius + fmax(fabs(s->initial.altitude),
					   fabs(s->stop_altitude));
	double grain = 16 * ulp(r);
	if (s->event_tolerance < grain)
		return nt_err_set(err, "%s: [simulation] event_tolerance = %.3g "
				  "m is below what doubles resolve at a radius "
				  "of %.7g m (16 times their spacing, %.3g m): "
				  "no event could be located to it",
				  nt_config_key_where(sim, "event_tolerance",
						      where, sizeof where),
				  s->event_tolerance, r, grain);
	double t_end = s->end_time > 0 ? fmin(s->end_time, s->max_time)
				       : s->max_time;
	if (s->output_interval > 0 && s->output_interval < 2 * ulp(t_end))
		return nt_err_set(err, "%s: [output] interval = %.3g s is below "
				  "the resolution of time at %g s (%.3g s): "
				  "rows could not be spaced by it (0 writes a "
				  "row at every step)",
				  nt_config_key_where(out, "interval", where,
						      sizeof where),
				  s->output_interval, t_end, 2 * ulp(t_end));
	return 0;
}

int nt_settings_apply(nt_settings *s, const char *name, const nt_config *c,
		      nt_err *err)
{
	int rc = strcmp(name, "simulation") == 0 ? read_simulation(s, c)
	       : strcmp(name, "planet") == 0	 ? read_planet(s, c, err)
	       : strcmp(name, "vehicle") == 0	 ? read_vehicle(s, c, err)
	       : strcmp(name, "initial") == 0	 ? read_initial(s, c, err)
						 : read_output(s, c, err);
	if (rc && !err->msg[0])
		nt_err_set(err, "[%s]: internal error reading the section", name);
	return rc ? NT_EINVAL : 0;
}

int nt_core_section_index(const char *name)
{
	for (int i = 0; nt_core_sections[i].name; i++)
		if (nt_core_sections[i].name[0] == name[0] &&
		    strcmp(nt_core_sections[i].name, name) == 0)
			return i;
	return -1;
}

int nt_settings_section_config(nt_config **out, nt_ini *ini, int index,
			       nt_err *err)
{
	const nt_core_section *cs = &nt_core_sections[index];
	char owner[64];
	snprintf(owner, sizeof owner, "section [%s]", cs->name);
	return nt_config_build(out, ini, cs->name, cs->params, owner, NULL,
			       err);
}

int nt_settings_read_keep(nt_settings *s, nt_ini *ini,
			  nt_config *cfg[NT_CORE_SECTIONS], nt_err *err)
{
	*s = (nt_settings){ 0 };
	for (int i = 0; i < NT_CORE_SECTIONS; i++)
		cfg[i] = NULL;
	for (int i = 0; i < NT_CORE_SECTIONS; i++) {
		if (nt_settings_section_config(&cfg[i], ini, i, err))
			return NT_EINVAL;
		err->msg[0] = '\0';
		if (nt_settings_apply(s, nt_core_sections[i].name, cfg[i], err))
			return NT_EINVAL;
	}
	return nt_settings_check(s, cfg, err);
}

int nt_settings_read(nt_settings *s, nt_ini *ini, nt_err *err)
{
	nt_config *cfg[NT_CORE_SECTIONS];
	int rc = nt_settings_read_keep(s, ini, cfg, err);
	for (int i = 0; i < NT_CORE_SECTIONS; i++)
		nt_config_free(cfg[i]);
	return rc;
}
