"""The trajectory in memory is trajectory.csv: for a range of configs, the
arrays of Flight.trajectory, printed as the library's CSV writer prints
each column (the shortest digits that read back, Python's repr), are the
text of the trajectory.csv that `nutate run` writes for the same run,
character for character, and the file's numbers read back are the arrays
bit for bit; the impact is that of its summary.ini."""
import configparser
import math
import os

import numpy as np
import pytest

import nutate

CASES = [
    ("thesis/steep-low.ini", []),
    ("thesis/shallow-high.ini", ["output.units=si"]),
    ("thesis/steep-high.ini", ["output.amplitudes=true"]),
    ("thesis/shallow-low.ini", ["output.interval=0 s",
                                "simulation.stop_altitude=300000 ft"]),
    ("schedules/hybrid1-steep-low.ini", []),
    ("formulations/angular-momentum-shallow-low.ini",
     ["output.amplitudes=yes", "output.units=si"]),
    ("nesc/case02.ini", []),
    ("nesc/case06.ini", ["output.interval=1/4 s"]),
    ("splitting/strang-steep-low.ini", []),
    ("thesis/steep-low.ini",
     ["output.columns=event altitude, P1 mach formulation time omega1"]),
    ("formulations/angular-momentum-shallow-low.ini",
     ["output.columns=time,Ah,latitude", "output.amplitudes=true",
      "output.units=si"]),
    ("thesis/steep-low.ini",
     ["output.columns=time g_load heading sideslip bank heating_rate "
      "heat_load",
      "vehicle.nose_radius=0.5 ft", "output.interval=0.25 s"]),
    ("thesis/shallow-high.ini",  # no nose radius: heating_rate is empty
     ["output.columns=time heating_rate, g_load altitude",
      "output.units=si"]),
]


def ids(case):
    return case[0].replace("/", "-")[:-4] + ("+" if case[1] else "")


@pytest.fixture(scope="module", params=CASES, ids=ids)
def pair(request, config, program, tmp_path_factory):
    rel, sets = request.param
    path = config(rel)
    if not os.path.exists(path):
        pytest.skip("%s is not in this tree" % rel)
    out = tmp_path_factory.mktemp("run")
    args = ["run", path, "-o", str(out)]
    for s in sets:
        args += ["-s", s]
    status, _, stderr = program(*args)
    assert status == 0, stderr
    flight = nutate.run(path, sets)
    return flight, out


def test_csv_text(pair):
    flight, out = pair
    with open(out / "trajectory.csv") as f:
        expected = f.read()
    ours = flight.trajectory_csv()
    if ours != expected:  # the first difference, readably
        a, b = expected.splitlines(), ours.splitlines()
        for i, (x, y) in enumerate(zip(a, b)):
            assert y == x, "row %d differs" % i
        assert len(b) == len(a)
    assert ours == expected


def test_columns_are_the_header(pair):
    flight, out = pair
    with open(out / "trajectory.csv") as f:
        header = f.readline().rstrip("\n").split(",")
    assert [c.header for c in flight.columns.values()] == header
    assert list(flight.trajectory.dtype.names) == [
        h.split(" [")[0] for h in header]


def test_numbers_parse_back(pair):
    """Each numeric column read from the file is the array, exactly: the
    file prints every number with the digits that read back as the same
    double (a check independent of the text)."""
    flight, out = pair
    rows = np.genfromtxt(out / "trajectory.csv", delimiter=",", names=True,
                         dtype=None, encoding="utf-8")
    t = flight.trajectory
    assert len(rows) == len(t)
    for name, col in flight.columns.items():
        got = rows[rows.dtype.names[list(flight.columns).index(name)]]
        if t.dtype[name].kind == "U":
            continue  # the text columns: test_csv_text
        assert col.format == "shortest", name
        if got.dtype.kind == "b":  # genfromtxt's reading of no value at all
            assert np.isnan(t[name]).all(), name
            continue
        assert np.array_equal(np.asarray(got, dtype=float), t[name] + 0.0,
                              equal_nan=True), name


