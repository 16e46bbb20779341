/* test_runtime.c - failures during a run, from outside: the nutate
 * program ($NUTATE_PROGRAM) is spawned with posix_spawn, and its exit
 * status, its messages and the files it leaves are checked.
 *
 *   test_runtime disk-full        a tmpfs of 1, 2, ... pages as the output
 *                                 directory, until the run fits: every
 *                                 size must leave a consistent result,
 *                                 and the sizes must include a full disk
 *                                 during the trajectory and one during the
 *                                 summary (skipped, 77, when tmpfs cannot
 *                                 be mounted: not root, or no CAP_SYS_ADMIN)
 *   test_runtime file-size-limit  RLIMIT_FSIZE below the trajectory's size:
 *                                 writes fail with EFBIG; no privilege needed
 *                                 (also mc's footprint, mc.csv while the
 *                                 runs fly, and study's journal)
 *   test_runtime sigint|sigterm   the signal during a long run (steep-low at
 *                                 1/4096 s, a row every step)
 *   test_runtime lock             two runs into one directory: the second
 *                                 is refused (exit 2) while the first
 *                                 flies, and the first, in a step that
 *                                 lasts a second (slow_aero), stops within
 *                                 a fraction of one on SIGINT
 *   test_runtime odd-names        a config path with a newline (one
 *                                 `config =` line in the summary), a -s
 *                                 value with a newline (refused), a
 *                                 formulation named "a,b" (one CSV cell),
 *                                 a 500-character plugin path (the message
 *                                 keeps its reason), 257 -s (refused)
 *
 * "Consistent" is what docs/reliability.md promises: exit status 0 only
 * with trajectory.csv and a summary saying completed; otherwise 1, a
 * message, no trajectory.csv unless it is complete, and a summary, if one
 * could be written, that says why; never a summary.ini.tmp, never a
 * truncated trajectory.csv or summary.ini.
 *
 * Exit status: 0 passed, 1 failed, 77 skipped. */
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

#define SKIP 77
#define HEADER_START "time [s],altitude"

static int failures;

#ifdef __GNUC__
__attribute__((format(printf, 2, 3)))
#endif
static void check(int ok, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	fprintf(stderr, "%s: ", ok ? "ok" : "FAIL");
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
	va_end(ap);
	failures += !ok;
}

static void die(const char *what)
{
	fprintf(stderr, "test_runtime: %s: %s\n", what, strerror(errno));
	exit(1);
}

/* ---- files ---------------------------------------------------------------- */

static char *read_file(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		return NULL;
	size_t cap = 8192, n = 0;
	char *s = malloc(cap);
	for (size_t got; s && (got = fread(s + n, 1, cap - n - 1, f)) > 0;) {
		n += got;
		if (cap - n - 1 == 0) {
			char *t = realloc(s, cap *= 2);
			if (!t)
				free(s);
			s = t;
		}
	}
	fclose(f);
	if (!s)
		die("out of memory");
	s[n] = '\0';
	return s;
}

static char *path_in(const char *dir, const char *name)
{
	static char buf[4][1024];
	static int k;
	char *p = buf[k++ % 4];
	snprintf(p, sizeof buf[0], "%s/%s", dir, name);
	return p;
}

static int exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0;
}

static long long file_size(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0 ? (long long)st.st_size : -1;
}

static void remove_tree(const char *dir)
{
	char cmd[1200];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		fprintf(stderr, "test_runtime: could not remove %s\n", dir);
}

/* "key = value" of [section] in an INI text, into out; 0 when found. */
static int ini_value(const char *text, const char *section, const char *key,
		     char *out, size_t len)
{
	char head[128];
	snprintf(head, sizeof head, "[%s]\n", section);
	const char *s = text ? strstr(text, head) : NULL;
	if (s != text && s && s[-1] != '\n')
		s = NULL;
	if (!s)
		return -1;
	s += strlen(head);
	size_t kl = strlen(key);
	while (*s && *s != '[') {
		const char *eol = strchr(s, '\n');
		size_t n = eol ? (size_t)(eol - s) : strlen(s);
		if (n > kl + 3 && strncmp(s, key, kl) == 0 &&
		    strncmp(s + kl, " = ", 3) == 0) {
			snprintf(out, len, "%.*s", (int)(n - kl - 3), s + kl + 3);
			return 0;
		}
		s += n + (eol != NULL);
	}
	return -1;
}

