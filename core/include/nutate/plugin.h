/* nutate/plugin.h - the plugin ABI: the only header a plugin needs
 * (together with the header-only helpers in nutate/rotation.h).
 *
 * A plugin file (.so) exports exactly one function, nt_plugin_query(),
 * returning read-only descriptors by index and NULL past the end.  The host
 * checks each descriptor's ABI version, struct size and kind before it calls
 * any other plugin code, validates the INI section against the declared
 * parameters, and only then calls create().
 *
 * Rules (see docs/plugin-guide.md):
 *  - Units: every number crossing this ABI is SI (m, kg, s, rad, K, Pa, N).
 *  - Status: 0 ok, positive recoverable (the core retries with a smaller
 *    step), negative fatal.  On failure fill err->msg; never print, abort or
 *    exit.
 *  - Ownership: an instance is the plugin's own struct whose first member is
 *    nt_instance; only the plugin's destroy() frees it.  No global mutable
 *    state: several instances may run in several threads at once.
 *  - Evaluation functions (eval, to_canonical, derivative) take a const
 *    instance and have no side effects.
 *  - Tables are append-only within a major version: a minor bump may add
 *    members at the end of a struct (hosts check struct_size); removing or
 *    changing a member bumps NT_ABI_MAJOR.  (ABI 1.2's `kind` of the ops
 *    tables takes what was padding after struct_size on LP64 targets, so
 *    every other member stays where it was.)
 *  - C++ plugins include this header as it is: it declares everything
 *    extern "C".
 */
#ifndef NUTATE_PLUGIN_H
#define NUTATE_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define NT_ABI_MAJOR 1
#define NT_ABI_MINOR 11 /* 1.1: the splitting operations of nt_formulation_ops,
			* nt_atmosphere_ops.flags.
			* 1.2: the `kind` tag of every ops table (the host
			* checks it), nt_host.get_*_at for repeatable keys
			* (whose values the host now validates),
			* nt_plugin_desc.flags.
			* 1.3: nt_host.read_file.
			* 1.4: NT_P_PLUGIN parameters and nt_host.get_plugin:
			* a plugin built on another (composition).
			* 1.5: nt_aero_ops.flags (NT_AERO_NO_ANGLES).
			* 1.6: the mass kind (nt_mass_ops), nt_vehicle.cm,
			* nt_canonical_rates.moment, the formulation's
			* enter_body and to_canonical_body, and
			* nt_free_env.body: bodies whose mass properties
			* vary.
			* 1.7: the formulation's to_canonical_keep and
			* derivative_kept: what one evaluation computes of
			* the state once, not twice.
			* 1.8: the formulation's state_is_canonical: a
			* state that is the canonical one, read as it.
			* 1.9: the formulation's rates_read: the rates its
			* derivative reads, the others left uncomputed.
			* 1.10: the formulation's state_layout: the
			* canonical numbers its state holds as they are.
			* 1.11: nt_host.refuse_key: the key whose value
			* create() refuses, named where it was written. */
#define NT_PLUGIN_ENTRY "nt_plugin_query"
#define NT_EXPORT __attribute__((visibility("default")))

typedef enum nt_kind {
	NT_KIND_FORMULATION = 1,
	NT_KIND_ATMOSPHERE = 2,
	NT_KIND_AERO = 3,
	NT_KIND_POLICY = 4,
	NT_KIND_MASS = 5, /* ABI 1.6 */
} nt_kind;

/* Status codes.  Positive: recoverable, negative: fatal. */
enum {
	NT_OK = 0,
	NT_RETRY = 1,      /* e.g. a table queried out of range in a trial step */
	NT_REENTER = 2,    /* formulation check(): re-enter me from canonical */
	NT_EINVAL = -1,    /* bad parameter or argument */
	NT_ENOMEM = -2,
	NT_ERANGE = -3,    /* a value outside the model's domain */
	NT_EFAIL = -4,     /* anything else */
	NT_ESINGULAR = -5, /* a formulation cannot represent this state */
};

/* Caller-owned message buffer, filled by the callee on failure. */
typedef struct nt_err {
	char msg[512];
} nt_err;

/* ---- declared parameters -------------------------------------------- */

typedef enum nt_ptype {
	NT_P_REAL = 1,   /* one number with a unit of the dimension of `unit` */
	NT_P_VECTOR = 2, /* `count` numbers followed by one unit */
	NT_P_INT = 3,
	NT_P_BOOL = 4,   /* true|false|yes|no|on|off|1|0 */
	NT_P_ENUM = 5,   /* one of `choices` */
	NT_P_STRING = 6, /* free text, parsed by the plugin (host->parse_quantity helps) */
	/* ABI 1.4: another plugin this one is built on, of the kind in
	 * `count` (NT_KIND_*): its name (or a path to its .so file).  Its own
	 * parameters are the section [SECTION.KEY] of the config (e.g.
	 * [atmosphere.base] for the key `base` of [atmosphere]), validated
	 * against its table.  The host creates it before this plugin,
	 * destroys it after, and hands it over with get_plugin. */
	NT_P_PLUGIN = 7,
} nt_ptype;

enum {
	NT_P_REQUIRED = 1u << 0,
	NT_P_REPEATABLE = 1u << 1,   /* the key may appear several times */
	NT_P_MIN_EXCLUSIVE = 1u << 2,
	NT_P_MAX_EXCLUSIVE = 1u << 3,
	NT_P_RANGE = 1u << 4,        /* min and max below apply */
};

