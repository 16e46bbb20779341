/* shortest.h - the shortest digits of a double by Giulietti's method
 * ("The Schubfach way to render doubles", 2020).  x = c 2^q reads back
 * from every decimal inside its rounding interval R, the halfway points
 * to its neighbours (themselves inside when c is even: strtod rounds ties
 * to even).  Scaled by 10^-k, for the k that makes R between 1 and 10
 * units wide, x and the two ends of R become 64-bit integers by one 64 x
 * 128-bit product each with a table of 126-bit powers of ten
 * (pow10_table.py, at build time), rounded to odd so that whether an end
 * is reached exactly survives the rounding.  Then R holds at most one
 * multiple of ten: when it does, that decimal has the fewest digits;
 * otherwise the digits are those of the scaled x or the integer above,
 * whichever R holds, or the nearer when it holds both (ties to even).
 * Unlike Adams's method (Ryu), no loop drops digits one by one.
 * Internal to the library, and inline: numtext.c's writer (the only
 * caller) runs it for every number of a trajectory row. */
#ifndef NUTATE_SHORTEST_H
#define NUTATE_SHORTEST_H

#include <stdint.h>
#include <string.h>

#include "pow10_table.h"

/* floor(log10(2^e)) for |e| < 1650 (here and in numtext.c). */
static inline int nt_log10_pow2(int e)
{
	return (int)(((int64_t)e * 78913) >> 18);
}

__extension__ typedef unsigned __int128 u128; /* gcc and clang */

/* floor(log10(3/4 2^q)) and floor(log2(10^e)) over a double's exponents
 * (pow10_table.py checks both exactly at build time). */
static inline int log10_three_quarters_pow2(int q)
{
	return (int)(((int64_t)q * 315653 - 130822) >> 20);
}

static inline int log2_pow10(int e)
{
	return (int)(((int64_t)e * 1741647) >> 19);
}

/* cp g 2^-127 rounded to odd (the floor, with its lowest bit set when
 * anything was cut off), g = g1 2^63 + g0 the table's entry (g[0] = g1,
 * g[1] = g0).  Enough of the product survives for every comparison made
 * with it (the paper's section 9). */
static inline uint64_t round_to_odd(const uint64_t g[2], uint64_t cp)
{
	u128 high = (u128)g[0] * cp;
	uint64_t x1 = (uint64_t)(((u128)g[1] * cp) >> 64);
	uint64_t z = ((uint64_t)high >> 1) + x1;
	uint64_t floor = (uint64_t)(high >> 64) + (z >> 63);
	return floor | (((z & INT64_MAX) + INT64_MAX) >> 63);
}

/* The decimal of x = c 2^q (0 < c < 2^53) with the fewest digits in its
 * rounding interval: digits 10^exponent, trailing zeros left in. */
static inline void shortest_decimal(uint64_t c, int q, int regular,
				    uint64_t *digits, int *exponent)
{
	/* c 2^q, its lower and upper bounds, times 4 */
	uint64_t cb = c << 2, cbr = cb + 2, cbl = regular ? cb - 2 : cb - 1;
	uint64_t open = c & 1; /* an odd c: the bounds read as its neighbours */
	/* at a power of two the gap below is half the gap above, and 3/4 of
	 * it sets the scale */
	int k = regular ? nt_log10_pow2(q) : log10_three_quarters_pow2(q);
	int h = q + log2_pow10(-k) + 2;
	const uint64_t *g = pow10_scaled[k - POW10_K_MIN];
	uint64_t vb = round_to_odd(g, cb << h);
	uint64_t vbl = round_to_odd(g, cbl << h);
	uint64_t vbr = round_to_odd(g, cbr << h);
	uint64_t s = vb >> 2; /* x scaled, floored */
	*exponent = k;
	if (s >= 10) { /* the multiples of ten either side of x */
		uint64_t sp10 = s / 10 * 10, tp10 = sp10 + 10;
		int u_in = vbl + open <= sp10 << 2;
		int w_in = (tp10 << 2) + open <= vbr;
		if (u_in != w_in) {
			*digits = u_in ? sp10 : tp10;
			return;
		}
	}
	uint64_t t = s + 1;
	int u_in = vbl + open <= s << 2, w_in = (t << 2) + open <= vbr;
	if (u_in != w_in) {
		*digits = u_in ? s : t;
		return;
	}
	/* both: the nearer; cmp is 4x - 2(s + t) = 4(x - (s + 1/2)) */
	int64_t cmp = (int64_t)(vb - ((s + t) << 1));
	*digits = cmp < 0 || (cmp == 0 && (s & 1) == 0) ? s : t;
}

/* x > 0 finite as digits 10^exponent, digits with the fewest decimal
 * digits whose text reads back as x (strtod, rounding to nearest) and,
 * of those, the nearest to x (ties to even digits); no trailing zero. */
static inline void nt_shortest_digits(double x, uint64_t *digits,
				      int *exponent)
{
	uint64_t bits;
	memcpy(&bits, &x, sizeof bits);
	uint64_t fraction = bits & ((UINT64_C(1) << 52) - 1);
	int biased = (int)(bits >> 52 & 0x7ff);
	uint64_t c = biased ? fraction | UINT64_C(1) << 52 : fraction;
	int q = (biased ? biased : 1) - 1075;
	uint64_t d;
	int e = 0;
	if (q < 0 && q > -53 && (c & ((UINT64_C(1) << -q) - 1)) == 0)
		d = c >> -q; /* an integer below 2^53: its own digits */
	else
		shortest_decimal(c, q, fraction != 0 || biased <= 1, &d, &e);
	while (d % 10 == 0) { /* d > 0, as x is */
		d /= 10;
		e++;
	}
	*digits = d;
	*exponent = e;
}

#endif
