#!/usr/bin/env python3
"""report.py - the tables and plots of the peers benchmark (run.sh calls it).

    report.py RESULTS_DIR [--no-docs]

Reads RESULTS_DIR/{peers,monolithic,nutate,callgrind}.csv, machine.txt and
the callgrind annotations that run.sh left there; writes RESULTS_DIR/peers.md
(the section), the gnuplot data and script, the PNGs under
docs/performance/, and replaces the "## Peers" section of
docs/performance.md (up to the next "## " heading; appended when absent).
Standard library only.
"""
import csv
import math
import os
import re
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
CORNERS = ["steep-low", "steep-high", "shallow-low", "shallow-high"]
PEER_TOOLS = ("gsl", "cvode", "arkode")
THRESHOLDS = (1.0, 0.01)
FLOOR = 1e-5  # ft: errors plotted no lower (the reference is given to 1e-4 ft)

METHOD_LABEL = {
    ("gsl", "rk4"): "GSL rk4 (fixed step)",
    ("gsl", "rkf45"): "GSL rkf45",
    ("gsl", "rkck"): "GSL rkck",
    ("gsl", "rk8pd"): "GSL rk8pd",
    ("gsl", "msadams"): "GSL msadams",
    ("cvode", "adams"): "CVODE Adams, fixed point",
    ("arkode", "dp5"): "ARKODE ERK Dormand-Prince 5(4)",
    ("arkode", "verner6"): "ARKODE ERK Verner 6(5)",
    ("arkode", "fehlberg8"): "ARKODE ERK Fehlberg 8(7)",
    ("plain-c", "rk4"): "plain C loop, RK4 (fixed step)",
    ("nutate", "rk4"): "nutate rk4 (fixed step)",
    ("nutate", "dopri5"): "nutate dopri5",
    ("nutate", "dop853"): "nutate dop853",
    ("nutate-api", "rk4"): "nutate library rk4 (fixed step)",
    ("nutate-api", "dopri5"): "nutate library dopri5",
    ("nutate-api", "dop853"): "nutate library dop853",
}
FORM_SHORT = {"quaternion": "quat", "angular-momentum": "angmom"}


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s, default=math.nan):
    try:
        return float(s)
    except (TypeError, ValueError):
        return default


def label(tool, method, form):
    if form in ("schedule", "splitting"):
        who = {"plain-c": "plain C loop",
               "nutate-api": "nutate library"}.get(tool, "nutate")
        return "%s %s: %s" % (who, form, method)
    base = METHOD_LABEL.get((tool, method), "%s %s" % (tool, method))
    return "%s, %s" % (base, FORM_SHORT.get(form, form))


class Series:
    def __init__(self, tool, method, form, kind):
        self.tool, self.method, self.form, self.kind = tool, method, form, kind
        self.rows = []

    @property
    def key(self):
        return (self.tool, self.method, self.form)

    @property
    def name(self):
        return label(self.tool, self.method, self.form)

    @property
    def peer(self):
        return self.tool in PEER_TOOLS

    def ordered(self):
        """Loosest first: tolerances and steps from large to small."""
        return sorted(self.rows, key=lambda r: -num(r["param"]))

    def within(self, thr):
        """The cheapest setting from which on every stricter one lands
        within thr ft (a lucky loose setting does not count), or None."""
        rows = self.ordered()
        good = [r["status"] == "ok" and num(r["err_ft"], math.inf) <= thr
                for r in rows]
        for i in range(len(rows)):
            if all(good[i:]):
                return rows[i]
        return None

    def tightest(self):
        ok = [r for r in self.ordered() if r["status"] == "ok"]
        return ok[-1] if ok else None


def load(results):
    rows = (read_csv(os.path.join(results, "peers.csv")) +
            read_csv(os.path.join(results, "monolithic.csv")) +
            read_csv(os.path.join(results, "nutate.csv")))
    by_corner = {c: {} for c in CORNERS}
    for r in rows:
        if r["corner"] not in by_corner:
            continue
        k = (r["tool"], r["method"], r["formulation"])
        s = by_corner[r["corner"]].setdefault(
            k, Series(r["tool"], r["method"], r["formulation"], r["kind"]))
        s.rows.append(r)
    return by_corner


def order_key(s):
    group = 0 if s.peer else (1 if s.tool == "plain-c" else 2)
    return (group, s.form in ("schedule", "splitting"), s.name)


def ms(r):
    return "%.3g" % (1e3 * num(r["wall_s"]))


def cell(r):
    if r is None:
        return "-"
    return "%d (%s ms)" % (int(num(r["rhs"])), ms(r))


def param_text(s, r):
    if r is None or s.kind == "point":
        return ""
    p = num(r["param"])
    if s.kind == "scale":
        return "the band steps x%.3g" % p
    if s.kind == "step":
        n = 1 / p
        if p < 1 and abs(n - round(n)) < 1e-6 * n:
            return "1/%d s" % round(n)
        return "%.3g s" % p
    return "%.2g" % p


# ---- the tables ----------------------------------------------------------------

def cost_table(by_corner, thr):
    series = {}
    for c in CORNERS:
        for k, s in by_corner[c].items():
            if s.tool != "nutate-api":  # the same evaluations as nutate's
                series.setdefault(k, s)
    lines = ["| method | " + " | ".join(CORNERS) + " |",
             "|---|" + "---:|" * len(CORNERS)]
    for s0 in sorted(series.values(), key=order_key):
        cells = []
        for c in CORNERS:
            s = by_corner[c].get(s0.key)
            r = s.within(thr) if s else None
            txt = cell(r)
            if r is not None and param_text(s, r):
                txt += " at " + param_text(s, r)
            cells.append(txt)
        lines.append("| %s | %s |" % (s0.name, " | ".join(cells)))
    return "\n".join(lines)


def best(by_corner, corner, pred, thr, key):
    cands = []
    for s in by_corner[corner].values():
        if not pred(s):
            continue
        r = s.within(thr)
        if r is not None:
            cands.append((key(r), s, r))
    return min(cands, key=lambda x: x[0]) if cands else None


