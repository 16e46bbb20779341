/* settings.h - the core's own sections ([simulation], [planet],
 * [vehicle], [initial], [output]): their declared parameters and the
 * values read from them, in SI. */
#ifndef NUTATE_SETTINGS_H
#define NUTATE_SETTINGS_H

#include "config.h"
#include "integrator.h"
#include "output_columns.h"
#include "nutate/nutate.h"
#include "nutate/plugin.h"

typedef struct nt_initial {
	double altitude, latitude, longitude, azimuth; /* m, rad */
	double flight_path_angle, speed, angle_of_attack;
	int velocity_earth;      /* speed etc. relative to the rotating earth */
	int has_velocity_ned;
	double velocity_ned[3];  /* m/s, earth-relative, north east down */
	int has_euler;
	double euler_angles[3];  /* yaw pitch roll, rad, NED to body */
	double body_rates[3];    /* rad/s, body axes */
	int rates_earth;         /* body_rates relative to the earth */
} nt_initial;

typedef struct nt_settings {
	const nt_stepper_type *integrator;
	double stop_altitude, max_time, event_tolerance; /* m, s, m */
	double end_time;  /* s; 0: none, the ground ends the run */
	unsigned long max_steps; /* the run fails after this many steps */
	double rtol, atol;
	nt_planet planet;
	nt_vehicle vehicle;
	double nose_radius;     /* m; 0: not given (no heating_rate) */
	double heating_constant; /* kg^0.5/m, Sutton-Graves k */
	nt_initial initial;
	char output_dir[512];
	double output_interval; /* s; 0: every step */
	int imperial;           /* output units */
	int nesc_columns;       /* [output] columns = nesc */
	/* else the columns written, as indices into nt_out_columns */
	unsigned char columns[NT_OUT_COLUMNS];
	size_t n_columns;
} nt_settings;

/* The core's sections and their tables, for validation and 'describe'. */
typedef nutate_section_info nt_core_section;

extern const nt_core_section nt_core_sections[];

/* The number of core sections: nt_core_sections[0..NT_CORE_SECTIONS). */
#define NT_CORE_SECTIONS 5

/* Read and check every core section of ini into s. */
int nt_settings_read(nt_settings *s, nt_ini *ini, nt_err *err);

/* The same, keeping each section's validated view in cfg[i] (the caller
 * frees them, also on failure). */
int nt_settings_read_keep(nt_settings *s, nt_ini *ini,
			  nt_config *cfg[NT_CORE_SECTIONS], nt_err *err);

/* The validated view of core section nt_core_sections[index]. */
int nt_settings_section_config(nt_config **out, nt_ini *ini, int index,
			       nt_err *err);

/* Read core section `name` from its validated view c into s (the other
 * sections' fields stay). */
int nt_settings_apply(nt_settings *s, const char *name, const nt_config *c,
		      nt_err *err);

/* What no single section can check: the stop altitude below the start,
 * an event tolerance doubles can reach at the planet's radius, an output
 * interval above the resolution of time.  cfg: the core sections' views
 * (for the places in messages). */
int nt_settings_check(const nt_settings *s, nt_config *const cfg[],
		      nt_err *err);

/* Index in nt_core_sections of section `name`, or -1. */
int nt_core_section_index(const char *name);

#endif
