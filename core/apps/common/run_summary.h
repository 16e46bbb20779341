/* run_summary.h - a run's summary.ini read back as nutate writes it,
 * "[section]" and "key = value" lines (run_summary.c), for the plot's
 * title and the viewer.  Not through nutate_doc_read, which reads
 * configs: a failed run's message can be longer than a config line may
 * be. */
#ifndef NUTATE_RUN_SUMMARY_H
#define NUTATE_RUN_SUMMARY_H

#include <stddef.h>

#include "nutate/nutate.h"

typedef struct nt_run_summary {
	char *text; /* the whole file */
	char path[1200];
} nt_run_summary;

/* DIR/summary.ini: 0, or -1 with err (nothing to free then). */
int nt_run_summary_read(nt_run_summary *s, const char *dir,
			nutate_error *err);
void nt_run_summary_free(nt_run_summary *s);

/* The value of the first section.key into buf (to the end of its line),
 * or NULL. */
const char *nt_run_summary_value(const nt_run_summary *s,
				 const char *section, const char *key,
				 char *buf, size_t len);

/* The i-th number of section.key ("8 63.9 64.1 slug*ft^2"), or NAN. */
double nt_run_summary_number(const nt_run_summary *s, const char *section,
			     const char *key, int i);

#endif
