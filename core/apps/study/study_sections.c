/* study_sections.c - the sections of a study file (docs/study.md)
 * declared as parameter tables, as a config's are, for nutate describe
 * and for the check of a file against them (study_check_file); the study
 * is read from the checked file by study_file.c. */
#include <string.h>

#include "study_internal.h"

/* ---- the tables ---- */

#define STR(k, fl, dflt, d)                                                    \
	{ .key = k, .type = NT_P_STRING, .default_value = dflt, .flags = fl,   \
	  .doc = d }
#define SET_DOC "section.key=value, applied to the runs"
#define CONFIG_DOC                                                             \
	"a config instead of the case's, relative to the study file; "        \
	"{case} is replaced by the case's name"
#define OVERLAY_DOC                                                            \
	"a file whose sections replace those of the config ({case} as "       \
	"for config)"

const nt_param study_params[] = {
	STR("name", 0, NULL, "names the output files NAME.md, NAME.csv, ... "
	    "(default: the file's name without .ini); no blanks or slashes"),
	STR("title", 0, NULL, "the Markdown title (default: the name)"),
	STR("doc", 0, NULL, "a paragraph under the title"),
	{ .key = "stop_altitude", .type = NT_P_REAL, .unit = "ft",
	  .doc = "where every run and reference stops "
		 "(simulation.stop_altitude); required except in a "
		 "collection" },
	STR("cases", 0, NULL, "the cases in this order (default: file order)"),
	STR("methods", 0, NULL, "the methods in this order (default: file "
	    "order)"),
	STR("reference", 0, NULL, "[reference.NAME] names: the first is used, "
	    "and every one is checked (its section, and the integrator its "
	    "set names)"),
	STR("cross_check", 0, NULL, "a second reference (chosen the same way), "
	    "computed too and compared with the first"),
	{ .key = "repeat", .type = NT_P_INT, .default_value = "1",
	  .flags = NT_P_RANGE, .min = 1, .max = 1000,
	  .doc = "time each run up to this many times, keep the least CPU" },
	STR("set", NT_P_REPEATABLE, NULL, SET_DOC),
	STR("sweep_label", 0, "value", "the first column of the sweep tables"),
	STR("include", NT_P_REPEATABLE, NULL, "study files to run together "
	    "(a collection: nothing else is read), relative to this one"),
	STR("ratio", NT_P_REPEATABLE, NULL, "METHOD BASELINE: METHOD's "
	    "evaluations against those the swept BASELINE needs for the same "
	    "position error"),
	STR("thesis_reference", 0, NULL, "METHOD [VALUE]: every run is also "
	    "compared with this run (VALUE as written, for a swept method)"),
	{ 0 }
};

static const nt_param case_params[] = {
	STR("config", NT_P_REQUIRED, NULL, "the case's base config, relative "
	    "to the study file"),
	STR("label", 0, NULL, "its heading (default: the name)"),
	STR("thesis", 0, NULL, "the thesis' tables of the case, in the "
	    "heading"),
	{ 0 }
};

static const nt_param method_params[] = {
	STR("label", 0, NULL, "its column or row (default: the name)"),
	STR("config", 0, NULL, CONFIG_DOC),
	STR("overlay", 0, NULL, OVERLAY_DOC),
	STR("set", NT_P_REPEATABLE, NULL, SET_DOC),
	STR("sweep", 0, NULL, "section.key that the values go to"),
	STR("values", 0, NULL, "numbers and an optional unit (1/16 1/8 1 s), "
	    "one run each; with sweep"),
	{ 0 }
};

