/* call_scope.h - what the library's calls run in, whatever the program
 * set: the C locale and rounding to nearest.
 *
 * strtod, sscanf and printf read and write the decimal point of the
 * thread's locale: in a program that called setlocale(LC_ALL, "") under a
 * German or French locale (as Python's locale.setlocale and most
 * graphical programs do) every config's "1.5 s" would be refused and every
 * file written with decimal commas.  And a flight is the same to the last
 * bit only in the rounding it was computed in: a program that rounds
 * upward (fesetround) would fly another trajectory.  So each entry point
 * that reads or writes numbers as text, flies, or runs plugins (which may
 * do either) opens a scope on its first line:
 *
 *     NT_CALL_SCOPE;
 *
 * which switches its thread alone to the C locale (uselocale, POSIX 2008:
 * nothing global changes, other threads keep theirs) and to rounding to
 * nearest, and back on every return.  Scopes nest.  A call back into the
 * program (its log function, its observer) runs in the program's own
 * locale and rounding again, between nt_callers_scope_enter and
 * nt_callers_scope_leave. */
#ifndef NUTATE_CALL_SCOPE_H
#define NUTATE_CALL_SCOPE_H

#include <locale.h>

typedef struct nt_call_scope {
	locale_t c;     /* the C locale, (locale_t)0 when none could be made */
	locale_t saved; /* the thread's locale before */
	int rounding;   /* the rounding before (fegetround) */
	int outermost;  /* this scope holds the caller's locale and rounding */
} nt_call_scope;

nt_call_scope nt_call_scope_enter(void);
void nt_call_scope_leave(nt_call_scope *scope);

/* The scope of the rest of the block, left on every way out of it. */
#define NT_CALL_SCOPE                                                          \
	nt_call_scope nt_call_scope_                                           \
		__attribute__((cleanup(nt_call_scope_leave), unused)) =        \
			nt_call_scope_enter()

/* Around a callback: the locale and rounding of the program that called
 * the library (unchanged outside a scope); leave returns to the
 * library's. */
typedef struct nt_callers_scope {
	locale_t before;
	int rounding;
} nt_callers_scope;

nt_callers_scope nt_callers_scope_enter(void);
void nt_callers_scope_leave(const nt_callers_scope *s);

#endif