def test_summary(pair):
    flight, out = pair
    p = configparser.ConfigParser(interpolation=None)
    p.read(out / "summary.ini")
    e = flight.impact or flight.final
    section = "impact" if flight.impacted else "final"
    unit = p[section]["altitude"].split()[-1]  # the chosen columns may
    lf = {"ft": 0.3048, "m": 1.0}[unit]        # have no altitude
    assert p[section]["time"] == "%.12g s" % e.time
    assert p[section]["altitude"] == "%.12g %s" % (e.altitude / lf, unit)
    assert p[section]["longitude"] == "%.12g deg" % (e.longitude * 180 /
                                                     math.pi)
    assert p[section]["formulation"] == e.formulation
    assert int(p["cost"]["rhs_evaluations"]) == flight.cost.rhs_evaluations
    assert int(p["cost"]["steps"]) == flight.cost.steps
    names = [s for s in p.sections() if s.startswith("event.")]
    assert len(names) == len(flight.events)
    for s, ev in zip(names, flight.events):
        assert s.split(".")[1] == ev.name
        assert p[s]["time"] == "%.12g s" % ev.time


def test_event_rows(pair):
    """A row at t = 0, one at each event, the impact (or the end) last."""
    flight, _ = pair
    t = flight.trajectory
    if "event" not in t.dtype.names:
        pytest.skip("no event column chosen")
    assert t["time"][0] == 0.0
    # the event column is 1 on an event's row; its record has the name
    assert set(t["event"].tolist()) <= {0.0, 1.0}
    names = flight.records["name"][t["event"] == 1]
    named = [n.decode() for n in names]
    assert named == [e.name for e in flight.events] + (
        ["impact"] if flight.impacted else [])
    rec = flight.records[-1]
    assert rec["t"] == (flight.impact or flight.final).time


def test_the_library_columns_are_ours():
    """The package's table of trajectory.csv's columns is the library's
    (nutate_trajectory_column): the same names in the same order, so that
    nutate_trajectory_values() fills what the package reads."""
    import ctypes
    from nutate import _lib, _trajectory
    unit, doc = ctypes.c_char_p(), ctypes.c_char_p()
    names = []
    while True:
        n = _lib.nutate_trajectory_column(len(names), 0, ctypes.byref(unit),
                                          ctypes.byref(doc))
        if not n:
            break
        names.append(n.decode())
    assert names == list(_trajectory._BY_NAME)
    assert len(names) == _trajectory.ALL_COLUMNS == _lib.TRAJECTORY_COLUMNS


def test_default_file_is_numbers(pair):
    """Unless text columns are chosen, trajectory.csv is numbers only:
    numpy.genfromtxt reads it with the delimiter and the header line alone
    (an empty cell is NaN), and numpy.loadtxt too when no cell is empty;
    both get the arrays."""
    flight, out = pair
    t = flight.trajectory
    if any(t.dtype[n].kind == "U" for n in t.dtype.names):
        pytest.skip("text columns chosen")
    path = out / "trajectory.csv"
    a = np.genfromtxt(path, delimiter=",", skip_header=1, ndmin=2)
    empty = any(np.isnan(t[n]).any() for n in t.dtype.names)
    if not empty:
        assert np.array_equal(a, np.loadtxt(path, delimiter=",",
                                            skiprows=1, ndmin=2))
    assert a.shape == (len(t), len(t.dtype.names))
    for k, name in enumerate(t.dtype.names):
        assert np.array_equal(a[:, k], t[name] + 0.0, equal_nan=True), name


def test_docstring_says_the_column_types(steep_low):
    """help(Flight) says what the trajectory's formulation and event
    columns hold: float64 numbers, as the array has them."""
    t = nutate.run(steep_low).trajectory
    assert t.dtype["formulation"] == np.float64
    assert t.dtype["event"] == np.float64
    doc = " ".join(nutate.Flight.__doc__.split())
    assert "formulation and event are str" not in doc
    assert "formulation is a float64" in doc and "event a float64" in doc