const nt_param study_ref_params[] = {
	STR("label", 0, NULL, "how the Markdown names it (default: the name)"),
	STR("config", 0, NULL, CONFIG_DOC),
	STR("overlay", 0, NULL, OVERLAY_DOC),
	STR("set", NT_P_REPEATABLE, NULL, SET_DOC),
	STR("refine", NT_P_REQUIRED, NULL, "section.key refined, e.g. "
	    "policy.step or simulation.rtol"),
	STR("start", NT_P_REQUIRED, NULL, "its first value: a number and an "
	    "optional unit"),
	{ .key = "factor", .type = NT_P_REAL, .unit = "",
	  .default_value = "1/2",
	  .flags = NT_P_RANGE | NT_P_MIN_EXCLUSIVE | NT_P_MAX_EXCLUSIVE,
	  .min = 0, .max = 1, .doc = "the value is multiplied by this each "
				     "level" },
	{ .key = "position_tolerance", .type = NT_P_REAL, .unit = "ft",
	  .default_value = "1e-6 ft", .flags = NT_P_RANGE, .min = 0,
	  .max = INFINITY, .doc = "two successive levels agree to this" },
	{ .key = "velocity_tolerance", .type = NT_P_REAL, .unit = "ft/s",
	  .default_value = "0 ft/s", .flags = NT_P_RANGE, .min = 0,
	  .max = INFINITY, .doc = "and to this (0: not checked)" },
	{ .key = "attitude_tolerance", .type = NT_P_REAL, .unit = "rad",
	  .default_value = "1e-9 rad", .flags = NT_P_RANGE, .min = 0,
	  .max = INFINITY, .doc = "and to this rotation angle (0: not "
				  "checked)" },
	{ .key = "max_refinements", .type = NT_P_INT, .default_value = "12",
	  .flags = NT_P_RANGE, .min = 2, .max = MAX_LEVELS,
	  .doc = "levels flown at most" },
	{ 0 }
};

static const nt_param history_params[] = {
	STR("label", 0, NULL, "its key in the plots (default: the name)"),
	STR("config", 0, NULL, CONFIG_DOC),
	STR("overlay", 0, NULL, OVERLAY_DOC),
	STR("set", NT_P_REPEATABLE, NULL, SET_DOC),
	{ 0 }
};

static const nt_param thesis_params[] = {
	STR("velocity", 0, NULL, "the thesis' velocity errors (ft/s), one per "
	    "value of the method"),
	STR("position", 0, NULL, "its position errors (ft)"),
	STR("time", 0, NULL, "its execution times (s)"),
	{ 0 }
};

static const nutate_section_info sections[] = {
	{ "study", study_params, "a study of `nutate study` (docs/study.md)" },
	{ "case.*", case_params, "a case: a base config" },
	{ "method.*", method_params, "a method: settings, a config or an "
	  "overlay, and a sweep of one key" },
	{ "reference.*", study_ref_params, "a reference: one key refined until two "
	  "successive levels agree" },
	{ "history.*", history_params, "a trajectory drawn, flown once per "
	  "case" },
	{ "thesis.*", thesis_params, "[thesis.CASE.METHOD]: the thesis' "
	  "values, printed beside nutate's" },
	{ NULL, NULL, NULL }
};

const nutate_section_info *nt_study_sections(void)
{
	return sections;
}

/* Keys that may be given several times: each entry is one value. */
const char *const study_list_keys[] = { "set", "include", "ratio", NULL };

/* How messages name the tables, in the order of sections[]. */
static const char *const owners[] = {
	"a study's [study]", "a study's [case.NAME]", "a study's [method.NAME]",
	"a study's [reference.NAME]", "a study's [history.NAME]",
	"a study's [thesis.CASE.METHOD]"
};

/* The index in sections[] of a section of a study file, or -1. */
static int section_of(const char *name)
{
	if (strcmp(name, "study") == 0)
		return 0;
	for (int i = 1; sections[i].name; i++) {
		size_t n = strlen(sections[i].name) - 1; /* "case." */
		if (strncmp(name, sections[i].name, n) == 0 && name[n])
			return i;
	}
	return -1;
}

/* Every section known, named by its header's line (an unknown one with
 * no keys too), and every section against its table. */
int study_check_file(const nutate_doc *d, nutate_error *err)
{
	for (size_t i = 0; i < nutate_doc_section_count(d); i++) {
		const char *name = nutate_doc_section_name(d, i);
		if (section_of(name) < 0)
			return nutate_error_set(
				err, "%s:%d: unknown section [%s] (expected "
				"[study], [case.NAME], [method.NAME], "
				"[reference.NAME], [history.NAME] or "
				"[thesis.CASE.METHOD])", nutate_doc_name(d),
				nutate_doc_section_line(d, i), name);
	}
	for (size_t i = 0; i < nutate_doc_section_count(d); i++) {
		const char *name = nutate_doc_section_name(d, i);
		int k = section_of(name);
		if (k >= 0 && nutate_doc_check(d, name, sections[k].params,
					       owners[k], err))
			return -1;
	}
	return 0;
}