/* One declared key; a table ends with an entry whose key is NULL.
 * REAL and VECTOR values reach the plugin in SI; `unit` names the unit used
 * to show them (its dimension is the one a value must have; "" or NULL is
 * dimensionless), and min/max are in SI. */
typedef struct nt_param {
	const char *key;
	nt_ptype type;
	const char *unit;
	const char *default_value; /* as written in an INI file; NULL: none */
	uint32_t flags;
	uint32_t count;            /* NT_P_VECTOR: number of components */
	double min, max;           /* with NT_P_RANGE */
	const char *const *choices; /* NT_P_ENUM: NULL-terminated */
	const char *doc;
} nt_param;

/* ---- data the host shares ---------------------------------------------- */

/* The body's mass properties ([vehicle], or a [mass] plugin's at one
 * instant: see nt_mass_ops) and its size. */
typedef struct nt_vehicle {
	double mass;            /* kg */
	double length, diameter; /* m */
	double inertia[3][3];   /* kg m^2 about the centre of mass, body axes */
	double inertia_inv[3][3];
	/* ABI 1.6: the centre of mass, body axes (m), from the point the
	 * aero plugin's moments are taken about ([vehicle]'s centre of
	 * mass: 0 for a constant body). */
	double cm[3];
} nt_vehicle;

/* The planet ([planet] in the config).  Inertial axes coincide with the
 * planet-fixed axes at t = 0 and z is the spin axis. */
typedef struct nt_planet {
	double radius;        /* m: sphere radius, or the ellipsoid's semi-major axis */
	double gm;            /* m^3/s^2 */
	double flattening;    /* 0 for a sphere */
	double j2;            /* 0: 1/r^2 gravity */
	double rotation_rate; /* rad/s about z; 0: not rotating */
} nt_planet;

/* The canonical state every formulation maps to and from.  Geocentric
 * inertial frame, SI.  q = (q1, q2, q3, q4) with q4 the scalar part, not
 * necessarily of unit norm; the body attitude is that of q/|q|.  omega are
 * the body rates relative to the inertial frame, in body axes. */
typedef struct nt_canonical {
	double P[3], V[3], q[4], omega[3];
} nt_canonical;

/* Time derivatives of the canonical state, computed by the core from the
 * forces and moments it assembled: P' = V, V' = g + T^T F/m,
 * H' = M - omega x H (body axes, H = I omega; M the moment member below),
 * omega' = I^-1 (H' - I' omega) (I' = 0 for a constant body),
 * q' = Q(q) omega / 2. */
typedef struct nt_canonical_rates {
	double P[3], V[3], q[4], omega[3], H[3];
	/* ABI 1.6 (host->abi_minor >= 6): the moment M on the body about
	 * the centre of mass, body axes (N m), so that H' + omega x H needs
	 * no inertia.  With a varying inertia I(t), M holds the angular
	 * momentum the mass lost takes away, (1 - spin_kept) I' omega
	 * (nt_mass_eval), beside the aerodynamic moment: H' = M - omega x H
	 * still, and omega' = I^-1 (H' - I' omega). */
	double moment[3];
} nt_canonical_rates;

/* ---- guards: discontinuities and switching conditions ------------------ */

/* Quantities the core can locate crossings of.  Append-only. */
typedef enum nt_quantity {
	NT_Q_TIME = 1,             /* s */
	NT_Q_ALTITUDE = 2,         /* m above the planet's surface */
	NT_Q_SPEED = 3,            /* m/s, inertial */
	NT_Q_DYNAMIC_PRESSURE = 4, /* Pa, air-relative */
	NT_Q_MACH = 5,             /* needs an atmosphere giving a speed of sound */
	NT_Q_HEAT_LOAD = 6,        /* J/m^2 (ABI 1.6), needs [vehicle] nose_radius */
} nt_quantity;

/* A guard g = quantity - threshold.  The core locates every sign change of
 * every guard to the event tolerance, never lets a step straddle one, and
 * keeps for each guard a side (+1: quantity >= threshold, -1: below) that it
 * flips exactly at the located crossing.  Plugins decide their regime from
 * that side, never from the raw quantity, so that all stages of a step see
 * the same regime. */
typedef struct nt_guard {
	nt_quantity quantity;
	double threshold; /* SI */
	const char *name; /* event name in the summary, e.g. "turbulence" */
} nt_guard;

/* ---- host services -------------------------------------------------------- */

typedef struct nt_config nt_config; /* opaque: one validated INI section */
typedef struct nt_host nt_host;

enum { NT_LOG_ERROR = 0, NT_LOG_WARN = 1, NT_LOG_INFO = 2, NT_LOG_DEBUG = 3 };

