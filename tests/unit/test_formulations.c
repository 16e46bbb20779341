/* test_formulations.c - the formulation plugins seen through the ABI only.
 *
 * Usage: test_formulations quaternion.so angular-momentum.so
 *                          quaternion-rate.so
 * Each plugin is dlopen()ed from the path whose file name is
 * "<plugin name>.so" and driven by a fake host: the spec's vehicle in SI
 * and a config that answers with each declared parameter's default (or one
 * override).  Checks: (a) canonical -> enter -> to_canonical round trips
 * within 1e-12, including attitudes where a geocentric amplitude is zero
 * and |q| != 1; (b) after enter() both amplitudes are >= |q|/2; (c) the
 * derivative pushed forward to canonical by central differences matches
 * the canonical rates; (d) angular-momentum refuses Ah = 0 cleanly; (e)
 * check() asks for NT_REENTER below the threshold; (f) short RK4 runs
 * of the transformed formulations, re-referencing as check() asks, agree
 * with the quaternion formulation; and (g) what the transformed ones keep
 * between the two calls of an evaluation gives their numbers bit for
 * bit; (h) quaternion's state is the canonical one, as it says (and only
 * it, and not when it renormalises).
 */
#include <dlfcn.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "nutate/plugin.h"
#include "nutate/rotation.h"

#define FT 0.3048
#define SLUG 14.593902937206364
#define SLUG_FT2 1.3558179483314004

static int n_paths;
static char **paths; /* argv[1..]: set once in main, read-only after */

/* ---- fake host -------------------------------------------------------- */

struct nt_config {
	const nt_param *params;
	const char *key, *value; /* one override, or NULL */
};

typedef struct fake_ctx {
	int nlog;
	char last[512];
} fake_ctx;

static const char *value_of(const nt_config *c, const char *key,
			    nt_ptype type)
{
	if (c->key && strcmp(c->key, key) == 0)
		return c->value;
	for (const nt_param *p = c->params; p && p->key; p++)
		if (strcmp(p->key, key) == 0)
			return p->type == type ? p->default_value : NULL;
	return NULL;
}

static int get_real(const nt_config *c, const char *key, double *out)
{
	const char *v = value_of(c, key, NT_P_REAL);
	if (!v)
		return NT_EINVAL;
	*out = strtod(v, NULL);
	return 0;
}

static int get_vector(const nt_config *c, const char *key, double *out,
		      size_t n)
{
	const char *v = value_of(c, key, NT_P_VECTOR);
	for (size_t i = 0; v && i < n; i++)
		out[i] = strtod(v, (char **)&v);
	return v ? 0 : NT_EINVAL;
}

static int get_int(const nt_config *c, const char *key, long *out)
{
	const char *v = value_of(c, key, NT_P_INT);
	if (!v)
		return NT_EINVAL;
	*out = strtol(v, NULL, 10);
	return 0;
}

static int get_bool(const nt_config *c, const char *key, int *out)
{
	const char *v = value_of(c, key, NT_P_BOOL);
	if (!v)
		return NT_EINVAL;
	*out = strcmp(v, "true") == 0 || strcmp(v, "yes") == 0 ||
	       strcmp(v, "on") == 0 || strcmp(v, "1") == 0;
	return 0;
}

static const char *get_string(const nt_config *c, const char *key)
{
	const char *v = value_of(c, key, NT_P_STRING);
	return v ? v : value_of(c, key, NT_P_ENUM);
}

static size_t count(const nt_config *c, const char *key)
{
	return get_string(c, key) ? 1 : 0;
}

static const char *get_string_at(const nt_config *c, const char *key,
				 size_t i)
{
	return i == 0 ? get_string(c, key) : NULL;
}

static const char *section(const nt_config *c)
{
	(void)c;
	return "formulation.test";
}

static int parse_quantity(const nt_host *h, const char *text,
			  const char *unit, double *si, const char **rest,
			  nt_err *err)
{
	(void)h, (void)unit;
	char *end;
	*si = strtod(text, &end);
	if (rest)
		*rest = end;
	if (end == text) {
		snprintf(err->msg, sizeof err->msg, "not a number: %s", text);
		return NT_EINVAL;
	}
	return 0;
}

static void fake_log(const nt_host *h, int level, const char *plugin,
		     const char *fmt, ...)
{
	fake_ctx *ctx = h->ctx;
	va_list ap;
	(void)level, (void)plugin;
	ctx->nlog++;
	va_start(ap, fmt);
	vsnprintf(ctx->last, sizeof ctx->last, fmt, ap);
	va_end(ap);
}

/* ---- fixture: one loaded plugin and one instance -------------------------- */

