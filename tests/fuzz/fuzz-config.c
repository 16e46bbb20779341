/* fuzz-config.c - the config reader and the unit parser.
 *
 * Input: INI text, optionally followed by a NUL byte and "-s" overrides
 * (section.key=value), one per line.  First the whole input, NULs and
 * all, is read as a config (nt_ini_read_mem, and from a file of the same
 * bytes): a NUL anywhere must be refused with a message naming the line,
 * both readers must agree, and an accepted document holds no control
 * character and only values found in the text.  Each NUL-separated piece
 * also goes straight through the unit parser.  Then the text before the
 * first NUL goes through
 *   nt_ini_read (string mode, and file mode on the same bytes: both must
 *   agree), nt_ini_override, nt_settings_read (the core's sections),
 *   nt_config_build of each core section on its own, and of the first
 *   sections against two fixed tables covering every parameter type and
 *   flag;
 * the first values are also parsed with nt_unit_parse and
 * nt_quantity_parse for several expected units and counts.
 *
 * Besides memory errors (sanitizers), these invariants are checked:
 *  - a failure always comes with a message, and messages stay inside
 *    their buffers, even tiny ones;
 *  - a success never yields a non-finite number, nor a value outside the
 *    declared range (no silent NaN or out-of-range value);
 *  - nt_quantity_parse leaves out untouched on failure;
 *  - every parsed unit's SI form parses back to its dimension, factor 1;
 *  - string mode and file mode read the same entries, lines and errors;
 *  - a plain decimal number is parsed to strtod's value, and "N ft" to
 *    strtod(N) * 0.3048, exactly (the value is what the text says). */
#ifndef _GNU_SOURCE
#define _GNU_SOURCE
#endif
#include <math.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include "config.h"
#include "ini_file.h"
#include "settings.h"
#include "suggest.h"
#include "units.h"

#include "fuzz.h"

#define MAX_INPUT (64 * 1024)
#define MAX_VALUES 16   /* entries whose values go through the unit parser */
#define MAX_SECTIONS 8  /* sections validated against the fixed tables */

static const char *const colours[] = { "red", "green", "blue", NULL };

/* Every type and flag, with ranges of both kinds. */
static const nt_param table_all[] = {
	{ "count", NT_P_INT, NULL, "3", NT_P_RANGE, 0, -5, 100, NULL, "int" },
	{ "big", NT_P_INT, NULL, NULL, 0, 0, 0, 0, NULL, "unbounded int" },
	{ "flag", NT_P_BOOL, NULL, "off", 0, 0, 0, 0, NULL, "bool" },
	{ "colour", NT_P_ENUM, NULL, "red", 0, 0, 0, 0, colours, "enum" },
	{ "name", NT_P_STRING, NULL, NULL, 0, 0, 0, 0, NULL, "string" },
	{ "speed", NT_P_REAL, "ft/s", "1 m/s",
	  NT_P_RANGE | NT_P_MIN_EXCLUSIVE, 0, 0, INFINITY, NULL, "speed" },
	{ "accel", NT_P_REAL, "ft/s^2", NULL, NT_P_RANGE | NT_P_MAX_EXCLUSIVE,
	  0, -10, 10, NULL, "bounded acceleration" },
	{ "ratio", NT_P_REAL, "", "0.5", NT_P_RANGE, 0, 0, 1, NULL,
	  "dimensionless" },
	{ "angle", NT_P_REAL, "deg", "0 deg", 0, 0, 0, 0, NULL, "angle" },
	{ "rates", NT_P_VECTOR, "rad/s", "0 0 0", 0, 3, 0, 0, NULL, "vector" },
	{ "wide", NT_P_VECTOR, "kg/m^3", NULL, NT_P_RANGE, NT_MAX_VECTOR,
	  0, 1, NULL, "16 bounded components" },
	{ "band", NT_P_STRING, NULL, NULL, NT_P_REPEATABLE, 0, 0, 0, NULL,
	  "repeatable: '400000 ft angmom 1/16 s'" },
	{ 0 },
};

