/* layout.c - the size of every public struct the Python package mirrors
 * with ctypes (core/python/nutate/_lib.py), and the offset and size of
 * each member, as the compiler lays them out from the headers.
 * test_layout.py compares them with the mirrors: a struct changed in
 * nutate.h, plugin.h or apps.h without its mirror fails the test.
 *
 * Output: "STRUCT SIZE" and "STRUCT.MEMBER OFFSET SIZE" lines, then
 * "CONST NAME VALUE" lines for the enums and flags the package uses. */
#include <stddef.h>
#include <stdio.h>

#include "nutate/apps.h"
#include "nutate/nutate.h"

#define S(t) printf("%s %zu\n", #t, sizeof(t))
#define M(t, m)                                                              \
	printf("%s.%s %zu %zu\n", #t, #m, offsetof(t, m),                     \
	       sizeof(((t *)0)->m))
#define C(name) printf("CONST %s %ld\n", #name, (long)(name))

int main(void)
{
	S(nt_err);
	M(nt_err, msg);

	S(nt_param);
	M(nt_param, key); M(nt_param, type); M(nt_param, unit);
	M(nt_param, default_value); M(nt_param, flags); M(nt_param, count);
	M(nt_param, min); M(nt_param, max); M(nt_param, choices);
	M(nt_param, doc);

	S(nt_vehicle);
	M(nt_vehicle, mass); M(nt_vehicle, length); M(nt_vehicle, diameter);
	M(nt_vehicle, inertia); M(nt_vehicle, inertia_inv);
	M(nt_vehicle, cm);

	S(nt_planet);
	M(nt_planet, radius); M(nt_planet, gm); M(nt_planet, flattening);
	M(nt_planet, j2); M(nt_planet, rotation_rate);

	S(nt_canonical);
	M(nt_canonical, P); M(nt_canonical, V); M(nt_canonical, q);
	M(nt_canonical, omega);

	S(nt_atmosphere);
	M(nt_atmosphere, temperature); M(nt_atmosphere, pressure);
	M(nt_atmosphere, density); M(nt_atmosphere, speed_of_sound);
	M(nt_atmosphere, wind_ned);

	S(nt_aero_loads);
	M(nt_aero_loads, force); M(nt_aero_loads, moment);

	S(nutate_context_options);
	M(nutate_context_options, plugin_path);
	M(nutate_context_options, no_default_path);
	M(nutate_context_options, log); M(nutate_context_options, log_user);

	S(nutate_plugin_info);
	M(nutate_plugin_info, name); M(nutate_plugin_info, version);
	M(nutate_plugin_info, doc); M(nutate_plugin_info, file);
	M(nutate_plugin_info, kind); M(nutate_plugin_info, kind_name);
	M(nutate_plugin_info, params); M(nutate_plugin_info, abi_major);
	M(nutate_plugin_info, abi_minor);

	S(nutate_section_info);
	M(nutate_section_info, name); M(nutate_section_info, params);
	M(nutate_section_info, doc);

	S(nutate_doc_entry);
	M(nutate_doc_entry, section); M(nutate_doc_entry, key);
	M(nutate_doc_entry, value); M(nutate_doc_entry, file);
	M(nutate_doc_entry, line);

	S(nutate_model_info);
	M(nutate_model_info, config); M(nutate_model_info, integrator);
	M(nutate_model_info, policy); M(nutate_model_info, n_formulations);
	M(nutate_model_info, output_dir); M(nutate_model_info, imperial);
	M(nutate_model_info, stop_altitude); M(nutate_model_info, planet);
	M(nutate_model_info, vehicle);

	S(nutate_conditions);
	M(nutate_conditions, altitude); M(nutate_conditions, latitude);
	M(nutate_conditions, longitude); M(nutate_conditions, speed);
	M(nutate_conditions, flight_path_angle);
	M(nutate_conditions, inertial_speed);
	M(nutate_conditions, velocity_ned); M(nutate_conditions, euler);
	M(nutate_conditions, gravity); M(nutate_conditions, position_fixed);
	M(nutate_conditions, air); M(nutate_conditions, velocity_body);
	M(nutate_conditions, air_speed); M(nutate_conditions, alpha);
	M(nutate_conditions, theta_v); M(nutate_conditions, dynamic_pressure);
	M(nutate_conditions, mach); M(nutate_conditions, has_aero);
	M(nutate_conditions, aero);

	S(nutate_event);
	M(nutate_event, name); M(nutate_event, t); M(nutate_event, state);
	M(nutate_event, env); M(nutate_event, downrange);
	M(nutate_event, formulation); M(nutate_event, step);
	M(nutate_event, heat_load); M(nutate_event, body);

	S(nutate_flight);
	M(nutate_flight, status); M(nutate_flight, message);
	M(nutate_flight, impacted); M(nutate_flight, impact);
	M(nutate_flight, has_final); M(nutate_flight, final);
	M(nutate_flight, events); M(nutate_flight, n_events);
	M(nutate_flight, cap_events); M(nutate_flight, rhs_evaluations);
	M(nutate_flight, steps); M(nutate_flight, rejected_steps);
	M(nutate_flight, rereferences); M(nutate_flight, switches);
	M(nutate_flight, wall_time); M(nutate_flight, cpu_time);

	S(nutate_observer);
	M(nutate_observer, event); M(nutate_observer, values);
	M(nutate_observer, user); M(nutate_observer, interval);
	M(nutate_observer, every_step);

	S(nutate_column);
	M(nutate_column, name); M(nutate_column, unit); M(nutate_column, doc);

	S(nutate_fly_options);
	M(nutate_fly_options, observer); M(nutate_fly_options, stop);
	M(nutate_fly_options, output_dir); M(nutate_fly_options, skip_events);

	S(nutate_mc_options);
	M(nutate_mc_options, runs); M(nutate_mc_options, jobs);
	M(nutate_mc_options, output_dir); M(nutate_mc_options, overrides);
	M(nutate_mc_options, n_overrides); M(nutate_mc_options, log);
	M(nutate_mc_options, out); M(nutate_mc_options, stop);
	M(nutate_mc_options, resume); M(nutate_mc_options, force);

	/* The enums' size: ctypes mirrors them as int. */
	printf("ENUM nt_kind %zu\nENUM nt_ptype %zu\nENUM nutate_status %zu\n",
	       sizeof(nt_kind), sizeof(nt_ptype), sizeof(nutate_status));
	printf("ENUM sig_atomic_t %zu\n", sizeof(sig_atomic_t));

	C(NT_OK); C(NT_EINVAL); C(NT_ENOMEM); C(NT_ERANGE); C(NT_EFAIL);
	C(NT_ESINGULAR);
	C(NT_KIND_FORMULATION); C(NT_KIND_ATMOSPHERE); C(NT_KIND_AERO);
	C(NT_KIND_POLICY);
	C(NT_P_REAL); C(NT_P_VECTOR); C(NT_P_INT); C(NT_P_BOOL); C(NT_P_ENUM);
	C(NT_P_STRING);
	C(NT_P_PLUGIN);
	C(NT_P_REQUIRED); C(NT_P_REPEATABLE); C(NT_P_MIN_EXCLUSIVE);
	C(NT_P_MAX_EXCLUSIVE); C(NT_P_RANGE);
	C(NT_LOG_ERROR); C(NT_LOG_WARN); C(NT_LOG_INFO); C(NT_LOG_DEBUG);
	C(NUTATE_COMPLETED); C(NUTATE_UNSTABLE); C(NUTATE_FAILED);
	C(NUTATE_INTERRUPTED);
	return 0;
}
