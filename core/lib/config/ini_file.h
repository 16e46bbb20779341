/* ini_file.h - the raw INI file: every (section, key, value) with the line it
 * came from, in file order, read with inih.  Command-line overrides
 * (-s section.key=value) are applied here, before any validation, so that
 * they pass through exactly the same checks as the file. */
#ifndef NUTATE_INI_FILE_H
#define NUTATE_INI_FILE_H

#include <stddef.h>

#include "nutate/plugin.h"

typedef struct nt_ini_entry {
	char *section, *key, *value;
	int line;      /* 0 for a -s override */
	int used;      /* set by validation: the key was declared */
	/* The file of an assignment written elsewhere than the document (a
	 * study's or a manifest's set = line, nt_ini_override_at), line
	 * being its line there; NULL for the document's own entries. */
	char *file;
	/* Read from an indented line after a key: inih's continuation of
	 * that key's value (nutate_doc_join_continuations joins these, and
	 * only these, into the entry before). */
	int continued;
	/* Read from the document's text, and still that key there when
	 * nt_ini_set has replaced its value (see nt_ini.removed). */
	int of_text;
} nt_ini_entry;

/* A key of the document's text that it no longer has (see nt_ini). */
typedef struct nt_ini_removed {
	char *section, *key;
} nt_ini_removed;

/* A section that came from another file than the document's own (an
 * overlay's), by name: its lines are that file's. */
typedef struct nt_ini_origin {
	char *section, *file;
} nt_ini_origin;

typedef struct nt_ini {
	char *file; /* path as given, or "<built-in default>" */
	char sha256[65]; /* of the text it was read from ("" if none) */
	nt_ini_entry *entries;
	size_t n, cap;
	char **sections; /* distinct section names, file order */
	int *section_lines;
	size_t n_sections;
	nt_ini_origin *origins;
	size_t n_origins;
	/* Each key of the text the document was read from (of_text) that
	 * nt_ini_remove (or an overlay replacing its section) took, once
	 * each, in the order they went: what the text gives that the
	 * document no longer has, for the provenance.  removed_lost: a name
	 * could not be kept (out of memory). */
	nt_ini_removed *removed;
	size_t n_removed;
	int removed_lost;
} nt_ini;

/* At most this many entries in one document (every key = value, also
 * those added later): lookups are linear, so a bound keeps them cheap. */
#define NT_INI_MAX_ENTRIES 10000

/* Read a file (path) or, when text is not NULL, a string named `path`.
 * Errors name the file and line.  A file must be a regular file of at
 * most NT_MAX_CONFIG_BYTES (files.h); a line holds no NUL byte, no
 * control character but a tab (and the CR of a CRLF end), and no
 * byte-order mark (the file's first may start it); a section name has at
 * most 49 characters.  On failure *ini is empty (nothing to free). */
int nt_ini_read(nt_ini *ini, const char *path, const char *text, nt_err *err);

/* The same on len bytes at text, which may hold NULs (refused). */
int nt_ini_read_mem(nt_ini *ini, const char *path, const char *text,
		    size_t len, nt_err *err);

/* Apply "section.key=value" (the section may itself contain dots: the key
 * is after the last one).  A key not in the file is added. */
int nt_ini_override(nt_ini *ini, const char *assignment, nt_err *err);

/* The same for an assignment written at file:line (line > 0) of another
 * file than ini's: the entry keeps that place for messages, and still
 * counts as set on top of the document.  file NULL is nt_ini_override. */
int nt_ini_override_at(nt_ini *ini, const char *assignment, const char *file,
		       int line, nt_err *err);

/* nt_ini_add for a value written at file:line (line > 0) of another file
 * than ini's (file NULL: nt_ini_add). */
int nt_ini_add_at(nt_ini *ini, const char *section, const char *key,
		  const char *value, const char *file, int line, nt_err *err);

/* Replace the one value of section.key, or add it when absent (an error
 * when it appears several times).  The entry's line becomes 0.  Names
 * and values hold no control character but a tab (set, add, override). */
int nt_ini_set(nt_ini *ini, const char *section, const char *key,
	       const char *value, nt_err *err);
/* Append an entry (line 0). */
int nt_ini_add(nt_ini *ini, const char *section, const char *key,
	       const char *value, nt_err *err);
/* Remove every section.key (key NULL: the whole section); returns how
 * many entries went.  The names of those of the document's own text
 * (of_text) are kept in ini->removed. */
size_t nt_ini_remove(nt_ini *ini, const char *section, const char *key);
/* Each section of overlay replaces ini's of the same name, or is added;
 * it keeps the overlay's file and lines. */
int nt_ini_overlay(nt_ini *ini, const nt_ini *overlay, nt_err *err);
int nt_ini_copy(nt_ini *dst, const nt_ini *src, nt_err *err);

/* Number of entries of (section, key), and the i-th. */
size_t nt_ini_count(const nt_ini *ini, const char *section, const char *key);
nt_ini_entry *nt_ini_get(const nt_ini *ini, const char *section,
			 const char *key, size_t i);
int nt_ini_has_section(const nt_ini *ini, const char *section);

/* The line of section's header, 0 when it has none in a file (absent,
 * or made by -s). */
int nt_ini_section_line(const nt_ini *ini, const char *section);

/* The file whose line an entry's or a section's line is: an
 * assignment's own (nt_ini_override_at), an overlay's, or the document's. */
const char *nt_ini_entry_file(const nt_ini *ini, const nt_ini_entry *e);
const char *nt_ini_section_file(const nt_ini *ini, const char *section);
/* 1 when e is a line of the text the document was read from (its
 * SHA-256 covers it) as that text gives it, 0 when it was set on top of
 * it: an override, an assignment from another file, or a section an
 * overlay put in (even one of the same file's). */
int nt_ini_entry_from_text(const nt_ini *ini, const nt_ini_entry *e);

/* What makes name unfit to be a name in nutate's files (a section's or
 * a key's, a CSV cell): a blank or a control character (inih trims or
 * refuses them, a line would break), one of [ ] , ; # = " \ (a
 * section's end, a cell's end, a comment, inih's end of a key, a
 * quote), or one of `also`.  NULL when there is none; else buf, with the
 * first such character for a message: "'my key' holds a blank (0x20)"
 * ('?' for a name with a control character, which would break the
 * message's line). */
const char *nt_name_problem(const char *name, const char *also, char *buf,
			    size_t len);

void nt_ini_free(nt_ini *ini);

#endif