/* A required key of each numeric kind. */
static const nt_param table_required[] = {
	{ "mass", NT_P_REAL, "slug", NULL, NT_P_REQUIRED | NT_P_RANGE |
	  NT_P_MIN_EXCLUSIVE, 0, 0, INFINITY, NULL, "mass" },
	{ "inertia", NT_P_VECTOR, "slug*ft^2", NULL, NT_P_REQUIRED, 3, 0, 0,
	  NULL, "inertia" },
	{ "steps", NT_P_INT, NULL, NULL, NT_P_REQUIRED, 0, 0, 0, NULL, "int" },
	{ 0 },
};

static const char *const expected_units[] = { "", "ft/s", "slug*ft^2",
					     "1/s" };

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* ---- the unit parser --------------------------------------------------- */

/* msg must hold a NUL-terminated string no longer than its buffer. */
static void check_msg(const char *msg, size_t len, int failed)
{
	if (!len)
		return;
	FUZZ_CHECK(memchr(msg, '\0', len) != NULL);
	if (failed)
		FUZZ_CHECK(len == 1 || msg[0] != '\0');
	else
		FUZZ_CHECK(msg[0] == '\0');
}

static void fuzz_unit(const char *text)
{
	char msg[256], tiny[7];
	nt_unit u = { 0 }, back;
	int rc = nt_unit_parse(text, &u, msg, sizeof msg);
	check_msg(msg, sizeof msg, rc != 0);
	int rc_tiny = nt_unit_parse(text, &back, tiny, sizeof tiny);
	FUZZ_CHECK(rc_tiny == rc);
	check_msg(tiny, sizeof tiny, rc != 0);
	FUZZ_CHECK(nt_unit_parse(text, &back, NULL, 0) == rc);
	if (rc)
		return;
	FUZZ_CHECK(isnormal(u.factor) && u.factor > 0);
	/* The SI form of the dimension parses back with factor 1. */
	char si[128], name[128];
	nt_dim_si_unit(u.dim, si, sizeof si);
	FUZZ_CHECK(nt_unit_parse(si, &back, msg, sizeof msg) == 0);
	FUZZ_CHECK(nt_dim_equal(back.dim, u.dim) && back.factor == 1.0);
	FUZZ_CHECK(nt_dim_name(u.dim, name, sizeof name)[0] != '\0');
	nt_dim_name(u.dim, tiny, sizeof tiny);
	check_msg(tiny, sizeof tiny, 1);
	double x = 0;
	FUZZ_CHECK(nt_unit_from_si(text, 1.0, &x) == 0 && isfinite(x));
}

static void fuzz_quantity(const char *text, const char *unit, size_t count,
			  int with_rest)
{
	enum { SENTINEL_N = NT_MAX_VECTOR + 2 };
	const double sentinel = 12345.678;
	double out[SENTINEL_N];
	char msg[200];
	const char *rest = NULL;
	for (size_t i = 0; i < SENTINEL_N; i++)
		out[i] = sentinel;
	int rc = nt_quantity_parse(text, unit, out, count,
				   with_rest ? &rest : NULL, msg, sizeof msg);
	check_msg(msg, sizeof msg, rc != 0);
	for (size_t i = count; i < SENTINEL_N; i++)
		FUZZ_CHECK(out[i] == sentinel);
	if (rc) {
		for (size_t i = 0; i < count; i++)
			FUZZ_CHECK(out[i] == sentinel);
		return;
	}
	for (size_t i = 0; i < count; i++)
		FUZZ_CHECK(isfinite(out[i]));
	if (with_rest) {
		FUZZ_CHECK(rest >= text && rest <= text + strlen(text));
		FUZZ_CHECK(!*rest || !strchr(" \t\n\r\f\v", *rest));
		/* Read the rest in pieces, as a plugin's band list would. */
		for (int k = 0; k < 8 && *rest; k++) {
			const char *next = NULL;
			double v;
			if (nt_quantity_parse(rest, unit, &v, 1, &next, msg,
					      sizeof msg))
				break;
			FUZZ_CHECK(isfinite(v) && next >= rest);
			if (next == rest)
				break;
			rest = next;
		}
	}
	/* The same text with a tiny message buffer fails alike. */
	char tiny[5];
	double again[SENTINEL_N];
	FUZZ_CHECK(nt_quantity_parse(text, unit, again, count,
				     with_rest ? &rest : NULL, tiny,
				     sizeof tiny) == 0);
	FUZZ_CHECK(memcmp(again, out, count * sizeof *out) == 0);
}

