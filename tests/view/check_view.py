#!/usr/bin/python3
"""The viewer's page (docs/viewer.md), checked two ways.

  check_view.py page NUTATE CONFIG WORKDIR [NAN_AERO.so]
      `nutate run --view` and `nutate view`: the page is one file with
      nothing to fetch, holds every row of the trajectory, labels the
      ground track's axes in degrees, shows a failed run (made with the
      test plugin NAN_AERO.so) from its kept rows, and bad input is
      refused with a reason.
  check_view.py browser NUTATE CONFIG WORKDIR CHROMIUM
      the page loaded in headless Chromium at chosen times: the nose
      drawn where the trajectory's quaternion puts it, the attitude
      between rows (the viewer's torque-free interpolation) against a run
      with rows 16 times finer, and the slider at the impact showing the
      impact's altitude and point, and the axes of the profile and of the
      ground track labelled with their units.

The expected pixels are computed here from trajectory.csv with the
camera docs/viewer.md defines; only the panels' places on the page and
the profile's axis ranges are read from the page's view-state element.
"""
import csv
import json
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

# Coning that shows: transverse rates of half a radian a second.
RATES = "initial.body_rates=20 0.5 0.3 rad/s"
NOSE = (255, 0, 255)   # the first run's nose dot
NOSE_2 = (0, 184, 230)  # the second run's
NOW = (255, 128, 0)    # the current point on the plots
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def run(cmd, expect=0):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    if p.returncode != expect:
        print(p.stdout, p.stderr)
        raise SystemExit(f"{cmd}: exit {p.returncode}, expected {expect}")
    return p


def read_trajectory(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names = [c.split(" [")[0] for c in rows[0]]
    return [{n: (float(v) if v else None) for n, v in zip(names, r)}
            for r in rows[1:]]


def read_summary(path):
    sections, cur = {}, None
    for line in open(path):
        line = line.strip()
        if line.startswith("["):
            cur = sections.setdefault(line[1:-1], {})
        elif "=" in line and cur is not None:
            k, v = line.split("=", 1)
            cur[k.strip()] = v.strip()
    return sections


# ---- rotation: the convention of nutate/rotation.h --------------------
def frame_to_body(q):
    n = math.sqrt(sum(x * x for x in q))
    a, b, c, d = (x / n for x in q)
    return [[a*a - b*b - c*c + d*d, 2*(a*b + c*d), 2*(a*c - b*d)],
            [2*(a*b - c*d), -a*a + b*b - c*c + d*d, 2*(b*c + a*d)],
            [2*(a*c + b*d), 2*(b*c - a*d), -a*a - b*b + c*c + d*d]]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1]*b[2] - a[2]*b[1], a[2]*b[0] - a[0]*b[2],
            a[0]*b[1] - a[1]*b[0]]


def unit(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


def nose_enu(row):
    """The body x axis in local east-north-up at the row."""
    x = frame_to_body([row[k] for k in ("q1", "q2", "q3", "q4")])[0]
    lat = math.radians(row["latitude"])
    lon = math.atan2(row["Py"], row["Px"])
    east = [-math.sin(lon), math.cos(lon), 0]
    north = [-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon),
             math.cos(lat)]
    up = [math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon),
          math.sin(lat)]
    return [dot(x, east), dot(x, north), dot(x, up)]


def nose_pixel(row, first, length, panel):
    """docs/viewer.md: camera from the right of the first row's heading,
    20 deg up, orthographic; the nose 3/4 of the length ahead of the
    centre; 0.42 min(w, h) pixels for 0.8 length."""
    az = math.atan2(first["v_east"], first["v_north"]) + math.pi / 2
    el = math.radians(20)
    c = [math.cos(el) * math.sin(az), math.cos(el) * math.cos(az),
         math.sin(el)]
    right = unit(cross([0, 0, 1], c))
    up = cross(c, right)
    w, h = panel["w"], panel["h"]
    s = 0.42 * min(w, h) / (0.8 * length)
    p = [0.75 * length * v for v in nose_enu(row)]
    return (panel["x"] + w / 2 + s * dot(p, right),
            panel["y"] + h / 2 - s * dot(p, up))


