/* cmd_describe.c - `nutate describe`: a plugin's, a section's or an
 * application file's parameters, or the whole configuration reference in
 * Markdown.  It reads the descriptors and parameter tables themselves, so
 * it cannot drift from the code. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps.h"
#include "cli.h"

/* The cells of one parameter row, shared by the text and Markdown tables.
 * Ranges are shown in the parameter's display unit. */
typedef struct param_cells {
	char type[128], unit[64], def[160], range[96];
} param_cells;

static void param_describe(const nt_param *p, int markdown, param_cells *c)
{
	const char *unit = p->unit ? p->unit : "";
	int has_unit = (p->type == NT_P_REAL || p->type == NT_P_VECTOR) &&
		       *unit;
	size_t n = 0;
	if (p->type == NT_P_REAL)
		n = snprintf(c->type, sizeof c->type, "%s",
			     has_unit ? "number with a unit" : "number");
	else if (p->type == NT_P_VECTOR)
		n = snprintf(c->type, sizeof c->type, "%u numbers%s", p->count,
			     has_unit ? " and a unit" : "");
	else if (p->type == NT_P_ENUM && markdown) {
		n = snprintf(c->type, sizeof c->type, "one of");
		for (size_t k = 0; p->choices && p->choices[k]; k++)
			if (n < sizeof c->type)
				n += snprintf(c->type + n, sizeof c->type - n,
					      "%s `%s`", k ? "," : "",
					      p->choices[k]);
	} else if (p->type == NT_P_PLUGIN)
		n = snprintf(c->type, sizeof c->type, "%s plugin",
			     p->count == NT_KIND_ATMOSPHERE ? "atmosphere"
			     : p->count == NT_KIND_AERO	    ? "aero"
			     : p->count == NT_KIND_POLICY   ? "policy"
			     : p->count == NT_KIND_MASS	    ? "mass"
							    : "formulation");
	else
		n = snprintf(c->type, sizeof c->type, "%s",
			     nutate_param_type_name(p->type));
	if ((p->flags & NT_P_REPEATABLE) && n < sizeof c->type)
		snprintf(c->type + n, sizeof c->type - n, ", repeatable");
	snprintf(c->unit, sizeof c->unit, "%s", has_unit ? unit : "-");
	snprintf(c->def, sizeof c->def, "%s",
		 p->default_value ? p->default_value
		 : (p->flags & NT_P_REQUIRED) ? "(required)" : "(optional)");
	if (!(p->flags & NT_P_RANGE)) {
		snprintf(c->range, sizeof c->range, "-");
		return;
	}
	double lo = p->min, hi = p->max, f = 1;
	if (has_unit && nutate_unit_factor(unit, &f, NULL) == 0)
		lo = p->min / f, hi = p->max / f;
	snprintf(c->range, sizeof c->range, "%c%.6g, %.6g%c",
		 (p->flags & NT_P_MIN_EXCLUSIVE) || isinf(lo) ? '(' : '[', lo,
		 hi, (p->flags & NT_P_MAX_EXCLUSIVE) || isinf(hi) ? ')' : ']');
}

static void print_params(const nt_param *params)
{
	if (!params || !params[0].key) {
		printf("  (no parameters)\n");
		return;
	}
	printf("  %-22s %-20s %-10s %-24s %-18s %s\n", "key", "type", "unit",
	       "default", "range", "doc");
	for (size_t i = 0; params[i].key; i++) {
		const nt_param *p = &params[i];
		param_cells c;
		param_describe(p, 0, &c);
		printf("  %-22s %-20s %-10s %-24s %-18s %s", p->key, c.type,
		       c.unit, c.def, c.range, p->doc ? p->doc : "");
		if (p->type == NT_P_ENUM) {
			printf(" [");
			for (size_t k = 0; p->choices[k]; k++)
				printf("%s%s", k ? "|" : "", p->choices[k]);
			printf("]");
		}
		printf("\n");
	}
}

/* ---- nutate describe --markdown: docs/config-reference.md ------------ */