def ratio_table(by_corner, thr, tool="nutate"):
    """nutate's best (tool: "nutate", the program with its trajectory
    rows, or "nutate-api", the library without output) against the
    peers'."""
    lines = ["| corner | nutate's best (RHS evaluations, wall) | best peer "
             "(RHS evaluations, wall) | evaluations: nutate / peer | wall: "
             "nutate / peer | fastest peer by wall | wall: nutate's fastest / "
             "fastest peer |",
             "|---|---|---|---:|---:|---|---:|"]
    summary = {}
    for c in CORNERS:
        ev = lambda r: num(r["rhs"])
        wall = lambda r: num(r["wall_s"])
        n = best(by_corner, c, lambda s: s.tool == tool, thr, ev)
        p = best(by_corner, c, lambda s: s.peer, thr, ev)
        nw = best(by_corner, c, lambda s: s.tool == tool, thr, wall)
        pw = best(by_corner, c, lambda s: s.peer, thr, wall)
        if not (n and p and nw and pw):
            lines.append("| %s | - | - | - | - | - | - |" % c)
            continue
        er = num(n[2]["rhs"]) / num(p[2]["rhs"])
        wr = num(n[2]["wall_s"]) / num(p[2]["wall_s"])
        fr = num(nw[2]["wall_s"]) / num(pw[2]["wall_s"])
        summary[c] = (n, p, er, wr, nw, pw, fr)
        lines.append("| %s | %s: %s | %s: %s | %.3f | %.3f | %s: %s ms "
                     "(nutate: %s, %s ms) | %.3f |" % (
                         c, n[1].name, cell(n[2]), p[1].name, cell(p[2]),
                         er, wr, pw[1].name, ms(pw[2]), nw[1].name,
                         ms(nw[2]), fr))
    return "\n".join(lines), summary


def winners(by_corner):
    """The fastest nutate library run and the fastest peer by the sweeps'
    wall times, per threshold and corner: [(thr, corner, nutate, peer)],
    each a best() triple."""
    out = []
    wall = lambda r: num(r["wall_s"])
    for thr in (1.0, 0.01):
        for c in CORNERS:
            nw = best(by_corner, c, lambda s: s.tool == "nutate-api", thr,
                      wall)
            pw = best(by_corner, c, lambda s: s.peer, thr, wall)
            if nw and pw:
                out.append((thr, c, nw, pw))
    return out


def print_winners(by_corner):
    """run.sh's side by side: one line per pair, tab-separated: threshold,
    corner, peer, formulation, parameter, how to fly nutate's run."""
    for thr, c, nw, pw in winners(by_corner):
        print("\t".join(("%g" % thr, c, "%s-%s" % (pw[1].tool, pw[1].method),
                         pw[1].form, pw[2]["param"], nw[2]["note"])))


def side_by_side_table(by_corner, results):
    """The winners flown again flight for flight (pairs.csv), and whether
    the goals hold: nutate at most 0.5 of the peer's wall time within 1 ft,
    at most 1 within 0.01 ft, by the median over the rounds."""
    pairs = {(num(r["threshold_ft"]), r["corner"]): r for r in
             read_csv(os.path.join(results, "pairs.csv"))}
    lines = ["| within | corner | nutate library | fastest peer | fastest "
             "flights, nutate / peer | ratio of the fastest | median of "
             "the rounds' ratios (rounds) | goal |",
             "|---|---|---|---|---:|---:|---:|---|"]
    verdicts = []
    for thr, c, nw, pw in winners(by_corner):
        r = pairs.get((thr, c))
        name = lambda b: b[1].name + (" at " + param_text(b[1], b[2])
                                      if param_text(b[1], b[2]) else "")
        if not r or not r.get("median_ratio"):
            lines.append("| %g ft | %s | %s | %s | - | - | - | - |" % (
                thr, c, name(nw), name(pw)))
            continue
        goal = 0.5 if thr == 1.0 else 1.0
        med = num(r["median_ratio"])
        verdicts.append(med <= goal)
        lines.append("| %g ft | %s | %s | %s | %.1f / %.1f us | %.3f | "
                     "%.3f (%d) | %s |" % (
                         thr, c, name(nw), name(pw),
                         1e6 * num(r["nutate_wall_s"]),
                         1e6 * num(r["peer_wall_s"]),
                         num(r["fastest_ratio"]), med,
                         int(num(r["rounds"])),
                         "met (at most %g)" % goal if med <= goal else
                         "not met (at most %g)" % goal))
    return "\n".join(lines), verdicts


def agreement_table(by_corner):
    """Every method at its strictest setting against the spec's table."""
    lines = ["| corner | methods | strictest setting | largest impact-position "
             "error (ft) | largest \\|t(100,000 ft) - ref\\| (s) | largest "
             "\\|t(impact) - ref\\| (s) | largest \\|speed - ref\\| (ft/s) |",
             "|---|---:|---|---:|---:|---:|---:|"]
    sys.path.insert(0, os.path.dirname(__file__))
    refs = reference_values()
    for c in CORNERS:
        for group, pred in (("peers", lambda s: s.peer),
                            ("nutate", lambda s: s.tool == "nutate" and
                             s.kind in ("step", "tol")),
                            ("plain C", lambda s: s.tool == "plain-c" and
                             s.kind != "point")):
            tight = [s.tightest() for s in by_corner[c].values() if pred(s)]
            tight = [r for r in tight if r is not None]
            if not tight:
                continue
            t100, timp, spd = refs[c]
            kinds = sorted({"tol %.0e" % num(r["param"]) if r["kind"] == "tol"
                            else "step 1/%d s" % round(1 / num(r["param"]))
                            for r in tight})
            lines.append("| %s | %d %s | %s | %.2e | %.1e | %.1e | %.1e |" % (
                c, len(tight), group, ", ".join(kinds),
                max(num(r["err_ft"]) for r in tight),
                max(abs(num(r["t100k"]) - t100) for r in tight),
                max(abs(num(r["t_impact"]) - timp) for r in tight),
                max(abs(num(r["speed"]) - spd) for r in tight)))
    return "\n".join(lines)


