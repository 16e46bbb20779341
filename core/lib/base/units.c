/* units.c - unit expressions and config quantities, see units.h.
 *
 * Everything here is pure: the tables are static const, nothing is
 * printed, and every message goes through snprintf into the caller's
 * buffer, so the functions are safe to call from anywhere (plugins,
 * threads, tests). */
#include "units.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "suggest.h"

/* Exact definitions, as macros so that the table below can use them in
 * constant initializers.  Derived factors (slug, psi, ...) are computed
 * from these rather than typed in, so they cannot drift. */
#define FT 0.3048                 /* international foot, exact */
#define INCH 0.0254               /* exact */
#define LBM 0.45359237            /* avoirdupois pound, exact */
#define G0 9.80665                /* standard gravity, exact */
#define LBF (LBM * G0)
#define PI 3.14159265358979323846

enum { NDIM = 5 };      /* length, mass, time, angle, temperature */
enum { MAX_EXP = 99 };  /* bound on any exponent, so sums cannot overflow */

/* The base dimensions, to build SI forms for dimensions with no name. */
static const char *const base_si[NDIM] = { "m", "kg", "s", "rad", "K" };

#define LEN { .length = 1 }
#define MASS { .mass = 1 }
#define TIME { .time = 1 }
#define ANGLE { .angle = 1 }
#define TEMP { .temperature = 1 }
#define FORCE { .length = 1, .mass = 1, .time = -2 }
#define PRESS { .length = -1, .mass = 1, .time = -2 }
#define ENERGY { .length = 2, .mass = 1, .time = -2 }
#define POWER { .length = 2, .mass = 1, .time = -3 }
#define BTU 1055.05585262         /* International Table BTU, exact in J */

typedef struct unit_def {
	const char *name;
	double factor;
	nt_dim dim;
} unit_def;

/* Case matters ("mm" vs "Mm" would differ), so names are matched exactly;
 * a case-insensitive match only produces a "did you mean" hint. */
static const unit_def units[] = {
	{ "m", 1.0, LEN },          { "km", 1000.0, LEN },
	{ "cm", 0.01, LEN },        { "mm", 0.001, LEN },
	{ "ft", FT, LEN },          { "kft", 1000.0 * FT, LEN },
	{ "in", INCH, LEN },        { "mi", 5280.0 * FT, LEN },
	{ "nmi", 1852.0, LEN },
	{ "kg", 1.0, MASS },        { "g", 0.001, MASS },
	{ "slug", LBF / FT, MASS }, { "lbm", LBM, MASS },
	{ "s", 1.0, TIME },         { "ms", 0.001, TIME },
	{ "min", 60.0, TIME },      { "h", 3600.0, TIME },
	{ "rad", 1.0, ANGLE },      { "deg", PI / 180.0, ANGLE },
	{ "arcmin", PI / 10800.0, ANGLE },
	{ "arcsec", PI / 648000.0, ANGLE },
	/* Temperature intervals / absolute scales only: no offsets. */
	{ "K", 1.0, TEMP },         { "degR", 5.0 / 9.0, TEMP },
	{ "N", 1.0, FORCE },        { "kN", 1000.0, FORCE },
	{ "lbf", LBF, FORCE },
	{ "Pa", 1.0, PRESS },       { "kPa", 1000.0, PRESS },
	{ "hPa", 100.0, PRESS },    { "bar", 1.0e5, PRESS },
	{ "atm", 101325.0, PRESS }, { "psf", LBF / (FT * FT), PRESS },
	{ "psi", LBF / (INCH * INCH), PRESS },
	{ "J", 1.0, ENERGY },       { "kJ", 1000.0, ENERGY },
	{ "MJ", 1.0e6, ENERGY },    { "BTU", BTU, ENERGY },
	{ "W", 1.0, POWER },        { "kW", 1000.0, POWER },
};

typedef struct dim_def {
	const char *name;
	const char *si;  /* parses back to this dimension with factor 1 */
	nt_dim dim;
} dim_def;