# ---- a PNG of Chromium's (8-bit RGB or RGBA, not interlaced) ------------
def read_png(path):
    data = open(path, "rb").read()
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6), "unexpected PNG format"
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows = zlib.decompress(idat), w * bpp, []
    prev = bytearray(stride)
    for y in range(h):
        start = y * (stride + 1)
        f, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        unfilter(f, line, prev, bpp)
        rows.append(line)
        prev = line
    return w, h, bpp, rows


def unfilter(f, line, prev, bpp):
    """Undo PNG filter f of one line in place (prev: the line above)."""
    if f == 2:
        line[:] = bytes((x + y) & 255 for x, y in zip(line, prev))
        return
    for i in range(len(line) if f else 0):
        a = line[i - bpp] if i >= bpp else 0
        b = prev[i]
        c = prev[i - bpp] if i >= bpp else 0
        pred = (a, b, (a + b) // 2, paeth(a, b, c))[f - 1]
        line[i] = (line[i] + pred) & 255


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def centroid(png, color, box):
    """The mean pixel of color (within 40 of each channel) inside box."""
    w, h, bpp, rows = png
    sx = sy = n = 0
    for y in range(int(box["y"]), int(box["y"] + box["h"])):
        line = rows[y]
        for x in range(int(box["x"]), int(box["x"] + box["w"])):
            px = line[x * bpp:x * bpp + 3]
            if all(abs(px[i] - color[i]) < 40 for i in range(3)):
                sx, sy, n = sx + x + 0.5, sy + y + 0.5, n + 1
    return (sx / n, sy / n, n) if n else (None, None, 0)


# ---- the browser -------------------------------------------------------
def chromium(exe, page, t, workdir, shot=None):
    """The page at time t: its view-state, and a screenshot into shot."""
    url = "file://" + os.path.abspath(page) + f"#t={t!r}"
    # a profile of its own each time: a helper process of an earlier
    # chromium may still hold one (its lock would send this one there)
    profile = tempfile.mkdtemp(prefix="chromium-profile-", dir=workdir)
    base = [exe, "--headless", "--no-sandbox", "--disable-gpu",
            "--hide-scrollbars", "--force-device-scale-factor=1",
            "--window-size=1280,860", "--user-data-dir=" + profile]
    if shot:
        run(base + ["--screenshot=" + shot, url])
    dom = run(base + ["--dump-dom", url]).stdout
    m = re.search(r'<script type="application/json" id="view-state">'
                  r'(.*?)</script>', dom, re.S)
    return json.loads(m.group(1))


def fly(nutate, config, out, *sets):
    args = [nutate, "run", config, "--view", "-o", out]
    for s in sets:
        args += ["-s", s]
    run(args)
    return read_trajectory(os.path.join(out, "trajectory.csv"))


def attitude_angle(a, b):
    """The angle (deg) of the rotation between two frame-to-body
    matrices."""
    tr = sum(dot(a[i], b[i]) for i in range(3))
    return math.degrees(math.acos(max(-1, min(1, (tr - 1) / 2))))


def check_dot(shot, color, panel, want, what):
    """A dot of color drawn in panel of the screenshot within 3 pixels of
    want."""
    x, y, n = centroid(read_png(shot), color, panel)
    err = math.hypot(x - want[0], y - want[1]) if n else float("inf")
    at = f"({x:.1f}, {y:.1f})" if n else "nowhere"
    check(n > 20 and err < 3, f"{what}: drawn at {at}, {err:.2f} px from "
          f"({want[0]:.1f}, {want[1]:.1f}) ({n} pixels)")


def check_nose(exe, page, rows, length, workdir, t):
    row = min(rows, key=lambda r: abs(r["time"] - t))
    shot = os.path.join(workdir, f"nose-{t:g}.png")
    state = chromium(exe, page, row["time"], workdir, shot)
    panel = state["panels"]["body"]
    want = nose_pixel(row, rows[0], length, panel)
    check_dot(shot, NOSE, panel, want, f"t = {row['time']} s: the nose, "
              f"where the quaternion puts it")


def check_overlay(exe, nutate, first_dir, second_dir, second, length,
                  workdir):
    """Two runs in one page: the second's nose (its own colour) where its
    quaternion puts it."""
    page = os.path.join(workdir, "two.html")
    run([nutate, "view", first_dir, second_dir, "-o", page])
    row = min(second, key=lambda r: abs(r["time"] - 20))
    shot = os.path.join(workdir, "two.png")
    state = chromium(exe, page, row["time"], workdir, shot)
    panel = state["panels"]["body"]
    want = nose_pixel(row, second[0], length, panel)
    check_dot(shot, NOSE_2, panel, want, f"two runs, t = {row['time']} s: "
              f"the second run's nose, where its quaternion puts it")


def check_between_rows(exe, nutate, config, workdir, coning, length):
    """Rows every 1/16 s of a run at 1/256 s: the page's attitude between
    them against the run's own rows there."""
    fine_dir = os.path.join(workdir, "fine")
    fine = fly(nutate, config, fine_dir, RATES, "policy.step=1/256 s")
    check_overlay(exe, nutate, coning, fine_dir, fine, length, workdir)
    thin_dir = os.path.join(workdir, "thin")
    os.makedirs(thin_dir, exist_ok=True)
    lines = open(os.path.join(fine_dir, "trajectory.csv")).readlines()
    kept = [lines[0]] + [l for i, l in enumerate(lines[1:])
                         if i % 16 == 0 or i == len(lines) - 2]
    open(os.path.join(thin_dir, "trajectory.csv"), "w").writelines(kept)
    shutil.copy(os.path.join(fine_dir, "summary.ini"), thin_dir)
    page = os.path.join(thin_dir, "view.html")
    run([nutate, "view", thin_dir])
    for t in (10 + 7 / 256, 25 + 9 / 256, 37 + 8 / 256):
        row = min(fine, key=lambda r: abs(r["time"] - t))
        state = chromium(exe, page, row["time"], workdir)
        drawn = [list(c) for c in zip(*state["attitude"][0])]  # C^T = T
        true = frame_to_body([row[k] for k in ("q1", "q2", "q3", "q4")])
        err = attitude_angle(drawn, true)
        plain = attitude_angle(slerp_rows(fine, row["time"]), true)
        check(err < 0.05, f"between rows 1/16 s apart, t = {row['time']} s "
              f"(altitude {row['altitude']:.0f}): the attitude drawn is "
              f"{err:.4f} deg from the fine run's (the plain rotation "
              f"from row to row would be {plain:.2f} deg off)")


def slerp_rows(rows, t):
    """The attitude at t by the plain constant-rate rotation between the
    rows 1/16 s apart around it: what a viewer without the body's
    dynamics would draw."""
    t0 = math.floor(t * 16) / 16
    a = min(rows, key=lambda r: abs(r["time"] - t0))
    b = min(rows, key=lambda r: abs(r["time"] - t0 - 1 / 16))
    ta = frame_to_body([a[k] for k in ("q1", "q2", "q3", "q4")])
    tb = frame_to_body([b[k] for k in ("q1", "q2", "q3", "q4")])
    # the rotation r = tb ta^T, by its axis and angle, a fraction s of it
    r = [[dot(tb[i], ta[j]) for j in range(3)] for i in range(3)]
    angle = math.acos(max(-1, min(1, (r[0][0] + r[1][1] + r[2][2] - 1) / 2)))
    axis = unit([r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]])
    s = (t - a["time"]) / (b["time"] - a["time"])
    c, sn, k = math.cos(s * angle), math.sin(s * angle), 1 - math.cos(s * angle)
    x, y, z = axis
    part = [[c + x*x*k, x*y*k - z*sn, x*z*k + y*sn],
            [y*x*k + z*sn, c + y*y*k, y*z*k - x*sn],
            [z*x*k - y*sn, z*y*k + x*sn, c + z*z*k]]
    return [[sum(part[i][m] * ta[m][j] for m in range(3)) for j in range(3)]
            for i in range(3)]


