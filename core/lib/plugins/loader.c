/* loader.c - dlopen()ing plugin files and checking their descriptors. */
#include <dirent.h>
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config.h"
#include "error.h"
#include "files.h"
#include "loader.h"
#include "sha256.h"
#include "suggest.h"

/* ABI 1.2 put each ops table's kind after its struct_size, where 1.0 and
 * 1.1 tables have padding, so that their other members did not move.
 * That holds where function pointers are 8-byte aligned (LP64). */
_Static_assert(offsetof(nt_formulation_ops, dimension) == 8 &&
		       offsetof(nt_atmosphere_ops, eval) == 8 &&
		       offsetof(nt_aero_ops, eval) == 8 &&
		       offsetof(nt_policy_ops, formulation_name) == 8,
	       "the ops tables' kind must take the padding after struct_size");

#ifndef NT_PLUGIN_INSTALL_DIR
#define NT_PLUGIN_INSTALL_DIR "/usr/local/lib/nutate-1"
#endif

const char *nt_kind_name(nt_kind kind)
{
	switch (kind) {
	case NT_KIND_FORMULATION: return "formulation";
	case NT_KIND_ATMOSPHERE: return "atmosphere";
	case NT_KIND_AERO: return "aero";
	case NT_KIND_POLICY: return "policy";
	case NT_KIND_MASS: return "mass";
	}
	return "unknown-kind";
}

/* Whether directories a and b are written alike but for trailing
 * slashes ("plugins/" and "plugins"). */
static int same_dir_name(const char *a, const char *b)
{
	size_t na = strlen(a), nb = strlen(b);
	while (na > 1 && a[na - 1] == '/')
		na--;
	while (nb > 1 && b[nb - 1] == '/')
		nb--;
	return na == nb && strncmp(a, b, na) == 0;
}

/* dir at the end of the search path, unless it is on it already (as when
 * NUTATE_PLUGIN_PATH names the build tree's plugins, which come next):
 * listed twice, it was scanned and shown twice. */
static int add_dir(nt_registry *reg, const char *dir)
{
	for (size_t i = 0; i < reg->n_dirs; i++)
		if (same_dir_name(reg->dirs[i], dir))
			return 0;
	char **d = realloc(reg->dirs, (reg->n_dirs + 1) * sizeof *d);
	if (!d)
		return -1;
	reg->dirs = d;
	if (!(d[reg->n_dirs] = strdup(dir)))
		return -1;
	reg->n_dirs++;
	return 0;
}

/* The build tree keeps plugins in <build>/plugins and the program in
 * <build>/core, so a program run from the build tree finds them there. */
static int add_build_dir(nt_registry *reg)
{
	char exe[PATH_MAX], dir[PATH_MAX + 16];
	ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
	if (n <= 0)
		return 0;
	exe[n] = '\0';
	char *slash = strrchr(exe, '/');
	if (!slash)
		return 0;
	*slash = '\0';
	char *slash2 = strrchr(exe, '/'); /* <build>/core -> <build> */
	if (!slash2)
		return 0;
	*slash2 = '\0';
	snprintf(dir, sizeof dir, "%s/plugins", exe);
	if (access(dir, F_OK) != 0)
		return 0;
	return add_dir(reg, dir);
}

static int add_dirs(nt_registry *reg, const char *list)
{
	char *copy = list ? strdup(list) : NULL;
	int rc = list && !copy;
	for (char *save, *tok = copy ? strtok_r(copy, ":", &save) : NULL; tok;
	     tok = strtok_r(NULL, ":", &save))
		rc |= add_dir(reg, tok);
	free(copy);
	return rc;
}

int nt_registry_init_path(nt_registry *reg, const char *first,
			  int no_default, nt_err *err)
{
	*reg = (nt_registry){ 0 };
	pthread_mutex_t *lock = malloc(sizeof *lock);
	if (!lock || pthread_mutex_init(lock, NULL)) {
		free(lock);
		return nt_err_set(err, "out of memory");
	}
	reg->lock = lock;
	int rc = add_dirs(reg, first);
	if (!no_default) {
		rc |= add_dirs(reg, getenv("NUTATE_PLUGIN_PATH"));
		rc |= add_build_dir(reg);
		rc |= add_dir(reg, NT_PLUGIN_INSTALL_DIR);
	}
	if (rc)
		return nt_err_set(err, "out of memory");
	return 0;
}

int nt_registry_init(nt_registry *reg, nt_err *err)
{
	return nt_registry_init_path(reg, NULL, 0, err);
}

