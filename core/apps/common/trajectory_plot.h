/* trajectory_plot.h - the quick look of a run (trajectory_plot.c). */
#ifndef NUTATE_TRAJECTORY_PLOT_H
#define NUTATE_TRAJECTORY_PLOT_H

#include <stdio.h>

#include "nutate/nutate.h"

/* DIR/trajectory.gp for the default columns of DIR/trajectory.csv, and,
 * when gnuplot is found, DIR/trajectory.png and DIR/trajectory.svg:
 * altitude against downrange and time, speed and Mach, dynamic
 * pressure, angle of attack, body rates.  config titles it; imperial:
 * the file's units.  A note on log when gnuplot is missing; -1 with err
 * when trajectory.csv lacks the default columns, a file cannot be
 * written or gnuplot fails. */
int nt_trajectory_plot(const char *dir, const char *config, int imperial,
		       FILE *log, nutate_error *err);

#endif
