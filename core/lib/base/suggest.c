/* suggest.c - the nearest name to a mistyped one, and the words that
 * suggest it (suggest.h). */
#include <stdio.h>
#include <string.h>

#include "suggest.h"

/* Edit distance, case-insensitive, on short words: an insertion, a
 * deletion, a substitution or a swap of two adjacent letters is one edit
 * ('cpl' is one from 'clp', two from 'cd'; optimal string alignment). */
static size_t distance(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b);
	if (la > 63 || lb > 63)
		return 64;
	size_t rows[3][64];
	size_t *two = rows[0], *one = rows[1], *cur = rows[2];
	for (size_t j = 0; j <= lb; j++)
		one[j] = two[j] = j;
	for (size_t i = 1; i <= la; i++) {
		cur[0] = i;
		for (size_t j = 1; j <= lb; j++) {
			int ai = a[i - 1] | 32, bj = b[j - 1] | 32;
			size_t best = one[j - 1] + (ai != bj);
			if (one[j] + 1 < best)
				best = one[j] + 1;
			if (cur[j - 1] + 1 < best)
				best = cur[j - 1] + 1;
			if (i > 1 && j > 1 && ai == (b[j - 2] | 32) &&
			    (a[i - 2] | 32) == bj && two[j - 2] + 1 < best)
				best = two[j - 2] + 1;
			cur[j] = best;
		}
		size_t *t = two;
		two = one;
		one = cur;
		cur = t;
	}
	return one[lb];
}

const char *nt_suggest(const char *word, const char *const *candidates,
		       size_t n)
{
	const char *best = NULL;
	size_t best_d = strlen(word) / 3 + 2;
	for (size_t i = 0; i < n; i++) {
		size_t d = distance(word, candidates[i]);
		if (d < best_d || (strstr(candidates[i], word) && !best)) {
			best = candidates[i];
			best_d = d;
		}
	}
	return best;
}

const char *nt_did_you_mean_at(char *buf, size_t len, const char *sep,
			       char quote, const char *near,
			       const char *where)
{
	if (!buf || !len)
		return "";
	buf[0] = '\0';
	if (!near)
		return buf;
	if (!sep)
		sep = "";
	size_t n = strlen(sep);
	int aside = n > 0 && sep[n - 1] == '(';
	snprintf(buf, len, "%sdid you mean %c%s%c%s%s%s?%s", sep, quote, near,
		 quote == '[' ? ']' : quote, where ? " (" : "",
		 where ? where : "", where ? ")" : "", aside ? ")" : "");
	return buf;
}

const char *nt_did_you_mean(char *buf, size_t len, const char *sep,
			    char quote, const char *near)
{
	return nt_did_you_mean_at(buf, len, sep, quote, near, NULL);
}