/* The units known by name, with their dimension and size in SI. */
static void md_units(void)
{
	printf("## Units\n\n"
	       "| unit | dimension | in SI |\n|---|---|---|\n");
	for (size_t i = 0; nutate_unit_name(i); i++) {
		const char *u = nutate_unit_name(i);
		char dim[64], si[64];
		double f = 0;
		nutate_unit_factor(u, &f, NULL);
		nutate_unit_si(u, si, sizeof si, NULL);
		printf("| `%s` | %s | %.10g %s |\n", u,
		       nutate_unit_dimension(u, dim, sizeof dim), f, si);
	}
	printf("\nTemperatures are absolute (`K`, `degR`): there is no "
	       "unit with an offset,\nsuch as degrees Celsius or "
	       "Fahrenheit.\n\n");
}

/* Text for a Markdown table cell: '|' would end the cell, '*' and '<'
 * would start emphasis or HTML. */
static void md_text(const char *s)
{
	for (; s && *s; s++) {
		if (*s == '|' || *s == '*' || *s == '<')
			putchar('\\');
		putchar(*s);
	}
}

/* A doc line as a sentence: capitalised, with a full stop. */
static void md_sentence(const char *s)
{
	if (!s || !*s)
		return;
	putchar(toupper((unsigned char)*s));
	md_text(s + 1);
	if (s[strlen(s) - 1] != '.')
		putchar('.');
}

static void md_code(const char *s)
{
	printf("`%s`", s);
}

static void md_params(const nt_param *params)
{
	if (!params || !params[0].key) {
		printf("No parameters.\n\n");
		return;
	}
	printf("| key | type | unit | default | range | doc |\n"
	       "|---|---|---|---|---|---|\n");
	for (size_t i = 0; params[i].key; i++) {
		const nt_param *p = &params[i];
		param_cells c;
		param_describe(p, 1, &c);
		printf("| ");
		md_code(p->key);
		printf(" | ");
		md_text(c.type);
		printf(" | ");
		if (strcmp(c.unit, "-") == 0)
			printf("-");
		else
			md_code(c.unit);
		printf(" | ");
		if (p->default_value)
			md_code(c.def);
		else
			md_text(c.def);
		printf(" | %s | ", c.range);
		md_text(p->doc);
		printf(" |\n");
	}
	printf("\n");
}

static const nt_kind md_kinds[] = { NT_KIND_ATMOSPHERE, NT_KIND_AERO,
				    NT_KIND_FORMULATION, NT_KIND_POLICY,
				    NT_KIND_MASS };
static const char *const kind_names[] = { "atmosphere", "aero",
					  "formulation", "policy", "mass" };
static const char *const md_kind_sections[] = {
	"[atmosphere]", "[aero]", "[formulation.NAME]", "[policy]", "[mass]"
};

/* What `[output] columns` chooses from. */
static void print_trajectory_columns(void)
{
	printf("\ncolumns of trajectory.csv ([output] columns), in the "
	       "default order; unit si / imperial:\n");
	const char *si, *imp, *doc;
	for (size_t i = 0; nutate_trajectory_column(i, 1, &imp, &doc); i++) {
		const char *name = nutate_trajectory_column(i, 0, &si, &doc);
		char unit[64];
		snprintf(unit, sizeof unit, "%s%s%s", *si ? si : "text",
			 strcmp(si, imp) ? " / " : "",
			 strcmp(si, imp) ? imp : "");
		printf(*doc ? "  %-18s %-24s %s\n" : "  %-18s %s\n", name,
		       unit, doc);
	}
}

/* The same as a Markdown table, for the reference. */
static void md_trajectory_columns(void)
{
	printf("The columns `columns` chooses from, in the default order "
	       "(the last seven are\nthose `amplitudes` adds):\n\n"
	       "| column | unit (si / imperial) | what |\n|---|---|---|\n");
	const char *si, *imp, *doc;
	for (size_t i = 0; nutate_trajectory_column(i, 1, &imp, &doc); i++) {
		const char *name = nutate_trajectory_column(i, 0, &si, &doc);
		printf("| `%s` | %s%s%s | %s |\n", name, *si ? si : "text",
		       strcmp(si, imp) ? " / " : "", strcmp(si, imp) ? imp : "",
		       doc);
	}
	printf("\n");
}

