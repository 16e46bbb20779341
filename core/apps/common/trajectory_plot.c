/* trajectory_plot.c - the quick look of a run (`nutate run --plot`,
 * `nutate plot DIR`): a gnuplot script beside trajectory.csv that draws
 * altitude against downrange and against time, speed and Mach, dynamic
 * pressure and g-load, angle of attack and the body rates, as
 * trajectory.png and trajectory.svg when gnuplot is found.  The columns
 * are found by name in trajectory.csv's header, so any [output] columns
 * that holds them will do. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps.h"
#include "gnuplot.h"
#include "strlist.h"
#include "trajectory_file.h"
#include "trajectory_plot.h"

/* The columns drawn: the first ones are needed, the others drawn when the
 * file has them. */
enum { C_TIME, C_ALT, C_DOWN, C_SPEED, C_ALPHA, C_QBAR, C_W1, C_W2, C_W3,
       C_NEEDED, C_MACH = C_NEEDED, C_GLOAD, C_COUNT };
static const char *const column_names[C_COUNT] = {
	"time", "altitude", "downrange", "speed", "angle_of_attack",
	"dynamic_pressure", "omega1", "omega2", "omega3", "mach", "g_load",
};

typedef struct plot_columns {
	int at[C_COUNT];      /* 1-based column numbers, 0: not in the file */
	char unit[C_COUNT][24]; /* as the header gives them */
	int drawn[C_COUNT];   /* an optional column with a value above 0 */
	double max[C_COUNT];  /* the largest value of each column */
	const char *file;     /* trajectory.csv, or the partial one */
} plot_columns;

/* The header's columns (trajectory_file.c), 1-based as gnuplot counts
 * them. */
static void find_columns(char *line, plot_columns *pc)
{
	memset(pc, 0, sizeof *pc);
	int at[C_COUNT];
	nt_trajectory_columns(line, column_names, C_COUNT, at, pc->unit);
	for (int c = 0; c < C_COUNT; c++)
		pc->at[c] = at[c] + 1;
}

/* The largest value of each column, and whether the optional columns
 * have a value above 0 in some row: a Mach
 * of 0 from an atmosphere without a speed of sound, or a g-load left
 * empty, is no value, and its curve is not drawn. */
static void scan_optional(FILE *f, plot_columns *pc)
{
	char line[8192];
	while (fgets(line, sizeof line, f)) {
		int col = 1;
		for (const char *p = line; *p; col++) {
			for (int c = 0; c < C_COUNT; c++) {
				if (pc->at[c] != col)
					continue;
				double v = strtod(p, NULL);
				pc->drawn[c] |= v > 0;
				if (v > pc->max[c])
					pc->max[c] = v;
			}
			const char *comma = strchr(p, ',');
			if (!comma)
				break;
			p = comma + 1;
		}
	}
}

/* DIR/trajectory.csv's columns, or those of trajectory.partial.csv, the
 * rows a failed or interrupted run kept: 0, or -1 with err naming what
 * is missing. */
static int read_columns(const char *dir, plot_columns *pc, nutate_error *err)
{
	char path[1100], head[8192] = "";
	FILE *f = nt_trajectory_open(dir, path, sizeof path);
	if (!f) {
		nutate_error_set(err, "cannot read %s: no trajectory to draw",
				 path);
		return -1;
	}
	if (!fgets(head, sizeof head, f))
		head[0] = '\0';
	find_columns(head, pc);
	const char *base = strrchr(path, '/');
	pc->file = strcmp(base ? base + 1 : path, "trajectory.csv") == 0
			   ? "trajectory.csv"
			   : "trajectory.partial.csv";
	scan_optional(f, pc);
	fclose(f);
	int at[C_NEEDED];
	for (int c = 0; c < C_NEEDED; c++)
		at[c] = pc->at[c] - 1;
	char missing[256];
	if (!*nt_trajectory_missing(column_names, C_NEEDED, at, missing,
				    sizeof missing))
		return 0;
	nutate_error_set(err, "%s has no column %s (the picture needs the "
			 "default columns' time, altitude, downrange, speed, "
			 "angle_of_attack, dynamic_pressure and omega1-3)",
			 path, missing);
	return -1;
}

