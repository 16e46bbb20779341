/* tp_formulation.h - the unmodified formulation (V, P, omega, q: 13
 * states, or TP_DIM with the extra ones held at 0) for the test plugins
 * that break one thing of it: each gives its derivative, what it says
 * of its state (ABI 1.8, NULL: nothing) and which rates it reads (ABI
 * 1.9, NULL: all), and TP_FORMULATION_PLUGIN builds the rest (TP_LAYOUT:
 * its state_layout, ABI 1.10). */
#ifndef NUTATE_TP_FORMULATION_H
#define NUTATE_TP_FORMULATION_H

#include <string.h>

#include "common.h"

#ifndef TP_DIM
#define TP_DIM 13
#endif
/* What it says of its state's layout (ABI 1.10): nothing unless the
 * plugin breaks it. */
#ifndef TP_LAYOUT
#define TP_LAYOUT NULL
#endif
/* Its flags: its calls never read the inertia (it flies a varying
 * body), unless the plugin breaks that. */
#ifndef TP_FLAGS
#define TP_FLAGS NT_FORMULATION_NO_INERTIA
#endif
/* The entry (ABI 1.1 enter): tp_form_enter unless the plugin breaks it. */
#ifndef TP_ENTER
#define TP_ENTER tp_form_enter
#endif
/* Its map to the canonical state: tp_form_to_canonical unless the
 * plugin breaks it. */
#ifndef TP_TO_CANONICAL
#define TP_TO_CANONICAL tp_form_to_canonical
#endif

enum { TP_V = 0, TP_P = 3, TP_W = 6, TP_Q = 9 };

static size_t tp_form_dimension(const nt_instance *self)
{
	(void)self;
	return TP_DIM;
}

static int tp_form_enter(nt_instance *self, double t, const nt_canonical *c,
			 double *y, nt_err *err)
{
	(void)self, (void)t, (void)err;
	memcpy(y + TP_V, c->V, sizeof c->V);
	memcpy(y + TP_P, c->P, sizeof c->P);
	memcpy(y + TP_W, c->omega, sizeof c->omega);
	memcpy(y + TP_Q, c->q, sizeof c->q);
	for (int i = 13; i < TP_DIM; i++)
		y[i] = 0;
	return NT_OK;
}

static TP_UNUSED int tp_form_to_canonical(const nt_instance *self,
					  const double *y, nt_canonical *c,
					  nt_err *err)
{
	(void)self, (void)err;
	memcpy(c->V, y + TP_V, sizeof c->V);
	memcpy(c->P, y + TP_P, sizeof c->P);
	memcpy(c->omega, y + TP_W, sizeof c->omega);
	memcpy(c->q, y + TP_Q, sizeof c->q);
	return NT_OK;
}

/* The canonical rates as dy/dt (the extra states' 0). */
static TP_UNUSED void tp_form_rates(const nt_canonical_rates *r, double *dydt)
{
	memcpy(dydt + TP_V, r->V, sizeof r->V);
	memcpy(dydt + TP_P, r->P, sizeof r->P);
	memcpy(dydt + TP_W, r->omega, sizeof r->omega);
	memcpy(dydt + TP_Q, r->q, sizeof r->q);
	for (int i = 13; i < TP_DIM; i++)
		dydt[i] = 0;
}

/* The unmodified derivative: the canonical rates as dy/dt. */
static TP_UNUSED int tp_form_derivative(const nt_instance *self, double t,
					const double *y, const nt_canonical *c,
					const nt_canonical_rates *r,
					double *dydt, nt_err *err)
{
	(void)self, (void)t, (void)y, (void)c, (void)err;
	tp_form_rates(r, dydt);
	return NT_OK;
}

/* ABI 1.8: says its state is the canonical one (true of TP_DIM 13). */
static TP_UNUSED int tp_form_says_canonical(const nt_instance *self)
{
	(void)self;
	return 1;
}

static const char *tp_form_state_name(const nt_instance *self, size_t i)
{
	static const char *const names[13] = { "Vx", "Vy", "Vz", "Px", "Py",
		"Pz", "omega1", "omega2", "omega3", "q1", "q2", "q3", "q4" };
	(void)self;
	return i < 13 ? names[i] : i < TP_DIM ? "extra" : NULL;
}

/* The ops, the descriptor and the entry point of the plugin name_. */
#define TP_FORMULATION_PLUGIN(name_, derivative_, state_is_canonical_,     \
			      rates_read_)                                 \
	static const nt_formulation_ops tp_form_ops = {                    \
		.struct_size = sizeof(nt_formulation_ops),                 \
		.kind = NT_KIND_FORMULATION,                               \
		.dimension = tp_form_dimension,                            \
		.enter = TP_ENTER,                                         \
		.to_canonical = TP_TO_CANONICAL,                           \
		.derivative = (derivative_),                               \
		.state_name = tp_form_state_name,                          \
		.flags = TP_FLAGS,                                         \
		.state_is_canonical = (state_is_canonical_),               \
		.rates_read = (rates_read_),                               \
		.state_layout = TP_LAYOUT,                                 \
	};                                                                 \
	static const nt_plugin_desc tp_form_desc =                         \
		TP_DESC(NT_ABI_MAJOR, NT_ABI_MINOR, sizeof(nt_plugin_desc),  \
			NT_KIND_FORMULATION, name_, NULL, tp_bare_create,    \
			&tp_form_ops);                                       \
	TP_ENTRY(tp_form_desc)

#endif