static const nt_plugin_entry *lookup(const nt_registry *reg, const char *name)
{
	for (size_t i = 0; i < reg->n; i++)
		if (strcmp(reg->plugins[i]->desc->name, name) == 0)
			return reg->plugins[i];
	return NULL;
}

static nt_plugin_entry *new_entry(const nt_plugin_desc *d, const char *path)
{
	nt_plugin_entry *e = malloc(sizeof *e);
	char *file = strdup(path);
	if (!e || !file) {
		free(e);
		free(file);
		return NULL;
	}
	*e = (nt_plugin_entry){ .desc = d, .file = file };
	/* file is owned by *e, freed by free_entry; cppcheck 2.10 loses
	 * ownership through the compound literal: */
	/* cppcheck-suppress memleak */
	return e;
}

static void free_entry(nt_plugin_entry *e)
{
	if (e)
		free(e->file);
	free(e);
}

static int remember_broken(nt_registry *reg, const char *reason)
{
	char **b = realloc(reg->broken, (reg->n_broken + 1) * sizeof *b);
	if (!b)
		return -1;
	reg->broken = b;
	if (!(b[reg->n_broken] = strdup(reason)))
		return -1;
	reg->n_broken++;
	return 0;
}

/* Whether files a and b are in one directory. */
static int same_dir(const char *a, const char *b)
{
	const char *sa = strrchr(a, '/'), *sb = strrchr(b, '/');
	size_t na = sa ? (size_t)(sa - a) : 0, nb = sb ? (size_t)(sb - b) : 0;
	return na == nb && strncmp(a, b, na) == 0;
}

static int add_plugin(nt_registry *reg, const nt_plugin_desc *d,
		      const char *path, int scanned)
{
	const nt_plugin_entry *known = lookup(reg, d->name);
	if (known && scanned && same_dir(known->file, path)) {
		/* two files of one directory: which is meant cannot be told,
		 * so the second (by name) is reported, not silently lost */
		char why[PATH_MAX * 2 + 128];
		snprintf(why, sizeof why, "%s: plugin '%s' is in %s too, of the "
			 "same directory, which is used: rename or remove one",
			 path, d->name, known->file);
		return remember_broken(reg, why);
	}
	if (known)
		return 0; /* earlier in the search path wins */
	if (reg->n == reg->cap) {
		size_t cap = reg->cap ? 2 * reg->cap : 16;
		nt_plugin_entry **p = realloc(reg->plugins, cap * sizeof *p);
		if (!p)
			return -1;
		reg->plugins = p;
		reg->cap = cap;
	}
	if (!(reg->plugins[reg->n] = new_entry(d, path)))
		return -1;
	reg->n++;
	return 0;
}

/* The size an ops table must at least have: what the core needs from
 * every plugin of the kind, i.e. the table of ABI 1.0.  Members added by a
 * later minor (the formulation's free_flow and kick of 1.1) are optional:
 * the core checks struct_size before it reads them. */
static size_t ops_size(nt_kind kind)
{
	switch (kind) {
	case NT_KIND_FORMULATION: return NT_FORMULATION_OPS_SIZE_1_0;
	case NT_KIND_ATMOSPHERE: return NT_ATMOSPHERE_OPS_SIZE_1_0;
	case NT_KIND_AERO: return NT_AERO_OPS_SIZE_1_0;
	case NT_KIND_POLICY: return sizeof(nt_policy_ops);
	case NT_KIND_MASS: return sizeof(nt_mass_ops);
	}
	return 0;
}

/* The functions the core calls without checking for NULL. */
static const char *missing_op(const nt_plugin_desc *d)
{
	const nt_formulation_ops *f = d->ops;
	const nt_atmosphere_ops *a = d->ops;
	const nt_aero_ops *r = d->ops;
	const nt_policy_ops *p = d->ops;
	const nt_mass_ops *ms = d->ops;
	switch (d->kind) {
	case NT_KIND_FORMULATION:
		return !f->dimension ? "dimension" : !f->enter ? "enter"
		     : !f->to_canonical ? "to_canonical"
		     : !f->derivative ? "derivative" : NULL;
	case NT_KIND_ATMOSPHERE:
		return !a->eval ? "eval" : NULL;
	case NT_KIND_AERO:
		return !r->eval ? "eval" : NULL;
	case NT_KIND_POLICY:
		return !p->formulation_name ? "formulation_name"
		     : !p->choose ? "choose" : NULL;
	case NT_KIND_MASS:
		return !ms->eval ? "eval" : NULL;
	}
	return "kind";
}