static void panel(FILE *f, const char *title, const char *x, const char *y)
{
	fputs("set title ", f);
	nt_gnuplot_str(f, title);
	fputs(" noenhanced\nset xlabel ", f);
	nt_gnuplot_str(f, x);
	fputs("\nset ylabel ", f);
	nt_gnuplot_str(f, y);
	fputc('\n', f);
}

static void start(FILE *f, const char *title, const char *file)
{
	/* ($N) rather than N: an empty cell is then undefined and breaks
	 * the line, a gap where the run gave no value */
	fputs("# nutate's quick look at a run; run gnuplot -e "
	      "\"fmt='png'\" trajectory.gp\n"
	      "if (!exists(\"fmt\")) fmt = 'png'\n"
	      "if (fmt eq 'svg') set terminal svg size 1500,1000 dynamic "
	      "font 'Sans,12'; else set terminal pngcairo size 1500,1000 "
	      "font 'Sans,11'\n"
	      "set output 'trajectory.'.fmt\n"
	      "set datafile separator ','\nset key top right noenhanced\n"
	      "set grid\nset format y '%g'\n", f);
	fputs("data = ", f);
	nt_gnuplot_str(f, file);
	fputs("\nset multiplot layout 2,3 title ", f);
	if (strcmp(file, "trajectory.csv") == 0)
		nt_gnuplot_strf(f, "%s", title);
	else /* the rows a run kept before it failed */
		nt_gnuplot_strf(f, "%s (incomplete: the rows of %s)", title,
				file);
	fputs(" noenhanced\n", f);
}

/* A length's axis label and divisor: thousands from 10,000 up. */
static double length_axis(const plot_columns *pc, int c, const char *name,
			  char *label, size_t len)
{
	int k = pc->max[c] >= 1e4;
	snprintf(label, len, "%s (%s%s)", name, k ? "1000 " : "", pc->unit[c]);
	return k ? 1000 : 1;
}

static void altitude_panels(FILE *f, const plot_columns *pc)
{
	char y[64], x[64];
	double ky = length_axis(pc, C_ALT, "altitude", y, sizeof y);
	double kx = length_axis(pc, C_DOWN, "downrange", x, sizeof x);
	panel(f, "altitude against downrange", x, y);
	fprintf(f, "set yrange [0:*]\n"
		"plot data every ::1 using ($%d/%g):($%d/%g) "
		"with lines lw 2 notitle\n", pc->at[C_DOWN], kx, pc->at[C_ALT],
		ky);
	panel(f, "altitude against time", "time (s)", y);
	fprintf(f, "plot data every ::1 using ($%d):($%d/%g) "
		"with lines lw 2 notitle\nset yrange [*:*]\n", pc->at[C_TIME],
		pc->at[C_ALT], ky);
}

/* A left-axis curve and, when the file has it, a right-axis one; the
 * right one only if it has a value somewhere (a Mach of 0 from an
 * atmosphere without a speed of sound is no value). */
static void two_axes(FILE *f, const plot_columns *pc, int left, int right,
		     const char *left_name, const char *right_name,
		     const char *missing)
{
	int t = pc->at[C_TIME], l = pc->at[left], r = pc->at[right];
	if (pc->drawn[right]) {
		fprintf(f, "set y2label '%s'; set y2tics; set ytics nomirror\n"
			"plot data every ::1 using ($%d):($%d) with "
			"lines lw 2 title '%s', '' every ::1 using ($%d):($%d > 0 "
			"? $%d : NaN) axes x1y2 with lines lw 2 title '%s'\n"
			"unset y2label; unset y2tics; set ytics mirror\n",
			right_name, t, l, left_name, t, r, r, right_name);
		return;
	}
	fputs("set title ", f);
	nt_gnuplot_str(f, missing);
	fprintf(f, " noenhanced\nplot data every ::1 using ($%d):($%d) "
		"with lines lw 2 notitle\n", t, l);
}

