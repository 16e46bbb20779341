/* test_mc_mpi.c - a distributed campaign (core/apps/mc/mc_mpi.c): `mpirun
 * --oversubscribe -n 2 nutate mc` writes the same mc.csv, mc-summary.ini
 * and footprint files, byte for byte, as a serial run with -j 2; so do 3
 * ranks in rounds of 4 runs, and a resumed MPI campaign.  Skipped (exit
 * 77) when nutate was built without -Dmpi=true or mpirun is not found.
 *
 * argv[1]: the nutate program. */
#ifndef NT_HAVE_MPI
#include <stdio.h>

int main(void)
{
	printf("skipped: nutate was built without MPI (meson -Dmpi=true)\n");
	return 77;
}
#else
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

static const char *nutate;
static char campaign[1024], tmp[64] = "/tmp/nutate-mc-mpi-XXXXXX";

static int on_path(const char *name)
{
	const char *path = getenv("PATH");
	char buf[4096];
	snprintf(buf, sizeof buf, "%s", path ? path : "");
	for (char *save = NULL, *d = strtok_r(buf, ":", &save); d;
	     d = strtok_r(NULL, ":", &save)) {
		char f[4200];
		snprintf(f, sizeof f, "%s/%s", d, name);
		if (access(f, X_OK) == 0)
			return 1;
	}
	return 0;
}

/* Run argv with its output in tmp/NAME.log; the exit status. */
static int run(char *const *argv, const char *name)
{
	char log[256];
	snprintf(log, sizeof log, "%s/%s.log", tmp, name);
	fflush(NULL);
	pid_t pid = fork();
	if (pid == 0) {
		int fd = open(log, O_WRONLY | O_CREAT | O_TRUNC, 0666);
		dup2(fd, 1);
		dup2(fd, 2);
		execvp(argv[0], argv);
		_exit(127);
	}
	int st = 0;
	waitpid(pid, &st, 0);
	int rc = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
	if (rc) {
		char cmd[300];
		snprintf(cmd, sizeof cmd, "cat %s >&2", log);
		if (system(cmd)) {
		}
	}
	return rc;
}

static int mpi_mc(int ranks, const char *name, const char *runs,
		  const char *chunk, int resume, const char *until)
{
	char n[16], dir[256];
	snprintf(n, sizeof n, "%d", ranks);
	snprintf(dir, sizeof dir, "%s/%s", tmp, name);
	char *argv[32];
	int k = 0;
	argv[k++] = "mpirun";
	if (geteuid() == 0)
		argv[k++] = "--allow-run-as-root";
	argv[k++] = "--oversubscribe";
	argv[k++] = "-n";
	argv[k++] = n;
	argv[k++] = "-x";
	argv[k++] = "NUTATE_PLUGIN_PATH";
	argv[k++] = (char *)nutate;
	argv[k++] = "mc";
	argv[k++] = campaign;
	argv[k++] = "-n";
	argv[k++] = (char *)runs;
	argv[k++] = "-o";
	argv[k++] = dir;
	argv[k++] = "--no-plot";
	if (chunk) {
		argv[k++] = "--chunk";
		argv[k++] = (char *)chunk;
	}
	if (resume)
		argv[k++] = "--resume";
	if (until) {
		argv[k++] = "--until";
		argv[k++] = (char *)until;
	}
	argv[k] = NULL;
	return run(argv, name);
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f)
		fail_msg("cannot read %s", path);
	fseek(f, 0, SEEK_END);
	long n = ftell(f);
	rewind(f);
	char *s = malloc((size_t)n + 1);
	assert_non_null(s);
	assert_int_equal(fread(s, 1, (size_t)n, f), (size_t)n);
	s[n] = '\0';
	fclose(f);
	return s;
}

/* text without its "date = " line (mc-summary.ini's [provenance] says
 * when it was written: the one line two equal campaigns differ in). */
static char *undated(char *text)
{
	char *d = strstr(text, "\ndate = ");
	if (d) {
		char *end = strchr(d + 1, '\n');
		memmove(d, end ? end : d + strlen(d),
			strlen(end ? end : d + strlen(d)) + 1);
	}
	return text;
}