/* The descriptor size a plugin built for minor version `minor` has. */
static size_t desc_size(uint32_t minor)
{
	static const size_t size[] = { NT_PLUGIN_DESC_SIZE_1_0,
				       NT_PLUGIN_DESC_SIZE_1_1,
				       NT_PLUGIN_DESC_SIZE_1_2,
				       NT_PLUGIN_DESC_SIZE_1_3,
				       NT_PLUGIN_DESC_SIZE_1_4,
				       NT_PLUGIN_DESC_SIZE_1_5,
				       NT_PLUGIN_DESC_SIZE_1_6,
				       NT_PLUGIN_DESC_SIZE_1_7,
				       NT_PLUGIN_DESC_SIZE_1_8,
				       NT_PLUGIN_DESC_SIZE_1_9,
				       NT_PLUGIN_DESC_SIZE_1_10,
				       NT_PLUGIN_DESC_SIZE_1_11 };
	_Static_assert(sizeof size / sizeof *size == NT_ABI_MINOR + 1,
		       "one descriptor size per minor version");
	return size[minor <= NT_ABI_MINOR ? minor : NT_ABI_MINOR];
}

/* ABI 1.2: the kind an ops table says it is (after its struct_size). */
static uint32_t ops_kind(const void *ops)
{
	return ((const uint32_t *)ops)[1];
}

/* The version and the size of the descriptor: its own minor's size, so
 * that a descriptor that grows in a later minor does not shut out the
 * plugins built before. */
static int check_version(const nt_plugin_desc *d, nt_err *err)
{
	if (d->abi_major != NT_ABI_MAJOR)
		return nt_err_set(err, "built for plugin ABI %u.%u, but this "
				  "nutate supports %d.0 to %d.%d: rebuild the "
				  "plugin against this nutate's SDK (pkg-config "
				  "nutate-plugin)", d->abi_major,
				  d->abi_minor, NT_ABI_MAJOR, NT_ABI_MAJOR,
				  NT_ABI_MINOR);
	if (d->abi_minor > NT_ABI_MINOR)
		return nt_err_set(err, "built for plugin ABI %u.%u, newer than "
				  "this nutate (%d.%d): upgrade nutate, or "
				  "rebuild the plugin against this nutate's SDK",
				  d->abi_major, d->abi_minor, NT_ABI_MAJOR,
				  NT_ABI_MINOR);
	if (d->struct_size < desc_size(d->abi_minor))
		return nt_err_set(err, "descriptor is %u bytes, expected at "
				  "least %zu for ABI %u.%u (set .struct_size = "
				  "sizeof desc)", d->struct_size,
				  desc_size(d->abi_minor), d->abi_major,
				  d->abi_minor);
	const char *missing = !d->name || !*d->name ? "name"
			      : !d->create	    ? "create"
			      : !d->destroy	    ? "destroy"
			      : !d->ops		    ? "ops"
						    : NULL;
	if (missing)
		return nt_err_set(err, "descriptor%s%s%s has no %s",
				  d->name ? " '" : "", d->name ? d->name : "",
				  d->name ? "'" : "", missing);
	return 0;
}

/* ABI 1.2: the ops table says the descriptor's kind. */
static int check_ops_kind(const nt_plugin_desc *d, nt_err *err)
{
	if (d->abi_minor < 2) /* padding there, read as nothing */
		return 0;
	uint32_t k = ops_kind(d->ops);
	if (k == (uint32_t)d->kind)
		return 0;
	if (k == 0)
		return nt_err_set(err, "plugin '%s' (ABI %u.%u): its %s ops "
				  "table has no kind: set .kind = NT_KIND_%s in "
				  "it (ABI 1.2 tags every ops table)", d->name,
				  d->abi_major, d->abi_minor,
				  nt_kind_name(d->kind),
				  d->kind == NT_KIND_FORMULATION ? "FORMULATION"
				  : d->kind == NT_KIND_ATMOSPHERE ? "ATMOSPHERE"
				  : d->kind == NT_KIND_AERO	  ? "AERO"
				  : d->kind == NT_KIND_MASS	  ? "MASS"
								  : "POLICY");
	return nt_err_set(err, "plugin '%s' is %s %s plugin, but its ops "
			  "table is tagged kind %u (%s): does .ops point at "
			  "the wrong table?", d->name,
			  d->kind == NT_KIND_AERO ||
					  d->kind == NT_KIND_ATMOSPHERE
				  ? "an" : "a",
			  nt_kind_name(d->kind), k, nt_kind_name((nt_kind)k));
}

