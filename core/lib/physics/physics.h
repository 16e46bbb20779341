/* physics.h - everything the core computes from the canonical state: the
 * initial state (spec "Frames and initial state"), the environment seen by
 * the body (altitude, air, angles, dynamic pressure), the forces and
 * moments assembled once per evaluation from gravity and the atmosphere
 * and aero plugins, and the canonical rates handed to the formulation. */
#ifndef NUTATE_PHYSICS_H
#define NUTATE_PHYSICS_H

#include <math.h>

#include "nutate/nutate.h"
#include "nutate/plugin.h"
#include "nutate/rotation.h"
#include "settings.h"

/* Plugins the physics needs, with their guard sides. */
typedef struct nt_physics {
	const nt_settings *settings;
	const nt_instance *atmosphere;
	const nt_atmosphere_ops *atmosphere_ops;
	const int *atmosphere_side;
	int atmosphere_altitude_only; /* NT_ATMO_ALTITUDE_ONLY was promised */
	const nt_instance *aero;
	const nt_aero_ops *aero_ops;
	const int *aero_side;
	int aero_no_angles; /* NT_AERO_NO_ANGLES was promised */
	/* The [mass] plugin that makes the body vary; NULL for the
	 * constant body of [vehicle] (no [mass], or NT_MASS_CONSTANT). */
	const nt_instance *mass;
	const nt_mass_ops *mass_ops;
	const int *mass_side;
} nt_physics;

/* The body at one evaluation when a [mass] plugin makes it vary
 * (body.c): its properties (length and diameter are [vehicle]'s) and the
 * plugin's partial derivatives, which give the rates once the heating
 * rate of the evaluation is known. */
typedef struct nt_body {
	nt_vehicle v;
	nt_mass_eval d;
} nt_body;

/* The body at time t (s) and heat load (J/m^2) from ph's mass plugin,
 * checked: a positive mass, a positive definite inertia, every number
 * finite (else NT_ERANGE naming the plugin). */
int nt_body_eval(const nt_physics *ph, double t, double heat_load,
		 nt_body *b, nt_err *err);

/* The inertia's rate I' (kg m^2/s) at heating rate q (W/m^2):
 * dI/dt + dI/dQ q; and the mass's (kg/s). */
void nt_body_inertia_rate(const nt_body *b, double q, double rate[3][3]);
double nt_body_mass_rate(const nt_body *b, double q);

/* What the body sees at one instant. */
typedef struct nt_environment {
	double altitude, latitude, longitude; /* m; rad, geodetic, earth-fixed */
	double speed;             /* relative to the earth, m/s */
	double flight_path_angle; /* of the earth-relative velocity, rad */
	double inertial_speed;    /* m/s */
	double velocity_ned[3];   /* earth-relative, north east down, m/s */
	double euler[3];          /* yaw pitch roll, 3-2-1 from NED, rad */
	double gravity;           /* |g|, m/s^2, without centrifugal term */
	double T[3][3];           /* inertial to body */
	double ned[3][3];         /* rows: north, east, down in inertial axes */
	int have_ned;             /* ned is computed (only when needed) */
	int have_latlon;          /* latitude, longitude, position_fixed are */
	nt_atmosphere air;
	double velocity_body[3];  /* air-relative, body axes */
	double air_speed, alpha, theta_v;
	double dynamic_pressure, mach;
	double position_fixed[3]; /* earth-fixed (ECEF) position, m */
	/* The aero loads (body axes, N and N m): filled by nt_rates_eval and
	 * nt_environment_aero; has_aero is 0 when they were not evaluated. */
	int has_aero;
	nt_aero_loads aero;
	/* The stagnation-point heating rate (W/m^2; 0 without [vehicle]
	 * nose_radius): filled by nt_rates_eval. */
	double heating;
	/* The heat load of the state (J/m^2), which the flight integrates:
	 * set by the flight for the guards that read it. */
	double heat_load;
} nt_environment;

/* Sutton and Graves' stagnation-point convective heat flux, W/m^2:
 * k sqrt(density / nose_radius) air_speed^3, k the gas's constant
 * ([vehicle] heating_constant; 1.7415e-4 kg^0.5/m for air; SI: kg/m^3,
 * m, m/s). */
static inline double nt_sutton_graves(double k, double density,
				      double air_speed, double nose_radius)
{
	return k * sqrt(density / nose_radius) * air_speed * air_speed *
	       air_speed;
}

/* 3-2-1 Euler angles (yaw, pitch, roll) to the NED-to-body matrix. */
void nt_euler_to_matrix(const double e[3], double m[3][3]);

/* The public part of env (nutate.h), for event records: every field of
 * out (its padding is left as it was: a record zeroed first keeps its
 * zeros there). */
void nt_conditions_of(const nt_environment *env, nutate_conditions *out);

/* The spec's initial canonical state. */
void nt_initial_state(const nt_settings *s, nt_canonical *c);

