/* ini_file.c - reading the INI file with inih, keeping line numbers. */
#include <errno.h>
#include <ini.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "files.h"
#include "ini_file.h"
#include "sha256.h"

/* inih (as Debian builds it) does not pass line numbers to the handler,
 * so the reader counts the lines it hands to inih.  The whole file is in
 * memory first (files.h: a regular file, at most NT_MAX_CONFIG_BYTES),
 * and every line is looked at before inih sees it: inih would stop a
 * line at a NUL byte without a word, keep a carriage return inside a
 * value, cut a section name to 49 characters and take an invisible
 * byte-order mark for part of a name. */
typedef struct reader {
	const char *p, *end; /* what is left of the text */
	int line;
	int bad_line;        /* the first line with a problem (0: none) */
	char bad[200];       /* what it is */
	nt_ini *ini;
	char section[64];    /* the section inih is in, as it names it */
	int keys;            /* keys read in it so far (inih: prev_name) */
	int indented;        /* the line read last begins with a blank */
} reader;

/* A line may be this long; inih's own buffer holds 197 characters, and a
 * longer `key = value` line is read here (long_entry). */
#define LINE_MAX_CHARS 4096

static int add_section(nt_ini *ini, const char *section, int line);
static void free_entry(nt_ini_entry *e);
static void forget_origin(nt_ini *ini, const char *section);

/* inih's section buffer (MAX_SECTION 50 in ini.c): longer names are cut. */
#define INIH_SECTION_MAX 49

