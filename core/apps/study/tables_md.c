/* tables_md.c - NAME.md: per case the reference statement and the tables
 * (the thesis' sweep layout, or a row per quantity for single runs), the
 * figures, the runs that did not complete, and the ratios; and index.md
 * for a collection. */
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

static void md_num(FILE *f, double v)
{
	if (v == 0)
		fputs(" 0 |", f);
	else
		fprintf(f, " %.2e |", v);
}

enum { COL_VEL, COL_VEL_REL, COL_POS, COL_POS_REL, COL_NOSE, COL_ATT,
       COL_RATE, COL_CPU, COL_RHS, COL_STEPS, COL_TVEL, COL_TPOS };

/* A cell of the cost columns: CPU time, evaluations, steps. */
static void md_cost_cell(FILE *f, const nt_batch_record *b, int col)
{
	if (!study_rec_ok(b))
		fprintf(f, " %s |", study_status_text(b));
	else if (col == COL_CPU)
		fprintf(f, " %.2e |", b->cpu_time);
	else
		fprintf(f, " %lu |", col == COL_RHS ? b->rhs_evaluations
						    : b->steps);
}

/* One cell: the number, the status of a run that did not complete, or
 * "-" for no such run. */
static void md_cell(FILE *f, const session *x, const run *r, int col)
{
	if (!r) {
		fputs(" - |", f);
		return;
	}
	const nt_batch_record *b = study_rec(x, r->spec);
	if (col == COL_CPU || col == COL_RHS || col == COL_STEPS) {
		md_cost_cell(f, b, col);
		return;
	}
	int thesis_ref = col == COL_TVEL || col == COL_TPOS;
	if (thesis_ref ? !r->have_terr : !r->have_err) {
		fprintf(f, " %s |", study_rec_ok(b) ? "no reference"
					       : study_status_text(b));
		return;
	}
	if (thesis_ref) {
		md_num(f, col == COL_TVEL ? r->te.velocity / FT
					  : r->te.position / FT);
		return;
	}
	const nt_state_error *e = &r->e;
	double v = col == COL_VEL       ? e->velocity / FT
		   : col == COL_VEL_REL ? e->velocity_rel
		   : col == COL_POS     ? e->position / FT
		   : col == COL_POS_REL ? e->position_rel
		   : col == COL_NOSE    ? e->nose * DEG
		   : col == COL_ATT     ? e->attitude * DEG
					: e->rates;
	md_num(f, v);
}

static void md_thesis_cell(FILE *f, const study *st, size_t ci, size_t mi,
			   const char *vtext, const char *key)
{
	const method *m = &st->methods[mi];
	char buf[64];
	const char *t = NULL;
	for (size_t v = 0; v < m->n_values; v++)
		if (strcmp(m->values[v].text, vtext) == 0)
			t = study_thesis_value(st, ci, mi, v, key, buf,
					       sizeof buf);
	fprintf(f, " %s |", t ? t : "-");
}

/* Row labels of the sweep layout: the values of every method, grouped by
 * the key they set (in order of first appearance), each group sorted by
 * value in the direction of its first list (the thesis' tables go up in
 * step size; tolerance sweeps go down). */
typedef struct row_key {
	const char *text, *key;
	double number;
	size_t group;
	int dir;
} row_key;

static int cmp_rows(const void *pa, const void *pb)
{
	const row_key *a = pa, *b = pb;
	if (a->group != b->group)
		return a->group < b->group ? -1 : 1;
	if (a->number != b->number)
		return (a->number < b->number ? -1 : 1) * a->dir;
	return strcmp(a->text, b->text);
}

/* The group of m's sweep key, added (with its direction) when new. */
static size_t row_group(const method *m, const char **groups, int *dirs,
			size_t *n_groups)
{
	size_t g = 0;
	while (g < *n_groups && strcmp(groups[g], m->sweep) != 0)
		g++;
	if (g == *n_groups && *n_groups < 64) {
		groups[g] = m->sweep;
		dirs[g] = m->n_values > 1 && m->values[m->n_values - 1].number <
						     m->values[0].number
				  ? -1
				  : 1;
		++*n_groups;
	}
	return g;
}

