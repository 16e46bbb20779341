/* numtext.h - the library's own number writer (numtext.c), beside the
 * public ones of nutate.h ("writing numbers"). */
#ifndef NUTATE_NUMTEXT_H
#define NUTATE_NUMTEXT_H

/* x finite as nutate_format_shortest writes it, at s with 48 bytes of
 * room, without a NUL: the length.  For writers that check their room
 * once for many numbers (a trajectory row). */
int nt_write_shortest(char *s, double x);

#endif
