/* nutate_model.h - a nutate model built as an embedding program builds
 * it, through the public API alone (nutate/nutate.h): a context, the
 * config read as a document, SECTION.KEY=VALUE overrides applied, the
 * model made.  nutate_api.c and peers.c's side-by-side mode. */
#ifndef PEERS_NUTATE_MODEL_H
#define PEERS_NUTATE_MODEL_H

#include "nutate/nutate.h"

static inline int pn_build(nutate_context **ctx, nutate_model **m,
			   const char *config, int n_sets, char **sets,
			   nutate_error *err)
{
	nutate_doc *doc = NULL;
	int rc = nutate_context_new(ctx, NULL, err);
	if (rc == 0)
		rc = nutate_doc_read(&doc, config, err);
	for (int i = 0; rc == 0 && i < n_sets; i++)
		rc = nutate_doc_assign(doc, sets[i], err);
	if (rc == 0)
		rc = nutate_model_new(m, *ctx, doc, err);
	nutate_doc_free(doc);
	return rc;
}

#endif
