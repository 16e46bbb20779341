/* loader.h - finding and opening plugin files.  Every descriptor is
 * checked (ABI major and minor, struct sizes, required functions, the
 * parameter table) before any of its functions is called; a file that
 * fails is remembered with the reason, so that "unknown plugin" can say
 * what was found broken. */
#ifndef NUTATE_LOADER_H
#define NUTATE_LOADER_H

#include <stddef.h>

#include "file_cache.h"
#include "nutate/plugin.h"

typedef struct nt_plugin_entry {
	const nt_plugin_desc *desc;
	char *file;
	char sha256[65]; /* of file, once asked (nt_registry_sha256) */
} nt_plugin_entry;

/* A plugin file the registry opened: its handle, its real path, whether
 * its descriptors passed the checks, and why not (the checks' message;
 * NULL when they passed, or out of memory).  A file named again by path
 * is not opened again, and one that was refused is refused again.  Of a
 * file of the search path that was refused, the names its descriptors
 * declare (those up to the one refused, as far as they can be read), so
 * that a config naming one is told why it is missing. */
typedef struct nt_plugin_file {
	void *handle;
	char *real;
	int checked;
	char *refused;
	char **names;
	size_t n_names;
} nt_plugin_file;

typedef struct nt_registry {
	/* Entries are allocated one by one, so that a pointer handed out by
	 * nt_registry_find stays valid until nt_registry_close. */
	nt_plugin_entry **plugins; /* by name: the first of a name wins */
	size_t n, cap;
	nt_plugin_entry **extra;   /* opened by path, their name taken */
	size_t n_extra;
	char **broken; /* "file: reason" of files that could not be used */
	size_t n_broken;
	nt_plugin_file *opened; /* every file dlopen()ed, once each */
	size_t n_opened;
	char **dirs; /* search path, in order */
	size_t n_dirs;
	int scanned;
	/* The files plugins read through nt_host.read_file. */
	nt_file_cache files;
	/* A pthread mutex: models built in several threads at once may open
	 * plugins named by path, and read files. */
	void *lock;
} nt_registry;

/* The search path: $NUTATE_PLUGIN_PATH (colon-separated), the build tree
 * next to the running program, then the install directory. */
int nt_registry_init(nt_registry *reg, nt_err *err);

/* The same with the directories of `first` (colon-separated, may be
 * NULL) in front; no_default: those only. */
int nt_registry_init_path(nt_registry *reg, const char *first,
			  int no_default, nt_err *err);

/* Scan every directory for *.so files (lazily: only once). */
int nt_registry_scan(nt_registry *reg, nt_err *err);

/* Find a plugin by name (or a path to a .so when `name` contains '/';
 * a file is opened once however often it is named)
 * and check that it is of `kind`.  `where` names the config place in
 * messages, e.g. "configs/x.ini:12: [atmosphere]".  A name is looked up
 * on the search path (the first of a name wins); a path loads that file,
 * even when its plugin's name is taken on the search path.  *out stays
 * valid until nt_registry_close. */
int nt_registry_find(nt_registry *reg, const char *name, nt_kind kind,
		     const char *where, const nt_plugin_entry **out,
		     nt_err *err);

/* The index-th plugin (from 0) of the file at path (with a '/', as a
 * config's `plugin = PATH`), opened and checked as nt_registry_find
 * opens a path: NT_EINVAL when the file is refused (the reason, which
 * starts with the file) or holds no index-th plugin.  *out stays valid
 * until nt_registry_close. */
int nt_registry_file_plugin(nt_registry *reg, const char *path, size_t index,
			    const nt_plugin_entry **out, nt_err *err);

/* The plugin called name on the search path into *out (under the
 * registry's lock, as nt_registry_find), or NT_EINVAL with the message
 * of nt_registry_find's unknown name without its place: the nearest
 * names of every kind, or the broken file that declared name. */
int nt_registry_lookup(const nt_registry *reg, const char *name,
		       const nt_plugin_entry **out, nt_err *err);

/* "file: reason" of a file of the search path that was refused and
 * declares a plugin called name, or NULL. */
const char *nt_registry_broken_of(const nt_registry *reg, const char *name);

/* Open one file and add its valid descriptors; errors name the file. */
int nt_registry_open_file(nt_registry *reg, const char *path, nt_err *err);

/* Check one descriptor as the loader does (exposed for tests). */
int nt_desc_check(const nt_plugin_desc *d, nt_err *err);

/* 0 when descriptor d says ABI minor `minor` or a later one; else
 * NT_EINVAL with err naming the plugin, `feature` and the minor it
 * needs (a value of an enum that minor added). */
int nt_desc_needs_minor(const nt_plugin_desc *d, uint32_t minor,
			const char *feature, nt_err *err);

const char *nt_kind_name(nt_kind kind);

/* Only after every instance is destroyed. */
/* nt_file_cache_read on the registry's files, under its lock: what
 * nt_host.read_file does. */
const char *nt_registry_read_file(nt_registry *reg, const char *path,
				  size_t limit, size_t *len, nt_err *err);

/* The SHA-256 of e's file, as hex: read the first time it is asked for
 * (under the registry's lock), "" when the file cannot be read. */
const char *nt_registry_sha256(nt_registry *reg, const nt_plugin_entry *e);

void nt_registry_close(nt_registry *reg);

#endif
