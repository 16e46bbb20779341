/* test_nesc_split.c - NASA's check cases 2 and 3 (the tumbling brick, no
 * damping / aerodynamic rate damping; rotating WGS-84 with J2, the US 1976
 * atmosphere) flown with the splitting integrator on the free-rigid-body
 * formulation (-s simulation.integrator=strang -s
 * formulation.main.plugin=free-rigid-body), at the configs' 1/64 s.  At
 * every whole second each of the twelve quantities of tests/nesc/test_nesc.c
 * must be within the kit's tolerance, tol = max(floor, 2 x the tools'
 * largest spread over the run), of the tools' median (the named outlier
 * left out), and within the same tolerance of the unmodified run (rk4,
 * quaternion).  The brick is far from symmetric (0.0019, 0.0062, 0.0072
 * slug ft^2): its free flow is the elliptic-function one.  Skips (77)
 * without the kit. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sched.h"

#define MAX_COLS 64
#define MAX_ROWS 32
#define TOOLS 6
#define DEG (180 / 3.141592653589793)

typedef struct table {
	int present;
	char names[MAX_COLS][64];
	int n_cols;
	double v[MAX_ROWS][MAX_COLS];
	int have[MAX_ROWS];
} table;

typedef struct quantity {
	const char *column;
	double floor;
	int angle;
} quantity;

/* As tests/nesc/test_nesc.c. */
static const quantity quantities[] = {
	{ "altitudeMsl_ft", 0.01, 0 },
	{ "latitude_deg", 1e-7, 1 },
	{ "longitude_deg", 1e-7, 1 },
	{ "feVelocity_ft_s_X", 1e-3, 0 },
	{ "feVelocity_ft_s_Y", 1e-3, 0 },
	{ "feVelocity_ft_s_Z", 1e-3, 0 },
	{ "eulerAngle_deg_Yaw", 1e-4, 1 },
	{ "eulerAngle_deg_Pitch", 1e-4, 1 },
	{ "eulerAngle_deg_Roll", 1e-4, 1 },
	{ "bodyAngularRateWrtEi_deg_s_Roll", 1e-4, 0 },
	{ "bodyAngularRateWrtEi_deg_s_Pitch", 1e-4, 0 },
	{ "bodyAngularRateWrtEi_deg_s_Yaw", 1e-4, 0 },
};
#define NQ (sizeof quantities / sizeof *quantities)

static int read_table(const char *path, table *t)
{
	static char line[16384];
	FILE *f = fopen(path, "r");
	memset(t, 0, sizeof *t);
	if (!f)
		return -1;
	if (!fgets(line, sizeof line, f)) {
		fclose(f);
		return -1;
	}
	for (char *save, *tok = strtok_r(line, ",\r\n", &save);
	     tok && t->n_cols < MAX_COLS; tok = strtok_r(NULL, ",\r\n", &save))
		snprintf(t->names[t->n_cols++], 64, "%s", tok);
	while (fgets(line, sizeof line, f)) {
		double row[MAX_COLS];
		int n = 0;
		for (char *save, *tok = strtok_r(line, ",\r\n", &save);
		     tok && n < MAX_COLS; tok = strtok_r(NULL, ",\r\n", &save))
			row[n++] = strtod(tok, NULL);
		if (n == 0 || n < t->n_cols)
			continue;
		long sec = lround(row[0]);
		if (sec < 0 || sec >= MAX_ROWS)
			continue;
		memcpy(t->v[sec], row, sizeof row);
		t->have[sec] = 1;
	}
	fclose(f);
	t->present = 1;
	return 0;
}

static int column(const table *t, const char *name)
{
	for (int i = 0; i < t->n_cols; i++)
		if (strcmp(t->names[i], name) == 0)
			return i;
	return -1;
}

static double wrap180(double d)
{
	return d - 360 * floor((d + 180) / 360);
}

