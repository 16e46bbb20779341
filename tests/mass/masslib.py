"""Helpers shared by the tests of the mass plugins (tests/mass/*.py).

Every script is called as  SCRIPT NUTATE SOURCE_ROOT  with
NUTATE_PLUGIN_PATH set by meson; it prints what it measured and exits 1
on the first failed check (plain asserts, reported by check()).
"""
import atexit
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

# The exact unit factors nutate's unit table uses (SI per unit).
FT = 0.3048
SLUG = 14.593902937206362
BTU = 1055.05585262
LBM = 0.45359237
SLUG_FT2 = SLUG * FT * FT
BTU_PER_LBM = BTU / LBM

# The overrides that give a config an ablating shield (the values of
# configs/ablation/*.ini) with the area left to the caller.
def ablation_overrides(area_ft2, m_min_slug=45, end_inertia="7.2 57.51 57.69",
                       heat_btu_lbm=100, nose_ft=0.5, extra=()):
    return ["vehicle.nose_radius=%r ft" % nose_ft,
            "mass.plugin=ablation",
            "mass.heated_area=%r ft^2" % area_ft2,
            "mass.heat_of_ablation=%r BTU/lbm" % heat_btu_lbm,
            "mass.minimum_mass=%r slug" % m_min_slug,
            "mass.end_inertia=%s slug*ft^2" % end_inertia] + list(extra)


class Nutate:
    def __init__(self, argv):
        if len(argv) < 3:
            raise SystemExit("usage: %s NUTATE SOURCE_ROOT" % argv[0])
        self.exe = argv[1]
        self.root = argv[2]
        self.tmp = tempfile.mkdtemp(prefix="nutate-mass-")
        if not os.environ.get("NUTATE_MASS_KEEP"):
            atexit.register(shutil.rmtree, self.tmp, True)
        self.count = 0

    def config(self, rel):
        return os.path.join(self.root, rel)

    def call(self, args, expect=0):
        p = subprocess.run([self.exe] + list(args), capture_output=True,
                           text=True)
        if expect is not None and p.returncode != expect:
            print(p.stdout)
            print(p.stderr)
            raise SystemExit("FAIL: nutate %s: exit %d, expected %d"
                             % (" ".join(args), p.returncode, expect))
        return p

    def outdir(self, name=None):
        self.count += 1
        return os.path.join(self.tmp, name or ("run%d" % self.count))

    def run(self, config, sets=(), columns=None, every_step=False,
            units="si", out=None):
        """Fly CONFIG with -s SETS; return (columns dict of numpy arrays,
        output directory)."""
        out = out or self.outdir()
        args = ["run", config, "-o", out, "-s", "output.units=" + units]
        if columns:
            args += ["-s", "output.columns=" + " ".join(columns)]
        if every_step:
            args += ["-s", "output.interval=0 s"]
        for s in sets:
            args += ["-s", s]
        self.call(args)
        return read_csv(os.path.join(out, "trajectory.csv")), out


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        names = [h.split(" [")[0] for h in header]
        rows = [line.strip().split(",") for line in f if line.strip()]
    cols = {}
    for i, n in enumerate(names):
        try:
            cols[n] = np.array([float(r[i]) if r[i] != "" else math.nan
                                for r in rows])
        except ValueError:
            cols[n] = [r[i] for r in rows]
    return cols


def frame_to_body(q):
    """T(q) of nutate/rotation.h (body = T frame), for rows of q
    (n x 4, q4 scalar): an n x 3 x 3 array."""
    q = q / np.linalg.norm(q, axis=1)[:, None]
    q1, q2, q3, q4 = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    t = np.empty((len(q), 3, 3))
    t[:, 0, 0] = q1 * q1 - q2 * q2 - q3 * q3 + q4 * q4
    t[:, 0, 1] = 2 * (q1 * q2 + q3 * q4)
    t[:, 0, 2] = 2 * (q1 * q3 - q2 * q4)
    t[:, 1, 0] = 2 * (q1 * q2 - q3 * q4)
    t[:, 1, 1] = -q1 * q1 + q2 * q2 - q3 * q3 + q4 * q4
    t[:, 1, 2] = 2 * (q2 * q3 + q1 * q4)
    t[:, 2, 0] = 2 * (q1 * q3 + q2 * q4)
    t[:, 2, 1] = 2 * (q2 * q3 - q1 * q4)
    t[:, 2, 2] = -q1 * q1 - q2 * q2 + q3 * q3 + q4 * q4
    return t


def attitude_angle(a, b):
    """Rotation angle (rad) between two quaternions (nt_attitude_angle)."""
    a = np.asarray(a, float) / np.linalg.norm(a)
    b = np.asarray(b, float) / np.linalg.norm(b)
    if a @ b < 0:
        b = -b
    return 4 * math.atan2(np.linalg.norm(a - b), np.linalg.norm(a + b))


failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)
    return ok


def order_checks(label, steps, errors, p, floor, low=0.7, high=1.5):
    """The error falls at order p when the step halves (steps in
    decreasing order, each half the previous): every pair whose finer
    error is above FLOOR has an observed order log2(e_h / e_h/2) within
    [p - low, p + high]; a pair at the floor must stay below it.  At
    least one pair must be above the floor.  Returns the orders."""
    orders = []
    for i in range(1, len(steps)):
        ratio = steps[i - 1] / steps[i]
        e0, e1 = errors[i - 1], errors[i]
        if e1 <= floor:
            check(e1 <= floor, "%s: h %g -> %g: %.3g -> %.3g, at the floor "
                  "%.2g" % (label, steps[i - 1], steps[i], e0, e1, floor))
            continue
        order = math.log(e0 / e1) / math.log(ratio) if e1 > 0 else math.inf
        orders.append(order)
        check(p - low <= order <= p + high,
              "%s: h %g -> %g: error %.3e -> %.3e, observed order %.2f "
              "(expected %g)" % (label, steps[i - 1], steps[i], e0, e1,
                                 order, p))
    check(len(orders) > 0, "%s: some step pair is above the floor %.2g"
          % (label, floor))
    return orders


def finish(name):
    if failures:
        print("%d check(s) failed in %s:" % (len(failures), name))
        for f in failures:
            print("  " + f)
        sys.exit(1)
    print("ok: " + name)
    sys.exit(0)