/* The value is what the text says: a plain decimal literal (no fraction,
 * no unit) is strtod's number, with a foot it is that times 0.3048. */
static int plain_decimal(const char *s, size_t n)
{
	size_t i = 0, digits = 0;
	if (i < n && (s[i] == '+' || s[i] == '-'))
		i++;
	for (; i < n && s[i] >= '0' && s[i] <= '9'; i++)
		digits++;
	if (i < n && s[i] == '.')
		for (i++; i < n && s[i] >= '0' && s[i] <= '9'; i++)
			digits++;
	if (!digits)
		return 0;
	if (i < n && (s[i] == 'e' || s[i] == 'E')) {
		size_t j = i + 1;
		if (j < n && (s[j] == '+' || s[j] == '-'))
			j++;
		if (j >= n || s[j] < '0' || s[j] > '9')
			return 0;
		while (j < n && s[j] >= '0' && s[j] <= '9')
			j++;
		i = j;
	}
	return i == n;
}

static void check_oracle(const char *value)
{
	size_t n = strlen(value);
	char msg[200];
	double v = 0, want;
	if (plain_decimal(value, n)) {
		want = strtod(value, NULL);
		int rc = nt_quantity_parse(value, "", &v, 1, NULL, msg,
					   sizeof msg);
		FUZZ_CHECK((rc != 0) == !isfinite(want));
		FUZZ_CHECK(rc || v == want);
		return;
	}
	if (n > 3 && strcmp(value + n - 3, " ft") == 0 &&
	    plain_decimal(value, n - 3)) {
		want = strtod(value, NULL) * 0.3048;
		int rc = nt_quantity_parse(value, "ft", &v, 1, NULL, msg,
					   sizeof msg);
		FUZZ_CHECK((rc != 0) == !isfinite(want));
		FUZZ_CHECK(rc || v == want);
	}
}

static void fuzz_value(const char *value)
{
	check_oracle(value);
	fuzz_unit(value);
	for (size_t u = 0; u < COUNT(expected_units); u++) {
		fuzz_quantity(value, expected_units[u], 1, 0);
		fuzz_quantity(value, expected_units[u], 1, 1);
	}
	fuzz_quantity(value, "slug*ft^2", 3, 0);
	fuzz_quantity(value, NULL, 2, 1);
	fuzz_quantity(value, "s", 0, 1);
}

/* ---- validated sections ------------------------------------------------ */