def check_impact(exe, page, summary, workdir):
    impact = summary["impact"]
    t = float(impact["time"].split()[0])
    shot = os.path.join(workdir, "impact.png")
    state = chromium(exe, page, t, workdir, shot)
    check(abs(state["t"] - t) < 1e-9, f"the slider at the impact, t = {t} s")
    alt = float(impact["altitude"].split()[0])
    unit_ = impact["altitude"].split()[1]
    text = f"altitude{0.0 if abs(alt) < 0.05 else alt:.1f} {unit_}"
    check(text in state["readout"].replace("\n", ""),
          f"the readout shows the impact's '{text}'")
    prof = state["profile"]
    box, xr, yr = prof["box"], prof["xr"], prof["yr"]
    down = float(impact["downrange"].split()[0])
    panel = state["panels"]["profile"]
    want = (panel["x"] + box["x"] + (down - xr[0]) / (xr[1] - xr[0]) * box["w"],
            panel["y"] + box["y"] + box["h"] -
            (alt - yr[0]) / (yr[1] - yr[0]) * box["h"])
    check_dot(shot, NOW, panel, want, f"the current point on the profile "
              f"at the impact, downrange {down} and altitude {alt}")
    unit_ = impact["downrange"].split()[1]
    want = {"profile": [f"downrange ({unit_})", f"altitude ({unit_})"],
            "track": ["longitude x cos(latitude) (deg)", "latitude (deg)"]}
    got = {k: state.get(k, {}).get("labels") for k in want}
    check(got == want, f"the axes drawn with their units: {got}")


