"""The trajectory as numpy arrays: the columns of trajectory.csv, in its
units, computed from the rows' records exactly as the library's CSV writer
computes them (core/lib/flight/output.c), and formatted as it formats them.
"""

import ctypes
import ctypes.util
import math
import re
from collections import namedtuple

import numpy as np

__all__ = ["Column", "columns", "columns_si", "chosen", "trajectory",
           "trajectory_si", "format_csv"]

FT = 0.3048
PSF = 47.88025898033584       # Pa per lbf/ft^2
SLUG_FT2 = 1.3558179483314004  # kg m^2 per slug ft^2
DEG = 180 / math.pi

Column = namedtuple("Column", "name unit header format doc")
Column.__doc__ = """One column of a trajectory: its name (the field of the
array), unit ("" for text and a dimensionless number), header as in
trajectory.csv ("altitude [ft]"), the format trajectory.csv uses ("%s"
for text; "shortest" for a number: the fewest digits that read back as
the same double, as shortest() writes them; a printf format for the SI
columns of columns_si()), and a doc string."""

# name, kind of unit, format, doc: the order and formats of output.c.
# Kinds: s, deg, len, spd, pres, acc, one, rads, text, mom, rad.
_SPEC = [
    ("time", "s", "shortest", "time since the start"),
    ("altitude", "len", "shortest", "geodetic altitude"),
    ("latitude", "deg", "shortest", "geodetic latitude"),
    ("longitude", "deg", "shortest", "longitude, earth-fixed"),
    ("downrange", "len", "shortest", "over the surface from the start"),
    ("speed", "spd", "shortest", "relative to the earth"),
    ("flight_path_angle", "deg", "shortest", "of the earth-relative velocity"),
    ("angle_of_attack", "deg", "shortest",
     "total angle of attack; NaN at no air speed"),
    ("dynamic_pressure", "pres", "shortest", "air-relative"),
    ("mach", "one", "shortest",
     "NaN without a speed of sound (0 in trajectory_si)"),
    ("Px", "len", "shortest", "position, geocentric inertial"),
    ("Py", "len", "shortest", ""),
    ("Pz", "len", "shortest", ""),
    ("Vx", "spd", "shortest", "velocity, geocentric inertial"),
    ("Vy", "spd", "shortest", ""),
    ("Vz", "spd", "shortest", ""),
    ("q1", "one", "shortest", "attitude quaternion, q4 scalar"),
    ("q2", "one", "shortest", ""),
    ("q3", "one", "shortest", ""),
    ("q4", "one", "shortest", ""),
    ("omega1", "rads", "shortest", "body rates relative to the inertial frame"),
    ("omega2", "rads", "shortest", ""),
    ("omega3", "rads", "shortest", ""),
    ("inertial_speed", "spd", "shortest", ""),
    ("v_north", "spd", "shortest", "earth-relative velocity, north east down"),
    ("v_east", "spd", "shortest", ""),
    ("v_down", "spd", "shortest", ""),
    ("yaw", "deg", "shortest", "3-2-1 Euler angles from north east down"),
    ("pitch", "deg", "shortest", ""),
    ("roll", "deg", "shortest", ""),
    ("gravity", "acc", "shortest", "|g| without the centrifugal term"),
    ("formulation", "index", "shortest",
     "the formulation flying: its index in Flight.formulations (the "
     "header's key)"),
    ("step", "s", "shortest", "the step that ended here"),
    ("event", "one", "shortest", "1 on an event's row, else 0"),
]
# [output] amplitudes = true: seven more, after event.
_AMPLITUDES = [
    ("A1", "one", "shortest", "amplitude of the quaternion pair (q1, q4)"),
    ("P1", "rad", "shortest", "phase of (q1, q4): atan2(q1, q4)"),
    ("A2", "one", "shortest", "amplitude of the quaternion pair (q2, q3)"),
    ("P2", "rad", "shortest", "phase of (q2, q3): atan2(q3, q2)"),
    ("H1", "mom", "shortest", "body angular momentum H = I omega, x"),
    ("Ah", "mom", "shortest", "|(H2, H3)|"),
    ("Ph", "rad", "shortest", "atan2(H2, H3)"),
]