static void sweep_rows(const study *st, strlist *rows)
{
	size_t n = 0, n_groups = 0;
	for (size_t mi = 0; mi < st->n_methods; mi++)
		n += st->methods[mi].n_values;
	row_key *r = xrealloc(NULL, (n + 1) * sizeof *r);
	const char *groups[64];
	int dirs[64];
	size_t k = 0;
	for (size_t mi = 0; mi < st->n_methods; mi++) {
		const method *m = &st->methods[mi];
		if (!m->sweep)
			continue; /* single runs have their own table */
		size_t g = row_group(m, groups, dirs, &n_groups);
		for (size_t v = 0; v < m->n_values; v++) {
			int dup = 0;
			for (size_t j = 0; j < k && !dup; j++)
				dup = strcmp(r[j].text, m->values[v].text) == 0;
			if (!dup)
				r[k++] = (row_key){ m->values[v].text, m->sweep,
						    m->values[v].number, g,
						    dirs[g < 64 ? g : 63] };
		}
	}
	qsort(r, k, sizeof *r, cmp_rows);
	for (size_t i = 0; i < k; i++)
		sl_add(rows, r[i].text);
	free(r);
}

typedef struct colspec {
	int col;
	const char *head;
} colspec;

/* The comment lines around a table, which configs/studies/regenerate.sh
 * copies into docs/thesis-reproduction.md (blank lines keep the comments
 * apart from the table in Markdown). */
static void md_mark(FILE *f, const study *st, const char *case_name,
		    const char *kind)
{
	fprintf(f, "<!-- table %s/%s%s%s -->\n\n", st->name,
		case_name ? case_name : "", case_name ? "/" : "", kind);
}

static void md_end(FILE *f)
{
	fputs("\n<!-- /table -->\n\n", f);
}

/* The rule under a header of n columns after the first. */
static void md_rule(FILE *f, size_t n)
{
	fputs("\n|---|", f);
	for (size_t k = 0; k < n; k++)
		fputs("---:|", f);
	fputc('\n', f);
}

static void md_sweep_head(FILE *f, const study *st, const colspec *cols,
			  size_t n_cols, const int *th)
{
	fprintf(f, "| %s |", st->sweep_label);
	size_t n_heads = 0;
	for (size_t mi = 0; mi < st->n_methods; mi++) {
		if (!st->methods[mi].sweep)
			continue;
		for (size_t k = 0; k < n_cols; k++) {
			fprintf(f, " %s %s |", st->methods[mi].label,
				cols[k].head);
			n_heads++;
			if (th[k]) {
				fprintf(f, " %s thesis |",
					st->methods[mi].label);
				n_heads++;
			}
		}
	}
	md_rule(f, n_heads);
}

/* A table: one row per sweep value, per swept method the columns `cols`
 * (at most 8); with thesis_keys (which may be NULL), column k is followed
 * by the thesis' values of thesis_keys[k] when that is not NULL. */
static void md_sweep_table(FILE *f, const session *x, const study *st,
			   size_t ci, const char *title, const char *kind,
			   const colspec *cols, size_t n_cols,
			   const char *const *thesis_keys)
{
	strlist rows = { 0 };
	sweep_rows(st, &rows);
	int th[8] = { 0 };
	if (n_cols > 8)
		n_cols = 8;
	for (size_t k = 0; k < n_cols && thesis_keys; k++)
		th[k] = thesis_keys[k] &&
			study_has_thesis(st, ci, thesis_keys[k]);
	fprintf(f, "%s\n\n", title);
	md_mark(f, st, st->cases[ci].name, kind);
	md_sweep_head(f, st, cols, n_cols, th);
	for (size_t i = 0; i < rows.n; i++) {
		fprintf(f, "| %s |", rows.v[i]);
		for (size_t mi = 0; mi < st->n_methods; mi++) {
			if (!st->methods[mi].sweep)
				continue;
			const run *r = study_find_run(st, ci, mi, rows.v[i]);
			for (size_t k = 0; k < n_cols; k++) {
				md_cell(f, x, r, cols[k].col);
				if (th[k])
					md_thesis_cell(f, st, ci, mi, rows.v[i],
						       thesis_keys[k]);
			}
		}
		fputc('\n', f);
	}
	md_end(f);
	sl_free(&rows);
}

