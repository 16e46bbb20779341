/* numbers.c - the applications' numbers by the library's reader. */
#include "numbers.h"

int nt_app_number(const char *text, double *out, nutate_error *err)
{
	return nutate_quantity_parse(text, "", out, 1, NULL, err) ? -1 : 0;
}

int nt_app_is_unit_word(const char *word)
{
	double x, f;
	if (nt_app_number(word, &x, NULL) == 0)
		return 0;
	int numeric = (*word >= '0' && *word <= '9') || *word == '+' ||
		      *word == '-' || *word == '.';
	return !numeric || nutate_unit_factor(word, &f, NULL) == 0;
}
