#!/usr/bin/python3
"""A shield that does not ablate is the [vehicle] body to the last bit.

  zero_rate.py NUTATE SOURCE_ROOT

1. `nutate regress configs/regress/all.ini` (every shipped plugin on the
   thesis corners) flown plain, its results kept as baselines in a
   scratch directory (--update-all), then flown again with a nose radius
   and an ablation plugin of heated area 0: every combination's result
   line is the same (ignoring the timing of the summary line), and every
   combination that flew is `identical` to the plain flight (no quantity
   differs in any bit regress compares).
2. `nutate run configs/thesis/steep-low.ini` plain and with those
   overrides, a row at every step: trajectory.csv byte for byte.
   So does [mass] plugin = constant-mass, with or without a nose radius,
   and configs/splitting/strang-steep-low.ini with strang and yoshida.
3. The same with a heated area of 1 ft^2 differs (the test can fail).
"""
import os
import re
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from masslib import Nutate, ablation_overrides, check, finish  # noqa: E402

nt = Nutate(sys.argv)
manifest = nt.config("configs/regress/all.ini")
steep = nt.config("configs/thesis/steep-low.ini")
zero = ablation_overrides(0)
some = ablation_overrides(1)


def sets(overrides):
    out = []
    for s in overrides:
        out += ["-s", s]
    return out


def results(text):
    """The combination lines, and the summary line without its timing."""
    lines, summary = {}, None
    for line in text.splitlines():
        m = re.match(r"^(\S+\+\S+)\s+(\S+)\s", line)
        if m:
            lines[m.group(1)] = line.rstrip()
        elif re.match(r"^\d+ combinations:", line):
            summary = re.sub(r"; [0-9.]+ s(;.*)?$", "", line.strip())
    return lines, summary


# 1. regress: plain, into scratch baselines, then the overrides.
base = nt.outdir("baselines")
os.makedirs(base)
# Against the committed baselines (which other work may move: the exit
# status is compared, not required to be 0).
plain_run = nt.call(["regress", manifest], expect=None)
nt.call(["regress", manifest, "--baselines", base, "--update-all"])
over_run = nt.call(["regress", manifest] + sets(zero), expect=None)
plain, over = plain_run.stdout, over_run.stdout
check(plain_run.returncode == over_run.returncode,
      "regress exits %d plain and %d with area 0"
      % (plain_run.returncode, over_run.returncode))
again = nt.call(["regress", manifest, "--baselines", base] + sets(zero))
plain_lines, plain_summary = results(plain)
over_lines, over_summary = results(over)
print("plain:    " + str(plain_summary))
print("area 0:   " + str(over_summary))
check(len(plain_lines) > 100 and plain_summary is not None,
      "regress flies %d combinations" % len(plain_lines))
check(plain_lines.keys() == over_lines.keys(),
      "the same combinations with the overrides")
differ = [k for k in plain_lines if plain_lines[k] != over_lines.get(k)]
for k in differ[:5]:
    print("  plain:  " + plain_lines[k])
    print("  area 0: " + str(over_lines.get(k)))
check(not differ, "every combination's result line is unchanged by a "
      "zero ablation rate (%d differ)" % len(differ))
check(plain_summary == over_summary, "the summary lines agree")
# Against the plain flights themselves: every combination identical.
again_lines, again_summary = results(again.stdout)
print("against the plain flights: " + str(again_summary))
statuses = {}
not_same = []
for k, line in again_lines.items():
    status = line.split()[1]
    statuses[status] = statuses.get(status, 0) + 1
    if not (line.endswith(" identical") or line.endswith(" as the baseline")):
        not_same.append(line)
for line in not_same[:5]:
    print("  " + line)
check(len(again_lines) == len(plain_lines) and not not_same,
      "every combination flown with area 0 is identical to its plain "
      "flight (%s; %d not)" % (statuses, len(not_same)))

# 2. nutate run, a row at every step, default columns.
cols_plain, d_plain = nt.run(steep, every_step=True, units="imperial")
_, d_zero = nt.run(steep, zero, every_step=True, units="imperial")
_, d_some = nt.run(steep, some, every_step=True, units="imperial")
a = open(os.path.join(d_plain, "trajectory.csv"), "rb").read()
b = open(os.path.join(d_zero, "trajectory.csv"), "rb").read()
c = open(os.path.join(d_some, "trajectory.csv"), "rb").read()
print("steep-low: %d rows, %d bytes" % (len(cols_plain["time"]), len(a)))
check(len(cols_plain["time"]) > 600 and a == b,
      "steep-low: trajectory.csv of area 0 is byte for byte the plain one")

# The constant-mass plugin named explicitly, with and without a nose
# radius (a heat load integrated that nothing reads): the same bytes.
for label, extra in (("constant-mass", []),
                     ("constant-mass with a nose radius",
                      ["vehicle.nose_radius=0.5 ft"])):
    _, d_const = nt.run(steep, ["mass.plugin=constant-mass"] + extra,
                        every_step=True, units="imperial")
    check(open(os.path.join(d_const, "trajectory.csv"), "rb").read() == a,
          "steep-low: %s writes the plain trajectory.csv" % label)

# The splitting integrators (not in all.ini): strang and yoshida on
# free-rigid-body, whose free flow takes the body of the step's middle.
split = nt.config("configs/splitting/strang-steep-low.ini")
for integrator in ("strang", "yoshida"):
    base_sets = ["simulation.integrator=" + integrator]
    _, d1 = nt.run(split, base_sets, every_step=True, units="imperial")
    _, d2 = nt.run(split, base_sets + zero, every_step=True, units="imperial")
    _, d3 = nt.run(split, base_sets + some, every_step=True, units="imperial")
    s1, s2, s3 = (open(os.path.join(x, "trajectory.csv"), "rb").read()
                  for x in (d1, d2, d3))
    check(s1 == s2 and s1 != s3, "strang-steep-low with %s: area 0 writes the "
          "plain trajectory.csv byte for byte, 1 ft^2 does not" % integrator)

# 3. A nonzero area changes them.
check(a != c, "steep-low: an area of 1 ft^2 changes trajectory.csv")
some_run = nt.call(["regress", manifest, "--baselines", base] + sets(some),
                   expect=None)
some_lines, some_summary = results(some_run.stdout)
moved = sum(1 for line in some_lines.values()
            if not (line.endswith(" identical")
                    or line.endswith(" as the baseline")))
print("area 1 ft^2 against the plain flights: " + str(some_summary))
check(moved > len(some_lines) // 2,
      "an area of 1 ft^2 moves %d of %d combinations" % (moved,
                                                          len(some_lines)))
finish("zero ablation rate")
