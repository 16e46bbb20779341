/* numtext.c - numbers as text, exactly and cheaply (nutate.h, "writing
 * numbers").  glibc's printf rounds with multi-precision arithmetic: a
 * few thousand instructions a number, most of a trajectory row's or a
 * Monte Carlo row's cost.  Every number these files hold is a double x =
 * m 2^k (m < 2^53) times a power of ten 10^p, rounded to an integer; as
 * m 5^p 2^(k+p) that product fits 128 bits for p up to about 30, so it
 * rounds exactly with one multiplication and one shift.  Numbers outside
 * that range go to snprintf (or strtod), which writes the same text.  The
 * shortest digits that read back come from shortest.h. */
#include <fenv.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "call_scope.h"
#include "nutate/nutate.h"
#include "numtext.h"
#include "shortest.h" /* the digits, and u128 */

/* snprintf of one number, for the numbers beyond the exact range: in the
 * C locale and rounding to nearest, as the fast paths write them (a
 * decimal point, whatever the program set). */
__attribute__((format(printf, 3, 0))) static int
scoped_snprintf(char *buf, size_t cap, const char *format, int digits,
		  double x)
{
	NT_CALL_SCOPE;
	return snprintf(buf, cap, format, digits, x);
}

/* How a scaled number compares with the integer below it. */
enum { EXACT, BELOW_HALF, HALF, ABOVE_HALF };

typedef struct scaled {
	uint64_t q; /* floor of the value */
	int frac;   /* its fraction: EXACT .. ABOVE_HALF */
} scaled;

#define POW5_MAX 55 /* the last power of 5 below 2^128 */
#define P27 ((u128)7450580596923828125ull) /* 5^27, the last below 2^64 */
#define P27_64 7450580596923828125ull

/* 5^0 .. 5^55. */
static const u128 pow5[POW5_MAX + 1] = {
	(u128)1ull,
	(u128)5ull,
	(u128)25ull,
	(u128)125ull,
	(u128)625ull,
	(u128)3125ull,
	(u128)15625ull,
	(u128)78125ull,
	(u128)390625ull,
	(u128)1953125ull,
	(u128)9765625ull,
	(u128)48828125ull,
	(u128)244140625ull,
	(u128)1220703125ull,
	(u128)6103515625ull,
	(u128)30517578125ull,
	(u128)152587890625ull,
	(u128)762939453125ull,
	(u128)3814697265625ull,
	(u128)19073486328125ull,
	(u128)95367431640625ull,
	(u128)476837158203125ull,
	(u128)2384185791015625ull,
	(u128)11920928955078125ull,
	(u128)59604644775390625ull,
	(u128)298023223876953125ull,
	(u128)1490116119384765625ull,
	(u128)7450580596923828125ull,
	P27 * 5ull,
	P27 * 25ull,
	P27 * 125ull,
	P27 * 625ull,
	P27 * 3125ull,
	P27 * 15625ull,
	P27 * 78125ull,
	P27 * 390625ull,
	P27 * 1953125ull,
	P27 * 9765625ull,
	P27 * 48828125ull,
	P27 * 244140625ull,
	P27 * 1220703125ull,
	P27 * 6103515625ull,
	P27 * 30517578125ull,
	P27 * 152587890625ull,
	P27 * 762939453125ull,
	P27 * 3814697265625ull,
	P27 * 19073486328125ull,
	P27 * 95367431640625ull,
	P27 * 476837158203125ull,
	P27 * 2384185791015625ull,
	P27 * 11920928955078125ull,
	P27 * 59604644775390625ull,
	P27 * 298023223876953125ull,
	P27 * 1490116119384765625ull,
	P27 * 7450580596923828125ull,
	P27 * P27_64 * 5ull,
};

/* A product of up to 192 bits: 64-bit limbs, the least first. */
typedef struct wide {
	uint64_t w[3];
} wide;

static wide mul_wide(uint64_t a, u128 b)
{
	u128 lo = (u128)a * (uint64_t)b, hi = (u128)a * (uint64_t)(b >> 64);
	u128 mid = (lo >> 64) + (uint64_t)hi;
	return (wide){ { (uint64_t)lo, (uint64_t)mid,
			 (uint64_t)(hi >> 64) + (uint64_t)(mid >> 64) } };
}

/* Bit i of v (0 outside it). */
static int wide_bit(const wide *v, int i)
{
	return i >= 0 && i < 192 && (v->w[i / 64] >> (i % 64) & 1);
}