def browser(nutate, config, workdir, exe):
    out = os.path.join(workdir, "coning")
    rows = fly(nutate, config, out, RATES)
    summary = read_summary(os.path.join(out, "summary.ini"))
    length = float(summary["vehicle"]["length"].split()[0])
    page = os.path.join(out, "view.html")
    for t in (0.5, 10, 30, 38):
        check_nose(exe, page, rows, length, workdir, t)
    check_impact(exe, page, summary, workdir)
    check_between_rows(exe, nutate, config, workdir, out, length)
    check_at_rest(exe, nutate, config, workdir)


def check_at_rest(exe, nutate, config, workdir):
    """A body dropped from rest (NESC case 8) has no velocity direction
    at the start: the page still draws every panel (its view-state is
    written after the last one)."""
    nesc = os.path.join(os.path.dirname(config), "..", "nesc", "case08.ini")
    out = os.path.join(workdir, "at-rest")
    fly(nutate, nesc, out)
    state = chromium(exe, os.path.join(out, "view.html"), 0, workdir)
    nose = state.get("nose", [[None]])[0]
    top = state.get("diff_top")
    check(state.get("t") == 0 and all(isinstance(v, float) for v in nose)
          and isinstance(top, (int, float)) and 89 < top < 180,
          f"a body at rest at t = 0: every panel drawn, the nose at {nose}, "
          f"the angle-of-attack plot up to {top} deg")


def page(nutate, config, workdir, nan_aero=None):
    out = os.path.join(workdir, "run")
    rows = fly(nutate, config, out)
    summary = read_summary(os.path.join(out, "summary.ini"))
    steps = int(summary["cost"]["steps"])
    check(len(rows) >= steps + 1, f"--view: a row at every step ({len(rows)}"
          f" rows, {steps} steps)")
    html = open(os.path.join(out, "view.html")).read()
    size = len(html.encode())
    outside = re.findall(r'(?:https?:|src\s*=|href\s*=|<link|@import|url\()',
                         html)
    check(not outside, f"view.html ({size} bytes) names nothing to fetch "
          f"({outside[:3]})")
    m = re.search(r"window\.NUTATE_RUNS = (\[.*?\]);\n", html, re.S)
    data = json.loads(m.group(1))
    check(data[0]["columns"]["time"] == [r["time"] for r in rows],
          "the page holds every row's time as trajectory.csv has it")
    check(data[0]["columns"]["q4"] == [r["q4"] for r in rows],
          "and every row's quaternion")
    labels = ["'longitude x cos(latitude) (deg)'", "'latitude (deg)'"]
    check(all(label in html for label in labels),
          f"the ground track's axes are labelled with their unit {labels}")
    names = [e["name"] for e in data[0]["events"]]
    check(names == ["impact", "turbulence"] or
          sorted(names) == ["impact", "turbulence"],
          f"the events of summary.ini on the time line ({names})")
    coarse = os.path.join(workdir, "coarse")
    fly(nutate, config, coarse, "output.interval=1 s")
    n = len(read_trajectory(os.path.join(coarse, "trajectory.csv")))
    check(n < 50, f"-s output.interval wins over --view ({n} rows)")
    two = os.path.join(workdir, "two.html")
    p = run([nutate, "view", out, coarse, "-o", two])
    check(os.path.exists(two) and two in p.stdout, "two runs into -o FILE")
    if nan_aero:
        failed_run(nutate, config, workdir, nan_aero)
    bad_cases(nutate, config, workdir, out)