static void write_script(FILE *f, const char *title, const plot_columns *pc)
{
	start(f, title, pc->file);
	altitude_panels(f, pc);
	char y[64];
	snprintf(y, sizeof y, "speed (%s)", pc->unit[C_SPEED]);
	panel(f, "speed and Mach", "time (s)", y);
	two_axes(f, pc, C_SPEED, C_MACH, "speed", "Mach",
		 pc->at[C_MACH] ? "speed (no Mach: the atmosphere gives no "
				  "speed of sound)"
				: "speed (no mach column)");
	snprintf(y, sizeof y, "dynamic pressure (%s)", pc->unit[C_QBAR]);
	panel(f, "dynamic pressure and g-load", "time (s)", y);
	two_axes(f, pc, C_QBAR, C_GLOAD, "dynamic pressure", "g-load (g0)",
		 pc->at[C_GLOAD] ? "dynamic pressure (no g-load: no aero "
				   "loads)"
				 : "dynamic pressure (g-load: add g_load to "
				   "[output] columns)");
	panel(f, "total angle of attack", "time (s)", "angle of attack (deg)");
	fprintf(f, "plot data every ::1 using ($%d):($%d) with "
		"lines lw 2 notitle\n", pc->at[C_TIME], pc->at[C_ALPHA]);
	panel(f, "body rates (the spin on the right axis)", "time (s)",
	      "omega2, omega3 (rad/s)");
	int t = pc->at[C_TIME];
	fprintf(f, "set y2label 'omega1 (rad/s)'\nset y2tics\n"
		"set ytics nomirror\n"
		"plot data every ::1 using ($%d):($%d) with lines "
		"title 'omega2', '' every ::1 using ($%d):($%d) with lines "
		"title 'omega3', '' every ::1 using ($%d):($%d) axes x1y2 with "
		"lines lw 2 title 'omega1'\n", t, pc->at[C_W2], t, pc->at[C_W3],
		t, pc->at[C_W1]);
	fputs("unset multiplot\n", f);
}

int nt_trajectory_plot(const char *dir, const char *title, FILE *log,
		       nutate_error *err)
{
	plot_columns pc;
	if (read_columns(dir, &pc, err))
		return -1;
	char *path = xprintf("%s/trajectory.gp", dir);
	FILE *f = fopen(path, "w");
	if (!f) {
		nutate_error_set(err, "cannot write '%s': %s",
				path, strerror(errno));
		free(path);
		return -1;
	}
	write_script(f, title, &pc);
	int bad = ferror(f) | (fclose(f) != 0);
	if (bad)
		nutate_error_set(err, "cannot write '%s': %s",
				path, strerror(errno));
	free(path);
	if (bad)
		return -1;
	if (!nt_gnuplot_found()) {
		if (log)
			fprintf(log, "nutate: gnuplot not found: wrote %s/"
				"trajectory.gp, no picture\n", dir);
		return 0;
	}
	static const char *const fmts[] = { "png", "svg" };
	char *messages = xprintf("%s/gnuplot.log", dir);
	remove(messages); /* an earlier plot's */
	int rc = 0;
	for (int i = 0; rc == 0 && i < 2; i++)
		if (nt_gnuplot_run(dir, "trajectory.gp", fmts[i],
				   "gnuplot.log"))
			rc = nutate_error_set(err, "gnuplot failed on %s/"
					      "trajectory.gp (its messages: "
					      "%s)", dir, messages);
	if (rc == 0)
		remove(messages); /* nothing to read, as the campaign's */
	free(messages);
	return rc;
}

void nt_trajectory_plot_remove(const char *dir)
{
	static const char *const files[] = { "trajectory.gp",
		"trajectory.png", "trajectory.svg", "gnuplot.log" };
	remove_files_in(dir, files, sizeof files / sizeof *files);
}