def reference_values():
    text = open(os.path.join(os.path.dirname(__file__), "model.h")).read()
    out = {}
    for c in CORNERS:
        m = re.search(r'\{ "%s", [^,]+, [^,]+, ([\d.]+), ([\d.]+), ([\d.]+),'
                      % re.escape(c), text)
        out[c] = tuple(float(x) for x in m.groups())
    return out


# ---- callgrind -------------------------------------------------------------------

LINE = re.compile(r"^\s*([\d,]+)\s+(?:\(\s*[\d.]+%\)\s+)?(\S.*?)\s*$")
LIBM = re.compile(r"^(?:__)?(atan2|sincos|sin|cos|tan|asin|acos|atan|hypot|"
                  r"exp2|exp|log|pow|sqrt)(?:_fma|_avx2|_sse2)?"
                  r"(?:@@GLIBC_[\d.]+)?$")


def annotate(path):
    """[(file, function, object, Ir)] from a callgrind_annotate listing."""
    out = []
    if not os.path.exists(path):
        return out
    started = False
    for line in open(path, errors="replace"):
        if "file:function" in line:
            started = True
            continue
        m = LINE.match(line) if started else None
        if not m:
            if started and out and not line.strip():
                break
            continue
        name, obj = m.group(2), ""
        if " [" in name:
            name, obj = name.split(" [", 1)
            obj = os.path.basename(obj.rstrip("]"))
        fl, fn = name.split(":", 1) if ":" in name else ("", name)
        out.append((fl, fn.split("'")[0], obj, int(m.group(1).replace(",", ""))))
    return out


def inclusive(entries, fn):
    """Inclusive cost of fn: the largest of its entries (callgrind_annotate
    lists a function once per spelling of its file)."""
    return max([ir for (_, f, _, ir) in entries if f == fn] or [0])


def area(fl, fn, obj, homes):
    """Where a self cost belongs: the math library, the C library, or the
    source file the function is defined in."""
    if obj.startswith("libc") or re.search(r"stdio|stdlib|string|libio", fl):
        return "libc (formatted output, copies)"
    if "sysdeps" in fl or "/math/" in fl or obj.startswith("libm"):
        m = LIBM.match(fn.replace("__ieee754_", ""))
        return "libm " + (m.group(1) if m else fn)
    home = homes.get(fn, fl)
    return os.path.basename(home) or "?"


def by_area(entries):
    homes = {}
    for fl, fn, obj, ir in entries:
        if fl.endswith(".c"):
            homes.setdefault(fn, fl)
    out = {}
    for fl, fn, obj, ir in entries:
        k = area(fl, fn, obj, homes)
        out[k] = out.get(k, 0) + ir
    return out


def libm_calls(path):
    """Calls of each math function, from the callgrind output file."""
    names, calls, callee = {}, {}, None
    if not os.path.exists(path):
        return calls
    for line in open(path, errors="replace"):
        m = re.match(r"^c?fn=\((\d+)\)(?: (.*))?$", line.rstrip("\n"))
        if m:
            if m.group(2):
                names[m.group(1)] = m.group(2)
            if line.startswith("cfn="):
                callee = names.get(m.group(1))
            continue
        if line.startswith("calls=") and callee:
            lm = LIBM.match(callee)
            if lm:
                n = int(line.split("=", 1)[1].split()[0])
                calls[lm.group(1)] = calls.get(lm.group(1), 0) + n
    return calls


def count_rows(results, run):
    path = os.path.join(results, run, "trajectory.csv")
    if not os.path.exists(path):
        return 0
    return max(0, sum(1 for _ in open(path)) - 1)


def fmt(x):
    return "{:,}".format(round(x))


def flow_per_assembly(results):
    """What the strang flight's free flows cost against its force
    assemblies (one of each a step, the events' few more apart), from the
    flight at a sixteenth of its band steps: inclusive, NaN without it."""
    inc = annotate(os.path.join(results,
                                "annotate-nutate-strang-16-inclusive.txt"))
    flow, rates = inclusive(inc, "free_flow"), inclusive(inc, "split_rates")
    return flow / rates if rates else math.nan