struct nt_host {
	uint32_t struct_size;
	uint32_t abi_minor;
	void *ctx; /* the host's own; plugins never touch it */
	const nt_vehicle *vehicle;
	const nt_planet *planet;
	/* Validated values of a section; defaults already applied.  Return 0,
	 * or NT_EINVAL when the key is not declared, has the wrong type, is
	 * repeatable (read those with count and get_*_at) or is optional
	 * without a default and not given (count() says whether it is). */
	int (*get_real)(const nt_config *c, const char *key, double *out);
	int (*get_vector)(const nt_config *c, const char *key, double *out,
			  size_t n);
	int (*get_int)(const nt_config *c, const char *key, long *out);
	int (*get_bool)(const nt_config *c, const char *key, int *out);
	/* ENUM and STRING values; NULL when absent.  Valid while cfg is. */
	const char *(*get_string)(const nt_config *c, const char *key);
	/* How many times the section writes the key (a default is not
	 * counted: 0 or 1 for a key that is not repeatable), and the i-th
	 * text of a repeatable key. */
	size_t (*count)(const nt_config *c, const char *key);
	const char *(*get_string_at)(const nt_config *c, const char *key,
				     size_t i);
	/* Section name, e.g. "formulation.fast", and where it was read. */
	const char *(*section)(const nt_config *c);
	/* Parse "12 ft/s" or "1/16 s" at text: the number(s) then a unit whose
	 * dimension must match `unit`; writes the SI value and sets *rest past
	 * what was read (may be NULL).  0 or NT_EINVAL with err filled. */
	int (*parse_quantity)(const nt_host *h, const char *text,
			      const char *unit, double *si, const char **rest,
			      nt_err *err);
	void (*log)(const nt_host *h, int level, const char *plugin,
		    const char *fmt, ...) __attribute__((format(printf, 4, 5)));
	/* ---- ABI 1.2 (host->abi_minor >= 2): the i-th value of a repeatable
	 * key, validated against its declared type, unit and range like a
	 * single key's (the getters above return NT_EINVAL on a repeatable
	 * key).  0, or NT_EINVAL when the key is not declared repeatable of
	 * that type or i >= count. ---- */
	int (*get_real_at)(const nt_config *c, const char *key, size_t i,
			   double *out);
	int (*get_vector_at)(const nt_config *c, const char *key, size_t i,
			     double *out, size_t n);
	int (*get_int_at)(const nt_config *c, const char *key, size_t i,
			  long *out);
	int (*get_bool_at)(const nt_config *c, const char *key, size_t i,
			   int *out);
	/* ---- ABI 1.3 (NT_HOST_HAS_READ_FILE): the whole regular file at
	 * path (a relative path is the config file's neighbour; the current
	 * directory's for a config made from text), read on the
	 * first call for that path in the host's context and kept for its
	 * life, so that the instances created for many flights (a campaign
	 * re-creates a plugin whose parameters it disperses) read it once.
	 * NUL-terminated after *len bytes, which may hold NULs; the host's:
	 * read-only, valid until the context is freed.  At most limit bytes.
	 * NULL with "PATH: why" in err.  A file changed on disk after the
	 * first read is not seen again by the same context. ---- */
	const char *(*read_file)(const nt_host *h, const char *path,
				 size_t limit, size_t *len, nt_err *err);
	/* ---- ABI 1.4 (NT_HOST_HAS_GET_PLUGIN): the instance of the
	 * NT_P_PLUGIN key `key` of section c, created by the host from its
	 * section before create() was called; call its ops through
	 * instance->desc->ops (of the declared kind).  It is the host's:
	 * valid as long as the caller's instance, never destroyed by it.
	 * NULL when key is not an NT_P_PLUGIN key of c. ---- */
	const struct nt_instance *(*get_plugin)(const nt_config *c,
						const char *key);
	/* ---- ABI 1.11 (NT_HOST_HAS_REFUSE_KEY): create() refuses the value
	 * of its key `key` of section c (occurrence i of a repeatable key, 0
	 * for any other), which passed the host's checks of type, unit and
	 * range.  Call it before create() returns the failure: the host then
	 * names that value's place in the message, as it names a value it
	 * refuses itself (file:line: [section] key = value, or the -s that
	 * set it), instead of the section's plugin key.  The last call
	 * before create() returns counts; the host forgets it once create()
	 * returned.  0, or NT_EINVAL when key is not one of c's declared
	 * keys or i is not one of its occurrences. ---- */
	int (*refuse_key)(const nt_config *c, const char *key, size_t i);
};

/* Whether host offers refuse_key (ABI 1.11). */
#define NT_HOST_HAS_REFUSE_KEY(host)                                           \
	((host)->abi_minor >= 11 &&                                            \
	 (host)->struct_size >= offsetof(nt_host, refuse_key) +                \
					sizeof((host)->refuse_key))

/* host->refuse_key(c, key, i) where host offers it; NT_EINVAL (and the
 * section's plugin key named, as before 1.11) where it does not. */
#define NT_REFUSE_KEY(host, c, key, i)                                         \
	(NT_HOST_HAS_REFUSE_KEY(host) ? (host)->refuse_key((c), (key), (i))   \
				      : NT_EINVAL)

/* Whether host offers get_plugin (ABI 1.4). */
#define NT_HOST_HAS_GET_PLUGIN(host)                                           \
	((host)->abi_minor >= 4 &&                                             \
	 (host)->struct_size >= offsetof(nt_host, get_plugin) +                \
					sizeof((host)->get_plugin))

/* Whether host offers read_file (ABI 1.3). */
#define NT_HOST_HAS_READ_FILE(host)                                            \
	((host)->abi_minor >= 3 &&                                             \
	 (host)->struct_size >= offsetof(nt_host, read_file) +                 \
					sizeof((host)->read_file))

