/* finite.h - the numbers of a struct of results as one list, to name the
 * first one refused: the atmosphere's answer, a mass plugin's, the
 * record of a state.  Each caller keeps its own fast test (one sum, run
 * at every evaluation); only when it fails is the list walked, number
 * by number, for the one to name with its value and unit. */
#ifndef NUTATE_FINITE_H
#define NUTATE_FINITE_H

#include <stddef.h>

/* A field of doubles of the struct: one number, a vector, or a 3 x 3
 * matrix (count 9, named [row][column]). */
typedef struct nt_number_field {
	const char *name;
	const char *unit; /* "" for a pure number */
	size_t offset;    /* in the struct, offsetof */
	size_t count;
	/* why a number below 0 is refused; NULL: it may be (-0 is 0) */
	const char *below_zero;
} nt_number_field;

/* The number refused. */
typedef struct nt_number_refusal {
	const nt_number_field *field;
	size_t index; /* in the field */
	double value;
	const char *why;
} nt_number_refusal;

#define NT_NOT_FINITE "not a finite number"

/* The first number of the n fields of list in the struct at base that is
 * not finite (why NT_NOT_FINITE) or is below 0 where its field refuses
 * that: 1 with *out, else 0.  With overflow (not NULL), numbers each
 * finite whose sum in the list's order is not are refused too: the
 * largest (the first of equals) is named, why overflow. */
int nt_number_refused(const nt_number_field *list, size_t n,
		      const void *base, const char *overflow,
		      nt_number_refusal *out);

/* "name[i] = value unit" ("inertia[1][2] = nan kg*m^2", "mach = inf")
 * into buf (len > 0 bytes). */
void nt_number_refusal_text(const nt_number_refusal *r, char *buf,
			    size_t len);

#endif
