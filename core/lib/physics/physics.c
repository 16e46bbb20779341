/* physics.c - initial state, environment and force assembly. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "earth.h"
#include "error.h"
#include "finite.h"
#include "nutate/rotation.h"
#include "physics.h"

/* Rows of the velocity frame (spec): u1 along V, u2 = unit(u1 x up),
 * u3 = u1 x u2; in a vertical dive u2 is its limit. */
static void velocity_frame(const double u1[3], const double up[3],
			   const double east[3], const double north[3],
			   double az, double rows[3][3])
{
	double u2[3];
	nt_cross3(u1, up, u2);
	double n = nt_norm3(u2);
	if (n < 1e-9) {
		for (int i = 0; i < 3; i++)
			u2[i] = cos(az) * east[i] - sin(az) * north[i];
		n = nt_norm3(u2);
	}
	for (int i = 0; i < 3; i++) {
		rows[0][i] = u1[i];
		rows[1][i] = u2[i] / n;
	}
	nt_cross3(rows[0], rows[1], rows[2]);
}

void nt_euler_to_matrix(const double e[3], double m[3][3])
{
	double cy = cos(e[0]), sy = sin(e[0]), cp = cos(e[1]), sp = sin(e[1]);
	double cr = cos(e[2]), sr = sin(e[2]);
	double t[3][3] = {
		{ cp * cy, cp * sy, -sp },
		{ sr * sp * cy - cr * sy, sr * sp * sy + cr * cy, sr * cp },
		{ cr * sp * cy + sr * sy, cr * sp * sy - sr * cy, cr * cp },
	};
	memcpy(m, t, sizeof t);
}

/* The velocity as the config gives it, and whether it is earth-relative. */
static int given_velocity(const nt_initial *in, const double ned[3][3],
			  double v[3])
{
	const double *north = ned[0], *east = ned[1], *down = ned[2];
	double g = in->flight_path_angle, az = in->azimuth;
	/* each angle's sine and cosine once (the loop would take them at
	 * every component: libm's may set errno, so they are not hoisted) */
	double sg = sin(g), cg = cos(g), sa = sin(az), ca = cos(az);
	for (int i = 0; i < 3; i++)
		v[i] = in->has_velocity_ned
			       ? in->velocity_ned[0] * north[i] +
					 in->velocity_ned[1] * east[i] +
					 in->velocity_ned[2] * down[i]
			       : in->speed * (-sg * down[i] +
					      cg * (ca * north[i] +
						    sa * east[i]));
	return in->has_velocity_ned || in->velocity_earth;
}

/* Inertial-to-body matrix at t = 0 (inertial and planet axes coincide). */
static void initial_attitude(const nt_initial *in, const double ned[3][3],
			     const double v[3], double gc2m[3][3])
{
	if (in->has_euler) {
		double n2m[3][3];
		nt_euler_to_matrix(in->euler_angles, n2m);
		nt_mat_mul(NT_CMAT(n2m), ned, gc2m);
		return;
	}
	double a0 = in->angle_of_attack, up[3], u1[3], gc2v[3][3];
	double speed = nt_norm3(v);
	for (int i = 0; i < 3; i++) {
		up[i] = -ned[2][i];
		u1[i] = v[i] / speed;
	}
	velocity_frame(u1, up, ned[1], ned[0], in->azimuth, gc2v);
	const double ca = cos(a0), sa = sin(a0);
	const double v2m[3][3] = { { ca, 0, -sa }, { 0, 1, 0 }, { sa, 0, ca } };
	nt_mat_mul(v2m, NT_CMAT(gc2v), gc2m);
}