/* The kind, its ops table's tag and size, and the functions the core
 * calls without checking for NULL. */
static int check_ops(const nt_plugin_desc *d, nt_err *err)
{
	if (ops_size(d->kind) == 0)
		return nt_err_set(err, "plugin '%s' has unknown kind %d "
				  "(expected an NT_KIND_* of nutate/plugin.h)",
				  d->name, (int)d->kind);
	if (check_ops_kind(d, err))
		return NT_EINVAL;
	if (*(const uint32_t *)d->ops < ops_size(d->kind))
		return nt_err_set(err, "plugin '%s': %s ops table is %u bytes, "
				  "expected at least %zu (is .kind right? set "
				  "the table's .struct_size = sizeof ops)",
				  d->name,
				  nt_kind_name(d->kind),
				  *(const uint32_t *)d->ops, ops_size(d->kind));
	const char *op = missing_op(d);
	if (op)
		return nt_err_set(err, "plugin '%s': required %s function '%s' "
				  "is NULL", d->name, nt_kind_name(d->kind), op);
	return 0;
}

int nt_desc_needs_minor(const nt_plugin_desc *d, uint32_t minor,
			const char *feature, nt_err *err)
{
	if (d->abi_minor >= minor)
		return 0;
	return nt_err_set(err, "plugin '%s' says ABI %u.%u, but %s is ABI "
			  "%d.%u: set .abi_minor = NT_ABI_MINOR (at least %u)",
			  d->name, d->abi_major, d->abi_minor, feature,
			  NT_ABI_MAJOR, minor, minor);
}

/* The values of enums that a minor added, as the descriptor shows them:
 * a plugin that uses one says that minor, so that an older host refuses
 * it plainly ("newer than this nutate") instead of misreading it.  (A
 * member a minor appended is read by struct_size, whatever the minor.)
 * The guards' NT_Q_HEAT_LOAD is checked when they are collected. */
static int check_minor_features(const nt_plugin_desc *d, nt_err *err)
{
	if (d->kind == NT_KIND_MASS &&
	    nt_desc_needs_minor(d, 6, "the mass kind (NT_KIND_MASS)", err))
		return NT_EINVAL;
	for (const nt_param *p = d->params; p && p->key; p++) {
		char what[160];
		if (p->type != NT_P_PLUGIN)
			continue;
		snprintf(what, sizeof what, "a plugin parameter (NT_P_PLUGIN, "
			 "key '%.80s')", p->key);
		if (nt_desc_needs_minor(d, 4, what, err))
			return NT_EINVAL;
	}
	return 0;
}

int nt_desc_check(const nt_plugin_desc *d, nt_err *err)
{
	if (check_version(d, err) || check_ops(d, err))
		return NT_EINVAL;
	if (nt_params_check(d->params, err)) {
		nt_err_wrap(err, "plugin '%s' parameter table", d->name);
		return NT_EINVAL;
	}
	return check_minor_features(d, err);
}

/* Under AddressSanitizer a dlclose()d plugin's leaks cannot be
 * symbolised, so plugins stay mapped until exit there. */
#if defined(__SANITIZE_ADDRESS__) || defined(NT_NO_DLCLOSE)
#define KEEP_MAPPED 1
#else
#define KEEP_MAPPED 0
#endif

/* The name descriptor d declares, when it can be read: one of another
 * major may be laid out otherwise, and one too small for it has none. */
static const char *declared_name(const nt_plugin_desc *d)
{
	return d && d->abi_major == NT_ABI_MAJOR &&
			       d->struct_size >= offsetof(nt_plugin_desc, name) +
							 sizeof d->name
		       ? d->name
		       : NULL;
}

/* Into f, refused: the names its descriptors 0 to last declare.  Only
 * for messages, so out of memory keeps fewer. */
static void keep_names(nt_plugin_file *f, nt_plugin_query_fn query,
		       uint32_t last)
{
	f->names = calloc(last + 1, sizeof *f->names);
	for (uint32_t i = 0; f->names && i <= last; i++) {
		const char *name = declared_name(query(i));
		if (name && (f->names[f->n_names] = strndup(name, 256)))
			f->n_names++;
	}
}