/* The applications' files and sections, for the reference. */
static void describe_formats_markdown(void)
{
	printf("## Application sections\n\n"
	       "Sections that the commands built on the engine read: in a "
	       "config (`[dispersion]`),\nor in files of their own (a study, "
	       "a regression manifest).\n\n");
	for (const nt_app_format *f = nt_apps_formats(); f->name; f++)
		for (const nutate_section_info *s = f->sections; s->name;
		     s++) {
			printf("### [%s] (%s)\n\n", s->name, f->name);
			md_sentence(s->doc);
			printf("\n\n");
			md_params(s->params);
		}
}

static int by_name(const void *a, const void *b)
{
	const nutate_plugin_info *x = a, *y = b;
	return strcmp(x->name, y->name);
}

/* The reference's title and how to read it. */
static void md_intro(void)
{
	printf("# Configuration reference\n\n"
	       "<!-- Generated by `nutate describe --markdown`: do not edit. "
	       "tests/docs checks\n     it; regenerate with "
	       "`ninja -C build update-config-reference`. -->\n\n"
	       "Every key of every section nutate reads, generated from the "
	       "same parameter\ntables that validate a config, so it cannot "
	       "drift from the code.\n`nutate describe SECTION|PLUGIN` prints "
	       "one of these tables.\n\n"
	       "- **Units.** A number with a unit takes any unit of the same "
	       "dimension as\n  the one listed (`152.4 km` or `500000 ft`); a "
	       "bare number is an\n  error (`altitude = 500000`: which "
	       "unit?), but for 0. Ranges\n  are shown in the listed unit: "
	       "`[` and `]` include the bound, `(` and `)`\n  exclude it. "
	       "Units combine with `*` (or `.`), one `/` and whole or\n  half "
	       "powers: `slug*ft^2`, `ft^3/s^2`, `kg^0.5/m`. Everything "
	       "after the `/`\n  is the denominator: `J/kg*K` is J/(kg K), "
	       "`m^2/s^2*K` the same. The units\n  known by name are listed "
	       "under [Units](#units).\n"
	       "- **Vectors** are the numbers, then one unit: "
	       "`inertia = 8.0 63.9 64.1 slug*ft^2`.\n"
	       "- **Booleans** are `true`, `false`, `yes`, `no`, `on`, `off`, "
	       "`1` or `0`.\n"
	       "- **Overrides.** Any key can be set on the command line: "
	       "`-s 'policy.step=1/64 s'`.\n"
	       "- **Plugin sections.** `[atmosphere]`, `[aero]`, `[policy]`, "
	       "`[mass]` and every\n  `[formulation.NAME]` name their plugin with "
	       "`plugin = NAME` (or a path to\n  a `.so` file, with a `/`); "
	       "the other keys of the section are the\n  plugin's parameters, "
	       "listed below.\n\n");
}

static int describe_markdown(void)
{
	nutate_context *ctx = nt_cli_context(0);
	if (!ctx)
		return NT_EXIT_FAILED;
	size_t n = nutate_plugin_count(ctx);
	nutate_plugin_info *sorted = calloc(n + 1, sizeof *sorted);
	if (!sorted) {
		fprintf(stderr, "nutate: out of memory\n");
		nutate_context_free(ctx);
		return NT_EXIT_FAILED;
	}
	for (size_t i = 0; i < n; i++)
		nutate_plugin_get(ctx, i, &sorted[i]);
	qsort(sorted, n, sizeof *sorted, by_name);

	md_intro();
	md_units();
	printf("## Core sections\n\n");
	for (const nutate_section_info *cs = nutate_core_sections(); cs->name;
	     cs++) {
		printf("### [%s]\n\n", cs->name);
		md_sentence(cs->doc);
		printf("\n\n");
		md_params(cs->params);
		if (strcmp(cs->name, "output") == 0)
			md_trajectory_columns();
	}
	describe_formats_markdown();
	printf("## Plugins\n\n"
	       "The plugins that ship with nutate. Third-party plugins are "
	       "described the same\nway by `nutate describe NAME` "
	       "(see [the plugin guide](plugin-guide.md)).\n\n");
	for (size_t k = 0; k < sizeof md_kinds / sizeof *md_kinds; k++) {
		printf("### %c%s plugins, for %s\n\n",
		       kind_names[k][0] - 'a' + 'A', kind_names[k] + 1,
		       md_kind_sections[k]);
		for (size_t i = 0; i < n; i++) {
			const nutate_plugin_info *p = &sorted[i];
			if (p->kind != md_kinds[k])
				continue;
			printf("#### %s\n\n", p->name);
			md_sentence(p->doc);
			printf(" Version %s, plugin ABI %u.%u.\n\n",
			       *p->version ? p->version : "-", p->abi_major,
			       p->abi_minor);
			md_params(p->params);
		}
	}
	free(sorted);
	nutate_context_free(ctx);
	return NT_EXIT_OK;
}

