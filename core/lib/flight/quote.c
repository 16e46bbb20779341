/* quote.c - one writer per text format of the result files, so that a
 * name or a message (a config path with a newline, a formulation called
 * "a,b", a plugin's message with a quote) stays one value, one cell or
 * one string (nutate.h, "Writing text into files"). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "nutate/nutate.h"
#include "quote.h"

typedef struct out {
	char *buf;
	size_t cap, n; /* n: the length of everything written so far */
} out;

static void put(out *o, char c)
{
	if (o->cap && o->n < o->cap - 1)
		o->buf[o->n] = c;
	o->n++;
}

static void puts_(out *o, const char *s)
{
	while (*s)
		put(o, *s++);
}

static int finish(out *o)
{
	if (o->cap)
		o->buf[o->n < o->cap ? o->n : o->cap - 1] = '\0';
	return o->n > (size_t)2147483647 ? -1 : (int)o->n;
}

static void raw(out *o, const char *s, size_t len)
{
	for (size_t i = 0; i < len; i++)
		put(o, s[i]);
}

static int is_blank(char c)
{
	return c == ' ' || c == '\t';
}

static int is_control(unsigned char c)
{
	return c < 0x20 || c == 0x7F;
}

/* ---- INI values, as inih reads them back -------------------------- */

/* Whether inih would give the value back as written after "key = ": no
 * control character (a newline ends the line), no blank at either end
 * (trimmed), no ';' or '#' at the start or after a blank (a comment),
 * and no '"' first (a quoted value). */
static int ini_plain(const char *s, size_t len)
{
	if (len == 0)
		return 1;
	if (is_blank(s[0]) || is_blank(s[len - 1]) || s[0] == '"')
		return 0;
	for (size_t i = 0; i < len; i++) {
		unsigned char c = (unsigned char)s[i];
		if (is_control(c))
			return 0;
		if ((c == ';' || c == '#') && (i == 0 || is_blank(s[i - 1])))
			return 0;
	}
	return 1;
}

NUTATE_API int nutate_quote_ini(char *buf, size_t cap, const char *s,
				size_t len)
{
	out o = { buf, cap, 0 };
	if (ini_plain(s, len)) {
		raw(&o, s, len);
		return finish(&o);
	}
	put(&o, '"');
	for (size_t i = 0; i < len; i++) {
		unsigned char c = (unsigned char)s[i];
		char esc[8];
		switch (c) {
		case '"': puts_(&o, "\\\""); break;
		case '\\': puts_(&o, "\\\\"); break;
		case '\n': puts_(&o, "\\n"); break;
		case '\r': puts_(&o, "\\r"); break;
		case '\t': puts_(&o, "\\t"); break;
		default:
			/* inih ends a value at " ;" even inside quotes */
			if (is_control(c) || c == ';' || c == '#') {
				snprintf(esc, sizeof esc, "\\x%02X", c);
				puts_(&o, esc);
			} else {
				put(&o, (char)c);
			}
		}
	}
	put(&o, '"');
	return finish(&o);
}

/* ---- CSV cells (RFC 4180) ------------------------------------------- */

NUTATE_API int nutate_quote_csv(char *buf, size_t cap, const char *s,
				size_t len)
{
	out o = { buf, cap, 0 };
	if (memchr(s, '\0', len)) {
		finish(&o);
		return -1; /* no CSV reader keeps a NUL */
	}
	int plain = len == 0 || (!is_blank(s[0]) && !is_blank(s[len - 1]));
	for (size_t i = 0; plain && i < len; i++)
		plain = !strchr(",\"\r\n", s[i]);
	if (plain) {
		raw(&o, s, len);
		return finish(&o);
	}
	put(&o, '"');
	for (size_t i = 0; i < len; i++) {
		if (s[i] == '"')
			put(&o, '"');
		put(&o, s[i]);
	}
	put(&o, '"');
	return finish(&o);
}

/* ---- gnuplot strings ------------------------------------------------ */

NUTATE_API int nutate_quote_gnuplot(char *buf, size_t cap, const char *s,
				    size_t len)
{
	out o = { buf, cap, 0 };
	if (memchr(s, '\0', len)) {
		finish(&o);
		return -1; /* gnuplot's strings end at a NUL */
	}
	/* Double quotes: the only strings with escapes.  gnuplot replaces
	 * `command` by its output even inside them, so a backquote is
	 * written as an octal escape, as is every control character. */
	put(&o, '"');
	for (size_t i = 0; i < len; i++) {
		unsigned char c = (unsigned char)s[i];
		char esc[8];
		if (c == '"' || c == '\\') {
			put(&o, '\\');
			put(&o, (char)c);
		} else if (c == '\n') {
			puts_(&o, "\\n");
		} else if (c == '\t') {
			puts_(&o, "\\t");
		} else if (c == '`' || is_control(c)) {
			snprintf(esc, sizeof esc, "\\%03o", c);
			puts_(&o, esc);
		} else {
			put(&o, (char)c);
		}
	}
	put(&o, '"');
	return finish(&o);
}

void nt_ini_line(FILE *f, const char *key, const char *text)
{
	char local[1024];
	size_t len = strlen(text);
	int n = nutate_quote_ini(local, sizeof local, text, len);
	char *v = local;
	if (n >= (int)sizeof local && (v = malloc((size_t)n + 1)))
		nutate_quote_ini(v, (size_t)n + 1, text, len);
	fprintf(f, "%s = %s\n", key, v ? v : "\"(out of memory)\"");
	if (v != local)
		free(v);
}
