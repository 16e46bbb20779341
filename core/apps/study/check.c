/* check.c - nt_study_check: a study file validated completely without
 * flying.  The study is read and planned as `nutate study` would, every
 * case selected and no -s; every run, history and reference level is
 * then built as a model (each distinct document once) and freed. */
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

typedef struct doc_text {
	char *text;
	size_t spec;
} doc_text;

static int cmp_text(const void *pa, const void *pb)
{
	const doc_text *a = pa, *b = pb;
	int c = strcmp(a->text, b->text);
	return c ? c : (a->spec > b->spec) - (a->spec < b->spec);
}

/* The specs, each with its document as text, in order of text; NULL
 * with err when a spec has no document. */
static doc_text *spec_texts(const session *x, nutate_error *err)
{
	doc_text *t = xrealloc(NULL, (x->n_specs + 1) * sizeof *t);
	for (size_t i = 0; i < x->n_specs; i++) {
		const spec *s = &x->specs[i];
		t[i].text = s->doc ? nutate_doc_text(s->doc) : NULL;
		t[i].spec = i;
		if (!t[i].text) {
			nutate_error_set(err, "%s (%s)",
					 s->error ? s->error : "out of memory",
					 s->what);
			for (size_t k = 0; k <= i; k++)
				free(t[k].text);
			free(t);
			return NULL;
		}
	}
	qsort(t, x->n_specs, sizeof *t, cmp_text);
	return t;
}

/* Build the model of every distinct document (study_internal.h), in
 * the order of the plan: the first that fails is the first run planned
 * that fails, whatever else is planned after it (nutate check plans a
 * reference's last level, nutate study its first four), so that both
 * name the same run. */
int study_build_all(const session *x, nutate_error *err)
{
	doc_text *t = spec_texts(x, err);
	if (!t)
		return NT_EINVAL;
	/* the first spec of each text (ties are in spec order) */
	char *first = xrealloc(NULL, x->n_specs + 1);
	for (size_t i = 0; i < x->n_specs; i++)
		first[t[i].spec] = !i || strcmp(t[i].text, t[i - 1].text) != 0;
	int rc = 0;
	for (size_t i = 0; i < x->n_specs; i++) {
		if (rc || !first[i])
			continue;
		const spec *s = &x->specs[i];
		nutate_model *m = NULL;
		nutate_error merr = { 0 };
		/* the message names its file and line (a config's, the
		 * study's for its settings, or -s), the run comes after */
		if (nutate_model_new(&m, x->ctx, s->doc, &merr))
			rc = nutate_error_set(err, "%s (%s)", merr.msg,
					      s->what);
		nutate_model_free(m);
	}
	for (size_t i = 0; i < x->n_specs; i++)
		free(t[i].text);
	free(t);
	free(first);
	return rc;
}

int nt_study_check(nutate_context *ctx, const char *path, nutate_error *err)
{
	session x = { .ctx = ctx, .check_only = 1 };
	int rc = study_load_all(&x, path, err) ? NT_EINVAL : 0;
	for (size_t i = 0; rc == 0 && i < x.n_st; i++)
		study_plan(&x, x.st[i]);
	/* The first level of every reference, and the last it may fly. */
	for (size_t i = 0; rc == 0 && i < x.n_tasks; i++) {
		task *t = &x.tasks[i];
		study_plan_level(&x, t);
		t->n_levels = t->ref->max_levels - 1;
		study_plan_level(&x, t);
	}
	if (rc == 0)
		rc = study_build_all(&x, err);
	study_session_free(&x);
	return rc;
}
