/* context.c - the context the commands share (see cli.h). */
#include <stdio.h>

#include "apps.h"
#include "cli.h"

volatile sig_atomic_t nt_cli_stop;

static void on_signal(int sig)
{
	(void)sig;
	nt_cli_stop = 1;
}

void nt_cli_catch_signals(void)
{
	struct sigaction sa = { .sa_handler = on_signal };
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
}

static int verbose_log;

static void print_log(void *user, int level, const char *plugin,
		      const char *message)
{
	static const char *const names[] = { "error", "warning", "info",
					     "debug" };
	(void)user;
	if (level > NT_LOG_WARN && !(verbose_log && level == NT_LOG_INFO))
		return;
	fprintf(stderr, "nutate: %s: %s: %s\n", plugin, names[level], message);
}

nutate_context *nt_cli_context(int verbose)
{
	nutate_context *ctx;
	nutate_error err = { 0 };
	verbose_log = verbose;
	nutate_context_options opt = { .log = print_log };
	if (nutate_context_new(&ctx, &opt, &err))
		ctx = NULL;
	else if (nt_apps_declare(ctx, &err)) {
		nutate_context_free(ctx);
		ctx = NULL;
	}
	if (ctx) /* information is dropped in the library unless asked for */
		nutate_context_set_log_level(ctx, verbose ? NT_LOG_INFO
							  : NT_LOG_WARN);
	if (!ctx)
		fprintf(stderr, "nutate: %s\n", err.msg);
	return ctx;
}

int nt_cli_exit_status(int app_status, const nutate_error *err)
{
	int said = app_status == NT_APP_FAILED || app_status == NT_APP_OK;
	if (!said && err && err->msg[0])
		fprintf(stderr, "nutate: %s\n", err->msg);
	return app_status == NT_APP_OK	      ? NT_EXIT_OK
	       : app_status == NT_APP_FAILED ||
			 app_status == NT_APP_UNWRITTEN
		       ? NT_EXIT_FAILED
		       : NT_EXIT_USAGE;
}