def callgrind_section(results):
    rows = {r["run"]: r for r in read_csv(os.path.join(results, "callgrind.csv"))}
    if not all(k in rows for k in ("nutate", "nutate-quiet", "mono")):
        return "(callgrind results missing)", None
    per = {}
    for k, r in rows.items():
        ir, st, ev = (num(r["instructions"]), num(r["steps"]),
                      num(r["rhs_evaluations"]))
        per[k] = (ir, st, ev, ir / st, ir / ev)
    mono = per["mono"][3]
    lines = ["| run | instructions | RK4 steps | RHS evaluations | instructions "
             "per step | instructions per evaluation | per step against the "
             "monolithic loop |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    names = {"nutate": "nutate run (a trajectory row every 1 s, as configured)",
             "nutate-quiet": "nutate run `-s 'output.interval=1000 s'` "
                             "(rows only at the events)",
             "mono": "monolithic loop (tests/bench/peers/monolithic.c)",
             "nutate-am": "angular-momentum: nutate run "
                          "`configs/formulations/angular-momentum-steep-low.ini"
                          " -s 'policy.step=1/16 s' -s 'output.interval=1000 s'`",
             "mono-am": "angular-momentum: monolithic loop "
                        "(`monolithic steep-low angular-momentum 0.0625`)"}
    base = {"nutate": "mono", "nutate-quiet": "mono", "mono": None,
            "nutate-am": "mono-am", "mono-am": None}
    for k in ("nutate", "nutate-quiet", "mono", "nutate-am", "mono-am"):
        if k not in per:
            continue
        ir, st, ev, ps, pe = per[k]
        b = base[k]
        lines.append("| %s | %s | %d | %d | %s | %s | %s |" % (
            names[k], fmt(ir), st, ev, fmt(ps), fmt(pe),
            "1 (baseline)" if b is None else "%.2fx (+%.0f%%)" % (
                ps / per[b][3], 100 * (ps / per[b][3] - 1))))
    table = "\n".join(lines)

    inc = annotate(os.path.join(results, "annotate-nutate-quiet-inclusive.txt"))
    selfq = annotate(os.path.join(results, "annotate-nutate-quiet-self.txt"))
    selfm = annotate(os.path.join(results, "annotate-mono-self.txt"))
    _, st_n, ev_n, _, _ = per["nutate-quiet"]
    _, st_m, ev_m, _, _ = per["mono"]

    # 1. nutate's step, inclusive.
    # the whole flight: the function callgrind collects under (fly() and
    # the step's checks are inlined into it)
    fly = inclusive(inc, "nt_simulate")
    attempt = inclusive(inc, "sim_attempt")
    # the unmodified formulation's state is the canonical one (ABI 1.8):
    # its evaluations are sim_canonical_rhs
    rhs = inclusive(inc, "sim_rhs") + inclusive(inc, "sim_canonical_rhs")
    parts = [
        ("the whole flight (`nt_simulate`), per step", fly),
        ("RK4 steps, event re-steps included (`sim_attempt` -> `rk4.c:step`)",
         attempt),
        ("of which %.2f evaluations through the framework "
         "(`sim_canonical_rhs`: the state is the canonical one)" %
         (ev_n / st_n), rhs),
        ("of which `nt_rates_eval` (physics.c with both plugin calls)",
         inclusive(inc, "nt_rates_eval")),
        ("the rest: checks after each step and the flight's setup "
         "(`nt_simulate` minus `sim_attempt`: guards' environment, "
         "`diverged`, output, formulation check)",
         fly - attempt),
        ("`nt_environment_eval` wherever called (rhs and step checks)",
         inclusive(inc, "nt_environment_eval")),
        ("`nt_geodetic_from_fixed` (latitude, longitude, altitude)",
         inclusive(inc, "nt_geodetic_from_fixed")),
        ("`to_canonical` (evaluation.c's `canonical_of` and the "
         "formulation's)", inclusive(inc, "canonical_of")),
    ]
    glines = ["| nutate, `-s 'output.interval=1000 s'` (inclusive) | "
              "instructions per step | per evaluation |", "|---|---:|---:|"]
    for text, v in parts:
        if v:
            glines.append("| %s | %s | %s |" % (text, fmt(v / st_n),
                                                fmt(v / ev_n)))
    glines.append("| monolithic loop: the whole flight (`mono_fly`) | %s | %s |"
                  % (fmt(per["mono"][0] / st_m), fmt(per["mono"][0] / ev_m)))
    where = "\n".join(glines)

    # 2. self costs by area, per step.
    an, am = by_area(selfq), by_area(selfm)
    # ties by name: a set's order changes from run to run
    keys = sorted(set(an) | set(am), key=lambda k: (-(an.get(k, 0) +
                                                       am.get(k, 0)), k))
    alines = ["| self cost in | nutate per step | monolithic per step |",
              "|---|---:|---:|"]
    for k in keys:
        a, b = an.get(k, 0) / st_n, am.get(k, 0) / st_m
        if a < 20 and b < 20:
            continue
        alines.append("| %s | %s | %s |" % (k, fmt(a), fmt(b)))
    alines.append("| all | %s | %s |" % (fmt(sum(an.values()) / st_n),
                                          fmt(sum(am.values()) / st_m)))
    areas = "\n".join(alines)

    # 3. math-library calls per evaluation.
    cn = libm_calls(os.path.join(results, "callgrind.nutate-quiet"))
    cm = libm_calls(os.path.join(results, "callgrind.mono"))
    clines = ["| math function | nutate calls per evaluation | monolithic "
              "calls per evaluation |", "|---|---:|---:|"]
    for k in sorted(set(cn) | set(cm), key=lambda k: (-cn.get(k, 0), k)):
        clines.append("| `%s` | %.2f | %.2f |" % (k, cn.get(k, 0) / ev_n,
                                                  cm.get(k, 0) / ev_m))
    calls = "\n".join(clines)

    # 4. the strang flight, when measured
    strang = ""
    if all(k in per for k in ("nutate-strang", "nutate-strang-bare",
                              "mono-strang")):
        # (run, its name, its baseline run, what the baseline reads)
        srows = [
            ("nutate-strang", "nutate run `-s 'output.interval=1000 s'` "
             "(a trajectory row at each event)", "mono-strang",
             "1 (baseline)"),
            ("nutate-strang-bare", "nutate, the flight alone "
             "(`bench_throughput`, no observer: no rows written)",
             "mono-strang", "1 (baseline)"),
            ("mono-strang", "monolithic strang loop (`monolithic steep-low "
             "strang bands`)", "mono-strang", "1 (baseline)")]
        if "nutate-strang-16" in per and "mono-strang-16" in per:
            # the events spread over many steps: a step's own cost
            srows += [
                ("nutate-strang-16", "nutate, the flight alone at a "
                 "sixteenth of every band's step", "mono-strang-16",
                 "1 (its baseline)"),
                ("mono-strang-16", "monolithic strang loop at a sixteenth "
                 "(`... strang bands 0.0625`)", "mono-strang-16",
                 "1 (its baseline)")]
        slines = ["| run | instructions | strang steps | force assemblies | "
                  "instructions per step | per step against the monolithic "
                  "loop |", "|---|---:|---:|---:|---:|---:|"]
        for k, name, base, base_text in srows:
            ir, st, ev, ps, pe = per[k]
            slines.append("| %s | %s | %d | %d | %s | %s |" % (
                name, fmt(ir), st, ev, fmt(ps),
                base_text if k == base else "%.2fx" % (ps / per[base][3])))
        strang = ("\n\nThe strang flight of "
                  "`configs/splitting/strang-steep-low.ini` (8 s above "
                  "160,000 ft, 2 s to 100,000 ft, 0.5 s to 50,000 ft, 0.25 s "
                  "below; `--toggle-collect=nt_simulate`, and "
                  "`--toggle-collect=mono_strang_fly` on the monolithic "
                  "loop, which flies the same Strang kick-drift-kick with "
                  "the same free flow, `torque_free.h` called directly, and "
                  "the same events):\n\n" + "\n".join(slines))

    libm = lambda d: sum(v for k, v in d.items() if k.startswith("libm"))
    facts = {
        "overhead": per["nutate-quiet"][3] / mono - 1,
        "overhead_rows": per["nutate"][3] / mono - 1,
        "per_step_n": per["nutate-quiet"][3], "per_step_m": mono,
        "per_eval_n": rhs / ev_n if rhs else math.nan,
        "per_eval_m": per["mono"][4],
        "checks": (fly - attempt) / st_n,
        "libm_n": libm(an) / ev_n, "libm_m": libm(am) / ev_m,
        "calls_n": sum(cn.values()) / ev_n, "calls_m": sum(cm.values()) / ev_m,
        "geodetic_eval": inclusive(inc, "nt_geodetic_from_fixed") / ev_n,
        "canon_eval": inclusive(inc, "canonical_of") / ev_n,
        "mono_eval": (sum(am.values()) - am.get("monolithic.c", 0)) / ev_m,
        "evals_per_step": ev_n / st_n,
        "am": ((per["nutate-am"][3], per["mono-am"][3])
               if "nutate-am" in per and "mono-am" in per else None),
        "rows": per["nutate"][3] - per["nutate-quiet"][3],
        "row_cost": (per["nutate"][0] - per["nutate-quiet"][0]) /
                    max(1, count_rows(results, "cg-nutate") -
                        count_rows(results, "cg-nutate-quiet")),
        "rows_per_flight": count_rows(results, "cg-nutate"),
        "flow_per_assembly": flow_per_assembly(results),
        "fly": fly / st_n,
        "areas_n": {k: v / st_n for k, v in an.items()},
        "calls_per_eval": {k: v / ev_n for k, v in cn.items()},
        "mono_calls_per_eval": {k: v / ev_m for k, v in cm.items()},
    }
    return (table + strang +
            "\n\nWhere nutate's instructions go (the RK4 flight):\n\n" +
            where +
            "\n\nSelf costs by source file (nutate's core and plugins; "
            "the monolithic loop is all `model.h` and `monolithic.c`) and by "
            "math function:\n\n" + areas +
            "\n\nMath-library calls (from the call counts in the callgrind "
            "output):\n\n" + calls), facts