static double median(double *v, int n)
{
	for (int i = 1; i < n; i++)
		for (int j = i; j > 0 && v[j - 1] > v[j]; j--) {
			double x = v[j];
			v[j] = v[j - 1];
			v[j - 1] = x;
		}
	return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

static double ours(const nt_event_record *r, size_t q)
{
	const nt_environment *e = &r->env;
	switch (q) {
	case 0: return e->altitude / FT;
	case 1: return e->latitude * DEG;
	case 2: return e->longitude * DEG;
	case 3: case 4: case 5: return e->velocity_ned[q - 3] / FT;
	case 6: case 7: case 8: return e->euler[q - 6] * DEG;
	default: return r->c.omega[q - 9] * DEG;
	}
}

static const nt_event_record *row_at(const flight *f, int s)
{
	for (size_t i = 0; i < f->n_rows; i++)
		if (fabs(f->rows[i].t - s) < 1e-9)
			return &f->rows[i];
	return NULL;
}

/* The tools' median and spread of quantity q at second s. */
static int tools_median(const table *tools, int outlier, const quantity *q,
		     int s, double first, double *ref, double *spread)
{
	double v[TOOLS];
	int n = 0;
	for (int k = 0; k < TOOLS; k++) {
		int c = column(&tools[k], q->column);
		if (k + 1 == outlier || !tools[k].present || c < 0 ||
		    !tools[k].have[s])
			continue;
		double x = tools[k].v[s][c];
		v[n++] = q->angle ? first + wrap180(x - first) : x;
	}
	if (n == 0)
		return -1;
	double lo = v[0], hi = v[0];
	for (int i = 1; i < n; i++)
		lo = fmin(lo, v[i]), hi = fmax(hi, v[i]);
	*spread = hi - lo;
	*ref = median(v, n);
	return 0;
}

static int run_case(const char *kit, int number, int outlier)
{
	static table tools[TOOLS];
	char path[1200], cfg[64];
	for (int k = 0; k < TOOLS; k++) {
		snprintf(path, sizeof path, "%s/data/Atmos_%02d_sim_%02d.csv", kit,
			 number, k + 1);
		read_table(path, &tools[k]);
	}
	snprintf(cfg, sizeof cfg, "nesc/case%02d.ini", number);
	const char *split[] = { "simulation.integrator=strang",
				"formulation.main.plugin=free-rigid-body", NULL };
	flight f, u;
	int rf = fly_file(&f, cfg, split, 1), ru = fly_file(&u, cfg, NULL, 1);
	if (rf || ru) {
		printf("case %02d: did not fly: %s %s / %s %s\n", number,
		       f.res.message, f.load_error, u.res.message, u.load_error);
		flight_free(&f);
		flight_free(&u);
		return 1;
	}
	int failures = 0;
	for (size_t q = 0; q < NQ; q++) {
		const quantity *qu = &quantities[q];
		double ref[MAX_ROWS], s_max = 0, spread;
		int have[MAX_ROWS] = { 0 }, any = 0;
		for (int s = 0; s < MAX_ROWS; s++) {
			const nt_event_record *r = row_at(&f, s);
			if (!r || !row_at(&u, s) ||
			    tools_median(tools, outlier, qu, s, ours(r, q), &ref[s],
				      &spread))
				continue;
			have[s] = any = 1;
			s_max = fmax(s_max, spread);
		}
		if (!any)
			continue;
		double tol = fmax(qu->floor, 2 * s_max), worst = 0, apart = 0;
		for (int s = 0; s < MAX_ROWS; s++) {
			if (!have[s])
				continue;
			double a = ours(row_at(&f, s), q), b = ours(row_at(&u, s), q);
			double d = a - ref[s], e = a - b;
			if (qu->angle)
				d = wrap180(d), e = wrap180(e);
			worst = fmax(worst, fabs(d));
			apart = fmax(apart, fabs(e));
		}
		int ok = worst <= tol && apart <= tol;
		failures += !ok;
		printf("case %02d %-34s strang: %.3g from the tools' median, %.3g "
		       "from rk4 unmodified (tolerance %.3g): %s\n", number,
		       qu->column, worst, apart, tol, ok ? "ok" : "FAIL");
	}
	printf("case %02d: strang %lu evaluations, rk4 %lu\n", number,
	       f.res.rhs_evaluations, u.res.rhs_evaluations);
	flight_free(&f);
	flight_free(&u);
	return failures;
}

int main(void)
{
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	char kit[1024], probe[1100];
	snprintf(kit, sizeof kit, "%s/../shared/nesc", root ? root : ".");
	snprintf(probe, sizeof probe, "%s/CASES.md", kit);
	FILE *p = fopen(probe, "r");
	if (!p) {
		printf("NESC kit not found at %s: skipped\n", kit);
		return 77;
	}
	fclose(p);
	int failures = run_case(kit, 2, 2) + run_case(kit, 3, 2);
	printf("%d quantities outside their tolerance\n", failures);
	return failures ? 1 : 0;
}