/* Whether a bit of v at i or above (above: 1) or below i (above: 0) is
 * set. */
static int wide_any(const wide *v, int i, int above)
{
	for (int l = 0; l < 3; l++) {
		int lo = 64 * l; /* the limb's bits: lo .. lo + 63 */
		uint64_t mask = i <= lo ? ~0ull : i >= lo + 64 ? 0
			      : ~0ull << (i - lo);
		if (v->w[l] & (above ? mask : ~mask))
			return 1;
	}
	return 0;
}

/* Bits s .. s + 63 of v (s >= 0). */
static uint64_t wide_bits(const wide *v, int s)
{
	int l = s / 64, b = s % 64;
	uint64_t lo = l < 3 ? v->w[l] >> b : 0;
	uint64_t hi = b && l + 1 < 3 ? v->w[l + 1] << (64 - b) : 0;
	return lo | hi;
}

/* How remainder r compares with half, both as (high, low) limbs. */
static inline int fraction_of(uint64_t rh, uint64_t rl, uint64_t hh,
			      uint64_t hl)
{
	if (!rh && !rl)
		return EXACT;
	if (rh != hh)
		return rh < hh ? BELOW_HALF : ABOVE_HALF;
	return rl < hl ? BELOW_HALF : rl == hl ? HALF : ABOVE_HALF;
}

/* v 2^-s (0 < s < 128) as floor (its low 64 bits) and fraction, in
 * 64-bit limbs: a variable shift of a 128-bit integer costs several
 * times as much, and this runs three times for every number a
 * trajectory row writes. */
static inline scaled shifted(u128 v, int s)
{
	uint64_t lo = (uint64_t)v, hi = (uint64_t)(v >> 64);
	if (s < 64) {
		uint64_t mask = (UINT64_C(1) << s) - 1;
		return (scaled){ (lo >> s) | (hi << (64 - s)),
				 fraction_of(0, lo & mask, 0,
					     UINT64_C(1) << (s - 1)) };
	}
	int t = s - 64; /* 0 .. 63 */
	uint64_t rh = t ? hi & ((UINT64_C(1) << t) - 1) : 0;
	return (scaled){ hi >> t,
			 t ? fraction_of(rh, lo, UINT64_C(1) << (t - 1), 0)
			   : fraction_of(0, lo, 0, UINT64_C(1) << 63) };
}

/* num 2^k 10^p = num 5^p 2^(k+p) (p >= 0) as floor and fraction; -1
 * when p is beyond the table or the floor does not fit 64 bits. */
static int scale(uint64_t num, int k, int p, scaled *out)
{
	if (p < 0 || p > POW5_MAX)
		return -1;
	int t = k + p;
	if (p <= 27 && t < 0 && t > -128) {
		/* the common case: one 64 x 64 multiplication (< 2^127) */
		u128 v = (u128)num * (uint64_t)pow5[p];
		if ((v >> -t) >> 64)
			return -1;
		*out = shifted(v, -t);
		return 0;
	}
	wide v = mul_wide(num, pow5[p]);
	if (t >= 0) {
		if (t >= 64 || wide_any(&v, 64 - t, 1))
			return -1;
		*out = (scaled){ v.w[0] << t, EXACT };
		return 0;
	}
	int s = -t;
	if (wide_any(&v, s + 64, 1))
		return -1;
	int half = wide_bit(&v, s - 1), rest = wide_any(&v, s - 1, 0);
	*out = (scaled){ s < 192 ? wide_bits(&v, s) : 0,
			 half ? (rest ? ABOVE_HALF : HALF)
			      : (rest ? BELOW_HALF : EXACT) };
	return 0;
}

/* The nearest integer, ties to even (printf's rounding). */
static uint64_t nearest(scaled v)
{
	return v.q + (v.frac == ABOVE_HALF || (v.frac == HALF && (v.q & 1)));
}

/* x > 0 finite as m 2^k, m < 2^53. */
static void split(double x, uint64_t *m, int *k)
{
	uint64_t b;
	memcpy(&b, &x, sizeof b);
	int e = (int)(b >> 52 & 0x7ff);
	*m = b & ((UINT64_C(1) << 52) - 1);
	if (e) {
		*m |= UINT64_C(1) << 52;
		*k = e - 1075;
	} else {
		*k = -1074;
	}
}