static void check_param_value(const nt_config *c, const nt_param *p)
{
	double v[NT_MAX_VECTOR];
	size_t n = p->type == NT_P_VECTOR ? p->count : 1;
	long l;
	int b;
	switch (p->type) {
	case NT_P_REAL:
		if (nt_config_get_real(c, p->key, v))
			return; /* absent, no default */
		break;
	case NT_P_VECTOR:
		if (nt_config_get_vector(c, p->key, v, n))
			return;
		break;
	case NT_P_INT:
		if (nt_config_get_int(c, p->key, &l))
			return;
		v[0] = (double)l;
		break;
	case NT_P_BOOL:
		if (nt_config_get_bool(c, p->key, &b) == 0)
			FUZZ_CHECK(b == 0 || b == 1);
		return;
	case NT_P_ENUM: {
		const char *s = nt_config_get_string(c, p->key);
		int found = 0;
		for (size_t i = 0; s && p->choices[i]; i++)
			found |= strcmp(s, p->choices[i]) == 0;
		FUZZ_CHECK(!s || found);
		return;
	}
	case NT_P_PLUGIN: { /* a non-empty name */
		const char *s = nt_config_get_string(c, p->key);
		FUZZ_CHECK(!s || *s);
		return;
	}
	case NT_P_STRING:
		if (p->flags & NT_P_REPEATABLE) {
			size_t k = nt_config_count(c, p->key);
			for (size_t i = 0; i < k; i++) {
				const char *s = nt_config_get_string_at(c,
									p->key, i);
				FUZZ_CHECK(s != NULL);
				fuzz_quantity(s, "ft", 1, 1);
			}
			FUZZ_CHECK(!nt_config_get_string_at(c, p->key, k));
		} else {
			const char *s = nt_config_get_string(c, p->key);
			FUZZ_CHECK(!s || *s);
		}
		return;
	}
	for (size_t i = 0; i < n; i++) {
		FUZZ_CHECK(isfinite(v[i]));
		if (!(p->flags & NT_P_RANGE))
			continue;
		FUZZ_CHECK(v[i] >= p->min && v[i] <= p->max);
		FUZZ_CHECK(!(p->flags & NT_P_MIN_EXCLUSIVE) || v[i] > p->min);
		FUZZ_CHECK(!(p->flags & NT_P_MAX_EXCLUSIVE) || v[i] < p->max);
	}
}

static void fuzz_section(nt_ini *ini, const char *section,
			 const nt_param *params, const char *extra_key)
{
	nt_config *c = (nt_config *)1;
	nt_err err = { { 0 } };
	if (nt_config_build(&c, ini, section, params, "fuzz table", extra_key,
			    &err)) {
		FUZZ_CHECK(c == NULL && err.msg[0]);
		FUZZ_CHECK(memchr(err.msg, '\0', sizeof err.msg));
		return;
	}
	FUZZ_CHECK(c && strcmp(nt_config_section(c), section) == 0);
	for (const nt_param *p = params; p->key; p++) {
		char where[300];
		check_param_value(c, p);
		FUZZ_CHECK(nt_config_key_where(c, p->key, where, sizeof where));
	}
	/* Undeclared keys and wrong types are refused, not misread. */
	double d;
	FUZZ_CHECK(nt_config_get_real(c, "no such key", &d) == NT_EINVAL);
	nt_config_free(c);
}

/* ---- the reader ---------------------------------------------------------- */

static void check_ini(const nt_ini *ini, int rc, const nt_err *err,
		      const char *path, const char *text)
{
	if (rc) {
		/* a failed read names the file and keeps nothing */
		FUZZ_CHECK(err->msg[0] && strstr(err->msg, path));
		FUZZ_CHECK(!ini->file && !ini->entries && !ini->n &&
			   !ini->sections && !ini->n_sections);
		return;
	}
	int lines = 1;
	for (const char *p = text; *p; p++)
		lines += *p == '\n';
	for (size_t i = 0; i < ini->n; i++) {
		const nt_ini_entry *e = &ini->entries[i];
		FUZZ_CHECK(e->section && e->key && e->value);
		FUZZ_CHECK(e->line >= 1 && e->line <= lines);
		FUZZ_CHECK(nt_ini_has_section(ini, e->section));
		FUZZ_CHECK(nt_ini_get(ini, e->section, e->key, 0) != NULL);
	}
	for (size_t i = 0; i < ini->n_sections; i++)
		FUZZ_CHECK(ini->section_lines[i] >= 1 &&
			   ini->section_lines[i] <= lines);
}

/* The same bytes read from a file (fd, holding text) must give the same
 * result as string mode. */