def failed_run(nutate, config, workdir, nan_aero):
    """A run that failed is shown from the rows it kept, whatever the
    length of its summary's message."""
    out = os.path.join(workdir, "failed")
    run([nutate, "run", config, "--view", "-o", out, "-s",
         "aero.plugin=" + nan_aero], 1)
    html = os.path.join(out, "view.html")
    ok = os.path.exists(html)
    data = json.loads(re.search(r"window\.NUTATE_RUNS = (\[.*?\]);\n",
                                open(html).read(), re.S).group(1)) if ok else []
    rows = read_trajectory(os.path.join(out, "trajectory.partial.csv"))
    check(ok and data[0]["status"] == "failed" and
          len(data[0]["columns"]["time"]) == len(rows),
          f"a failed run: the page from its {len(rows)} kept rows")


def bad_cases(nutate, config, workdir, out):
    p = run([nutate, "view", os.path.join(workdir, "nowhere")], 2)
    check("holds no trajectory.csv" in p.stderr and "nowhere" in p.stderr,
          f"a directory without a run: {p.stderr.strip()}")
    p = run([nutate, "view", out, out, out], 2)
    check("one run or two" in p.stderr, f"three runs: {p.stderr.strip()}")
    cols = os.path.join(workdir, "columns")
    run([nutate, "run", config, "-o", cols, "-s",
         "output.columns=time altitude downrange"])
    p = run([nutate, "view", cols], 2)
    check("no column" in p.stderr and "q1" in p.stderr
          and not os.path.exists(os.path.join(cols, "view.html")),
          f"a trajectory without the attitude: {p.stderr.strip()}")
    broken = os.path.join(workdir, "broken")
    shutil.copytree(out, broken, dirs_exist_ok=True)
    path = os.path.join(broken, "trajectory.csv")
    lines = open(path).readlines()
    cells = lines[5].split(",")
    cells[1] = "nan"
    lines[5] = ",".join(cells)
    open(path, "w").writelines(lines)
    p = run([nutate, "view", broken], 2)
    check("row 6" in p.stderr and "altitude" in p.stderr,
          f"a cell that is no number: {p.stderr.strip()}")
    nosum = os.path.join(workdir, "no-summary")
    os.makedirs(nosum, exist_ok=True)
    shutil.copy(os.path.join(out, "trajectory.csv"), nosum)
    p = run([nutate, "view", nosum], 2)
    check("summary.ini" in p.stderr and nosum in p.stderr,
          f"a trajectory without its summary: {p.stderr.strip()}")
    # the runs are fine, the page cannot be written: a failure, not a
    # refused input
    page_path = os.path.join(workdir, "no-such-dir", "view.html")
    p = run([nutate, "view", out, "-o", page_path], 1)
    check("cannot write" in p.stderr and not os.path.exists(page_path),
          f"a page that cannot be written: {p.stderr.strip()}")
    fifo_files(nutate, workdir, out)


def fifo_files(nutate, workdir, out):
    """A FIFO in place of a run's trajectory or summary is refused, not
    waited on for a writer (run()'s timeout would end the test)."""
    for name, words in (("trajectory.csv", "no trajectory to show"),
                        ("summary.ini", "not a regular file")):
        d = os.path.join(workdir, "fifo-" + name.split(".")[0])
        shutil.copytree(out, d, dirs_exist_ok=True)
        os.remove(os.path.join(d, name))
        os.mkfifo(os.path.join(d, name))
        p = run([nutate, "view", d], 2)
        check(words in p.stderr and name in p.stderr,
              f"a FIFO as {name}: {p.stderr.strip()}")


def main():
    mode, nutate, config, workdir = sys.argv[1:5]
    # what an earlier run's lingering chromium still writes may survive
    # the removal: the files checked here are each written afresh
    shutil.rmtree(workdir, ignore_errors=True)
    os.makedirs(workdir, exist_ok=True)
    if mode == "page":
        page(nutate, config, workdir, sys.argv[5] if len(sys.argv) > 5
             else None)
    else:
        browser(nutate, config, workdir, sys.argv[5])
    print(f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
