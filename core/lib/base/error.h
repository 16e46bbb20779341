/* error.h - the core's error convention: functions return an int status
 * (0 ok, positive recoverable, negative fatal) and fill a caller-owned
 * nt_err; callers add context on the way up with nt_err_wrap.
 *
 * A message longer than its buffer loses its middle, never its end: the
 * text is cut to "head ... tail", keeping where (the file, line and
 * section at the start) and why (the cause, which wrapping keeps last).
 * Cuts fall between UTF-8 characters. */
#ifndef NUTATE_ERROR_H
#define NUTATE_ERROR_H

#include <stdarg.h>
#include <stddef.h>

#include "nutate/plugin.h"

/* Replace err->msg with the formatted text. Returns NT_EINVAL for use in
 * `return nt_err_set(...)`. */
int nt_err_set(nt_err *err, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* Prefix err->msg with the formatted context and ": ". */
void nt_err_wrap(nt_err *err, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* After a plugin's function `call` (NULL when the caller's context names
 * it) returned rc != 0: err->msg as the plugin left it (cut to its
 * buffer), or, when it left none, one that says so: "create() failed
 * with status -4 (NT_EFAIL) and no message (the plugin did not fill
 * err->msg)".  Callers then wrap it with who failed, as for any. */
void nt_err_no_message(nt_err *err, const char *call, int rc);

/* snprintf into buf (len > 0 bytes), cutting the middle of a text that
 * does not fit (see above) instead of its end. */
void nt_msg_format(char *buf, size_t len, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
void nt_msg_vformat(char *buf, size_t len, const char *fmt, va_list ap)
	__attribute__((format(printf, 3, 0)));

/* What is kept of a message cut in the middle: at most this many bytes
 * of its start (the rest of the buffer holds " ... " and its end). */
#define NT_MSG_HEAD 160

#endif