# ---- the plots -------------------------------------------------------------------

FORMS = (("quaternion", "unmodified formulation"),
         ("angular-momentum", "angular-momentum formulation"))


def plots(by_corner, results, docs_dir):
    """Two PNGs (evaluations, wall time): rows = formulations, columns =
    corners; the single points (nutate's schedules, the plain C strang
    loop) and nutate's swept splittings drawn in both rows."""
    data = os.path.join(results, "peers-plot.dat")
    series = {}
    for c in CORNERS:
        for k, s in by_corner[c].items():
            if s.tool != "nutate-api":  # the same evaluations as nutate's
                series.setdefault(k, s)
    ordered = sorted(series.values(), key=order_key)
    blocks = []
    with open(data, "w") as f:
        idx = 0
        for c in CORNERS:
            for s0 in ordered:
                s = by_corner[c].get(s0.key)
                pts = [r for r in (s.ordered() if s else [])
                       if r["status"] == "ok"]
                f.write("# %s: %s\n" % (c, s0.name))
                if not pts:
                    f.write("nan nan nan\n")
                for r in pts:
                    f.write("%.6g %d %.6g\n" % (max(num(r["err_ft"]), FLOOR),
                                                 int(num(r["rhs"])),
                                                 1e3 * num(r["wall_s"])))
                f.write("\n\n")
                blocks.append((c, s0, idx))
                idx += 1
    colors = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
              "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
              "#000000", "#aa0000", "#0000aa", "#00aa00"]
    methods = []
    for s in ordered:
        if s.kind != "point" and (s.tool, s.method) not in methods:
            methods.append((s.tool, s.method))
    points = [s for s in ordered if s.kind == "point"]

    def style(s):
        if s.kind == "point":
            i = points.index(s)
            return "with points pt %d ps 2.4 lw 2 lc rgb '%s'" % (
                [5, 7, 9, 11, 13, 4, 6, 8, 10, 12][i % 10],
                ["#000000", "#d62728", "#1f77b4", "#2ca02c", "#ff7f0e",
                 "#9467bd", "#8c564b", "#e377c2"][i % 8])
        i = methods.index((s.tool, s.method))
        lw = 3.5 if s.tool == "nutate" else (2.5 if s.tool == "plain-c" else 1.5)
        pt = 7 if s.tool == "nutate" else (5 if s.tool == "plain-c" else 6)
        return "with linespoints lw %g ps 0.7 pt %d lc rgb '%s'" % (
            lw, pt, colors[i % len(colors)])

    outs = []
    for what, col, ylabel, png in (
            ("evaluations", 2, "right-hand-side evaluations",
             "peers-work-precision.png"),
            ("wall", 3, "wall time (ms; one run, shared machine)",
             "peers-work-precision-wall.png")):
        gp = os.path.join(results, "peers-%s.gp" % what)
        with open(gp, "w") as g:
            g.write("set terminal pngcairo size 2600,1500 font 'sans,11'\n")
            g.write("set output '%s'\n" % os.path.join(docs_dir, png))
            g.write("set multiplot layout 2,4 margins 0.04,0.80,0.06,0.93 "
                    "spacing 0.035,0.09 title 'Peers against nutate: %s to "
                    "land near the reference impact point (thick lines: "
                    "nutate; large markers: single points; those and the "
                    "splittings in both rows)' font 'sans,15'\n" %
                    ylabel)
            g.write("set logscale xy\nset grid\nset format x '10^{%L}'\n"
                    "set format y '10^{%L}'\n")
            g.write("set xrange [1e-5:1e4]\n")
            for ri, (form, ftitle) in enumerate(FORMS):
                for ci, c in enumerate(CORNERS):
                    g.write("set title '%s, %s'\n" % (c, ftitle))
                    g.write("set xlabel 'impact-position error (ft)'\n")
                    g.write("set ylabel '%s'\n" % (ylabel if ci == 0 else ""))
                    for n, x in ((1, 1), (2, 0.01)):
                        g.write("set arrow %d from %g, graph 0 to %g, graph 1 "
                                "nohead dt 3 lc rgb '#444444'\n" % (n, x, x))
                    if ci == 3:
                        g.write("set key at screen 0.995, screen %.3f right "
                                "top Left reverse font 'sans,10.5' spacing "
                                "1.1 box opaque\n" % (0.92 - 0.45 * ri))
                    else:
                        g.write("unset key\n")
                    cmds = []
                    for (bc, s, idx) in blocks:
                        if bc != c or not (s.form == form or
                                           s.kind == "point" or
                                           s.form == "splitting"):
                            continue
                        title = s.name.replace("'", "")
                        if s.kind != "point":
                            title = title.rsplit(", ", 1)[0]
                        cmds.append("'%s' index %d using 1:%d %s title '%s'" %
                                    (data, idx, col, style(s), title))
                    g.write("plot " + ", \\\n  ".join(cmds) + "\n")
            g.write("unset multiplot\n")
        subprocess.run(["gnuplot", gp], check=True)
        outs.append(png)
    return outs


