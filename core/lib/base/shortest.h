/* shortest.h - the fewest decimal digits that read back as a double
 * (shortest.c).  Internal to the library: numtext.c writes them. */
#ifndef NUTATE_SHORTEST_H
#define NUTATE_SHORTEST_H

#include <stdint.h>

/* x > 0 finite as digits 10^exponent, digits with the fewest decimal
 * digits whose text reads back as x (strtod, rounding to nearest) and,
 * of those, the nearest to x (ties to even digits). */
void nt_shortest_digits(double x, uint64_t *digits, int *exponent);

/* floor(log10(2^e)) for |e| < 1650 (numtext.c and shortest.c). */
static inline int nt_log10_pow2(int e)
{
	return (int)(((int64_t)e * 78913) >> 18);
}

#endif