void nt_initial_state(const nt_settings *s, nt_canonical *c)
{
	const nt_initial *in = &s->initial;
	const nt_planet *pl = &s->planet;
	double ned[3][3], v[3], wr[3], gc2m[3][3];
	nt_ned_axes(in->latitude, in->longitude, ned[0], ned[1], ned[2]);
	nt_fixed_from_geodetic(pl, in->latitude, in->longitude, in->altitude,
			       c->P);
	int earth = given_velocity(in, NT_CMAT(ned), v);
	nt_planet_velocity(pl, c->P, wr);
	for (int i = 0; i < 3; i++)
		c->V[i] = v[i] + (earth ? wr[i] : 0);
	initial_attitude(in, NT_CMAT(ned), v, gc2m);
	nt_matrix_to_quat(NT_CMAT(gc2m), c->q);
	/* The earth's rate seen in body axes, for rates given relative to it. */
	const double spin[3] = { 0, 0, in->rates_earth ? pl->rotation_rate : 0 };
	nt_mat_vec(NT_CMAT(gc2m), spin, c->omega);
	for (int i = 0; i < 3; i++)
		c->omega[i] += in->body_rates[i];
}

/* Euler angles of the NED-to-body matrix T ned^T (T inertial to body,
 * ned's rows the local axes): of its nine entries only the five the
 * angles read, each the sum nt_mat_mul_t makes. */
static void euler_angles(const double T[3][3], const double ned[3][3],
			 double e[3])
{
	double m00 = nt_dot3(T[0], ned[0]), m01 = nt_dot3(T[0], ned[1]);
	double m02 = nt_dot3(T[0], ned[2]), m12 = nt_dot3(T[1], ned[2]);
	double m22 = nt_dot3(T[2], ned[2]);
	e[0] = atan2(m01, m00);
	e[1] = -asin(fmax(-1, fmin(1, m02)));
	e[2] = atan2(m12, m22);
}

/* What the forces need: where the body is and how it is turned.  Kept
 * apart from motion() because it runs at every evaluation. */
static void geodetic(const nt_settings *s, double t, const nt_canonical *c,
		     nt_environment *env)
{
	double fixed[3];
	nt_earth_to_fixed(&s->planet, t, c->P, fixed);
	nt_geodetic_from_fixed(&s->planet, fixed, &env->latitude,
			       &env->longitude, &env->altitude);
	memcpy(env->position_fixed, fixed, sizeof fixed);
	env->have_latlon = 1;
}

/* lean: latitude and longitude are not wanted (an altitude-only
 * atmosphere); on a sphere the altitude alone is then |P| - radius. */
static int sphere_altitude(const nt_settings *s, int lean)
{
	return lean && s->planet.flattening == 0;
}

static void position(const nt_settings *s, double t, const nt_canonical *c,
		     int lean, nt_environment *env)
{
	if (sphere_altitude(s, lean)) {
		env->altitude = nt_sphere_altitude(&s->planet, c->P);
		env->latitude = env->longitude = 0;
		env->have_latlon = 0;
	} else {
		geodetic(s, t, c, env);
	}
	env->have_ned = 0;
	env->has_aero = 0;
}

static void position_and_attitude(const nt_settings *s, double t,
				  const nt_canonical *c, int lean,
				  nt_environment *env)
{
	position(s, t, c, lean, env);
	nt_quat_to_matrix(c->q, env->T);
}

/* The local north, east, down axes in inertial components, on demand. */
static void local_axes(const nt_settings *s, double t, nt_environment *env)
{
	double ned_fixed[3][3];
	if (env->have_ned)
		return;
	env->have_ned = 1;
	if (s->planet.rotation_rate == 0) { /* earth-fixed axes are inertial */
		nt_ned_axes(env->latitude, env->longitude, env->ned[0],
			    env->ned[1], env->ned[2]);
		return;
	}
	nt_ned_axes(env->latitude, env->longitude, ned_fixed[0], ned_fixed[1],
		    ned_fixed[2]);
	for (int k = 0; k < 3; k++)
		nt_earth_to_inertial(&s->planet, t, ned_fixed[k], env->ned[k]);
}

/* What guards and outputs add: the motion relative to the earth, the
 * Euler angles, gravity. */
