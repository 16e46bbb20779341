/* quote.h - the library's own use of its text writers (quote.c). */
#ifndef NUTATE_QUOTE_H
#define NUTATE_QUOTE_H

#include <stdio.h>

/* "key = value\n" with text as one INI value (nutate_quote_ini): what the
 * result files' sections hold. */
void nt_ini_line(FILE *f, const char *key, const char *text);

#endif
