/* run_args.c - see run_args.h. */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "run_args.h"

int run_args_parse(int argc, char **argv, run_args *a)
{
	*a = (run_args){ 0 };
	for (int i = 0; i < argc; i++) {
		const char *arg = argv[i];
		int has_value = i + 1 < argc;
		if (strcmp(arg, "-s") == 0 && has_value &&
		    a->n_overrides == NT_MAX_OVERRIDES) {
			fprintf(stderr, "nutate: more than %d -s overrides; "
				"put them in the config\n", NT_MAX_OVERRIDES);
			return -1;
		} else if (strcmp(arg, "-s") == 0 && has_value)
			a->overrides[a->n_overrides++] = argv[++i];
		else if (strcmp(arg, "-o") == 0 && has_value)
			a->output_dir = argv[++i];
		else if (strcmp(arg, "-v") == 0)
			a->verbose = 1;
		else if (strcmp(arg, "--plot") == 0)
			a->plot = 1;
		else if (strcmp(arg, "--view") == 0)
			a->view = 1;
		else if (arg[0] != '-' && !a->config)
			a->config = arg;
		else {
			fprintf(stderr, "nutate: unexpected argument '%s' "
				"(see 'nutate --help')\n", arg);
			return -1;
		}
	}
	return 0;
}

const char *run_args_name(const run_args *a)
{
	return a->config ? a->config : "<built-in steep-low>";
}

/* [output] key = value for an option (-o, --view); not when the file
 * gives the key several times: the model refuses that, by its lines. */
static int set_output(nutate_doc *doc, const char *key, const char *value,
		      nutate_error *err)
{
	if (nutate_doc_count(doc, "output", key) > 1)
		return 0;
	return nutate_doc_set(doc, "output", key, value, err);
}

nutate_doc *run_args_doc(const run_args *a)
{
	nutate_doc *doc;
	nutate_error err = { 0 };
	int rc = a->config ? nutate_doc_read(&doc, a->config, &err)
			   : nutate_doc_parse(&doc, run_args_name(a),
					      nt_default_config, &err);
	/* the replay wants the attitude at every step, to show the spin */
	if (rc == 0 && a->view)
		rc = set_output(doc, "interval", "0 s", &err);
	for (size_t i = 0; rc == 0 && i < a->n_overrides; i++)
		rc = nutate_doc_assign(doc, a->overrides[i], &err);
	if (rc == 0 && a->output_dir)
		rc = set_output(doc, "directory", a->output_dir, &err);
	if (rc == 0)
		return doc;
	fprintf(stderr, "nutate: %s\n", err.msg);
	nutate_doc_free(doc);
	return NULL;
}
