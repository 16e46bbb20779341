#!/usr/bin/env python3
"""bench_mc.py - Model.fly against `nutate mc` (docs/performance.md,
"Python"): the 1,000 dispersed flights of configs/mc/steep-low.ini, once
inside `nutate mc -n 1000 -j 1` (the program's own CPU of the flights
alone, and of the whole process) and once through nutate.Model.fly, with
each run's drawn values (read back from mc.csv, in SI) as the changes of
that flight; the two taken in turn, pair by pair, and the median ratio
reported.

The drawn values in mc.csv are printed to 12 digits, so the Python
flights are the campaign's to that precision, not bit for bit: the
script reports the largest difference of the impact times.

  bench_mc.py --program build/core/nutate configs/mc/steep-low.ini
"""
import argparse
import ctypes
import os
import re
import resource
import subprocess
import tempfile
import time

import numpy as np

import nutate
from nutate import _lib


def program_mc(program, config, runs):
    """(flight CPU a run, process CPU a run, the campaign's directory)."""
    d = tempfile.mkdtemp(prefix="bench-mc-")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([program, "mc", config, "-n", str(runs), "-j", "1",
                        "-o", d, "--no-plot"], capture_output=True,
                       text=True, check=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    m = re.search(r"the flights alone: ([0-9.]+) ms CPU a run", p.stdout)
    proc = (after.ru_utime - before.ru_utime + after.ru_stime -
            before.ru_stime) / runs
    return float(m.group(1)) * 1e-3, proc, d


def changes_of(campaign):
    """Each run's drawn values as Model.fly changes, in SI; vector
    components (initial.body_rates[0..2]) gathered into one vector."""
    cols = {}
    for name, values in campaign.inputs.items():
        factor = nutate.unit_factor(campaign.input_units[name])
        key, _, index = name.partition("[")
        cols.setdefault(key, []).append((int(index[:-1]) if index else None,
                                         values * factor))
    out = []
    for i in range(len(campaign)):
        ch = {}
        for key, parts in cols.items():
            if parts[0][0] is None:
                ch[key] = float(parts[0][1][i])
            else:
                ch[key] = [float(v[i]) for _, v in sorted(parts)]
        out.append(ch)
    return out


def python_sweep(config, changes):
    """(process CPU of the loop, the flights' own CPU, impact times)."""
    model = nutate.Model(config)
    fly = model.fly
    times = np.empty(len(changes))
    own = 0.0
    t0 = time.process_time()
    for i, ch in enumerate(changes):
        f = fly(ch, trajectory=False, check=False)
        times[i] = f.impact.time if f.impact is not None else np.nan
        own += f.cost.cpu_time
    return time.process_time() - t0, own, times


def ctypes_sweep(config, changes):
    """The floor: each run's values set at once by nutate_model_set_reals
    (as the mc sets them) and nutate_model_fly, through bare ctypes."""
    model = nutate.Model(config)
    set_reals = _lib.nutate_model_set_reals  # the package's own prototype
    fly, clear = _lib.nutate_model_fly, _lib.nutate_flight_clear
    raw, err = _lib.nutate_flight(), _lib.nt_err()
    arrays = []
    for ch in changes:
        vals = []
        for name, v in ch.items():
            sec, key = name.rsplit(".", 1)
            for k, x in enumerate(v if isinstance(v, list) else [v]):
                vals.append((sec.encode(), key.encode(), k, x))
        arrays.append(((_lib.nutate_real * len(vals))(*vals), len(vals)))
    h = model._handle
    t0 = time.process_time()
    for arr, n in arrays:
        if set_reals(h, arr, n, err):
            raise RuntimeError(_lib.text(err.msg))
        fly(h, None, raw, err)
        clear(raw)
    return time.process_time() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("config")
    ap.add_argument("--program", required=True)
    ap.add_argument("--runs", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=7)
    a = ap.parse_args()
    runs = a.runs
    campaign = nutate.mc(a.config, runs=runs)
    changes = changes_of(campaign)
    # Side by side, pair by pair (mc, Model.fly, ctypes, mc, ...): the
    # machine is shared, and a ratio of measurements taken together
    # keeps its meaning when the load drifts; the median of the pairs.
    pairs, last = [], None
    for _ in range(a.repeat):
        flight, proc, _ = program_mc(a.program, a.config, runs)
        cpu, own, times = python_sweep(a.config, changes)
        floor = ctypes_sweep(a.config, changes)
        pairs.append((cpu / runs / flight, floor / runs / flight,
                      own / runs / flight))
        last = (flight, proc, cpu, own, floor, times)
    med = [float(np.median([p[i] for p in pairs])) for i in range(3)]
    flight, proc, cpu, own, floor, times = last
    dt = np.nanmax(np.abs(times - campaign.time))
    print("runs %d, %d pairs side by side; load average %.1f" %
          (runs, a.repeat, os.getloadavg()[0]))
    print("nutate mc -j 1 (last pair): the flights alone %.1f us a run; "
          "the whole process %.1f us a run" % (flight * 1e6, proc * 1e6))
    print("Model.fly(changes, trajectory=False): %.1f us a flight (last "
          "pair); median of the pairs %.2fx the mc's flights (%s); its "
          "flights' own CPU %.2fx" % (cpu / runs * 1e6, med[0],
                                      " ".join("%.2f" % p[0] for p in pairs),
                                      med[2]))
    print("nutate_model_set_reals + nutate_model_fly through ctypes: "
          "median %.2fx" % med[1])
    print("largest impact-time difference from mc.csv: %.3g s" % dt)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
