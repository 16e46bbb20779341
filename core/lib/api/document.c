/* document.c - nutate_doc: a config as sections, keys and values with
 * the file and line of each, changed without text. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "call_scope.h"
#include "config.h"
#include "error.h"

static int new_doc(nutate_doc **out, nutate_error *err)
{
	*out = calloc(1, sizeof **out);
	if (!*out)
		return nt_err_set(err, "out of memory");
	(*out)->ini = &(*out)->own;
	return 0;
}

static int read_doc(nutate_doc **out, const char *path, const char *text,
		    nutate_error *err)
{
	if (new_doc(out, err))
		return NT_ENOMEM;
	if (nt_ini_read(&(*out)->own, path, text, err)) {
		nutate_doc_free(*out);
		*out = NULL;
		return NT_EINVAL;
	}
	return 0;
}

NUTATE_API int nutate_doc_read(nutate_doc **out, const char *path,
			       nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(out, err);
	NT_NEED(path, err);
	return read_doc(out, path, NULL, err);
}

NUTATE_API int nutate_doc_parse(nutate_doc **out, const char *name,
				const char *text, nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(out, err);
	NT_NEED(name, err);
	return read_doc(out, name, text ? text : "", err);
}

NUTATE_API int nutate_doc_copy(nutate_doc **out, const nutate_doc *doc,
			       nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(out, err);
	NT_NEED(doc, err);
	if (new_doc(out, err))
		return NT_ENOMEM;
	if (nt_ini_copy(&(*out)->own, doc->ini, err)) {
		free(*out);
		*out = NULL;
		return NT_ENOMEM;
	}
	return 0;
}

NUTATE_API void nutate_doc_free(nutate_doc *doc)
{
	if (!doc)
		return;
	nt_ini_free(&doc->own);
	free(doc);
}

NUTATE_API const char *nutate_doc_name(const nutate_doc *doc)
{
	return doc->ini->file;
}

NUTATE_API int nutate_doc_assign(nutate_doc *doc, const char *assignment,
				 nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(doc, err);
	NT_NEED(assignment, err);
	return nt_ini_override(doc->ini, assignment, err);
}

NUTATE_API int nutate_doc_assign_at(nutate_doc *doc, const char *assignment,
				    const char *file, int line,
				    nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(doc, err);
	NT_NEED(assignment, err);
	return nt_ini_override_at(doc->ini, assignment, file, line, err);
}

NUTATE_API int nutate_doc_set(nutate_doc *doc, const char *section,
			      const char *key, const char *value,
			      nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(doc, err);
	NT_NEED(section, err);
	NT_NEED(key, err);
	NT_NEED(value, err);
	return nt_ini_set(doc->ini, section, key, value, err);
}

NUTATE_API int nutate_doc_add(nutate_doc *doc, const char *section,
			      const char *key, const char *value,
			      nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(doc, err);
	NT_NEED(section, err);
	NT_NEED(key, err);
	NT_NEED(value, err);
	return nt_ini_add(doc->ini, section, key, value, err);
}

NUTATE_API int nutate_doc_add_at(nutate_doc *doc, const char *section,
				 const char *key, const char *value,
				 const char *file, int line,
				 nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(doc, err);
	NT_NEED(section, err);
	NT_NEED(key, err);
	NT_NEED(value, err);
	return nt_ini_add_at(doc->ini, section, key, value, file, line, err);
}

NUTATE_API size_t nutate_doc_remove(nutate_doc *doc, const char *section,
				    const char *key)
{
	return nt_ini_remove(doc->ini, section, key);
}

NUTATE_API int nutate_doc_overlay(nutate_doc *doc, const nutate_doc *overlay,
				  nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(doc, err);
	NT_NEED(overlay, err);
	if (overlay != doc)
		return nt_ini_overlay(doc->ini, overlay->ini, err);
	/* Each section is removed before the overlay's is read: onto
	 * itself, a document overlays a copy of itself. */
	nutate_doc *copy = NULL;
	int rc = nutate_doc_copy(&copy, doc, err);
	if (rc == 0)
		rc = nt_ini_overlay(doc->ini, copy->ini, err);
	nutate_doc_free(copy);
	return rc;
}

static int listed(const char *const *list, const char *key)
{
	for (; list && *list; list++)
		if (strcmp(*list, key) == 0)
			return 1;
	return 0;
}