typedef struct fixture {
	void *dl;
	const nt_plugin_desc *desc;
	const nt_formulation_ops *ops;
	nt_instance *inst;
	size_t dim;
	nt_vehicle veh;
	nt_planet planet;
	nt_config cfg;
	fake_ctx ctx;
	nt_host host;
} fixture;

static const char *plugin_path(const char *name)
{
	char want[64];
	snprintf(want, sizeof want, "%s.so", name);
	for (int i = 0; i < n_paths; i++) {
		const char *slash = strrchr(paths[i], '/');
		if (strcmp(slash ? slash + 1 : paths[i], want) == 0)
			return paths[i];
	}
	return NULL;
}

static void init_host(fixture *f)
{
	const double diag[3] = { 8.0, 63.9, 64.1 };
	f->veh.mass = 50.0 * SLUG;
	f->veh.length = 8.0 * FT;
	f->veh.diameter = 2.0 * FT;
	for (int i = 0; i < 3; i++) {
		f->veh.inertia[i][i] = diag[i] * SLUG_FT2;
		f->veh.inertia_inv[i][i] = 1 / f->veh.inertia[i][i];
	}
	f->planet.radius = 2.089997e7 * FT;
	f->planet.gm = 1.4115668498e16 * FT * FT * FT;
	/* A 1.1 host (no get_*_at): the shipped plugins need no more. */
	f->host = (nt_host){
		.struct_size = offsetof(nt_host, get_real_at),
		.abi_minor = 1,
		.ctx = &f->ctx,
		.vehicle = &f->veh,
		.planet = &f->planet,
		.get_real = get_real,
		.get_vector = get_vector,
		.get_int = get_int,
		.get_bool = get_bool,
		.get_string = get_string,
		.count = count,
		.get_string_at = get_string_at,
		.section = section,
		.parse_quantity = parse_quantity,
		.log = fake_log,
	};
}

/* Load plugin `name`; key/value override one parameter (or NULL).  Returns
 * NULL with *rc and err set when create() fails. */
static fixture *load_cfg(const char *name, const char *key,
			 const char *value, int *rc, nt_err *err)
{
	const char *path = plugin_path(name);
	if (!path)
		print_error("no %s.so among the arguments\n", name);
	assert_non_null(path);
	fixture *f = calloc(1, sizeof *f);
	assert_non_null(f);
	f->dl = dlopen(path, RTLD_NOW | RTLD_LOCAL);
	if (!f->dl)
		print_error("%s\n", dlerror());
	assert_non_null(f->dl);
	nt_plugin_query_fn query;
	*(void **)&query = dlsym(f->dl, NT_PLUGIN_ENTRY);
	assert_non_null(query);
	f->desc = query(0);
	assert_non_null(f->desc);
	assert_null(query(1));
	assert_int_equal(f->desc->abi_major, NT_ABI_MAJOR);
	assert_int_equal(f->desc->struct_size, sizeof(nt_plugin_desc));
	assert_int_equal(f->desc->kind, NT_KIND_FORMULATION);
	assert_string_equal(f->desc->name, name);
	f->ops = f->desc->ops;
	assert_true(f->ops->struct_size >= sizeof(nt_formulation_ops));
	init_host(f);
	f->cfg = (nt_config){ .params = f->desc->params, .key = key,
			      .value = value };
	err->msg[0] = 0;
	*rc = f->desc->create(&f->host, &f->cfg, &f->inst, err);
	if (*rc != NT_OK) {
		dlclose(f->dl);
		free(f);
		return NULL;
	}
	f->inst->desc = f->desc;
	f->inst->host = &f->host; /* as the core does after create() */
	f->dim = f->ops->dimension(f->inst);
	return f;
}

static fixture *load(const char *name)
{
	nt_err err;
	int rc;
	fixture *f = load_cfg(name, NULL, NULL, &rc, &err);
	if (!f)
		print_error("create %s: %d %s\n", name, rc, err.msg);
	assert_non_null(f);
	return f;
}

static void unload(fixture *f)
{
	f->desc->destroy(f->inst);
	dlclose(f->dl);
	free(f);
}

static size_t state_index(const fixture *f, const char *name)
{
	for (size_t i = 0; i < f->dim; i++)
		if (strcmp(f->ops->state_name(f->inst, i), name) == 0)
			return i;
	fail_msg("%s has no state %s", f->desc->name, name);
	return 0;
}

static const char *const all[] = { "quaternion", "angular-momentum",
				   "quaternion-rate" };
static const char *const transformed[] = { "angular-momentum",
					   "quaternion-rate" };

/* ---- states ------------------------------------------------------------ */