typedef struct quantity_row {
	int col;
	const char *label, *thesis;
} quantity_row;

/* A row of the methods layout, and the thesis' row under it. */
static void md_methods_row(FILE *f, const session *x, const study *st,
			   size_t ci, const quantity_row *row,
			   const char *tref)
{
	int tr = row->col == COL_TVEL || row->col == COL_TPOS;
	if (tr)
		fprintf(f, "| %s error against %s, the thesis' reference "
			"(%s) |", row->col == COL_TVEL ? "velocity"
			: "position", tref, row->col == COL_TVEL ? "ft/s"
			: "ft");
	else
		fprintf(f, "| %s |", row->label);
	for (size_t mi = 0; mi < st->n_methods; mi++)
		if (!st->methods[mi].sweep)
			md_cell(f, x, study_find_run(st, ci, mi, ""), row->col);
	fputc('\n', f);
	if (!row->thesis || !study_has_thesis(st, ci, row->thesis))
		return;
	fprintf(f, "| thesis: %s |", row->label);
	for (size_t mi = 0; mi < st->n_methods; mi++)
		if (!st->methods[mi].sweep)
			md_thesis_cell(f, st, ci, mi, "", row->thesis);
	fputc('\n', f);
}

/* The methods layout (one run per method, or, in a sweep study, the
 * single-run methods): a row per quantity. */
static void md_methods_table(FILE *f, const session *x, const study *st,
			     size_t ci, const char *kind)
{
	static const quantity_row rows[] = {
		{ COL_VEL, "velocity error (ft/s)", "velocity" },
		{ COL_TVEL, NULL, NULL },
		{ COL_VEL_REL, "velocity error, relative", NULL },
		{ COL_POS, "position error (ft)", "position" },
		{ COL_TPOS, NULL, NULL },
		{ COL_POS_REL, "position error, relative", NULL },
		{ COL_NOSE, "nose-pointing error (deg)", NULL },
		{ COL_ATT, "attitude error (deg)", NULL },
		{ COL_RATE, "body-rate error (rad/s)", NULL },
		{ COL_CPU, "CPU time (s)", "time" },
		{ COL_RHS, "right-hand-side evaluations", NULL },
		{ COL_STEPS, "steps", NULL },
	};
	md_mark(f, st, st->cases[ci].name, kind);
	fprintf(f, "| |");
	size_t n = 0;
	for (size_t mi = 0; mi < st->n_methods; mi++)
		if (!st->methods[mi].sweep) {
			fprintf(f, " %s |", st->methods[mi].label);
			n++;
		}
	md_rule(f, n);
	char *tref = NULL;
	if (st->tref_m >= 0) {
		const method *m = &st->methods[st->tref_m];
		tref = xprintf("%s%s%s", m->label, m->sweep ? " at " : "",
			       m->values[st->tref_v].setting);
	}
	for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
		int tr = rows[i].col == COL_TVEL || rows[i].col == COL_TPOS;
		if (!tr || tref)
			md_methods_row(f, x, st, ci, &rows[i], tref);
	}
	free(tref);
	md_end(f);
}

static int sweep_layout(const study *st)
{
	for (size_t mi = 0; mi < st->n_methods; mi++)
		if (st->methods[mi].sweep)
			return 1;
	return 0;
}

static void md_diff(FILE *f, const nt_state_error *d)
{
	fprintf(f, "%.1e ft in position, %.1e ft/s in velocity, %.1e deg in "
		"attitude, %.1e rad/s in body rates", d->position / FT,
		d->velocity / FT, d->attitude * DEG, d->rates);
}