static void compare_file_mode(int fd, const nt_ini *ini, int rc,
			      const nt_err *err, const char *path)
{
	nt_ini f;
	nt_err ferr = { { 0 } };
	if (lseek(fd, 0, SEEK_SET) != 0)
		return;
	int frc = nt_ini_read(&f, path, NULL, &ferr);
	FUZZ_CHECK(frc == rc);
	if (rc) {
		FUZZ_CHECK(strcmp(ferr.msg, err->msg) == 0);
	} else {
		FUZZ_CHECK(f.n == ini->n && f.n_sections == ini->n_sections);
		for (size_t i = 0; i < f.n; i++) {
			const nt_ini_entry *a = &f.entries[i], *b = &ini->entries[i];
			FUZZ_CHECK(strcmp(a->section, b->section) == 0 &&
				   strcmp(a->key, b->key) == 0 &&
				   strcmp(a->value, b->value) == 0 &&
				   a->line == b->line);
		}
		for (size_t i = 0; i < f.n_sections; i++)
			FUZZ_CHECK(strcmp(f.sections[i], ini->sections[i]) == 0 &&
				   f.section_lines[i] == ini->section_lines[i]);
	}
	nt_ini_free(&f);
}

/* ---- the raw bytes, NULs and all -------------------------------------- */

static int has_control(const char *s)
{
	for (; *s; s++)
		if (((unsigned char)*s < 0x20 && *s != '\t') || *s == 0x7F)
			return 1;
	return 0;
}

static int within(const char *needle, const uint8_t *data, size_t size)
{
	size_t n = strlen(needle);
	if (n == 0)
		return 1;
	for (size_t i = 0; i + n <= size; i++)
		if (memcmp(data + i, needle, n) == 0)
			return 1;
	return 0;
}

static void fuzz_raw(const uint8_t *data, size_t size)
{
	const char *text = (const char *)data;
	nt_ini ini, f;
	nt_err err = { { 0 } }, ferr = { { 0 } };
	int rc = nt_ini_read_mem(&ini, "raw.ini", text, size, &err);
	if (memchr(data, '\0', size))
		FUZZ_CHECK(rc != 0); /* a NUL never passes */
	if (rc) {
		FUZZ_CHECK(err.msg[0] && strncmp(err.msg, "raw.ini", 7) == 0);
		FUZZ_CHECK(!ini.file && !ini.entries && !ini.n);
	} else {
		for (size_t i = 0; i < ini.n; i++) {
			const nt_ini_entry *e = &ini.entries[i];
			FUZZ_CHECK(!has_control(e->section) &&
				   !has_control(e->key) &&
				   !has_control(e->value));
			FUZZ_CHECK(strlen(e->section) <= 49);
			FUZZ_CHECK(within(e->key, data, size) &&
				   within(e->value, data, size));
		}
	}
	/* The same bytes from a file: the same result, the same message. */
	int fd = memfd_create("raw.ini", 0);
	if (fd >= 0 && write(fd, data, size) == (ssize_t)size) {
		char path[64];
		snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
		nt_ini g;
		nt_err gerr = { { 0 } };
		int grc = nt_ini_read_mem(&g, path, text, size, &gerr);
		int frc = nt_ini_read(&f, path, NULL, &ferr);
		FUZZ_CHECK(frc == grc && frc == rc);
		FUZZ_CHECK(strcmp(ferr.msg, gerr.msg) == 0);
		FUZZ_CHECK(frc || f.n == ini.n);
		nt_ini_free(&f);
		nt_ini_free(&g);
	}
	if (fd >= 0)
		close(fd);
	nt_ini_free(&ini);
	/* Each NUL-separated piece straight through the unit parser. */
	const char *p = text, *end = text + size;
	for (int k = 0; k < 4 && p < end; k++) {
		size_t n = strnlen(p, (size_t)(end - p));
		if (n <= 256) {
			char piece[257];
			memcpy(piece, p, n);
			piece[n] = '\0';
			fuzz_value(piece);
		}
		p += n + 1;
	}
}