static int problem(reader *rd, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* Note the first problem (the later ones are not reported). */
static int problem(reader *rd, const char *fmt, ...)
{
	if (rd->bad_line)
		return -1;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(rd->bad, sizeof rd->bad, fmt, ap);
	va_end(ap);
	rd->bad_line = rd->line;
	return -1;
}

static int is_bom(const char *p, const char *end)
{
	return end - p >= 3 && (unsigned char)p[0] == 0xEF &&
	       (unsigned char)p[1] == 0xBB && (unsigned char)p[2] == 0xBF;
}

/* The bytes of one line (len, without its newline): a config is text.
 * A carriage return may only end the line (CRLF files). */
static int scan_line(reader *rd, const char *p, size_t len)
{
	const char *start = p, *end = p + len;
	if (rd->line == 1 && is_bom(p, end))
		p += 3; /* the file's own byte-order mark: inih skips it */
	for (; p < end; p++) {
		unsigned char c = (unsigned char)*p;
		size_t col = (size_t)(p - start) + 1;
		if (c == '\0')
			return problem(rd, "a NUL byte at column %zu: a config "
				       "file is text (is this a binary file?)",
				       col);
		if (c == '\r' && p + 1 == end)
			continue;
		if ((c < 0x20 && c != '\t') || c == 0x7F)
			return problem(rd, "control character 0x%02X%s at column "
				       "%zu: a config file is text", c,
				       c == '\r' ? " (a carriage return not "
						   "ending the line)" : "",
				       col);
		if (is_bom(p, end))
			return problem(rd, "an invisible byte-order mark (U+FEFF) "
				       "at column %zu: only the start of a file "
				       "may have one (files pasted together?)",
				       col);
	}
	return 0;
}

/* inih calls the handler only for keys; sections are seen here so that an
 * empty unknown section is still reported. */
static void note_section(reader *rd, const char *buf)
{
	if (rd->line == 1 && is_bom(buf, buf + strlen(buf)))
		buf += 3;
	while (*buf == ' ' || *buf == '\t')
		buf++;
	const char *end = strchr(buf, ']');
	if (*buf != '[' || !end)
		return;
	const char *after = end + 1 + strspn(end + 1, " \t\r\n");
	if (*after && *after != ';' && *after != '#') {
		int n = (int)strcspn(after, "\r\n");
		problem(rd, "'%.*s' after the section name's ']': a section "
			"line is '[name]', then at most a comment",
			n < 40 ? n : 40, after);
		return;
	}
	const char *a = buf + 1, *b = end;
	while (a < b && (*a == ' ' || *a == '\t'))
		a++;
	while (b > a && (b[-1] == ' ' || b[-1] == '\t'))
		b--;
	if (a == b) {
		/* else its keys were called keys before any section */
		problem(rd, "'%.*s': no section name between the brackets "
			"(a section line is '[name]', as in '[simulation]')",
			(int)(end + 1 - buf), buf);
		return;
	}
	size_t n = (size_t)(end - buf - 1); /* inih keeps the blanks */
	if (n > INIH_SECTION_MAX) {
		problem(rd, "section name '%.40s...' is %zu characters long; "
			"at most %d", a, n, INIH_SECTION_MAX);
		return;
	}
	char name[INIH_SECTION_MAX + 1];
	memcpy(name, a, (size_t)(b - a));
	name[b - a] = '\0';
	for (size_t i = 0; i < rd->ini->n_sections; i++)
		if (strcmp(rd->ini->sections[i], name) == 0) {
			problem(rd, "section [%s] again (its first line is "
				"%d): a section's keys go under one '[%s]' "
				"line", name, rd->ini->section_lines[i], name);
			return;
		}
	add_section(rd->ini, name, rd->line);
	/* inih passes the section as the text between the brackets */
	snprintf(rd->section, sizeof rd->section, "%.*s", (int)n, buf + 1);
	rd->keys = 0;
}

static int add_entry(nt_ini *ini, const char *section, const char *key,
		     const char *value, int line);

/* A key above the file's first section line. */
static int key_before_section(reader *rd, const char *line)
{
	return problem(rd, "'%.40s' before any [section]: every key belongs "
		       "to the section whose '[name]' line is above it", line);
}

/* text[0..len) without the blanks at either end. */
static void trim(const char **text, size_t *len)
{
	while (*len && (**text == ' ' || **text == '\t'))
		++*text, --*len;
	while (*len && strchr(" \t\r", (*text)[*len - 1]))
		--*len;
}

/* A `key = value` line longer than inih's buffer, read as inih reads a
 * short one: the key before the first '=' or ':', both trimmed, the
 * value cut at an inline comment (';' after a blank).  0, or -1 with
 * the problem noted (a comment line is 0 and nothing). */
static int long_entry(reader *rd, const char *p, size_t len)
{
	trim(&p, &len);
	if (!len || *p == ';' || *p == '#')
		return 0;
	if (*p == '[')
		return problem(rd, "a section line of %zu characters: a "
			       "section name has at most %d", len,
			       INIH_SECTION_MAX);
	if (len > LINE_MAX_CHARS)
		return problem(rd, "line longer than %d characters",
			       LINE_MAX_CHARS);
	const char *eq = p;
	while (eq < p + len && *eq != '=' && *eq != ':')
		eq++;
	if (eq == p + len)
		return problem(rd, "a long line that is no 'key = value'");
	if (!rd->section[0])
		return key_before_section(rd, p);
	const char *k = p, *v = eq + 1;
	size_t kn = (size_t)(eq - p), vn = (size_t)(p + len - v);
	for (size_t i = 1; i < vn; i++)
		if (v[i] == ';' && (v[i - 1] == ' ' || v[i - 1] == '\t'))
			vn = i;
	trim(&k, &kn);
	trim(&v, &vn);
	char *key = strndup(k, kn), *value = strndup(v, vn);
	int rc = key && value ? add_entry(rd->ini, rd->section, key, value,
					  rd->line)
			      : NT_ENOMEM;
	rd->keys++;
	free(key), free(value);
	if (rc == NT_ERANGE)
		return problem(rd, "more than %d entries in one config",
			       NT_INI_MAX_ENTRIES);
	return rc ? problem(rd, "out of memory") : 0;
}

typedef struct parse_ctx {
	nt_ini *ini;
	reader *rd;
	int failed;
} parse_ctx;

static char *read_line(char *buf, int size, void *stream)
{
	reader *rd = stream;
	if (rd->p >= rd->end)
		return NULL;
	rd->line++;
	rd->indented = *rd->p == ' ' || *rd->p == '\t';
	const char *nl = memchr(rd->p, '\n', (size_t)(rd->end - rd->p));
	size_t len = nl ? (size_t)(nl - rd->p) : (size_t)(rd->end - rd->p);
	size_t take = len + (nl != NULL);
	scan_line(rd, rd->p, len);
	if (take > (size_t)size - 1) {
		/* past inih's buffer: an indented line after a key of the
		 * section continues that key, which inih alone keeps */
		if ((*rd->p == ' ' || *rd->p == '\t') && rd->keys)
			problem(rd, "a continuation line longer than %d "
				"characters", size - 3);
		else
			long_entry(rd, rd->p, len);
		memcpy(buf, "\n", 2); /* inih sees an empty line */
	} else {
		memcpy(buf, rd->p, take);
		buf[take] = '\0';
	}
	rd->p += take; /* a long line is skipped whole */
	note_section(rd, buf);
	return buf;
}

static int add_section(nt_ini *ini, const char *section, int line)
{
	for (size_t i = 0; i < ini->n_sections; i++)
		if (strcmp(ini->sections[i], section) == 0)
			return 0;
	char **s = realloc(ini->sections, (ini->n_sections + 1) * sizeof *s);
	if (!s)
		return -1;
	ini->sections = s;
	int *l = realloc(ini->section_lines, (ini->n_sections + 1) * sizeof *l);
	if (!l)
		return -1;
	ini->section_lines = l;
	if (!(s[ini->n_sections] = strdup(section)))
		return -1;
	l[ini->n_sections++] = line;
	return 0;
}

/* 0, NT_ENOMEM, or NT_ERANGE past NT_INI_MAX_ENTRIES. */
static int add_entry(nt_ini *ini, const char *section, const char *key,
		     const char *value, int line)
{
	if (ini->n >= NT_INI_MAX_ENTRIES)
		return NT_ERANGE;
	if (ini->n == ini->cap) {
		size_t cap = ini->cap ? 2 * ini->cap : 32;
		nt_ini_entry *e = realloc(ini->entries, cap * sizeof *e);
		if (!e)
			return NT_ENOMEM;
		ini->entries = e;
		ini->cap = cap;
	}
	nt_ini_entry *e = &ini->entries[ini->n];
	*e = (nt_ini_entry){ strdup(section), strdup(key), strdup(value),
			     line, 0, NULL, 0, line > 0 };
	if (!e->section || !e->key || !e->value) {
		free(e->section), free(e->key), free(e->value);
		return NT_ENOMEM;
	}
	ini->n++;
	return add_section(ini, section, line) ? NT_ENOMEM : 0;
}

/* A copy of entry e at the end of ini, with the place it was written. */
static int copy_entry(nt_ini *ini, const nt_ini_entry *e)
{
	int rc = add_entry(ini, e->section, e->key, e->value, e->line);
	if (rc)
		return rc;
	nt_ini_entry *c = &ini->entries[ini->n - 1];
	c->continued = e->continued;
	c->of_text = e->of_text;
	if (!e->file)
		return 0;
	return (c->file = strdup(e->file)) ? 0 : NT_ENOMEM;
}

/* The message of add_entry's status rc. */
static int entry_fail(int rc, nt_err *err)
{
	if (rc == NT_ERANGE)
		return nt_err_set(err, "more than %d entries in one config",
				  NT_INI_MAX_ENTRIES);
	return nt_err_set(err, "out of memory");
}

static int handler(void *user, const char *section, const char *key,
		   const char *value)
{
	parse_ctx *ctx = user;
	if (!*section) {
		char line[100];
		snprintf(line, sizeof line, "%.40s = %.40s", key, value);
		key_before_section(ctx->rd, line);
		return 1;
	}
	int rc = add_entry(ctx->ini, section, key, value, ctx->rd->line);
	/* an indented line after a key is inih's continuation of it */
	if (rc == 0 && ctx->rd->keys && ctx->rd->indented)
		ctx->ini->entries[ctx->ini->n - 1].continued = 1;
	ctx->rd->keys++;
	if (rc)
		ctx->failed = rc;
	return rc == 0;
}

static int read_fail(nt_ini *ini)
{
	nt_ini_free(ini); /* nothing of a failed read is kept */
	return NT_EINVAL;
}

int nt_ini_read_mem(nt_ini *ini, const char *path, const char *text,
		    size_t len, nt_err *err)
{
	*ini = (nt_ini){ 0 };
	if (!(ini->file = strdup(path))) {
		nt_err_set(err, "out of memory");
		return read_fail(ini);
	}
	nt_sha256_of(text, len, ini->sha256); /* for the results' provenance */
	if (len > NT_MAX_CONFIG_BYTES) {
		nt_err_set(err, "%s: cannot read file: %zu bytes, more than "
			   "the %u bytes (%u MiB) a file may have", path, len,
			   NT_MAX_CONFIG_BYTES, NT_MAX_CONFIG_BYTES >> 20);
		return read_fail(ini);
	}
	reader rd = { .p = text, .end = text + len, .ini = ini };
	parse_ctx ctx = { ini, &rd, 0 };
	int rc = ini_parse_stream(read_line, &rd, handler, &ctx);
	if (ctx.failed == NT_ENOMEM)
		nt_err_set(err, "%s: out of memory", path);
	else if (ctx.failed)
		nt_err_set(err, "%s: more than %d entries", path,
			   NT_INI_MAX_ENTRIES);
	else if (rd.bad_line && (rc <= 0 || rd.bad_line <= rc))
		nt_err_set(err, "%s:%d: %s", path, rd.bad_line, rd.bad);
	else if (rc > 0)
		nt_err_set(err, "%s:%d: syntax error (expected '[section]', "
			   "'key = value' or a comment)", path, rc);
	else if (rc < 0)
		nt_err_set(err, "%s: cannot read file", path);
	else
		return 0;
	return read_fail(ini);
}

/* The file may be a config, a study file, a baseline...: a message that
 * it cannot be read says "file", the caller adds what it is for. */
int nt_ini_read(nt_ini *ini, const char *path, const char *text, nt_err *err)
{
	if (text)
		return nt_ini_read_mem(ini, path, text, strlen(text), err);
	char *data;
	size_t len;
	*ini = (nt_ini){ 0 };
	if (nt_read_regular(path, "file", NT_MAX_CONFIG_BYTES, &data, &len,
			    err))
		return NT_EINVAL;
	int rc = nt_ini_read_mem(ini, path, data, len, err);
	free(data);
	return rc;
}

/* A name or value set without a file is one line of text, as in a file:
 * no control characters (a newline would split it when it is written). */
/* What in a section name, key or value set through the API a config
 * file could not hold, so that the document's text would read back as
 * another document: a ']' ends a section's header, a key ends at its
 * first '=' or ':' and a line starting with ';', '#' or '[' is no key,
 * and a ';' after a blank starts a comment.  NULL when there is none. */
static const char *unreadable(const char *section, const char *key,
			      const char *value)
{
	if (strchr(section, ']'))
		return "the section name holds ']', which ends a [section] "
		       "line";
	if (*key && strchr(";#[", *key))
		return "the key starts with a character that makes a config "
		       "line a comment or a [section] line";
	if (strpbrk(key, "=:"))
		return "the key holds '=' or ':', where a config line's key "
		       "ends";
	for (const char *p = strchr(value, ';'); p; p = strchr(p + 1, ';'))
		if (p > value && (p[-1] == ' ' || p[-1] == '\t'))
			return "the value holds a ';' after a blank, where a "
			       "config line's comment starts";
	return NULL;
}

static int check_text(const char *section, const char *key, const char *value,
		      nt_err *err)
{
	const char *const parts[] = { section, key, value };
	const char *const names[] = { "section name", "key", "value" };
	for (int i = 0; i < 3; i++)
		for (const char *p = parts[i]; *p; p++) {
			unsigned char c = (unsigned char)*p;
			if ((c < 0x20 && c != '\t') || c == 0x7F)
				return nt_err_set(err, "[%s] %s: the %s holds "
						  "control character 0x%02X%s: "
						  "a value is one line of text",
						  section, key, names[i], c,
						  c == '\n' ? " (a newline)"
						  : c == '\r' ? " (a carriage "
							       "return)" : "");
		}
	const char *why = unreadable(section, key, value);
	if (why)
		return nt_err_set(err, "[%s] %s = %s: %s: written to a config, it "
				  "would read back as another", section, key,
				  value, why);
	return 0;
}

static int is_control(unsigned char c)
{
	return c < ' ' || c == 0x7F;
}

/* Whether byte c may stand in a name (nt_name_problem). */
static int name_char(unsigned char c, const char *also)
{
	return c > ' ' && c != 0x7F && !strchr("[],;#=\"\\", c) &&
	       !(also && strchr(also, c));
}

const char *nt_name_problem(const char *name, const char *also, char *buf,
			    size_t len)
{
	const char *bad = name;
	while (*bad && name_char((unsigned char)*bad, also))
		bad++;
	unsigned char c = (unsigned char)*bad;
	if (!c)
		return NULL;
	int shown = 1;
	for (const char *p = name; *p; p++)
		shown &= !is_control((unsigned char)*p);
	char what[40];
	if (c == ' ')
		snprintf(what, sizeof what, "a blank (0x20)");
	else if (c == '\t')
		snprintf(what, sizeof what, "a tab (0x09)");
	else if (is_control(c))
		snprintf(what, sizeof what, "a control character (0x%02X)", c);
	else
		snprintf(what, sizeof what, "'%c' (0x%02X)", c, c);
	snprintf(buf, len, "'%s' holds %s", shown ? name : "?", what);
	return buf;
}

int nt_ini_override(nt_ini *ini, const char *assignment, nt_err *err)
{
	return nt_ini_override_at(ini, assignment, NULL, 0, err);
}

/* The section, key and value of "section.key=value", blanks around the
 * key and the value dropped as in a file; where ("-s", or file:line:)
 * begins the message of one that is not such. */
typedef struct assignment_parts {
	char section[128], key[128], value[512];
} assignment_parts;

static int split_assignment(const char *assignment, const char *where,
			    assignment_parts *out, nt_err *err)
{
	const char *eq = strchr(assignment, '=');
	const char *dot = NULL;
	for (const char *p = assignment; eq && p < eq; p++)
		if (*p == '.')
			dot = p;
	if (!eq || !dot || dot == assignment || dot + 1 == eq)
		return nt_err_set(err, "%s '%s': expected section.key=value",
				  where, assignment);
	size_t ls = (size_t)(dot - assignment), lk = (size_t)(eq - dot - 1);
	while (lk && (dot[lk] == ' ' || dot[lk] == '\t'))
		lk--;
	while (ls && (assignment[ls - 1] == ' ' || assignment[ls - 1] == '\t'))
		ls--;
	if (ls >= sizeof out->section || lk >= sizeof out->key)
		return nt_err_set(err, "%s '%s': name too long", where,
				  assignment);
	const char *value = eq + 1;
	while (*value == ' ' || *value == '\t')
		value++;
	size_t lv = strlen(value);
	while (lv && (value[lv - 1] == ' ' || value[lv - 1] == '\t'))
		lv--;
	if (lv >= sizeof out->value)
		return nt_err_set(err, "%s '%s': value too long", where,
				  assignment);
	snprintf(out->section, sizeof out->section, "%.*s", (int)ls,
		 assignment);
	snprintf(out->key, sizeof out->key, "%.*s", (int)lk, dot + 1);
	snprintf(out->value, sizeof out->value, "%.*s", (int)lv, value);
	return 0;
}

/* Whether file:line can be an entry's place (file NULL: no place); a
 * refusal is made before the document changes. */
static int bad_place(const char *file, int line, nt_err *err)
{
	if (file && line <= 0)
		return nt_err_set(err, "line %d of %s: lines count from 1",
				  line, file);
	return 0;
}

/* e written at file:line (after bad_place; file NULL: nothing). */
static int put_place(nt_ini_entry *e, const char *file, int line,
		     nt_err *err)
{
	if (!file)
		return 0;
	if (!(e->file = strdup(file)))
		return nt_err_set(err, "out of memory");
	e->line = line;
	return 0;
}

int nt_ini_override_at(nt_ini *ini, const char *assignment, const char *file,
		       int line, nt_err *err)
{
	if (bad_place(file, line, err))
		return NT_EINVAL;
	char where[300]; /* "-s" on the command line, else file:line: */
	if (file)
		snprintf(where, sizeof where, "%s:%d:", file, line);
	else
		snprintf(where, sizeof where, "-s");
	assignment_parts a;
	if (split_assignment(assignment, where, &a, err))
		return NT_EINVAL;
	if (nt_ini_count(ini, a.section, a.key) > 1) {
		/* where the first two are, when the file has their lines */
		const nt_ini_entry *e0 = nt_ini_get(ini, a.section, a.key, 0);
		const nt_ini_entry *e1 = nt_ini_get(ini, a.section, a.key, 1);
		const char *f0 = nt_ini_entry_file(ini, e0);
		const char *f1 = nt_ini_entry_file(ini, e1);
		int same = strcmp(f0, f1) == 0;
		char at[600] = "";
		if (e0->line > 0 && e1->line > 0)
			snprintf(at, sizeof at, " (%s:%d and %s%s%d)", f0,
				 e0->line, same ? "" : f1, same ? "" : ":",
				 e1->line);
		return nt_err_set(err,
				  "%s '%s': [%s] %s appears several times in "
				  "the file%s; edit the file instead",
				  where, assignment, a.section, a.key, at);
	}
	if (check_text(a.section, a.key, a.value, err)) {
		nt_err_wrap(err, "%s %s.%s", where, a.section, a.key);
		return NT_EINVAL;
	}
	if (nt_ini_set(ini, a.section, a.key, a.value, err))
		return NT_EINVAL;
	return put_place(nt_ini_get(ini, a.section, a.key, 0), file, line,
			 err);
}

int nt_ini_set(nt_ini *ini, const char *section, const char *key,
	       const char *value, nt_err *err)
{
	if (check_text(section, key, value, err))
		return NT_EINVAL;
	nt_ini_entry *e = nt_ini_get(ini, section, key, 0);
	if (e && nt_ini_count(ini, section, key) > 1)
		return nt_err_set(err, "[%s] %s appears several times: remove "
				  "it and add each value", section, key);
	if (!e)
		return nt_ini_add(ini, section, key, value, err);
	char *v = strdup(value);
	if (!v)
		return nt_err_set(err, "out of memory");
	free(e->value);
	e->value = v;
	e->line = 0;
	free(e->file);
	e->file = NULL;
	return 0;
}

int nt_ini_add(nt_ini *ini, const char *section, const char *key,
	       const char *value, nt_err *err)
{
	if (!*section || !*key)
		return nt_err_set(err, "empty section or key name");
	if (check_text(section, key, value, err))
		return NT_EINVAL;
	int rc = add_entry(ini, section, key, value, 0);
	return rc ? entry_fail(rc, err) : 0;
}

int nt_ini_add_at(nt_ini *ini, const char *section, const char *key,
		  const char *value, const char *file, int line, nt_err *err)
{
	if (bad_place(file, line, err) ||
	    nt_ini_add(ini, section, key, value, err))
		return NT_EINVAL;
	return put_place(&ini->entries[ini->n - 1], file, line, err);
}

static void free_entry(nt_ini_entry *e)
{
	free(e->section);
	free(e->key);
	free(e->value);
	free(e->file);
}

/* Keep section.key in ini->removed, once (see ini_file.h). */
static int note_removed(nt_ini *ini, const char *section, const char *key)
{
	for (size_t i = 0; i < ini->n_removed; i++)
		if (strcmp(ini->removed[i].section, section) == 0 &&
		    strcmp(ini->removed[i].key, key) == 0)
			return 0;
	nt_ini_removed *grown = realloc(ini->removed, (ini->n_removed + 1) *
							      sizeof *grown);
	if (grown)
		ini->removed = grown;
	char *s = grown ? strdup(section) : NULL, *k = s ? strdup(key) : NULL;
	if (!k) {
		free(s);
		return ini->removed_lost = 1;
	}
	ini->removed[ini->n_removed++] = (nt_ini_removed){ s, k };
	return 0;
}

size_t nt_ini_remove(nt_ini *ini, const char *section, const char *key)
{
	size_t k = 0, gone = 0;
	for (size_t i = 0; i < ini->n; i++) {
		nt_ini_entry *e = &ini->entries[i];
		if (strcmp(e->section, section) == 0 &&
		    (!key || strcmp(e->key, key) == 0)) {
			if (e->of_text)
				note_removed(ini, e->section, e->key);
			free_entry(e);
			gone++;
			continue;
		}
		ini->entries[k++] = *e;
	}
	ini->n = k;
	if (key)
		return gone;
	forget_origin(ini, section);
	for (size_t i = 0; i < ini->n_sections; i++)
		if (strcmp(ini->sections[i], section) == 0) {
			free(ini->sections[i]);
			memmove(&ini->sections[i], &ini->sections[i + 1],
				(ini->n_sections - i - 1) * sizeof *ini->sections);
			memmove(&ini->section_lines[i], &ini->section_lines[i + 1],
				(ini->n_sections - i - 1) *
					sizeof *ini->section_lines);
			ini->n_sections--;
			break;
		}
	return gone;
}

/* Section `section` of ini is from `file` (NULL or ini's own: forget). */
static int set_origin(nt_ini *ini, const char *section, const char *file)
{
	forget_origin(ini, section);
	if (!file || strcmp(file, ini->file) == 0)
		return 0;
	nt_ini_origin *o = realloc(ini->origins,
				   (ini->n_origins + 1) * sizeof *o);
	if (!o)
		return -1;
	ini->origins = o;
	o += ini->n_origins;
	*o = (nt_ini_origin){ strdup(section), strdup(file) };
	if (!o->section || !o->file) {
		free(o->section), free(o->file);
		return -1;
	}
	ini->n_origins++;
	return 0;
}

static void forget_origin(nt_ini *ini, const char *section)
{
	for (size_t i = 0; i < ini->n_origins; i++) {
		nt_ini_origin *o = &ini->origins[i];
		if (strcmp(o->section, section) != 0)
			continue;
		free(o->section), free(o->file);
		*o = ini->origins[--ini->n_origins];
		return;
	}
}

int nt_ini_section_line(const nt_ini *ini, const char *section)
{
	for (size_t i = 0; i < ini->n_sections; i++)
		if (strcmp(ini->sections[i], section) == 0)
			return ini->section_lines[i];
	return 0;
}

const char *nt_ini_section_file(const nt_ini *ini, const char *section)
{
	for (size_t i = 0; i < ini->n_origins; i++)
		if (strcmp(ini->origins[i].section, section) == 0)
			return ini->origins[i].file;
	return ini->file;
}

const char *nt_ini_entry_file(const nt_ini *ini, const nt_ini_entry *e)
{
	if (e && e->file)
		return e->file;
	return e && e->line ? nt_ini_section_file(ini, e->section) : ini->file;
}

int nt_ini_entry_from_text(const nt_ini *ini, const nt_ini_entry *e)
{
	return e->of_text && e->line != 0 &&
	       strcmp(nt_ini_entry_file(ini, e), ini->file) == 0;
}

int nt_ini_copy(nt_ini *dst, const nt_ini *src, nt_err *err)
{
	*dst = (nt_ini){ 0 };
	memcpy(dst->sha256, src->sha256, sizeof dst->sha256);
	int rc = !(dst->file = strdup(src->file));
	for (size_t i = 0; rc == 0 && i < src->n_sections; i++)
		rc = add_section(dst, src->sections[i], src->section_lines[i]);
	for (size_t i = 0; rc == 0 && i < src->n; i++) {
		rc = copy_entry(dst, &src->entries[i]);
	}
	for (size_t i = 0; rc == 0 && i < src->n_origins; i++)
		rc = set_origin(dst, src->origins[i].section,
				src->origins[i].file);
	for (size_t i = 0; rc == 0 && i < src->n_removed; i++)
		rc = note_removed(dst, src->removed[i].section,
				  src->removed[i].key);
	dst->removed_lost |= src->removed_lost;
	if (rc) {
		nt_ini_free(dst);
		return nt_err_set(err, "out of memory");
	}
	return 0;
}

int nt_ini_overlay(nt_ini *ini, const nt_ini *overlay, nt_err *err)
{
	for (size_t s = 0; s < overlay->n_sections; s++) {
		const char *name = overlay->sections[s];
		nt_ini_remove(ini, name, NULL);
		if (add_section(ini, name, overlay->section_lines[s]) ||
		    set_origin(ini, name, nt_ini_section_file(overlay, name)))
			return nt_err_set(err, "out of memory");
		for (size_t i = 0; i < overlay->n; i++) {
			const nt_ini_entry *e = &overlay->entries[i];
			if (strcmp(e->section, name) != 0)
				continue;
			int rc = copy_entry(ini, e);
			if (rc)
				return entry_fail(rc, err);
			/* the overlay's text, not the document's */
			ini->entries[ini->n - 1].of_text = 0;
		}
	}
	return 0;
}

size_t nt_ini_count(const nt_ini *ini, const char *section, const char *key)
{
	size_t n = 0;
	for (size_t i = 0; i < ini->n; i++)
		n += strcmp(ini->entries[i].section, section) == 0 &&
		     strcmp(ini->entries[i].key, key) == 0;
	return n;
}

nt_ini_entry *nt_ini_get(const nt_ini *ini, const char *section,
			 const char *key, size_t index)
{
	for (size_t i = 0; i < ini->n; i++)
		if (strcmp(ini->entries[i].section, section) == 0 &&
		    strcmp(ini->entries[i].key, key) == 0 && index-- == 0)
			return &ini->entries[i];
	return NULL;
}

int nt_ini_has_section(const nt_ini *ini, const char *section)
{
	for (size_t i = 0; i < ini->n_sections; i++)
		if (strcmp(ini->sections[i], section) == 0)
			return 1;
	return 0;
}

void nt_ini_free(nt_ini *ini)
{
	for (size_t i = 0; i < ini->n; i++)
		free_entry(&ini->entries[i]);
	for (size_t i = 0; i < ini->n_sections; i++)
		free(ini->sections[i]);
	free(ini->entries);
	free(ini->sections);
	free(ini->section_lines);
	for (size_t i = 0; i < ini->n_origins; i++)
		free(ini->origins[i].section), free(ini->origins[i].file);
	free(ini->origins);
	for (size_t i = 0; i < ini->n_removed; i++)
		free(ini->removed[i].section), free(ini->removed[i].key);
	free(ini->removed);
	free(ini->file);
	*ini = (nt_ini){ 0 };
}
