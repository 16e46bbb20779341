#!/usr/bin/python3
"""The ablation plugin's mass, inertia and centre of mass against the
heat load the core integrates, and the refusals of bad parameters.

  mass_loss.py NUTATE SOURCE_ROOT

configs/ablation/steep-low.ini with cm_shift 0.25 ft, a row at every step
in SI units.  The expectations are the formulas of plugins/mass/ablation.c
with the declared values converted here (1 ft = 0.3048 m, 1 slug =
14.593902937206362 kg, 1 BTU = 1055.05585262 J, 1 lbm = 0.45359237 kg):
  - on every row, mass = m0 - A Q / H_abl (1e-12 relative), the inertia
    I0 + f (I_end - I0) with f = (m0 - m) / (m0 - m_min), cm_x = f cm_shift;
  - the heat load column is the integral of the heating_rate column
    (Simpson's rule over pairs of equal steps, as tests/cli/columns.sh,
    restarted after the turbulence event where the steps part, so over
    90 % of the heat load), starting at 0: to 2e-8 relative at the
    config's 1/16 s, and at 1/32 s at least 4 times closer (RK4 and
    Simpson's rule are both of order 4);
  - with a heated area of 100 ft^2 the minimum mass is reached: from the
    first row where m0 - A Q / H_abl is below it, the mass is minimum_mass
    and stays there, the inertia is end_inertia and cm_x is cm_shift,
    while the heat load goes on growing; before, the formulas hold.
Refusals (exit 2, nothing flown, the message names the key): ablation
without [vehicle] nose_radius; minimum_mass at or above [vehicle] mass;
end_inertia not positive (a zero or negative moment, or products that
make it not positive definite).
"""
import os
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from masslib import (BTU_PER_LBM, FT, SLUG, SLUG_FT2, Nutate,  # noqa: E402
                     ablation_overrides, check, finish)

nt = Nutate(sys.argv)
config = nt.config("configs/ablation/steep-low.ini")
COLS = "time mass heat_load heating_rate Ixx Iyy Izz cm_x".split()


def declared(path):
    """The [vehicle] and [mass] values of the config (numbers only)."""
    vals, section = {}, None
    for line in open(path):
        line = line.split(";")[0].strip()
        if line.startswith("["):
            section = line.strip("[]")
        elif "=" in line:
            k, v = [x.strip() for x in line.split("=", 1)]
            nums = []
            for w in v.split():
                try:
                    nums.append(float(w))
                except ValueError:
                    pass
            vals[section + "." + k] = nums
    return vals


v = declared(config)
M0 = v["vehicle.mass"][0] * SLUG
I0 = np.array(v["vehicle.inertia"]) * SLUG_FT2
H_ABL = v["mass.heat_of_ablation"][0] * BTU_PER_LBM
M_MIN = v["mass.minimum_mass"][0] * SLUG
I_END = np.array(v["mass.end_inertia"]) * SLUG_FT2
CM_SHIFT_FT = 0.25
print("declared: m0 %.6f kg, m_min %.6f kg, H_abl %.6e J/kg, I0 %s, "
      "I_end %s kg m^2" % (M0, M_MIN, H_ABL, I0, I_END))


def expected(q, area_ft2):
    """mass, inertia (n x 3), cm_x of ablation.c at heat loads q."""
    m = M0 - area_ft2 * FT * FT * q / H_ABL
    m = np.where(m > M_MIN, m, M_MIN)
    f = (M0 - m) / (M0 - M_MIN)
    return m, I0 + f[:, None] * (I_END - I0), f * CM_SHIFT_FT * FT, f


def rel(a, b):
    return np.max(np.abs(a - b) / np.abs(b))


def against_formulas(label, d, area_ft2, rows=slice(None)):
    m, inertia, cm, f = expected(d["heat_load"], area_ft2)
    e_m = rel(d["mass"][rows], m[rows])
    e_i = max(rel(d[c][rows], inertia[rows, i])
              for i, c in enumerate(("Ixx", "Iyy", "Izz")))
    e_cm = np.max(np.abs(d["cm_x"][rows] - cm[rows])) / (CM_SHIFT_FT * FT)
    print("%s: mass %.2e, inertia %.2e relative; cm_x %.2e of the shift"
          % (label, e_m, e_i, e_cm))
    check(e_m <= 1e-12, "%s: mass = m0 - A Q / H_abl on every row" % label)
    check(e_i <= 1e-12, "%s: inertia = I0 + f (I_end - I0)" % label)
    check(e_cm <= 1e-12, "%s: cm_x = f cm_shift" % label)
    return m, f


