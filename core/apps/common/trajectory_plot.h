/* trajectory_plot.h - the quick look of a run (trajectory_plot.c). */
#ifndef NUTATE_TRAJECTORY_PLOT_H
#define NUTATE_TRAJECTORY_PLOT_H

#include <stdio.h>

#include "nutate/nutate.h"

/* DIR/trajectory.gp for DIR/trajectory.csv and, when gnuplot is found,
 * DIR/trajectory.png and DIR/trajectory.svg: altitude against downrange
 * and time, speed and Mach, dynamic pressure and g-load, angle of attack,
 * body rates.  The columns are found by name (Mach and g-load drawn when
 * the file has them); title heads the picture.  A note on log when
 * gnuplot is missing; -1 with err when the file lacks a needed column, a
 * file cannot be read or written, or gnuplot fails. */
int nt_trajectory_plot(const char *dir, const char *title, FILE *log,
		       nutate_error *err);

/* What nt_trajectory_plot writes in DIR (the script, the pictures,
 * gnuplot's messages), removed: another flight's once new results are
 * there. */
void nt_trajectory_plot_remove(const char *dir);

#endif