typedef struct rng {
	uint64_t s;
} rng;

static double uniform(rng *g) /* in [-1, 1) */
{
	g->s ^= g->s >> 12;
	g->s ^= g->s << 25;
	g->s ^= g->s >> 27;
	return (double)((g->s * 2685821657736338717ull) >> 11) * 0x1p-52 - 1;
}

static void random_unit(rng *g, double *v, int n)
{
	double s;
	do {
		s = 0;
		for (int i = 0; i < n; i++) {
			v[i] = uniform(g);
			s += v[i] * v[i];
		}
	} while (s < 1e-2 || s > 1);
	for (int i = 0; i < n; i++)
		v[i] /= sqrt(s);
}

/* Attitudes where a geocentric amplitude is zero or small: body x parallel
 * to geocentric x (identity, 180 deg about x, y, z: the vertical dive over
 * longitude 0 is 180 deg about y), nearly so, and Table 3.1's q0. */
static const double special_q[][4] = {
	{ 0, 0, 0, 1 },	       { 1, 0, 0, 0 },	    { 0, 1, 0, 0 },
	{ 0, 0, 1, 0 },	       { 1e-9, 1, 0, 2e-9 }, { 0.6, 0, 0, 0.8 },
	{ 0, -0.991445, 0, 0.130526 },
};
enum {
	N_SPECIAL = sizeof special_q / sizeof special_q[0],
	N_FIXED = 4 * N_SPECIAL,
	N_RANDOM = 300,
	N_STATES = N_FIXED + N_RANDOM,
};
/* special attitude i with |q| = 1 on the vertical dive over longitude 0 */
#define SPECIAL(i) (4 * (i))

/* State k of a fixed list: first each special attitude with |q| = 1 and
 * 0.7, on the vertical dive over longitude 0 (P parallel to V) and on the
 * spec's steep trajectory, with the thesis' rates; then random states,
 * |q| = 1 or 0.7 alternately. */
static void test_state(int k, nt_canonical *c)
{
	rng g = { 0x9e3779b97f4a7c15ull + 7919ull * (uint64_t)k };
	const double r0 = (2.089997e7 + 5e5) * FT, v0 = 12000 * FT;
	double qn = k % 2 ? 0.7 : 1.0, q[4];
	const double gam = (k / 2) % 2 ? -75 * 0.017453292519943295 :
					 -1.5707963267948966;
	memset(c, 0, sizeof *c);
	if (k < N_FIXED) {
		memcpy(q, special_q[k / 4], sizeof q);
		c->P[0] = r0;
		c->V[0] = v0 * sin(gam);
		c->V[2] = v0 * cos(gam);
		c->omega[0] = 20.0;
		c->omega[1] = 0.005;
		c->omega[2] = -0.003;
	} else {
		random_unit(&g, q, 4);
		random_unit(&g, c->P, 3);
		random_unit(&g, c->V, 3);
		for (int i = 0; i < 3; i++) {
			c->P[i] *= r0;
			c->V[i] *= v0;
			c->omega[i] = (i == 0 ? 20 : 2) * uniform(&g);
		}
	}
	double n = nt_quat_norm(q);
	for (int i = 0; i < 4; i++)
		c->q[i] = q[i] / n * qn;
}

static double rel_err(const double *a, const double *b, int n)
{
	double d = 0, s = 0;
	for (int i = 0; i < n; i++) {
		d += (a[i] - b[i]) * (a[i] - b[i]);
		s += b[i] * b[i];
	}
	return sqrt(d) / (s > 0 ? sqrt(s) : 1);
}

static int all_finite(const double *y, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(y[i]))
			return 0;
	return 1;
}

#define EXPECT_REL(got, want, n, tol, what, k)                                \
	do {                                                                  \
		double e_ = rel_err(got, want, n);                            \
		if (!(e_ <= (tol)))                                           \
			fail_msg("%s: %s state %d: relative error %.3g > %.3g", \
				 f->desc->name, what, k, e_, (double)(tol));  \
	} while (0)

static void enter_ok(fixture *f, const nt_canonical *c, double *y, int k)
{
	nt_err err = { { 0 } };
	int rc = f->ops->enter(f->inst, 0.0, c, y, &err);
	if (rc != NT_OK)
		fail_msg("%s: enter state %d: %d %s", f->desc->name, k, rc,
			 err.msg);
	assert_true(all_finite(y, f->dim));
}

static void canon(const fixture *f, const double *y, nt_canonical *c)
{
	nt_err err = { { 0 } };
	assert_int_equal(f->ops->to_canonical(f->inst, y, c, &err), NT_OK);
}

