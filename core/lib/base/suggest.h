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

/* The "did you mean" of a message about an unknown name, for a "%s"
 * after the name: "" when near is NULL (no name was close), else sep,
 * "did you mean ", near set off by quote and "?".  quote '[' sets a
 * section off as [near], any other character c as cnearc; a sep that
 * ends in '(' is closed after the '?'.  Into buf (len bytes, cut when
 * full), which is returned ("" for a NULL buf or len 0):
 *   nt_did_you_mean(b, n, "; ", '\'', "step")   "; did you mean 'step'?"
 *   nt_did_you_mean(b, n, "; ", '[', "policy")  "; did you mean [policy]?"
 *   nt_did_you_mean(b, n, " (", '\'', "km")     " (did you mean 'km'?)" */
const char *nt_did_you_mean(char *buf, size_t len, const char *sep,
			    char quote, const char *near);
/* The same, with where near is ("file:line") after it when where is
 * not NULL: "; did you mean [atmosphere.bse] (file.ini:47)?". */
const char *nt_did_you_mean_at(char *buf, size_t len, const char *sep,
			       char quote, const char *near,
			       const char *where);

#endif
