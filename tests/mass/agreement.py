#!/usr/bin/python3
"""Every formulation and integrator agree on an ablating trajectory.

  agreement.py NUTATE SOURCE_ROOT [CASE]...

configs/ablation/CASE.ini (default steep-low and shallow-high), flown by
  the four formulations with RK4 at 1/16, 1/32 and 1/64 s (angular-
  momentum, far more accurate, at 1/12, 1/24 and 1/48 s: from 1/8 s it
  converges faster than its order on shallow-high, and by 1/32 s its
  attitude is at the reference's floor on steep-low),
  free-rigid-body with strang at 1/4 to 1/32 s,
  free-rigid-body with yoshida at 1/10, 1/20 and 1/40 s,
against a dop853 reference on the config's formulation (rtol 1e-13, atol
1e-15).  The reference is converged when rtol 1e-12 and an independent
dop853 flight of the angular-momentum formulation agree with it; their
largest difference is its floor.  Measured at the impact (the last row,
at full precision): the position error (ft) and the attitude error (the
rotation angle between the quaternions, deg).  Asserted:
  - the error falls at the method's order when the step halves (RK4 4,
    strang 2, yoshida 4; observed order within [p - 0.7, p + 1.5]) on
    every pair whose finer error is 5 times the reference's floor; an
    error at the floor at every step passes as such.  The unmodified
    quaternion (quaternion, and free-rigid-body with RK4, whose attitude
    carries the 20 rad/s roll) at 1/16 s is off by some 50 deg in
    attitude, outside the asymptotic range, and quaternion-rate's
    attitude is not yet asymptotic there (order 3.3 from 1/16 to 1/32 s
    on shallow-high, with or without ablation): their pairs start at
    1/32 s (1/16 s is flown for the next check);
  - each error is within 10 times that of the same method and step on the
    same corner without ablation (heated area 0: the body of [vehicle]),
    so the changing body costs no accuracy to speak of;
  - the ablation moves the impact by far more than the errors measured
    (the test resolves it), and the mass has fallen.
The observed orders of strang and yoshida with the varying inertia are
printed at the end.
"""
import math
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from masslib import (Nutate, attitude_angle, check, finish,  # noqa: E402
                     order_checks)

nt = Nutate(sys.argv[:3])
cases = sys.argv[3:] or ["steep-low", "shallow-high"]
COLS = "time Px Py Pz q1 q2 q3 q4 mass".split()
FORM = "formulation.unmodified.plugin="
FLOOR_FACTOR = 5
WITHIN = 10
METHODS = [  # formulation, integrator, order, steps per second, first pair
    ("quaternion", "rk4", 4, [16, 32, 64], 1),
    ("quaternion-rate", "rk4", 4, [16, 32, 64], 1),
    ("angular-momentum", "rk4", 4, [12, 24, 48], 0),
    ("free-rigid-body", "rk4", 4, [16, 32, 64], 1),
    ("free-rigid-body", "strang", 2, [4, 8, 16, 32], 0),
    ("free-rigid-body", "yoshida", 4, [10, 20, 40], 0),
]


def impact(config, sets):
    d, _ = nt.run(config, sets, columns=COLS, units="imperial")
    return {"t": d["time"][-1],
            "P": np.array([d["Px"][-1], d["Py"][-1], d["Pz"][-1]]),
            "q": np.array([d["q1"][-1], d["q2"][-1], d["q3"][-1],
                           d["q4"][-1]]),
            "m": d["mass"][-1], "m0": d["mass"][0]}


def errors(a, ref):
    return (float(np.linalg.norm(a["P"] - ref["P"])),
            math.degrees(attitude_angle(a["q"], ref["q"])))


def dop853(config, sets, formulation, rtol):
    return impact(config, list(sets) + [
        FORM + formulation, "simulation.integrator=dop853",
        "simulation.rtol=" + rtol, "simulation.atol=1e-15"])