/* Whether host offers the 1.2 getters of repeatable keys. */
#define NT_HOST_HAS_AT(host)                                                   \
	((host)->abi_minor >= 2 &&                                             \
	 (host)->struct_size >= offsetof(nt_host, get_bool_at) +               \
					sizeof((host)->get_bool_at))

/* ---- instances and descriptors ------------------------------------------ */

struct nt_plugin_desc;

/* Embed first in the plugin's own instance struct.  The host fills it
 * after create() succeeds. */
typedef struct nt_instance {
	const struct nt_plugin_desc *desc;
	const nt_host *host;
} nt_instance;

/* ---- ABI 1.1: what the splitting integrators hand a formulation ---------- */

/* The core's services to a formulation's free_flow(): the gravity of the
 * planet ([planet]: 1/r^2 or J2), so that the free flow can carry the
 * translational motion under gravity. */
typedef struct nt_free_env {
	uint32_t struct_size;
	const void *ctx; /* the core's own */
	/* Gravitational acceleration (m/s^2) at inertial position P (m). */
	void (*gravity)(const struct nt_free_env *env, const double P[3],
			double g[3]);
	/* ABI 1.6 (NT_FREE_ENV_HAS_BODY): the mass properties to hold over
	 * this flow, those of its middle, when they vary (a [mass] plugin);
	 * NULL for a constant body, whose are the vehicle's. */
	const nt_vehicle *body;
} nt_free_env;

/* Whether env carries the body of the flow (ABI 1.6); NULL there means a
 * constant body too. */
#define NT_FREE_ENV_BODY(env)                                                  \
	((env)->struct_size >= offsetof(nt_free_env, body) +                   \
				       sizeof((env)->body)                     \
		 ? (env)->body                                                 \
		 : NULL)

/* The perturbation a kick applies: the aerodynamic loads, which are what
 * the canonical rates hold beyond the free motion (gravity, P' = V,
 * -omega x H and q' = Q(q) omega / 2 belong to the free flow).  Filled by
 * the core from one force assembly and frozen for the kick, both in
 * inertial axes (during a kick the attitude does not change, so a
 * formulation that keeps body-axis quantities turns them with its own
 * attitude; between kicks a moment held fixed in inertial axes is the
 * better guess for a spinning body). */
typedef struct nt_perturbation {
	double accel[3];  /* F / m, inertial axes, m/s^2 */
	double moment[3]; /* M about the centre of mass, inertial axes, N m */
} nt_perturbation;

/* ABI 1.10: the canonical numbers a formulation's state holds as they
 * are, by their offset in y, -1 for one it does not hold as such (the
 * numbers to_canonical would copy, bit for bit).  Where a step's end is
 * only checked (the divergence limits, the guards: they read P, V, q and
 * a bound on the body rates), the core then reads them in y instead of
 * mapping the whole state; it maps it when something reads more (a row,
 * a switch, the next step's first evaluation).  H is the angular
 * momentum about the centre of mass in inertial axes, T(q/|q|)^T I omega
 * with the vehicle's inertia I, so that |omega| <= |I^-1| |H|.
 * plain_kick: kick() adds tau p->accel to V and tau p->moment to H and
 * changes nothing else (V and H held): the core then kicks the state
 * itself, without the call (kick must still be given, and give the same
 * numbers bit for bit).  omega_of_H: to_canonical's omega is what
 * nt_omega_of_momentum(q, H, the vehicle's inertia_inv, T, omega) of
 * rotation.h writes into omega (P, V, q and H held, the plugin's inertia
 * the vehicle's): for a body
 * that does not vary the core then maps the state to canonical itself,
 * without the call (to_canonical must still be given).  A formulation
 * that holds a number otherwise (the attitude as amplitudes and phases,
 * H in body axes) says -1.  The core holds these promises to the
 * formulation's own calls when it enters it (not on a re-entry the
 * formulation asked for), not at every step: a broken one stops the
 * run there. */
typedef struct nt_state_layout {
	int P, V, q, H; /* offsets in y, or -1 */
	int plain_kick; /* nonzero: the kick is V += tau accel, H += tau M */
	int omega_of_H; /* nonzero: omega as nt_omega_of_momentum gives it */
} nt_state_layout;

/* Every ops table starts with struct_size and, from ABI 1.2, kind: the
 * NT_KIND_* of the descriptor that carries it.  The host refuses a 1.2
 * plugin whose descriptor points at a table of another kind (e.g. an aero
 * descriptor with the atmosphere's table: both start with eval). */