/* ---- (a), (b): round trip and balanced amplitudes ---------------------- */

static void test_descriptors(void **state)
{
	(void)state;
	const size_t dims[] = { 13, 13, 14 };
	for (int p = 0; p < 3; p++) {
		fixture *f = load(all[p]);
		assert_int_equal(f->dim, dims[p]);
		for (size_t i = 0; i < f->dim; i++)
			assert_non_null(f->ops->state_name(f->inst, i));
		assert_null(f->ops->state_name(f->inst, f->dim));
		unload(f);
	}
}

static void test_round_trip(void **state)
{
	(void)state;
	for (int p = 0; p < 3; p++) {
		fixture *f = load(all[p]);
		for (int k = 0; k < N_STATES; k++) {
			nt_canonical c, c2;
			double y[16];
			test_state(k, &c);
			enter_ok(f, &c, y, k);
			canon(f, y, &c2);
			assert_memory_equal(c2.P, c.P, sizeof c.P);
			assert_memory_equal(c2.V, c.V, sizeof c.V);
			EXPECT_REL(c2.q, c.q, 4, 1e-12, "q", k);
			EXPECT_REL(c2.omega, c.omega, 3, 1e-12, "omega", k);
		}
		unload(f);
	}
}

static void test_amplitudes_after_enter(void **state)
{
	(void)state;
	for (int p = 0; p < 2; p++) {
		fixture *f = load(transformed[p]);
		size_t a1 = state_index(f, "A1"), a2 = state_index(f, "A2");
		for (int k = 0; k < N_STATES; k++) {
			nt_canonical c;
			double y[16];
			test_state(k, &c);
			enter_ok(f, &c, y, k);
			double qn = nt_quat_norm(c.q);
			if (!(fabs(y[a1]) >= 0.5 * qn && fabs(y[a2]) >= 0.5 * qn))
				fail_msg("%s: state %d: A1 = %g, A2 = %g, "
					 "|q| = %g", f->desc->name, k, y[a1],
					 y[a2], qn);
			/* |q| preserved across the change of frame */
			assert_true(fabs(hypot(y[a1], y[a2]) - qn) <=
				    1e-14 * qn);
		}
		unload(f);
	}
}

/* ---- (c): derivative pushed forward to canonical ----------------------- */

/* Canonical rates for c, as the core would give them: arbitrary forces and
 * moments, r->omega = I^-1 r->H, r->q = Q(q) omega / 2. */
static void fake_rates(const fixture *f, rng *g, const nt_canonical *c,
		       nt_canonical_rates *r)
{
	double h[3], u[3];
	nt_mat_vec(f->veh.inertia, c->omega, h);
	random_unit(g, u, 3);
	memcpy(r->P, c->V, sizeof r->P);
	for (int i = 0; i < 3; i++) {
		r->V[i] = 30 * uniform(g);
		r->H[i] = 0.5 * nt_norm3(h) * u[i];
	}
	nt_mat_vec(f->veh.inertia_inv, r->H, r->omega);
	nt_quat_Q_mul(c->q, c->omega, r->q);
	for (int i = 0; i < 4; i++)
		r->q[i] /= 2;
}

/* (to_canonical(y + h dydt) - to_canonical(y - h dydt)) / 2h */
static void push_forward(const fixture *f, const double *y,
			 const double *dydt, double h, nt_canonical_rates *out)
{
	double yp[16], ym[16];
	nt_canonical cp, cm;
	for (size_t i = 0; i < f->dim; i++) {
		yp[i] = y[i] + h * dydt[i];
		ym[i] = y[i] - h * dydt[i];
	}
	canon(f, yp, &cp);
	canon(f, ym, &cm);
	for (int i = 0; i < 3; i++) {
		out->P[i] = (cp.P[i] - cm.P[i]) / (2 * h);
		out->V[i] = (cp.V[i] - cm.V[i]) / (2 * h);
		out->omega[i] = (cp.omega[i] - cm.omega[i]) / (2 * h);
	}
	for (int i = 0; i < 4; i++)
		out->q[i] = (cp.q[i] - cm.q[i]) / (2 * h);
}

