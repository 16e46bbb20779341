/* journal.c - the runs a study has finished, kept in DIR/study-runs.journal
 * as they end, so that an interrupted study loses nothing and `--resume`
 * flies only what is missing (study_internal.h, docs/study.md).
 *
 * A run is known by its key: the whole text of its document and its
 * repeat count, compared in full, so a run whose config, overrides or
 * plugins' values changed is flown again.  The file is a header (this
 * format, this nutate, the size of a record) and then, for each run, the
 * key's length, the key and the record as the batch returned it; a file
 * from another nutate or format is not used (the runs are flown again),
 * and a record cut off at its end (the interrupt) is ignored.  Runs that
 * leave files (the histories' trajectories, in a directory removed at
 * the end) are not kept: they are always flown. */
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

#define JOURNAL_NAME "study-runs.journal"

static void header(char *buf, size_t len)
{
	snprintf(buf, len, "nutate study journal 1 (nutate %s, record %zu "
		 "bytes)\n", nutate_version(), sizeof(nt_batch_record));
}

char *study_run_key(const session *x, size_t i)
{
	const spec *s = &x->specs[i];
	if (!s->doc || s->output_dir)
		return NULL;
	char *text = nutate_doc_text(s->doc);
	if (!text)
		return NULL;
	char *key = xprintf("%s\nrepeat = %u\n", text, s->repeat);
	free(text);
	return key;
}

/* The entries of the open file f after its header, into j. */
static void load(study_journal *j, FILE *f)
{
	for (;;) {
		uint32_t n;
		if (fread(&n, sizeof n, 1, f) != 1 || n == 0 || n > (1u << 26))
			return;
		char *key = malloc((size_t)n + 1);
		nt_batch_record *r = malloc(sizeof *r);
		if (!key || !r || fread(key, 1, n, f) != n ||
		    fread(r, sizeof *r, 1, f) != 1) {
			free(key), free(r); /* cut off: the interrupt */
			return;
		}
		key[n] = '\0';
		j->keys = xrealloc(j->keys, (j->n + 1) * sizeof *j->keys);
		j->recs = xrealloc(j->recs, (j->n + 1) * sizeof *j->recs);
		j->keys[j->n] = key;
		j->recs[j->n++] = r;
	}
}

int study_journal_open(study_journal *j, const char *dir, int resume,
		       FILE *log, nutate_error *err)
{
	char want[160];
	header(want, sizeof want);
	j->path = xprintf("%s/%s", dir, JOURNAL_NAME);
	/* a journal that is no regular file (a FIFO) is refused, resumed or
	 * not: neither waited on nor written */
	FILE *old;
	if (open_regular(j->path, &old, err) < 0)
		return NT_EINVAL;
	if (old && !resume) {
		fclose(old);
		old = NULL;
	} else if (!old && resume && log) { /* another -o, or never flown */
		fprintf(log, "nutate: --resume: there is no %s: every run is "
			"flown\n", j->path);
	}
	if (old) {
		char got[160] = "";
		if (fgets(got, sizeof got, old) && strcmp(got, want) == 0)
			load(j, old);
		else if (log)
			fprintf(log, "nutate: %s is from another nutate: its "
				"runs are flown again\n", j->path);
		fclose(old);
	}
	/* rewritten with what it held that still reads: a cut-off tail
	 * must not stay in front of the records appended next */
	j->f = fopen(j->path, "wbe");
	if (!j->f)
		return nutate_error_set(err, "cannot write '%s': %s", j->path,
					strerror(errno));
	fputs(want, j->f);
	for (size_t i = 0; i < j->n; i++)
		study_journal_add(j, j->keys[i], j->recs[i]);
	return fflush(j->f) ? nutate_error_set(err, "cannot write '%s': %s",
					       j->path, strerror(errno))
			    : 0;
}

const nt_batch_record *study_journal_find(const study_journal *j,
					  const char *key)
{
	for (size_t i = 0; key && i < j->n; i++)
		if (strcmp(j->keys[i], key) == 0)
			return j->recs[i];
	return NULL;
}

void study_journal_add(study_journal *j, const char *key,
		       const nt_batch_record *r)
{
	if (!j->f || j->failed || !key || r->status == NUTATE_INTERRUPTED)
		return;
	uint32_t n = (uint32_t)strlen(key);
	errno = 0;
	int ok = fwrite(&n, sizeof n, 1, j->f) == 1 &&
		 fwrite(key, 1, n, j->f) == n &&
		 fwrite(r, sizeof *r, 1, j->f) == 1 &&
		 fflush(j->f) == 0; /* a run is kept once it is written */
	if (!ok) /* the runs after it are not kept: said once (fly.c) */
		j->failed = errno ? errno : EIO;
}

void study_journal_close(study_journal *j)
{
	if (j->f)
		fclose(j->f);
	for (size_t i = 0; i < j->n; i++)
		free(j->keys[i]), free(j->recs[i]);
	free(j->keys), free(j->recs), free(j->path);
	*j = (study_journal){ 0 };
}