def simpson(d, label, bound):
    """Each run of equal steps (the steps part at the turbulence event
    and at the ground): the heat load gained from its first row against
    Simpson's rule over pairs of its steps."""
    t, q, big_q = d["time"], d["heating_rate"], d["heat_load"]
    check(big_q[0] == 0, "%s: the heat load starts at 0" % label)
    keep = np.concatenate([[True], np.diff(t) > 0])  # an event row twice
    t, q, big_q = t[keep], q[keep], big_q[keep]
    worst, where, pairs, covered, k = 0.0, 0.0, 0, 0.0, 0
    while k + 2 < len(t):
        start, total = k, 0.0
        while k + 2 < len(t):
            h1, h2 = t[k + 1] - t[k], t[k + 2] - t[k + 1]
            if abs(h1 - h2) > 1e-12 * t[-1]:
                break
            total += (h1 + h2) / 6 * (q[k] + 4 * q[k + 1] + q[k + 2])
            k += 2
            gain = big_q[k] - big_q[start]
            if abs(gain - total) / total > worst:
                worst, where = abs(gain - total) / total, t[k]
            pairs += 1
        if k > start:
            covered += big_q[k] - big_q[start]
        else:
            k += 1  # a lone step between two runs of steps
    print("%s: heat load against Simpson's rule of the heating rates: "
          "%.2e relative (at t = %.4f s) over %d pairs, %.1f %% of the "
          "%.6e J/m^2"
          % (label, worst, where, pairs, 100 * covered / big_q[-1],
             big_q[-1]))
    check(pairs > 300 and covered > 0.9 * big_q[-1] and worst <= bound,
          "%s: the heat load is the integral of the heating rate (to %.0e)"
          % (label, bound))
    return worst


# The shipped corner, with a centre-of-mass shift.
area = v["mass.heated_area"][0]
d, _ = nt.run(config, ["mass.cm_shift=%r ft" % CM_SHIFT_FT], columns=COLS,
              every_step=True)
m, f = against_formulas("steep-low", d, area)
print("steep-low: %d rows, mass %.6f -> %.6f kg (f = %.3f at the ground)"
      % (len(d["time"]), d["mass"][0], d["mass"][-1], f[-1]))
check(d["mass"][0] == M0 and 0.1 < f[-1] < 1,
      "steep-low: the mass starts at [vehicle]'s and ablates part of the "
      "shield")
check(np.all(np.diff(d["mass"]) <= 0) and np.all(np.diff(d["heat_load"]) >= 0),
      "steep-low: the heat load grows and the mass falls")
# RK4 and Simpson's rule are both of order 4: they differ by some 1e-8
# at the config's 1/16 s (the centre-of-mass shift stirs the attitude,
# so the heating, more than without), and several times less at 1/32 s
# (8 times: near the ground the steps are not yet small enough for 16);
# a heat load integrated from anything but the heating rate would not
# come closer.
w16 = simpson(d, "steep-low", 2e-8)
d32, _ = nt.run(config, ["mass.cm_shift=%r ft" % CM_SHIFT_FT,
                         "policy.step=1/32 s"], columns=COLS, every_step=True)
against_formulas("steep-low at 1/32 s", d32, area)
w32 = simpson(d32, "steep-low at 1/32 s", w16 / 4)
print("steep-low: RK4's heat load and Simpson's rule 1/16 s -> 1/32 s: "
      "%.2e -> %.2e, %.1f times closer" % (w16, w32, w16 / w32))

# The minimum mass reached.
big = 100.0
d, out = nt.run(config, ["mass.cm_shift=%r ft" % CM_SHIFT_FT,
                         "mass.heated_area=%r ft^2" % big], columns=COLS +
                ["event_name"], every_step=True)