static void motion(const nt_settings *s, double t, const nt_canonical *c,
		   nt_environment *env)
{
	double wr[3], v_rel[3], g[3];
	local_axes(s, t, env);
	nt_planet_velocity(&s->planet, c->P, wr);
	for (int i = 0; i < 3; i++)
		v_rel[i] = c->V[i] - wr[i];
	nt_mat_vec(NT_CMAT(env->ned), v_rel, env->velocity_ned);
	env->speed = nt_norm3(v_rel);
	env->inertial_speed = nt_norm3(c->V);
	env->flight_path_angle =
		env->speed > 0 ? asin(-env->velocity_ned[2] / env->speed) : 0;
	nt_gravity(&s->planet, c->P, g);
	env->gravity = nt_norm3(g);
	euler_angles(NT_CMAT(env->T), NT_CMAT(env->ned), env->euler);
}

/* The total angle of attack of the air-relative velocity vb (body
 * axes), in [0, pi]. */
static double angle_of_attack(const double vb[3])
{
	return atan2(hypot(vb[1], vb[2]), vb[0]);
}

/* The numbers of an atmosphere, in the order of air()'s sum, to name the
 * one it refuses. */
#define NONE "below 0 (0 when the model has none)"
static const nt_number_field air_numbers[] = {
	{ "density", "kg/m^3", offsetof(nt_atmosphere, density), 1,
	  "below 0 (a vacuum is 0)" },
	{ "temperature", "K", offsetof(nt_atmosphere, temperature), 1, NONE },
	{ "pressure", "Pa", offsetof(nt_atmosphere, pressure), 1, NONE },
	{ "speed_of_sound", "m/s", offsetof(nt_atmosphere, speed_of_sound), 1,
	  NONE },
	{ "wind_ned", "m/s", offsetof(nt_atmosphere, wind_ned), 3, NULL },
};
#undef NONE

/* The sign bits of the numbers of the air that are never below 0, in
 * one.  Read before air()'s sum, they are or'ed from memory: four
 * instructions, where the least of the doubles (minsd) also cost the
 * register copies the compiler makes around each. */
static inline uint64_t signs_of(const nt_atmosphere *a)
{
	uint64_t t, p, d, s;
	memcpy(&t, &a->temperature, sizeof t);
	memcpy(&p, &a->pressure, sizeof p);
	memcpy(&d, &a->density, sizeof d);
	memcpy(&s, &a->speed_of_sound, sizeof s);
	return t | p | d | s;
}

/* air()'s test again, number by number, once its fast one failed (by a
 * sum that overflowed, or a sign bit that may be a -0's): 0, or
 * NT_ERANGE naming the first number that is not finite or is below 0
 * where it must not be, or when each is but their sum is not, the
 * largest. */
__attribute__((cold, noinline)) static int
air_wrong(const nt_physics *ph, const nt_environment *env, nt_err *err)
{
	nt_number_refusal bad;
	if (!nt_number_refused(air_numbers, sizeof air_numbers /
				 sizeof *air_numbers, &env->air,
				 "too large: the numbers of the air overflow "
				 "when added", &bad))
		return 0; /* a -0 */
	char what[96];
	nt_number_refusal_text(&bad, what, sizeof what);
	nt_err_set(err, "atmosphere plugin '%s' returned %s at altitude "
		   "%.3f m: %s", ph->atmosphere->desc->name, what,
		   env->altitude, bad.why);
	return NT_ERANGE;
}

/* The air at the body; with angles, the angle of attack and the
 * velocity's roll angle too (else NaN: an aero plugin that promised
 * NT_AERO_NO_ANGLES reads the velocity instead).  Inline in each caller,
 * as aero_loads below: both run at every evaluation (loads_of), where
 * the calls and their saved registers were about 25 instructions each. */
