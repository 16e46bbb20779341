/* tables_csv.c - NAME.csv (a row per run) and NAME-reference.csv (a row
 * per refinement level), in feet and degrees (docs/study.md, "Output
 * files"). */
#include <errno.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "study_internal.h"

static void csv_field(FILE *f, const char *s)
{
	fputc(',', f);
	nt_csv_str(f, s ? s : "");
}

/* The run's errors and cost. */
static void csv_run_numbers(FILE *f, const study *st, const run *r,
			    const nt_batch_record *b)
{
	if (study_rec_ok(b)) {
		nt_canonical cs;
		double ts = 0;
		nt_state_at_altitude(&b->impact, st->stop, &cs, &ts);
		fprintf(f, ",%.9f", ts);
	} else {
		fputc(',', f);
	}
	nt_csv_num(f, r->have_err, r->e.position / FT);
	nt_csv_num(f, r->have_err, r->e.position_rel);
	nt_csv_num(f, r->have_err, r->e.velocity / FT);
	nt_csv_num(f, r->have_err, r->e.velocity_rel);
	nt_csv_num(f, r->have_err, r->e.nose * DEG);
	nt_csv_num(f, r->have_err, r->e.attitude * DEG);
	nt_csv_num(f, r->have_err, r->e.rates);
	nt_csv_num(f, b->loaded, b->cpu_time);
	nt_csv_num(f, b->loaded, b->wall_time);
	fprintf(f, ",%lu,%lu,%lu,%lu,%lu,%u", b->rhs_evaluations, b->steps,
		b->rejected_steps, b->rereferences, b->switches, b->flights);
}

static void csv_run(FILE *f, const session *x, const study *st,
		    const run *r)
{
	const nt_batch_record *b = study_rec(x, r->spec);
	const method *m = &st->methods[r->m];
	const value *v = &m->values[r->v];
	char tb[3][64];
	static const char *const keys[3] = { "velocity", "position", "time" };
	nt_csv_str(f, st->name);
	csv_field(f, st->cases[r->c].name);
	csv_field(f, m->name);
	csv_field(f, m->label);
	csv_field(f, v->setting);
	nt_csv_num(f, m->sweep != NULL, v->number);
	fprintf(f, ",%s", study_status_text(b));
	csv_run_numbers(f, st, r, b);
	for (int k = 0; k < 3; k++)
		csv_field(f, study_thesis_value(st, r->c, r->m, r->v, keys[k],
						tb[k], sizeof tb[k]));
	nt_csv_num(f, r->have_terr, r->te.velocity / FT);
	nt_csv_num(f, r->have_terr, r->te.position / FT);
	csv_field(f, b->message);
	fputc('\n', f);
}

int study_write_csv(const session *x, const study *st, const char *path,
		    nutate_error *err)
{
	FILE *f = fopen(path, "w");
	if (!f)
		return nutate_error_set(err, "cannot write '%s': %s", path,
					strerror(errno));
	fputs("study,case,method,method_label,value,value_number,status,"
	      "t_stop_s,position_error_ft,position_error_rel,"
	      "velocity_error_ftps,velocity_error_rel,nose_error_deg,"
	      "attitude_error_deg,body_rate_error_radps,cpu_s,wall_s,"
	      "rhs_evaluations,steps,rejected_steps,rereferences,switches,"
	      "flights,thesis_velocity_error_ftps,thesis_position_error_ft,"
	      "thesis_time_s,velocity_error_vs_thesis_reference_ftps,"
	      "position_error_vs_thesis_reference_ft,message\n", f);
	for (size_t i = 0; i < st->n_runs; i++)
		csv_run(f, x, st, &st->runs[i]);
	if (fclose(f))
		return nutate_error_set(err, "cannot write '%s': %s",
				path, strerror(errno));
	return 0;
}

/* Level k of t, d its difference from the level before (have: there is
 * one). */
static void ref_csv_row(FILE *f, const study *st, size_t ci, const task *t,
			const char *role, size_t k, const nt_batch_record *b,
			int have, const nt_state_error *d)
{
	char *lt = study_level_text(t->ref, k);
	nt_csv_str(f, st->name);
	csv_field(f, st->cases[ci].name);
	fprintf(f, ",%s", role);
	csv_field(f, t->ref->name);
	fprintf(f, ",%zu", k);
	csv_field(f, lt);
	fprintf(f, ",%s", study_status_text(b));
	if (study_rec_ok(b)) {
		nt_canonical cs = { 0 };
		double ts = 0;
		nt_state_at_altitude(&b->impact, st->stop, &cs, &ts);
		fprintf(f, ",%.9f,%.6f,%.6f,%.6f", ts, cs.P[0] / FT,
			cs.P[1] / FT, cs.P[2] / FT);
	} else {
		fputs(",,,,", f);
	}
	nt_csv_num(f, have, d->position / FT);
	nt_csv_num(f, have, d->velocity / FT);
	nt_csv_num(f, have, d->attitude * DEG);
	nt_csv_num(f, have, d->nose * DEG);
	nt_csv_num(f, have, d->rates);
	fprintf(f, ",%lu", b->rhs_evaluations);
	nt_csv_num(f, b->loaded, b->cpu_time);
	fprintf(f, ",%s\n", (int)k == t->best ? "yes" : "no");
	free(lt);
}

static void ref_csv_rows(FILE *f, const session *x, const study *st,
			 size_t ci, const task *t, const char *role)
{
	int prev = -1;
	for (size_t k = 0; t && k < t->n_levels; k++) {
		const nt_batch_record *b = study_rec(x, t->spec[k]);
		nt_state_error d = { 0 };
		int have = prev >= 0 && study_rec_ok(b);
		if (have)
			nt_state_compare(&study_rec(x, t->spec[prev])->impact,
					 &b->impact, st->stop, &d);
		ref_csv_row(f, st, ci, t, role, k, b, have, &d);
		if (study_rec_ok(b))
			prev = (int)k;
	}
}

int study_write_ref_csv(const session *x, const study *st, const char *path,
			nutate_error *err)
{
	FILE *f = fopen(path, "w");
	if (!f)
		return nutate_error_set(err, "cannot write '%s': %s", path,
					strerror(errno));
	fputs("study,case,role,reference,level,value,status,t_s,x_ft,y_ft,"
	      "z_ft,position_diff_ft,velocity_diff_ftps,attitude_diff_deg,"
	      "nose_diff_deg,body_rate_diff_radps,rhs_evaluations,cpu_s,"
	      "used\n", f);
	for (size_t ci = 0; ci < st->n_cases; ci++) {
		ref_csv_rows(f, x, st, ci, study_main_task(x, st, ci),
			     "reference");
		if (st->check_task[ci] != SIZE_MAX)
			ref_csv_rows(f, x, st, ci,
				     &x->tasks[st->check_task[ci]],
				     "cross-check");
	}
	if (fclose(f))
		return nutate_error_set(err, "cannot write '%s': %s",
				path, strerror(errno));
	return 0;
}
