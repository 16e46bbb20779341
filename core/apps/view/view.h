/* view.h - the replay of runs in a browser (`nutate view DIR [DIR2]`,
 * `nutate run --view`): one self-contained HTML file that draws the body
 * in 3-D from the trajectory's quaternions, the trace of its nose, the
 * trajectory and the ground track, with a time line (docs/viewer.md). */
#ifndef NUTATE_VIEW_H
#define NUTATE_VIEW_H

#include <stddef.h>
#include <stdio.h>

#include "nutate/nutate.h"

/* The trajectory columns the viewer reads, found by name in the header
 * (the default columns have them all). */
extern const char *const nt_view_columns[];

/* Write the page for the runs in dirs[0..n) (1 or 2; each holding
 * trajectory.csv, or the partial file a failed run kept, and
 * summary.ini) to out_path.  0; -1 with err naming the file, the row or
 * the column that is wrong when a run cannot be shown (an input that is
 * not what the viewer reads); -2 with err when the page cannot be
 * written.  Nothing is left at out_path on either. */
int nt_view_write(const char *const *dirs, size_t n, const char *out_path,
		  nutate_error *err);

/* One run's data as a JavaScript object literal (JSON), written to f:
 * its columns, vehicle, events and impact.  0, or -1 with err. */
int nt_view_run_json(FILE *f, const char *dir, nutate_error *err);

#endif
