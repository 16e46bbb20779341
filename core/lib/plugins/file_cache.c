/* file_cache.c - see file_cache.h. */
#include <stdlib.h>
#include <string.h>

#include "error.h"
#include "file_cache.h"
#include "files.h"

static const nt_cached_file *find(const nt_file_cache *c, const char *path)
{
	for (size_t i = 0; i < c->n; i++)
		if (strcmp(c->files[i].path, path) == 0)
			return &c->files[i];
	return NULL;
}

static const nt_cached_file *add(nt_file_cache *c, const char *path,
				 char *text, size_t len)
{
	if (c->n == c->cap) {
		size_t cap = c->cap ? 2 * c->cap : 8;
		nt_cached_file *f = realloc(c->files, cap * sizeof *f);
		if (!f)
			return NULL;
		c->files = f;
		c->cap = cap;
	}
	nt_cached_file *f = &c->files[c->n];
	if (!(f->path = strdup(path)))
		return NULL;
	f->text = text;
	f->len = len;
	c->n++;
	return f;
}

const char *nt_file_cache_read(nt_file_cache *c, const char *path,
			       size_t limit, size_t *len, nt_err *err)
{
	const nt_cached_file *f = find(c, path);
	if (!f) {
		char *text;
		size_t n;
		if (nt_read_regular(path, "file", limit, &text, &n, err))
			return NULL;
		if (!(f = add(c, path, text, n))) {
			free(text);
			nt_err_set(err, "%s: out of memory", path);
			return NULL;
		}
	}
	if (f->len > limit) {
		nt_err_set(err, "%s: %zu bytes, more than the %zu this reader "
			   "takes", path, f->len, limit);
		return NULL;
	}
	*len = f->len;
	return f->text;
}

void nt_file_cache_free(nt_file_cache *c)
{
	for (size_t i = 0; i < c->n; i++) {
		free(c->files[i].path);
		free(c->files[i].text);
	}
	free(c->files);
	*c = (nt_file_cache){ 0 };
}
