/* view_summary.h - a run's summary.ini as the viewer reads it
 * (view_summary.c). */
#ifndef NUTATE_VIEW_SUMMARY_H
#define NUTATE_VIEW_SUMMARY_H

#include <stdio.h>

#include "nutate/nutate.h"
#include "run_summary.h"

/* DIR/summary.ini, checked for the [vehicle] the page draws: 0, or -1
 * with err (nothing to free then; else nt_run_summary_free). */
int view_summary_read(nt_run_summary *s, const char *dir, nutate_error *err);

/* Its config, status, -s overrides, vehicle, impact and events as the
 * members of the run's JSON object (without the braces). */
void view_summary_json(FILE *f, const nt_run_summary *s);

/* s as a JSON string, safe inside <script> too. */
void view_json_string(FILE *f, const char *s);

#endif