/* Formulation: the equations of motion in some choice of state variables. */
typedef struct nt_formulation_ops {
	uint32_t struct_size;
	uint32_t kind; /* ABI 1.2: NT_KIND_FORMULATION */
	size_t (*dimension)(const nt_instance *self);
	/* Map the canonical state into this formulation's state y.  Called when
	 * the run starts in this formulation, when a policy switches to it, and
	 * after check() asked for it.  The one place a formulation may change
	 * its instance (e.g. choose an auxiliary reference frame). */
	int (*enter)(nt_instance *self, double t, const nt_canonical *c,
		     double *y, nt_err *err);
	int (*to_canonical)(const nt_instance *self, const double *y,
			    nt_canonical *c, nt_err *err);
	/* dy/dt from y, its canonical image c and the canonical rates r. */
	int (*derivative)(const nt_instance *self, double t, const double *y,
			  const nt_canonical *c, const nt_canonical_rates *r,
			  double *dydt, nt_err *err);
	/* Optional, after each accepted step: NT_OK, NT_REENTER (the core passes
	 * the state through canonical and calls enter() again, e.g. to
	 * re-reference the attitude), or negative when the state cannot be
	 * represented (message says why). */
	int (*check)(const nt_instance *self, double t, const double *y,
		     nt_err *err);
	/* Optional: name of state component i ("A1", "P2", ...), which the
	 * core's messages use (a non-finite derivative names its number). */
	const char *(*state_name)(const nt_instance *self, size_t i);
	/* ---- ABI 1.1, optional (both or neither): the splitting integrators
	 * (strang, yoshida) need them; the other integrators never call them.
	 * The core reads them only when struct_size covers them. ---- */
	/* The flow over h (h may be negative) of the unperturbed motion from
	 * (t, y) into y_out (y_out != y): the torque-free rotation, exactly or
	 * to rounding, and the translation under env's gravity. */
	int (*free_flow)(const nt_instance *self, double t, double h,
			 const double *y, double *y_out, const nt_free_env *env,
			 nt_err *err);
	/* The kick of duration tau (may be negative) from y into y_out (y_out
	 * may be y): the perturbation p held fixed, with P and the attitude
	 * unchanged (V += tau p->accel, angular momentum += tau p->moment),
	 * plus whatever part of its own equations the formulation leaves out
	 * of free_flow. */
	int (*kick)(const nt_instance *self, double t, const double *y,
		    const nt_perturbation *p, double tau, double *y_out,
		    nt_err *err);
	/* ---- ABI 1.6, optional: a body whose mass properties vary (a [mass]
	 * plugin other than `constant`).  enter and to_canonical with the
	 * body's properties at that instant (inertia, inverse, centre of
	 * mass), for a formulation whose map between its state and the
	 * body rates reads the inertia (H = I omega).  The core calls them
	 * instead of enter and to_canonical when the body varies; a
	 * formulation that has neither flies a varying body only with
	 * NT_FORMULATION_NO_INERTIA.  derivative() is called as always:
	 * r->moment and r->H need no inertia. ---- */
	uint32_t flags;
	int (*enter_body)(nt_instance *self, double t, const nt_canonical *c,
			  const nt_vehicle *body, double *y, nt_err *err);
	int (*to_canonical_body)(const nt_instance *self, const double *y,
				 const nt_vehicle *body, nt_canonical *c,
				 nt_err *err);
	/* ---- ABI 1.7, optional (both or neither): one evaluation of the
	 * equations in two calls that share what both compute of y (the
	 * sines and cosines of phases, say).  to_canonical_keep does what
	 * to_canonical does (to_canonical_body when body is not NULL) and
	 * writes into keep whatever of y derivative would compute again, at
	 * most NT_FORMULATION_KEEP_MAX numbers; in the same evaluation the
	 * core then calls derivative_kept with that keep instead of
	 * derivative.  The results must be derivative's, and the canonical
	 * state to_canonical's, bit for bit.  A step's end may be mapped by
	 * to_canonical_keep too, its c and keep then serving the next step's
	 * first evaluation at that state; elsewhere (a guard inside a step, a
	 * row) the core calls to_canonical as before.  keep is the core's
	 * memory: the instance stays unchanged. ---- */
	int (*to_canonical_keep)(const nt_instance *self, const double *y,
				 const nt_vehicle *body, nt_canonical *c,
				 double *keep, nt_err *err);
	int (*derivative_kept)(const nt_instance *self, double t,
			       const double *y, const nt_canonical *c,
			       const nt_canonical_rates *r, const double *keep,
			       double *dydt, nt_err *err);
	/* ---- ABI 1.8, optional: nonzero when this instance's state is the
	 * canonical state itself, its NT_CANONICAL_DIM numbers laid out as
	 * nt_canonical (P V q omega) and its derivative the first as many of
	 * nt_canonical_rates (P' V' q' omega').  In an evaluation the core
	 * then reads y as the canonical state and writes the rates it
	 * computed as dy/dt, without calling to_canonical or derivative;
	 * those must still be given, and give the same numbers bit for bit
	 * (the core calls them elsewhere).  Asked when the formulation is
	 * entered. ---- */
	int (*state_is_canonical)(const nt_instance *self);
	/* ---- ABI 1.9, optional: which of the rates that need more than
	 * the loads derivative and derivative_kept read of r, as NT_RATE_*
	 * bits; r->P, r->V and r->moment are always given.  The core
	 * computes only those (H' = M - omega x I omega, omega' = I^-1 H',
	 * q' = Q(q) omega / 2 are about 100 instructions an evaluation) and
	 * sets the others to NaN, so that a derivative that reads one it
	 * did not name turns non-finite and stops the run.  Asked when the
	 * formulation is entered.  NULL: all of them. ---- */
	unsigned (*rates_read)(const nt_instance *self);
	/* ---- ABI 1.10, optional: where this instance's state holds
	 * canonical numbers as they are (nt_state_layout).  The core sets
	 * every offset to -1 and the flags to 0 before asking, so the
	 * function sets what it holds; asked when the formulation is
	 * entered. ---- */
	void (*state_layout)(const nt_instance *self, nt_state_layout *layout);
} nt_formulation_ops;

/* Fill *layout for a formulation instance: its state_layout (1.10), or
 * nothing held as such for a table without one. */