static const char digit_pairs[] =
	"00010203040506070809101112131415161718192021222324"
	"25262728293031323334353637383940414243444546474849"
	"50515253545556575859606162636465666768697071727374"
	"75767778798081828384858687888990919293949596979899";

/* Two digits of v < 100 at s. */
static inline void put2(char *s, uint32_t v)
{
	memcpy(s, digit_pairs + 2 * v, 2);
}

/* The 8 digits of v < 10^8 at s, all at once in the lanes of one 64-bit
 * word, the first digit in the lowest byte (swapped where the machine
 * stores the highest byte first): the two halves of four digits in 32-bit
 * lanes, then each lane divided by 100 into two 16-bit lanes and each of
 * those by 10 into bytes, every division a multiplication by a
 * reciprocal that is exact below 10^4 and 100 (every v < 10^8 was checked
 * against printf when this was written). */
static inline void put8(char *s, uint32_t v)
{
	uint64_t x = v / 10000 | (uint64_t)(v % 10000) << 32;
	uint64_t hundreds = (x * 10486) >> 20 & 0x0000007f0000007full;
	x = hundreds | (x - hundreds * 100) << 16;
	uint64_t tens = (x * 103) >> 10 & 0x000f000f000f000full;
	x = tens | (x - tens * 10) << 8;
	x |= 0x3030303030303030ull; /* '0' in every byte */
#if __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
	x = __builtin_bswap64(x);
#endif
	memcpy(s, &x, 8);
}

/* n bytes from src to dst: the short copies of this file, without a
 * call. */
static inline void copy_bytes(char *dst, const char *src, int n)
{
	for (int i = 0; i < n; i++)
		dst[i] = src[i];
}

/* The last n <= 8 digits of v < 10^8 at s, and up to 8 - n bytes of
 * no meaning after them: the 8 digits right-aligned in a scratch, then
 * one move of a fixed 8 bytes, where a loop would run per pair. */
static inline void put_tail(char *s, uint32_t v, int n)
{
	char t[24];
	put8(t + 8, v);
	memcpy(s, t + 16 - n, 8);
}

/* The n decimal digits of v < 10^n at s (leading zeros when v has
 * fewer), n <= 20; up to 7 bytes after them may be overwritten (every
 * writer here has 48 bytes of room, see deliver).  The digits left of
 * the last eight go first, so that those eight overwrite what the
 * first move left after it. */
static inline void put_n_digits(char *s, uint64_t v, int n)
{
	if (n <= 8) {
		put_tail(s, (uint32_t)v, n);
		return;
	}
	uint32_t low = (uint32_t)(v % 100000000);
	uint64_t high = v / 100000000; /* n - 8 digits */
	int m = n - 8;
	if (m > 8) { /* 17 to 20 digits: the head's first m - 8 apart */
		put_tail(s, (uint32_t)(high / 100000000), m - 8);
		high %= 100000000;
		s += m - 8;
		m = 8;
	}
	put_tail(s, (uint32_t)high, m);
	put8(s + m, low);
}

/* c at s, one byte up, and ch in the byte it leaves: a decimal point
 * put between digits already written.  A move of a fixed 24 bytes, one
 * or two vector moves where a loop of up to 17 would run: every writer
 * here writes into at least 48 bytes (see deliver), so the bytes past
 * the text that come along stay inside them. */
static inline void insert_char(char *s, char ch)
{
	char t[24];
	memcpy(t, s, sizeof t);
	memcpy(s + 1, t, sizeof t);
	s[0] = ch;
}

/* The decimal exponent of x = m 2^k, or one less. */
static int decimal_exponent_estimate(uint64_t m, int k)
{
	return nt_log10_pow2(k + 63 - __builtin_clzll(m));
}

/* tmp (n bytes) into buf as snprintf would: the length.  The writers
 * write into buf itself when it has room for any of their texts (48
 * bytes), else into a local tmp. */
static int deliver(char *buf, size_t cap, const char *tmp, int n)
{
	if (tmp == buf) {
		buf[n] = '\0';
	} else if (cap) {
		int c = (size_t)n < cap ? n : (int)cap - 1;
		copy_bytes(buf, tmp, c);
		buf[c] = '\0';
	}
	return n;
}