static void test_derivative_pushforward(void **state)
{
	(void)state;
	for (int p = 0; p < 3; p++) {
		fixture *f = load(all[p]);
		for (int k = 0; k < N_STATES; k++) {
			rng g = { 12345u + (uint64_t)k };
			nt_canonical c0, c;
			nt_canonical_rates r, fd;
			double y[16], dydt[16];
			nt_err err = { { 0 } };
			test_state(k, &c0);
			enter_ok(f, &c0, y, k);
			canon(f, y, &c);
			fake_rates(f, &g, &c, &r);
			assert_int_equal(f->ops->derivative(f->inst, 0.0, y, &c,
							    &r, dydt, &err),
					 NT_OK);
			assert_true(all_finite(dydt, f->dim));
			/* P and V map linearly: a long step avoids the
			 * cancellation in P + h V - P. */
			push_forward(f, y, dydt, 1e-2, &fd);
			EXPECT_REL(fd.P, r.P, 3, 1e-9, "P'", k);
			EXPECT_REL(fd.V, r.V, 3, 1e-9, "V'", k);
			push_forward(f, y, dydt, 1e-7, &fd);
			EXPECT_REL(fd.q, r.q, 4, 1e-6, "q'", k);
			EXPECT_REL(fd.omega, r.omega, 3, 1e-6, "omega'", k);
		}
		unload(f);
	}
}

/* ---- (g): what an evaluation keeps (ABI 1.7) --------------------------- */

/* The transformed formulations keep what their derivative reads of y
 * again: to_canonical_keep and derivative_kept give to_canonical's and
 * derivative's numbers bit for bit. */
static void test_kept_is_the_same(void **state)
{
	(void)state;
	for (int p = 0; p < 2; p++) {
		fixture *f = load(transformed[p]);
		assert_true(NT_FORMULATION_HAS_KEEP(f->ops));
		for (int k = 0; k < N_STATES; k++) {
			rng g = { 777u + (uint64_t)k };
			nt_canonical c0, c, ck;
			nt_canonical_rates r;
			double y[16], dydt[16], dydt_kept[16];
			double keep[NT_FORMULATION_KEEP_MAX];
			nt_err err = { { 0 } };
			test_state(k, &c0);
			enter_ok(f, &c0, y, k);
			canon(f, y, &c);
			assert_int_equal(f->ops->to_canonical_keep(f->inst, y, NULL,
								   &ck, keep,
								   &err),
					 NT_OK);
			assert_memory_equal(&ck, &c, sizeof c);
			memset(&r, 0, sizeof r);
			fake_rates(f, &g, &c, &r);
			assert_int_equal(f->ops->derivative(f->inst, 0.0, y, &c,
							    &r, dydt, &err),
					 NT_OK);
			assert_int_equal(f->ops->derivative_kept(f->inst, 0.0, y,
								 &c, &r, keep,
								 dydt_kept,
								 &err),
					 NT_OK);
			assert_memory_equal(dydt_kept, dydt,
					    f->dim * sizeof *dydt);
		}
		unload(f);
	}
	fixture *f = load("quaternion"); /* copies: nothing to keep */
	assert_false(NT_FORMULATION_HAS_KEEP(f->ops));
	unload(f);
}

/* ---- (h): a state that is the canonical one (ABI 1.8) ------------------ */

/* quaternion says its state is the canonical one unless it renormalises
 * q: then y must be nt_canonical's numbers and its derivative the head
 * of the rates, bit for bit (the core reads them so, skipping both
 * calls), and the transformed formulations must not say so. */
static void test_state_is_canonical(void **state)
{
	(void)state;
	fixture *f = load("quaternion");
	assert_true(NT_FORMULATION_STATE_IS_CANONICAL(f->ops, f->inst));
	assert_int_equal(f->dim, NT_CANONICAL_DIM);
	for (int k = 0; k < N_STATES; k++) {
		rng g = { 4242u + (uint64_t)k };
		nt_canonical c0, c;
		nt_canonical_rates r;
		double y[16], dydt[16];
		nt_err err = { { 0 } };
		test_state(k, &c0);
		enter_ok(f, &c0, y, k);
		assert_memory_equal(y, &c0, sizeof c0);
		canon(f, y, &c);
		assert_memory_equal(&c, y, sizeof c);
		memset(&r, 0, sizeof r);
		fake_rates(f, &g, &c, &r);
		assert_int_equal(f->ops->derivative(f->inst, 0.0, y, &c, &r,
						    dydt, &err),
				 NT_OK);
		assert_memory_equal(dydt, &r, NT_CANONICAL_DIM * sizeof *dydt);
	}
	unload(f);
	nt_err err;
	int rc;
	f = load_cfg("quaternion", "normalise", "true", &rc, &err);
	assert_non_null(f);
	assert_false(NT_FORMULATION_STATE_IS_CANONICAL(f->ops, f->inst));
	unload(f);
	for (int p = 0; p < 2; p++) {
		f = load(transformed[p]);
		assert_false(NT_FORMULATION_STATE_IS_CANONICAL(f->ops, f->inst));
		unload(f);
	}
}

/* ---- (i): the rates a derivative reads (ABI 1.9) ----------------------- */

