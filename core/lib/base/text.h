/* text.h - copying text into fixed buffers. */
#ifndef NUTATE_TEXT_H
#define NUTATE_TEXT_H

#include <stddef.h>
#include <string.h>

/* src into dst (cap > 0 bytes), cut to fit, always NUL-terminated: what
 * snprintf(dst, cap, "%s", src) does, without printf's cost (a flight
 * names every event it records). */
static inline void nt_text_copy(char *dst, size_t cap, const char *src)
{
	size_t n = strnlen(src, cap - 1);
	memcpy(dst, src, n);
	dst[n] = '\0';
}

#endif
