/* physics.c - initial state, environment and force assembly. */
#include <math.h>
#include <string.h>

#include "error.h"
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

void nt_initial_state(const nt_settings *s, nt_canonical *c)
{
	const nt_initial *in = &s->initial;
	double phi = in->latitude, lam = in->longitude, az = in->azimuth;
	double g = in->flight_path_angle, a0 = in->angle_of_attack;
	double up[3] = { cos(phi) * cos(lam), cos(phi) * sin(lam), sin(phi) };
	double east[3] = { -sin(lam), cos(lam), 0 };
	double north[3] = { -sin(phi) * cos(lam), -sin(phi) * sin(lam),
			    cos(phi) };
	double u1[3];
	for (int i = 0; i < 3; i++) {
		c->P[i] = (s->planet.radius + in->altitude) * up[i];
		u1[i] = sin(g) * up[i] +
			cos(g) * (cos(az) * north[i] + sin(az) * east[i]);
		c->V[i] = in->speed * u1[i];
	}
	double gc2v[3][3], gc2m[3][3];
	velocity_frame(u1, up, east, north, az, gc2v);
	const double v2m[3][3] = { { cos(a0), 0, -sin(a0) },
				   { 0, 1, 0 },
				   { sin(a0), 0, cos(a0) } };
	nt_mat_mul(v2m, NT_CMAT(gc2v), gc2m);
	nt_matrix_to_quat(NT_CMAT(gc2m), c->q);
	memcpy(c->omega, in->body_rates, sizeof c->omega);
}

static void geometry(const nt_settings *s, const nt_canonical *c,
		     nt_environment *env)
{
	double r = nt_norm3(c->P);
	env->altitude = r - s->planet.radius;
	env->latitude = asin(c->P[2] / r);
	env->longitude = atan2(c->P[1], c->P[0]);
	env->speed = nt_norm3(c->V);
	double radial = nt_dot3(c->V, c->P) / r;
	env->flight_path_angle = env->speed > 0 ? asin(radial / env->speed)
						: 0;
	nt_quat_to_matrix(c->q, env->T);
}

static int finite_n(const double *v, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(v[i]))
			return 0;
	return 1;
}

static int air(const nt_physics *ph, double t, const nt_canonical *c,
	       nt_environment *env, nt_err *err)
{
	nt_atmo_query q = { t, env->altitude, env->latitude, env->longitude,
			    { c->P[0], c->P[1], c->P[2] }, ph->atmosphere_side };
	int rc = ph->atmosphere_ops->eval(ph->atmosphere, &q, &env->air, err);
	if (rc)
		return rc;
	const nt_atmosphere *a = &env->air;
	if (!isfinite(a->density) || a->density < 0 ||
	    !isfinite(a->temperature) || !isfinite(a->pressure) ||
	    !isfinite(a->speed_of_sound) || !finite_n(a->wind, 3)) {
		nt_err_set(err, "atmosphere plugin '%s' returned a non-finite "
			   "or negative value (density %g kg/m^3) at altitude "
			   "%.3f m", ph->atmosphere->desc->name, a->density,
			   env->altitude);
		return NT_ERANGE;
	}
	double v_air[3];
	for (int i = 0; i < 3; i++)
		v_air[i] = c->V[i] - a->wind[i];
	nt_mat_vec(NT_CMAT(env->T), v_air, env->velocity_body);
	const double *vb = env->velocity_body;
	env->air_speed = nt_norm3(vb);
	env->alpha = atan2(hypot(vb[1], vb[2]), vb[0]);
	env->theta_v = atan2(vb[1], vb[2]);
	env->dynamic_pressure = a->density * env->air_speed * env->air_speed / 2;
	env->mach = a->speed_of_sound > 0 ? env->air_speed / a->speed_of_sound
					  : 0;
	return 0;
}

int nt_environment_eval(const nt_physics *ph, double t, const nt_canonical *c,
			nt_environment *env, nt_err *err)
{
	geometry(ph->settings, c, env);
	return air(ph, t, c, env, err);
}

static int aero_loads(const nt_physics *ph, double t, const nt_canonical *c,
		      const nt_environment *env, nt_aero_loads *loads,
		      nt_err *err)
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
	int rc = ph->aero_ops->eval(ph->aero, &q, loads, err);
	if (rc)
		return rc;
	if (!finite_n(loads->force, 3) || !finite_n(loads->moment, 3)) {
		nt_err_set(err, "aero plugin '%s' returned a non-finite force "
			   "or moment at altitude %.3f m, alpha %.6g rad",
			   ph->aero->desc->name, env->altitude, env->alpha);
		return NT_ERANGE;
	}
	return 0;
}

int nt_rates_eval(const nt_physics *ph, double t, const nt_canonical *c,
		  nt_canonical_rates *r, nt_environment *env, nt_err *err)
{
	const nt_settings *s = ph->settings;
	nt_aero_loads loads;
	int rc = nt_environment_eval(ph, t, c, env, err);
	if (rc == 0)
		rc = aero_loads(ph, t, c, env, &loads, err);
	if (rc)
		return rc;
	double rad = nt_norm3(c->P);
	double g = -s->planet.gm / (rad * rad * rad);
	double f_inertial[3], h[3], wxh[3];
	nt_mat_t_vec(NT_CMAT(env->T), loads.force, f_inertial);
	nt_mat_vec(s->vehicle.inertia, c->omega, h);
	nt_cross3(c->omega, h, wxh);
	for (int i = 0; i < 3; i++) {
		r->P[i] = c->V[i];
		r->V[i] = g * c->P[i] + f_inertial[i] / s->vehicle.mass;
		r->H[i] = loads.moment[i] - wxh[i];
	}
	nt_mat_vec(s->vehicle.inertia_inv, r->H, r->omega);
	nt_quat_Q_mul(c->q, c->omega, r->q);
	for (int i = 0; i < 4; i++)
		r->q[i] /= 2;
	return 0;
}

double nt_downrange(const nt_settings *s, const double p0[3],
		    const double p[3])
{
	double x[3];
	nt_cross3(p0, p, x);
	return s->planet.radius * atan2(nt_norm3(x), nt_dot3(p0, p));
}

int nt_quantity_value(nt_quantity q, double t, const nt_environment *env,
		      double *out, nt_err *err)
{
	switch (q) {
	case NT_Q_TIME: *out = t; return 0;
	case NT_Q_ALTITUDE: *out = env->altitude; return 0;
	case NT_Q_SPEED: *out = env->speed; return 0;
	case NT_Q_DYNAMIC_PRESSURE: *out = env->dynamic_pressure; return 0;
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
