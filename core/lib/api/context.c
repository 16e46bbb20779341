/* context.c - nutate_context: the plugins of a search path, scanned
 * once, and the sections applications declare. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "api.h"
#include "call_scope.h"
#include "config.h"
#include "error.h"
#include "settings.h"
#include "suggest.h"

#ifndef NT_VERSION
#define NT_VERSION "0.0.0"
#endif

NUTATE_API const char *nutate_version(void)
{
	return NT_VERSION;
}

NUTATE_API const char *nutate_suggest(const char *word,
				      const char *const *candidates, size_t n)
{
	return nt_suggest(word, candidates, n);
}

NUTATE_API const char *nutate_did_you_mean(char *buf, size_t len,
					   const char *sep, char quote,
					   const char *near)
{
	return nt_did_you_mean(buf, len, sep, quote, near);
}

NUTATE_API int nutate_error_set(nutate_error *err, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	if (err)
		nt_msg_vformat(err->msg, sizeof err->msg, fmt, ap);
	va_end(ap);
	return NT_EINVAL;
}

NUTATE_API void nutate_text_fit(char *buf, size_t len, const char *text)
{
	if (buf && len)
		nt_msg_format(buf, len, "%s", text ? text : "");
}

NUTATE_API void nutate_error_wrap(nutate_error *err, const char *fmt, ...)
{
	char prefix[2048];
	va_list ap;
	va_start(ap, fmt);
	nt_msg_vformat(prefix, sizeof prefix, fmt, ap);
	va_end(ap);
	if (err)
		nt_err_wrap(err, "%s", prefix);
}

NUTATE_API int nutate_context_new(nutate_context **out,
				  const nutate_context_options *opt,
				  nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(out, err);
	nutate_context_options o = opt ? *opt : (nutate_context_options){ 0 };
	*out = NULL;
	nutate_context *c = calloc(1, sizeof *c);
	if (!c)
		return nt_err_set(err, "out of memory");
	c->log = o.log;
	c->log_user = o.log_user;
	c->log_level = NT_LOG_INFO;
	c->declared_names = calloc(1, sizeof *c->declared_names);
	if (!c->declared_names) {
		free(c);
		return nt_err_set(err, "out of memory");
	}
	if (nt_registry_init_path(&c->registry, o.plugin_path,
				  o.no_default_path, err) ||
	    nt_registry_scan(&c->registry, err)) {
		nutate_context_free(c);
		return NT_EINVAL;
	}
	*out = c;
	return 0;
}

NUTATE_API void nutate_context_free(nutate_context *c)
{
	NT_CALL_SCOPE; /* closing a plugin file runs its code */
	if (!c)
		return;
	nt_registry_close(&c->registry);
	free(c->declared);
	free(c->declared_names);
	free(c);
}

NUTATE_API void nutate_context_set_log_level(nutate_context *c, int level)
{
	c->log_level = level;
}

static void info_of(const nt_plugin_entry *e, nutate_plugin_info *out)
{
	static const nt_param none[] = { { 0 } };
	const nt_plugin_desc *d = e->desc;
	*out = (nutate_plugin_info){
		.name = d->name,
		.version = d->version ? d->version : "",
		.doc = d->doc ? d->doc : "",
		.file = e->file,
		.kind = d->kind,
		.kind_name = nt_kind_name(d->kind),
		.params = d->params ? d->params : none,
		.abi_major = d->abi_major,
		.abi_minor = d->abi_minor,
	};
}

NUTATE_API size_t nutate_plugin_count(const nutate_context *c)
{
	return c->registry.n;
}

NUTATE_API int nutate_plugin_get(const nutate_context *c, size_t i,
				 nutate_plugin_info *out)
{
	if (i >= c->registry.n)
		return NT_EINVAL;
	info_of(c->registry.plugins[i], out);
	return 0;
}