observed = {}
for case in cases:
    config = nt.config("configs/ablation/%s.ini" % case)
    print("=== %s (%s)" % (case, config))
    flights = {}
    for label, sets in (("ablating", []), ("constant", ["mass.heated_area=0 ft^2"])):
        ref = dop853(config, sets, "quaternion", "1e-13")
        alt = [dop853(config, sets, "quaternion", "1e-12"),
               dop853(config, sets, "angular-momentum", "1e-13")]
        diffs = [errors(a, ref) for a in alt]
        floor = (max(d[0] for d in diffs), max(d[1] for d in diffs))
        print("%s reference: impact t = %.9f s, mass %.6f slug (from "
              "%.6f); rtol 1e-12: %.2e ft %.2e deg; angular-momentum: "
              "%.2e ft %.2e deg" % (label, ref["t"], ref["m"], ref["m0"],
                                    *diffs[0], *diffs[1]))
        check(floor[0] < 1e-6 and floor[1] < 1e-7,
              "%s %s: the dop853 reference is converged (floor %.1e ft, "
              "%.1e deg)" % (case, label, *floor))
        runs = {}
        for formulation, integrator, p, per_s, first in METHODS:
            for s in per_s:
                a = impact(config, sets + [
                    FORM + formulation, "simulation.integrator=" + integrator,
                    "policy.step=1/%d s" % s])
                runs[formulation, integrator, s] = errors(a, ref)
        flights[label] = (ref, floor, runs)

    ref, floor, runs = flights["ablating"]
    cref, cfloor, cruns = flights["constant"]
    check(ref["m"] < ref["m0"] and cref["m"] == cref["m0"],
          "%s: the shield ablates %.4f slug; none with area 0"
          % (case, ref["m0"] - ref["m"]))
    effect = errors(ref, cref)
    print("ablation moves the impact by %.4f ft and the attitude by %.4f deg"
          % effect)
    for formulation, integrator, p, per_s, first in METHODS:
        name = "%s %s/%s" % (case, formulation, integrator)
        print("--- " + name)
        for s in per_s:
            e, c = runs[formulation, integrator, s], cruns[formulation,
                                                          integrator, s]
            print("  h = 1/%-3d pos %.3e ft (constant mass %.3e)  att %.3e "
                  "deg (constant mass %.3e)" % (s, e[0], c[0], e[1], c[1]))
            ok = all(e[i] <= WITHIN * c[i] + FLOOR_FACTOR * floor[i]
                     for i in range(2))
            check(ok, "%s at 1/%d s: errors within %d times those without "
                  "ablation" % (name, s, WITHIN))
        finest = runs[formulation, integrator, per_s[-1]]
        check(finest[0] * 10 < effect[0],
              "%s at 1/%d s: position error %.2e ft well below the ablation's "
              "%.3g ft" % (name, per_s[-1], finest[0], effect[0]))
        steps = [1 / s for s in per_s[first:]]
        for i, what in ((0, "position"), (1, "attitude")):
            errs = [runs[formulation, integrator, s][i] for s in per_s[first:]]
            f = FLOOR_FACTOR * floor[i]
            label = "%s %s" % (name, what)
            if max(errs) <= f:
                check(True, "%s: at the reference's floor at every step "
                      "(%s <= %.1e)" % (label, ", ".join("%.1e" % x
                                                         for x in errs), f))
                continue
            orders = order_checks(label, steps, errs, p, f)
            observed.setdefault((formulation, integrator), []).append(
                (case, what, per_s[first:], orders))

print("\nobserved orders with the varying inertia (impact, against dop853):")
for (formulation, integrator), rows in observed.items():
    for case, what, per_s, orders in rows:
        print("  %-17s %-8s %-13s %-9s h 1/%d..1/%d: %s" % (
            formulation, integrator, case, what, per_s[0], per_s[-1],
            " ".join("%.2f" % o for o in orders)))
finish("agreement on ablating trajectories")
