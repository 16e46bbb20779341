/* nutate/nutate.h - libnutate, the simulation engine as a library.
 *
 * A program that embeds nutate includes this header and links libnutate
 * (pkg-config nutate).  Plugins never do: they see only nutate/plugin.h.
 *
 * The objects and their lifecycle (docs/embedding.md has a whole program):
 *
 *   nutate_context   the plugin search path, scanned once: every plugin
 *                    file is opened and its descriptors checked when the
 *                    context is created, never again.
 *   nutate_doc       a parsed config document: sections, keys and values
 *                    with the file and line each came from.  Values can be
 *                    set, added, removed and overlaid without text.
 *   nutate_model     a document validated and built: the core settings in
 *                    SI and one instance of every plugin it names.  A model
 *                    is flown any number of times, each flight from the
 *                    model's initial state; nutate_model_set() changes a
 *                    value between flights and re-creates only what the
 *                    value reaches.
 *   nutate_flight    the result of one flight: status and message, every
 *                    located event, the impact, the cost.
 *
 *   nutate_context_new -> nutate_doc_read -> nutate_model_new ->
 *     (nutate_model_set)* nutate_model_fly -> nutate_flight_clear ...
 *   -> nutate_model_free -> nutate_doc_free -> nutate_context_free
 *
 * A model keeps its own copy of the document, so the document may be
 * freed or changed once the model is built.  The context must outlive
 * every model built from it.
 *
 * Conventions, as in the plugin ABI:
 *  - Functions return an int status, 0 on success, a negative NT_E* code
 *    on failure, and fill the caller-owned nutate_error with a message that
 *    names the file, line, section and key where a config is at fault.
 *    err may be NULL when the caller does not want the message.
 *  - A NULL for a pointer a call cannot do without (a document, a model,
 *    a name, a value, where the result goes) is refused with NT_EINVAL
 *    and "nutate_model_new: the argument 'doc' is NULL", by the calls
 *    that create, edit, build and fly; the free functions accept NULL.
 *  - The library never prints, exits, aborts or installs signal handlers.
 *    Plugin log messages go to the context's log callback (none: dropped).
 *  - Every number is SI (m, kg, s, rad, Pa, N) unless a unit is named.
 *  - Threads: a context may be shared by any number of threads once it is
 *    created; a document, a model and a flight belong to one thread at a
 *    time.  One model per thread, flown in several threads at once, is safe.
 *  - The locale and the rounding: configs, tables and result files write
 *    numbers with a decimal point, whatever locale the program set
 *    (setlocale), and a flight is computed rounding to nearest, whatever
 *    rounding the program chose (fesetround).  A call that reads or
 *    writes numbers as text, flies, or runs plugins (also opens or closes
 *    a plugin file, or frees a model: its plugins' destroy) switches the
 *    calling thread alone to the C locale and to rounding to nearest for its
 *    duration, and back; the program's callbacks (the log, the observer)
 *    run in the program's own locale and rounding.  nutate_in_library_scope
 *    does the same for an application's own code.
 *
 * Version 0 of the library (libnutate.so.0) keeps no binary
 * compatibility between releases yet: a struct a program fills in, such
 * as nutate_fly_options, may grow a member in a release, so build a
 * program again against each release's nutate.h.  The plugin ABI
 * (plugin.h) is versioned on its own. */
#ifndef NUTATE_NUTATE_H
#define NUTATE_NUTATE_H

#include <signal.h>
#include <stddef.h>

#include "nutate/plugin.h"