/* ---- running nutate ------------------------------------------------------- */

typedef struct run {
	pid_t pid;
	int status; /* from waitpid */
	char *out, *err;
	char out_path[1024], err_path[1024];
} run;

static const char *program(void)
{
	const char *p = getenv("NUTATE_PROGRAM");
	if (!p || !*p) {
		fprintf(stderr, "test_runtime: set NUTATE_PROGRAM to build/core/nutate\n");
		exit(1);
	}
	return p;
}

/* Spawn nutate with args (NULL-terminated, without argv[0]); stdout and
 * stderr go to files in scratch. */
static void start(run *r, const char *scratch, const char *const *args)
{
	static const char *argv[600];
	argv[0] = program();
	size_t n = 1;
	for (; args[n - 1] && n < 599; n++)
		argv[n] = args[n - 1];
	argv[n] = NULL;
	*r = (run){ 0 };
	snprintf(r->out_path, sizeof r->out_path, "%s/stdout", scratch);
	snprintf(r->err_path, sizeof r->err_path, "%s/stderr", scratch);
	posix_spawn_file_actions_t fa;
	posix_spawn_file_actions_init(&fa);
	posix_spawn_file_actions_addopen(&fa, 1, r->out_path,
					 O_WRONLY | O_CREAT | O_TRUNC, 0644);
	posix_spawn_file_actions_addopen(&fa, 2, r->err_path,
					 O_WRONLY | O_CREAT | O_TRUNC, 0644);
	int rc = posix_spawn(&r->pid, argv[0], &fa, NULL, (char **)argv,
			     environ);
	posix_spawn_file_actions_destroy(&fa);
	if (rc) {
		errno = rc;
		die(argv[0]);
	}
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Wait up to timeout seconds; a process still running is killed and
 * counts as a failure.  Reads its output. */
static void finish(run *r, double timeout)
{
	double t0 = now();
	for (;;) {
		pid_t w = waitpid(r->pid, &r->status, WNOHANG);
		if (w == r->pid)
			break;
		if (w < 0)
			die("waitpid");
		if (now() - t0 > timeout) {
			check(0, "nutate still running after %.0f s: killed", timeout);
			kill(r->pid, SIGKILL);
			waitpid(r->pid, &r->status, 0);
			break;
		}
		usleep(2000);
	}
	r->out = read_file(r->out_path);
	r->err = read_file(r->err_path);
	if (!r->out)
		r->out = strdup("");
	if (!r->err)
		r->err = strdup("");
}

static int exit_status(const run *r)
{
	return WIFEXITED(r->status) ? WEXITSTATUS(r->status)
				    : 128 + WTERMSIG(r->status);
}

static void run_free(run *r)
{
	free(r->out);
	free(r->err);
	r->out = r->err = NULL;
}

/* ---- what a run leaves ------------------------------------------------ */

/* Columns of a CSV line: commas + 1. */
static size_t columns(const char *line, size_t n)
{
	size_t c = 1;
	for (size_t i = 0; i < n; i++)
		c += line[i] == ',';
	return c;
}

/* Every line of a trajectory complete: the header first, then rows with
 * as many columns, each ended by a newline; with cut_ok, the last row may
 * be cut short (the write that failed).  Returns the complete rows, or
 * -1. */
static long check_csv_cut(const char *text, const char *what, int cut_ok)
{
	if (!text || strncmp(text, HEADER_START, strlen(HEADER_START)) != 0) {
		check(0, "%s starts with the header '%s...'", what, HEADER_START);
		return -1;
	}
	const char *nl = strchr(text, '\n');
	if (!nl) {
		check(0, "%s: header line ends with a newline", what);
		return -1;
	}
	size_t cols = columns(text, (size_t)(nl - text));
	long rows = 0;
	for (const char *p = nl + 1; *p;) {
		const char *e = strchr(p, '\n');
		if (!e && cut_ok)
			break;
		if (!e) {
			check(0, "%s: row %ld is cut short (no newline)", what,
			      rows + 1);
			return -1;
		}
		if (columns(p, (size_t)(e - p)) != cols) {
			check(0, "%s: row %ld has %zu columns, the header %zu",
			      what, rows + 1, columns(p, (size_t)(e - p)), cols);
			return -1;
		}
		rows++;
		p = e + 1;
	}
	return rows;
}

static long check_csv(const char *text, const char *what)
{
	return check_csv_cut(text, what, 0);
}

/* The last row of a trajectory is the impact's: an event's row (the
 * default columns end with the event flag). */
static int ends_at_impact(const char *text)
{
	size_t n = strlen(text);
	const char *tail = ",1\n";
	return n > strlen(tail) && strcmp(text + n - strlen(tail), tail) == 0;
}

typedef struct outcome {
	int exit;
	int trajectory, partial, summary, summary_tmp;
	char status[64];  /* [run] status, "" without a summary */
	char message[700];
} outcome;

/* The promises that hold whatever happened (docs/reliability.md). */
static outcome check_result(const run *r, const char *dir, const char *what)
{
	outcome o = { .exit = exit_status(r) };
	char *traj = read_file(path_in(dir, "trajectory.csv"));
	char *part = read_file(path_in(dir, "trajectory.partial.csv"));
	char *sum = read_file(path_in(dir, "summary.ini"));
	o.trajectory = traj != NULL;
	o.partial = part != NULL;
	o.summary = sum != NULL;
	o.summary_tmp = exists(path_in(dir, "summary.ini.tmp"));
	if (sum) {
		ini_value(sum, "run", "status", o.status, sizeof o.status);
		ini_value(sum, "run", "message", o.message, sizeof o.message);
	}
	check(o.exit == 0 || o.exit == 1, "%s: exit status %d is 0 or 1 "
	      "(a valid config)", what, o.exit);
	check(!o.summary_tmp, "%s: no summary.ini.tmp left behind", what);
	check(!(o.trajectory && o.partial), "%s: not both trajectory.csv and "
	      "trajectory.partial.csv", what);
	if (sum)
		check(strstr(sum, "\n[cost]\n") && strstr(sum, "\ncpu_time = ") &&
		      strstr(sum, "\n[provenance]\n") &&
		      strstr(sum, "\nplugin.policy = ") &&
		      sum[strlen(sum) - 1] == '\n',
		      "%s: summary.ini is complete (its [cost], and its "
		      "[provenance] to the policy's line, the last)", what);
	if (traj)
		check(check_csv(traj, "trajectory.csv") > 0 &&
		      ends_at_impact(traj),
		      "%s: trajectory.csv is complete (ends at the impact)", what);
	if (o.exit == 0) {
		check(o.trajectory && o.summary &&
		      strcmp(o.status, "completed") == 0,
		      "%s: exit 0 comes with trajectory.csv and a summary saying "
		      "completed", what);
	} else {
		check(strstr(r->err, "nutate: ") != NULL,
		      "%s: exit %d comes with a message on stderr", what, o.exit);
		check(!o.summary || strcmp(o.status, "completed") != 0 ||
		      strstr(r->err, "output") != NULL,
		      "%s: a summary saying completed with exit 1 only when "
		      "writing the results failed", what);
		check(!o.summary || o.status[0], "%s: the summary has a status",
		      what);
	}
	free(traj);
	free(part);
	free(sum);
	return o;
}

static char *make_scratch(void)
{
	const char *tmp = getenv("TMPDIR");
	static char dir[512];
	snprintf(dir, sizeof dir, "%s/nutate-runtime-XXXXXX",
		 tmp && *tmp ? tmp : "/tmp");
	if (!mkdtemp(dir))
		die("mkdtemp");
	return dir;
}

/* ---- disk full: a tmpfs of growing size ------------------------------- */

static int disk_full(void)
{
	char *scratch = make_scratch();
	char mnt[600], out[700];
	snprintf(mnt, sizeof mnt, "%s/mnt", scratch);
	snprintf(out, sizeof out, "%s/out", mnt);
	if (mkdir(mnt, 0755))
		die("mkdir");
	const long page = sysconf(_SC_PAGESIZE);
	int full_in_trajectory = 0, full_in_summary = 0, completed = 0;
	for (long pages = 1; pages <= 256 && !completed; pages++) {
		char opts[64], what[64];
		snprintf(opts, sizeof opts, "size=%ld,mode=0755", pages * page);
		if (mount("tmpfs", mnt, "tmpfs", MS_NOSUID | MS_NODEV, opts)) {
			int e = errno;
			remove_tree(scratch);
			if (pages > 1) {
				fprintf(stderr, "mount failed after working: %s\n",
					strerror(e));
				return 1;
			}
			printf("skipped: cannot mount a tmpfs (%s); needs root "
			       "with CAP_SYS_ADMIN\n", strerror(e));
			return SKIP;
		}
		snprintf(what, sizeof what, "tmpfs of %ld pages", pages);
		run r;
		const char *args[] = { "run", "-o", out, NULL };
		start(&r, scratch, args);
		finish(&r, 60);
		outcome o = check_result(&r, out, what);
		if (o.exit == 1) {
			int in_traj = !o.trajectory;
			check(strstr(r.err, "No space left on device") != NULL,
			      "%s: the message says 'No space left on device'",
			      what);
			if (in_traj) {
				full_in_trajectory = 1;
				check(strstr(r.err, "trajectory.partial.csv") != NULL,
				      "%s: the message names trajectory.partial.csv",
				      what);
				/* When the summary fitted, it says why. */
				if (o.summary)
					check(strcmp(o.status, "failed") == 0 &&
					      strstr(o.message, "No space left"),
					      "%s: summary says failed, no space "
					      "left (status '%s')", what, o.status);
				if (!o.summary)
					check(strstr(r.err, "summary.ini") != NULL,
					      "%s: without a summary, the message "
					      "says summary.ini could not be "
					      "written", what);
			} else {
				full_in_summary = 1;
				check(!o.summary && strstr(r.err, "summary.ini"),
				      "%s: trajectory complete, summary.ini "
				      "could not be written and the message "
				      "says so", what);
			}
		}
		completed = o.exit == 0;
		run_free(&r);
		if (umount2(mnt, MNT_DETACH))
			die("umount");
	}
	check(full_in_trajectory, "some size filled up during the trajectory");
	check(full_in_summary, "some size filled up during the summary");
	check(completed, "the run fitted in the end");
	remove_tree(scratch);
	return failures ? 1 : 0;
}

/* ---- a file size limit: EFBIG, no privilege needed -------------------- */

/* The path of a file of the source tree ($NUTATE_SOURCE_ROOT). */
static void source_file(const char *name, char *buf, size_t len)
{
	const char *src = getenv("NUTATE_SOURCE_ROOT");
	snprintf(buf, len, "%s/%s", src ? src : ".", name);
}

/* Run args under the file size limit lim (old put back as soon as the
 * child is started: nothing is written here while lim is set). */
static void run_limited(run *r, const char *scratch, const char *const *args,
			const struct rlimit *lim, const struct rlimit *old,
			double timeout)
{
	if (setrlimit(RLIMIT_FSIZE, lim))
		die("setrlimit");
	start(r, scratch, args);
	if (setrlimit(RLIMIT_FSIZE, old))
		die("setrlimit");
	finish(r, timeout);
}

/* nutate study under a limit of 4 KiB: its journal of finished runs
 * outgrows it, which is said once (it was silent, and a resume flew the
 * runs after it again without a word), and a table or plot that cannot
 * be written is named with why. */
static void study_file_size_limit(const char *scratch,
				  const struct rlimit *old)
{
	char out[700], file[700];
	snprintf(out, sizeof out, "%s/study", scratch);
	source_file("tests/study/small.ini", file, sizeof file);
	const char *args[] = { "study", file, "--no-plot", "-o", out, NULL };
	struct rlimit lim = { 4096, old->rlim_max };
	run r;
	run_limited(&r, scratch, args, &lim, old, 120);
	/* it flew: 1, as for a run whose files cannot be written (2 says
	 * that nothing flew) */
	check(exit_status(&r) == 1, "study: exit status 1 (got %d)",
	      exit_status(&r));
	check(strstr(r.err, "cannot write the journal") &&
	      strstr(r.err, "File too large"),
	      "study: the journal's failure is said: %s", r.err);
	run_free(&r);
}

/* nutate mc under the limit: mc.csv (about 10 KB for 50 runs) fits, the
 * footprint's data (about 24 KB) does not: the message names that file
 * and says why, and no cut footprint.dat is left. */
static void mc_file_size_limit(const char *scratch, const struct rlimit *lim,
			       const struct rlimit *old)
{
	char out[700], cfg[700];
	snprintf(out, sizeof out, "%s/mc", scratch);
	source_file("configs/mc/steep-low.ini", cfg, sizeof cfg);
	const char *args[] = { "mc", cfg, "-n", "50", "-j", "1", "--no-plot",
			       "-o", out, NULL };
	run r;
	run_limited(&r, scratch, args, lim, old, 60);
	check(exit_status(&r) == 1, "mc: exit status 1 (got %d)",
	      exit_status(&r));
	check(strstr(r.err, "footprint.dat") &&
	      strstr(r.err, "File too large") && !strstr(r.err, ".gp"),
	      "mc: the message names footprint.dat and says 'File too "
	      "large': %s", r.err);
	check(!exists(path_in(out, "footprint.dat")),
	      "mc: no cut footprint.dat is left");
	check(exists(path_in(out, "mc.csv")), "mc: mc.csv is kept");
	run_free(&r);
}

/* nutate mc whose mc.csv outgrows the limit while the runs fly (200 runs
 * in rounds of 20, about 40 KB): exit status 1, a message naming mc.csv
 * and why, the complete rows kept; a resume without the limit gives the
 * mc.csv of a campaign that never stopped. */
static void mc_rows_file_size_limit(const char *scratch,
				    const struct rlimit *lim,
				    const struct rlimit *old)
{
	char out[700], whole[700], cfg[700];
	snprintf(out, sizeof out, "%s/mc-rows", scratch);
	snprintf(whole, sizeof whole, "%s/mc-whole", scratch);
	source_file("configs/mc/steep-low.ini", cfg, sizeof cfg);
	const char *args[] = { "mc", cfg, "-n", "200", "-j", "1", "--chunk",
			       "20", "--no-plot", "-o", out, NULL };
	run r;
	run_limited(&r, scratch, args, lim, old, 60);
	check(exit_status(&r) == 1, "mc rows: exit status 1 (got %d)",
	      exit_status(&r));
	check(strstr(r.err, "mc.csv") && strstr(r.err, "File too large"),
	      "mc rows: the message names mc.csv and says why: %s", r.err);
	run_free(&r);
	char *cut = read_file(path_in(out, "mc.csv"));
	long rows = -1; /* the lines after the header that end */
	for (const char *p = cut; p && (p = strchr(p, '\n')); p++)
		rows++;
	check(cut && strncmp(cut, "run,", 4) == 0 && rows > 0 && rows < 200,
	      "mc rows: the header and the complete rows are kept (%ld)",
	      rows);
	free(cut);
	const char *resume[] = { "mc", cfg, "-n", "200", "-j", "1", "--chunk",
				 "20", "--no-plot", "-o", out, "--resume",
				 NULL };
	start(&r, scratch, resume);
	finish(&r, 60);
	check(exit_status(&r) == 0, "mc rows: the resume exits %d: %s",
	      exit_status(&r), r.err);
	run_free(&r);
	const char *fresh[] = { "mc", cfg, "-n", "200", "-j", "1", "--no-plot",
				"-o", whole, NULL };
	start(&r, scratch, fresh);
	finish(&r, 60);
	run_free(&r);
	char *a = read_file(path_in(out, "mc.csv"));
	char *b = read_file(path_in(whole, "mc.csv"));
	check(a && b && strcmp(a, b) == 0, "mc rows: the resumed mc.csv is "
	      "the uninterrupted campaign's");
	free(a), free(b);
}

static int file_size_limit(void)
{
	char *scratch = make_scratch();
	char out[700];
	snprintf(out, sizeof out, "%s/out", scratch);
	const rlim_t limit = 16384;
	struct rlimit old;
	if (getrlimit(RLIMIT_FSIZE, &old))
		die("getrlimit");
	if (old.rlim_max != RLIM_INFINITY && old.rlim_max < limit) {
		printf("skipped: the file size limit is already %llu bytes\n",
		       (unsigned long long)old.rlim_max);
		return SKIP;
	}
	/* The child inherits the limit and SIGXFSZ ignored, so that a write
	 * past the limit fails with EFBIG instead of killing it.  Nothing is
	 * written here while the limit is set. */
	struct rlimit lim = { limit, old.rlim_max };
	const char *args[] = { "run", "-s", "output.interval=0", "-o", out,
			       NULL };
	run r;
	signal(SIGXFSZ, SIG_IGN);
	run_limited(&r, scratch, args, &lim, &old, 60);
	outcome o = check_result(&r, out, "16 KiB file size limit");
	check(o.exit == 1, "exit status 1 (got %d)", o.exit);
	check(strstr(r.err, "trajectory.partial.csv") &&
	      strstr(r.err, "File too large"),
	      "the message names trajectory.partial.csv and says 'File too "
	      "large': %s", r.err);
	check(!o.trajectory && o.partial, "no trajectory.csv; the partial "
	      "trajectory is kept");
	char *part = read_file(path_in(out, "trajectory.partial.csv"));
	long rows = part ? check_csv_cut(part, "trajectory.partial.csv", 1)
			 : -1;
	check(rows > 0, "the partial trajectory holds the header and %ld "
	      "complete rows (the last, whose write failed, may be cut)", rows);
	free(part);
	check(file_size(path_in(out, "trajectory.partial.csv")) <= (long long)limit,
	      "the partial trajectory stays within the limit");
	check(o.summary && strcmp(o.status, "failed") == 0,
	      "summary.ini says status = failed (got '%s')", o.status);
	check(strstr(o.message, "trajectory.partial.csv") &&
	      strstr(o.message, "File too large"),
	      "the summary's message says why: '%s'", o.message);
	run_free(&r);
	mc_file_size_limit(scratch, &lim, &old);
	mc_rows_file_size_limit(scratch, &lim, &old);
	study_file_size_limit(scratch, &old);
	remove_tree(scratch);
	return failures ? 1 : 0;
}

/* ---- SIGINT and SIGTERM during a long run ------------------------------ */

static int interrupted(int sig)
{
	char *scratch = make_scratch();
	char out[700], what[64];
	snprintf(out, sizeof out, "%s/out", scratch);
	snprintf(what, sizeof what, "%s during the run", strsignal(sig));
	const char *args[] = { "run", "-s", "policy.step=1/4096 s", "-s",
			       "output.interval=0", "-o", out, NULL };
	run r;
	start(&r, scratch, args);
	/* Rows reach the file in stdio buffers: once it holds 64 KiB, the run
	 * is flying, with its signal handlers in place, and ~0.2% done. */
	char partial[1024];
	snprintf(partial, sizeof partial, "%s/trajectory.partial.csv", out);
	double t0 = now();
	int status = 0, gone = 0;
	while (file_size(partial) < 65536 && now() - t0 < 120) {
		if (waitpid(r.pid, &status, WNOHANG) == r.pid) {
			gone = 1;
			break;
		}
		usleep(1000);
	}
	if (gone) {
		r.status = status;
		check(0, "nutate ended (status %d) before it could be "
		      "signalled", exit_status(&r));
		remove_tree(scratch);
		return 1;
	}
	if (kill(r.pid, sig))
		die("kill");
	finish(&r, 60);
	outcome o = check_result(&r, out, what);
	check(o.exit == 1, "%s: exit status 1 (got %d)", what, o.exit);
	check(strstr(r.err, "interrupted") != NULL,
	      "%s: the message says 'interrupted': %s", what, r.err);
	check(!o.trajectory, "%s: no trajectory.csv", what);
	char *part = read_file(partial);
	long rows = part ? check_csv(part, "trajectory.partial.csv") : -1;
	check(rows > 0, "%s: trajectory.partial.csv kept, header and %ld "
	      "complete rows", what, rows);
	check(!part || !ends_at_impact(part), "%s: the partial trajectory "
	      "stops before the impact", what);
	free(part);
	char *sum = read_file(path_in(out, "summary.ini"));
	check(strcmp(o.status, "interrupted") == 0,
	      "%s: summary.ini says status = interrupted (got '%s')", what,
	      o.status);
	check(sum && strstr(sum, "\n[final]\n") && !strstr(sum, "\n[impact]\n"),
	      "%s: the summary has the [final] state and no [impact]", what);
	free(sum);
	run_free(&r);
	remove_tree(scratch);
	return failures ? 1 : 0;
}

/* ---- two runs into one directory; a signal during a long step ------- */

static const char *test_plugin(const char *file)
{
	static char path[1024];
	const char *dir = getenv("NUTATE_TEST_PLUGINS");
	if (!dir || !*dir) {
		fprintf(stderr, "test_runtime: set NUTATE_TEST_PLUGINS\n");
		exit(1);
	}
	snprintf(path, sizeof path, "%s/%s", dir, file);
	return path;
}

static int lock(void)
{
	char *scratch = make_scratch();
	char out[700], slow_dir[700], second_dir[700], set[1100];
	snprintf(out, sizeof out, "%s/out", scratch);
	snprintf(slow_dir, sizeof slow_dir, "%s/a", scratch);
	snprintf(second_dir, sizeof second_dir, "%s/b", scratch);
	if (mkdir(slow_dir, 0755) || mkdir(second_dir, 0755))
		die("mkdir");
	snprintf(set, sizeof set, "aero.plugin=%s", test_plugin("valid/slow_aero.so"));
	/* A: a second per step; it holds the directory once its partial
	 * trajectory exists */
	const char *a_args[] = { "run", "-s", set, "-o", out, NULL };
	run a;
	start(&a, slow_dir, a_args);
	char partial[1024];
	snprintf(partial, sizeof partial, "%s/trajectory.partial.csv", out);
	double t0 = now();
	while (!exists(partial) && now() - t0 < 30)
		usleep(2000);
	check(exists(partial), "the slow run has started");
	/* B, into the same directory: refused at once */
	const char *b_args[] = { "run", "-o", out, NULL };
	run b;
	start(&b, second_dir, b_args);
	finish(&b, 30);
	check(exit_status(&b) == 2, "a second run into the directory exits 2 "
	      "(got %d)", exit_status(&b));
	check(strstr(b.err, "in use by another run") != NULL,
	      "it says the directory is in use: %s", b.err);
	check(strstr(b.err, "(-o)") == NULL, /* the library's words */
	      "it names no option of the program's: %s", b.err);
	check(exists(partial) && !exists(path_in(out, "summary.ini")),
	      "the first run's files are untouched");
	run_free(&b);
	/* A is in a step of a second: SIGINT stops it within a fraction */
	usleep(300000);
	double t_kill = now();
	if (kill(a.pid, SIGINT))
		die("kill");
	finish(&a, 30);
	double waited = now() - t_kill;
	check(waited < 1.0, "the slow run stopped %.2f s after SIGINT (a step "
	      "lasts 1 s)", waited);
	outcome o = check_result(&a, out, "the slow run");
	check(o.exit == 1 && strcmp(o.status, "interrupted") == 0,
	      "it ends interrupted (exit %d, status '%s')", o.exit, o.status);
	run_free(&a);
	/* the lock went with it */
	start(&b, second_dir, b_args);
	finish(&b, 60);
	check(exit_status(&b) == 0, "a run into the directory afterwards "
	      "completes (exit %d): %s", exit_status(&b), b.err);
	run_free(&b);
	remove_tree(scratch);
	return failures ? 1 : 0;
}

/* ---- names that break files ------------------------------------------- */

/* Cells of a CSV line, quotes respected (RFC 4180). */
static size_t csv_cells(const char *line, size_t n)
{
	size_t c = 1;
	int quoted = 0;
	for (size_t i = 0; i < n; i++) {
		if (line[i] == '"')
			quoted = !quoted;
		else if (line[i] == ',' && !quoted)
			c++;
	}
	return c;
}

static int odd_names(void)
{
	char *scratch = make_scratch();
	char out[700], cfg[700], text_path[1200];
	snprintf(out, sizeof out, "%s/out", scratch);
	const char *src = getenv("NUTATE_SOURCE_ROOT");
	snprintf(text_path, sizeof text_path, "%s/configs/thesis/steep-low.ini",
		 src ? src : ".");
	char *text = read_file(text_path);
	if (!text)
		die(text_path);
	/* 1: a config path with a newline */
	snprintf(cfg, sizeof cfg, "%s/new\nline.ini", scratch);
	FILE *f = fopen(cfg, "w");
	if (!f || fputs(text, f) == EOF || fclose(f))
		die(cfg);
	const char *args1[] = { "run", cfg, "-o", out, NULL };
	run r;
	start(&r, scratch, args1);
	finish(&r, 60);
	check(exit_status(&r) == 0, "a config path with a newline flies "
	      "(exit %d): %s", exit_status(&r), r.err);
	run_free(&r);
	char *sum = read_file(path_in(out, "summary.ini"));
	int config_lines = 0, stray = 0;
	for (const char *p = sum; p && *p;) {
		const char *e = strchr(p, '\n');
		size_t n = e ? (size_t)(e - p) : strlen(p);
		config_lines += strncmp(p, "config = ", 9) == 0;
		stray += strncmp(p, "line.ini", 8) == 0;
		p += n + (e != NULL);
	}
	check(sum && config_lines == 1 && !stray &&
	      strstr(sum, "config = \"") && strstr(sum, "\\nline.ini\"\n"),
	      "summary.ini has one quoted config line");
	free(sum);

	/* 2: a -s value with a newline */
	const char *args2[] = { "run", "-s", "policy.step=1/16 s\n[x]", "-o",
				out, NULL };
	start(&r, scratch, args2);
	finish(&r, 60);
	check(exit_status(&r) == 2 && strstr(r.err, "newline"),
	      "a -s value with a newline is refused (exit %d): %s",
	      exit_status(&r), r.err);
	run_free(&r);

	/* 3: a formulation named "a,b": one cell of the trajectory */
	const char *args3[] = { "run", "-s", "formulation.a,b.plugin=quaternion",
				"-s", "policy.formulation=a,b", "-s",
				"output.interval=10 s", "-s",
				"output.columns=formulation time "
				"formulation_name step", "-o", out, NULL };
	start(&r, scratch, args3);
	finish(&r, 60);
	check(exit_status(&r) == 0, "formulation 'a,b' flies (exit %d): %s",
	      exit_status(&r), r.err);
	run_free(&r);
	char *traj = read_file(path_in(out, "trajectory.csv"));
	const char *nl = traj ? strchr(traj, '\n') : NULL;
	size_t cols = nl ? csv_cells(traj, (size_t)(nl - traj)) : 0;
	int rows = 0, bad = 0;
	for (const char *p = nl ? nl + 1 : ""; *p;) {
		const char *e = strchr(p, '\n');
		size_t n = e ? (size_t)(e - p) : strlen(p);
		rows++;
		bad += csv_cells(p, n) != cols || !strstr(p, ",\"a,b\",");
		p += n + (e != NULL);
	}
	/* and the formulation index's key names it in one header cell */
	static const char key[] = "\"formulation [0 unmodified; 1 a,b]\",";
	if (!traj || cols != 4 || strncmp(traj, key, strlen(key)))
		bad++;
	check(traj && rows > 0 && !bad, "every row keeps \"a,b\" as one cell "
	      "(%d rows, %d bad)", rows, bad);
	free(traj);

	/* 4: a 500-character plugin path (-s takes 511): the message, twice
	 * that, keeps its reason */
	char set[1200] = "atmosphere.plugin=";
	for (int i = 0; i < 14; i++)
		strcat(set, "/a-rather-long-directory-name-of-35");
	strcat(set, "/x.so");
	const char *args4[] = { "run", "-s", set, "-o", out, NULL };
	start(&r, scratch, args4);
	finish(&r, 60);
	size_t n = strlen(r.err);
	const char *tail = "x.so: cannot read plugin: No such file or "
			   "directory\n";
	check(exit_status(&r) == 2 && n > strlen(tail) &&
	      strcmp(r.err + n - strlen(tail), tail) == 0 &&
	      strstr(r.err, " ... ") && n < 600,
	      "a long plugin path: exit 2, the message cut in the middle, "
	      "the reason kept: %s", r.err);
	run_free(&r);

	/* 5: more -s than the program keeps: refused, not dropped */
	static const char *many[2 * 257 + 4];
	size_t k = 0;
	many[k++] = "check";
	many[k++] = text_path;
	for (int i = 0; i < 257; i++) {
		many[k++] = "-s";
		many[k++] = "policy.step=1/16 s";
	}
	many[k] = NULL;
	start(&r, scratch, many);
	finish(&r, 60);
	check(exit_status(&r) == 2 && strstr(r.err, "more than 256 -s"),
	      "257 -s overrides are refused (exit %d): %s", exit_status(&r),
	      r.err);
	run_free(&r);
	free(text);
	remove_tree(scratch);
	return failures ? 1 : 0;
}

int main(int argc, char **argv)
{
	const char *c = argc == 2 ? argv[1] : "";
	if (strcmp(c, "lock") == 0)
		return lock();
	if (strcmp(c, "odd-names") == 0)
		return odd_names();
	if (strcmp(c, "disk-full") == 0)
		return disk_full();
	if (strcmp(c, "file-size-limit") == 0)
		return file_size_limit();
	if (strcmp(c, "sigint") == 0)
		return interrupted(SIGINT);
	if (strcmp(c, "sigterm") == 0)
		return interrupted(SIGTERM);
	fprintf(stderr, "usage: test_runtime disk-full|file-size-limit|sigint|"
		"sigterm|lock|odd-names\n");
	return 2;
}