NUTATE_API int nutate_plugin_find(const nutate_context *c, const char *name,
				  nutate_plugin_info *out, nutate_error *err)
{
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(c, err);
	NT_NEED(name, err);
	NT_NEED(out, err);
	const nt_plugin_entry *e;
	if (nt_registry_lookup(&c->registry, name, &e, err))
		return NT_EINVAL;
	info_of(e, out);
	return 0;
}

NUTATE_API int nutate_plugin_file(nutate_context *c, const char *path,
				  size_t i, nutate_plugin_info *out,
				  nutate_error *err)
{
	NT_CALL_SCOPE; /* the file may be opened: its code, its checks */
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(c, err);
	NT_NEED(path, err);
	NT_NEED(out, err);
	const nt_plugin_entry *e;
	if (nt_registry_file_plugin(&c->registry, path, i, &e, err))
		return NT_EINVAL;
	info_of(e, out);
	return 0;
}

NUTATE_API int nutate_section_plugin(nutate_context *c, const nutate_doc *doc,
				     const char *section,
				     nutate_plugin_info *out, nutate_error *err)
{
	NT_CALL_SCOPE; /* a path in the section opens its file */
	NT_ERR_OR_SCRATCH(err);
	NT_NEED(c, err);
	NT_NEED(doc, err);
	NT_NEED(section, err);
	NT_NEED(out, err);
	const nt_plugin_entry *e;
	if (nt_section_plugin(&c->registry, doc->ini, section, &e, err))
		return NT_EINVAL;
	info_of(e, out);
	return 0;
}

NUTATE_API const char *nutate_broken_find(const nutate_context *c,
					  const char *name)
{
	return nt_registry_broken_of(&c->registry, name);
}

NUTATE_API size_t nutate_broken_count(const nutate_context *c)
{
	return c->registry.n_broken;
}

NUTATE_API const char *nutate_broken_get(const nutate_context *c, size_t i)
{
	return i < c->registry.n_broken ? c->registry.broken[i] : NULL;
}

NUTATE_API size_t nutate_search_dir_count(const nutate_context *c)
{
	return c->registry.n_dirs;
}

NUTATE_API const char *nutate_search_dir_get(const nutate_context *c,
					     size_t i)
{
	return i < c->registry.n_dirs ? c->registry.dirs[i] : NULL;
}

NUTATE_API int nutate_context_declare(nutate_context *c,
				      const nutate_section_info *section,
				      nutate_error *err)
{
	NT_CALL_SCOPE;
	NT_ERR_OR_SCRATCH(err);
	if (!section || !section->name || !*section->name)
		return nt_err_set(err, "a declared section needs a name");
	if (nt_model_own_section(section->name))
		return nt_err_set(err, "section [%s] is read by the model itself "
				  "(a core or plugin section): an application "
				  "declares sections of its own", section->name);
	if (nt_params_check(section->params, err)) {
		nt_err_wrap(err, "section [%s]", section->name);
		return NT_EINVAL;
	}
	for (size_t i = 0; i < c->n_declared; i++)
		if (strcmp(c->declared[i]->name, section->name) == 0)
			return nt_err_set(err, "section [%s] is declared "
					  "already", section->name);
	size_t n = c->n_declared + 1;
	const nutate_section_info **d = realloc(c->declared, n * sizeof *d);
	if (d)
		c->declared = d;
	const char **names = d ? realloc(c->declared_names,
					 (n + 1) * sizeof *names)
			       : NULL;
	if (!names)
		return nt_err_set(err, "out of memory");
	c->declared_names = names;
	d[c->n_declared] = section;
	names[c->n_declared] = section->name;
	names[n] = NULL;
	c->n_declared = n;
	return 0;
}

NUTATE_API size_t nutate_declared_count(const nutate_context *c)
{
	return c->n_declared;
}

NUTATE_API const nutate_section_info *nutate_declared_get(
	const nutate_context *c, size_t i)
{
	return i < c->n_declared ? c->declared[i] : NULL;
}

NUTATE_API const nutate_section_info *nutate_core_sections(void)
{
	return nt_core_sections;
}

NUTATE_API const char *nutate_param_type_name(nt_ptype type)
{
	return nt_ptype_name(type);
}
