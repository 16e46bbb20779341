/* view.c - the page: page/view.html with the runs' data and
 * page/view.js put in place of its two markers, written whole to a
 * temporary name and renamed, so a view.html that exists is complete. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "view.h"

/* The page's sources, embedded at build time (core/tools/embed.c). */
extern const char nt_view_html[];
extern const char nt_view_js[];

#define RUNS_MARKER "/*@NUTATE_RUNS@*/"
#define SCRIPT_MARKER "/*@NUTATE_SCRIPT@*/"

static int write_runs(FILE *f, const char *const *dirs, size_t n,
		      nutate_error *err)
{
	fputc('[', f);
	for (size_t i = 0; i < n; i++) {
		if (i)
			fputc(',', f);
		if (nt_view_run_json(f, dirs[i], err))
			return -1;
	}
	fputc(']', f);
	return 0;
}

/* The template up to each marker, then what replaces it. */
static void write_page(FILE *f, const char *runs_json, const char *runs,
		       const char *script)
{
	fwrite(nt_view_html, 1, (size_t)(runs - nt_view_html), f);
	fputs(runs_json, f);
	const char *after_runs = runs + strlen(RUNS_MARKER);
	fwrite(after_runs, 1, (size_t)(script - after_runs), f);
	fputs(nt_view_js, f);
	fputs(script + strlen(SCRIPT_MARKER), f);
}

static int write_file(const char *out_path, const char *runs_json,
		      nutate_error *err)
{
	const char *runs = strstr(nt_view_html, RUNS_MARKER);
	const char *script = strstr(nt_view_html, SCRIPT_MARKER);
	if (!runs || !script || script < runs)
		return nutate_error_set(err, "the viewer's page has lost its "
					"markers (a build fault)"),
		       -1;
	char tmp[1200];
	snprintf(tmp, sizeof tmp, "%s.tmp", out_path);
	FILE *f = fopen(tmp, "w");
	if (!f)
		return nutate_error_set(err, "cannot write %s: %s", tmp,
					strerror(errno)),
		       -1;
	write_page(f, runs_json, runs, script);
	int bad = ferror(f);
	bad |= fclose(f) != 0;
	int rc = 0;
	if (bad) {
		nutate_error_set(err, "cannot write %s: %s", out_path,
				 strerror(errno));
		rc = -1;
	} else if (rename(tmp, out_path)) {
		nutate_error_set(err, "cannot rename %s: %s", tmp,
				 strerror(errno));
		rc = -1;
	}
	if (rc)
		unlink(tmp);
	return rc;
}

int nt_view_write(const char *const *dirs, size_t n, const char *out_path,
		  nutate_error *err)
{
	if (n < 1 || n > 2)
		return nutate_error_set(err, "the viewer shows one run or two, "
					"not %zu", n),
		       -1;
	/* every run read and checked before the page is begun */
	char *runs_json = NULL;
	size_t len = 0;
	FILE *mem = open_memstream(&runs_json, &len);
	if (!mem)
		return nutate_error_set(err, "out of memory"), -1;
	int rc = write_runs(mem, dirs, n, err);
	if (fclose(mem) && rc == 0) {
		nutate_error_set(err, "out of memory");
		rc = -2;
	}
	if (rc == 0 && write_file(out_path, runs_json, err))
		rc = -2;
	free(runs_json);
	return rc;
}