static int open_descriptors(nt_registry *reg, nt_plugin_file *f,
			    const char *path, int scanned, nt_err *err)
{
	nt_plugin_query_fn query;
	*(void **)&query = dlsym(f->handle, NT_PLUGIN_ENTRY);
	if (!query)
		return nt_err_set(err, "%s: no entry point '%s': not a nutate "
				  "plugin, or it was not defined with NT_EXPORT "
				  "(nutate/plugin.h)", path, NT_PLUGIN_ENTRY);
	const nt_plugin_desc *d = query(0);
	if (!d)
		return nt_err_set(err, "%s: %s(0) returned NULL: the file holds "
				  "no plugin", path, NT_PLUGIN_ENTRY);
	/* every descriptor checked before any is registered: a file with a
	 * bad one is refused whole, none of its plugins left usable */
	for (uint32_t i = 0; d && i < 256; d = query(++i))
		if (nt_desc_check(d, err)) {
			nt_err_wrap(err, "%s", path);
			if (scanned)
				keep_names(f, query, i);
			return NT_EINVAL;
		}
	d = query(0);
	for (uint32_t i = 0; d && i < 256; d = query(++i))
		if (add_plugin(reg, d, path, scanned))
			return nt_err_set(err, "out of memory");
	return 0;
}

/* Remember the file whose real path is real, opened as h. */
static int keep_file(nt_registry *reg, void *h, const char *real)
{
	char *copy = strdup(real);
	nt_plugin_file *f = copy ? realloc(reg->opened,
					   (reg->n_opened + 1) * sizeof *f)
				 : NULL;
	if (!f) {
		free(copy);
		return -1;
	}
	reg->opened = f;
	f += reg->n_opened++;
	*f = (nt_plugin_file){ .handle = h, .real = copy };
	return 0;
}

/* The file opened before under its real path, or NULL. */
static const nt_plugin_file *opened_before(const nt_registry *reg,
					   const char *real)
{
	for (size_t i = 0; i < reg->n_opened; i++)
		if (strcmp(reg->opened[i].real, real) == 0)
			return &reg->opened[i];
	return NULL;
}

/* Why dlopen() refused path: a file that is no shared object at all
 * (empty, text) is said to be one; for a shared object the usual cause
 * is a library it needs, which ldd(1) lists. */
static int dlopen_failed(const char *path, nt_err *err)
{
	const char *why = dlerror();
	unsigned char head[4] = { 0 };
	FILE *f = fopen(path, "rbe");
	size_t n = f ? fread(head, 1, sizeof head, f) : 0;
	if (f)
		fclose(f);
	if (n < 4 || memcmp(head, "\177ELF", 4) != 0)
		return nt_err_set(err, "dlopen(\"%s\") failed: %s; it is not "
				  "a shared object (no ELF header): build the "
				  "plugin with shared_module() or "
				  "'cc -shared -fPIC'", path, why);
	return nt_err_set(err, "dlopen(\"%s\") failed: %s; check its "
			  "dependencies with ldd(1)", path, why);
}

/* scanned: path was found by the scan of the search path (not named) */
static int open_file(nt_registry *reg, const char *path, int scanned,
		     nt_err *err)
{
	/* dlopen() of a FIFO would wait for a writer, and of a directory or
	 * a device says something obscure: only regular files are opened. */
	if (nt_check_regular(path, "plugin", err))
		return NT_EINVAL;
	char real[PATH_MAX];
	if (!realpath(path, real))
		snprintf(real, sizeof real, "%s", path);
	if (scanned && opened_before(reg, real))
		return 0; /* a directory on the search path twice, or a link */
	void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
	if (!h)
		return dlopen_failed(path, err);
	if (keep_file(reg, h, real)) {
		dlclose(h);
		return nt_err_set(err, "out of memory");
	}
	nt_plugin_file *f = &reg->opened[reg->n_opened - 1];
	int rc = open_descriptors(reg, f, path, scanned, err);
	f->checked = rc == 0;
	if (rc)
		f->refused = strdup(err->msg);
	return rc;
}

int nt_registry_open_file(nt_registry *reg, const char *path, nt_err *err)
{
	return open_file(reg, path, 0, err);
}

static int is_plugin_file(const char *name)
{
	size_t n = strlen(name);
	return n > 3 && strcmp(name + n - 3, ".so") == 0;
}

