/* trajectory_plot.c - the quick look of a run (`nutate run --plot`): a
 * gnuplot script beside trajectory.csv that draws altitude against
 * downrange and against time, speed and Mach, dynamic pressure, angle of
 * attack and the body rates, as trajectory.png and trajectory.svg when
 * gnuplot is found.  The columns are those of the default layout, by
 * number (trajectory.csv's header names them: output.c). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps.h"
#include "gnuplot.h"
#include "strlist.h"
#include "trajectory_plot.h"

/* The columns of trajectory.csv's default layout used here. */
enum { C_TIME = 1, C_ALT = 2, C_DOWN = 5, C_SPEED = 6, C_ALPHA = 8,
       C_QBAR = 9, C_MACH = 10, C_W1 = 21, C_W2 = 22, C_W3 = 23 };

/* Whether DIR/trajectory.csv's header names the columns used here at
 * their places: 0, or -1 with err (another [output] columns choice). */
static int check_header(const char *dir, nutate_error *err)
{
	static const struct { int col; const char *name; } used[] = {
		{ C_TIME, "time [" }, { C_ALT, "altitude [" },
		{ C_DOWN, "downrange [" }, { C_SPEED, "speed [" },
		{ C_ALPHA, "angle_of_attack [" }, { C_QBAR, "dynamic_pressure [" },
		{ C_MACH, "mach [" }, { C_W1, "omega1 [" }, { C_W2, "omega2 [" },
		{ C_W3, "omega3 [" },
	};
	char *path = xprintf("%s/trajectory.csv", dir);
	FILE *f = fopen(path, "r");
	char head[1024] = "";
	if (!f || !fgets(head, sizeof head, f))
		head[0] = '\0';
	if (f)
		fclose(f);
	int ok = head[0] != '\0';
	for (size_t i = 0; ok && i < sizeof used / sizeof *used; i++) {
		const char *p = head;
		for (int c = 1; p && c < used[i].col; c++)
			if ((p = strchr(p, ',')))
				p++;
		ok = p && strncmp(p, used[i].name, strlen(used[i].name)) == 0;
	}
	if (!ok)
		nutate_error_set(err, "%s does not have the default columns "
				 "([output] columns is nesc or a choice): no "
				 "picture", path);
	free(path);
	return ok ? 0 : -1;
}

static void panel(FILE *f, const char *title, const char *x, const char *y)
{
	fputs("set title ", f);
	nt_gnuplot_str(f, title);
	fputs("\nset xlabel ", f);
	nt_gnuplot_str(f, x);
	fputs("\nset ylabel ", f);
	nt_gnuplot_str(f, y);
	fputc('\n', f);
}