int nutate_format_f(char *buf, size_t cap, double x, int decimals)
{
	char local[48], *tmp = cap >= sizeof local ? buf : local;
	int n = 0;
	uint64_t m;
	int k;
	scaled v;
	if (!isfinite(x) || decimals < 0 || decimals > 17)
		return scoped_snprintf(buf, cap, "%.*f", decimals, x);
	if (signbit(x))
		tmp[n++] = '-';
	double a = fabs(x);
	if (a == 0) {
		v = (scaled){ 0, EXACT };
	} else {
		split(a, &m, &k);
		if (scale(m, k, decimals, &v))
			return scoped_snprintf(buf, cap, "%.*f", decimals, x);
	}
	uint64_t q = nearest(v);
	int d = nt_digit_count(q);
	if (d < decimals + 1)
		d = decimals + 1;
	put_n_digits(tmp + n, q, d);
	if (decimals)
		insert_char(tmp + n + d - decimals, '.');
	return deliver(buf, cap, tmp, n + d + (decimals > 0));
}

/* x > 0 rounded to P significant digits: the digits (an integer of P
 * digits) and the decimal exponent X of the first; -1 outside the exact
 * range. */
static int significant(double x, int P, uint64_t *digits, int *X)
{
	static const double tens[] = { /* 10^-45 .. 10^20 */
		1e-45, 1e-44, 1e-43, 1e-42, 1e-41, 1e-40, 1e-39, 1e-38,
		1e-37, 1e-36, 1e-35, 1e-34, 1e-33, 1e-32, 1e-31, 1e-30,
		1e-29, 1e-28, 1e-27, 1e-26, 1e-25, 1e-24, 1e-23, 1e-22,
		1e-21, 1e-20, 1e-19, 1e-18, 1e-17, 1e-16, 1e-15, 1e-14,
		1e-13, 1e-12, 1e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5,
		1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6,
		1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
		1e17, 1e18, 1e19, 1e20
	};
	uint64_t m;
	int k;
	split(x, &m, &k);
	int E = decimal_exponent_estimate(m, k);
	/* one pass, mostly: the estimate corrected (the check below makes
	 * it exact) */
	if (E >= -46 && E < 20 && x >= tens[E + 46])
		E++;
	for (int pass = 0; pass < 3; pass++) {
		scaled v;
		if (scale(m, k, P - 1 - E, &v))
			return -1;
		uint64_t d = nearest(v);
		if (d >= nt_pow10_u64[P])
			E++;
		else if (d < nt_pow10_u64[P - 1])
			E--;
		else {
			*digits = d;
			*X = E;
			return 0;
		}
	}
	return -1;
}

/* A vector constant the compiler cannot see into: it would make a
 * multiplication by 2559 four shifts and additions. */
#ifdef __SSE2__
static inline __m128i opaque(__m128i v)
{
	__asm__("" : "+x"(v));
	return v;
}
#endif

/* The 16 digits of v < 10^16 at s, leading zeros included.  With SSE2
 * (every x86-64) both runs of eight go through the lanes of one 128-bit
 * register at once, as put8 takes one run through a 64-bit word: each
 * 64-bit lane divided by 10^4 into two 32-bit lanes, each of those by 100
 * into 16-bit lanes, each of those by 10 into bytes (the reciprocals
 * 3518437209 / 2^45, 5243 / 2^19 and 6554 / 2^16 are exact below 10^8,
 * 10^4 and 100; every run of eight was checked in both lanes against
 * printf when this was written).  Each step puts the high part and the
 * low part in their lanes by few operations: the quotients by 10^4 go to
 * the high half of each 64-bit lane by one multiplication and an
 * addition (then the halves swap), and the tens by a shift, a
 * multiplication and a subtraction (256 z - (10 256 - 1) t is t in the
 * low byte and z - 10 t in the high).  Half the instructions of two put8,
 * and a fifth fewer than the steps before (a quotient and its remainder
 * put together by a shift and an or at each step).  The text is also
 * returned in its register, for put16_length. */