static void md_task(FILE *f, const session *x, const task *t,
		    const char *role)
{
	const refspec *r = t->ref;
	char *first = study_level_text(r, 0);
	fprintf(f, "%s: **%s** (`%s`): %s refined from %s by a factor %g",
		role, r->label, r->name, r->refine, first, r->factor);
	free(first);
	const nt_batch_record *b = study_ref_rec(x, t);
	if (!b) {
		fputs("; **no refinement completed**.\n", f);
		return;
	}
	char *best = study_level_text(r, (size_t)t->best);
	fprintf(f, "; %s at %s (%lu right-hand-side evaluations)", t->converged
		? "converged" : "**not converged**", best, b->rhs_evaluations);
	free(best);
	if (t->unchanged)
		fprintf(f, ". `%s` changes nothing in this config: the last "
			"two levels flew the same run", r->refine);
	if (t->have_diff) {
		fputs(". The last two refinements differ by ", f);
		md_diff(f, &t->diff);
	}
	fprintf(f, " (asked: %.0e ft", r->pos_tol / FT);
	if (r->att_tol > 0)
		fprintf(f, ", %.0e rad", r->att_tol);
	if (r->vel_tol > 0)
		fprintf(f, ", %.0e ft/s", r->vel_tol / FT);
	fputs(").\n", f);
}

/* Links to the case's plots (those that plots.c draws). */
static void md_figures(FILE *f, const study *st, size_t ci)
{
	const char *c = st->cases[ci].name;
	int wp = 0, step = 0, hist = 0;
	for (size_t i = 0; i < st->n_runs; i++) {
		const run *r = &st->runs[i];
		if (r->c == ci && r->have_err) {
			wp = 1;
			step |= study_step_swept(&st->methods[r->m]);
		}
	}
	for (size_t hi = 0; hi < st->n_hists; hi++)
		hist |= st->hists[hi].block[ci] >= 0;
	if (wp)
		fprintf(f, "![error against right-hand-side evaluations, %s]"
			"(%s-%s.png)\n([SVG](%s-%s.svg))\n\n", c, st->name,
			c, st->name, c);
	if (step)
		fprintf(f, "![error against the step, %s](%s-step-%s.png)\n"
			"([SVG](%s-step-%s.svg))\n\n", c, st->name, c,
			st->name, c);
	if (hist)
		fprintf(f, "![histories, %s](%s-histories-%s.png)\n([SVG]"
			"(%s-histories-%s.svg))\n\n", c, st->name, c,
			st->name, c);
}

static void md_ratio_row(FILE *f, const session *x, const study *st,
			 size_t ci, const ratio_spec *rs)
{
	ratio_result rr;
	study_compute_ratio(x, st, ci, rs, &rr);
	fprintf(f, "| %s | %s |", st->cases[ci].name,
		st->methods[rs->m].label);
	if (!rr.ok) {
		fprintf(f, " - | - | - | %s | - | - | no completed runs |\n",
			st->methods[rs->base].label);
		return;
	}
	double nm = (double)study_rec(x, rr.m->spec)->rhs_evaluations;
	md_num(f, rr.m->e.position / FT);
	md_num(f, rr.m->e.nose * DEG);
	fprintf(f, " %.0f | %s | %.0f | %.1f | %s |\n", nm,
		st->methods[rs->base].label, rr.n_base, rr.n_base / nm,
		rr.how);
}

static void md_ratios(FILE *f, const session *x, const study *st)
{
	fprintf(f, "## Evaluations at the same accuracy at %s\n\n"
		"Each row: a run's right-hand-side evaluations against those "
		"that the swept baseline needs to land as close (the same "
		"position error at %s), log-log interpolated between its "
		"runs.\n\n", st->stop_text, st->stop_text);
	md_mark(f, st, NULL, "ratio");
	fputs("| case | method | position error (ft) | nose-pointing error "
	      "(deg) | evaluations | baseline | baseline's evaluations | "
	      "ratio | baseline's evaluations found by |\n"
	      "|---|---|---:|---:|---:|---|---:|---:|---|\n", f);
	for (size_t ci = 0; ci < st->n_cases; ci++)
		for (size_t k = 0; k < st->n_ratios; k++)
			md_ratio_row(f, x, st, ci, &st->ratios[k]);
	md_end(f);
}