static void write_script(FILE *f, const char *config, int imperial)
{
	const char *l = imperial ? "ft" : "m", *q = imperial ? "lbf/ft^2"
							    : "Pa";
	char len[32], down[32], spd[32], qbar[32];
	snprintf(len, sizeof len, "altitude (1000 %s)", l);
	snprintf(down, sizeof down, "downrange (1000 %s)", l);
	snprintf(spd, sizeof spd, "speed (%s/s)", l);
	snprintf(qbar, sizeof qbar, "dynamic pressure (%s)", q);
	fputs("# nutate run --plot: a quick look at trajectory.csv; run "
	      "gnuplot -e \"fmt='png'\" trajectory.gp\n"
	      "if (!exists(\"fmt\")) fmt = 'png'\n"
	      "if (fmt eq 'svg') set terminal svg size 1500,1000 dynamic "
	      "font 'Sans,12'; else set terminal pngcairo size 1500,1000 "
	      "font 'Sans,11'\n"
	      "set output 'trajectory.'.fmt\n"
	      "set datafile separator ','\nset key top right noenhanced\n"
	      "set grid\nset format y '%g'\n", f);
	fputs("set multiplot layout 2,3 title ", f);
	nt_gnuplot_strf(f, "%s", config);
	fputs(" noenhanced\n", f);
	panel(f, "altitude against downrange", down, len);
	fprintf(f, "set yrange [0:*]\n"
		"plot 'trajectory.csv' every ::1 using ($%d/1000):($%d/1000) "
		"with lines lw 2 notitle\n", C_DOWN, C_ALT);
	panel(f, "altitude against time", "time (s)", len);
	fprintf(f, "plot 'trajectory.csv' every ::1 using %d:($%d/1000) "
		"with lines lw 2 notitle\nset yrange [*:*]\n", C_TIME, C_ALT);
	/* Mach only where the atmosphere gives a speed of sound: a Mach of
	 * 0 from one without it is no value, and is not drawn as one */
	panel(f, "speed and Mach", "time (s)", spd);
	fprintf(f, "stats 'trajectory.csv' every ::1 using %d nooutput\n"
		"if (STATS_max > 0) {\n"
		"  set y2label 'Mach'; set y2tics; set ytics nomirror\n"
		"  plot 'trajectory.csv' every ::1 using %d:%d with lines lw 2 "
		"title 'speed', '' every ::1 using %d:($%d > 0 ? $%d : NaN) "
		"axes x1y2 with lines lw 2 title 'Mach'\n"
		"  unset y2label; unset y2tics; set ytics mirror\n"
		"} else {\n"
		"  set title 'speed (no Mach: the atmosphere gives no speed "
		"of sound)'\n"
		"  plot 'trajectory.csv' every ::1 using %d:%d with lines lw 2 "
		"notitle\n}\n", C_MACH, C_TIME, C_SPEED, C_TIME, C_MACH, C_MACH,
		C_TIME, C_SPEED);
	panel(f, "dynamic pressure", "time (s)", qbar);
	fprintf(f, "plot 'trajectory.csv' every ::1 using %d:%d with lines "
		"lw 2 notitle\n", C_TIME, C_QBAR);
	panel(f, "total angle of attack", "time (s)", "angle of attack (deg)");
	fprintf(f, "plot 'trajectory.csv' every ::1 using %d:%d with lines "
		"lw 2 notitle\n", C_TIME, C_ALPHA);
	panel(f, "body rates (the spin on the right axis)", "time (s)",
	      "omega2, omega3 (rad/s)");
	fprintf(f, "set y2label 'omega1 (rad/s)'\nset y2tics\n"
		"set ytics nomirror\n"
		"plot 'trajectory.csv' every ::1 using %d:%d with lines "
		"title 'omega2', '' every ::1 using %d:%d with lines "
		"title 'omega3', '' every ::1 using %d:%d axes x1y2 with lines "
		"lw 2 title 'omega1'\n", C_TIME, C_W2, C_TIME, C_W3, C_TIME,
		C_W1);
	fputs("unset multiplot\n", f);
}

int nt_trajectory_plot(const char *dir, const char *config, int imperial,
		       FILE *log, nutate_error *err)
{
	if (check_header(dir, err))
		return -1;
	char *path = xprintf("%s/trajectory.gp", dir);
	FILE *f = fopen(path, "w");
	if (!f) {
		nutate_error_set(err, "cannot write '%s'", path);
		free(path);
		return -1;
	}
	write_script(f, config, imperial);
	int bad = ferror(f) | (fclose(f) != 0);
	if (bad) {
		nutate_error_set(err, "cannot write '%s'", path);
		free(path);
		return -1;
	}
	free(path);
	if (!nt_gnuplot_found()) {
		if (log)
			fprintf(log, "nutate: gnuplot not found: wrote %s/"
				"trajectory.gp, no picture\n", dir);
		return 0;
	}
	static const char *const fmts[] = { "png", "svg" };
	for (int i = 0; i < 2; i++)
		if (nt_gnuplot_run(dir, "trajectory.gp", fmts[i],
				   "gnuplot.log"))
			return nutate_error_set(err, "gnuplot failed on %s/"
						"trajectory.gp (its messages: "
						"%s/gnuplot.log)", dir, dir);
	return 0;
}
