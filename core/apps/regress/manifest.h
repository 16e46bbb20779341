/* manifest.h - what `nutate regress` reads of a manifest (manifest.c), the
 * combinations of its axes and their configs (combinations.c), and the
 * quantities it compares (baseline.c).  Internal to core/apps/regress;
 * the format is in docs/regression.md, its parameter tables in
 * sections.c. */
#ifndef NUTATE_REGRESS_MANIFEST_H
#define NUTATE_REGRESS_MANIFEST_H

#include <math.h>
#include <stddef.h>

#include "nutate/nutate.h"
#include "strlist.h"

#define RG_FT 0.3048
#define RG_RAD_PER_DEG (M_PI / 180)
#define RG_MAX_NAME 48 /* a value's name: inih keeps section names < 50 */

/* ---- the compared quantities ---- */

enum {
	Q_TIME, Q_POSITION, Q_VELOCITY, Q_ATTITUDE, Q_BODY_RATES,
	Q_EVENT_TIME, Q_EVENT_ALTITUDE,
	Q_RHS, Q_STEPS, Q_REJECTED, Q_REREFERENCES, Q_SWITCHES,
	Q_N
};
#define Q_FIRST_COUNT Q_RHS
#define N_COUNTS (Q_N - Q_FIRST_COUNT)

typedef struct rg_quantity {
	const char *key;  /* the tolerance key, and the baseline's [cost] key */
	const char *si;   /* the SI unit its tolerance is parsed against */
	const char *unit; /* the unit it is shown in */
	double scale;     /* SI per shown unit */
	double abs, rel;  /* default tolerance (SI) */
} rg_quantity;

extern const rg_quantity rg_quantities[Q_N];

/* ---- the parameter tables (sections.c) ---- */

extern const nt_param rg_regress_params[], rg_axis_params[],
	rg_value_params[], rg_tolerance_params[], rg_tolerance_match_params[];
extern const nt_param rg_run_params[], rg_state_params[], rg_event_params[],
	rg_cost_params[];
/* The owners named in the validator's messages. */
#define RG_MANIFEST_OWNER "the regress manifest"
#define RG_BASELINE_OWNER "a regress baseline"

/* ---- the manifest ---- */

/* A file the combinations start from or overlay, read once, when a
 * combination first needs it.  A file that cannot be read makes the
 * combinations that need it errors, as a config that cannot be read
 * makes a run one. */
typedef struct rg_file {
	char *path; /* resolved against the manifest's directory */
	int read;   /* tried */
	nutate_doc *doc;
	char *section, *key; /* of the manifest's first line naming it */
	char *error; /* why it could not be read, named by that line
			(doc_file_error), or NULL */
} rg_file;

typedef struct rg_value {
	char *name;
	int config, overlay; /* index in the manifest's files, or -1 */
	strlist set;         /* overrides, {manifest_dir} expanded */
	nutate_doc *section; /* the axis' section as this value has it
				({manifest_dir} expanded), or NULL */
} rg_value;

typedef struct rg_axis {
	char *name, *section;
	strlist replaces; /* globs on the config's section names */
	int kind;         /* nt_kind of the section's plugin, or 0 */
	rg_value *v;
	size_t n;
} rg_axis;

/* AXIS=GLOB terms (axis -1: a glob on the whole name), all of which must
 * hold. */
typedef struct rg_term {
	int axis;
	char *glob;
} rg_term;

typedef struct rg_matcher {
	rg_term *t;
	size_t n;
	char *text;
	int line;
	size_t hits;
} rg_matcher;

typedef struct rg_tolset {
	char *section; /* "tolerance" or "tolerance.NAME" */
	rg_matcher m;  /* n == 0: every combination */
	int given[Q_N];
	double abs[Q_N], rel[Q_N];
} rg_tolset;