static inline __attribute__((always_inline)) int
air(const nt_physics *ph, double t, const nt_canonical *c, int angles,
    nt_environment *env, nt_err *err)
{
	nt_atmo_query q = { t, env->altitude, env->latitude, env->longitude,
			    { c->P[0], c->P[1], c->P[2] }, ph->atmosphere_side };
	int rc = ph->atmosphere_ops->eval(ph->atmosphere, &q, &env->air, err);
	if (rc) {
		nt_err_no_message(err, "eval", rc);
		nt_err_wrap(err, "atmosphere plugin '%s'",
			    ph->atmosphere->desc->name);
		return rc;
	}
	const nt_atmosphere *a = &env->air;
	/* every number finite by one sum (as nt_all_finite), and none but
	 * the wind's below 0 by their sign bits; air_wrong tells a -0, which
	 * is 0, from a number below 0 */
	uint64_t signs = signs_of(a);
	double all = a->density + a->temperature + a->pressure +
		     a->speed_of_sound + a->wind_ned[0] + a->wind_ned[1] +
		     a->wind_ned[2];
	if ((!(all * 0 == 0) || signs >> 63) &&
	    (rc = air_wrong(ph, env, err)))
		return rc;
	double v_air[3], wind[3] = { 0, 0, 0 }, wr[3];
	if (a->wind_ned[0] != 0 || a->wind_ned[1] != 0 || a->wind_ned[2] != 0) {
		if (!env->have_latlon) /* the wind's axes need them */
			geodetic(ph->settings, t, c, env);
		local_axes(ph->settings, t, env);
		nt_mat_t_vec(NT_CMAT(env->ned), a->wind_ned, wind);
	}
	nt_planet_velocity(&ph->settings->planet, c->P, wr);
	for (int i = 0; i < 3; i++)
		v_air[i] = c->V[i] - wr[i] - wind[i];
	nt_mat_vec(NT_CMAT(env->T), v_air, env->velocity_body);
	const double *vb = env->velocity_body;
	env->air_speed = nt_norm3(vb);
	env->alpha = angles ? angle_of_attack(vb) : NAN;
	env->theta_v = angles ? atan2(vb[1], vb[2]) : NAN;
	env->dynamic_pressure = a->density * env->air_speed * env->air_speed / 2;
	env->mach = a->speed_of_sound > 0 ? env->air_speed / a->speed_of_sound
					  : 0;
	return 0;
}

int nt_environment_eval(const nt_physics *ph, double t, const nt_canonical *c,
			nt_environment *env, nt_err *err)
{
	position_and_attitude(ph->settings, t, c, 0, env);
	motion(ph->settings, t, c, env);
	return air(ph, t, c, 1, env, err);
}

int nt_environment_guards(const nt_physics *ph, double t,
			  const nt_canonical *c, unsigned needs,
			  nt_environment *env, nt_err *err)
{
	/* Guards read the altitude, the speed, the air and the heat load:
	 * without the air, neither the attitude nor (for an altitude) the
	 * latitude and longitude. */
	if (needs & NT_NEED_AIR)
		position_and_attitude(ph->settings, t, c,
				      ph->atmosphere_altitude_only, env);
	else
		position(ph->settings, t, c, 1, env);
	if (needs & NT_NEED_SPEED) {
		double wr[3], v_rel[3];
		nt_planet_velocity(&ph->settings->planet, c->P, wr);
		for (int i = 0; i < 3; i++)
			v_rel[i] = c->V[i] - wr[i];
		env->speed = nt_norm3(v_rel);
	}
	return (needs & NT_NEED_AIR) ? air(ph, t, c, 1, env, err) : 0;
}

