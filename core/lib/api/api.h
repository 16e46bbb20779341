/* api.h - what the public handles of nutate.h hold (the library's own:
 * callers see them as opaque). */
#ifndef NUTATE_API_H
#define NUTATE_API_H

#include "ini_file.h"
#include "loader.h"
#include "model.h"
#include "nutate/nutate.h"

struct nutate_context {
	nt_registry registry; /* scanned when the context is made */
	nutate_log_fn log;
	void *log_user;
	int log_level; /* the highest level passed to log */
	const nutate_section_info **declared; /* by applications */
	size_t n_declared;
	const char **declared_names; /* their names, NULL-terminated */
};

/* A document: its own INI, or a view of a model's. */
struct nutate_doc {
	nt_ini own;
	nt_ini *ini; /* &own, or the model's */
};

struct nutate_model {
	nt_model m;
	nutate_context *ctx;
	nutate_doc view; /* nutate_model_doc(): a view of m.ini */
};

/* err, or a scratch buffer when the caller passed NULL. */
#define NT_ERR_OR_SCRATCH(err)                                                 \
	nt_err scratch_err_;                                                   \
	if (!(err))                                                            \
	(err) = &scratch_err_

/* NT_EINVAL, with err naming the call and the argument, when the pointer
 * p that the call cannot do without is NULL (after NT_ERR_OR_SCRATCH):
 * a caller's slip is a status to read, not a crash. */
#define NT_NEED(p, err)                                                        \
	if (!(p))                                                              \
	return nt_err_set(err, "%s: the argument '%s' is NULL", __func__, #p)

#endif