typedef struct rg_manifest {
	char *path, *dir, *title, *baselines;
	int config; /* [regress] config: index in files, or -1 */
	strlist set; /* [regress] set, {manifest_dir} expanded */
	rg_axis *axes;
	size_t n_axes;
	rg_matcher *ex;
	size_t n_ex;
	rg_tolset *tol;
	size_t n_tol;
	rg_file *files;
	size_t n_files;
	nutate_doc *doc;      /* the manifest as read */
	nutate_doc *settings; /* its [regress], [axis.*] and [tolerance*]
				 sections, continued lines joined */
	nutate_context *ctx;  /* the plugins, for globs on their names */
	strlist plugins[6];   /* names by nt_kind */
	strlist notes;        /* printed on the log */
} rg_manifest;

/* Read and check the manifest at path; 0, or NT_EINVAL with err naming
 * the file and line.  m is freed by rg_manifest_free() either way. */
int rg_manifest_load(rg_manifest *m, nutate_context *ctx, const char *path,
		     nutate_error *err);
/* dir, the baselines' directory (m->baselines, or one given instead),
 * is one where it exists: 0, or NT_EINVAL with err naming the
 * [regress] baselines line it came from (a file there would fail every
 * combination, one by one). */
int rg_baselines_check(const rg_manifest *m, const char *dir,
		       nutate_error *err);
void rg_manifest_free(rg_manifest *m);

/* The index of axis `name`, or -1. */
int rg_axis_index(const rg_manifest *m, const char *name);
/* The line of section's header in the manifest (0: none). */
int rg_section_line(const nutate_doc *doc, const char *section);
/* The line of the k-th section.key of doc (0: none). */
int rg_key_line(const nutate_doc *doc, const char *section,
		const char *key, size_t k);
/* Whether one of the overrides l ("section.key=value") sets key of
 * section (key NULL: any key of it). */
int rg_sets_key(const strlist *l, const char *section, const char *key);
/* Parse "AXIS=GLOB ..." or a glob on the combination's name (where names
 * the key in messages); in combinations.c, with the exclusions. */
int rg_parse_matcher(const rg_manifest *m, const char *text, int line,
		     const char *where, rg_matcher *out, nutate_error *err);
void rg_matcher_free(rg_matcher *x);
/* "1e-4 ft rel 1e-9" of quantity q into t (section.key at line named). */
int rg_parse_tolerance(const rg_manifest *m, const char *section,
		       const char *key, const char *value, int line, int q,
		       rg_tolset *t, nutate_error *err);

int rg_glob_match(const char *glob, const char *s);
/* The file `path` (resolved) in m's list, added when new, named by the
 * manifest's line of section.key (its first). */
int rg_file_index(rg_manifest *m, const char *path, const char *section,
		  const char *key);
/* Its document, read the first time; NULL with err when it cannot be,
 * the message after the manifest's line that names the file. */
const nutate_doc *rg_file_doc(rg_manifest *m, int index, nutate_error *err);

/* ---- combinations (combinations.c) ---- */

typedef struct rg_combo {
	size_t *vi; /* value index per axis */
	char *name;
} rg_combo;

/* Every combination (the first axis varies slowest), less the excluded
 * ones, which are counted in m->ex[].hits and named in excluded.  The
 * combinations left are counted in the hits of each [tolerance.NAME]
 * that matches them (m->tol[].m.hits). */
int rg_enumerate(rg_manifest *m, rg_combo **out, size_t *n_out,
		 strlist *excluded, nutate_error *err);
void rg_combos_free(rg_combo *c, size_t n);
/* Whether every term of x holds for c. */
int rg_matches(const rg_manifest *m, const rg_matcher *x, const rg_combo *c);

/* The config combination c flies: the base config, each axis' value in
 * axis order, then the overrides ([regress] set, the values' set, then
 * overrides[]).  NULL with err when a file cannot be read or an override
 * does not apply.  With header, *header gets the comment lines that
 * `--config` prints above it. */
nutate_doc *rg_combination_doc(rg_manifest *m, const rg_combo *c,
			       const char *const *overrides, size_t n_overrides,
			       char **header, nutate_error *err);

#endif