/* f says its derivative reads the rotational rates `want` of r (the core
 * computes only those and leaves the others NaN): with the others NaN it
 * gives the numbers it gives with all of them, bit for bit. */
static void reads_only(fixture *f, unsigned want)
{
	assert_int_equal(NT_FORMULATION_RATES_READ(f->ops, f->inst), want);
	for (int k = 0; k < N_STATES; k++) {
		rng g = { 9090u + (uint64_t)k };
		nt_canonical c0, c;
		nt_canonical_rates r, part;
		double y[16], dydt[16], dydt_part[16];
		nt_err err = { { 0 } };
		test_state(k, &c0);
		enter_ok(f, &c0, y, k);
		canon(f, y, &c);
		fake_rates(f, &g, &c, &r);
		for (int i = 0; i < 3; i++)
			r.moment[i] = 100 * uniform(&g);
		part = r;
		for (int i = 0; i < 3; i++) {
			part.H[i] = want & NT_RATE_H ? r.H[i] : NAN;
			part.omega[i] = want & NT_RATE_OMEGA ? r.omega[i] : NAN;
		}
		for (int i = 0; i < 4; i++)
			part.q[i] = want & NT_RATE_Q ? r.q[i] : NAN;
		assert_int_equal(f->ops->derivative(f->inst, 0.0, y, &c, &r,
						    dydt, &err),
				 NT_OK);
		assert_int_equal(f->ops->derivative(f->inst, 0.0, y, &c, &part,
						    dydt_part, &err),
				 NT_OK);
		assert_true(all_finite(dydt_part, f->dim));
		assert_memory_equal(dydt_part, dydt, f->dim * sizeof *dydt);
	}
}

static void test_rates_read(void **state)
{
	(void)state;
	static const struct {
		const char *name, *key, *value;
		unsigned reads;
	} cases[] = {
		{ "quaternion", NULL, NULL, NT_RATE_OMEGA | NT_RATE_Q },
		{ "quaternion", "normalise", "true", NT_RATE_OMEGA },
		{ "angular-momentum", NULL, NULL, NT_RATE_H },
		{ "quaternion-rate", NULL, NULL, NT_RATE_OMEGA },
		{ "free-rigid-body", NULL, NULL, 0 },
	};
	for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
		nt_err err;
		int rc;
		fixture *f = load_cfg(cases[i].name, cases[i].key,
				      cases[i].value, &rc, &err);
		assert_non_null(f);
		reads_only(f, cases[i].reads);
		unload(f);
	}
}

/* ---- (d): angular-momentum with no pitch or yaw rate ------------------- */

static void expect_singular_msg(const char *msg)
{
	if (!strstr(msg, "Ah = 0") || !strstr(msg, "'quaternion'"))
		fail_msg("unclear message: \"%s\"", msg);
}

static void test_ah_singular(void **state)
{
	(void)state;
	fixture *f = load("angular-momentum");
	const double rates[][3] = { { 20, 0, 0 }, { 0, 0, 0 },
				    { 20, 1e-16, -1e-16 }, { -3, 0, 0 } };
	for (int k = 0; k < 4; k++) {
		nt_canonical c;
		double y[16] = { 0 };
		nt_err err = { { 0 } };
		test_state(SPECIAL(6), &c); /* the thesis' q0 */
		memcpy(c.omega, rates[k], sizeof c.omega);
		assert_int_equal(f->ops->enter(f->inst, 0.0, &c, y, &err),
				 NT_ESINGULAR);
		expect_singular_msg(err.msg);
		assert_true(all_finite(y, f->dim));
	}
	/* A state that reached Ah = 0: check() and derivative() refuse it. */
	nt_canonical c;
	nt_canonical_rates r;
	double y[16], dydt[16] = { 0 };
	nt_err err = { { 0 } };
	rng g = { 99 };
	test_state(SPECIAL(6), &c);
	enter_ok(f, &c, y, 0);
	size_t ah = state_index(f, "Ah");
	assert_int_equal(f->ops->check(f->inst, 0.0, y, &err), NT_OK);
	y[ah] = 0;
	assert_int_equal(f->ops->check(f->inst, 0.0, y, &err), NT_ESINGULAR);
	expect_singular_msg(err.msg);
	canon(f, y, &c);
	assert_true(all_finite(c.omega, 3));
	fake_rates(f, &g, &c, &r);
	err.msg[0] = 0;
	assert_int_equal(f->ops->derivative(f->inst, 0.0, y, &c, &r, dydt,
					    &err),
			 NT_ESINGULAR);
	expect_singular_msg(err.msg);
	assert_true(all_finite(dydt, f->dim));
	unload(f);
}