# The plugin's guard: the event shield-gone is located where the heat load
# is the one that leaves minimum_mass, so that no step straddles the kink.
q_gone = (M0 - M_MIN) * H_ABL / (big * FT * FT)
rows = [i for i, n in enumerate(d["event_name"]) if n == "shield-gone"]
check(len(rows) == 1, "minimum mass: one shield-gone event row")
if rows:
    q_ev = d["heat_load"][rows[0]]
    check(abs(q_ev - q_gone) <= 1e-9 * q_gone, "minimum mass: the event at "
          "heat load %.9e J/m^2, the floor's %.9e" % (q_ev, q_gone))
    with open(os.path.join(out, "summary.ini")) as f:
        check("[event.shield-gone]" in f.read(), "minimum mass: summary.ini "
              "lists the event")
free = M0 - big * FT * FT * d["heat_load"] / H_ABL
gone = np.nonzero(free <= M_MIN)[0]
check(len(gone) > 10, "minimum mass: %d rows past it" % len(gone))
if len(gone):
    first = gone[0]
    check(np.all(free[first:] <= M_MIN), "minimum mass: once reached, the "
          "formula stays below it")
    print("minimum mass reached at t = %.6f s, heat load %.6e J/m^2; %d rows "
          "before, %d after" % (d["time"][first], d["heat_load"][first],
                                first, len(d["time"]) - first))
    against_formulas("before the minimum", d, big, slice(0, first))
    after = slice(first, None)
    check(np.all(d["mass"][after] == d["mass"][first]) and
          abs(d["mass"][first] - M_MIN) <= 1e-12 * M_MIN,
          "minimum mass: the mass stops at minimum_mass (%.12g kg) and "
          "stays" % d["mass"][first])
    check(all(np.all(np.abs(d[c][after] - I_END[i]) <= 1e-12 * I_END[i])
              for i, c in enumerate(("Ixx", "Iyy", "Izz"))),
          "minimum mass: the inertia is end_inertia")
    check(np.all(np.abs(d["cm_x"][after] - CM_SHIFT_FT * FT) <= 1e-12),
          "minimum mass: cm_x is cm_shift")
    check(np.all(np.diff(d["heat_load"][first:]) >= 0) and
          d["heat_load"][-1] > d["heat_load"][first],
          "minimum mass: the heat load goes on (%.3e -> %.3e J/m^2)"
          % (d["heat_load"][first], d["heat_load"][-1]))
simpson(d, "minimum mass", 2e-8)

# Refusals: exit 2, before any flight, the message naming the key.
def refused(label, cfg, sets, words):
    out = nt.outdir()
    args = ["run", cfg, "-o", out]
    for s in sets:
        args += ["-s", s]
    p = nt.call(args, expect=None)
    msg = p.stderr.strip()
    print("%s: exit %d: %s" % (label, p.returncode, msg))
    check(p.returncode == 2 and all(w in msg for w in words) and
          not os.path.exists(os.path.join(out, "trajectory.csv")),
          "%s is refused before flying, naming %s" % (label, " and ".join(
              words)))


thesis = nt.config("configs/thesis/steep-low.ini")
no_nose = [s for s in ablation_overrides(12) if "nose_radius" not in s]
refused("ablation without a nose radius", thesis, no_nose,
        ["nose_radius", "ablation"])
p = nt.call(["check", thesis] + [x for s in no_nose for x in ("-s", s)],
            expect=None)
check(p.returncode == 2 and "nose_radius" in p.stderr,
      "nutate check refuses ablation without a nose radius too")
refused("ablation without a nose radius, area 0", thesis,
        [s for s in ablation_overrides(0) if "nose_radius" not in s],
        ["nose_radius"])
mass_slug = v["vehicle.mass"][0]
refused("minimum_mass equal to the vehicle's", config,
        ["mass.minimum_mass=%r slug" % mass_slug], ["minimum_mass"])
refused("minimum_mass above the vehicle's", config,
        ["mass.minimum_mass=%r slug" % (mass_slug * 1.2)], ["minimum_mass"])
refused("a zero end_inertia", config,
        ["mass.end_inertia=0 57.51 57.69 slug*ft^2"], ["end_inertia"])
refused("a negative end_inertia", config,
        ["mass.end_inertia=7.2 -57.51 57.69 slug*ft^2"], ["end_inertia"])
refused("end_inertia_products that make it not positive definite", config,
        ["mass.end_inertia_products=30 0 0 slug*ft^2"], ["end_inertia"])
finish("mass loss")