static const dim_def dims[] = {
	{ "dimensionless", "", { 0 } },
	{ "length", "m", LEN },
	{ "mass", "kg", MASS },
	{ "time", "s", TIME },
	{ "angle", "rad", ANGLE },
	{ "temperature", "K", TEMP },
	{ "speed", "m/s", { .length = 1, .time = -1 } },
	{ "acceleration", "m/s^2", { .length = 1, .time = -2 } },
	{ "area", "m^2", { .length = 2 } },
	{ "volume", "m^3", { .length = 3 } },
	{ "density", "kg/m^3", { .length = -3, .mass = 1 } },
	{ "inertia", "kg*m^2", { .length = 2, .mass = 1 } },
	{ "angular rate", "rad/s", { .time = -1, .angle = 1 } },
	{ "angular acceleration", "rad/s^2", { .time = -2, .angle = 1 } },
	{ "frequency", "1/s", { .time = -1 } },
	{ "mass flow rate", "kg/s", { .mass = 1, .time = -1 } },
	{ "force", "N", FORCE },
	{ "pressure", "Pa", PRESS },
	/* Torque and energy are both N*m; without an angle in torque they
	 * cannot be told apart, so the name says so. */
	{ "moment or energy", "N*m", { .length = 2, .mass = 1, .time = -2 } },
	{ "gravitational parameter", "m^3/s^2", { .length = 3, .time = -2 } },
	{ "power", "W", POWER },
	{ "heat flux", "W/m^2", { .mass = 1, .time = -3 } },
	{ "heat load", "J/m^2", { .mass = 1, .time = -2 } },
	{ "specific energy", "J/kg", { .length = 2, .time = -2 } },
};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* ---- bounded message building ---------------------------------------- */

/* A cursor into the caller's buffer.  Appends past the end are dropped,
 * and vsnprintf keeps the text NUL-terminated.  s == NULL discards. */
typedef struct sbuf {
	char *s;
	size_t len, pos;
} sbuf;

static sbuf sb_init(char *s, size_t len)
{
	sbuf b = { len ? s : NULL, len, 0 };
	if (b.s)
		b.s[0] = '\0';
	return b;
}

#ifdef __GNUC__
__attribute__((format(printf, 2, 3)))
#endif
static void sb_printf(sbuf *b, const char *fmt, ...)
{
	va_list ap;
	int n;

	if (!b->s || b->pos >= b->len)
		return;
	va_start(ap, fmt);
	n = vsnprintf(b->s + b->pos, b->len - b->pos, fmt, ap);
	va_end(ap);
	if (n > 0)
		b->pos += (size_t)n;
}

/* Tokens are quoted in messages with "%.*s"; cap them so that one huge
 * token does not push the useful part of the message out of the buffer. */
static int qlen(size_t n)
{
	return n > 40 ? 40 : (int)n;
}

/* ---- character classes (ASCII, independent of the locale) ------------ */

static int is_blank(char c)
{
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' ||
	       c == '\v';
}

