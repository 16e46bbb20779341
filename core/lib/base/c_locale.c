/* c_locale.c - see c_locale.h. */
#include "c_locale.h"
#include "nutate/nutate.h"

/* The locale the thread had when it entered the library's outermost
 * scope, (locale_t)0 outside one: what a callback runs in.  Per thread,
 * like the locale it remembers, so no two threads ever share it. */
static _Thread_local locale_t callers;

nt_c_locale nt_c_locale_enter(void)
{
	nt_c_locale s = { newlocale(LC_ALL_MASK, "C", (locale_t)0),
			  (locale_t)0, 0 };
	if (!s.c) /* out of memory: the numbers read as the caller's would */
		return s;
	s.saved = uselocale(s.c);
	if (!callers) {
		callers = s.saved;
		s.outermost = 1;
	}
	return s;
}

void nt_c_locale_leave(nt_c_locale *s)
{
	if (!s->c)
		return;
	uselocale(s->saved);
	freelocale(s->c);
	if (s->outermost)
		callers = (locale_t)0;
}

locale_t nt_callers_locale_enter(void)
{
	return callers ? uselocale(callers) : (locale_t)0;
}

void nt_callers_locale_leave(locale_t before)
{
	if (before)
		uselocale(before);
}

NUTATE_API int nutate_in_c_locale(int (*fn)(void *arg), void *arg)
{
	NT_IN_C_LOCALE;
	return fn(arg);
}