/* ---- (e): check() and re-referencing --------------------------------- */

static void set_amplitudes(const fixture *f, double *y, double a1, double a2)
{
	y[state_index(f, "A1")] = a1;
	y[state_index(f, "A2")] = a2;
}

static int check_with(const fixture *f, double *y, double a1, double a2)
{
	nt_err err = { { 0 } };
	set_amplitudes(f, y, a1, a2);
	return f->ops->check(f->inst, 0.0, y, &err);
}

static void test_check_reenter(void **state)
{
	(void)state;
	for (int p = 0; p < 2; p++) {
		fixture *f = load(transformed[p]);
		nt_canonical c, c2;
		double y[16], y2[16];
		nt_err err = { { 0 } };
		test_state(N_FIXED + 1, &c);
		enter_ok(f, &c, y, 0);
		assert_int_equal(f->ops->check(f->inst, 0.0, y, &err), NT_OK);
		/* relative to |q|: 0.12 / |(0.12, 1)| > 0.1; 0.05 is not */
		assert_int_equal(check_with(f, y, 0.12, 1.0), NT_OK);
		assert_int_equal(check_with(f, y, 0.05, 1.0), NT_REENTER);
		assert_int_equal(check_with(f, y, 0.7, -0.05), NT_REENTER);
		assert_int_equal(check_with(f, y, 0.01, 0.07), NT_OK);
		assert_int_equal(check_with(f, y, 0.0, 0.5), NT_REENTER);
		/* what the core does then: through canonical, enter again */
		check_with(f, y, 0.05, 1.0);
		canon(f, y, &c);
		int before = f->ctx.nlog;
		enter_ok(f, &c, y2, 0);
		assert_true(f->ctx.nlog > before);
		assert_non_null(strstr(f->ctx.last, "re-referenced"));
		assert_int_equal(f->ops->check(f->inst, 0.0, y2, &err), NT_OK);
		canon(f, y2, &c2);
		EXPECT_REL(c2.q, c.q, 4, 1e-12, "q after re-reference", 0);
		EXPECT_REL(c2.omega, c.omega, 3, 1e-12,
			   "omega after re-reference", 0);
		unload(f);
	}
}

static void test_threshold_param(void **state)
{
	(void)state;
	for (int p = 0; p < 2; p++) {
		nt_err err;
		int rc;
		fixture *f = load_cfg(transformed[p], "amplitude_threshold",
				      "0.3", &rc, &err);
		assert_non_null(f);
		nt_canonical c;
		double y[16];
		test_state(N_FIXED, &c);
		enter_ok(f, &c, y, 0);
		assert_int_equal(check_with(f, y, 0.25, 1.0), NT_REENTER);
		assert_int_equal(check_with(f, y, 0.35, 1.0), NT_OK);
		unload(f);
		assert_null(load_cfg(transformed[p], "amplitude_threshold",
				     "0.8", &rc, &err));
		assert_int_equal(rc, NT_EINVAL);
		assert_true(strlen(err.msg) > 0);
	}
}

/* enter() guards the host pointer; tests may leave it NULL. */
static void test_null_host(void **state)
{
	(void)state;
	for (int p = 0; p < 2; p++) {
		fixture *f = load(transformed[p]);
		nt_canonical c;
		double y[16];
		f->inst->host = NULL;
		test_state(SPECIAL(2), &c); /* 180 deg about y: re-references */
		enter_ok(f, &c, y, 0);
		assert_int_equal(f->ctx.nlog, 0);
		unload(f);
	}
}

/* ---- (f): short runs through the whole ABI --------------------------- */

/* A miniature core: spherical gravity and a constant body moment. */
static void core_rates(const fixture *f, const nt_canonical *c,
		       nt_canonical_rates *r)
{
	const double m[3] = { 1.0, 20.0, -10.0 };
	double h[3], wh[3], pn = nt_norm3(c->P);
	memcpy(r->P, c->V, sizeof r->P);
	for (int i = 0; i < 3; i++)
		r->V[i] = -f->planet.gm * c->P[i] / (pn * pn * pn);
	nt_mat_vec(f->veh.inertia, c->omega, h);
	nt_cross3(c->omega, h, wh);
	for (int i = 0; i < 3; i++)
		r->H[i] = m[i] - wh[i];
	nt_mat_vec(f->veh.inertia_inv, r->H, r->omega);
	nt_quat_Q_mul(c->q, c->omega, r->q);
	for (int i = 0; i < 4; i++)
		r->q[i] /= 2;
}

