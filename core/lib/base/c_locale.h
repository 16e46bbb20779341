/* c_locale.h - the library reads and writes numbers in the C locale,
 * whatever locale the program chose.  strtod, sscanf and printf read and
 * write the decimal point of the thread's locale: in a program that called
 * setlocale(LC_ALL, "") under a German or French locale (as Python's
 * locale.setlocale and most graphical programs do) every config's "1.5 s"
 * would be refused and every file written with decimal commas.  So each
 * entry point that reads or writes numbers as text, or runs plugins (which
 * may), opens a scope on its first line:
 *
 *     NT_IN_C_LOCALE;
 *
 * which switches its thread alone to the C locale (uselocale, POSIX 2008:
 * nothing global changes, other threads keep theirs) and back on every
 * return.  Scopes nest.  A call back into the program (its log function,
 * its observer) runs in the program's own locale again, between
 * nt_callers_locale_enter and nt_callers_locale_leave. */
#ifndef NUTATE_C_LOCALE_H
#define NUTATE_C_LOCALE_H

#include <locale.h>

typedef struct nt_c_locale {
	locale_t c;     /* the C locale, (locale_t)0 when none could be made */
	locale_t saved; /* the thread's locale before */
	int outermost;  /* this scope holds the caller's locale */
} nt_c_locale;

nt_c_locale nt_c_locale_enter(void);
void nt_c_locale_leave(nt_c_locale *scope);

/* The scope of the rest of the block, left on every way out of it. */
#define NT_IN_C_LOCALE                                                         \
	nt_c_locale nt_c_locale_scope_                                         \
		__attribute__((cleanup(nt_c_locale_leave), unused)) =          \
			nt_c_locale_enter()

/* Around a callback: the locale of the program that called the library
 * (unchanged outside a scope); leave returns to the one before. */
locale_t nt_callers_locale_enter(void);
void nt_callers_locale_leave(locale_t before);

#endif
