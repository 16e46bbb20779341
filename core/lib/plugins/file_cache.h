/* file_cache.h - the files plugins read in create(), read once per
 * context (nt_host.read_file, ABI 1.3): a campaign that creates a table
 * plugin again for every run reads its table once. */
#ifndef NUTATE_FILE_CACHE_H
#define NUTATE_FILE_CACHE_H

#include <stddef.h>

#include "nutate/plugin.h"

typedef struct nt_cached_file {
	char *path; /* as the plugin named it */
	char *text; /* NUL-terminated past len bytes */
	size_t len;
} nt_cached_file;

typedef struct nt_file_cache {
	nt_cached_file *files;
	size_t n, cap;
} nt_file_cache;

/* The text of the regular file at path, read on the first call for that
 * path and kept; at most limit bytes (a cached file longer than a later
 * call's limit is refused to that call).  NULL with "PATH: why" in err
 * (a file that could not be read is not kept: it is tried again).  Not
 * thread-safe: the registry locks around it. */
const char *nt_file_cache_read(nt_file_cache *c, const char *path,
			       size_t limit, size_t *len, nt_err *err);

void nt_file_cache_free(nt_file_cache *c);

#endif