/* A core section, an application's format (all its sections) or one of
 * its sections: 0, or -1 when none is called name. */
static int describe_section(const char *name)
{
	for (const nutate_section_info *cs = nutate_core_sections(); cs->name;
	     cs++)
		if (strcmp(cs->name, name) == 0) {
			printf("[%s]: %s\n", cs->name, cs->doc);
			print_params(cs->params);
			if (strcmp(name, "output") == 0)
				print_trajectory_columns();
			return 0;
		}
	int found = -1;
	for (const nt_app_format *f = nt_apps_formats(); f->name; f++)
		for (const nutate_section_info *s = f->sections; s->name; s++)
			if (strcmp(f->name, name) == 0 ||
			    strcmp(s->name, name) == 0) {
				printf("%s[%s] (%s): %s\n", found ? "" : "\n",
				       s->name, f->name, s->doc);
				print_params(s->params);
				found = 0;
			}
	return found;
}

/* A plugin section: what it takes, and the plugins found for it. */
static int describe_kind(const nutate_context *ctx, const char *name)
{
	for (size_t k = 0; k < sizeof md_kinds / sizeof *md_kinds; k++) {
		const char *kind = kind_names[k];
		if (strncmp(name, kind, strlen(kind)) != 0 ||
		    (name[strlen(kind)] && name[strlen(kind)] != '.'))
			continue;
		printf("%s: 'plugin = NAME' (or a path to a .so file) and "
		       "that plugin's parameters\n(see 'nutate describe "
		       "NAME').  The %s plugins found:\n",
		       md_kind_sections[k], kind);
		nutate_plugin_info p;
		for (size_t i = 0; nutate_plugin_get(ctx, i, &p) == 0; i++)
			if (p.kind == md_kinds[k])
				printf("  %-20s %s\n", p.name, p.doc);
		return 0;
	}
	return -1;
}

/* Every name `nutate describe` takes, one a line (for completion). */
static int list_names(void)
{
	for (const nutate_section_info *cs = nutate_core_sections(); cs->name;
	     cs++)
		printf("%s\n", cs->name);
	for (const nt_app_format *f = nt_apps_formats(); f->name; f++)
		printf("%s\n", f->name);
	for (size_t k = 0; k < sizeof kind_names / sizeof *kind_names; k++)
		printf("%s\n", kind_names[k]);
	nutate_context *ctx = nt_cli_context(0);
	if (!ctx)
		return NT_EXIT_FAILED;
	nutate_plugin_info p;
	for (size_t i = 0; nutate_plugin_get(ctx, i, &p) == 0; i++)
		printf("%s\n", p.name);
	nutate_context_free(ctx);
	return NT_EXIT_OK;
}

/* Every SECTION.KEY= that -s can set, one a line (for completion): the
 * core sections' keys, and each plugin section's keys of the plugins
 * found for it (a formulation's section is named by the config). */
static int list_keys(void)
{
	for (const nutate_section_info *cs = nutate_core_sections(); cs->name;
	     cs++)
		for (const nt_param *p = cs->params; p->key; p++)
			printf("%s.%s=\n", cs->name, p->key);
	nutate_context *ctx = nt_cli_context(0);
	if (!ctx)
		return NT_EXIT_FAILED;
	for (size_t k = 0; k < sizeof kind_names / sizeof *kind_names; k++) {
		if (md_kinds[k] == NT_KIND_FORMULATION)
			continue;
		printf("%s.plugin=\n", kind_names[k]);
		nutate_plugin_info p;
		for (size_t i = 0; nutate_plugin_get(ctx, i, &p) == 0; i++)
			for (const nt_param *q = p.params;
			     p.kind == md_kinds[k] && q->key; q++)
				printf("%s.%s=\n", kind_names[k], q->key);
	}
	nutate_context_free(ctx);
	return NT_EXIT_OK;
}