static void md_intro(FILE *f, const study *st)
{
	fprintf(f, "# %s\n\n", st->title);
	if (st->doc)
		fprintf(f, "%s\n\n", st->doc);
	if (st->n_methods)
		fprintf(f, "Generated by `nutate study %s`. Every run stops at "
			"%s (a located event); both it and the reference are "
			"carried to exactly that altitude before they are "
			"compared. Errors are two-norms of the differences from "
			"the reference; the nose-pointing error is the angle "
			"between the body x axes, the attitude error the "
			"rotation angle between the attitudes (roll included). "
			"CPU time is the least of up to %u flights (fewer for "
			"runs slower than %g ms). `unstable`: nutate stopped the "
			"run as numerically unstable.\n\n", st->path,
			st->stop_text, st->repeat,
			1e3 * REPEAT_BUDGET / st->repeat);
	else
		fprintf(f, "Generated by `nutate study %s`. Each history is "
			"flown once per case to %s, with a trajectory row at "
			"every step; the plots are drawn from "
			"`%s-histories.dat`.\n\n", st->path, st->stop_text,
			st->name);
}

/* The case's heading, its reference and cross-check. */
static void md_case_head(FILE *f, const session *x, const study *st,
			 size_t ci)
{
	const scase *c = &st->cases[ci];
	fprintf(f, "## %s (`%s`)%s%s\n\n", c->label, c->name,
		c->thesis ? ": thesis " : "", c->thesis ? c->thesis : "");
	const task *t = study_main_task(x, st, ci);
	if (t)
		md_task(f, x, t, "Reference");
	if (st->check_task[ci] != SIZE_MAX) {
		const task *u = &x->tasks[st->check_task[ci]];
		fputc('\n', f);
		md_task(f, x, u, "Cross-check");
		const nt_batch_record *a = study_ref_rec(x, t);
		const nt_batch_record *b = study_ref_rec(x, u);
		if (a && b) {
			nt_state_error d;
			nt_state_compare(&b->impact, &a->impact, st->stop, &d);
			fputs("The two references differ by ", f);
			md_diff(f, &d);
			fputs(".\n", f);
		}
	}
	fputc('\n', f);
}

static void md_titled_sweep(FILE *f, const session *x, const study *st,
			    size_t ci, const char *head, const char *kind,
			    const colspec *cols, size_t n_cols,
			    const char *const *thesis_keys)
{
	char title[400];
	snprintf(title, sizeof title, "### %s at %s", head, st->stop_text);
	md_sweep_table(f, x, st, ci, title, kind, cols, n_cols, thesis_keys);
}

/* The sweep layout's tables of a case, then its single runs'. */
static void md_sweep_tables(FILE *f, const session *x, const study *st,
			    size_t ci)
{
	static const colspec ve[] = { { COL_VEL, "abs" },
				      { COL_VEL_REL, "rel" } };
	static const colspec po[] = { { COL_POS, "abs" },
				      { COL_POS_REL, "rel" } };
	static const colspec at[] = { { COL_NOSE, "nose (deg)" },
				      { COL_ATT, "attitude (deg)" },
				      { COL_RATE, "rates (rad/s)" } };
	static const colspec co[] = { { COL_CPU, "CPU (s)" },
				      { COL_RHS, "RHS evals" } };
	static const colspec tr[] = { { COL_TVEL, "velocity" },
				      { COL_TPOS, "position" } };
	static const char *const tv[] = { "velocity", NULL };
	static const char *const tp[] = { "position", NULL };
	static const char *const tt[] = { "time", NULL };
	static const char *const tb[] = { "velocity", "position" };
	md_titled_sweep(f, x, st, ci, "Velocity error (ft/s)", "velocity", ve,
			2, tv);
	md_titled_sweep(f, x, st, ci, "Position error (ft)", "position", po, 2,
			tp);
	char title[400];
	snprintf(title, sizeof title, "### Execution time ending the "
		 "simulation at %s", st->stop_text);
	md_sweep_table(f, x, st, ci, title, "time", co, 2, tt);
	snprintf(title, sizeof title, "### Attitude and body-rate errors at "
		 "%s (not in the thesis)", st->stop_text);
	md_sweep_table(f, x, st, ci, title, "attitude", at, 3, NULL);
	if (st->tref_m >= 0) {
		const method *m = &st->methods[st->tref_m];
		snprintf(title, sizeof title, "### Errors against the thesis' "
			 "own reference, %s%s%s (velocity in ft/s, position "
			 "in ft)", m->label, m->sweep ? " at " : "",
			 m->values[st->tref_v].setting);
		md_sweep_table(f, x, st, ci, title, "thesis-reference", tr, 2,
			       tb);
	}
	int singles = 0;
	for (size_t mi = 0; mi < st->n_methods; mi++)
		singles += !st->methods[mi].sweep;
	if (singles) {
		fprintf(f, "### Schedules (one run each) at %s\n\n",
			st->stop_text);
		md_methods_table(f, x, st, ci, "schedules");
	}
}