# Chosen by name only; computed by the library (reentry_values()).
_REENTRY = [
    ("g_load", "g", "shortest", "sensed acceleration |aero force| / (m g0)"),
    ("heading", "deg", "shortest", "of the earth-relative velocity, 0-360"),
    ("sideslip", "deg", "shortest", "of the air-relative velocity"),
    ("bank", "deg", "shortest", "of the wind axes about the air velocity"),
    ("heating_rate", "heat", "shortest",
     "stagnation-point heating, Sutton-Graves, [vehicle] nose_radius"),
    ("heat_load", "heatload", "shortest",
     "heating_rate integrated with the state"),
    ("mass", "mass", "shortest", "the body's mass ([vehicle] or [mass])"),
    ("Ixx", "inertia", "shortest", "moment of inertia about body x"),
    ("Iyy", "inertia", "shortest", "moment of inertia about body y"),
    ("Izz", "inertia", "shortest", "moment of inertia about body z"),
    ("cm_x", "len", "shortest", "centre of mass along body x"),
]
# The names as text, chosen by name only.
_NAMES = [
    ("formulation_name", "text", "%s", "the formulation flying"),
    ("event_name", "text", "%s", "the event's name on an event's row, else ''"),
]

_UNITS = {
    True: {"len": "ft", "spd": "ft/s", "pres": "lbf/ft^2", "acc": "ft/s^2",
           "mom": "slug*ft^2/s", "heat": "BTU/(ft^2*s)",
           "heatload": "BTU/ft^2", "mass": "slug", "inertia": "slug*ft^2"},
    False: {"len": "m", "spd": "m/s", "pres": "Pa", "acc": "m/s^2",
            "mom": "kg*m^2/s", "heat": "W/m^2", "heatload": "J/m^2",
            "mass": "kg", "inertia": "kg*m^2"},
}
_FIXED = {"s": "s", "deg": "deg", "one": "1", "rads": "rad/s", "text": "",
          "rad": "rad", "g": "g0", "index": "1"}


def mach_where_defined(mach, speed_of_sound):
    """Mach (arrays or numbers), NaN where the atmosphere gives no speed
    of sound: undefined, as the empty cell of trajectory.csv, where the
    record holds 0."""
    return np.where(np.asarray(speed_of_sound) > 0, mach, np.nan)


def _unit(kind, imperial):
    return _FIXED[kind] if kind in _FIXED else _UNITS[imperial][kind]


def chosen(text, amplitudes):
    """The column names [output] columns = text and amplitudes choose, in
    order (the library has validated the text): default, nesc (whose
    arrays keep nutate's default columns), or names separated by commas
    or blanks; amplitudes adds those of the seven not chosen."""
    t = (text or "default").strip()
    if t in ("default", "nesc"):
        names = [s[0] for s in _SPEC]
    else:
        names = [w for w in re.split(r"[,\s]+", t) if w]
    if amplitudes:
        names += [a[0] for a in _AMPLITUDES if a[0] not in names]
    return tuple(names)


_BY_NAME = {s[0]: s for s in _SPEC + _AMPLITUDES + _REENTRY + _NAMES}
AMPLITUDE_NAMES = tuple(a[0] for a in _AMPLITUDES)
REENTRY_NAMES = tuple(a[0] for a in _REENTRY)
# where the library's nutate_trajectory_values() puts them
REENTRY_FIRST = len(_SPEC) + len(_AMPLITUDES)
ALL_COLUMNS = REENTRY_FIRST + len(_REENTRY) + len(_NAMES)


