/* cmd_view.c - `nutate view [DIR] [DIR2] [-o FILE]`: the 3-D replay of a
 * run already made, or of two overlaid, as one HTML page (docs/viewer.md). */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "commands.h"
#include "view.h"

/* The page a run's directory holds when no -o names another. */
static const char page_name[] = "view.html";

int nt_cmd_view_dirs(const char *const *dirs, size_t n, const char *out)
{
	char path[1100];
	if (!out) {
		snprintf(path, sizeof path, "%s/%s", dirs[0], page_name);
		out = path;
	}
	nutate_error err = { 0 };
	int rc = nt_view_write(dirs, n, out, &err);
	if (rc) {
		fprintf(stderr, "nutate: view: %s\n", err.msg);
		/* a run it cannot show is an input not what the command
		 * reads (2); a page it cannot write, a failure (1) */
		return rc == -2 ? NT_EXIT_FAILED : NT_EXIT_USAGE;
	}
	printf("view: %s (open it in a browser)\n", out);
	return NT_EXIT_OK;
}

void nt_cmd_view_page_remove(const char *dir)
{
	char path[1100];
	snprintf(path, sizeof path, "%s/%s", dir, page_name);
	remove(path);
}

int nt_cmd_view(int argc, char **argv)
{
	const char *dirs[2], *out = NULL;
	size_t n = 0;
	for (int i = 0; i < argc; i++) {
		if (strcmp(argv[i], "-o") == 0 && i + 1 < argc)
			out = argv[++i];
		else if (argv[i][0] == '-')
			return nt_cli_usage_error("view", "unknown option '%s'",
						  argv[i]);
		else if (n == 2)
			return nt_cli_usage_error("view", "shows one run or "
						  "two, not also '%s'",
						  argv[i]);
		else
			dirs[n++] = argv[i];
	}
	if (n == 0)
		dirs[n++] = "nutate-out";
	for (size_t i = 0; i < n; i++) {
		int rc = nt_cli_run_dir("view", dirs[i]);
		if (rc)
			return rc;
	}
	return nt_cmd_view_dirs(dirs, n, out);
}
