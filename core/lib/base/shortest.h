/* shortest.h - the shortest digits of a double: nearly always by the
 * near path (shortest_near, below), and for the rest by the regular path,
 * Jeon's method ("Dragonbox: A New Floating-Point Binary-to-Decimal
 * Conversion Algorithm", 2020).  x = c 2^q reads back from every decimal inside its
 * rounding interval, the halfway points to its neighbours (themselves
 * inside when c is even: strtod rounds ties to even).  Scaled by 10^k, for
 * the k that makes the interval 100 to 1000 units wide, its upper end
 * becomes an integer by one 64 x 128-bit product with a table of 128-bit
 * powers of ten (pow10_table.py, at build time), and the interval's
 * width by a shift of the table's entry.  A multiple of 1000 units inside
 * the interval (at most one fits) has the fewest digits; otherwise the
 * multiple of 100 nearest x, of which the interval holds at least one.
 * Only where the integer parts cannot tell (an end exactly reached, a tie)
 * does a second product settle it, on about one number in a hundred,
 * where Giulietti's method (Schubfach), used here before, made three
 * products every time.  Internal to the library, and inline: numtext.c's
 * writer (the only caller) runs the near path for every number of a
 * trajectory row, the regular path out of line. */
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

enum { KAPPA = 2 }; /* the scaled interval: 10^KAPPA to 10^(KAPPA+1) wide */

/* The table's phi = 10^k 2^(127 - floor(log2 10^k)), rounded up: its high
 * and low 64 bits. */
static inline const uint64_t *pow10_of(int k)
{
	return pow10_phi[k - POW10_K_MIN];
}

/* floor(u phi 2^-128), and whether bits 64 to 127 of u phi are all zero
 * (which, with phi rounded up, is when u phi 2^-128 is an integer). */
static inline uint64_t scaled_floor(const uint64_t phi[2], uint64_t u,
				    int *integer)
{
	u128 high = (u128)u * phi[0];
	uint64_t carry_in = (uint64_t)(((u128)u * phi[1]) >> 64);
	uint64_t low = (uint64_t)high + carry_in;
	*integer = low == 0;
	return (uint64_t)(high >> 64) + (low < carry_in);
}

/* Of u 2^beta phi 2^-128, phi and beta those of the biased exponent:
 * the parity of its floor, and whether it is an integer (the 64 bits
 * below the unit all zero), from the low 128 bits of u phi.  Out of line,
 * and from the biased exponent rather than phi and beta: it settles about
 * one number in a hundred, and the registers its arguments held through
 * the common path were moves to the stack and back in every number. */
static __attribute__((noinline)) int scaled_parity(uint64_t u, int biased,
						   int *integer)
{
	struct pow10_step step = pow10_steps[biased];
	const uint64_t *phi = pow10_phi[step.row];
	int beta = step.beta;
	u128 low = (u128)u * phi[1];
	uint64_t mid = u * phi[0] + (uint64_t)(low >> 64);
	*integer = ((mid << beta) | ((uint64_t)low >> (64 - beta))) == 0;
	return (int)(mid >> (64 - beta) & 1);
}

/* The decimal of x = c 2^q (0 < c < 2^53, not a power of two above the
 * subnormals; q = max(biased, 1) - 1075 of its biased exponent) with the
 * fewest digits in its rounding interval, and of those the nearest x
 * (ties to even): digits 10^exponent. */
static inline __attribute__((always_inline)) void
shortest_regular(uint64_t c, int biased, uint64_t *digits, int *exponent)
{
	/* k = KAPPA - floor(log10 2^q) and beta = q + floor(log2 10^k),
	 * 6 to 9, from the table (pow10_table.py computes and checks them) */
	struct pow10_step step = pow10_steps[biased];
	int k = step.row + POW10_K_MIN, beta = step.beta;
	const uint64_t *phi = pow10_phi[step.row];
	/* the interval's width, 2^q 10^k, and its upper end, floored */
	uint32_t width = (uint32_t)(phi[0] >> (63 - beta));
	int upper_integer, closed = (c & 1) == 0; /* even c: ends inside */
	uint64_t upper = scaled_floor(phi, (2 * c + 1) << beta, &upper_integer);
	uint64_t s = upper / 1000;
	uint32_t r = (uint32_t)(upper - s * 1000); /* upper less 1000 s */
	*exponent = KAPPA + 1 - k;
	if (r < width) { /* 1000 s is inside, unless it is an open end */
		if (r != 0 || !upper_integer || closed) {
			*digits = s;
			return;
		}
		s--; /* 1000 s is the upper end: none is inside */
		r = 1000;
	} else if (r == width) { /* 1000 s at or just above the lower end */
		int lower_integer;
		int odd = scaled_parity(2 * c - 1, biased, &lower_integer);
		if (odd || (lower_integer && closed)) {
			*digits = s;
			return;
		}
	}
	/* the multiple of 100 units nearest x = upper - width / 2 */
	uint32_t d = r + 50 - width / 2;
	uint32_t t = d / 100;
	uint64_t y = s * 10 + t;
	*exponent = KAPPA - k;
	if (d == t * 100) {
		/* x is about halfway between 100 (y - 1) and 100 y units: the
		 * floored parts put x's floor at 1000 s + d - 50, the exact
		 * floor is that or one less (then x is below halfway), and
		 * exactly halfway goes to the even one */
		int x_integer;
		int odd = scaled_parity(2 * c, biased, &x_integer);
		if (odd != (int)(d & 1) || ((y & 1) && x_integer))
			y--;
	}
	*digits = y;
}

