#!/usr/bin/python3
"""A torque-free axisymmetric body whose inertia changes as it ablates.

  torque_free.py NUTATE SOURCE_ROOT

tests/mass/torque-free.ini: no aerodynamic force or moment, heating from
the atmosphere, inertia 8 64 64 slug*ft^2 moving toward 6 50 50 (Ixx
falls by 15 %), coning, the ablated gas despun (ejecta = despun: it takes
no angular momentum away).  With no moment the inertial angular momentum
H = T(q)^T I(t) omega is constant, and since Iyy = Izz the axial
component in body axes is too (Euler's equation: d(Ixx w1)/dt =
(Iyy - Izz) w2 w3 = 0), so omega1(t) = Ixx(0) omega1(0) / Ixx(t).  The
transverse body angular momentum turns about the body axis at
k = H1 (1/Ixx - 1/Iyy): its phase is phi(0) - int k dt, the integral
taken by Simpson's rule over a run with 1/1024 s steps, whose translation
and heat load (so inertia history) do not depend on the rotation.

For each formulation with RK4 (1/64, 1/128, 1/256 s) and free-rigid-body
with strang and yoshida (1/4 to 1/32 s), from the rows at every step:
  H      max |H(t) - H(0)| / |H(0)|
  spin   max |omega1 - H1 / Ixx(t)| / |omega1(0)|
  phase  max |phi - phi_ref| over the rows at multiples of 1/4 s
each either at rounding (1e-12 relative, 1e-10 rad), or falling at the
method's order (4, 2, 4) as the step halves.  Also the H1 column is
Ixx omega1 of the row.  Then H alone for a body whose end inertia has
products (its axes leave the principal ones as it ablates).

Then the gas leaving with the surface's velocity (ejecta = surface): it
takes I' omega of angular momentum away, so Ixx omega1' = 0 and
It omega_t' = -(Ixx - It) omega1 (omega_t rotated): the spin omega1 and
the transverse rate |omega_t| stay (at rounding, or falling at the
method's order), while |H| falls with the inertia.
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from masslib import (SLUG_FT2, Nutate, check, finish,  # noqa: E402
                     frame_to_body, order_checks)

nt = Nutate(sys.argv)
config = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                      "torque-free.ini")
COLS = "time q1 q2 q3 q4 omega1 omega2 omega3 Ixx Iyy Izz H1".split()
REL_FLOOR = 1e-12
PHASE_FLOOR = 1e-10
SAMPLE = 4  # phase compared on rows at multiples of 1/SAMPLE s


def fly(formulation, integrator, step):
    d, _ = nt.run(config, ["formulation.main.plugin=" + formulation,
                           "simulation.integrator=" + integrator,
                           "policy.step=%s s" % step],
                  columns=COLS, every_step=True)
    return d


def body_momentum(d):
    return np.stack([d["Ixx"] * d["omega1"], d["Iyy"] * d["omega2"],
                     d["Izz"] * d["omega3"]], axis=1)


def phase(d):
    hb = body_momentum(d)
    return np.unwrap(np.arctan2(hb[:, 2], hb[:, 1]))


# The reference phase from the fine run.
fine = fly("angular-momentum", "rk4", "1/1024")
h_fine = 1 / 1024
t = fine["time"]
ixx0, iyy0 = fine["Ixx"][0], fine["Iyy"][0]
check(abs(fine["Iyy"][0] - fine["Izz"][0]) <= 1e-15 * iyy0 and
      np.all(fine["Iyy"] == fine["Izz"]), "the body is axisymmetric")
dixx = 1 - fine["Ixx"][-1] / ixx0
diyy = 1 - fine["Iyy"][-1] / iyy0
print("inertia change by the ground: Ixx %.1f %%, Iyy %.1f %%"
      % (100 * dixx, 100 * diyy))
check(dixx >= 0.1 and diyy >= 0.1, "the inertia changes by 10 % or more")
h1 = ixx0 * fine["omega1"][0]
hb0 = body_momentum(fine)[0]
nutation = np.degrees(np.arctan2(np.hypot(hb0[1], hb0[2]), hb0[0]))
print("nutation angle (body x to H): %.2f deg" % nutation)
check(nutation > 1, "the body cones")
k = h1 * (1 / fine["Ixx"] - 1 / fine["Iyy"])
n = (len(t) - 1) // 2 * 2
check(np.allclose(np.diff(t[:n + 1]), h_fine, rtol=0, atol=1e-12),
      "the fine run's rows are at every 1/1024 s")
pairs = h_fine / 3 * (k[0:n - 1:2] + 4 * k[1:n:2] + k[2:n + 1:2])
turned = np.concatenate([[0], np.cumsum(pairs)])  # at rows 0, 2, 4, ...
phi_ref = phase(fine)[0] - turned
t_ref = t[0:n + 1:2]
self_err = np.max(np.abs(phase(fine)[0:n + 1:2] - phi_ref))
print("fine run: %d rows, phase turned %.1f rad, its own phase against "
      "the closed form %.2e rad" % (len(t), turned[-1], self_err))
check(self_err < PHASE_FLOOR, "the fine run follows the closed-form phase")


def measure(d):
    hb = body_momentum(d)
    q = np.stack([d["q1"], d["q2"], d["q3"], d["q4"]], axis=1)
    h_in = np.einsum("nji,nj->ni", frame_to_body(q), hb)  # T^T (I omega)
    e_h = np.max(np.linalg.norm(h_in - h_in[0], axis=1)) / \
        np.linalg.norm(h_in[0])
    spin0 = d["Ixx"][0] * d["omega1"][0]
    e_spin = np.max(np.abs(d["omega1"] - spin0 / d["Ixx"])) / \
        abs(d["omega1"][0])
    e_col = np.max(np.abs(d["H1"] - d["Ixx"] * d["omega1"])) / abs(spin0)
    tt = d["time"]
    sel = np.nonzero((np.abs(tt * SAMPLE - np.rint(tt * SAMPLE)) < 1e-9)
                     & (tt <= t_ref[-1]))[0]
    idx = np.rint(tt[sel] / (2 * h_fine)).astype(int)
    check(np.all(np.abs(t_ref[idx] - tt[sel]) < 1e-9) and len(sel) > 100,
          "  %d rows at multiples of 1/%d s to compare" % (len(sel), SAMPLE))
    e_phase = np.max(np.abs(phase(d)[sel] - phi_ref[idx]))
    return e_h, e_spin, e_phase, e_col


def metric(label, steps, errors, p, floor):
    if max(errors) <= floor:
        check(True, "%s: at rounding at every step (%s <= %.0e)"
              % (label, ", ".join("%.1e" % e for e in errors), floor))
        return None
    return order_checks(label, steps, errors, p, floor)


METHODS = [
    ("quaternion", "rk4", 4, [64, 128, 256]),
    ("quaternion-rate", "rk4", 4, [64, 128, 256]),
    ("angular-momentum", "rk4", 4, [64, 128, 256]),
    ("free-rigid-body", "rk4", 4, [64, 128, 256]),
    ("free-rigid-body", "strang", 2, [4, 8, 16, 32]),
    ("free-rigid-body", "yoshida", 4, [4, 8, 16, 32]),
]
summary = []
for formulation, integrator, p, per_s in METHODS:
    name = "%s/%s" % (formulation, integrator)
    print("--- " + name)
    steps = [1 / s for s in per_s]
    errs = []
    for s in per_s:
        e = measure(fly(formulation, integrator, "1/%d" % s))
        print("  h = 1/%-4d H %.3e  spin %.3e  phase %.3e rad" % (s, *e[:3]))
        errs.append(e)
    e_h, e_spin, e_phase, e_col = [list(x) for x in zip(*errs)]
    check(max(e_col) <= REL_FLOOR, "%s: the H1 column is Ixx omega1 "
          "(%.1e)" % (name, max(e_col)))
    o_h = metric(name + " H", steps, e_h, p, REL_FLOOR)
    o_s = metric(name + " spin", steps, e_spin, p, REL_FLOOR)
    o_p = metric(name + " phase", steps, e_phase, p, PHASE_FLOOR)
    summary.append((name, per_s, e_h, e_spin, e_phase, o_h, o_s, o_p))

# Products of inertia: end_inertia_products make the body's axes drift
# off the principal ones as it ablates; H = T^T I omega stays constant,
# with I's products f * end_inertia_products (f from the Ixx column: the
# fraction ablated).  Only H: the spin and the phase need a principal,
# axisymmetric body.
PRODUCTS = np.array([0.8, 0.5, -0.3])
products = []
for formulation, integrator, p, per_s in METHODS:
    name = "%s/%s with products" % (formulation, integrator)
    per_s = per_s[-3:] if integrator == "rk4" else per_s[1:]
    errs = []
    for s in per_s:
        d, _ = nt.run(config, [
            "formulation.main.plugin=" + formulation,
            "simulation.integrator=" + integrator, "policy.step=1/%d s" % s,
            "mass.end_inertia_products=%s slug*ft^2" % " ".join(
                "%r" % x for x in PRODUCTS)],
            columns=COLS, every_step=True)
        f = (d["Ixx"] - d["Ixx"][0]) / (6 * SLUG_FT2 - d["Ixx"][0])
        inertia = np.zeros((len(f), 3, 3))
        for i, c in enumerate(("Ixx", "Iyy", "Izz")):
            inertia[:, i, i] = d[c]
        for (i, j), pij in zip(((0, 1), (0, 2), (1, 2)), PRODUCTS):
            inertia[:, i, j] = inertia[:, j, i] = f * pij * SLUG_FT2
        w = np.stack([d["omega1"], d["omega2"], d["omega3"]], axis=1)
        q = np.stack([d["q1"], d["q2"], d["q3"], d["q4"]], axis=1)
        h_in = np.einsum("nji,nj->ni", frame_to_body(q),
                         np.einsum("nij,nj->ni", inertia, w))
        errs.append(np.max(np.linalg.norm(h_in - h_in[0], axis=1)) /
                    np.linalg.norm(h_in[0]))
        # Without the products it would not be constant (the test sees them).
        hb_diag = np.stack([d["Ixx"] * w[:, 0], d["Iyy"] * w[:, 1],
                            d["Izz"] * w[:, 2]], axis=1)
        h_diag = np.einsum("nji,nj->ni", frame_to_body(q), hb_diag)
        e_diag = np.max(np.linalg.norm(h_diag - h_diag[0], axis=1)) / \
            np.linalg.norm(h_diag[0])
        print("  %s h = 1/%-3d H %.3e (%.1e with the products left out)"
              % (name, s, errs[-1], e_diag))
        check(e_diag > 100 * max(errs[-1], REL_FLOOR),
              "  %s: the products matter" % name)
    o = metric(name + " H", [1 / s for s in per_s], errs, p, REL_FLOOR)
    products.append((name, per_s, errs, o))

# The gas leaving with the surface's velocity: the rates stay.
surface = []
for formulation, integrator, p, per_s in METHODS:
    name = "%s/%s, ejecta surface" % (formulation, integrator)
    per_s = per_s[-3:] if integrator == "rk4" else per_s[1:]
    e_spin, e_perp = [], []
    for s in per_s:
        d, _ = nt.run(config, [
            "formulation.main.plugin=" + formulation,
            "simulation.integrator=" + integrator, "policy.step=1/%d s" % s,
            "mass.ejecta=surface"], columns=COLS, every_step=True)
        w_t = np.hypot(d["omega2"], d["omega3"])
        e_spin.append(np.max(np.abs(d["omega1"] / d["omega1"][0] - 1)))
        e_perp.append(np.max(np.abs(w_t / w_t[0] - 1)))
        h = np.linalg.norm(body_momentum(d), axis=1)
        print("  %s h = 1/%-3d spin %.3e  transverse %.3e  |H| %.4f of "
              "its start" % (name, s, e_spin[-1], e_perp[-1], h[-1] / h[0]))
        check(h[-1] < 0.95 * h[0], "  %s: |H| falls with the inertia" % name)
    o_s = metric(name + " spin", [1 / s for s in per_s], e_spin, p,
                 REL_FLOOR)
    o_t = metric(name + " transverse", [1 / s for s in per_s], e_perp, p,
                 REL_FLOOR)
    surface.append((name, per_s, e_spin, e_perp, o_s, o_t))

print("\nsummary (largest error over the flight; observed orders by halving)")
for name, per_s, e_h, e_spin, e_phase, o_h, o_s, o_p in summary:
    def fmt(o):
        return "rounding" if o is None else " ".join("%.2f" % x for x in o)
    print("  %-26s h 1/%d..1/%d  H %.1e..%.1e [%s]  spin %.1e..%.1e [%s]  "
          "phase %.1e..%.1e [%s]" % (name, per_s[0], per_s[-1], e_h[0],
                                     e_h[-1], fmt(o_h), e_spin[0],
                                     e_spin[-1], fmt(o_s), e_phase[0],
                                     e_phase[-1], fmt(o_p)))
for name, per_s, e_h, o_h in products:
    print("  %-40s h 1/%d..1/%d  H %.1e..%.1e [%s]" % (
        name, per_s[0], per_s[-1], e_h[0], e_h[-1],
        "rounding" if o_h is None else " ".join("%.2f" % x for x in o_h)))
for name, per_s, e_s, e_t, o_s, o_t in surface:
    def fmt(o):
        return "rounding" if o is None else " ".join("%.2f" % x for x in o)
    print("  %-40s h 1/%d..1/%d  spin %.1e..%.1e [%s]  transverse "
          "%.1e..%.1e [%s]" % (name, per_s[0], per_s[-1], e_s[0], e_s[-1],
                               fmt(o_s), e_t[0], e_t[-1], fmt(o_t)))
finish("torque-free body with a varying inertia")