static void check_settings(const nt_settings *s)
{
	FUZZ_CHECK(s->integrator != NULL);
	FUZZ_CHECK(isfinite(s->max_time) && s->max_time > 0);
	FUZZ_CHECK(isfinite(s->event_tolerance) && s->event_tolerance > 0);
	FUZZ_CHECK(isfinite(s->stop_altitude));
	FUZZ_CHECK(isfinite(s->planet.radius) && s->planet.radius > 0);
	FUZZ_CHECK(isfinite(s->planet.gm) && s->planet.gm > 0);
	FUZZ_CHECK(isfinite(s->vehicle.mass) && s->vehicle.mass > 0);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			FUZZ_CHECK(isfinite(s->vehicle.inertia[i][j]) &&
				   isfinite(s->vehicle.inertia_inv[i][j]));
	FUZZ_CHECK(isfinite(s->output_interval) && s->output_interval >= 0);
	FUZZ_CHECK(memchr(s->output_dir, '\0', sizeof s->output_dir));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static int tables_checked;
	if (!tables_checked) {
		nt_err err;
		FUZZ_CHECK(nt_params_check(table_all, &err) == 0);
		FUZZ_CHECK(nt_params_check(table_required, &err) == 0);
		for (const nt_core_section *cs = nt_core_sections; cs->name; cs++)
			FUZZ_CHECK(nt_params_check(cs->params, &err) == 0);
		tables_checked = 1;
	}
	if (size > MAX_INPUT)
		return 0;
	fuzz_raw(data, size);
	char *text = fuzz_strdup(data, size);
	char *overrides = text + strlen(text) + 1;
	char *end = text + size;

	/* File mode reads the same bytes through a memfd, named like the
	 * string so that messages compare equal. */
	char path[64] = "fuzz.ini";
	size_t len = strlen(text);
	int fd = memfd_create("fuzz.ini", 0);
	if (fd >= 0 && write(fd, text, len) != (ssize_t)len) {
		close(fd);
		fd = -1;
	}
	if (fd >= 0)
		snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
	nt_ini ini;
	nt_err err = { { 0 } };
	int rc = nt_ini_read(&ini, path, text, &err);
	check_ini(&ini, rc, &err, path, text);
	if (fd >= 0) {
		compare_file_mode(fd, &ini, rc, &err, path);
		close(fd);
	}
	if (rc) {
		nt_ini_free(&ini);
		free(text);
		return 0;
	}

	/* -s overrides, one per line after the NUL. */
	for (char *p = overrides; p < end;) {
		char *nl = p;
		while (nl < end && *nl && *nl != '\n')
			nl++;
		*nl = '\0';
		nt_err oerr = { { 0 } };
		if (nt_ini_override(&ini, p, &oerr))
			FUZZ_CHECK(oerr.msg[0]);
		p = nl + 1;
	}

	nt_settings s;
	err.msg[0] = '\0';
	if (nt_settings_read(&s, &ini, &err) == 0)
		check_settings(&s);
	else
		FUZZ_CHECK(err.msg[0]);

	/* Each core section on its own (nt_settings_read stops at the first
	 * bad one), then the first sections against the fixed tables. */
	for (const nt_core_section *cs = nt_core_sections; cs->name; cs++)
		fuzz_section(&ini, cs->name, cs->params, NULL);
	for (size_t i = 0; i < ini.n_sections && i < MAX_SECTIONS; i++) {
		const char *sec = ini.sections[i];
		fuzz_section(&ini, sec, table_all, i % 2 ? "plugin" : NULL);
		fuzz_section(&ini, sec, table_required, NULL);
	}
	for (size_t i = 0; i < ini.n && i < MAX_VALUES; i++) {
		fuzz_value(ini.entries[i].value);
		const char *keys[] = { "mass", "inertia", "plugin", "colour" };
		(void)nt_suggest(ini.entries[i].key, keys, COUNT(keys));
	}
	nt_ini_free(&ini);
	free(text);
	return 0;
}