/* The case's runs that did not reach the stop altitude, and why. */
static void md_not_completed(FILE *f, const session *x, const study *st,
			     size_t ci)
{
	int any = 0;
	for (size_t i = 0; i < st->n_runs; i++) {
		const run *r = &st->runs[i];
		const nt_batch_record *b = study_rec(x, r->spec);
		if (r->c != ci || study_rec_ok(b))
			continue;
		if (!any)
			fputs("Runs that did not reach the stop altitude:\n\n",
			      f);
		any = 1;
		const method *m = &st->methods[r->m];
		fprintf(f, "- %s%s%s: %s\n", m->label, m->sweep ? " at " : "",
			m->values[r->v].setting, b->message);
	}
	if (any)
		fputc('\n', f);
}

int study_write_md(const session *x, const study *st, const char *path,
		   int plotted, nutate_error *err)
{
	FILE *f = fopen(path, "w");
	if (!f)
		return nutate_error_set(err, "cannot write '%s': %s", path,
					strerror(errno));
	md_intro(f, st);
	for (size_t ci = 0; ci < st->n_cases; ci++) {
		md_case_head(f, x, st, ci);
		if (sweep_layout(st))
			md_sweep_tables(f, x, st, ci);
		else if (st->n_methods)
			md_methods_table(f, x, st, ci, "methods");
		if (plotted)
			md_figures(f, st, ci);
		md_not_completed(f, x, st, ci);
	}
	if (st->n_ratios)
		md_ratios(f, x, st);
	if (fclose(f))
		return nutate_error_set(err, "cannot write '%s': %s",
				path, strerror(errno));
	return 0;
}

int study_write_index(const session *x, const char *path, const char *title,
		      nutate_error *err)
{
	FILE *f = fopen(path, "w");
	if (!f)
		return nutate_error_set(err, "cannot write '%s': %s", path,
					strerror(errno));
	fprintf(f, "# %s\n\n| study | runs | unstable | failed | tables |\n"
		"|---|---:|---:|---:|---|\n", title);
	for (size_t i = 0; i < x->n_st; i++) {
		const study *st = x->st[i];
		size_t u, fl;
		if (!st->n_cases)
			continue;
		study_count_runs(x, st, &u, &fl);
		if (st->n_methods)
			fprintf(f, "| [%s](%s.md) | %zu | %zu | %zu | %s.csv, "
				"%s-reference.csv |\n", st->title, st->name,
				st->n_runs, u, fl, st->name, st->name);
		else
			fprintf(f, "| [%s](%s.md) | %zu histories | - | - | "
				"%s-histories.dat |\n", st->title, st->name,
				st->n_hists * st->n_cases, st->name);
	}
	if (fclose(f))
		return nutate_error_set(err, "cannot write '%s': %s",
				path, strerror(errno));
	return 0;
}