static void assert_same_files(const char *a, const char *b)
{
	static const char *const files[] = { "mc.csv", "mc-summary.ini",
					     "footprint.dat", "footprint.gp",
					     "histograms.dat", "histograms.gp" };
	for (size_t i = 0; i < sizeof files / sizeof *files; i++) {
		char pa[300], pb[300];
		snprintf(pa, sizeof pa, "%s/%s/%s", tmp, a, files[i]);
		snprintf(pb, sizeof pb, "%s/%s/%s", tmp, b, files[i]);
		char *x = undated(slurp(pa)), *y = undated(slurp(pb));
		if (strcmp(x, y) != 0)
			fail_msg("%s and %s differ", pa, pb);
		free(x), free(y);
	}
}

static void test_serial_equals_mpi(void **state)
{
	(void)state;
	char dir[256];
	snprintf(dir, sizeof dir, "%s/serial", tmp);
	char *argv[] = { (char *)nutate, "mc", campaign, "-n", "20", "-j", "2",
			 "-o", dir, "--no-plot", NULL };
	assert_int_equal(run(argv, "serial"), 0);
	assert_int_equal(mpi_mc(2, "mpi2", "20", NULL, 0, NULL), 0);
	assert_same_files("serial", "mpi2");
	/* Three ranks, rounds of 4 runs a rank: 2 rounds, uneven shares. */
	assert_int_equal(mpi_mc(3, "mpi3", "20", "4", 0, NULL), 0);
	assert_same_files("serial", "mpi3");
	/* The log says it ran on the ranks. */
	char log[300];
	snprintf(log, sizeof log, "%s/mpi3.log", tmp);
	char *text = slurp(log);
	assert_non_null(strstr(text, "on 3 x 1 worker"));
	free(text);
}

static void test_mpi_resume(void **state)
{
	(void)state;
	char path[300];
	snprintf(path, sizeof path, "%s/serial/mc.csv", tmp);
	char *csv = slurp(path), *p = csv;
	for (int k = 0; k < 8; k++)
		p = strchr(p, '\n') + 1;
	p[10] = '\0'; /* rows 0-6 and the start of row 7 */
	char dir[256];
	snprintf(dir, sizeof dir, "%s/resumed", tmp);
	assert_int_equal(mkdir(dir, 0777), 0);
	snprintf(path, sizeof path, "%s/mc.csv", dir);
	FILE *f = fopen(path, "w");
	fputs(csv, f);
	fclose(f);
	free(csv);
	assert_int_equal(mpi_mc(2, "resumed", "20", "3", 1, NULL), 0);
	assert_same_files("serial", "resumed");
}

/* --until on the ranks: each check reads only the rows below its step,
 * so the campaign stops at the run the serial one stops at, with the
 * same files. */
static void test_mpi_until(void **state)
{
	(void)state;
	char dir[256];
	snprintf(dir, sizeof dir, "%s/until-serial", tmp);
	char *argv[] = { (char *)nutate, "mc", campaign, "-n", "100000",
			 "--until", "cep90 rel 2%", "-j", "2", "-o", dir,
			 "--no-plot", NULL };
	assert_int_equal(run(argv, "until-serial"), 0);
	assert_int_equal(mpi_mc(3, "until-mpi3", "100000", NULL, 0,
				"cep90 rel 2%"),
			 0);
	assert_same_files("until-serial", "until-mpi3");
	char path[300];
	snprintf(path, sizeof path, "%s/until-mpi3/mc-summary.ini", tmp);
	char *text = slurp(path);
	assert_non_null(strstr(text, "until_met = yes"));
	free(text);
}

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: test_mc_mpi NUTATE\n");
		return 1;
	}
	if (!on_path("mpirun")) {
		printf("skipped: no mpirun on the PATH (apt-get install "
		       "openmpi-bin)\n");
		return 77;
	}
	nutate = argv[1];
	const char *root = getenv("NUTATE_SOURCE_ROOT");
	snprintf(campaign, sizeof campaign, "%s/configs/mc/steep-low.ini",
		 root ? root : ".");
	if (!mkdtemp(tmp))
		return 1;
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_serial_equals_mpi),
		cmocka_unit_test(test_mpi_resume),
		cmocka_unit_test(test_mpi_until),
	};
	int rc = cmocka_run_group_tests(tests, NULL, NULL);
	remove_tree(tmp);
	return rc;
}
#endif
