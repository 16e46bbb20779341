/* finite.c - naming the first refused number of a struct of results
 * (finite.h).  Off the path of a good one: its callers come here only
 * when their own fast test failed. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "finite.h"

static double number_at(const void *base, const nt_number_field *f,
			size_t i)
{
	double x;
	memcpy(&x, (const char *)base + f->offset + i * sizeof x, sizeof x);
	return x;
}

int nt_number_refused(const nt_number_field *list, size_t n,
		      const void *base, const char *overflow,
		      nt_number_refusal *out)
{
	nt_number_refusal largest = { .field = NULL };
	double all = 0; /* the sum, in the list's order */
	for (size_t f = 0; f < n; f++)
		for (size_t i = 0; i < list[f].count; i++) {
			double x = number_at(base, &list[f], i);
			const char *why = !isfinite(x) ? NT_NOT_FINITE
					  : x < 0      ? list[f].below_zero
						       : NULL;
			if (why) {
				*out = (nt_number_refusal){ &list[f], i, x,
							    why };
				return 1;
			}
			all += x;
			if (!largest.field || fabs(x) > fabs(largest.value))
				largest = (nt_number_refusal){ &list[f], i, x,
							       overflow };
		}
	if (!overflow || !largest.field || isfinite(all))
		return 0;
	*out = largest;
	return 1;
}

void nt_number_refusal_text(const nt_number_refusal *r, char *buf,
			    size_t len)
{
	const nt_number_field *f = r->field;
	char index[48] = ""; /* two size_t's */
	if (f->count == 9)
		snprintf(index, sizeof index, "[%zu][%zu]", r->index / 3,
			 r->index % 3);
	else if (f->count > 1)
		snprintf(index, sizeof index, "[%zu]", r->index);
	snprintf(buf, len, "%s%s = %g%s%s", f->name, index, r->value,
		 *f->unit ? " " : "", f->unit);
}