static int is_alpha(char c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

static int is_digit(char c)
{
	return c >= '0' && c <= '9';
}

static char lower(char c)
{
	return (c >= 'A' && c <= 'Z') ? (char)(c - 'A' + 'a') : c;
}

static const char *skip_blanks(const char *p)
{
	while (is_blank(*p))
		p++;
	return p;
}

/* ---- dimensions ------------------------------------------------------ */

/* The tables below write whole exponents (LEN is length 1); a parsed
 * dimension holds halves (nt_dim in units.h).  dim_exps gives a
 * dimension's exponents as they are stored; halves() turns a table's
 * into halves. */
static void dim_exps(nt_dim d, int e[NDIM])
{
	e[0] = d.length;
	e[1] = d.mass;
	e[2] = d.time;
	e[3] = d.angle;
	e[4] = d.temperature;
}

static nt_dim dim_from(const int e[NDIM])
{
	nt_dim d = { (short)e[0], (short)e[1], (short)e[2], (short)e[3],
		     (short)e[4] };
	return d;
}

static nt_dim halves(nt_dim whole)
{
	int e[NDIM];
	dim_exps(whole, e);
	for (int i = 0; i < NDIM; i++)
		e[i] *= 2;
	return dim_from(e);
}

/* The exponent of h halves as a person writes it: "2", "-1", "0.5". */
static void put_exponent(sbuf *b, int h)
{
	if (h % 2 == 0)
		sb_printf(b, "^%d", h / 2);
	else
		sb_printf(b, "^%s%d.5", h < 0 ? "-" : "", abs(h) / 2);
}

int nt_dim_equal(nt_dim a, nt_dim b)
{
	return a.length == b.length && a.mass == b.mass && a.time == b.time &&
	       a.angle == b.angle && a.temperature == b.temperature;
}

static int dim_is_none(nt_dim d)
{
	nt_dim none = { 0 };
	return nt_dim_equal(d, none);
}

static const dim_def *find_dim(nt_dim d)
{
	for (size_t i = 0; i < COUNT(dims); i++)
		if (nt_dim_equal(halves(dims[i].dim), d))
			return &dims[i];
	return NULL;
}

/* Returned when the caller's buffer cannot hold even the terminator. */
static const char *no_room(char *buf, size_t len)
{
	return (buf && len) ? buf : "";
}

const char *nt_dim_name(nt_dim d, char *buf, size_t len)
{
	const dim_def *def = find_dim(d);
	sbuf b = sb_init(buf, len);
	int e[NDIM];

	if (def) {
		sb_printf(&b, "%s", def->name);
		return no_room(buf, len);
	}
	dim_exps(d, e);
	for (int i = 0; i < NDIM; i++) {
		if (!e[i])
			continue;
		sb_printf(&b, "%s%s", b.pos ? " " : "", base_si[i]);
		if (e[i] != 2)
			put_exponent(&b, e[i]);
	}
	return no_room(buf, len);
}

/* Append the bases whose exponent has sign `sign`, joined by '*'. */
static void si_product(sbuf *b, const int e[NDIM], int sign)
{
	int first = 1;

	for (int i = 0; i < NDIM; i++) {
		int n = sign * e[i];
		if (n <= 0)
			continue;
		sb_printf(b, "%s%s", first ? "" : "*", base_si[i]);
		if (n != 2)
			put_exponent(b, n);
		first = 0;
	}
}

/* For a dimension with no name, the form is "num/den" with "1/" when
 * only negative exponents are present, so that it parses back. */
const char *nt_dim_si_unit(nt_dim d, char *buf, size_t len)
{
	const dim_def *def = find_dim(d);
	sbuf b = sb_init(buf, len);
	int e[NDIM], pos = 0, neg = 0;

	if (def) {
		sb_printf(&b, "%s", def->si);
		return no_room(buf, len);
	}
	dim_exps(d, e);
	for (int i = 0; i < NDIM; i++) {
		pos |= e[i] > 0;
		neg |= e[i] < 0;
	}
	if (pos)
		si_product(&b, e, 1);
	else
		sb_printf(&b, "1");
	if (neg) {
		sb_printf(&b, "/");
		si_product(&b, e, -1);
	}
	return no_room(buf, len);
}

/* "a speed", "an angle", "dimensionless", "a quantity of dimension m^2 kg"
 * - the phrase used in messages. */
static const char *describe(nt_dim d, char *buf, size_t len)
{
	const dim_def *def = find_dim(d);
	char name[96];

	nt_dim_name(d, name, sizeof name);
	if (dim_is_none(d))
		snprintf(buf, len, "dimensionless");
	else if (!def)
		snprintf(buf, len, "a quantity of dimension %s", name);
	else
		snprintf(buf, len, "%s %s",
			 (name[0] && strchr("aeiou", name[0])) ? "an" : "a", name);
	return buf;
}

/* ---- unit expressions ------------------------------------------------ */

/* The unit being parsed, kept together for messages. */
typedef struct unit_ctx {
	const char *s;  /* whole expression, not NUL-terminated */
	size_t n;
	sbuf *msg;
	double factor;
	int e[NDIM];
} unit_ctx;

static const unit_def *find_unit(const char *name, size_t n)
{
	for (size_t i = 0; i < COUNT(units); i++)
		if (strlen(units[i].name) == n && !memcmp(units[i].name, name, n))
			return &units[i];
	return NULL;
}

static const unit_def *find_unit_nocase(const char *name, size_t n)
{
	for (size_t i = 0; i < COUNT(units); i++) {
		const char *u = units[i].name;
		size_t k = 0;
		while (k < n && u[k] && lower(u[k]) == lower(name[k]))
			k++;
		if (k == n && !u[k])
			return &units[i];
	}
	return NULL;
}

const char *nt_unit_name(size_t i)
{
	return i < COUNT(units) ? units[i].name : NULL;
}

static void unknown_unit(sbuf *b, const char *name, size_t n)
{
	const unit_def *near = find_unit_nocase(name, n);

	sb_printf(b, "unknown unit '%.*s'", qlen(n), name);
	if (near) {
		char hint[64];
		sb_printf(b, "%s", nt_did_you_mean(hint, sizeof hint, " (",
						   '\'', near->name));
		return;
	}
	sb_printf(b, " (known:");
	for (size_t i = 0; nt_unit_name(i); i++)
		sb_printf(b, "%s %s", i ? "," : "", nt_unit_name(i));
	sb_printf(b, "; combine them as in 'ft/s', 'slug*ft^2', 'kg/m^3')");
}

/* "^n" or "^n.5" with an optional sign, into *out in halves; *pp is at
 * the '^'.  A '.' before a digit is the half ("kg^0.5"); before a letter
 * it multiplies ("kg^2.m"). */
static int parse_exponent(const char **pp, const char *end, int *out)
{
	const char *p = *pp + 1;
	int sign = 1, n = 0, digits = 0, half = 0;

	if (p < end && (*p == '+' || *p == '-'))
		sign = *p++ == '-' ? -1 : 1;
	while (p < end && is_digit(*p) && digits < 3) {
		n = 10 * n + (*p++ - '0');
		digits++;
	}
	if (p + 1 < end && p[0] == '.' && is_digit(p[1])) {
		if (p[1] != '5' || (p + 2 < end && is_digit(p[2])))
			return -1; /* only halves: 0.5, 1.5, ... */
		half = 1;
		p += 2;
	}
	if (!digits || n > MAX_EXP)
		return -1;
	*out = sign * (2 * n + half);
	*pp = p;
	return 0;
}

/* Fold u^(power/2) into the running factor and exponents (power in
 * halves).  Repeated multiplication rather than pow() keeps small powers
 * exactly as rounded as writing them out by hand ("ft*ft"); a half power
 * takes one square root. */
static int apply_unit(unit_ctx *c, const unit_def *u, int power)
{
	int e[NDIM];

	dim_exps(u->dim, e);
	for (int i = 0; i < NDIM; i++) {
		c->e[i] += power * e[i];
		if (abs(c->e[i]) > 2 * MAX_EXP) {
			sb_printf(c->msg, "exponent too large in unit '%.*s'",
				  qlen(c->n), c->s);
			return -1;
		}
	}
	for (int k = 0; k < abs(power) / 2; k++)
		c->factor = power > 0 ? c->factor * u->factor
				      : c->factor / u->factor;
	if (power % 2)
		c->factor = power > 0 ? c->factor * sqrt(u->factor)
				      : c->factor / sqrt(u->factor);
	return 0;
}

/* One "name" or "name^n"; sign is -1 in the denominator. */
static int parse_factor(unit_ctx *c, const char **pp, int sign)
{
	const char *end = c->s + c->n, *p = *pp, *name = p;
	const unit_def *u;
	int power = 2; /* in halves */

	while (p < end && is_alpha(*p))
		p++;
	if (p == name) {
		if (name == c->s)
			sb_printf(c->msg, "expected a unit name at the start of '%.*s'",
				  qlen(c->n), c->s);
		else
			sb_printf(c->msg, "expected a unit name after '%c' in '%.*s'",
				  name[-1], qlen(c->n), c->s);
		return -1;
	}
	u = find_unit(name, (size_t)(p - name));
	if (!u) {
		unknown_unit(c->msg, name, (size_t)(p - name));
		return -1;
	}
	if (p < end && *p == '^' && parse_exponent(&p, end, &power)) {
		sb_printf(c->msg, "'^' in '%.*s' must be followed by a whole "
			  "or half number from -%d to %d, e.g. 'm^2', 's^-1' "
			  "or 'kg^0.5'", qlen(c->n), c->s, MAX_EXP, MAX_EXP);
		return -1;
	}
	*pp = p;
	return apply_unit(c, u, sign * power);
}

/* Everything after the first '/' is the denominator, so a second '/' is
 * almost certainly a mistake ("kg/m/s" meant kg/(m*s)); say how to
 * write it. */
static void second_slash(unit_ctx *c)
{
	const char *slash = memchr(c->s, '/', c->n);

	sb_printf(c->msg, "more than one '/' in '%.*s' (everything after the "
		  "first '/' is in the denominator: write '", qlen(c->n), c->s);
	for (size_t i = 0; i < c->n && i < 40; i++)
		sb_printf(c->msg, "%c",
			  (c->s[i] == '/' && c->s + i != slash) ? '*' : c->s[i]);
	sb_printf(c->msg, "')");
}

/* The normal form is a product of factors, one optional '/' and another
 * product; a numerator of just "1" ("1/s") is allowed. */
static int parse_unit(const char *s, size_t n, nt_unit *out, sbuf *msg)
{
	unit_ctx c = { s, n, msg, 1.0, { 0 } };
	const char *p = s, *end = s + n;
	int sign = 1;

	if (n >= 2 && s[0] == '1' && s[1] == '/')
		p++;  /* the loop below sees the '/' */
	else if (n && parse_factor(&c, &p, sign))
		return -1;
	while (p < end) {
		char op = *p++;
		if (op == '/' && sign < 0) {
			second_slash(&c);
			return -1;
		}
		if (op == '/')
			sign = -1;
		else if (op != '*' && op != '.') {
			sb_printf(msg, "unexpected '%c' in unit '%.*s' (use '*' or "
				  "'.' to multiply, '/' to divide, '^' for powers)",
				  op, qlen(n), s);
			return -1;
		}
		if (parse_factor(&c, &p, sign))
			return -1;
	}
	/* Only reachable with silly powers such as "psi^99". */
	if (!isnormal(c.factor)) {
		sb_printf(msg, "unit '%.*s' is out of range", qlen(n), s);
		return -1;
	}
	out->factor = c.factor;
	out->dim = dim_from(c.e);
	return 0;
}

int nt_unit_parse(const char *text, nt_unit *out, char *msg, size_t msg_len)
{
	sbuf b = sb_init(msg, msg_len);
	const char *s, *e;

	if (!text || !out) {
		sb_printf(&b, "no unit given");
		return -1;
	}
	s = skip_blanks(text);
	e = s + strlen(s);
	while (e > s && is_blank(e[-1]))
		e--;
	for (const char *p = s; p < e; p++) {
		if (is_blank(*p)) {
			sb_printf(&b, "blank inside the unit '%.*s' (write a unit "
				  "as one word, e.g. 'slug*ft^2')",
				  qlen((size_t)(e - s)), s);
			return -1;
		}
	}
	return parse_unit(s, (size_t)(e - s), out, &b);
}

int nt_unit_from_si(const char *unit, double si, double *out)
{
	nt_unit u;

	if (!out || nt_unit_parse(unit, &u, NULL, 0))
		return -1;
	*out = si / u.factor;
	return 0;
}

/* ---- numbers --------------------------------------------------------- */

/* A token is a run up to a blank, a comma or the end. */
static const char *token_end(const char *p)
{
	while (*p && *p != ',' && !is_blank(*p))
		p++;
	return p;
}

/* Does [s, s+n) spell nan/inf/infinity (any case, optional sign)?  strtod
 * would accept those, and they must be refused by name, not taken for
 * an unknown unit. */
static int is_nonfinite_word(const char *s, size_t n)
{
	static const char *const words[] = { "nan", "inf", "infinity" };

	if (n && (*s == '+' || *s == '-')) {
		s++;
		n--;
	}
	if (n >= 4 && lower(s[0]) == 'n' && lower(s[1]) == 'a' &&
	    lower(s[2]) == 'n' && s[3] == '(')
		return 1;  /* strtod's "nan(chars)" */
	for (size_t w = 0; w < COUNT(words); w++) {
		size_t k = 0;
		while (k < n && lower(s[k]) == words[w][k])
			k++;
		if (k == n && !words[w][k])
			return 1;
	}
	return 0;
}

/* A unit starts with a letter, or is "1/" followed by a letter ("1/s");
 * "1/16" is a number, and so (a bad one) is "1/inf". */
static int is_unit_like(const char *s, size_t n)
{
	if (is_nonfinite_word(s, n) ||
	    (n > 2 && s[0] == '1' && s[1] == '/' &&
	     is_nonfinite_word(s + 2, n - 2)))
		return 0;
	return (n && is_alpha(s[0])) ||
	       (n > 2 && s[0] == '1' && s[1] == '/' && is_alpha(s[2]));
}

static int is_number_like(const char *s, size_t n)
{
	if (is_nonfinite_word(s, n))
		return 1;
	return n && !is_unit_like(s, n) &&
	       (is_digit(*s) || *s == '+' || *s == '-' || *s == '.');
}

/* End of the longest prefix of the form [+-](d+[.d*]|.d+)([eE][+-]d+)?,
 * or s if there is none.  Checking the shape ourselves is what keeps
 * hex floats and nan/inf, which strtod accepts, out. */
static const char *scan_decimal(const char *s, const char *end)
{
	const char *p = s, *q;
	int digits = 0;

	if (p < end && (*p == '+' || *p == '-'))
		p++;
	for (; p < end && is_digit(*p); p++)
		digits++;
	if (p < end && *p == '.')
		for (p++; p < end && is_digit(*p); p++)
			digits++;
	if (!digits)
		return s;
	if (p < end && (*p == 'e' || *p == 'E')) {
		q = p + 1;
		if (q < end && (*q == '+' || *q == '-'))
			q++;
		if (q < end && is_digit(*q)) {
			while (q < end && is_digit(*q))
				q++;
			p = q;
		}
	}
	return p;
}

/* For the "12ft" hint: only suggest a blank if the rest is a unit. */
static int is_known_unit(const char *s, const char *end)
{
	sbuf quiet = sb_init(NULL, 0);
	nt_unit u;

	return is_alpha(*s) && !parse_unit(s, (size_t)(end - s), &u, &quiet);
}

/* Explain why [s, end), part of the token tok, is not a decimal literal. */
static void bad_literal(sbuf *b, const char *tok, size_t n, const char *s,
			const char *end)
{
	const char *d = scan_decimal(s, end);
	const char *u = s + (s < end && (*s == '+' || *s == '-'));

	if (is_nonfinite_word(s, (size_t)(end - s)))
		sb_printf(b, "'%.*s' is not a finite number", qlen(n), tok);
	else if (end - u > 1 && u[0] == '0' && lower(u[1]) == 'x')
		sb_printf(b, "'%.*s' is a hexadecimal number; write it in decimal",
			  qlen(n), tok);
	else if (s == tok && d > s && d < end && is_known_unit(d, tok + n))
		sb_printf(b, "'%.*s' is not a number (put a blank between the "
			  "number and its unit: '%.*s %.*s')", qlen(n), tok,
			  qlen((size_t)(d - tok)), tok,
			  qlen((size_t)(tok + n - d)), d);
	else
		sb_printf(b, "'%.*s' is not a number", qlen(n), tok);
}

/* Whether the digits of the literal [s, end) before its exponent are
 * not all zero: "1e-400" is no way of writing 0, though strtod reads it
 * so. */
static int has_nonzero_digit(const char *s, const char *end)
{
	for (; s < end && *s != 'e' && *s != 'E'; s++)
		if (*s >= '1' && *s <= '9')
			return 1;
	return 0;
}

/* [s, end) of the token tok reads as no double: past the largest
 * (above 0), or not 0 but nearer 0 than the smallest (small), which is
 * refused rather than read as the 0 it was not written as.  The part is
 * named when it is one of a fraction's. */
static int beyond_double(sbuf *b, const char *tok, size_t n, const char *s,
			 const char *end, int small)
{
	const char *why = small ? "too small: nearer 0 than 4.9e-324, the "
				  "smallest number above 0 (write 0 if 0 is "
				  "meant)"
				: "too large: past 1.8e308, the largest number";
	if (s == tok && end == tok + n)
		sb_printf(b, "'%.*s' is %s", qlen(n), tok, why);
	else
		sb_printf(b, "'%.*s' of '%.*s' is %s", qlen((size_t)(end - s)),
			  s, qlen(n), tok, why);
	return -1;
}

/* One decimal literal filling [s, end). */
static int parse_literal(const char *tok, size_t n, const char *s,
			 const char *end, double *out, sbuf *b)
{
	char *stop;
	double v;

	if (s == end || scan_decimal(s, end) != end) {
		bad_literal(b, tok, n, s, end);
		return -1;
	}
	v = strtod(s, &stop);
	/* strtod's idea of the number must match ours; it would not if a
	 * locale with a decimal comma had been set. */
	if (stop != end) {
		sb_printf(b, "'%.*s' is not a number", qlen(n), tok);
		return -1;
	}
	if (!isfinite(v) || (v == 0 && has_nonzero_digit(s, end)))
		return beyond_double(b, tok, n, s, end, v == 0);
	*out = v;
	return 0;
}

/* A literal or a fraction "a/b" of two literals. */
static int parse_number(const char *tok, size_t n, double *out, sbuf *b)
{
	const char *end = tok + n, *slash = memchr(tok, '/', n);
	double num, den;

	if (!slash)
		return parse_literal(tok, n, tok, end, out, b);
	if (parse_literal(tok, n, tok, slash, &num, b) ||
	    parse_literal(tok, n, slash + 1, end, &den, b))
		return -1;
	if (den == 0.0) {
		sb_printf(b, "'%.*s' divides by zero", qlen(n), tok);
		return -1;
	}
	if (!isfinite(num / den) || (num / den == 0 && num != 0))
		return beyond_double(b, tok, n, tok, end, num / den == 0);
	*out = num / den;
	return 0;
}

/* ---- quantities ------------------------------------------------------ */

/* Between numbers: blanks, at most one comma, blanks. */
static const char *skip_separator(const char *p)
{
	p = skip_blanks(p);
	if (*p == ',')
		p = skip_blanks(p + 1);
	return p;
}

static void too_few(sbuf *b, size_t want, size_t got, const char *tok,
		    size_t n)
{
	sb_printf(b, "expected %zu number%s, found %zu", want,
		  want == 1 ? "" : "s", got);
	if (n)
		sb_printf(b, " before '%.*s'", qlen(n), tok);
}

/* The `count` numbers at p, each times factor, into out (may be NULL to
 * only check).  Sets *end just past the last number. */
static int scan_numbers(const char *p, size_t count, double factor,
			double *out, const char **end, sbuf *b)
{
	for (size_t i = 0; i < count; i++) {
		const char *q;
		double v;

		if (i)
			p = skip_separator(p);
		q = token_end(p);
		if (q == p && *p == ',') {
			sb_printf(b, "unexpected ',' where number %zu was expected",
				  i + 1);
			return -1;
		}
		if (q == p || is_unit_like(p, (size_t)(q - p))) {
			too_few(b, count, i, p, (size_t)(q - p));
			return -1;
		}
		if (parse_number(p, (size_t)(q - p), &v, b))
			return -1;
		if (!isfinite(v * factor)) {
			sb_printf(b, "'%.*s' is too large in SI units",
				  qlen((size_t)(q - p)), p);
			return -1;
		}
		if (out)
			out[i] = v * factor;
		p = q;
	}
	*end = p;
	return 0;
}

/* The expected unit is written by the programmer, so a bad one is a bug;
 * still, report it rather than crash. */
static int parse_expected(const char *text, nt_unit *out, sbuf *b)
{
	char why[200];

	if (!text) {
		nt_unit none = { 1.0, { 0 } };
		*out = none;
		return 0;
	}
	if (nt_unit_parse(text, out, why, sizeof why)) {
		sb_printf(b, "invalid expected unit (a bug in the caller): %s", why);
		return -1;
	}
	return 0;
}

static void wrong_dim(sbuf *b, const char *tok, size_t n, nt_dim got,
		      nt_dim want, const char *want_text)
{
	char g[128], w[128], si[64];
	const char *wt = skip_blanks(want_text ? want_text : "");
	size_t wn = strlen(wt);

	while (wn && is_blank(wt[wn - 1]))
		wn--;
	describe(got, g, sizeof g);
	if (dim_is_none(want)) {
		sb_printf(b, "this value is a plain number and takes no unit, "
			  "found '%.*s' (%s)", qlen(n), tok, g);
		return;
	}
	describe(want, w, sizeof w);
	nt_dim_si_unit(want, si, sizeof si);
	sb_printf(b, "'%.*s' is %s, expected %s (%s", qlen(n), tok, g, w, si);
	if (strlen(si) != wn || memcmp(si, wt, wn))
		sb_printf(b, ", e.g. %.*s", qlen(wn), wt);
	sb_printf(b, ")");
}

/* How many number-like tokens follow p, to say "found 4" not "junk". */
static size_t count_numbers(const char *p)
{
	size_t k = 0;

	for (;;) {
		const char *q = token_end(p);
		if (!is_number_like(p, (size_t)(q - p)))
			return k;
		k++;
		p = skip_separator(q);
	}
}

/* In whole-text mode, explain what is wrong with the token at p that
 * follows the numbers and is not a unit. */
static void not_a_unit(sbuf *b, const char *p, size_t count)
{
	const char *q = token_end(p), *g = p;
	size_t n = (size_t)(q - p);

	if (is_number_like(p, n)) {
		sb_printf(b, "expected %zu number%s, found %zu", count,
			  count == 1 ? "" : "s", count + count_numbers(p));
		return;
	}
	if (is_unit_like(p, n))
		return;  /* parse_unit has already said what is wrong */
	while (*g && !is_blank(*g))
		g++;
	sb_printf(b, "unexpected '%.*s' after the number%s",
		  qlen((size_t)(g - p)), p, count == 1 ? "" : "s");
}

/* In whole-text mode, nothing but blanks may follow the unit. */
static int check_after_unit(sbuf *b, const char *unit, size_t n,
			    const char *after)
{
	const char *g = after;

	if (!*after)
		return 0;
	while (*g && !is_blank(*g))
		g++;
	sb_printf(b, "unexpected '%.*s' after '%.*s'",
		  qlen((size_t)(g - after)), after, qlen(n), unit);
	if (strchr("*./^", *after))
		sb_printf(b, " (a unit is one word without blanks, e.g. "
			  "'slug*ft^2')");
	return -1;
}

/* Whether the count numbers at start (ending at end) hold one that is
 * not 0; then the message: the dimension, and the value written with the
 * key's documented unit. */
static int bare_nonzero(sbuf *b, const char *start, size_t count,
			const char *end, nt_dim want, const char *want_text)
{
	double v[64];
	const char *q;
	sbuf quiet = sb_init(NULL, 0);
	if (count > 64 || scan_numbers(start, count, 1.0, v, &q, &quiet))
		return 0;
	int nonzero = 0;
	for (size_t i = 0; i < count; i++)
		nonzero |= v[i] != 0;
	if (!nonzero)
		return 0;
	char w[128], si[64];
	describe(want, w, sizeof w);
	nt_dim_si_unit(want, si, sizeof si);
	const char *unit = skip_blanks(want_text ? want_text : "");
	int n = (int)(end - start);
	while (n > 0 && is_blank(start[n - 1]))
		n--;
	/* both the key's unit and SI where they differ: which one the
	 * number was meant in, the message cannot know */
	char also[96] = "";
	if (*unit && strcmp(unit, si) != 0 && *si)
		snprintf(also, sizeof also, " or '%.*s %s'", n, start, si);
	sb_printf(b, "'%.*s' has no unit, but the value is %s: write it with "
		  "one, e.g. '%.*s %s'%s (any unit of %s: %s, ...); a bare "
		  "number is taken only for 0", n, start, w, n, start,
		  *unit ? unit : si, also, w, si);
	return 1;
}

int nt_quantity_parse(const char *text, const char *expected_unit,
		      double *out, size_t count, const char **rest,
		      char *msg, size_t msg_len)
{
	sbuf b = sb_init(msg, msg_len), quiet = sb_init(NULL, 0);
	nt_unit want, unit = { 1.0, { 0 } };
	const char *start, *p, *q, *after;
	size_t n;
	int has_unit;

	if (!text || (count && !out)) {
		sb_printf(&b, "no text to parse");
		return -1;
	}
	if (parse_expected(expected_unit, &want, &b))
		return -1;
	start = skip_blanks(text);
	/* Pass 1: syntax of the numbers, and where they end. */
	if (scan_numbers(start, count, 1.0, NULL, &p, &b))
		return -1;
	p = skip_blanks(p);
	q = token_end(p);
	n = (size_t)(q - p);
	/* With rest, a token that is not a unit belongs to the caller, so
	 * its parse errors are not reported. */
	has_unit = is_unit_like(p, n) &&
		   !parse_unit(p, n, &unit, rest ? &quiet : &b);
	after = has_unit ? skip_blanks(q) : p;
	if (!has_unit && !rest && *p) {
		not_a_unit(&b, p, count);
		return -1;
	}
	if (has_unit && !rest && check_after_unit(&b, p, n, after))
		return -1;
	/* A bare number for a dimensional value is refused unless it is 0:
	 * "altitude = 500000" is not taken for metres when ft was meant. */
	if (!has_unit && !dim_is_none(want.dim) &&
	    bare_nonzero(&b, start, count, p, want.dim, expected_unit))
		return -1;
	/* A dimensionless value takes no unit at all, not even "m/km". */
	if (has_unit && (dim_is_none(want.dim) ||
			 !nt_dim_equal(unit.dim, want.dim))) {
		wrong_dim(&b, p, n, unit.dim, want.dim, expected_unit);
		return -1;
	}
	/* Pass 2 checks the converted values, pass 3 stores them, so that
	 * out is untouched on failure. */
	if (scan_numbers(start, count, unit.factor, NULL, &q, &b))
		return -1;
	scan_numbers(start, count, unit.factor, out, &q, &b);
	if (rest)
		*rest = after;
	return 0;  /* msg is still "" from sb_init */
}
