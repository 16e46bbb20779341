/* output_columns.c - the columns of trajectory.csv by name, their units,
 * and the choice of `[output] columns`. */
#include <stdio.h>
#include <string.h>

#include "config.h"
#include "output_columns.h"
#include "suggest.h"

#define FT 0.3048
#define PSF 47.88025898033584	   /* Pa per lbf/ft^2 */
#define SLUG_FT2 1.3558179483314004 /* kg m^2 per slug ft^2 */
#define SLUG (0.45359237 * 9.80665 / FT) /* kg per slug: lbf s^2/ft */
#define DEG_RAD (3.14159265358979323846 / 180)
#define G0 9.80665                        /* m/s^2 */
#define BTU_FT2_S (1055.05585262 / (FT * FT)) /* the IT BTU per ft^2, SI */

const nt_out_column nt_out_columns[NT_OUT_COLUMNS] = {
	{ "time", NT_COL_TIME, "time since the start" },
	{ "altitude", NT_COL_LENGTH, "geodetic altitude" },
	{ "latitude", NT_COL_DEG, "geodetic latitude" },
	{ "longitude", NT_COL_DEG, "longitude, earth-fixed" },
	{ "downrange", NT_COL_LENGTH, "over the surface from the start" },
	{ "speed", NT_COL_SPEED, "relative to the earth" },
	{ "flight_path_angle", NT_COL_DEG, "of the earth-relative velocity" },
	{ "angle_of_attack", NT_COL_DEG, "total angle of attack; empty at no "
	  "air speed" },
	{ "dynamic_pressure", NT_COL_PRESSURE, "air-relative" },
	{ "mach", NT_COL_ONE, "empty when the atmosphere gives no speed of "
	  "sound" },
	{ "Px", NT_COL_LENGTH, "position, geocentric inertial" },
	{ "Py", NT_COL_LENGTH, "" },
	{ "Pz", NT_COL_LENGTH, "" },
	{ "Vx", NT_COL_SPEED, "velocity, geocentric inertial" },
	{ "Vy", NT_COL_SPEED, "" },
	{ "Vz", NT_COL_SPEED, "" },
	{ "q1", NT_COL_ONE, "attitude quaternion, q4 scalar" },
	{ "q2", NT_COL_ONE, "" },
	{ "q3", NT_COL_ONE, "" },
	{ "q4", NT_COL_ONE, "" },
	{ "omega1", NT_COL_RATE, "body rates relative to the inertial frame" },
	{ "omega2", NT_COL_RATE, "" },
	{ "omega3", NT_COL_RATE, "" },
	{ "inertial_speed", NT_COL_SPEED, "relative to the inertial frame" },
	{ "v_north", NT_COL_SPEED, "earth-relative velocity, north east down" },
	{ "v_east", NT_COL_SPEED, "" },
	{ "v_down", NT_COL_SPEED, "" },
	{ "yaw", NT_COL_DEG, "3-2-1 Euler angles from north east down" },
	{ "pitch", NT_COL_DEG, "" },
	{ "roll", NT_COL_DEG, "" },
	{ "gravity", NT_COL_ACCEL, "|g| without the centrifugal term" },
	{ "formulation", NT_COL_INDEX, "the formulation flying, as its index "
	  "in the header's key: [0 NAME; 1 NAME; ...]" },
	{ "step", NT_COL_TIME, "the step that ended here" },
	{ "event", NT_COL_INDEX, "1 on an event's row, else 0 (event_name "
	  "and summary.ini name it)" },
	{ "A1", NT_COL_ONE, "amplitude of the quaternion pair (q1, q4)" },
	{ "P1", NT_COL_RAD, "its phase, atan2(q1, q4)" },
	{ "A2", NT_COL_ONE, "amplitude of the quaternion pair (q2, q3)" },
	{ "P2", NT_COL_RAD, "its phase, atan2(q3, q2)" },
	{ "H1", NT_COL_MOMENTUM, "body angular momentum about the axis" },
	{ "Ah", NT_COL_MOMENTUM, "its transverse amplitude" },
	{ "Ph", NT_COL_RAD, "its transverse phase" },
	{ "g_load", NT_COL_G, "sensed acceleration: |aero force| / (mass g0), "
	  "g0 = 9.80665 m/s^2; empty where the aero was not evaluated" },
	{ "heading", NT_COL_DEG, "of the earth-relative velocity, from north "
	  "towards east, 0 to 360; empty when it is vertical" },
	{ "sideslip", NT_COL_DEG, "asin(v / |V|) of the air-relative velocity "
	  "in body axes; empty at no air speed" },
	{ "bank", NT_COL_DEG, "of the wind axes about the air-relative "
	  "velocity, from the vertical plane; empty when that is undefined" },
	{ "heating_rate", NT_COL_HEAT_FLUX, "stagnation-point convective heat "
	  "flux, Sutton-Graves k sqrt(rho / r) V^3, k = [vehicle] "
	  "heating_constant, r = [vehicle] nose_radius; empty without it" },
	{ "heat_load", NT_COL_HEAT_LOAD, "heating_rate integrated with the "
	  "state, by the run's method, from the start; empty without a nose "
	  "radius" },
	{ "mass", NT_COL_MASS, "the body's mass ([vehicle], or the [mass] "
	  "plugin's at this time and heat load)" },
	{ "Ixx", NT_COL_INERTIA, "the body's moments of inertia about its "
	  "centre of mass, body axes" },
	{ "Iyy", NT_COL_INERTIA, "" },
	{ "Izz", NT_COL_INERTIA, "" },
	{ "cm_x", NT_COL_LENGTH, "the centre of mass along the body x axis "
	  "from [vehicle]'s (the aero moments' reference point)" },
	{ "formulation_name", NT_COL_TEXT, "the formulation flying, by its "
	  "[formulation.NAME]" },
	{ "event_name", NT_COL_TEXT, "the event's name on its row, else "
	  "empty" },
};

