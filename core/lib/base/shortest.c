/* shortest.c - the shortest digits of a double by the method of Adams
 * (Ryu: fast float-to-string conversion, PLDI 2018).  x = m 2^e lies
 * between the halfway points to its neighbours; scaled by a power of ten,
 * the three (x and the two bounds) become integers by one 64 x 128-bit
 * multiplication each, with a table of 125-bit powers of five
 * (pow5_table.py, at build time).  Then decimal digits are dropped while
 * the bounds still differ, and the last one dropped rounds the rest.
 * Whether a bound or x itself is exact (its dropped digits all zero)
 * matters only for ties; it is known from the factors of two and five of
 * the mantissa. */
#include <stdint.h>
#include <string.h>

#include "pow5_table.h"
#include "shortest.h"

__extension__ typedef unsigned __int128 u128; /* gcc and clang */

/* floor(log10(5^e)) and the bit length of 5^e, for the exponents of a
 * double (floor(log10(2^e)): nt_log10_pow2). */
static int log10_of_pow5(int e)
{
	return (int)(((uint32_t)e * 732923) >> 20);
}

static int pow5_bits(int e)
{
	return (int)((((uint32_t)e * 1217359) >> 19) + 1);
}

/* Whether 5^p divides v (v > 0). */
static int divisible_by_pow5(uint64_t v, int p)
{
	int count = 0;
	while (v % 5 == 0 && count < p) {
		v /= 5;
		count++;
	}
	return count >= p;
}

/* (m f) >> shift for a 128-bit f (two halves, low first), shift >= 64:
 * the high part of the 192-bit product. */
static uint64_t mul_shift(uint64_t m, const uint64_t f[2], int shift)
{
	u128 lo = (u128)m * f[0], hi = (u128)m * f[1];
	return (uint64_t)(((lo >> 64) + hi) >> (shift - 64));
}

typedef struct scaled3 {
	uint64_t v, up, down; /* x and its bounds, scaled and floored */
	int exponent;         /* the power of ten they are scaled by, negated */
	int v_exact, down_exact; /* no nonzero digit below them */
} scaled3;

/* 4m 2^e2 (e2 >= 0) scaled by 10^-q: divided by 5^q with the inverse
 * table. */
static void scale_up(uint64_t m, int e2, int down_gap, int accept,
		     scaled3 *s)
{
	int q = nt_log10_pow2(e2) - (e2 > 3);
	int shift = -e2 + q + POW5_TABLE_BITS + pow5_bits(q) - 1;
	const uint64_t *f = pow5_inverse[q];
	uint64_t mv = 4 * m;
	s->exponent = q;
	s->v = mul_shift(mv, f, shift);
	s->up = mul_shift(mv + 2, f, shift);
	s->down = mul_shift(mv - 1 - down_gap, f, shift);
	if (q > 21) /* the paper's bound: past it no exactness changes the
		       digits */
		return;
	if (mv % 5 == 0)
		s->v_exact = divisible_by_pow5(mv, q);
	else if (accept)
		s->down_exact = divisible_by_pow5(mv - 1 - down_gap, q);
	else
		s->up -= divisible_by_pow5(mv + 2, q);
}

/* 4m 2^e2 (e2 < 0) scaled by 10^(-e2 - q): times 5^(-e2 - q) with the
 * forward table, then divided by a power of two. */
static void scale_down(uint64_t m, int e2, int down_gap, int accept,
		       scaled3 *s)
{
	int q = log10_of_pow5(-e2) - (-e2 > 1), i = -e2 - q;
	int shift = q - (pow5_bits(i) - POW5_TABLE_BITS);
	const uint64_t *f = pow5_leading[i];
	uint64_t mv = 4 * m;
	s->exponent = q + e2;
	s->v = mul_shift(mv, f, shift);
	s->up = mul_shift(mv + 2, f, shift);
	s->down = mul_shift(mv - 1 - down_gap, f, shift);
	if (q <= 1) {
		/* mv has at least two factors of two: x scaled is exact */
		s->v_exact = 1;
		if (accept)
			s->down_exact = down_gap == 1;
		else
			s->up--;
	} else if (q < 63) {
		s->v_exact = (mv & ((UINT64_C(1) << q) - 1)) == 0;
	}
}

/* The common case: neither x nor the lower bound is exact, so no tie
 * and no bound can be one of the digits. */
static uint64_t drop_digits(scaled3 *s, int *dropped)
{
	int round_up = 0, n = 0;
	if (s->up / 100 > s->down / 100) { /* two at a time, most numbers */
		round_up = s->v % 100 >= 50;
		s->v /= 100, s->up /= 100, s->down /= 100;
		n += 2;
	}
	while (s->up / 10 > s->down / 10) {
		round_up = s->v % 10 >= 5;
		s->v /= 10, s->up /= 10, s->down /= 10;
		n++;
	}
	*dropped = n;
	return s->v + (s->v == s->down || round_up);
}

/* The general case: the exact ones keep track of the zeros dropped. */
static uint64_t drop_digits_exact(scaled3 *s, int accept, int *dropped)
{
	int last = 0, n = 0;
	while (s->up / 10 > s->down / 10) {
		s->down_exact &= s->down % 10 == 0;
		s->v_exact &= last == 0;
		last = (int)(s->v % 10);
		s->v /= 10, s->up /= 10, s->down /= 10;
		n++;
	}
	while (s->down_exact && s->down % 10 == 0) {
		s->v_exact &= last == 0;
		last = (int)(s->v % 10);
		s->v /= 10, s->up /= 10, s->down /= 10;
		n++;
	}
	if (s->v_exact && last == 5 && s->v % 2 == 0)
		last = 4; /* exactly halfway: to the even digit */
	*dropped = n;
	return s->v + ((s->v == s->down && (!accept || !s->down_exact)) ||
		       last >= 5);
}

void nt_shortest_digits(double x, uint64_t *digits, int *exponent)
{
	uint64_t bits;
	memcpy(&bits, &x, sizeof bits);
	uint64_t fraction = bits & ((UINT64_C(1) << 52) - 1);
	int biased = (int)(bits >> 52 & 0x7ff);
	/* x = m 2^e2 / 4: the factor 4 leaves room for the bounds */
	uint64_t m = biased ? fraction | UINT64_C(1) << 52 : fraction;
	int e2 = (biased ? biased : 1) - 1023 - 52 - 2;
	/* the lower neighbour is half as far at a power of two */
	int down_gap = fraction != 0 || biased <= 1;
	int accept = (m & 1) == 0; /* strtod rounds ties to even: bounds in */
	scaled3 s = { 0 };
	if (e2 >= 0)
		scale_up(m, e2, down_gap, accept, &s);
	else
		scale_down(m, e2, down_gap, accept, &s);
	int dropped;
	*digits = s.v_exact || s.down_exact ? drop_digits_exact(&s, accept,
								&dropped)
					    : drop_digits(&s, &dropped);
	*exponent = s.exponent + dropped;
}
