/* cmd_describe.c - `nutate plugins` and `nutate describe`: both read
 * the descriptors and parameter tables, so they cannot drift from the
 * code. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "config.h"
#include "loader.h"
#include "settings.h"
#include "units.h"

int nt_cmd_plugins(int argc, char **argv)
{
	nt_registry reg;
	nt_err err = { 0 };
	(void)argv;
	if (argc) {
		fprintf(stderr, "nutate: plugins takes no arguments\n");
		return NT_EXIT_USAGE;
	}
	if (nt_registry_init(&reg, &err) || nt_registry_scan(&reg, &err)) {
		fprintf(stderr, "nutate: %s\n", err.msg);
		return NT_EXIT_FAILED;
	}
	printf("%-20s %-12s %-8s %-40s %s\n", "name", "kind", "version", "file",
	       "doc");
	for (size_t i = 0; i < reg.n; i++) {
		const nt_plugin_desc *d = reg.plugins[i].desc;
		printf("%-20s %-12s %-8s %-40s %s\n", d->name,
		       nt_kind_name(d->kind), d->version ? d->version : "-",
		       reg.plugins[i].file, d->doc ? d->doc : "");
	}
	for (size_t i = 0; i < reg.n_broken; i++)
		printf("broken: %s\n", reg.broken[i]);
	printf("search path:");
	for (size_t i = 0; i < reg.n_dirs; i++)
		printf(" %s", reg.dirs[i]);
	printf("\n");
	nt_registry_close(&reg);
	return NT_EXIT_OK;
}

static void format_range(const nt_param *p, char *buf, size_t len)
{
	const char *unit = p->unit ? p->unit : "";
	double lo = p->min, hi = p->max;
	if (!(p->flags & NT_P_RANGE)) {
		snprintf(buf, len, "-");
		return;
	}
	nt_unit_from_si(unit, p->min, &lo);
	nt_unit_from_si(unit, p->max, &hi);
	snprintf(buf, len, "%c%.6g, %.6g%c",
		 (p->flags & NT_P_MIN_EXCLUSIVE) ? '(' : '[', lo, hi,
		 (p->flags & NT_P_MAX_EXCLUSIVE) || isinf(hi) ? ')' : ']');
}

static void print_params(const nt_param *params)
{
	printf("  %-22s %-20s %-10s %-24s %-18s %s\n", "key", "type", "unit",
	       "default", "range", "doc");
	for (size_t i = 0; params && params[i].key; i++) {
		const nt_param *p = &params[i];
		char type[64], range[64], def[64];
		snprintf(type, sizeof type, "%s%s", nt_ptype_name(p->type),
			 p->type == NT_P_VECTOR ? "" : "");
		if (p->type == NT_P_VECTOR)
			snprintf(type, sizeof type, "%u numbers", p->count);
		format_range(p, range, sizeof range);
		snprintf(def, sizeof def, "%s",
			 p->default_value ? p->default_value
			 : (p->flags & NT_P_REQUIRED) ? "(required)" : "(none)");
		printf("  %-22s %-20s %-10s %-24s %-18s %s", p->key, type,
		       p->unit && *p->unit ? p->unit : "-", def, range,
		       p->doc ? p->doc : "");
		if (p->type == NT_P_ENUM) {
			printf(" [");
			for (size_t k = 0; p->choices[k]; k++)
				printf("%s%s", k ? "|" : "", p->choices[k]);
			printf("]");
		}
		printf("\n");
	}
}

int nt_cmd_describe(int argc, char **argv)
{
	if (argc != 1) {
		fprintf(stderr, "usage: nutate describe PLUGIN|SECTION\n");
		return NT_EXIT_USAGE;
	}
	for (const nt_core_section *cs = nt_core_sections; cs->name; cs++)
		if (strcmp(cs->name, argv[0]) == 0) {
			printf("[%s]: %s\n", cs->name, cs->doc);
			print_params(cs->params);
			return NT_EXIT_OK;
		}
	nt_registry reg;
	nt_err err = { 0 };
	if (nt_registry_init(&reg, &err) || nt_registry_scan(&reg, &err)) {
		fprintf(stderr, "nutate: %s\n", err.msg);
		return NT_EXIT_FAILED;
	}
	int rc = NT_EXIT_USAGE;
	for (size_t i = 0; i < reg.n; i++) {
		const nt_plugin_desc *d = reg.plugins[i].desc;
		if (strcmp(d->name, argv[0]) != 0)
			continue;
		printf("%s (%s plugin, version %s, ABI %u.%u)\n  file: %s\n  %s\n",
		       d->name, nt_kind_name(d->kind), d->version ? d->version : "-",
		       d->abi_major, d->abi_minor, reg.plugins[i].file,
		       d->doc ? d->doc : "");
		print_params(d->params);
		rc = NT_EXIT_OK;
	}
	if (rc != NT_EXIT_OK)
		fprintf(stderr, "nutate: no plugin or section named '%s' (see "
			"'nutate plugins')\n", argv[0]);
	nt_registry_close(&reg);
	return rc;
}
