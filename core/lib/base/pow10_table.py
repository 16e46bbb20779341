#!/usr/bin/env python3
"""pow10_table.py OUT.h - the powers of ten that shortest.h multiplies by,
computed here with Python's exact integers (never typed in by hand), and
for each binary exponent of a double the row of that table and the shift
the regular path uses.

For each decimal exponent k the doubles need (from the formulas below,
over every binary exponent of a double): 10^k as a 128-bit integer phi
with its highest bit set, rounded up, phi = ceil(10^k 2^(127 -
floor(log2 10^k))), so that a product by phi never falls below the
exact one.  Each phi as its high and low 64 bits.

The formulas shortest.h uses for floor(log10(2^q)), floor(log10(3/4 2^q))
and floor(log2(10^e)) are checked here against exact comparisons over the
whole range they are used on: a wrong constant fails the build.  So are
the shifts the method makes: every scaled significand fits 64 bits.

The near path (shortest.h, shortest_near) scales a normal double's
significand by the power of ten that makes its spacing 1 to 10 units
(two rows of the table below the regular path's) after a shift of 0 to
4 bits; its half spacing is phi's high part shifted.  Both, and the
bounds of the errors its margins allow for, are checked here for every
binary exponent with exact fractions.
"""
import sys
from fractions import Fraction
from math import ceil, floor

Q_MIN, Q_MAX = -1074, 971  # the binary exponents of c 2^q, c < 2^53
KAPPA = 2  # the scaled interval is 10^KAPPA to 10^(KAPPA + 1) units wide
NEAR_MARGIN = 4  # shortest.h's NEAR_MARGIN, in units of 2^-60


def log10_pow2(q):
    return (q * 78913) >> 18


def log10_three_quarters_pow2(q):
    return (q * 315653 - 130822) >> 20


def log2_pow10(e):
    return (e * 1741647) >> 19


def exact_floor_log(num, den, base):
    """floor(log_base(num / den)) for positive integers."""
    k = 0
    while num >= den * base:
        den *= base
        k += 1
    while num < den:
        num *= base
        k -= 1
    return k


def exponents():
    """(q, k, beta, power_of_two) for every binary exponent q of a
    double: k scales its rounding interval by 10^k, and beta lines its
    significand up with phi_k; once for the regular interval and (q above
    the subnormals' exponent) once for the power of two 2^52 2^q."""
    for q in range(Q_MIN, Q_MAX + 1):
        k = KAPPA - log10_pow2(q)
        yield q, k, q + log2_pow10(k), False
        if q > Q_MIN:
            k = -log10_three_quarters_pow2(q)
            yield q, k, q + log2_pow10(k), True


def check_formulas():
    for q in range(Q_MIN, Q_MAX + 1):
        n, d = (2**q, 1) if q >= 0 else (1, 2**-q)
        assert log10_pow2(q) == exact_floor_log(n, d, 10), q
        assert log10_three_quarters_pow2(q) == \
            exact_floor_log(3 * n, 4 * d, 10), q
    ks = [k for _, k, _, _ in exponents()]
    for e in range(min(ks), max(ks) + 1):
        n, d = (10**e, 1) if e >= 0 else (1, 10**-e)
        assert log2_pow10(e) == exact_floor_log(n, d, 2), e
    for q, k, beta, power_of_two in exponents():
        if power_of_two:  # the endpoints are phi's high part shifted
            assert 0 <= beta and 11 - beta > 0 and 10 - beta > 0, q
        else:  # (2c + 1) 2^beta, c < 2^53, fits 64 bits
            assert 0 < beta and (2**54 - 1) << beta < 2**64, q
    return min(ks), max(ks)