static inline __attribute__((always_inline)) int
aero_loads(const nt_physics *ph, double t, const nt_canonical *c,
	   const nt_environment *env, nt_aero_loads *loads, nt_err *err)
{
	nt_aero_query q = {
		.t = t, .altitude = env->altitude,
		.velocity_body = { env->velocity_body[0], env->velocity_body[1],
				   env->velocity_body[2] },
		.speed = env->air_speed, .alpha = env->alpha,
		.theta_v = env->theta_v,
		.omega = { c->omega[0], c->omega[1], c->omega[2] },
		.density = env->air.density,
		.dynamic_pressure = env->dynamic_pressure, .mach = env->mach,
		.side = ph->aero_side,
	};
	/* The air turns with the planet: rates relative to it (the same
	 * as the body's on a planet that does not turn). */
	double rate = ph->settings->planet.rotation_rate;
	for (int i = 0; i < 3; i++)
		q.omega_air[i] = c->omega[i] - rate * env->T[i][2];
	int rc = ph->aero_ops->eval(ph->aero, &q, loads, err);
	if (rc) {
		nt_err_no_message(err, "eval", rc);
		nt_err_wrap(err, "aero plugin '%s'", ph->aero->desc->name);
		return rc;
	}
	/* every number finite by one sum (as sum_finite in simulation.c:
	 * loads beyond 1e307 count as not finite) */
	const double *f = loads->force, *m = loads->moment;
	double all = (f[0] + m[0]) + (f[1] + m[1]) + (f[2] + m[2]);
	if (!(all * 0 == 0)) {
		nt_err_set(err, "aero plugin '%s' returned a non-finite force "
			   "or moment at altitude %.3f m, alpha %.6g rad",
			   ph->aero->desc->name, env->altitude,
			   angle_of_attack(env->velocity_body));
		return NT_ERANGE;
	}
	return 0;
}

int nt_environment_aero(const nt_physics *ph, double t, const nt_canonical *c,
			nt_environment *env, nt_err *err)
{
	nt_aero_loads loads;
	int rc = aero_loads(ph, t, c, env, &loads, err);
	for (int i = 0; i < 3; i++) {
		env->aero.force[i] = rc ? NAN : loads.force[i];
		env->aero.moment[i] = rc ? NAN : loads.moment[i];
	}
	env->has_aero = rc == 0;
	return rc;
}

/* The moment on a varying body b (body axes): the aero moment moved from
 * the reference point to b's centre of mass, M - cm x F, and the angular
 * momentum the mass lost takes away, (1 - spin_kept) I' omega (see
 * nt_mass_eval); and I' omega into iw. */
static void body_moment(const nt_body *b, const nt_aero_loads *loads,
			double heating, const double w[3], double m[3],
			double iw[3])
{
	double cxf[3], rate[3][3];
	nt_cross3(b->v.cm, loads->force, cxf);
	nt_body_inertia_rate(b, heating, rate);
	nt_mat_vec(NT_CMAT(rate), w, iw);
	for (int i = 0; i < 3; i++)
		m[i] = loads->moment[i] - cxf[i] + (1 - b->d.spin_kept) * iw[i];
}

/* omega' = I^-1 (H' - I' omega): what of H' the inertia's change takes. */
static void body_rates(const nt_body *b, const double iw[3],
		       nt_canonical_rates *r)
{
	double dh[3];
	for (int i = 0; i < 3; i++)
		dh[i] = r->H[i] - iw[i];
	nt_mat_vec(NT_CMAT(b->v.inertia_inv), dh, r->omega);
}

/* The stagnation-point heating rate in env's air (0 without [vehicle]
 * nose_radius). */
static inline double heating_of(const nt_settings *s,
				const nt_environment *env)
{
	return s->nose_radius > 0 ? nt_sutton_graves(s->heating_constant,
						     env->air.density,
						     env->air_speed,
						     s->nose_radius)
				  : 0;
}

/* nt_loads_eval, inline in nt_rates_eval (the hot path of every method
 * but the splitting ones). */