def _header(name, kind, unit, formulations):
    if kind == "text":
        return name
    if kind == "index":  # the key: "formulation [0 NAME; 1 NAME]"
        return "%s [%s]" % (name, "; ".join(
            "%d %s" % (i, f) for i, f in enumerate(formulations)))
    return "%s [%s]" % (name, unit)


def columns(imperial, amplitudes=False, names=None, formulations=()):
    """The columns of trajectory.csv for [output] units (imperial or si)
    and amplitudes, or the chosen names (chosen()), in order:
    name -> Column; formulations: the model's, for the formulation
    column's header."""
    if names is not None:
        spec = [_BY_NAME[n] for n in names]
    else:
        spec = _SPEC + (_AMPLITUDES if amplitudes else [])
    out = {}
    for name, kind, fmt, doc in spec:
        unit = _unit(kind, imperial)
        header = _header(name, kind, unit, formulations)
        out[name] = Column(name, unit, header, fmt, doc)
    return out


def columns_si():
    """The library's columns (nutate_columns()): SI, angles in rad;
    formulation is an index and event 0 or 1 (unit "1")."""
    out = {}
    for name, kind, fmt, doc in _SPEC:
        unit = "rad" if kind == "deg" else _unit(kind, False)
        out[name] = Column(name, unit, "%s [%s]" % (name, unit), "%.17g",
                           doc)
    return out


def _decode(b):
    """An array of NUL-padded bytes as the narrowest str array."""
    s = np.char.decode(b, "utf-8", "replace")
    width = max(1, int(np.char.str_len(s).max())) if s.size else 1
    return s.astype("U%d" % width)


# libm's hypot and atan2, called once per value, so that the amplitude
# columns are those of the C writer to the last bit (numpy's vectorised
# versions may round differently).
_libm = ctypes.CDLL(ctypes.util.find_library("m") or "libm.so.6")
for _f in ("hypot", "atan2"):
    getattr(_libm, _f).restype = ctypes.c_double
    getattr(_libm, _f).argtypes = [ctypes.c_double, ctypes.c_double]


def _c2(f, a, b):
    return np.array([f(x, y) for x, y in zip(a.tolist(), b.tolist())],
                    dtype=float)


def _values(rec, imperial, deg, amplitudes=False, inertia=None):
    """name -> array for the numeric columns."""
    lf = FT if imperial else 1.0
    pf = PSF if imperial else 1.0
    env, st = rec["env"], rec["state"]
    v = {
        "time": rec["t"],
        "altitude": env["altitude"] / lf,
        "latitude": env["latitude"] * deg,
        "longitude": env["longitude"] * deg,
        "downrange": rec["downrange"] / lf,
        "speed": env["speed"] / lf,
        "flight_path_angle": env["flight_path_angle"] * deg,
        "angle_of_attack": env["alpha"] * deg,
        "dynamic_pressure": env["dynamic_pressure"] / pf,
        "mach": env["mach"],
        "inertial_speed": env["inertial_speed"] / lf,
        "gravity": env["gravity"] / lf,
        "step": rec["step"],
    }
    for i, c in enumerate("xyz"):
        v["P" + c] = st["P"][:, i] / lf
        v["V" + c] = st["V"][:, i] / lf
    for i in range(4):
        v["q%d" % (i + 1)] = st["q"][:, i].copy()
    for i in range(3):
        v["omega%d" % (i + 1)] = st["omega"][:, i].copy()
    for i, c in enumerate(("north", "east", "down")):
        v["v_" + c] = env["velocity_ned"][:, i] / lf
    for i, c in enumerate(("yaw", "pitch", "roll")):
        v[c] = env["euler"][:, i] * deg
    if amplitudes:
        q, w = st["q"], st["omega"]
        inertia = np.asarray(inertia, dtype=float)
        # H = I omega, term by term in the C writer's order.
        h = [inertia[i, 0] * w[:, 0] + inertia[i, 1] * w[:, 1] +
             inertia[i, 2] * w[:, 2] for i in range(3)]
        mf = SLUG_FT2 if imperial else 1.0
        v["A1"] = _c2(_libm.hypot, q[:, 0], q[:, 3])
        v["P1"] = _c2(_libm.atan2, q[:, 0], q[:, 3])
        v["A2"] = _c2(_libm.hypot, q[:, 1], q[:, 2])
        v["P2"] = _c2(_libm.atan2, q[:, 2], q[:, 1])
        v["H1"] = h[0] / mf
        v["Ah"] = _c2(_libm.hypot, h[1], h[2]) / mf
        v["Ph"] = _c2(_libm.atan2, h[1], h[2])
    return v