static inline void nt_formulation_layout(const nt_formulation_ops *ops,
					 const nt_instance *inst,
					 nt_state_layout *layout)
{
	layout->P = layout->V = layout->q = layout->H = -1;
	layout->plain_kick = layout->omega_of_H = 0;
	if (ops->struct_size >= offsetof(nt_formulation_ops, state_layout) +
					sizeof(ops->state_layout) &&
	    ops->state_layout)
		ops->state_layout(inst, layout);
}

/* The rates of nt_canonical_rates a formulation's derivative may read
 * beyond P', V' and the moment (rates_read, ABI 1.9). */
#define NT_RATE_H (1u << 0)     /* r->H */
#define NT_RATE_OMEGA (1u << 1) /* r->omega */
#define NT_RATE_Q (1u << 2)     /* r->q */
#define NT_RATES_ALL (NT_RATE_H | NT_RATE_OMEGA | NT_RATE_Q)

/* The numbers of nt_canonical, which lead nt_canonical_rates in the same
 * order. */
#define NT_CANONICAL_DIM 13

/* How many numbers an evaluation keeps between to_canonical_keep and
 * derivative_kept. */
#define NT_FORMULATION_KEEP_MAX 16

/* Whether a formulation's table has the 1.7 pair. */
#define NT_FORMULATION_HAS_KEEP(ops)                                           \
	((ops)->struct_size >= offsetof(nt_formulation_ops, derivative_kept) + \
				       sizeof((ops)->derivative_kept) &&       \
	 (ops)->to_canonical_keep && (ops)->derivative_kept)

/* Whether a formulation instance's state is the canonical one (1.8). */
#define NT_FORMULATION_STATE_IS_CANONICAL(ops, inst)                           \
	((ops)->struct_size >=                                                 \
		 offsetof(nt_formulation_ops, state_is_canonical) +            \
			 sizeof((ops)->state_is_canonical) &&                  \
	 (ops)->state_is_canonical && (ops)->state_is_canonical(inst))

/* The rates a formulation instance's derivative reads (1.9): NT_RATE_*
 * bits, all of them for a table without rates_read. */
#define NT_FORMULATION_RATES_READ(ops, inst)                                   \
	((ops)->struct_size >= offsetof(nt_formulation_ops, rates_read) +      \
				       sizeof((ops)->rates_read) &&            \
			 (ops)->rates_read                                     \
		 ? (ops)->rates_read(inst) & NT_RATES_ALL                      \
		 : NT_RATES_ALL)

/* flags: enter, to_canonical and derivative never read the inertia
 * (the state holds the body rates): the formulation flies a varying body
 * with the ops of ABI 1.0. */
#define NT_FORMULATION_NO_INERTIA (1u << 0)

/* Whether a formulation's table can fly a body whose mass properties
 * vary: enter_body and to_canonical_body, or the promise. */
#define NT_FORMULATION_HAS_BODY(ops)                                           \
	((ops)->struct_size >= offsetof(nt_formulation_ops, to_canonical_body) \
				       + sizeof((ops)->to_canonical_body) &&   \
	 (ops)->enter_body && (ops)->to_canonical_body)
#define NT_FORMULATION_FLAGS(ops)                                              \
	((ops)->struct_size >= offsetof(nt_formulation_ops, flags) +           \
				       sizeof((ops)->flags)                    \
		 ? (ops)->flags                                                \
		 : 0u)

/* The size of a 1.0 formulation ops table: what every formulation has. */
#define NT_FORMULATION_OPS_SIZE_1_0 offsetof(nt_formulation_ops, free_flow)

/* Whether ops (a formulation's table) has the 1.1 splitting operations. */
#define NT_FORMULATION_HAS_SPLIT(ops)                                          \
	((ops)->struct_size >=                                                 \
		 offsetof(nt_formulation_ops, kick) + sizeof((ops)->kick) &&   \
	 (ops)->free_flow && (ops)->kick)

typedef struct nt_atmo_query {
	double t;
	double altitude;          /* m */
	double latitude, longitude; /* rad */
	double position[3];       /* m, geocentric inertial */
	const int *side;          /* one per guard this plugin declared */
} nt_atmo_query;

/* The four numbers before the wind are never below 0: a negative one
 * ends the run, as a non-finite number does. */
typedef struct nt_atmosphere {
	double temperature;    /* K; 0 when the model has none */
	double pressure;       /* Pa; 0 when the model has none */
	double density;        /* kg/m^3; 0 is a vacuum */
	double speed_of_sound; /* m/s; 0 when the model has none */
	/* Wind relative to the planet's surface, in local north, east, down
	 * components (m/s); zero when still.  The core turns it into the
	 * inertial frame and adds the planet's rotation. */
	double wind_ned[3];
} nt_atmosphere;

typedef struct nt_atmosphere_ops {
	uint32_t struct_size;
	uint32_t kind; /* ABI 1.2: NT_KIND_ATMOSPHERE */
	int (*eval)(const nt_instance *self, const nt_atmo_query *q,
		    nt_atmosphere *out, nt_err *err);
	/* ABI 1.1, optional: NT_ATMO_* promises about what eval() reads.  A
	 * 1.0 table, or 0, promises nothing. */
	uint32_t flags;
} nt_atmosphere_ops;

/* eval() reads only t, altitude and side of its query, never latitude,
 * longitude or position: on a sphere the core then skips the geodetic
 * coordinates at every evaluation (they are 0 in the query). */
