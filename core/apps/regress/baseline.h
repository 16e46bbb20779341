/* baseline.h - a combination's baseline file: written from a run, read
 * back, and compared with a run quantity by quantity (baseline.c); the
 * verdicts are what the table shows (report.c).  Internal to
 * core/apps/regress; the format is in docs/regression.md. */
#ifndef NUTATE_REGRESS_BASELINE_H
#define NUTATE_REGRESS_BASELINE_H

#include <stddef.h>

#include "batch.h"
#include "manifest.h"
#include "regress.h"

/* One compared quantity, or a structural difference. */
typedef struct rg_dev {
	char name[112]; /* "impact.position", "event.turbulence.time" */
	int q;          /* quantity, or -1 for a structural difference */
	int vector;     /* d is a distance or an angle (>= 0) */
	double d;       /* SI */
	double allowed; /* SI */
	double ratio;   /* |d| / allowed; inf when beyond a zero tolerance */
	char text[200]; /* q < 0: what differs */
} rg_dev;

/* How a combination compares with its baseline. */
typedef struct rg_verdict {
	nt_regress_status status;
	int expected;      /* unstable as the baseline */
	int has_baseline;
	char detail[220];  /* the table's cell when there is no worst */
	rg_dev *devs;
	size_t n_devs, worst; /* worst: index, or SIZE_MAX */
	char *message;     /* error or unstable: the full message */
	int written;
} rg_verdict;

/* Compare record r of combination c with the baseline at bpath. */
void rg_evaluate(const rg_manifest *m, const rg_combo *c,
		 const nt_batch_record *r, const char *bpath, rg_verdict *v);
void rg_verdict_free(rg_verdict *v);
/* Beyond its tolerance (a structural difference always is). */
int rg_beyond(const rg_dev *d);

/* Write r's baseline at path (through a temporary file); `manifest` is
 * named in its heading.  0, or -1 with err. */
int rg_write_baseline(const char *path, const char *name,
		      const char *manifest, const nt_batch_record *r,
		      nutate_error *err);
/* Read and validate the baseline at path; 0, or NT_EINVAL with err
 * naming the file and line. */
int rg_check_baseline(const char *path, nutate_error *err);

/* 1 when no baseline stands at path (it does not exist), without opening
 * it: one that cannot be reached (a file in the directory's place, a
 * directory without permission) or is no regular file is there, and
 * fails as it is read. */
int rg_baseline_missing(const char *path);

#endif