#ifdef __SSE2__
static inline __attribute__((always_inline)) __m128i put16(char *s,
							    uint64_t v)
{
	uint64_t high = v / 100000000;
	uint64_t low = v - high * 100000000;
	__m128i x = _mm_set_epi64x((long long)low, (long long)high);
	__m128i q = _mm_srli_epi64(
		_mm_mul_epu32(x, _mm_set1_epi64x(3518437209)), 45);
	__m128i y = _mm_add_epi64(
		x, _mm_mul_epu32(q, _mm_set1_epi64x(4294967296 - 10000)));
	y = _mm_shuffle_epi32(y, _MM_SHUFFLE(2, 3, 0, 1)); /* q, then r */
	__m128i h = _mm_srli_epi16(_mm_mulhi_epu16(y, _mm_set1_epi32(5243)), 3);
	__m128i z = _mm_or_si128(
		h, _mm_slli_epi32(
			   _mm_sub_epi16(y, _mm_mullo_epi16(h, _mm_set1_epi32(100))),
			   16)); /* < 100 */
	__m128i t = _mm_mulhi_epu16(z, _mm_set1_epi16(6554));
	__m128i d = _mm_sub_epi16(_mm_slli_epi16(z, 8),
				  _mm_mullo_epi16(t, opaque(_mm_set1_epi16(2559))));
	__m128i text = _mm_or_si128(d, _mm_set1_epi8('0'));
	_mm_storeu_si128((__m128i *)(void *)s, text);
	return text;
}

/* put16 for 0 < v < 10^16, and the length without the zeros that end
 * the digits: from one comparison of the lanes (v > 0: one is not
 * zero). */
static inline __attribute__((always_inline)) int put16_length(char *s,
							       uint64_t v)
{
	__m128i text = put16(s, v);
	unsigned nonzero = (unsigned)_mm_movemask_epi8(
		_mm_cmpgt_epi8(text, _mm_set1_epi8('0')));
	return (__builtin_clz(nonzero) ^ 31) + 1;
}
#else
static inline void put16(char *s, uint64_t v)
{
	uint64_t high = v / 100000000;
	put8(s, (uint32_t)high);
	put8(s + 8, (uint32_t)(v - high * 100000000));
}

static inline int put16_length(char *s, uint64_t v)
{
	put16(s, v);
	int n = 16;
	while (s[n - 1] == '0')
		n--;
	return n;
}
#endif

/* The 17 digits of f < 10^17 at s, leading zeros included: the first
 * alone, then sixteen. */
static inline void put17(char *s, uint64_t f)
{
	uint64_t first = f / 10000000000000000ull;
	s[0] = (char)('0' + first);
	put16(s + 1, f - first * 10000000000000000ull);
}

/* e+XX (or e-XX, e+XXX) for the exponent X at s + n: the length. */
static inline int put_exponent(char *s, int n, int X)
{
	s[n++] = 'e';
	s[n++] = X < 0 ? '-' : '+';
	unsigned a = (unsigned)abs(X);
	if (a >= 100) {
		s[n++] = (char)('0' + a / 100);
		a %= 100;
	}
	put2(s + n, a);
	return n + 2;
}

/* A decimal point at s, the digits there and after it one byte up: a
 * move of a fixed 16 bytes (every writer here has 48 bytes of room, see
 * deliver). */
static inline void put_point(char *s)
{
	char rest[16];
	memcpy(rest, s, sizeof rest);
	s[0] = '.';
	memcpy(s + 1, rest, sizeof rest);
}

/* Writes c (count <= 17 digits, no trailing zero; the first of decimal
 * exponent X) in %g's style: fixed when -4 <= X < limit (<= 17), else
 * d.ddde+XX.  The digits are padded with zeros to 17 and written where
 * they stand, always the same way (put17); the point comes by a move of a
 * fixed 16 bytes one byte up, and the zeros of an integer are the
 * padding.  These moves may write past the text (every writer here has
 * 48 bytes of room, see deliver).  Where the digits went to a scratch
 * first, its copy to s was a tenth of the writer.  The length. */
static inline __attribute__((always_inline)) int
g_style(char *s, uint64_t c, int count, int X, int limit)
{
	uint64_t padded = c * nt_pow10_u64[17 - count];
	if (X < -4 || X >= limit) {
		put17(s + 1, padded); /* then the first digit before the point */
		s[0] = s[1];
		s[1] = '.';
		int n = count > 1 ? count + 1 : 1;
		return put_exponent(s, n, X);
	}
	if (X < 0) { /* 0.000ddd: 1 - X bytes before the digits */
		memcpy(s, "0.000", 5);
		put17(s + 1 - X, padded);
		return 1 - X + count;
	}
	put17(s, padded);
	if (count <= X + 1)
		return X + 1;
	put_point(s + X + 1);
	return count + 1;
}