def phi_of(k):
    if k >= 0:
        p = 10**k
        s = 128 - p.bit_length()  # floor(log2 10^k) = bit_length - 1
        phi = p << s if s >= 0 else -(-p >> -s)
    else:
        d = 10**-k  # floor(log2 10^k) = -bit_length(d): d is no power of 2
        phi = -(-(1 << (127 + d.bit_length())) // d)
    assert 1 << 127 <= phi < 1 << 128, k
    return phi


def check_powers_of_two():
    """shortest.h's shortest_power_of_two takes the ends of a power of
    two's interval, and x itself, from phi's high part by shifts and
    corrects them by rules of q; here each against exact fractions, for
    every normal power of two."""
    for q, k, beta, power_of_two in exponents():
        if not power_of_two:
            continue
        high = phi_of(k) >> 64
        scale = Fraction(2)**q * Fraction(10)**k
        lower_end = (2**52 - Fraction(1, 4)) * scale  # inside: c is even
        upper_end = (2**52 + Fraction(1, 2)) * scale
        x = 2**52 * scale
        lower = (high - (high >> 54)) >> (11 - beta)
        if q < 2 or q > 3:
            lower += 1
        assert lower == ceil(lower_end), q
        assert (high + (high >> 53)) >> (11 - beta) == floor(upper_end), q
        nearest = round(x)  # Python rounds halves to even, as wanted
        if nearest < lower:
            nearest += 1
        y = ((high >> (10 - beta)) + 1) // 2
        if q == -77 and y & 1:
            y -= 1
        elif y < lower:
            y += 1
        assert y == nearest, q


def near_shift(biased):
    """The near path's shift of the significand for a normal biased
    exponent: s = q + 1 + floor(log2 10^k), k = -floor(log10 2^q), so that
    (c 2^s) phi_k 2^-64 is x 10^k 2^64, x's spacing 10^k 2^q between 1 and
    10 units.  Checked exactly: the spacing's range, the product's scale
    and error (below 2^-7 units of 2^-64, phi being rounded up by less than
    one), and the half spacing phi's high part shifted right by 5 - s
    gives in units of 2^-60: at most 1.5 units below it, never above, and
    far enough below 5 units that the margins of the sure case do not
    wrap."""
    q = biased - 1075
    k = -log10_pow2(q)
    s = q + 1 + log2_pow10(k)
    assert 0 <= s <= 4, biased
    spacing = Fraction(2)**q * Fraction(10)**k
    assert 1 <= spacing < 10, biased
    phi = phi_of(k)
    exact = Fraction(10)**k * Fraction(2)**(127 - log2_pow10(k))
    assert 0 <= phi - exact < 1, biased
    # (c 2^s) phi 2^-64 against x 10^k 2^64, for every c < 2^53
    assert exact * 2**s / 2**64 == spacing * 2**64, biased
    assert (phi - exact) * 2**(53 + s) / 2**64 < Fraction(1, 128), biased
    half = (phi >> 64) >> (5 - s)
    half_exact = spacing / 2 * 2**60
    assert half_exact - Fraction(3, 2) < half <= half_exact, biased
    assert 2 * half + 2 * NEAR_MARGIN < 10 * 2**60, biased
    return s, k


def main(out):
    k_min, k_max = check_formulas()
    check_powers_of_two()
    rows = []
    for k in range(k_min, k_max + 1):
        phi = phi_of(k)
        rows.append("\t{ %#018xull, %#018xull }"
                    % (phi >> 64, phi & (2**64 - 1)))
    with open(out, "w") as f:
        f.write("/* generated by pow10_table.py: do not edit */\n")
        f.write("#define POW10_K_MIN (%d)\n" % k_min)
        f.write("#define POW10_K_MAX (%d)\n" % k_max)
        f.write("static const uint64_t pow10_phi[%d][2] = {\n"
                % (k_max - k_min + 1))
        f.write(",\n".join(rows) + "\n};\n")
        f.write(regular_steps(k_min))
        f.write(near_steps(k_min))


def regular_steps(k_min):
    """The regular path's k (as its row of pow10_phi) and beta for each
    biased exponent of a double, 0 (the subnormals) to 2046, so that
    shortest.h reads them where it computed them for every number."""
    rows = []
    for biased in range(0, 2047):
        q = max(biased, 1) - 1075
        k = KAPPA - log10_pow2(q)
        beta = q + log2_pow10(k)
        assert 0 <= k - k_min < 2**16 and 0 < beta < 2**8, biased
        rows.append("{ %d, %d }" % (k - k_min, beta))
    lines = [", ".join(rows[i:i + 6]) for i in range(0, len(rows), 6)]
    return ("static const struct pow10_step {\n"
            "\tuint16_t row; /* of pow10_phi: k - POW10_K_MIN */\n"
            "\tuint8_t beta;\n"
            "} pow10_steps[2047] = {\n\t" + ",\n\t".join(lines)
            + "\n};\n")


def near_steps(k_min):
    """The near path's row of pow10_phi (as its offset in bytes, 16 a
    row), 2^s, 5 - s and 15 - k (the decimal exponent of the first of 16
    digits of units of 10^-k) for each biased exponent of a normal
    double, 1 to 2046 (0, the subnormals', is not used)."""
    rows = ["{ 0, 0, 0, 0 }"]
    for biased in range(1, 2047):
        s, k = near_shift(biased)
        assert 0 <= 16 * (k - k_min) < 2**16, biased
        rows.append("{ %d, %d, %d, %d }"
                    % (16 * (k - k_min), 1 << s, 5 - s, 15 - k))
    lines = [", ".join(rows[i:i + 4]) for i in range(0, len(rows), 4)]
    return ("static const struct pow10_near {\n"
            "\tuint16_t offset; /* of its row in pow10_phi, in bytes */\n"
            "\tuint8_t scale;   /* 2^s */\n"
            "\tuint8_t half;    /* 5 - s */\n"
            "\tint32_t first;   /* 15 - k */\n"
            "} pow10_near[2047] = {\n\t" + ",\n\t".join(lines)
            + "\n};\n")


if __name__ == "__main__":
    main(sys.argv[1])