static inline int loads_of(const nt_physics *ph, double t,
			   const nt_canonical *c, const double (*T)[3],
			   const nt_body *b, double moment[3], double iw[3],
			   nt_environment *env, nt_err *err)
{
	const nt_settings *s = ph->settings;
	nt_aero_loads loads;
	/* Only what the forces need: env's motion fields stay unset here. */
	if (T) { /* the caller's T(q/|q|) */
		position(s, t, c, ph->atmosphere_altitude_only, env);
		memcpy(env->T, T, sizeof env->T);
	} else {
		position_and_attitude(s, t, c, ph->atmosphere_altitude_only,
				      env);
	}
	int rc = air(ph, t, c, !ph->aero_no_angles, env, err);
	if (rc == 0)
		rc = aero_loads(ph, t, c, env, &loads, err);
	if (rc)
		return rc;
	env->aero = loads;
	env->has_aero = 1;
	env->heating = heating_of(s, env);
	iw[0] = iw[1] = iw[2] = 0;
	if (b)
		body_moment(b, &loads, env->heating, c->omega, moment, iw);
	else
		memcpy(moment, loads.moment, 3 * sizeof *moment);
	return 0;
}

int nt_loads_eval(const nt_physics *ph, double t, const nt_canonical *c,
		  const double (*T)[3], const nt_body *b, double moment[3],
		  double iw[3], nt_environment *env, nt_err *err)
{
	return loads_of(ph, t, c, T, b, moment, iw, env, err);
}

/* The rotational rates of nt_rates_eval that `rates` asks for (H' for
 * omega' too), the others NaN.  Inline in rates_of's two callers, as it
 * was in the one there was: it runs at every evaluation. */
static inline __attribute__((always_inline)) void
rotation_rates(const nt_canonical *c, const nt_vehicle *v, const nt_body *b,
	       const double iw[3], unsigned rates, nt_canonical_rates *r)
{
	/* q, omega and H lie in one run of 10 numbers: NaN first, in a few
	 * moves, where not all of them are read */
	_Static_assert(offsetof(nt_canonical_rates, omega) ==
				       offsetof(nt_canonical_rates, q) +
					       4 * sizeof(double) &&
			       offsetof(nt_canonical_rates, H) ==
				       offsetof(nt_canonical_rates, omega) +
					       3 * sizeof(double),
		       "q, omega, H adjacent");
	static const double unread[10] = { NAN, NAN, NAN, NAN, NAN,
					   NAN, NAN, NAN, NAN, NAN };
	if (rates != NT_RATES_ALL)
		memcpy((char *)r + offsetof(nt_canonical_rates, q), unread,
		       sizeof unread);
	if (rates & (NT_RATE_H | NT_RATE_OMEGA)) {
		double h[3], wxh[3];
		nt_mat_vec(NT_CMAT(v->inertia), c->omega, h);
		nt_cross3(c->omega, h, wxh);
		for (int i = 0; i < 3; i++)
			r->H[i] = r->moment[i] - wxh[i];
	}
	if ((rates & NT_RATE_OMEGA) && b)
		body_rates(b, iw, r); /* omega' = I^-1 (H' - I' omega) */
	else if (rates & NT_RATE_OMEGA)
		nt_mat_vec(NT_CMAT(v->inertia_inv), r->H, r->omega);
	if (rates & NT_RATE_Q) {
		nt_quat_Q_mul(c->q, c->omega, r->q);
		for (int i = 0; i < 4; i++)
			r->q[i] /= 2;
	}
}

/* The rates from the loads: the moment already in r, the aero force in
 * body axes T, I' omega in iw.  Inline in both callers: nt_rates_eval
 * runs at every evaluation. */
static inline __attribute__((always_inline)) void
rates_of(const nt_physics *ph, const nt_canonical *c, const nt_body *b,
	 unsigned rates, const double T[3][3], const double force[3],
	 const double iw[3], nt_canonical_rates *r)
{
	const nt_settings *s = ph->settings;
	const nt_vehicle *v = b ? &b->v : &s->vehicle;
	double g[3], f_inertial[3];
	nt_gravity(&s->planet, c->P, g);
	nt_mat_t_vec(T, force, f_inertial);
	for (int i = 0; i < 3; i++) {
		r->P[i] = c->V[i];
		r->V[i] = g[i] + f_inertial[i] / v->mass;
	}
	rotation_rates(c, v, b, iw, rates, r);
}

