/* call_scope.c - see call_scope.h. */
#include <fenv.h>

#include "call_scope.h"
#include "nutate/nutate.h"

/* What the thread ran in when it entered the library's outermost scope
 * (in_scope 0 outside one): what a callback runs in.  Per thread, like
 * the locale and the rounding it remembers, so no two threads ever share
 * it. */
static _Thread_local struct {
	int in_scope;
	locale_t locale;
	int rounding;
} callers;

nt_call_scope nt_call_scope_enter(void)
{
	nt_call_scope s = { newlocale(LC_ALL_MASK, "C", (locale_t)0),
			    (locale_t)0, fegetround(), 0 };
	if (s.c) /* else out of memory: numbers as the caller's locale has them */
		s.saved = uselocale(s.c);
	if (s.rounding != FE_TONEAREST)
		fesetround(FE_TONEAREST);
	if (!callers.in_scope) {
		callers.in_scope = 1;
		callers.locale = s.c ? s.saved : (locale_t)0;
		callers.rounding = s.rounding;
		s.outermost = 1;
	}
	return s;
}

void nt_call_scope_leave(nt_call_scope *s)
{
	if (s->c) {
		uselocale(s->saved);
		freelocale(s->c);
	}
	if (s->rounding != FE_TONEAREST)
		fesetround(s->rounding);
	if (s->outermost)
		callers.in_scope = 0;
}

nt_callers_scope nt_callers_scope_enter(void)
{
	nt_callers_scope s = { (locale_t)0, fegetround() };
	if (!callers.in_scope)
		return s;
	if (callers.locale)
		s.before = uselocale(callers.locale);
	if (callers.rounding != s.rounding)
		fesetround(callers.rounding);
	return s;
}

void nt_callers_scope_leave(const nt_callers_scope *s)
{
	if (s->before)
		uselocale(s->before);
	if (fegetround() != s->rounding)
		fesetround(s->rounding);
}

NUTATE_API int nutate_in_library_scope(int (*fn)(void *arg), void *arg)
{
	NT_CALL_SCOPE;
	return fn(arg);
}
