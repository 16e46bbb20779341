/* suggest.h - the nearest name to a mistyped one, for the "did you
 * mean" of a message about an unknown name. */
#ifndef NUTATE_SUGGEST_H
#define NUTATE_SUGGEST_H

#include <stddef.h>

/* The nearest of candidates[0..n) to word, or NULL when none is close
 * (case-insensitive edit distance under a third of word's length, or a
 * candidate that holds word). */
const char *nt_suggest(const char *word, const char *const *candidates,
		       size_t n);

#endif