# ---- the section --------------------------------------------------------------------

def machine(results):
    info = {}
    path = os.path.join(results, "machine.txt")
    if os.path.exists(path):
        for line in open(path):
            if "=" in line:
                k, v = line.rstrip("\n").split("=", 1)
                info[k] = v
    return info


def overhead_analysis(f):
    """Where the overhead goes, from the measured numbers."""
    a = f["areas_n"]
    extra = f["per_step_n"] - f["per_step_m"]
    ev_extra = (f["per_eval_n"] - f["mono_eval"]) * f["evals_per_step"]
    c = f["calls_per_eval"]
    cm = f["mono_calls_per_eval"]
    plug = sum(v for k, v in a.items() if k in ("thesis_cone.c",
                                                 "exponential.c",
                                                 "quaternion.c"))
    out = [
        "Where the %s extra instructions per step go (callgrind_annotate "
        "of the two runs; `build-peers/peers-results/annotate-*.txt`):" %
        fmt(extra),
        "",
        "* **The evaluations, about %s a step:** one evaluation through "
        "`sim_canonical_rhs()` costs %s instructions against %s for the "
        "loop's inlined right-hand side (the same physics). The "
        "difference is the framework around it: the plugins' query "
        "structs filled and every plugin output checked for finiteness, "
        "and the state copied as the canonical one and tested for "
        "finiteness (the unmodified formulation's state is the canonical "
        "one, plugin ABI 1.8, so neither of its calls is made; "
        "`canonical_of` maps the step ends, %s per evaluation). The "
        "geodetic latitude and longitude are computed only for plugins "
        "that read them (`nt_geodetic_from_fixed`: %s per evaluation "
        "here; the exponential atmosphere reads the altitude). `atan2` is "
        "called %.2f times per evaluation against %.2f, `hypot` %.2f "
        "against %.2f: `thesis-cone` promises `NT_AERO_NO_ANGLES` and "
        "takes the sines and cosines of the angle of attack and of "
        "theta_v from the air velocity, where the loop computes the "
        "angles and their sines as the spec writes them. The plugin "
        "calls themselves are cheap: all three "
        "plugins' own code is %s instructions per step." % (
            fmt(ev_extra), fmt(f["per_eval_n"]),
            fmt(f["mono_eval"]), fmt(f["canon_eval"]),
            fmt(f["geodetic_eval"]), c.get("atan2", 0), cm.get("atan2", 0),
            c.get("hypot", 0), cm.get("hypot", 0), fmt(plug)),
        "* **The checks after each step:** %s instructions per step "
        "where the loop computes one altitude (a `sqrt`). To test its "
        "guards (100,000 ft and the ground, both altitudes) the core maps "
        "the step's end to the canonical state once, for the guards, the "
        "divergence check and the event location together, and computes "
        "what the guards read (`nt_environment_guards`: for altitudes the "
        "position alone, |P| - R on a sphere; the attitude, the speed and "
        "the air only for guards that read them); then the policy, the "
        "formulation's check and the output interval are consulted." %
        fmt(f["checks"]),
        "* **The trajectory rows** of the configured 1 s interval add %s "
        "instructions per step on top (formatting each row's numbers); the "
        "loop writes nothing." % fmt(f["rows"]),
        "",
        "What would close more of the gap: the plugins' queries are "
        "filled field by field from the environment.",
    ]
    return "\n".join(out)


def identity(by_corner):
    """The monolithic loop against nutate, steep-low, 1/16 s, quaternion."""
    def row(tool):
        s = by_corner["steep-low"].get((tool, "rk4", "quaternion"))
        for r in (s.rows if s else []):
            if abs(num(r["param"]) - 0.0625) < 1e-12 and r["status"] == "ok":
                return r
        return None
    a, b = row("plain-c"), row("nutate")
    if not (a and b):
        return ""
    d = math.sqrt(sum((num(a[k]) - num(b[k])) ** 2 for k in "xyz"))
    text = (" The two fly the same trajectory: at 1/16 s with RK4 the "
            "monolithic loop lands %.1e ft from where `nutate run` lands, "
            "with %d evaluations against nutate's %d." % (
                d, int(num(a["rhs"])), int(num(b["rhs"]))))
    sa = by_corner["steep-low"].get(("plain-c", "strang", "splitting"))
    sb = by_corner["steep-low"].get(("nutate", "strang", "splitting"))
    ra = sa.rows[0] if sa and sa.rows else None
    # nutate's splitting is swept: its bands as configured are factor 1
    rb = next((r for r in (sb.rows if sb else []) if num(r["param"]) == 1),
              None)
    if ra and rb and ra["status"] == rb["status"] == "ok":
        d = math.sqrt(sum((num(ra[k]) - num(rb[k])) ** 2 for k in "xyz"))
        text += (" So do the two Strang splittings of "
                 "`configs/splitting/strang-steep-low.ini`: %.1e ft apart "
                 "(the rows print to 1e-6 ft), with %d force assemblies "
                 "against nutate's %d." % (d, int(num(ra["rhs"])),
                                            int(num(rb["rhs"]))))
    return text