/* The same for x = 2^52 2^q (a normal power of two, q > -1074): the gap
 * below it is half the gap above, so its interval (2^52 - 1/4) 2^q to
 * (2^52 + 1/2) 2^q is scaled to between 1 and 10 units; both ends come
 * from the table's high part by shifts.  The corrections (which ends are
 * integers, the one tie) are checked for every q by pow10_table.py. */
static inline void shortest_power_of_two(int q, uint64_t *digits,
					 int *exponent)
{
	int k = -log10_three_quarters_pow2(q);
	int beta = q + log2_pow10(k); /* 0 to 3 */
	uint64_t high = pow10_of(k)[0];
	uint64_t lower = (high - (high >> 54)) >> (11 - beta);
	uint64_t upper = (high + (high >> 53)) >> (11 - beta);
	if (q < 2 || q > 3)
		lower++; /* the lower end is no integer: the one above it */
	uint64_t s = upper / 10;
	if (lower <= s * 10) {
		*digits = s;
		*exponent = 1 - k;
		return;
	}
	uint64_t y = ((high >> (10 - beta)) + 1) / 2; /* x, rounded up */
	if (q == -77 && (y & 1))
		y--; /* x is halfway: to even */
	else if (y < lower)
		y++;
	*digits = y;
	*exponent = -k;
}

/* The near path, for a normal double x = c 2^q, its biased exponent and
 * the 52 bits of its significand given: x scaled by the 10^k that makes
 * its spacing 2^q 10^k 1 to 10 units, by one 64 x 128-bit product, is
 * the units' integer part and 64 bits of their fraction (their error
 * below 2^-64 units, pow10_table.py).  A spacing
 * under 10 units holds at most one multiple of 10, and when the interval
 * that reads back as x (x less and plus half the spacing) holds one, its
 * digits are the fewest; otherwise every decimal of as few digits is an
 * integer there, and the nearest x is the shortest and nearest text.
 * The ideas are those of Guo's yy_double and Zverovich's zmij (2025):
 * the candidates decided from x's remainder mod 10 in fixed point,
 * against the half spacing.  Where the fixed-point values are within
 * NEAR_MARGIN units of 2^-60 (or the fraction within as many units of
 * 2^-64 of a half) of deciding the other way, their errors could decide
 * wrong: 0 goes back, and the regular path settles it exactly (about one
 * number in 2^59).  Else the decimal is 10 head + last units of 10^-k
 * (16 or 17 digits; last is 0 unless it is the nearest integer), and *e
 * is 15 - k, the exponent of its first digit if it has 16.  At a power of
 * two (power_of_two, a constant where it is inlined) the gap below is
 * half the gap above: the multiple of 10 below must be within a quarter
 * of the spacing, and the nearest integer, which may lie outside, goes
 * back. */
#ifndef NEAR_MARGIN /* a test builds it wider: more numbers go back */
#define NEAR_MARGIN 4 /* pow10_table.py checks the errors within it */
#endif