static void rhs(const fixture *f, const double *y, double *dydt)
{
	nt_canonical c;
	nt_canonical_rates r;
	nt_err err = { { 0 } };
	canon(f, y, &c);
	core_rates(f, &c, &r);
	int rc = f->ops->derivative(f->inst, 0.0, y, &c, &r, dydt, &err);
	if (rc != NT_OK)
		fail_msg("%s: derivative: %d %s", f->desc->name, rc, err.msg);
}

/* RK4 from c0 for n steps of h, re-entering when check() asks; returns the
 * number of re-entries and the final canonical state in c. */
static int run(fixture *f, const nt_canonical *c0, double h, int n,
	       nt_canonical *c)
{
	double y[16], k[4][16], yt[16];
	const double a[3] = { 0.5, 0.5, 1.0 };
	int reentries = 0;
	enter_ok(f, c0, y, 0);
	for (int s = 0; s < n; s++) {
		rhs(f, y, k[0]);
		for (int j = 1; j < 4; j++) {
			for (size_t i = 0; i < f->dim; i++)
				yt[i] = y[i] + a[j - 1] * h * k[j - 1][i];
			rhs(f, yt, k[j]);
		}
		for (size_t i = 0; i < f->dim; i++)
			y[i] += h / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] +
					 k[3][i]);
		nt_err err = { { 0 } };
		int rc = f->ops->check ? f->ops->check(f->inst, 0.0, y, &err) :
					 NT_OK;
		if (rc == NT_REENTER) {
			nt_canonical cc;
			canon(f, y, &cc);
			enter_ok(f, &cc, y, s);
			reentries++;
		} else if (rc != NT_OK) {
			fail_msg("%s: check: %d %s", f->desc->name, rc, err.msg);
		}
	}
	canon(f, y, c);
	return reentries;
}

static void expect_same_motion(const fixture *f, const nt_canonical *c,
			       const nt_canonical *ref, double tol)
{
	double t[3][3], tr[3][3];
	nt_quat_to_matrix(c->q, t);
	nt_quat_to_matrix(ref->q, tr);
	EXPECT_REL(&t[0][0], &tr[0][0], 9, tol, "attitude", 0);
	EXPECT_REL(c->omega, ref->omega, 3, tol, "omega", 0);
	EXPECT_REL(c->P, ref->P, 3, tol, "P", 0);
	EXPECT_REL(c->V, ref->V, 3, tol, "V", 0);
}

static void test_integration_agrees(void **state)
{
	(void)state;
	struct {
		int k;		   /* test_state index */
		double omega[3];   /* rad/s */
		const char *thr;   /* amplitude_threshold */
		double h;	   /* s */
		int min_reentries; /* at least this many */
	} cases[] = {
		/* vertical dive over longitude 0 at the thesis' rates */
		{ SPECIAL(2), { 20, 0.005, -0.003 }, "0.1", 5e-4, 0 },
		/* tumbling, with a threshold that forces re-referencing */
		{ N_FIXED + 4, { 3, 1.5, -1 }, "0.6", 1e-3, 2 },
		{ N_FIXED + 5, { 3, 1.5, -1 }, "0.1", 1e-3, 0 },
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		nt_canonical c0, ref, c;
		test_state(cases[i].k, &c0);
		memcpy(c0.omega, cases[i].omega, sizeof c0.omega);
		fixture *q = load("quaternion");
		run(q, &c0, cases[i].h, 2000, &ref);
		unload(q);
		for (int p = 0; p < 2; p++) {
			nt_err err;
			int rc;
			fixture *f = load_cfg(transformed[p],
					      "amplitude_threshold",
					      cases[i].thr, &rc, &err);
			assert_non_null(f);
			int n = run(f, &c0, cases[i].h, 2000, &c);
			if (n < cases[i].min_reentries)
				fail_msg("%s: case %zu: %d re-entries",
					 f->desc->name, i, n);
			expect_same_motion(f, &c, &ref, 1e-8);
			unload(f);
		}
	}
}

int main(int argc, char **argv)
{
	n_paths = argc - 1;
	paths = argv + 1;
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_descriptors),
		cmocka_unit_test(test_round_trip),
		cmocka_unit_test(test_amplitudes_after_enter),
		cmocka_unit_test(test_derivative_pushforward),
		cmocka_unit_test(test_kept_is_the_same),
		cmocka_unit_test(test_state_is_canonical),
		cmocka_unit_test(test_rates_read),
		cmocka_unit_test(test_ah_singular),
		cmocka_unit_test(test_check_reenter),
		cmocka_unit_test(test_threshold_param),
		cmocka_unit_test(test_null_host),
		cmocka_unit_test(test_integration_agrees),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
