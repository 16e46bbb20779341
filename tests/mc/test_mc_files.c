/* test_mc_files.c - a campaign opens no file per run: `nutate mc` of
 * configs/mc/strang-steep-low.ini under `strace -f` makes as many openat,
 * open, getdents64, readlink and readlinkat calls for 200 runs as for 20
 * (the config is read, the plugin directories scanned and the plugin
 * files mapped once, before the workers are forked), at -j 1 (in the
 * process) and at -j 2.  A campaign that read its config or opened a
 * plugin for each run fails it.  So does one whose `table` aero plugin
 * is created again for every run (its reference area is dispersed) and
 * read its CSV file each time: the host reads a plugin's file once per
 * context (nt_host.read_file).  Skipped (exit 77) when strace is not
 * found or cannot trace here.
 *
 * argv[1]: the nutate program. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include "../remove_tree.h"

static const char *nutate, *campaign;
static char strang[1024], table[1024], tmp[64] = "/tmp/nutate-mc-files-XXXXXX";

static const char *const watched[] = { "openat", "open", "getdents64",
				       "readlink", "readlinkat", NULL };

/* Run argv, its output into /dev/null; the exit status. */
static int run(char *const *argv)
{
	fflush(NULL);
	pid_t pid = fork();
	if (pid == 0) {
		int fd = open("/dev/null", O_WRONLY);
		dup2(fd, 1);
		dup2(fd, 2);
		execvp(argv[0], argv);
		_exit(127);
	}
	int st = 0;
	waitpid(pid, &st, 0);
	return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
}

/* The calls of a watched system call in strace's log (each call's first
 * line: "PID name(" or, resumed, "PID <... name resumed>", not
 * counted). */
static size_t count_calls(const char *log)
{
	FILE *f = fopen(log, "r");
	if (!f)
		fail_msg("no strace log %s", log);
	char line[8192];
	size_t n = 0;
	while (fgets(line, sizeof line, f)) {
		const char *p = line + strspn(line, "0123456789 ");
		for (size_t i = 0; watched[i]; i++) {
			size_t k = strlen(watched[i]);
			n += strncmp(p, watched[i], k) == 0 && p[k] == '(';
		}
	}
	fclose(f);
	return n;
}

/* The watched calls of a campaign of `runs` runs on `workers`. */
static size_t calls_of(const char *runs, const char *workers)
{
	char log[256], dir[256];
	static int k;
	snprintf(log, sizeof log, "%s/strace-%d.log", tmp, ++k);
	snprintf(dir, sizeof dir, "%s/mc-%d", tmp, k);
	char *const argv[] = {
		"strace", "-f", "-qq", "-e",
		"trace=openat,open,getdents64,readlink,readlinkat", "-o", log,
		(char *)nutate, "mc", (char *)campaign, "-n", (char *)runs, "-j",
		(char *)workers, "-o", dir, "--no-plot", NULL
	};
	assert_int_equal(run(argv), 0);
	return count_calls(log);
}

static void no_file_per_run(const char *config)
{
	campaign = config;
	const char *const workers[] = { "1", "2" };
	for (size_t i = 0; i < 2; i++) {
		size_t few = calls_of("20", workers[i]);
		size_t many = calls_of("200", workers[i]);
		print_message("-j %s: %zu calls for 20 runs, %zu for 200\n",
			      workers[i], few, many);
		assert_true(few > 0); /* the trace saw the start-up */
		assert_int_equal(many, few);
	}
}

static void test_no_file_per_run(void **state)
{
	(void)state;
	no_file_per_run(strang);
}

/* The Strang campaign with the table aero plugin, its reference area
 * dispersed: the plugin is created again for every run. */
static void test_table_read_once(void **state)
{
	(void)state;
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	char path[1024];
	snprintf(path, sizeof path, "%s/configs/mc/strang-steep-low.ini",
		 root ? root : ".");
	FILE *in = fopen(path, "r");
	FILE *out = fopen(table, "w");
	assert_non_null(in);
	assert_non_null(out);
	char line[4096];
	int skip = 0;
	while (fgets(line, sizeof line, in)) {
		if (line[0] == '[') /* its own [aero] is replaced below */
			skip = strncmp(line, "[aero]", 6) == 0;
		if (!skip)
			fputs(line, out);
	}
	fprintf(out, "aero.reference_area = uniform 3.1 ft^2 3.2 ft^2\n\n"
		"[aero]\nplugin = table\nfile = %s/configs/regress/tables/"
		"cone.csv\nreference_area = 3.1416 ft^2\nreference_length = "
		"2 ft\n", root ? root : ".");
	fclose(in);
	fclose(out);
	no_file_per_run(table);
}

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: test_mc_files NUTATE\n");
		return 1;
	}
	nutate = argv[1];
#if defined(__SANITIZE_ADDRESS__)
	/* LeakSanitizer stops a program that runs under ptrace (strace):
	 * the plain build counts the system calls. */
	fprintf(stderr, "test_mc_files: not under AddressSanitizer: skipped\n");
	return 77;
#endif
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	snprintf(strang, sizeof strang, "%s/configs/mc/strang-steep-low.ini",
		 root ? root : ".");
	char *const probe[] = { "strace", "-f", "-qq", "-o", "/dev/null",
				"true", NULL };
	if (run(probe) != 0) {
		printf("skipped: strace is not found or cannot trace here\n");
		return 77;
	}
	if (!mkdtemp(tmp))
		return 1;
	snprintf(table, sizeof table, "%s/table.ini", tmp);
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_no_file_per_run),
		cmocka_unit_test(test_table_read_once),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	remove_tree(tmp);
	return rc;
}