def section(by_corner, results, pngs):
    m = machine(results)
    cg, facts = callgrind_section(results)
    rt1, summ = ratio_table(by_corner, 1.0)
    rt2, _ = ratio_table(by_corner, 0.01)
    rt1_api, _ = ratio_table(by_corner, 1.0, "nutate-api")
    rt2_api, _ = ratio_table(by_corner, 0.01, "nutate-api")
    out = []
    w = out.append
    w("## Peers")
    w("")
    w("What nutate costs beside what a C user would otherwise pick, measured "
      "on one machine in one run. The same model everywhere: "
      "`tests/bench/peers/model.h` writes the spec's equations out again as "
      "one plain C right-hand side (exponential density, the thesis cone "
      "with the tenfold coefficients below 100,000 ft, spherical gravity; "
      "the unmodified formulation and the angular-momentum one with "
      "nutate's auxiliary frame), sharing no code with nutate but for the "
      "monolithic strang loop's torque-free rotation, nutate's "
      "`torque_free.h` called directly: what that loop measures is the "
      "framework around the free flow." +
      identity(by_corner))
    w("")
    w("* **Peers** (`tests/bench/peers/peers.c`, built only with "
      "`-Dpeers=true`: GSL is GPL, and the product never links it): GSL "
      "`gsl_odeiv2` rk4 (fixed steps; GSL's rk4 estimates its error by step "
      "doubling, about 11 evaluations a step, and carries the half-step "
      "solution), rkf45, rkck, rk8pd and msadams under "
      "`gsl_odeiv2_control_y_new(tol, tol)`; SUNDIALS CVODE, Adams with "
      "the fixed-point nonlinear solver; ARKODE ERKStep with the "
      "Dormand-Prince 5(4), Verner 6(5) and Fehlberg 8(7) tables. "
      "rtol = atol = tol, swept from 1e-1 to 1e-13 (four a decade); fixed "
      "steps from 4 s to 1/1024 s (four an octave).")
    w("* **Events, the same for all:** every method stops exactly on "
      "100,000 ft (within 1e-6 ft), flips the aero regime there and "
      "restarts, and stops on the ground within 1e-6 ft. CVODE and ARKODE "
      "locate both with their own rootfinding and restart with "
      "`CVodeReInit`/`ERKStepReInit`. GSL has no event location, so its "
      "driver never steps past an event: each step ends at most at the "
      "crossing predicted from the altitude, the radial speed and "
      "acceleration (`gsl_odeiv2_evolve_apply` ends exactly there), aimed "
      "0.1% short, then a short Newton step onto it; the driver is reset at "
      "100,000 ft. Those extra evaluations are counted.")
    w("* **nutate:** `configs/thesis/*.ini` with `-s 'policy.step=...'` "
      "(RK4, unmodified), `configs/formulations/angular-momentum-*.ini` "
      "likewise, both again with `simulation.integrator=dopri5|dop853` and "
      "`rtol = atol = tol` swept, every schedule in `configs/schedules/` "
      "as it is, and the splittings of `configs/splitting/` with the step "
      "of every band scaled by 1/4 to 8 (four factors an octave, as the "
      "peers' steps are swept); evaluations and "
      "wall time from `[cost]` of each `summary.ini` (which includes "
      "writing the trajectory rows). **nutate library:** each of those "
      "flights again through the public API, as a program embedding "
      "nutate flies it (`tests/bench/peers/nutate_api.c`: the model built "
      "once, then flown with no output files and no observer), its wall "
      "time the flight's (`nutate_flight.wall_time`). The plots leave the "
      "library series out: their evaluations are nutate's.")
    w("* **The cost to land within 1 ft (0.01 ft)** is that of the loosest "
      "tolerance, largest step or largest band-step factor from which on "
      "every stricter one lands "
      "within 1 ft (0.01 ft) of the spec's reference impact position: a "
      "lucky loose setting does not count. Wall times are the fastest of "
      "repeats: each flight flown again and again until 50 ms have passed "
      "(the peers, the plain C loops and nutate's library alike; nutate "
      "the program up to 3 times, each a process of its own), on a machine "
      "shared with other work: read them as ratios.")
    w("")
    w("Machine: %s, %s cores; %s, buildtype %s; GSL %s; SUNDIALS %s "
      "(Debian libsundials-dev %s: %s, %s); %s; load average %s during the "
      "run, %s." % (
          m.get("cpu", "?"), m.get("cores", "?"), m.get("gcc", "?"),
          m.get("buildtype", "?"), m.get("gsl", "?"),
          m.get("sundials_api", "?"), m.get("sundials", "?"),
          m.get("cvode_so", "?"), m.get("arkode_so", "?"),
          m.get("valgrind", "?"), m.get("load", "?"), m.get("date", "?")))
    w("")
    w("Rerun everything (installs the Debian packages it needs when run as "
      "root, builds in `build-peers/`, about 10 minutes on this machine, "
      "regenerates this section and the plots):")
    w("")
    w("```sh")
    w("tests/bench/peers/run.sh")
    w("```")
    w("")
    w("### The framework's overhead, in instructions")
    w("")
    w("`valgrind --tool=callgrind --toggle-collect=nt_simulate` on `nutate "
      "run configs/thesis/steep-low.ini` (unmodified formulation, RK4, "
      "1/16 s; steps from its `summary.ini`) against "
      "`--toggle-collect=mono_fly` on the monolithic loop flying the same "
      "trajectory (`monolithic steep-low quaternion 0.0625`; it counts its "
      "own steps), both in this run's build (the machine line above says "
      "which). Instruction counts are exact and repeatable (a run from "
      "another directory or environment may differ by a few dozen "
      "instructions in nutate's setup).")
    w("")
    w(cg)
    w("")
    if facts:
        w("**Overhead: +%.0f%% per RK4 step** (%s against %s instructions; "
          "+%.0f%% with the trajectory rows of the configured 1 s output "
          "interval), against a goal of at most 15%% (1.15x). %s" % (
              100 * facts["overhead"], "{:,}".format(round(facts["per_step_n"])),
              "{:,}".format(round(facts["per_step_m"])),
              100 * facts["overhead_rows"],
              "The goal is met." if facts["overhead"] <= 0.15 else
              "The goal is not met; where it goes is in the tables above "
              "(`build-peers/peers-results/annotate-*.txt` has the full "
              "annotations). The math library alone takes %s instructions "
              "per evaluation in nutate against %s in the loop." % (
                  "{:,}".format(round(facts["libm_n"])),
                  "{:,}".format(round(facts["libm_m"])))))
        w("")
        if facts["am"]:
            a, b = facts["am"]
            w("**The angular-momentum formulation: %+.0f%% per RK4 step** "
              "(%s against %s instructions, the loop on the same equations "
              "with the same sines and cosines), against the same goal. %s" % (
                  100 * (a / b - 1), "{:,}".format(round(a)),
                  "{:,}".format(round(b)),
                  "The goal is met." if a / b <= 1.15 else
                  "The goal is not met."))
            w("")
        if facts["overhead"] > 0.15:
            w(overhead_analysis(facts))
            w("")
    w("### nutate's best against the best peer")
    w("")
    w("Within 1 ft of the reference impact point (the best by evaluations, "
      "and separately the fastest by wall time, among every nutate "
      "schedule, sweep and integrator, and among every peer method and "
      "formulation):")
    w("")
    w(rt1)
    w("")
    if facts:
        w("Two things to read with it. nutate's wall times include writing "
          "the trajectory, a row every second of flight (%d rows for "
          "steep-low), and a row costs about %s instructions, about %d "
          "evaluations' worth through the framework: for the schedules that "
          "land within 1 ft in a few hundred evaluations the rows are most "
          "of the wall time, which is why nutate needs fewer evaluations "
          "and still takes longer than the best peer, which writes nothing. "
          "And `strang` counts force assemblies only: its free flows (the "
          "torque-free rotation and the gravity drift) cost %.2f times its "
          "force assemblies in instructions (the flight at a sixteenth of "
          "its band steps, one of each a step: `free_flow` against "
          "`split_rates`, inclusive; see also \"The free flow and the "
          "strang step\" above), so its evaluation ratio flatters it; its "
          "wall-time ratio does not." % (
              facts["rows_per_flight"], fmt(facts["row_cost"]),
              round(facts["row_cost"] / facts["per_eval_n"]),
              facts["flow_per_assembly"]))
        w("")
    w("Within 0.01 ft:")
    w("")
    w(rt2)
    w("")
    w("Through the library, without trajectory output (`nutate_api`; the "
      "same flights, evaluations and steps), within 1 ft:")
    w("")
    w(rt1_api)
    w("")
    w("Within 0.01 ft:")
    w("")
    w(rt2_api)
    w("")
    sbs, verdicts = side_by_side_table(by_corner, results)
    w("### Side by side")
    w("")
    w("The sweeps time each method in its own stretch of the run, and this "
      "shared machine has slow spells that last seconds (a flight a third "
      "slower), so two methods timed minutes apart may not meet the same "
      "machine. The fastest nutate library run and the fastest peer of the "
      "tables above are therefore flown again in one process, flight for "
      "flight (`peers --pair`: rounds of 10 flights of each, the order "
      "alternating, for a second of flights in all): the ratio of their "
      "fastest flights, and the median over the rounds of the ratio of "
      "each round's fastest. The goals (nutate's fastest at most 0.5 of "
      "the fastest peer's wall time within 1 ft, at most 1 within "
      "0.01 ft) are read from the median.")
    w("")
    w(sbs)
    w("")
    if verdicts:
        w("**%d of the %d goals are met side by side.**" % (
            sum(verdicts), len(verdicts)))
        w("")
    w("### Every method, per corner")
    w("")
    w("Right-hand-side evaluations (and wall time) to land within **1 ft**, "
      "with the tolerance or step where that starts; `-`: not reached in "
      "the sweep.")
    w("")
    w(cost_table(by_corner, 1.0))
    w("")
    w("Within **0.01 ft**:")
    w("")
    w(cost_table(by_corner, 0.01))
    w("")
    w("### Work-precision")
    w("")
    for p in pngs:
        w("![%s](performance/%s)" % (p[:-4], p))
        w("")
    w("### The peers agree with the spec's reference")
    w("")
    w("Every method at its strictest setting (tolerance 1e-13, step "
      "1/1024 s) against the spec's reference table. The reference is "
      "printed to 1e-4 ft and 1e-6 s, so agreement to a few 1e-5 ft is "
      "agreement to the last digit printed; the comparison is therefore "
      "meaningful.")
    w("")
    w(agreement_table(by_corner))
    w("")
    return "\n".join(out) + "\n"