#define NT_ATMO_ALTITUDE_ONLY (1u << 0)

/* The size of a 1.0 atmosphere ops table: what every atmosphere has. */
#define NT_ATMOSPHERE_OPS_SIZE_1_0                                             \
	(offsetof(nt_atmosphere_ops, eval) + sizeof(void (*)(void)))

/* Whether an atmosphere's ops table makes that promise. */
#define NT_ATMO_IS_ALTITUDE_ONLY(ops)                                          \
	((ops)->struct_size >=                                                 \
		 offsetof(nt_atmosphere_ops, flags) + sizeof((ops)->flags) &&  \
	 ((ops)->flags & NT_ATMO_ALTITUDE_ONLY))

typedef struct nt_aero_query {
	double t;
	double altitude;         /* m */
	double velocity_body[3]; /* air-relative velocity in body axes, m/s */
	double speed;            /* |velocity_body| */
	double alpha;            /* total angle of attack, rad, in [0, pi] */
	double theta_v;          /* atan2(vb2, vb3), rad */
	double omega[3];         /* body rates, rad/s */
	double density;          /* kg/m^3 */
	double dynamic_pressure; /* Pa */
	double mach;             /* 0 when the atmosphere gives no speed of sound */
	const int *side;         /* one per guard this plugin declared */
	double omega_air[3];     /* body rates relative to the air mass (the
				    rotating planet), rad/s */
} nt_aero_query;

typedef struct nt_aero_loads {
	double force[3];  /* N, body axes */
	/* N m, body axes, about [vehicle]'s centre of mass (the reference
	 * point); for a body whose centre of mass moves ([mass]), the core
	 * moves the moment to where it is, and the plugin does not. */
	double moment[3];
} nt_aero_loads;

typedef struct nt_aero_ops {
	uint32_t struct_size;
	uint32_t kind; /* ABI 1.2: NT_KIND_AERO */
	int (*eval)(const nt_instance *self, const nt_aero_query *q,
		    nt_aero_loads *out, nt_err *err);
	/* ABI 1.5, optional: NT_AERO_* promises about what eval() reads.  An
	 * older table, or 0, promises nothing. */
	uint32_t flags;
} nt_aero_ops;

/* eval() reads the air-relative velocity (velocity_body, speed), never
 * alpha or theta_v: the core then skips the two arctangents at every
 * evaluation of the forces (they are NaN in its query there; the
 * quantities a guard or an output reads are computed as before). */
#define NT_AERO_NO_ANGLES (1u << 0)

/* The size of a 1.0 aero ops table: what every aero plugin has. */
#define NT_AERO_OPS_SIZE_1_0                                                   \
	(offsetof(nt_aero_ops, eval) + sizeof(void (*)(void)))

/* Whether an aero plugin's ops table makes that promise. */
#define NT_AERO_IS_NO_ANGLES(ops)                                              \
	((ops)->struct_size >=                                                 \
		 offsetof(nt_aero_ops, flags) + sizeof((ops)->flags) &&        \
	 ((ops)->flags & NT_AERO_NO_ANGLES))

/* ---- mass properties ([mass], ABI 1.6) ---------------------------------
 * A mass plugin gives the body's mass, centre of mass and inertia as
 * functions of the time and of the stagnation-point heat load, which the
 * core integrates with the state (it needs [vehicle] nose_radius), and
 * their partial derivatives with respect to both.  The core forms the
 * rates by the chain rule with the heating rate of each evaluation:
 * X' = dX/dt + dX/dQ q, q the heating rate (W/m^2).  The properties
 * must be known before the state can be read (the body rates come from
 * the angular momentum through the inertia), so they depend on
 * integrated quantities, never on the state itself; a model of the
 * history (ablation, a burn) fits that. */
typedef struct nt_mass_query {
	double t;         /* s */
	double heat_load; /* J/m^2 since the start: the integral of q */
	const int *side;  /* one per guard this plugin declared (a kink in
			     its properties: a floor, a burnout) */
} nt_mass_query;

typedef struct nt_mass_props {
	double mass;          /* kg */
	double cm[3];         /* m, body axes (see nt_vehicle.cm) */
	double inertia[3][3]; /* kg m^2 about the centre of mass, body axes */
} nt_mass_props;

typedef struct nt_mass_eval {
	nt_mass_props value;
	nt_mass_props per_second; /* partial derivatives with respect to t */
	nt_mass_props per_heat;   /* ... with respect to the heat load,
				     per J/m^2 */
	/* What the mass lost takes with it.  0: it leaves with the velocity
	 * of the body where it was (a gas leaving an ablating surface), and
	 * carries away its angular momentum, -I' omega: then
	 * I omega' = M - omega x I omega, and the spin of a symmetric body
	 * stays.  1: it leaves with no angular momentum about the centre of
	 * mass, the body keeps H = I omega (d(I omega)/dt = M) and spins up
	 * as its inertia falls.  Between: that share of it stays. */
	double spin_kept;
} nt_mass_eval;

typedef struct nt_mass_ops {
	uint32_t struct_size;
	uint32_t kind; /* NT_KIND_MASS */
	/* The properties at q; the core checks them (a positive mass, a
	 * positive definite inertia, every number finite). */
	int (*eval)(const nt_instance *self, const nt_mass_query *q,
		    nt_mass_eval *out, nt_err *err);
	uint32_t flags; /* NT_MASS_* */
} nt_mass_ops;