int nt_rates_eval(const nt_physics *ph, double t, const nt_canonical *c,
		  const nt_body *b, unsigned rates, nt_canonical_rates *r,
		  nt_environment *env, nt_err *err)
{
	double iw[3]; /* I' omega */
	int rc = loads_of(ph, t, c, NULL, b, r->moment, iw, env, err);
	if (rc == 0)
		rates_of(ph, c, b, rates, NT_CMAT(env->T), env->aero.force, iw,
			 r);
	return rc;
}

int nt_loads_of_record(const nt_physics *ph, const nt_canonical *c,
		       const nt_environment *env, nt_loads *out)
{
	const nt_settings *s = ph->settings;
	/* the record's air is at the geodetic altitude; an evaluation's
	 * (loads_of) at |P| - radius where that is shorter (position) */
	if (!env->has_aero ||
	    (sphere_altitude(s, ph->atmosphere_altitude_only) &&
	     !(nt_sphere_altitude(&s->planet, c->P) == env->altitude)))
		return 0;
	memcpy(out->T, env->T, sizeof out->T);
	out->aero = env->aero;
	out->heating = heating_of(s, env);
	return 1;
}

void nt_rates_of_loads(const nt_physics *ph, const nt_canonical *c,
		       unsigned rates, const nt_loads *l,
		       nt_canonical_rates *r)
{
	static const double no_iw[3] = { 0, 0, 0 }; /* a constant body */
	memcpy(r->moment, l->aero.moment, sizeof r->moment);
	rates_of(ph, c, NULL, rates, NT_CMAT(l->T), l->aero.force, no_iw, r);
}

double nt_downrange(const nt_settings *s, const double p0[3], double t,
		    const double p[3])
{
	double fixed[3], x[3];
	nt_earth_to_fixed(&s->planet, t, p, fixed);
	nt_cross3(p0, fixed, x);
	return s->planet.radius * atan2(nt_norm3(x), nt_dot3(p0, fixed));
}

int nt_quantity_value(nt_quantity q, double t, const nt_environment *env,
		      double *out, nt_err *err)
{
	switch (q) {
	case NT_Q_TIME: *out = t; return 0;
	case NT_Q_ALTITUDE: *out = env->altitude; return 0;
	case NT_Q_SPEED: *out = env->speed; return 0;
	case NT_Q_DYNAMIC_PRESSURE: *out = env->dynamic_pressure; return 0;
	case NT_Q_HEAT_LOAD: *out = env->heat_load; return 0;
	case NT_Q_MACH:
		if (env->air.speed_of_sound > 0) {
			*out = env->mach;
			return 0;
		}
		return nt_err_set(err, "a guard on Mach needs an atmosphere "
				  "that gives a speed of sound");
	}
	return nt_err_set(err, "unknown guard quantity %d", (int)q);
}

/* What nutate_conditions shares with nt_environment, by name: numbers
 * and structs, then arrays. */
#define SHARED_FIELDS(X)                                                      \
	X(altitude) X(latitude) X(longitude) X(speed) X(flight_path_angle)    \
	X(inertial_speed) X(gravity) X(air) X(air_speed) X(alpha) X(theta_v)  \
	X(dynamic_pressure) X(mach) X(has_aero) X(aero)
#define SHARED_ARRAYS(X)                                                      \
	X(velocity_ned) X(euler) X(position_fixed) X(velocity_body)

void nt_conditions_of(const nt_environment *e, nutate_conditions *out)
{
	/* field by field, not a compound literal: that zeroes the whole
	 * struct first, a third of the copy's instructions at every row */
#define COPY_FIELD(f) out->f = e->f;
#define COPY_ARRAY(f) memcpy(out->f, e->f, sizeof out->f);
	SHARED_FIELDS(COPY_FIELD)
	SHARED_ARRAYS(COPY_ARRAY)
#undef COPY_FIELD
#undef COPY_ARRAY
}