static void print_plugin(const nutate_plugin_info *p)
{
	printf("%s (%s plugin, version %s, ABI %u.%u)\n  file: %s\n  %s\n",
	       p->name, p->kind_name, *p->version ? p->version : "-",
	       p->abi_major, p->abi_minor, p->file, p->doc);
	print_params(p->params);
}

/* The name `nutate describe` takes nearest to name (a section, a
 * format, a plugin section or a plugin), or NULL when none is near. */
static const char *nearest_name(const nutate_context *ctx, const char *name)
{
	const char *names[512];
	size_t n = 0;
	for (const nutate_section_info *cs = nutate_core_sections();
	     cs->name && n < 512; cs++)
		names[n++] = cs->name;
	for (const nt_app_format *f = nt_apps_formats(); f->name; f++) {
		if (n < 512)
			names[n++] = f->name;
		for (const nutate_section_info *s = f->sections;
		     s->name && n < 512; s++)
			names[n++] = s->name;
	}
	for (size_t k = 0; k < sizeof kind_names / sizeof *kind_names &&
			   n < 512; k++)
		names[n++] = kind_names[k];
	nutate_plugin_info p;
	for (size_t i = 0; n < 512 && nutate_plugin_get(ctx, i, &p) == 0; i++)
		names[n++] = p.name;
	return nutate_suggest(name, names, n);
}

/* The plugin called name, or a plugin section's plugins; a name that is
 * neither is refused, with the reason when a broken file declares it,
 * or the nearest name there is. */
static int describe_plugin(const nutate_context *ctx, const char *name)
{
	nutate_plugin_info p;
	nutate_error err;
	if (nutate_plugin_find(ctx, name, &p, &err) == 0) {
		print_plugin(&p);
		return NT_EXIT_OK;
	}
	if (describe_kind(ctx, name) == 0)
		return NT_EXIT_OK;
	if (nutate_broken_find(ctx, name))
		fprintf(stderr, "nutate: %s\n", err.msg);
	else {
		char hint[256];
		fprintf(stderr, "nutate: no plugin or section named '%s'%s "
			"(see 'nutate plugins')\n", name,
			nutate_did_you_mean(hint, sizeof hint, "; ", '\'',
					    nearest_name(ctx, name)));
	}
	return NT_EXIT_USAGE;
}

/* Every plugin of the file at path, opened as `plugin = PATH` opens it
 * (that file's plugins, whatever the search path holds). */
static int describe_file(nutate_context *ctx, const char *path)
{
	nutate_plugin_info p;
	nutate_error err;
	if (nutate_plugin_file(ctx, path, 0, &p, &err)) {
		fprintf(stderr, "nutate: %s\n", err.msg);
		return NT_EXIT_USAGE;
	}
	for (size_t i = 1;; i++) {
		print_plugin(&p);
		if (nutate_plugin_file(ctx, path, i, &p, NULL))
			return NT_EXIT_OK;
		printf("\n");
	}
}

int nt_cmd_describe(int argc, char **argv)
{
	if (argc != 1) {
		fprintf(stderr, "usage: nutate describe PLUGIN|FILE.so|SECTION|"
			"--markdown|--names|--keys\n");
		return NT_EXIT_USAGE;
	}
	if (strcmp(argv[0], "--markdown") == 0)
		return describe_markdown();
	if (strcmp(argv[0], "--names") == 0)
		return list_names();
	if (strcmp(argv[0], "--keys") == 0)
		return list_keys();
	if (describe_section(argv[0]) == 0)
		return NT_EXIT_OK;
	nutate_context *ctx = nt_cli_context(0);
	if (!ctx)
		return NT_EXIT_FAILED;
	/* a '/' makes a path, as in a config's `plugin =` */
	int rc = strchr(argv[0], '/') ? describe_file(ctx, argv[0])
				      : describe_plugin(ctx, argv[0]);
	nutate_context_free(ctx);
	return rc;
}