/* eval() returns [vehicle]'s properties (host->vehicle) at every query,
 * with zero derivatives: the core then never calls it and flies the
 * constant body ([mass] plugin = constant-mass). */
#define NT_MASS_CONSTANT (1u << 0)
/* eval() reads the heat load: the run needs [vehicle] nose_radius. */
#define NT_MASS_USES_HEAT (1u << 1)

/* A policy's decision: which formulation instance, which step. */
typedef struct nt_choice {
	const char *formulation; /* NAME of a [formulation.NAME] section */
	double step;             /* s; fixed step, or first trial step when the
				    integrator controls the error */
	double min_step, max_step; /* s; 0 = no bound (error control only);
				      step must lie within them */
} nt_choice;

typedef struct nt_policy_ops {
	uint32_t struct_size;
	uint32_t kind; /* ABI 1.2: NT_KIND_POLICY */
	/* Every formulation instance the policy may choose, NULL past the end:
	 * the core checks each exists before the run. */
	const char *(*formulation_name)(const nt_instance *self, size_t i);
	/* The choice for the current sides of this policy's guards. */
	int (*choose)(const nt_instance *self, double t, const int *side,
		      nt_choice *out, nt_err *err);
} nt_policy_ops;

typedef struct nt_plugin_desc {
	uint32_t abi_major, abi_minor; /* NT_ABI_* when the plugin was built */
	uint32_t struct_size;          /* sizeof(nt_plugin_desc) at build; the
					  host wants at least the size of its
					  abi_minor (NT_PLUGIN_DESC_SIZE_*) */
	nt_kind kind;
	const char *name;    /* matches `plugin = NAME` */
	const char *version;
	const char *doc;     /* one line */
	const nt_param *params; /* NULL or ended by { NULL } */
	int (*create)(const nt_host *host, const nt_config *cfg,
		      nt_instance **out, nt_err *err);
	void (*destroy)(nt_instance *self); /* accepts NULL */
	/* Optional: the guards (discontinuities, switching conditions) of this
	 * instance.  Writes up to max into out and returns how many there are. */
	size_t (*guards)(const nt_instance *self, nt_guard *out, size_t max);
	const void *ops; /* the nt_<kind>_ops of `kind` */
	/* ---- ABI 1.2: NT_PLUGIN_* promises (0 promises nothing) ---- */
	uint32_t flags;
} nt_plugin_desc;

/* An instance keeps nothing derived from host->vehicle or host->planet
 * (create() does not read them, or eval reads them afresh through its
 * host): the host need not create it again when [vehicle] or [planet]
 * change between flights (nutate_model_set). */
#define NT_PLUGIN_NO_HOST_DATA (1u << 0)

/* An instance keeps nothing derived from host->vehicle->mass (create()
 * may read the geometry and the inertia): the host need not create it
 * again when only the mass changes between flights, as a dispersion of
 * the mass does. */
#define NT_PLUGIN_NO_HOST_MASS (1u << 1)

/* The size of the descriptor at each minor version.  A minor that
 * appends members adds its own NT_PLUGIN_DESC_SIZE_1_N, and hosts hold a
 * plugin to the size of the minor it was built for, never to their own
 * sizeof. */
#define NT_PLUGIN_DESC_SIZE_1_0                                                \
	(offsetof(nt_plugin_desc, ops) + sizeof(const void *))
#define NT_PLUGIN_DESC_SIZE_1_1 NT_PLUGIN_DESC_SIZE_1_0
#define NT_PLUGIN_DESC_SIZE_1_2                                                \
	(offsetof(nt_plugin_desc, flags) + sizeof(uint32_t))
#define NT_PLUGIN_DESC_SIZE_1_3 NT_PLUGIN_DESC_SIZE_1_2
#define NT_PLUGIN_DESC_SIZE_1_4 NT_PLUGIN_DESC_SIZE_1_2
#define NT_PLUGIN_DESC_SIZE_1_5 NT_PLUGIN_DESC_SIZE_1_2
#define NT_PLUGIN_DESC_SIZE_1_6 NT_PLUGIN_DESC_SIZE_1_2
#define NT_PLUGIN_DESC_SIZE_1_7 NT_PLUGIN_DESC_SIZE_1_2
#define NT_PLUGIN_DESC_SIZE_1_8 NT_PLUGIN_DESC_SIZE_1_2
#define NT_PLUGIN_DESC_SIZE_1_9 NT_PLUGIN_DESC_SIZE_1_2
#define NT_PLUGIN_DESC_SIZE_1_10 NT_PLUGIN_DESC_SIZE_1_2
#define NT_PLUGIN_DESC_SIZE_1_11 NT_PLUGIN_DESC_SIZE_1_2

/* The promises of descriptor d (0 for a plugin older than 1.2). */
#define NT_PLUGIN_FLAGS(d)                                                     \
	((d)->abi_minor >= 2 && (d)->struct_size >= NT_PLUGIN_DESC_SIZE_1_2    \
		 ? (d)->flags                                                  \
		 : 0u)

typedef const nt_plugin_desc *(*nt_plugin_query_fn)(uint32_t index);

/* The one symbol a plugin file exports. */
NT_EXPORT const nt_plugin_desc *nt_plugin_query(uint32_t index);

#ifdef __cplusplus
}
#endif

#endif