def _assemble(cols, values, text):
    dtype = [(name, text[name].dtype if name in text else np.float64)
             for name in cols]
    n = len(next(iter(values.values())))
    out = np.empty(n, dtype=dtype)
    for name in cols:
        out[name] = text[name] if name in text else values[name]
    return out


def _indices(rec, values, formulations):
    """The formulation as its index in formulations (the model's
    [formulation.NAME] sections, -1 for none), the event 1 on an event's
    row."""
    index = {n.encode(): i for i, n in enumerate(formulations)}
    values["formulation"] = np.array(
        [index.get(f, -1) for f in rec["formulation"].tolist()], dtype=float)
    values["event"] = (rec["name"] != b"").astype(float)


def trajectory(rec, imperial, amplitudes=False, inertia=None, names=None,
               reentry=None, formulations=()):
    """The rows' records (nutate_event as a numpy array) as trajectory.csv
    has them: a structured array, one field per column of
    columns(imperial, amplitudes, names), the names as str; reentry: the
    re-entry columns' arrays (name -> array, NaN for an empty cell), as
    the library computed them for the flight."""
    cols = columns(imperial, amplitudes, names, formulations)
    need = any(n in cols for n in AMPLITUDE_NAMES)
    values = _values(rec, imperial, DEG, need, inertia)
    _indices(rec, values, formulations)
    # what the run cannot give is an empty cell, NaN here (the library's
    # nt_column_unknowns)
    env = rec["env"]
    values["mach"] = mach_where_defined(values["mach"],
                                        env["air"]["speed_of_sound"])
    values["angle_of_attack"] = np.where(env["air_speed"] > 0,
                                         values["angle_of_attack"], np.nan)
    values.update(reentry or {})
    text = {"formulation_name": _decode(rec["formulation"]),
            "event_name": _decode(rec["name"])}
    return _assemble(cols, values, text)


def trajectory_si(rec, formulations):
    """The same rows in the library's SI columns (nutate_columns()):
    angles in rad, formulation as its index in formulations, event 1 on an
    event's row."""
    cols = columns_si()
    values = _values(rec, False, 1.0)
    _indices(rec, values, formulations)
    return _assemble(cols, values, {})


def shortest(x):
    """x as trajectory.csv writes a number (the library's
    nutate_format_shortest): the fewest significant digits that read back
    as x exactly, the nearest of them to x (Python's repr has the same
    digits); fixed notation for decimal exponents -4 to 15, else
    d.ddde+XX; no ".0" on a whole number, and 0 for -0."""
    x = x + 0.0
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    r = repr(x)
    return r[:-2] if r.endswith(".0") else r


def _number(fmt, x):
    if math.isnan(x):  # what the run cannot give: an empty cell
        return ""
    return shortest(x) if fmt == "shortest" else fmt % x


def format_csv(traj, cols):
    """traj (a trajectory() array) as the text of trajectory.csv: the
    header line and one line per row, each value formatted as the C
    writer formats it."""
    lines = [",".join(c.header for c in cols.values())]
    fields = [(traj[name].tolist(), c.format, c.unit == "" and
               traj.dtype[name].kind == "U") for name, c in cols.items()]
    for i in range(len(traj)):
        lines.append(",".join(v[i] if is_text else _number(fmt, v[i])
                              for v, fmt, is_text in fields))
    return "\n".join(lines) + "\n"
