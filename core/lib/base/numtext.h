/* numtext.h - the library's own number writer (numtext.c), beside the
 * public ones of nutate.h ("writing numbers"). */
#ifndef NUTATE_NUMTEXT_H
#define NUTATE_NUMTEXT_H

#include <stddef.h>

/* The n numbers v as the cells of a CSV row at p, separated by commas,
 * without a NUL: past them.  Each as nutate_format_shortest writes it,
 * except that -0 is 0 and a NaN an empty cell (a result file holds no
 * NaN).  p needs 48 bytes of room a number: for writers that check
 * their room once for many numbers (a trajectory row). */
char *nt_write_cells(char *p, const double *v, size_t n);

#endif
