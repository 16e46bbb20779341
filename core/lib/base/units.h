/* units.h - physical units: parse "slug*ft^2" or "ft/s" into a factor to SI
 * and a dimension, and parse config values "12000 ft/s", "1/16 s",
 * "8.0 63.9 64.1 slug*ft^2".  A bare number means SI. */
#ifndef NUTATE_UNITS_H
#define NUTATE_UNITS_H

#include <stddef.h>

/* Exponents of the base dimensions, in halves (kg^0.5 is mass 1, kg is
 * mass 2: the Sutton-Graves constant is kg^0.5/m).  Angle is a dimension
 * of its own so that "alpha = 5 ft" is caught. */
typedef struct nt_dim {
	short length, mass, time, angle, temperature;
} nt_dim;

typedef struct nt_unit {
	double factor; /* SI value = number * factor */
	nt_dim dim;
} nt_unit;

/* Parse a unit expression: products with '*', one '/', powers with '^n'
 * (n may be negative, and a whole or half number: "kg^0.5"), e.g.
 * "slug*ft^2", "ft^3/s^2", "kg/m^3", "1/s", "deg".
 * The empty string is dimensionless with factor 1.  Returns 0, or -1 with
 * a message (naming the unknown unit) in msg. */
int nt_unit_parse(const char *text, nt_unit *out, char *msg, size_t msg_len);

/* The name of the i-th unit known by name (NULL past the last), in the
 * order the unknown-unit message lists them. */
const char *nt_unit_name(size_t i);
int nt_dim_equal(nt_dim a, nt_dim b);

/* A person's name for a dimension: "length", "speed", "inertia", ...
 * Falls back to the SI form ("m^2 kg s^-1") for unnamed dimensions.
 * Writes into buf and returns it. */
const char *nt_dim_name(nt_dim d, char *buf, size_t len);

/* The SI unit of a dimension, e.g. "m/s", "kg*m^2".  Writes into buf.
 * Dimensionless gives "" (the unit expression nt_unit_parse takes for
 * it); unnamed dimensions give a parseable form such as "m^2*kg/s^3". */
const char *nt_dim_si_unit(nt_dim d, char *buf, size_t len);

/* Parse `count` numbers, then an optional unit whose dimension must equal
 * that of `expected_unit` (a unit expression such as "ft/s"; "" or NULL for
 * dimensionless).  No unit means SI.  Numbers may be written as fractions
 * ("1/16").  Rejects non-finite numbers, missing or extra numbers, unknown
 * units and units of the wrong dimension, with a message such as
 * "'ft' is a length, expected a speed (e.g. m/s or ft/s)".
 * On success writes count SI values to out and, if rest is not NULL, sets
 * *rest to the first character after the unit (else the whole text must be
 * consumed, trailing blanks aside).
 *
 * Details: numbers are separated by blanks and/or one comma; nan, inf and
 * hex floats are refused.  A dimensionless value (expected_unit "" or
 * NULL) takes no unit at all.  With rest, the token after the numbers is
 * the unit only if it parses as a unit (then its dimension is checked);
 * otherwise it is left to the caller and the values are SI, so that
 * "400000 ft angmom 16 s" can be read in pieces.  *rest points at the
 * next token, blanks skipped.  out is untouched on failure; msg is "" on
 * success. */
int nt_quantity_parse(const char *text, const char *expected_unit,
		      double *out, size_t count, const char **rest,
		      char *msg, size_t msg_len);

/* Convert an SI value to the unit `unit` (e.g. for output in ft).  Returns
 * 0, or -1 if the unit does not parse. */
int nt_unit_from_si(const char *unit, double si, double *out);

#endif