int nutate_format_g(char *buf, size_t cap, double x, int precision)
{
	int P = precision == 0 ? 1 : precision;
	if (!isfinite(x) || P < 1 || P > 17)
		return scoped_snprintf(buf, cap, "%.*g", precision, x);
	char local[48], *tmp = cap >= sizeof local ? buf : local;
	int n = 0;
	if (signbit(x))
		tmp[n++] = '-';
	if (x == 0) {
		tmp[n++] = '0';
		return deliver(buf, cap, tmp, n);
	}
	uint64_t digits;
	int X;
	if (significant(fabs(x), P, &digits, &X))
		return scoped_snprintf(buf, cap, "%.*g", precision, x);
	/* digits has P digits: at most P - 1 trailing zeros */
	int count = P - nt_drop_trailing_zeros(&digits);
	n += g_style(tmp + n, digits, count, X, P);
	return deliver(buf, cap, tmp, n);
}

/* digits 10^e as the nearest double, when one IEEE operation gives it
 * exactly (both operands exact: Clinger's fast path); -1 otherwise.  The
 * operation rounds as the thread does: only rounding to nearest gives the
 * nearest double (a program that rounds upward gets the text's number
 * from strtod, in the call scope). */
static int exact_decimal(uint64_t digits, int e, double *out)
{
	if (fegetround() != FE_TONEAREST)
		return -1;
	static const double p10[] = { 1e0,  1e1,  1e2,  1e3,  1e4,  1e5,
				      1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
				      1e12, 1e13, 1e14, 1e15, 1e16, 1e17,
				      1e18, 1e19, 1e20, 1e21, 1e22 };
	if (digits >> 53 || e < -22 || e > 22)
		return -1;
	*out = e < 0 ? (double)digits / p10[-e] : (double)digits * p10[e];
	return 0;
}

double nutate_round_g(double x, int precision)
{
	int P = precision == 0 ? 1 : precision;
	uint64_t digits;
	int X;
	double v;
	if (x == 0)
		return x;
	if (isfinite(x) && P >= 1 && P <= 17 &&
	    !significant(fabs(x), P, &digits, &X) &&
	    !exact_decimal(digits, X - (P - 1), &v))
		return signbit(x) ? -v : v;
	NT_CALL_SCOPE;
	char text[64];
	snprintf(text, sizeof text, "%.*g", precision, x);
	return strtod(text, NULL);
}

double nutate_round_f(double x, int decimals)
{
	uint64_t m;
	int k;
	scaled s;
	double v;
	if (x == 0)
		return x;
	if (isfinite(x) && decimals >= 0 && decimals <= 17) {
		split(fabs(x), &m, &k);
		if (!scale(m, k, decimals, &s) &&
		    !exact_decimal(nearest(s), -decimals, &v))
			return signbit(x) ? -v : v;
	}
	NT_CALL_SCOPE;
	char text[400];
	snprintf(text, sizeof text, "%.*f", decimals, x);
	return strtod(text, NULL);
}

/* ---- the shortest text that reads back (the digits: shortest.h) ---- */

enum { SIGN_BIT = 63 };
#define INFINITY_BITS UINT64_C(0x7ff0000000000000)

/* The decimal 10 head + last (16 or 17 digits, last < 10), whose first
 * digit's exponent would be first if it had 16, as
 * nutate_format_shortest writes it (the fewest digits given, trailing
 * zeros dropped), in %g's style with 16 digits: fixed when the first
 * digit's exponent X is -4 <= X < 16, else d.ddde+XX.  Padded to 17
 * digits, written where they stand (a fixed notation's first digit at
 * s, a small number's after 0.000, an exponent's one byte up): the
 * leading 16 by put16_length, whose zeros give the text's length without
 * dividing, and the last apart; the point comes by a move of a fixed 16
 * bytes one byte up.  These moves may write past the text (every writer
 * here has 48 bytes of room, see deliver).  The length. */
static inline __attribute__((always_inline)) int
decimal_text(char *s, uint64_t head, uint32_t last, int first)
{
	int has17 = head >= nt_pow10_u64[15];
	uint64_t lead = has17 ? head : head * 10 + last; /* 16 digits */
	uint32_t tail = has17 ? last : 0;		  /* the 17th */
	int X = first + has17;
	if ((unsigned)X < 16) { /* fixed: X + 1 digits before the point */
		int n = put16_length(s, lead);
		s[16] = (char)('0' + tail);
		n = tail ? 17 : n;
		if (n <= X + 1)
			return X + 1;
		put_point(s + X + 1);
		return n + 1;
	}
	if (X < 0 && X >= -4) { /* 0.000ddd: 1 - X bytes before the digits */
		memcpy(s, "0.000000", 8);
		int n = put16_length(s + 1 - X, lead);
		s[17 - X] = (char)('0' + tail);
		return 1 - X + (tail ? 17 : n);
	}
	int n = put16_length(s + 1, lead);
	s[17] = (char)('0' + tail);
	n = tail ? 17 : n;
	s[0] = s[1]; /* the first digit before the point */
	s[1] = '.';
	n = n > 1 ? n + 1 : 1;
	return put_exponent(s, n, X);
}

