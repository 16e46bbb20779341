/* outcome.h - how one run of an application ended: the vocabulary that
 * study tables, regression results and mc.csv rows share. */
#ifndef NUTATE_OUTCOME_H
#define NUTATE_OUTCOME_H

#include "nutate/nutate.h"

typedef enum nt_outcome {
	NT_OUTCOME_OK = 0,      /* completed at the stop altitude */
	NT_OUTCOME_UNSTABLE,    /* stopped: the integration diverged */
	NT_OUTCOME_FAILED,      /* a fatal plugin status, max_time, a file,
				   a dead worker */
	NT_OUTCOME_ERROR,       /* the model could not be built (e.g. a
				   value out of its range) */
	NT_OUTCOME_NO_IMPACT,   /* completed (end_time) above the ground */
	NT_OUTCOME_INTERRUPTED, /* stopped, or never started */
	NT_OUTCOMES
} nt_outcome;

/* "ok", "unstable", "failed", "error", "no-impact", "interrupted";
 * "unknown" for anything else. */
const char *nt_outcome_name(int outcome);

/* "NAME: message" of a run that did not complete, into buf: message
 * alone when it begins with the name already (a flight's message says
 * "failed: ..." itself), so that no line reads "failed: failed: ...". */
void nt_outcome_text(const char *name, const char *message, char *buf,
		     size_t len);

/* The outcome of a flight (built: the model was built and flown). */
nt_outcome nt_outcome_of_flight(const nutate_flight *f);

#endif