#ifdef __cplusplus
extern "C" {
#endif

#define NUTATE_API __attribute__((visibility("default")))

/* The caller-owned message buffer (the plugin ABI's nt_err). */
typedef nt_err nutate_error;

/* "0.1.0": the library's version. */
NUTATE_API const char *nutate_version(void);

/* For code that reports errors the library's way: replace err's message
 * (returns NT_EINVAL, for `return nutate_error_set(...)`), or put
 * "context: " in front of it. */
NUTATE_API int nutate_error_set(nutate_error *err, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
NUTATE_API void nutate_error_wrap(nutate_error *err, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* text into buf (len bytes), as the library fits its own messages: whole
 * when it fits, else its first and last bytes around " ... ", cut at
 * UTF-8 character boundaries, so that a message cut to a field's size
 * keeps its end (the reason).  Nothing for a NULL buf or len 0. */
NUTATE_API void nutate_text_fit(char *buf, size_t len, const char *text);

/* ---- writing text into files ------------------------------------------ */

/* The writers the library's own result files use, for code that writes
 * files beside them.  Each writes s (len bytes, which may hold NULs) as
 * ONE value of its format into buf (cap bytes; NUL-terminated whenever
 * cap > 0) and returns the length of the whole quoted text, as snprintf
 * does (buf held it all when the return is below cap), or -1 when the
 * format cannot hold s.
 *
 *   nutate_quote_ini      a value after "key = " that inih reads back as
 *                         one value: written as it is when inih would
 *                         return it unchanged (no control character, no
 *                         blank at an end, no ';' or '#' at the start or
 *                         after a blank, no '"' first); otherwise in
 *                         double quotes with \" \\ \n \r \t and \xHH
 *                         for the other control characters (\x00 for a
 *                         NUL) and for ';' and '#' (inih would take
 *                         " ;" for a comment even inside quotes).  A value that does not
 *                         start with '"' is never quoted, so a backslash
 *                         in a plain value is only a backslash.
 *   nutate_quote_csv      an RFC 4180 cell: in double quotes, with '"'
 *                         doubled, when it holds a comma, a quote, a CR
 *                         or LF, or a blank at an end; -1 for a NUL.
 *   nutate_quote_gnuplot  a gnuplot double-quoted string (always quoted):
 *                         \" \\ \n \t, and octal escapes for the other
 *                         control characters and for '`' (gnuplot runs
 *                         `command` even inside double quotes); -1 for a
 *                         NUL. */
NUTATE_API int nutate_quote_ini(char *buf, size_t cap, const char *s,
				size_t len);
NUTATE_API int nutate_quote_csv(char *buf, size_t cap, const char *s,
				size_t len);
NUTATE_API int nutate_quote_gnuplot(char *buf, size_t cap, const char *s,
				    size_t len);

/* ---- writing numbers ---------------------------------------------------- */

/* Numbers as the library's result files write them, in an eighth of
 * printf's instructions or less.  Each writes into buf (cap bytes,
 * NUL-terminated whenever cap > 0) and returns the length of the whole
 * text, as snprintf does.
 *
 *   nutate_format_g         exactly what snprintf(buf, cap, "%.*g",
 *                           precision, x) writes in the C locale.
 *   nutate_format_f         exactly what "%.*f" with decimals writes.
 *   nutate_format_shortest  the fewest significant digits that strtod
 *                           reads back as x exactly (of those, the
 *                           nearest to x): fixed notation for decimal
 *                           exponents -4 to 15 ("0.1", "40.917841066",
 *                           "1234567"), else %g's ("1e+16", "2.5e-07");
 *                           "-0" for minus zero, "inf", "-inf", "nan".
 *
 * Between about 1e-38 and 1e18 the digits come from exact integer
 * arithmetic (the double times a power of ten, in at most 192 bits);
 * other numbers (and precisions over 17) go to snprintf.  The text is
 * the same either way, in every rounding case.
 *
 * nutate_round_g and nutate_round_f return the number such a text reads
 * back as (strtod of it, rounding to nearest), without the text: what a
 * file that holds x in that format says, whatever rounding the program
 * set. */
NUTATE_API int nutate_format_g(char *buf, size_t cap, double x,
			       int precision);
NUTATE_API int nutate_format_f(char *buf, size_t cap, double x, int decimals);
NUTATE_API int nutate_format_shortest(char *buf, size_t cap, double x);
NUTATE_API double nutate_round_g(double x, int precision);
NUTATE_API double nutate_round_f(double x, int decimals);

/* fn(arg) as the library's own calls run: the calling thread in the C
 * locale (a decimal point for strtod and printf, whatever locale the
 * program set) and rounding to nearest, and as before again after; what
 * fn returns.  For an application on the library that reads or writes
 * numbers itself. */
NUTATE_API int nutate_in_library_scope(int (*fn)(void *arg), void *arg);

/* The nearest of candidates[0..n) to word (for "did you mean"), or NULL
 * when none is close. */
NUTATE_API const char *nutate_suggest(const char *word,
				      const char *const *candidates, size_t n);
/* The words that suggest it, as the library's messages do, for a "%s"
 * after the unknown name: "" when near is NULL, else sep, "did you mean
 * ", near set off by quote ('[': [near], a section; '\'': 'near') and
 * "?"; a sep that ends in '(' is closed after the '?'.  Into buf (len
 * bytes, cut when full), which is returned ("" for a NULL buf or len
 * 0):
 *   nutate_did_you_mean(b, n, "; ", '\'', "step")  "; did you mean 'step'?" */
NUTATE_API const char *nutate_did_you_mean(char *buf, size_t len,
					   const char *sep, char quote,
					   const char *near);

/* ---- the context: plugins ----------------------------------------------- */

typedef struct nutate_context nutate_context;

/* A plugin log message: level NT_LOG_ERROR, NT_LOG_WARN or NT_LOG_INFO
 * (NT_LOG_DEBUG messages are not passed on).  Called on the thread that
 * builds or flies the model. */
typedef void (*nutate_log_fn)(void *user, int level, const char *plugin,
			      const char *message);

typedef struct nutate_context_options {
	/* Directories searched for plugin files, colon-separated, before the
	 * default path; NULL: none. */
	const char *plugin_path;
	/* 0: after plugin_path, also $NUTATE_PLUGIN_PATH, the build tree next
	 * to the running program (<build>/plugins) and the install directory
	 * (<libdir>/nutate-<ABI major>); 1: plugin_path only. */
	int no_default_path;
	/* Plugin log messages; NULL drops them. */
	nutate_log_fn log;
	void *log_user;
} nutate_context_options;

/* Scan the search path: every *.so is opened once and its descriptors
 * checked (ABI version, struct sizes, kind, parameter table).  A file that
 * fails is kept as "broken" with its reason, not an error.  opt may be
 * NULL (the default path, no log). */
NUTATE_API int nutate_context_new(nutate_context **out,
				  const nutate_context_options *opt,
				  nutate_error *err);
/* After every model built from it is freed.  Accepts NULL. */
NUTATE_API void nutate_context_free(nutate_context *ctx);

/* Only plugin messages of at most `level` (NT_LOG_ERROR .. NT_LOG_INFO)
 * reach the log callback; the default is NT_LOG_INFO.  Messages above it
 * are dropped before they are even formatted.  Set it before the context
 * is shared between threads. */
NUTATE_API void nutate_context_set_log_level(nutate_context *ctx, int level);

typedef struct nutate_plugin_info {
	const char *name, *version, *doc, *file;
	nt_kind kind;
	const char *kind_name;     /* "formulation", "atmosphere", ... */
	const nt_param *params;    /* ended by { NULL }; never NULL */
	unsigned abi_major, abi_minor; /* the plugin ABI it was built for */
} nutate_plugin_info;

/* The plugins found, in search-path order: the directories in turn, the
 * files of each by name, a file's plugins in its own order (the first of
 * a name wins). */
NUTATE_API size_t nutate_plugin_count(const nutate_context *ctx);
NUTATE_API int nutate_plugin_get(const nutate_context *ctx, size_t i,
				 nutate_plugin_info *out);
/* The plugin called name, or NT_EINVAL with a message that suggests the
 * nearest names and counts broken files, or, when a broken file of the
 * search path declares name, says that file and why it was refused. */
NUTATE_API int nutate_plugin_find(const nutate_context *ctx, const char *name,
				  nutate_plugin_info *out, nutate_error *err);
/* The i-th plugin (from 0) of the file at path, which must hold a '/'
 * (./my_atmosphere.so), opened and checked as a config's `plugin = PATH`
 * is, once however often it is named: NT_EINVAL with the reason when the
 * file is refused, or past its last plugin.  As a path in a config, it
 * is that file's plugin even when the search path has one of its name;
 * out stays valid until the context is freed. */
NUTATE_API int nutate_plugin_file(nutate_context *ctx, const char *path,
				  size_t i, nutate_plugin_info *out,
				  nutate_error *err);
/* Files that could not be used: "file: reason". */
NUTATE_API size_t nutate_broken_count(const nutate_context *ctx);
NUTATE_API const char *nutate_broken_get(const nutate_context *ctx, size_t i);
/* The "file: reason" of a broken file of the search path that declares a
 * plugin called name (its descriptors up to the one refused, as far as
 * they can be read), or NULL.  Valid until the context is freed. */
NUTATE_API const char *nutate_broken_find(const nutate_context *ctx,
					  const char *name);
/* The directories searched, in order. */
NUTATE_API size_t nutate_search_dir_count(const nutate_context *ctx);
NUTATE_API const char *nutate_search_dir_get(const nutate_context *ctx,
					     size_t i);

/* ---- describing sections ---------------------------------------------- */

/* A section whose keys are declared by a parameter table: the core's own
 * ([simulation] [planet] [vehicle] [initial] [output]) and those of the
 * applications built on the library ([dispersion], [study], ...). */
typedef struct nutate_section_info {
	const char *name;
	const nt_param *params; /* ended by { NULL } */
	const char *doc;
} nutate_section_info;

/* Declare a section that an application built on the library reads
 * itself, e.g. [dispersion] (a name "NAME.*" declares the family
 * [NAME.x]): models then accept it, and describe lists it.  Declare before
 * the context is shared between threads; the table must outlive ctx.
 * NT_EINVAL for a name declared already, and for one of the sections the
 * model reads itself (a core section, [atmosphere], [formulation.NAME],
 * a plugin's built on another, or a family of those). */
NUTATE_API int nutate_context_declare(nutate_context *ctx,
				      const nutate_section_info *section,
				      nutate_error *err);
NUTATE_API size_t nutate_declared_count(const nutate_context *ctx);
NUTATE_API const nutate_section_info *nutate_declared_get(
	const nutate_context *ctx, size_t i);

/* The core's sections, ended by an entry whose name is NULL. */
NUTATE_API const nutate_section_info *nutate_core_sections(void);
/* "number with a unit", "choice", ... */
NUTATE_API const char *nutate_param_type_name(nt_ptype type);

/* ---- units ---------------------------------------------------------------- */

/* Parse n numbers and a unit ("12000 ft/s", "1/16 s", "8 63.9 64 slug*ft^2")
 * whose dimension is that of `unit`, into si[0..n).  A bare number is
 * taken for a plain (dimensionless) value, and for 0; for a dimensional
 * one it is an error that names the dimension and `unit` ("'500000' has
 * no unit, but the value is a length: ... '500000 ft'").  Numbers are
 * decimal or a fraction "a/b"; hexadecimal, nan, inf and a number no
 * double holds (1e400, and 1e-400, which is not 0 as written) are
 * refused by name.
 * *rest (may be NULL) is set past what was read; without rest, trailing
 * text is an error. */
NUTATE_API int nutate_quantity_parse(const char *text, const char *unit,
				     double *si, size_t n, const char **rest,
				     nutate_error *err);
/* The i-th unit nutate knows by name ("m", "km", ..., "ft", ...; NULL
 * past the last): with nutate_unit_factor and nutate_unit_dimension, the
 * table of units a config may use and combine. */
NUTATE_API const char *nutate_unit_name(size_t i);
/* SI per `unit` ("ft" -> 0.3048), or NT_EINVAL for an unknown unit.  In
 * the unit functions here "" and "1" (the unit of a plain number in
 * nutate_columns()) are a plain number's unit. */
NUTATE_API int nutate_unit_factor(const char *unit, double *si_per_unit,
				  nutate_error *err);
/* The same, and the unit must be of the dimension of `like` (a unit
 * expression; "" dimensionless): "'ft' is a length, expected a speed". */
NUTATE_API int nutate_unit_factor_like(const char *unit, const char *like,
				       double *si_per_unit, nutate_error *err);
/* The SI unit of unit's dimension ("ft/s" -> "m/s", "slug*ft^2" ->
 * "kg*m^2", "deg" -> "rad", "" for a plain number) into buf (cap bytes),
 * as snprintf: the text that writes a number in SI with its unit.  -1 for
 * an unknown unit, with err. */
NUTATE_API int nutate_unit_si(const char *unit, char *buf, size_t cap,
			      nutate_error *err);
/* A person's name for the dimension of unit ("speed", "inertia", ...,
 * "dimensionless"), into buf; NULL for an unknown unit. */
NUTATE_API const char *nutate_unit_dimension(const char *unit, char *buf,
					     size_t len);

/* ---- documents ------------------------------------------------------------ */

typedef struct nutate_doc nutate_doc;

/* Read a config file (or any file of the same form: a study file, a
 * baseline); errors name the file and line ("PATH: cannot read file:
 * why"), not what the file is for, which the caller may add. */
NUTATE_API int nutate_doc_read(nutate_doc **out, const char *path,
			       nutate_error *err);
/* Parse text as if it were the file `name` (named in messages). */
NUTATE_API int nutate_doc_parse(nutate_doc **out, const char *name,
				const char *text, nutate_error *err);
NUTATE_API int nutate_doc_copy(nutate_doc **out, const nutate_doc *doc,
			       nutate_error *err);
NUTATE_API void nutate_doc_free(nutate_doc *doc); /* accepts NULL */

/* The file name given to read or parse. */
NUTATE_API const char *nutate_doc_name(const nutate_doc *doc);

/* "section.key=value", as `nutate run -s`: the section may contain dots
 * (the key is after the last one); a key the document has once is
 * replaced, a key it lacks is added; a key it has several times is an
 * error (edit those with nutate_doc_remove and nutate_doc_add).
 * These and the calls below refuse (NT_EINVAL) what the document's text
 * (nutate_doc_text) could not hold, so that it reads back as the same
 * document: a control character but a tab, a ']' in a section name, a
 * key that holds '=' or ':' or starts with ';', '#' or '[', and a value
 * with a ';' after a blank (a comment's start). */
NUTATE_API int nutate_doc_assign(nutate_doc *doc, const char *assignment,
				 nutate_error *err);
/* The same for an assignment written in another file, at file:line
 * (line >= 1): a study's or a manifest's "set = section.key=value".  The
 * entry keeps that place, so that every message about its value names
 * file:line (nutate_doc_where) where an assignment of nutate_doc_assign
 * is named "-s section.key=value"; like those it is set on top of the
 * document, and a model's provenance lists it among the overrides.
 * file NULL is nutate_doc_assign. */
NUTATE_API int nutate_doc_assign_at(nutate_doc *doc, const char *assignment,
				    const char *file, int line,
				    nutate_error *err);
/* The same with the parts apart. */
NUTATE_API int nutate_doc_set(nutate_doc *doc, const char *section,
			      const char *key, const char *value,
			      nutate_error *err);
/* Append one more occurrence of a (repeatable) key. */
NUTATE_API int nutate_doc_add(nutate_doc *doc, const char *section,
			      const char *key, const char *value,
			      nutate_error *err);
/* The same for a value written at file:line (line >= 1) of another file,
 * as nutate_doc_assign_at: messages name that place.  file NULL is
 * nutate_doc_add. */
NUTATE_API int nutate_doc_add_at(nutate_doc *doc, const char *section,
				 const char *key, const char *value,
				 const char *file, int line,
				 nutate_error *err);
/* Remove every occurrence of section.key; key NULL removes the section
 * with all its keys.  Returns how many entries went. */
NUTATE_API size_t nutate_doc_remove(nutate_doc *doc, const char *section,
				    const char *key);
/* Each section of overlay replaces the section of the same name in doc
 * (or is added); entries keep the overlay's file and line.  overlay may
 * be doc itself: it is then overlaid as a copy of itself would be. */
NUTATE_API int nutate_doc_overlay(nutate_doc *doc, const nutate_doc *overlay,
				  nutate_error *err);

/* A value continued on indented lines reaches the document as one entry
 * per line, all of the same key.  Join each continuation line's entry
 * into the entry before it, separated by a blank, except for the keys in
 * list_keys (NULL-terminated, may be NULL), whose entries each stand for
 * one value of a list.  A key written again on a line of its own is not
 * a continuation: it stays a second entry (nutate_doc_check then calls
 * it given twice). */
NUTATE_API int nutate_doc_join_continuations(nutate_doc *doc,
					     const char *const *list_keys,
					     nutate_error *err);

/* Reading: sections in file order, and entries in file order. */
NUTATE_API size_t nutate_doc_section_count(const nutate_doc *doc);
NUTATE_API const char *nutate_doc_section_name(const nutate_doc *doc,
					       size_t i);
/* The line of the i-th section's header ("[name]") in the file it was
 * read from, so that a section with no keys can be named too; 0 for a
 * section made through the API (set, add, assign), and past the end. */
NUTATE_API int nutate_doc_section_line(const nutate_doc *doc, size_t i);
NUTATE_API int nutate_doc_has_section(const nutate_doc *doc,
				      const char *section);
/* How often section.key appears, and the i-th value (NULL past the end). */
NUTATE_API size_t nutate_doc_count(const nutate_doc *doc, const char *section,
				   const char *key);
NUTATE_API const char *nutate_doc_get(const nutate_doc *doc,
				      const char *section, const char *key,
				      size_t i);

typedef struct nutate_doc_entry {
	const char *section, *key, *value;
	const char *file; /* where it was read (or assigned: nutate_doc_assign_at) */
	int line;         /* 0: set through the API without a place (-s) */
} nutate_doc_entry;

NUTATE_API size_t nutate_doc_entry_count(const nutate_doc *doc);
NUTATE_API int nutate_doc_entry_get(const nutate_doc *doc, size_t i,
				    nutate_doc_entry *out);
/* "file:line" of section.key's first occurrence (or "-s section.key=value"
 * for an override without a place, or the file name when absent), into
 * buf. */
NUTATE_API const char *nutate_doc_where(const nutate_doc *doc,
					const char *section, const char *key,
					char *buf, size_t len);
/* The document as INI text (malloc'ed; free() it), sections in order. */
NUTATE_API char *nutate_doc_text(const nutate_doc *doc);

/* Validate section against a parameter table, as the core validates its
 * own and every plugin's: unknown keys (with the nearest suggested),
 * duplicates, missing required keys, values that do not parse, wrong
 * units, values out of range.  owner names the table in messages. */
NUTATE_API int nutate_doc_check(const nutate_doc *doc, const char *section,
				const nt_param *params, const char *owner,
				nutate_error *err);

/* The plugin whose parameters [section] of doc holds, found as a model
 * built from doc would load it, without building one: for [atmosphere],
 * [aero], [policy], [mass] and [formulation.NAME], the plugin its
 * `plugin` key names (by name on the search path, or in the file of a
 * path: that file's first plugin of the section's kind); for
 * [SECTION.KEY], the section of a plugin built on another, the plugin
 * that [SECTION]'s plugin's parameter KEY names (its value in doc, or its
 * default), of that parameter's kind.  NT_EINVAL with a message naming
 * the config's place when the section is none of these, gives no plugin,
 * or names one that is missing or of another kind.  out stays valid until
 * the context is freed. */
NUTATE_API int nutate_section_plugin(nutate_context *ctx,
				     const nutate_doc *doc,
				     const char *section,
				     nutate_plugin_info *out,
				     nutate_error *err);

/* ---- models -------------------------------------------------------------- */

typedef struct nutate_model nutate_model;

/* Validate doc and build the model: every section checked against its
 * table, every plugin found in ctx and created, and what a flight would
 * refuse at t = 0 checked (docs/reliability.md, "Exit status": the stop
 * altitude below the start, a reachable event tolerance, a guard on Mach
 * with a speed of sound, a step count within max_steps).  Nothing is
 * flown.  Sections the core does not know are an error, except those
 * declared to the context with nutate_context_declare(). */
NUTATE_API int nutate_model_new(nutate_model **out, nutate_context *ctx,
				const nutate_doc *doc, nutate_error *err);
NUTATE_API void nutate_model_free(nutate_model *m); /* accepts NULL */

/* The document the model was built from, with every nutate_model_set and
 * nutate_model_set_real so far: the numbers set by nutate_model_set_real
 * are written into it when it is asked for, so ask again after a change
 * rather than keep the pointer (it stays valid until the model is freed,
 * but its text is only brought up to date by this call). */
NUTATE_API const nutate_doc *nutate_model_doc(const nutate_model *m);

/* Change section.key to value (text, as in a config file) between
 * flights.  The section is validated again; a core section is re-read,
 * a plugin's section re-creates that plugin only ([vehicle] and [planet]
 * re-create every plugin: plugins may keep what they read of them).
 * On failure the model, and its document, are unchanged. */
NUTATE_API int nutate_model_set(nutate_model *m, const char *section,
				const char *key, const char *value,
				nutate_error *err);
/* The same for a number already in SI: component `component` of a vector
 * key (0 for a scalar), no text to format.  Range checks still apply.
 * The model's document then holds the whole value as SI text that reads
 * back as exactly these numbers (3688.08 as "3688.08 m/s", 12100 * 0.3048
 * as "3688.0800000000004 m/s"), so that a later nutate_model_set of the
 * same section keeps it. */
NUTATE_API int nutate_model_set_real(nutate_model *m, const char *section,
				     const char *key, size_t component,
				     double si, nutate_error *err);

/* One number for nutate_model_set_reals: component `component` (0 for a
 * scalar) of section.key, in SI. */
typedef struct nutate_real {
	const char *section, *key;
	size_t component;
	double si;
} nutate_real;

/* nutate_model_set_real for values[0..n) at once (a later value of the
 * same key wins): each section is validated and read again once, and
 * each plugin re-created at most once, however many of its values
 * change.  On failure the model is unchanged and err names the value or
 * the section that was refused. */
NUTATE_API int nutate_model_set_reals(nutate_model *m,
				      const nutate_real *values, size_t n,
				      nutate_error *err);

/* What the model holds, for messages and summaries. */
typedef struct nutate_model_info {
	const char *config;       /* the document's name */
	const char *integrator;   /* [simulation] integrator */
	const char *policy;       /* the policy plugin's name */
	size_t n_formulations;    /* [formulation.NAME] sections */
	const char *output_dir;   /* [output] directory */
	int imperial;             /* [output] units = imperial */
	double stop_altitude;     /* m */
	nt_planet planet;
	nt_vehicle vehicle;
} nutate_model_info;

NUTATE_API void nutate_model_info_get(const nutate_model *m,
				      nutate_model_info *out);
/* NAME of the i-th [formulation.NAME], NULL past the end. */
NUTATE_API const char *nutate_model_formulation(const nutate_model *m,
						size_t i);

/* What made the model's results, as the INI section summary.ini ends with
 * (malloc'ed text starting with a blank line; free it with free(); NULL
 * when out of memory):
 *
 *   [provenance]
 *   nutate = 0.1.0                       this library's version
 *   date = 2026-12-16T22:40:05Z          now, UTC
 *   config_sha256 = e221...               of the text the document was read from
 *   removed_1 = atmosphere.density0      each key of that text taken out
 *   override_1 = initial.speed=12100 ft/s   each value set on top of it
 *   plugin.atmosphere = exponential 1.0 /path/exponential.so cb79...
 *   ...                                  each plugin: name version file SHA-256
 *
 * The overrides are every value the text the document was read from
 * does not give (config_sha256 covers that text): those of
 * nutate_doc_set, _add, _assign, their _at, nutate_model_set,
 * nutate_model_set_real(s) (these as SI text) and the keys of the
 * sections nutate_doc_overlay put in, in the document's order (a key the
 * text has keeps its place there; one it lacks comes after the text's).
 * The removed keys are those of the text that nutate_doc_remove (or
 * nutate_doc_overlay, replacing their section) took, each once, also
 * when a value had been set over them: the text without them, then the
 * overrides, make the model's document again.  The plugin files' digests
 * are read once per context. */
NUTATE_API char *nutate_model_provenance(nutate_model *m);

/* The context the model was built in (nutate_model_new's ctx). */
NUTATE_API nutate_context *nutate_model_context(const nutate_model *m);

/* The state every flight of the model starts from (t = 0), as [initial]
 * and [planet] give it, in the canonical variables: before a formulation
 * represents it, so it may differ in the last bits from the state of a
 * flight's first row. */
NUTATE_API void nutate_model_initial_state(const nutate_model *m,
					   nt_canonical *out);

/* ---- flights ------------------------------------------------------------- */

typedef enum nutate_status {
	NUTATE_COMPLETED = 0,   /* reached the ground (or end_time) */
	NUTATE_UNSTABLE = 1,    /* stopped: the integration diverged */
	NUTATE_FAILED = 2,      /* a fatal plugin status, max_time, a file */
	NUTATE_INTERRUPTED = 3, /* the stop flag was set */
} nutate_status;

/* "completed", "unstable", "failed", "interrupted". */
NUTATE_API const char *nutate_status_name(nutate_status s);

/* What the body sees at one instant (SI; angles in rad). */
typedef struct nutate_conditions {
	double altitude, latitude, longitude; /* m; geodetic, earth-fixed */
	double speed;             /* relative to the earth */
	double flight_path_angle; /* of the earth-relative velocity */
	double inertial_speed;
	double velocity_ned[3];   /* earth-relative, north east down */
	double euler[3];          /* yaw pitch roll, 3-2-1 from NED */
	double gravity;           /* |g| without the centrifugal term */
	double position_fixed[3]; /* earth-fixed (ECEF) position */
	nt_atmosphere air;
	double velocity_body[3];  /* air-relative, body axes */
	double air_speed, alpha, theta_v; /* alpha: total angle of attack */
	double dynamic_pressure, mach; /* mach 0 without a speed of sound */
	int has_aero;             /* aero: 0 when it could not be evaluated */
	nt_aero_loads aero;       /* body axes, N and N m */
} nutate_conditions;

/* The state at one instant: a located event, the impact, a trajectory
 * row. */
typedef struct nutate_event {
	char name[64];        /* event name ("turbulence"); "" for a row */
	double t;             /* s */
	nt_canonical state;   /* P V q omega, geocentric inertial */
	nutate_conditions env;
	double downrange;     /* m, over the surface from the start */
	char formulation[64]; /* the formulation instance flying */
	double step;          /* s, the step that ended here */
	/* J/m^2: the Sutton-Graves stagnation-point heating integrated
	 * with the state so far ([vehicle] nose_radius; 0 without one) */
	double heat_load;
	/* The body's mass properties here: [vehicle]'s, or those a [mass]
	 * plugin gives at this time and heat load (mass, inertia about the
	 * centre of mass and its inverse, the centre of mass in body axes;
	 * length and diameter are [vehicle]'s). */
	nt_vehicle body;
} nutate_event;

typedef struct nutate_flight {
	nutate_status status;
	char message[600];     /* why it did not complete, "" when it did */
	int impacted;          /* reached [simulation] stop_altitude */
	nutate_event impact;
	int has_final;         /* 0 when the run failed before it started */
	nutate_event final;    /* the last accepted state */
	nutate_event *events;  /* every located event but the impact */
	size_t n_events, cap_events;
	unsigned long rhs_evaluations, steps, rejected_steps;
	unsigned long rereferences, switches; /* formulation re-entries */
	double wall_time, cpu_time; /* s, of the flight (the calling thread) */
} nutate_flight;

/* The first event named name, or NULL. */
NUTATE_API const nutate_event *nutate_flight_event(const nutate_flight *f,
						   const char *name);
/* Free the events and zero f; the flight can be flown into again (NULL:
 * nothing). */
NUTATE_API void nutate_flight_clear(nutate_flight *f);

/* The trajectory, row by row, as the flight goes: at every output
 * interval and at every event.  Either callback may be NULL.  A non-zero
 * return stops the flight as failed with err's message. */
typedef struct nutate_observer {
	/* The whole record of the row. */
	int (*event)(void *user, const nutate_event *row, nutate_error *err);
	/* The row as numbers in SI, one per column of nutate_columns(). */
	int (*values)(void *user, const double *values, size_t n,
		      nutate_error *err);
	void *user;
	double interval; /* s between rows; 0: the model's [output] interval */
	int every_step;  /* 1: a row at every accepted step instead */
} nutate_observer;

typedef struct nutate_column {
	const char *name, *unit; /* "altitude", "m" */
	const char *doc;
} nutate_column;

/* The columns of nutate_observer.values, in order; *n gets how many. */
NUTATE_API const nutate_column *nutate_columns(size_t *n);
/* The columns trajectory.csv can hold (`[output] columns`), in the
 * default order; the last seven are those `[output] amplitudes` adds.
 * The i-th column's name, with its unit in the file (imperial: 1 for
 * `units = imperial`; "" for a text column) and what it is; NULL when i
 * is past the last. */
NUTATE_API const char *nutate_trajectory_column(size_t i, int imperial,
						const char **unit,
						const char **doc);
/* A row's values in trajectory.csv's units (the model's [output] units),
 * one per nutate_trajectory_column(), whatever [output] columns chooses:
 * NaN where the file has an empty cell (what the run cannot give) and
 * for the text columns. */
NUTATE_API void nutate_trajectory_values(const nutate_model *m,
					 const nutate_event *row,
					 double *values);
/* A row's values, as the observer gets them: n of nutate_columns(). */
NUTATE_API void nutate_event_values(const nutate_model *m,
				    const nutate_event *row, double *values);

typedef struct nutate_fly_options {
	const nutate_observer *observer; /* NULL: none */
	/* Polled at every evaluation and every event-location iteration;
	 * set (e.g. from a signal handler) to stop the flight as interrupted
	 * at its last accepted state.  NULL: never. */
	const volatile sig_atomic_t *stop;
	/* Write trajectory.csv and summary.ini there, as `nutate run` does
	 * (NULL: no files), at the model's [output] interval whatever the
	 * observer's.  The directory is created, and locked for the flight
	 * (DIR/.nutate.lock): a flight into a directory another one holds
	 * fails with NT_EINVAL. */
	const char *output_dir;
	/* Nonzero: record no located event but the impact (out->events
	 * stays empty).  The events still happen (guards' sides, regimes,
	 * bands); what is saved is computing their records, for a caller
	 * that reads the impact alone, as a campaign does.  Ignored when the
	 * flight writes files or an observer takes rows: those hold every
	 * event. */
	int skip_events;
} nutate_fly_options;

/* Fly the model from its initial state into *out (which the caller
 * clears with nutate_flight_clear; out is emptied first, whatever the
 * call returns, so that clearing it is always safe).  Returns 0 when the
 * flight completed, 1 when it did not (out->status and out->message say
 * why).  NT_EINVAL
 * with err, and nothing flown, for an observer interval below 0 or NaN,
 * and with output_dir when the directory cannot be made or written, or
 * another flight holds it; NT_EFAIL with err when a file could not be
 * finished after the flight (out holds the flight; a completed one is
 * then marked failed).  opt may be NULL. */
NUTATE_API int nutate_model_fly(nutate_model *m,
				const nutate_fly_options *opt,
				nutate_flight *out, nutate_error *err);

/* The files a flight with an output_dir may leave there, by name: its
 * results (trajectory.csv, summary.ini), the names they are written
 * under until they are complete (trajectory.partial.csv,
 * summary.ini.tmp) and the lock (.nutate.lock); the i-th, NULL when i is
 * past the last.  A flight writes nothing else there: a program that
 * clears the directory of a flight removes these, then the directory.
 * (A flight removes those an earlier one left but the lock, which it
 * holds.) */
NUTATE_API const char *nutate_output_file(size_t i);

#ifdef __cplusplus
}
#endif

#endif