/* magnitude_text of the numbers the near path leaves (the subnormals,
 * the powers of two it cannot tell, the few within its margins): their
 * digits by the regular path, padded to 17.  Out of line, where its
 * values in registers made the common path move others to the stack. */
static __attribute__((noinline)) int regular_text(char *s, uint64_t a)
{
	uint64_t c;
	int e, count;
	nt_shortest_digits(a, &c, &e, &count);
	/* to 17 digits, as 10 head + last */
	uint64_t padded = c * nt_pow10_u64[17 - count];
	return decimal_text(s, padded / 10, (uint32_t)(padded % 10),
			    e - (17 - count) + 15);
}

/* magnitude_text of a normal x, given by its bits (the sign aside) and
 * its biased exponent: the near path (shortest.h) gives its digits
 * nearly always, the regular path the rest. */
static inline __attribute__((always_inline)) int
normal_text(char *s, unsigned biased, uint64_t bits)
{
	uint64_t fraction = bits & ((UINT64_C(1) << 52) - 1), head;
	uint32_t last;
	int e;
	int near = fraction ? shortest_near(biased, fraction, 0, &head, &last, &e)
			    : shortest_near(biased, 0, 1, &head, &last, &e);
	if (!near)
		return regular_text(s, bits & ~(UINT64_C(1) << SIGN_BIT));
	return decimal_text(s, head, last, e);
}

/* x finite and not zero, |x| given by its bits, at s as
 * nutate_format_shortest writes it but for the sign, without a NUL: the
 * length.  Inline in both writers below: a row's cells run it once a
 * number, where a call's entry and exit were a tenth of its cost. */
static inline __attribute__((always_inline)) int magnitude_text(char *s,
								uint64_t a)
{
	return a < UINT64_C(1) << 52 ? regular_text(s, a)
				     : normal_text(s, (unsigned)(a >> 52), a);
}

/* The cells read the bits of each number: its sign, zero, finite or not
 * and the digits all come from them, without the floating-point tests
 * and moves between registers that were a fifth of a number's cost. */
char *nt_write_cells(char *p, const double *v, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		uint64_t bits, a;
		memcpy(&bits, v + i, sizeof bits);
		if (i)
			*p++ = ',';
		/* a normal double first, by one comparison: the most of them */
		unsigned biased = (unsigned)(bits >> 52) & 0x7ff;
		if (biased - 1 < 2046) {
			*p = '-';
			p += bits >> SIGN_BIT;
			p += normal_text(p, biased, bits);
			continue;
		}
		a = bits & ~(UINT64_C(1) << SIGN_BIT);
		if (a == 0) { /* -0 as 0 */
			*p++ = '0';
		} else if (a < INFINITY_BITS) { /* a subnormal */
			*p = '-';
			p += bits >> SIGN_BIT;
			p += regular_text(p, a);
		} else if (a == INFINITY_BITS) { /* as nutate_format_shortest */
			int minus = (int)(bits >> SIGN_BIT);
			memcpy(p, minus ? "-inf" : "inf", 4);
			p += 3 + minus;
		} /* NaN: an empty cell */
	}
	return p;
}

int nutate_format_shortest(char *buf, size_t cap, double x)
{
	if (!isfinite(x))
		return snprintf(buf, cap, isnan(x) ? "nan" : x < 0 ? "-inf"
								   : "inf");
	char local[48], *tmp = cap >= sizeof local ? buf : local;
	uint64_t bits;
	memcpy(&bits, &x, sizeof bits);
	int n = (int)(bits >> SIGN_BIT);
	tmp[0] = '-';
	uint64_t a = bits & ~(UINT64_C(1) << SIGN_BIT);
	if (a == 0)
		tmp[n++] = '0';
	else
		n += magnitude_text(tmp + n, a);
	return deliver(buf, cap, tmp, n);
}
