/* error.c - formatting of caller-owned error messages (see error.h). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

#define CUT " ... "

static int continuation(unsigned char c)
{
	return (c & 0xC0) == 0x80;
}

/* text (n bytes) into buf (len > 0 bytes): whole when it fits, else its
 * first bytes, CUT and its last bytes. */
static void fit(char *buf, size_t len, const char *text, size_t n)
{
	size_t cap = len - 1;
	if (n <= cap) {
		memmove(buf, text, n);
		buf[n] = '\0';
		return;
	}
	size_t cut = strlen(CUT);
	if (cap <= cut + 2) { /* no room for both ends: keep the end */
		memmove(buf, text + n - cap, cap);
		buf[cap] = '\0';
		return;
	}
	size_t head = cap / 3 < NT_MSG_HEAD ? cap / 3 : NT_MSG_HEAD;
	size_t tail = cap - cut - head;
	while (head > 0 && continuation((unsigned char)text[head]))
		head--;
	size_t from = n - tail;
	while (from < n && continuation((unsigned char)text[from]))
		from++;
	/* text may overlap buf (wrap): the tail first, it moves right. */
	memmove(buf + head + cut, text + from, n - from);
	memmove(buf, text, head);
	memcpy(buf + head, CUT, cut);
	buf[head + cut + (n - from)] = '\0';
}

void nt_msg_vformat(char *buf, size_t len, const char *fmt, va_list ap)
{
	char local[2048];
	va_list again;
	va_copy(again, ap);
	int n = vsnprintf(local, sizeof local, fmt, ap);
	if (n < 0) {
		snprintf(buf, len, "(unprintable message)");
	} else if ((size_t)n < sizeof local) {
		fit(buf, len, local, (size_t)n);
	} else {
		char *big = malloc((size_t)n + 1);
		if (big) {
			vsnprintf(big, (size_t)n + 1, fmt, again);
			fit(buf, len, big, (size_t)n);
			free(big);
		} else {
			fit(buf, len, local, sizeof local - 1);
		}
	}
	va_end(again);
}

void nt_msg_format(char *buf, size_t len, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	nt_msg_vformat(buf, len, fmt, ap);
	va_end(ap);
}

int nt_err_set(nt_err *err, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	nt_msg_vformat(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
	return NT_EINVAL;
}

void nt_err_wrap(nt_err *err, const char *fmt, ...)
{
	char prefix[2048];
	va_list ap;
	va_start(ap, fmt);
	nt_msg_vformat(prefix, sizeof prefix, fmt, ap);
	va_end(ap);
	char old[sizeof err->msg];
	memcpy(old, err->msg, sizeof old);
	old[sizeof old - 1] = '\0';
	nt_msg_format(err->msg, sizeof err->msg, "%s: %s", prefix, old);
}

/* The name of a plugin status (NT_EFAIL). */
static const char *status_name(int rc)
{
	switch (rc) {
	case NT_RETRY: return "NT_RETRY";
	case NT_REENTER: return "NT_REENTER";
	case NT_EINVAL: return "NT_EINVAL";
	case NT_ENOMEM: return "NT_ENOMEM";
	case NT_ERANGE: return "NT_ERANGE";
	case NT_EFAIL: return "NT_EFAIL";
	case NT_ESINGULAR: return "NT_ESINGULAR";
	}
	return "an unknown status";
}

void nt_err_no_message(nt_err *err, const char *call, int rc)
{
	err->msg[sizeof err->msg - 1] = '\0'; /* whatever the plugin did */
	if (err->msg[0])
		return;
	nt_err_set(err, "%s%sfailed with status %d (%s) and no message (the "
		   "plugin did not fill err->msg)", call ? call : "",
		   call ? "() " : "", rc, status_name(rc));
}