static int by_name(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* The plugin files of dir into *names, sorted by name (malloc'ed, *n of
 * them; -1 out of memory): the order of readdir is the file system's,
 * and two files holding one plugin name must resolve the same way on
 * every machine. */
static int plugin_files(DIR *d, char ***names, size_t *n)
{
	size_t cap = 0;
	struct dirent *e;
	*names = NULL, *n = 0;
	while ((e = readdir(d))) {
		if (!is_plugin_file(e->d_name))
			continue;
		if (*n == cap) {
			cap = cap ? 2 * cap : 16;
			char **more = realloc(*names, cap * sizeof *more);
			if (!more)
				return -1;
			*names = more;
		}
		if (!((*names)[*n] = strdup(e->d_name)))
			return -1;
		++*n;
	}
	if (*n)
		qsort(*names, *n, sizeof **names, by_name);
	return 0;
}

static int scan_dir(nt_registry *reg, const char *dir)
{
	DIR *d = opendir(dir);
	if (!d)
		return 0;
	size_t n;
	char **names;
	int rc = plugin_files(d, &names, &n);
	closedir(d);
	for (size_t i = 0; i < n; i++) {
		char path[PATH_MAX];
		nt_err err = { 0 };
		snprintf(path, sizeof path, "%s/%s", dir, names[i]);
		if (rc == 0 && open_file(reg, path, 1, &err))
			rc = remember_broken(reg, err.msg);
		free(names[i]);
	}
	free(names);
	return rc;
}

int nt_registry_scan(nt_registry *reg, nt_err *err)
{
	if (reg->scanned)
		return 0;
	reg->scanned = 1;
	for (size_t i = 0; i < reg->n_dirs; i++)
		if (scan_dir(reg, reg->dirs[i]))
			return nt_err_set(err, "out of memory");
	return 0;
}

/* An entry for descriptor d of the file at path: the search path's, or
 * one of its own when another file holds the name. */
static int entry_of(nt_registry *reg, const nt_plugin_desc *d,
		    const char *path, const nt_plugin_entry **out, nt_err *err)
{
	for (size_t i = 0; i < reg->n; i++)
		if (reg->plugins[i]->desc == d)
			return *out = reg->plugins[i], 0;
	for (size_t i = 0; i < reg->n_extra; i++)
		if (reg->extra[i]->desc == d)
			return *out = reg->extra[i], 0;
	nt_plugin_entry **x = realloc(reg->extra,
				      (reg->n_extra + 1) * sizeof *x);
	if (!x)
		return nt_err_set(err, "out of memory");
	reg->extra = x;
	if (!(x[reg->n_extra] = new_entry(d, path)))
		return nt_err_set(err, "out of memory");
	*out = x[reg->n_extra++];
	return 0;
}

/* The file at path into *out, its descriptors checked: opened once,
 * however often it is named, and refused again for the same reason.
 * The search path is scanned first, so that a file named by path never
 * shadows a plugin of the same name there. */
static int open_named(nt_registry *reg, const char *path,
		      const nt_plugin_file **out, nt_err *err)
{
	if (nt_registry_scan(reg, err))
		return NT_EINVAL;
	char real[PATH_MAX];
	const nt_plugin_file *f = realpath(path, real) ? opened_before(reg, real)
						       : NULL;
	if (f && !f->checked) /* refused by the scan, or named before */
		return nt_err_set(err, "%s", f->refused ? f->refused
					 : "its plugins were refused when it "
					   "was first opened");
	if (!f && nt_registry_open_file(reg, path, err))
		return NT_EINVAL;
	*out = f ? f : &reg->opened[reg->n_opened - 1];
	return 0;
}

static int find_by_path(nt_registry *reg, const char *path, nt_kind kind,
			const char *where, const nt_plugin_entry **out,
			nt_err *err)
{
	const nt_plugin_file *f;
	if (open_named(reg, path, &f, err)) {
		nt_err_wrap(err, "%s", where);
		return NT_EINVAL;
	}
	/* Its descriptors passed the checks; pick the first of `kind`. */
	nt_plugin_query_fn query;
	*(void **)&query = dlsym(f->handle, NT_PLUGIN_ENTRY);
	const nt_plugin_desc *d = query(0), *first = d;
	for (uint32_t i = 1; d && d->kind != kind && i < 256; i++)
		d = query(i);
	if (!d || d->kind != kind)
		return nt_err_set(err, "%s: %s holds no %s plugin (it holds "
				  "the %s plugin '%s')", where, path,
				  nt_kind_name(kind), nt_kind_name(first->kind),
				  first->name);
	return entry_of(reg, d, path, out, err);
}

/* "n" where the kind's name takes "an" ("an aero plugin"), else "". */
static const char *article_n(nt_kind kind)
{
	return kind == NT_KIND_AERO || kind == NT_KIND_ATMOSPHERE ? "n" : "";
}

/* The file of the search path that was refused and declares name. */
static const nt_plugin_file *refused_with(const nt_registry *reg,
					  const char *name)
{
	for (size_t i = 0; i < reg->n_opened; i++)
		for (size_t k = 0; k < reg->opened[i].n_names; k++)
			if (strcmp(reg->opened[i].names[k], name) == 0)
				return &reg->opened[i];
	return NULL;
}

/* The search path as "DIR:DIR", cut to len. */
static void search_path_text(const nt_registry *reg, char *buf, size_t len)
{
	size_t n = 0;
	buf[0] = '\0';
	for (size_t i = 0; i < reg->n_dirs && n < len; i++)
		n += (size_t)snprintf(buf + n, len - n, "%s%s", i ? ":" : "",
				      reg->dirs[i]);
}

/* The message of a name the search path has no plugin of: the file
 * that declares it when one was refused (the reason it is missing), or
 * the nearest name of kind (0: of any kind) and the broken files
 * skipped; with no name near, the search path too. */
static int unknown_plugin(const nt_registry *reg, const char *name,
			  nt_kind kind, nt_err *err)
{
	const nt_plugin_file *f = refused_with(reg, name);
	if (f && f->refused)
		return nt_err_set(err, "plugin '%s' is in a broken file, which "
				  "was skipped: %s", name, f->refused);
	const char *names[256] = { 0 }; /* gcc cannot tell n = 0 reads none */
	size_t n = 0;
	for (size_t i = 0; i < reg->n && n < 256; i++)
		if (!kind || reg->plugins[i]->desc->kind == kind)
			names[n++] = reg->plugins[i]->desc->name;
	const char *near = nt_suggest(name, names, n);
	char skipped[64] = ""; /* said only when there were some */
	if (reg->n_broken)
		snprintf(skipped, sizeof skipped, " (%zu broken plugin file%s "
			 "skipped)", reg->n_broken,
			 reg->n_broken == 1 ? "" : "s");
	/* when no name is near: those there are, or that there are none */
	char more[512] = "";
	if (!near && kind && n) {
		char list[480];
		nt_list_names(names, n, list, sizeof list);
		snprintf(more, sizeof more, " (the %s plugins: %s)",
			 nt_kind_name(kind), list);
	}
	char path[256];
	search_path_text(reg, path, sizeof path);
	if (reg->n == 0) /* said only when no plugin was found at all */
		snprintf(more, sizeof more, ": no plugin was found in the "
			 "search path%s%s", reg->n_dirs ? ", " : " (it has no "
			 "directory)", path);
	/* with none near, where it was looked for (last: the longest) */
	char searched[300] = "";
	if (!near && reg->n && reg->n_dirs)
		snprintf(searched, sizeof searched, "; the search path is %s",
			 path);
	char hint[300];
	return nt_err_set(err, "unknown plugin '%s'%s%s%s%s", name,
			  nt_did_you_mean(hint, sizeof hint, "; ", '\'', near),
			  more, skipped, searched);
}

static int find_by_name(nt_registry *reg, const char *name, nt_kind kind,
			const char *where, const nt_plugin_entry **out,
			nt_err *err)
{
	if (nt_registry_scan(reg, err))
		return NT_EINVAL;
	const nt_plugin_entry *p = lookup(reg, name);
	if (!p) {
		unknown_plugin(reg, name, kind, err);
		nt_err_wrap(err, "%s", where);
		return NT_EINVAL;
	}
	if (p->desc->kind != kind)
		return nt_err_set(err, "%s: plugin '%s' (%s) is a%s %s plugin, "
				  "not a%s %s plugin", where, name, p->file,
				  article_n(p->desc->kind),
				  nt_kind_name(p->desc->kind), article_n(kind),
				  nt_kind_name(kind));
	*out = p;
	return 0;
}

int nt_registry_find(nt_registry *reg, const char *name, nt_kind kind,
		     const char *where, const nt_plugin_entry **out,
		     nt_err *err)
{
	if (!*name)
		return nt_err_set(err, "%s: an empty plugin name: expected the "
				  "name of a%s %s plugin or the path of a .so "
				  "file", where,
				  article_n(kind), nt_kind_name(kind));
	if (reg->lock) /* NULL in a registry not made by init */
		pthread_mutex_lock(reg->lock);
	int rc = strchr(name, '/')
			 ? find_by_path(reg, name, kind, where, out, err)
			 : find_by_name(reg, name, kind, where, out, err);
	if (reg->lock)
		pthread_mutex_unlock(reg->lock);
	return rc;
}

/* The index-th plugin of f, which passed the checks (opened as path). */
static int nth_plugin(nt_registry *reg, const nt_plugin_file *f,
		      const char *path, size_t index,
		      const nt_plugin_entry **out, nt_err *err)
{
	nt_plugin_query_fn query;
	*(void **)&query = dlsym(f->handle, NT_PLUGIN_ENTRY);
	uint32_t n = 0;
	while (n < 256 && query(n))
		n++;
	if (index >= n)
		return nt_err_set(err, "%s holds %u plugin%s, not %zu", path, n,
				  n == 1 ? "" : "s", index + 1);
	return entry_of(reg, query((uint32_t)index), path, out, err);
}

int nt_registry_file_plugin(nt_registry *reg, const char *path, size_t index,
			    const nt_plugin_entry **out, nt_err *err)
{
	/* without a '/', dlopen() would search the library path instead */
	if (!strchr(path, '/'))
		return nt_err_set(err, "'%s' is no path to a plugin file (it "
				  "has no '/'): write ./%s", path, path);
	if (reg->lock)
		pthread_mutex_lock(reg->lock);
	const nt_plugin_file *f;
	int rc = open_named(reg, path, &f, err);
	if (rc == 0)
		rc = nth_plugin(reg, f, path, index, out, err);
	if (reg->lock)
		pthread_mutex_unlock(reg->lock);
	return rc;
}

int nt_registry_lookup(const nt_registry *reg, const char *name,
		       const nt_plugin_entry **out, nt_err *err)
{
	if (reg->lock)
		pthread_mutex_lock(reg->lock);
	*out = lookup(reg, name);
	int rc = *out ? 0 : unknown_plugin(reg, name, (nt_kind)0, err);
	if (reg->lock)
		pthread_mutex_unlock(reg->lock);
	return rc;
}

const char *nt_registry_broken_of(const nt_registry *reg, const char *name)
{
	if (reg->lock)
		pthread_mutex_lock(reg->lock);
	const nt_plugin_file *f = refused_with(reg, name);
	/* reg->opened may move once unlocked, the text of a reason not */
	const char *why = f ? f->refused : NULL;
	if (reg->lock)
		pthread_mutex_unlock(reg->lock);
	return why;
}

const char *nt_registry_read_file(nt_registry *reg, const char *path,
				  size_t limit, size_t *len, nt_err *err)
{
	if (reg->lock)
		pthread_mutex_lock(reg->lock);
	const char *text = nt_file_cache_read(&reg->files, path, limit, len,
					      err);
	if (reg->lock)
		pthread_mutex_unlock(reg->lock);
	return text;
}

const char *nt_registry_sha256(nt_registry *reg, const nt_plugin_entry *e)
{
	/* the digest is the registry's cache in its own entry */
	nt_plugin_entry *mine = (nt_plugin_entry *)e;
	if (reg->lock)
		pthread_mutex_lock(reg->lock);
	if (!mine->sha256[0])
		nt_sha256_file(mine->file, mine->sha256);
	if (reg->lock)
		pthread_mutex_unlock(reg->lock);
	return e->sha256;
}

void nt_registry_close(nt_registry *reg)
{
	for (size_t i = 0; i < reg->n; i++)
		free_entry(reg->plugins[i]);
	for (size_t i = 0; i < reg->n_extra; i++)
		free_entry(reg->extra[i]);
	for (size_t i = 0; i < reg->n_broken; i++)
		free(reg->broken[i]);
	for (size_t i = 0; i < reg->n_dirs; i++)
		free(reg->dirs[i]);
	for (size_t i = 0; i < reg->n_opened; i++) {
		if (!KEEP_MAPPED)
			dlclose(reg->opened[i].handle);
		free(reg->opened[i].real);
		free(reg->opened[i].refused);
		for (size_t k = 0; k < reg->opened[i].n_names; k++)
			free(reg->opened[i].names[k]);
		free(reg->opened[i].names);
	}
	free(reg->extra);
	free(reg->plugins);
	free(reg->broken);
	free(reg->opened);
	free(reg->dirs);
	nt_file_cache_free(&reg->files);
	if (reg->lock)
		pthread_mutex_destroy(reg->lock);
	free(reg->lock);
	*reg = (nt_registry){ 0 };
}