const char *nt_out_column_unit(nt_column_kind k, int imperial)
{
	static const char *const si[] = { "s", "m", "deg", "m/s", "Pa", "1",
					  "rad/s", "m/s^2", "kg*m^2/s", "rad",
					  "", "g0", "W/m^2", "1", "J/m^2",
					  "kg", "kg*m^2" };
	static const char *const imp[] = { "s", "ft", "deg", "ft/s",
					   "lbf/ft^2", "1", "rad/s", "ft/s^2",
					   "slug*ft^2/s", "rad", "", "g0",
					   "BTU/(ft^2*s)", "1", "BTU/ft^2",
					   "slug", "slug*ft^2" };
	return imperial ? imp[k] : si[k];
}

double nt_out_column_scale(nt_column_kind k, int imperial)
{
	switch (k) {
	case NT_COL_LENGTH: case NT_COL_SPEED: case NT_COL_ACCEL:
		return imperial ? FT : 1;
	case NT_COL_PRESSURE:
		return imperial ? PSF : 1;
	case NT_COL_MOMENTUM: case NT_COL_INERTIA:
		return imperial ? SLUG_FT2 : 1;
	case NT_COL_MASS:
		return imperial ? SLUG : 1;
	case NT_COL_DEG:
		return DEG_RAD;
	case NT_COL_G:
		return G0;
	case NT_COL_HEAT_FLUX: /* W/m^2 per BTU/(ft^2 s), J/m^2 per BTU/ft^2 */
	case NT_COL_HEAT_LOAD:
		return imperial ? BTU_FT2_S : 1;
	default:
		return 1;
	}
}

static int find(const char *word, size_t len)
{
	for (int i = 0; i < NT_OUT_COLUMNS; i++)
		if (strlen(nt_out_columns[i].name) == len &&
		    memcmp(nt_out_columns[i].name, word, len) == 0)
			return i;
	return -1;
}

static int unknown(const char *word, size_t len, char *msg, size_t mlen)
{
	char w[64];
	snprintf(w, sizeof w, "%.*s", (int)(len < 60 ? len : 60), word);
	const char *names[NT_OUT_COLUMNS];
	for (int i = 0; i < NT_OUT_COLUMNS; i++)
		names[i] = nt_out_columns[i].name;
	const char *near = nt_suggest(w, names, NT_OUT_COLUMNS);
	char hint[256];
	snprintf(msg, mlen, "no column named '%s'%s (default, nesc, or the "
		 "names of output columns)", w,
		 nt_did_you_mean(hint, sizeof hint, "; ", '\'', near));
	return -1;
}

/* Each name of a list once, in its order. */
static int choose_names(const char *text, unsigned char *pick, size_t *n,
			char *msg, size_t len)
{
	unsigned char seen[NT_OUT_COLUMNS] = { 0 };
	for (const char *p = text; *p;) {
		p += strspn(p, ", \t");
		size_t w = strcspn(p, ", \t");
		if (!w)
			break;
		int i = find(p, w);
		if (i < 0)
			return unknown(p, w, msg, len);
		if (seen[i]) {
			snprintf(msg, len, "column '%s' is chosen twice",
				 nt_out_columns[i].name);
			return -1;
		}
		seen[i] = 1;
		pick[(*n)++] = (unsigned char)i;
		p += w;
	}
	if (*n == 0) {
		snprintf(msg, len, "no column is chosen (default, nesc, or "
			 "the names of output columns)");
		return -1;
	}
	return 0;
}

int nt_out_columns_choose(const char *text, int amplitudes,
			  unsigned char pick[NT_OUT_COLUMNS], size_t *n,
			  char *msg, size_t len)
{
	*n = 0;
	if (strcmp(text, "default") == 0) {
		for (int i = 0; i < NT_OUT_DEFAULT; i++)
			pick[(*n)++] = (unsigned char)i;
	} else if (choose_names(text, pick, n, msg, len)) {
		return -1;
	}
	for (int i = NT_OUT_DEFAULT; amplitudes && i < NT_OUT_AMPLITUDES_END;
	     i++) {
		int chosen = 0;
		for (size_t k = 0; k < *n; k++)
			chosen |= pick[k] == i;
		if (!chosen)
			pick[(*n)++] = (unsigned char)i;
	}
	return 0;
}
