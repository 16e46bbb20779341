/* apps.h - what the applications (batch, mc, study, regress) offer the
 * program as a whole. */
#ifndef NUTATE_APPS_H
#define NUTATE_APPS_H

#include "nutate/nutate.h"

/* How an application's run ends (nt_mc_run, nt_study_run, nt_regress_run,
 * nt_sensitivity_run): the program's exit status is 0 for the first, 1
 * for a run that flew (FAILED, UNWRITTEN) and 2 for one refused before
 * anything flew, so that a script tells a bad input from a bad outcome. */
enum {
	NT_APP_OK = 0,	     /* everything flew and was written */
	NT_APP_FAILED = 1,   /* it flew, and a run failed, a check did not
				pass or it was stopped: said on its log */
	NT_APP_REFUSED = 2,  /* err says why: nothing was flown */
	NT_APP_UNWRITTEN = 3 /* err says why: it flew, but its results
				could not all be written */
};

/* Declare the sections the applications read in a config to ctx (see
 * nutate_context_declare): models built from ctx accept them and
 * `nutate describe` lists them. */
int nt_apps_declare(nutate_context *ctx, nutate_error *err);

/* The files and sections the applications read, for `nutate describe`
 * and the configuration reference: one format each. */
typedef struct nt_app_format {
	const char *name;  /* "dispersion", "study", ... */
	const char *doc;   /* one line */
	const nutate_section_info *sections; /* ended by a NULL name */
} nt_app_format;

/* Every format, ended by an entry whose name is NULL. */
const nt_app_format *nt_apps_formats(void);

#endif