/* The environment at (t, c): queries the atmosphere plugin. */
int nt_environment_eval(const nt_physics *ph, double t, const nt_canonical *c,
			nt_environment *env, nt_err *err);

/* The aero loads at (t, c) into env, which nt_environment_eval filled for
 * the same state: one more aero query, for records (trajectory rows,
 * events), whose loads the next evaluation at the same state may read
 * (nt_loads_of_record).  On failure env->has_aero stays 0, the loads are
 * NaN and err says why. */
int nt_environment_aero(const nt_physics *ph, double t, const nt_canonical *c,
			nt_environment *env, nt_err *err);

/* What a guard check needs beyond position and attitude. */
enum { NT_NEED_SPEED = 1u << 0, NT_NEED_AIR = 1u << 1 };

/* |P| - radius: the altitude on a sphere. */
static inline double nt_sphere_altitude(const nt_planet *p, const double P[3])
{
	return nt_norm3(P) - p->radius;
}

/* The altitude of P when the guards read nothing else (needs 0) and it
 * is nt_sphere_altitude, on a sphere: 1 with it in *altitude, the number
 * nt_environment_guards gives, bit for bit; 0 on an ellipsoid (its
 * geodetic altitude: call nt_environment_guards).  Inline: a step's end
 * asks it. */
static inline int nt_guard_altitude(const nt_physics *ph, const double P[3],
				    double *altitude)
{
	const nt_planet *p = &ph->settings->planet;
	if (p->flattening != 0)
		return 0;
	*altitude = nt_sphere_altitude(p, P);
	return 1;
}

/* The part of the environment guards read, at (t, c): the altitude
 * always; the earth-relative speed and the air (dynamic pressure, Mach,
 * and for them the attitude and the geodetic position) only when `needs`
 * asks.  Guards are checked at every step, so this skips what only
 * output rows read; env's other fields are unset. */
int nt_environment_guards(const nt_physics *ph, double t,
			  const nt_canonical *c, unsigned needs,
			  nt_environment *env, nt_err *err);

/* Forces, moments and canonical rates at (t, c) of the body b (NULL:
 * [vehicle]'s constant body): queries atmosphere and aero once each.
 * With b, the aero moment is moved to b's centre of mass and the body
 * rates get the inertia's change (omega' = I^-1 (H' - I' omega)).  Of
 * the rates beyond P', V' and the moment, only those in `rates`
 * (NT_RATE_* bits, what the formulation reads) are computed, the others
 * set to NaN.  Fills only the fields of env the forces need (position,
 * attitude, air, the heating rate); nt_environment_eval fills them all.
 * Non-finite plugin outputs are fatal errors naming the plugin. */
int nt_rates_eval(const nt_physics *ph, double t, const nt_canonical *c,
		  const nt_body *b, unsigned rates, nt_canonical_rates *r,
		  nt_environment *env, nt_err *err);
/* What a force assembly of the constant body gives the rates: the
 * attitude (inertial to body), the aero loads (body axes), the heating
 * rate (W/m^2). */
typedef struct nt_loads {
	double T[3][3];
	nt_aero_loads aero;
	double heating;
} nt_loads;

/* The loads an evaluation at (t, c) of the constant body would assemble,
 * from env, which nt_environment_eval and nt_environment_aero filled for
 * that state (a record): 1, or 0 when they are not those (the aero
 * failed, or an evaluation would read the air at an altitude that
 * differs in its last bits: an altitude-only atmosphere on a sphere
 * takes |P| - radius, the record the geodetic path's, which on a turning
 * sphere turns P first). */
int nt_loads_of_record(const nt_physics *ph, const nt_canonical *c,
		       const nt_environment *env, nt_loads *out);
/* nt_rates_eval at c of the constant body from loads an evaluation at c
 * assembled (nt_loads_of_record): the same rates, bit for bit, without
 * the plugins' queries. */
void nt_rates_of_loads(const nt_physics *ph, const nt_canonical *c,
		       unsigned rates, const nt_loads *l,
		       nt_canonical_rates *r);
/* The part of nt_rates_eval a splitting method's kicks need: the aero
 * loads into env (and the heating rate), the moment on the body (body
 * axes: the aero moment, moved to b's centre of mass with b) and, with
 * b, I' omega into iw (zero without).  T: nt_quat_to_matrix(c->q) when
 * the caller has it, else NULL. */
int nt_loads_eval(const nt_physics *ph, double t, const nt_canonical *c,
		  const double (*T)[3], const nt_body *b, double moment[3],
		  double iw[3], nt_environment *env, nt_err *err);

/* Great-circle distance over the surface (radius: the planet's) between
 * the points below the initial position p0 (t = 0) and p at time t. */
double nt_downrange(const nt_settings *s, const double p0[3], double t,
		    const double p[3]);

/* Value of a guard quantity in env (time from t); -1 with err when the
 * quantity is not available (Mach without a speed of sound). */
int nt_quantity_value(nt_quantity q, double t, const nt_environment *env,
		      double *out, nt_err *err);

#endif
