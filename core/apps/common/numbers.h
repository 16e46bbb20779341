/* numbers.h - the numbers of the applications' own files (a study's
 * values and thesis values, a dispersion's distributions and
 * correlations), read as a config's are: by the library's reader, so
 * that what a config takes, they take, and what it refuses (hexadecimal,
 * nan, a number too large or too small for a double) they refuse with
 * the same words. */
#ifndef NUTATE_NUMBERS_H
#define NUTATE_NUMBERS_H

#include "nutate/nutate.h"

/* One number, "0.5" or "1/16", alone in text: 0, or -1 with the reason
 * in err (may be NULL). */
int nt_app_number(const char *text, double *out, nutate_error *err);

/* Whether word, after numbers, is their unit and not one more number:
 * it is no number, and either does not begin as one (a digit, sign or
 * point) or is a unit nutate knows ("1/s").  So "1e-400" is a bad
 * number, refused as one, not an unknown unit. */
int nt_app_is_unit_word(const char *word);

#endif