def replace_section(path, text):
    doc = open(path).read() if os.path.exists(path) else "# Performance\n"
    lines = doc.splitlines(keepends=True)
    start = next((i for i, l in enumerate(lines) if l.rstrip() == "## Peers"),
                 None)
    if start is None:
        if not doc.endswith("\n"):
            doc += "\n"
        new = doc + "\n" + text
    else:
        end = next((j for j in range(start + 1, len(lines))
                    if lines[j].startswith("## ")), len(lines))
        tail = "".join(lines[end:])
        new = "".join(lines[:start]) + text + ("\n" + tail if tail else "")
    with open(path + ".tmp", "w") as f:
        f.write(new)
    os.replace(path + ".tmp", path)


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: report.py RESULTS_DIR [--no-docs | --winners]")
    results = sys.argv[1]
    docs = "--no-docs" not in sys.argv
    by_corner = load(results)
    if "--winners" in sys.argv:
        print_winners(by_corner)
        return
    docs_dir = os.path.join(ROOT, "docs", "performance") if docs else results
    os.makedirs(docs_dir, exist_ok=True)
    pngs = plots(by_corner, results, docs_dir)
    text = section(by_corner, results, pngs)
    with open(os.path.join(results, "peers.md"), "w") as f:
        f.write(text)
    if docs:
        replace_section(os.path.join(ROOT, "docs", "performance.md"), text)
    print(text)


if __name__ == "__main__":
    main()