NUTATE_API int nutate_doc_join_continuations(nutate_doc *doc,
					     const char *const *list_keys,
					     nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	nt_ini *ini = doc->ini;
	size_t k = 0;
	for (size_t i = 0; i < ini->n; i++) {
		nt_ini_entry *e = &ini->entries[i];
		nt_ini_entry *prev = k ? &ini->entries[k - 1] : NULL;
		if (prev && e->continued && !listed(list_keys, e->key) &&
		    strcmp(prev->section, e->section) == 0 &&
		    strcmp(prev->key, e->key) == 0 && e->line > prev->line &&
		    !prev->file && !e->file) { /* of the document's own text */
			size_t n = strlen(prev->value) + strlen(e->value) + 2;
			char *j = malloc(n);
			if (!j)
				return nt_err_set(err, "out of memory");
			snprintf(j, n, "%s %s", prev->value, e->value);
			free(prev->value);
			prev->value = j;
			free(e->section), free(e->key), free(e->value);
			free(e->file);
			continue;
		}
		ini->entries[k++] = *e;
	}
	ini->n = k;
	return 0;
}

NUTATE_API size_t nutate_doc_section_count(const nutate_doc *doc)
{
	return doc->ini->n_sections;
}

NUTATE_API const char *nutate_doc_section_name(const nutate_doc *doc,
					       size_t i)
{
	return i < doc->ini->n_sections ? doc->ini->sections[i] : NULL;
}

NUTATE_API int nutate_doc_has_section(const nutate_doc *doc,
				      const char *section)
{
	return nt_ini_has_section(doc->ini, section);
}

NUTATE_API size_t nutate_doc_count(const nutate_doc *doc, const char *section,
				   const char *key)
{
	return nt_ini_count(doc->ini, section, key);
}

NUTATE_API const char *nutate_doc_get(const nutate_doc *doc,
				      const char *section, const char *key,
				      size_t i)
{
	const nt_ini_entry *e = nt_ini_get(doc->ini, section, key, i);
	return e ? e->value : NULL;
}

NUTATE_API size_t nutate_doc_entry_count(const nutate_doc *doc)
{
	return doc->ini->n;
}

NUTATE_API int nutate_doc_entry_get(const nutate_doc *doc, size_t i,
				    nutate_doc_entry *out)
{
	if (i >= doc->ini->n)
		return NT_EINVAL;
	const nt_ini_entry *e = &doc->ini->entries[i];
	*out = (nutate_doc_entry){ e->section, e->key, e->value,
				   nt_ini_entry_file(doc->ini, e), e->line };
	return 0;
}

NUTATE_API const char *nutate_doc_where(const nutate_doc *doc,
					const char *section, const char *key,
					char *buf, size_t len)
{
	return nt_config_where(doc->ini, nt_ini_get(doc->ini, section, key, 0),
			       buf, len);
}

/* Append s to the growing buffer *b (size *cap, used *n). */
static int append(char **b, size_t *n, size_t *cap, const char *s)
{
	size_t len = strlen(s);
	if (*n + len + 1 > *cap) {
		size_t c = 2 * (*n + len + 1);
		char *t = realloc(*b, c);
		if (!t)
			return -1;
		*b = t;
		*cap = c;
	}
	memcpy(*b + *n, s, len + 1);
	*n += len;
	return 0;
}

NUTATE_API char *nutate_doc_text(const nutate_doc *doc)
{
	const nt_ini *ini = doc->ini;
	char *b = NULL;
	size_t n = 0, cap = 0;
	int rc = append(&b, &n, &cap, "");
	for (size_t s = 0; rc == 0 && s < ini->n_sections; s++) {
		rc |= append(&b, &n, &cap, s ? "\n[" : "[");
		rc |= append(&b, &n, &cap, ini->sections[s]);
		rc |= append(&b, &n, &cap, "]\n");
		for (size_t i = 0; rc == 0 && i < ini->n; i++) {
			const nt_ini_entry *e = &ini->entries[i];
			if (strcmp(e->section, ini->sections[s]) != 0)
				continue;
			rc |= append(&b, &n, &cap, e->key);
			rc |= append(&b, &n, &cap, " = ");
			rc |= append(&b, &n, &cap, e->value);
			rc |= append(&b, &n, &cap, "\n");
		}
	}
	if (rc) {
		free(b);
		return NULL;
	}
	return b;
}

NUTATE_API int nutate_doc_check(const nutate_doc *doc, const char *section,
				const nt_param *params, const char *owner,
				nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	nt_config *cfg;
	if (nt_config_build(&cfg, doc->ini, section, params,
			    owner ? owner : section, NULL, err))
		return NT_EINVAL;
	nt_config_free(cfg);
	return 0;
}
