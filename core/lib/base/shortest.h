/* shortest.h - the fewest decimal digits that read back as a double
 * (shortest.c), and their text (numtext.c).  Internal to the library:
 * nutate_format_shortest is the public writer. */
#ifndef NUTATE_SHORTEST_H
#define NUTATE_SHORTEST_H

#include <stdint.h>

/* x > 0 finite as digits 10^exponent, digits with the fewest decimal
 * digits whose text reads back as x (strtod, rounding to nearest) and,
 * of those, the nearest to x (ties to even digits); no trailing zero. */
void nt_shortest_digits(double x, uint64_t *digits, int *exponent);

/* x finite as nutate_format_shortest writes it, at s with 48 bytes of
 * room, without a NUL: the length.  For writers that check their room
 * once for many numbers (a trajectory row). */
int nt_write_shortest(char *s, double x);

/* floor(log10(2^e)) for |e| < 1650 (numtext.c and shortest.c). */
static inline int nt_log10_pow2(int e)
{
	return (int)(((int64_t)e * 78913) >> 18);
}

#endif