static inline __attribute__((always_inline)) int
shortest_near(unsigned biased, uint64_t fraction52, int power_of_two,
	      uint64_t *head, uint32_t *last, int *e)
{
	struct pow10_near step = pow10_near[biased];
	const uint64_t *phi =
		(const uint64_t *)(const void *)((const char *)pow10_phi +
						 step.offset);
	/* c 2^s < 2^57, the significand by its scale */
	uint64_t cs = (fraction52 | UINT64_C(1) << 52) * step.scale;
	uint64_t high = phi[0];
	uint64_t carry = (uint64_t)(((u128)cs * phi[1]) >> 64);
	__asm__("" : "+r"(carry)); /* one product at a time in registers */
	u128 p = (u128)cs * high;
	uint64_t fraction = (uint64_t)p + carry;
	uint64_t integral = (uint64_t)(p >> 64) + (fraction < carry);
	uint64_t tens = integral / 10;
	uint64_t digit = integral - tens * 10;
	/* x mod 10 and half the spacing, in units of 2^-60 */
	uint64_t rem = digit << 60 | fraction >> 4;
	uint64_t half = high >> step.half;
	const uint64_t ten = UINT64_C(10) << 60, m = NEAR_MARGIN;
	*e = step.first;
	if (!power_of_two && rem - half - m <= ten - 2 * half - 2 * m) {
		/* no multiple of 10 inside, surely: the nearest integer,
		 * unless x is within the margin of halfway */
		if (fraction - ((UINT64_C(1) << 63) - m) <= 2 * m)
			return 0;
		*head = tens;
		*last = (uint32_t)digit + (uint32_t)(fraction >> 63);
		return 1;
	}
	if (rem + m <= half >> power_of_two) { /* 10 tens inside */
		*head = tens;
		*last = 0;
		return 1;
	}
	if (rem + half >= ten + m) { /* 10 tens + 10 */
		*head = tens + 1;
		*last = 0;
		return 1;
	}
	return 0;
}

/* 10^0 .. 10^19 (here and in numtext.c). */
static const uint64_t nt_pow10_u64[20] = {
	1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull,
	10000000ull, 100000000ull, 1000000000ull, 10000000000ull,
	100000000000ull, 1000000000000ull, 10000000000000ull,
	100000000000000ull, 1000000000000000ull, 10000000000000000ull,
	100000000000000000ull, 1000000000000000000ull,
	10000000000000000000ull,
};

/* The number of decimal digits of v (1 for 0). */
static inline int nt_digit_count(uint64_t v)
{
	/* t is log10(v) or one less: 1233 / 4096 is just below log10(2) */
	int t = ((64 - __builtin_clzll(v | 1)) * 1233) >> 12;
	return t + (v >= nt_pow10_u64[t]) + (v == 0);
}

/* d > 0 without its trailing zeros: how many there were.  Eight at a
 * time, then four, two and one (an integer's digits from the regular path
 * carry up to 16 zeros, which one at a time were a hundred instructions);
 * here and in numtext.c. */
static inline int nt_drop_trailing_zeros(uint64_t *d)
{
	int dropped = 0;
	while (*d % 100000000 == 0) {
		*d /= 100000000;
		dropped += 8;
	}
	static const uint32_t tens[] = { 10000, 100, 10 };
	for (int i = 0; i < 3; i++)
		if (*d % tens[i] == 0) {
			*d /= tens[i];
			dropped += 4 >> i;
		}
	return dropped;
}

/* x > 0 finite, given by its bits, as digits 10^exponent, digits with the
 * fewest decimal digits whose text reads back as x (strtod, rounding to
 * nearest) and, of those, the nearest to x (ties to even digits); no
 * trailing zero; count is how many digits digits has. */
static inline __attribute__((always_inline)) void
nt_shortest_digits(uint64_t bits, uint64_t *digits, int *exponent,
		   int *count)
{
	uint64_t fraction = bits & ((UINT64_C(1) << 52) - 1);
	int biased = (int)(bits >> 52); /* x > 0: no sign bit */
	uint64_t c = biased ? fraction | UINT64_C(1) << 52 : fraction;
	int q = (biased ? biased : 1) - 1075;
	uint64_t d;
	int e = 0, n;
	if (fraction == 0 && biased > 1) {
		shortest_power_of_two(q, &d, &e);
		n = nt_digit_count(d);
	} else {
		shortest_regular(c, biased, &d, &e);
		/* 15 to 17 digits: the scaled upper end is 100 2^52 to 1000
		 * 2^53 units; two comparisons count them, where counting them
		 * from their bits cost a dozen instructions a number of a
		 * trajectory row */
		n = biased ? 15 + (d >= nt_pow10_u64[15]) +
				     (d >= nt_pow10_u64[16])
			   : nt_digit_count(d); /* a subnormal's: fewer */
	}
	if (d % 10 == 0) { /* d > 0, as x is */
		int dropped = nt_drop_trailing_zeros(&d);
		e += dropped;
		n -= dropped;
	}
	*digits = d;
	*exponent = e;
	*count = n;
}

#endif
