/* config.h - validated views of INI sections.  A section is checked
 * against a declared parameter table (the core's own for [simulation],
 * [vehicle], ...; a plugin's for its section) before anyone reads it:
 * unknown keys (with the nearest valid key suggested), duplicates, missing
 * required keys, values that do not parse, wrong units and out-of-range
 * values are all reported here, naming file, line, section and key. */
#ifndef NUTATE_CONFIG_H
#define NUTATE_CONFIG_H

#include "ini_file.h"
#include "nutate/plugin.h"

#define NT_MAX_VECTOR 16

/* Build the view of `section` for `params`.  `owner` names the table in
 * messages (e.g. "plugin 'fixed'"); `extra_key` is one more key the caller
 * reads itself (e.g. "plugin"), or NULL. */
int nt_config_build(nt_config **out, nt_ini *ini, const char *section,
		    const nt_param *params, const char *owner,
		    const char *extra_key, nt_err *err);
void nt_config_free(nt_config *cfg);

/* The numbers v of parameter p (its count of them) in SI as text,
 * "3688.0800000000004 m/s": each with the fewest digits that read back,
 * then the SI unit of p's kind (factor 1, so the text reads back as
 * exactly v). */
#define NT_SI_TEXT_MAX (NT_MAX_VECTOR * 26 + 80)
void nt_si_text(const nt_param *p, const double *v, char *buf, size_t len);

/* What nt_config_set_real changed: the number a component had, and
 * whether the key was already set as a number (stale) then. */
typedef struct nt_real_undo {
	size_t k, component; /* the table's key, and the component */
	double v;
	int stale;
} nt_real_undo;

/* Change component `component` of the number (or vector) `key` to si,
 * which must be in the declared range; *undo (may be NULL) gets what it
 * replaced.  The text in the INI stays as it was. */
int nt_config_set_real(nt_config *c, const char *key, size_t component,
		       double si, nt_real_undo *undo, nt_err *err);
/* Put back what nt_config_set_real replaced: the number, and the key's
 * text as the INI's again when it was before (a refused change leaves
 * no trace in the document). */
void nt_config_undo_real(nt_config *c, const nt_real_undo *undo);

/* Point c's texts at its INI's entries again after they changed (a value
 * replaced, entries added); the numbers stay as they are. */
void nt_config_relink(nt_config *c);

/* The keys whose numbers nt_config_set_real changed since the last
 * nt_config_clear_stale: key k of the table (0 <= k <
 * nt_config_param_count), or NULL when it is not one. */
const char *nt_config_stale_key(const nt_config *c, size_t k);
size_t nt_config_param_count(const nt_config *c);
void nt_config_clear_stale(nt_config *c);

/* The table c was validated against. */
const nt_param *nt_config_params(const nt_config *c);

/* "number with a unit", "choice", ... */
const char *nt_ptype_name(nt_ptype t);

/* Check a declared table (loader, before create): keys unique and
 * non-empty, units known, defaults valid and in range, enums with choices. */
int nt_params_check(const nt_param *params, nt_err *err);

/* "file:line" or "-s" for an entry, into buf. */
const char *nt_config_where(const nt_ini *ini, const nt_ini_entry *e,
			    char *buf, size_t len);
/* "file:line" of section's header (where a key it lacks would go), or
 * the file alone when it has none, into buf. */
const char *nt_config_section_where(const nt_ini *ini, const char *section,
				    char *buf, size_t len);

/* names[0..n) (up to a NULL one: n may be SIZE_MAX) as "a, b, c" into
 * buf (len > 0 bytes; cut when it is full). */
void nt_list_names(const char *const *names, size_t n, char *buf,
		   size_t len);

/* Host-table accessors (see nt_host in plugin.h). */
int nt_config_get_real(const nt_config *c, const char *key, double *out);
int nt_config_get_vector(const nt_config *c, const char *key, double *out,
			 size_t n);
int nt_config_get_int(const nt_config *c, const char *key, long *out);
int nt_config_get_bool(const nt_config *c, const char *key, int *out);
const char *nt_config_get_string(const nt_config *c, const char *key);
size_t nt_config_count(const nt_config *c, const char *key);
const char *nt_config_get_string_at(const nt_config *c, const char *key,
				    size_t i);
/* Repeatable keys (ABI 1.2): occurrence i, validated. */
int nt_config_get_real_at(const nt_config *c, const char *key, size_t i,
			  double *out);
int nt_config_get_vector_at(const nt_config *c, const char *key, size_t i,
			    double *out, size_t n);
int nt_config_get_int_at(const nt_config *c, const char *key, size_t i,
			 long *out);
int nt_config_get_bool_at(const nt_config *c, const char *key, size_t i,
			  int *out);
const char *nt_config_section(const nt_config *c);
/* The instance the model made of a section's NT_P_PLUGIN key (ABI 1.4):
 * what host->get_plugin hands a plugin. */
typedef struct nt_config_child {
	const char *key;
	const nt_instance *inst;
} nt_config_child;
/* Attach them to c (the model owns them; c only points). */
void nt_config_set_children(nt_config *c, const nt_config_child *children,
			    size_t n);
/* The instance of key, or NULL. */
const nt_instance *nt_config_child_instance(const nt_config *c,
					   const char *key);

/* What host->refuse_key does (ABI 1.11): mark key's value (occurrence i
 * of a repeatable key, 0 of another) as the one create() refused.  0, or
 * NT_EINVAL when c declares no such key or occurrence. */
int nt_config_refuse_key(const nt_config *c, const char *key, size_t i);
/* The value marked refused, named as a value the core refuses is
 * ("file:line: [section] key = value", or the -s that set it), into
 * buf, and the mark cleared; NULL when none is marked. */
const char *nt_config_take_refusal(const nt_config *c, char *buf,
				   size_t len);

/* The file and line of a key, for messages by the caller ("file:line");
 * of its section's header when the key is not given. */
const char *nt_config_key_where(const nt_config *c, const char *key,
				char *buf, size_t len);

#endif
