"""Every call of the package: run, Model and its methods, Flight, Event,
Cost, plugins, describe, Context, the units, against the nutate program
and the library's own numbers."""
import configparser
import ctypes
import logging
import math
import os
import shutil

import numpy as np
import pytest

import nutate
from nutate import _lib

FT = 0.3048


def summary(path):
    """summary.ini as {section: {key: value text}}."""
    p = configparser.ConfigParser(interpolation=None)
    p.read(path)
    return {s: dict(p[s]) for s in p.sections()}


def g12(x, unit=""):
    return ("%.12g %s" % (x, unit)).strip()


def test_version():
    assert nutate.__version__ == nutate.library_version()
    assert nutate.__version__.count(".") == 2
    assert os.path.basename(nutate.library_path()).startswith("libnutate.so")


def test_run_is_nutate_run(steep_low, program, tmp_path):
    """The impact, every event and the cost of nutate.run are those of
    `nutate run`'s summary.ini, to its 12 digits."""
    status, stdout, _ = program("run", steep_low, "-o", str(tmp_path))
    assert status == 0
    s = summary(tmp_path / "summary.ini")
    f = nutate.run(steep_low)
    assert f.status == s["run"]["status"] == "completed"
    assert f.completed and f.impacted and f.message == ""
    imp = s["impact"]
    e = f.impact
    assert g12(e.time, "s") == imp["time"]
    assert g12(e.altitude / FT, "ft") == imp["altitude"]
    assert g12(math.degrees(e.latitude), "deg") == imp["latitude"]
    assert g12(e.value("downrange", "ft"), "ft") == imp["downrange"]
    assert g12(e.speed / FT, "ft/s") == imp["speed"]
    assert g12(e.angle_of_attack * 180 / math.pi, "deg") == \
        imp["angle_of_attack"]
    assert " ".join("%.15g" % (x / FT) for x in e.position) + " ft" == \
        imp["position"]
    assert " ".join("%.15g" % x for x in e.quaternion) == imp["quaternion"]
    assert e.formulation == imp["formulation"] == "unmodified"
    assert [ev.name for ev in f.events] == ["turbulence"]
    turb = f.event("turbulence")
    assert g12(turb.time, "s") == s["event.turbulence"]["time"]
    assert f.event("nothing") is None
    assert f.cost.rhs_evaluations == int(s["cost"]["rhs_evaluations"])
    assert f.cost.steps == int(s["cost"]["steps"])
    assert f.cost.rejected_steps == int(s["cost"]["rejected_steps"]) == 0
    assert f.cost.rereferences == int(s["run"]["rereferences"])
    assert f.cost.switches == int(s["run"]["formulation_switches"])
    assert f.cost.cpu_time > 0 and f.cost.wall_time > 0
    assert f.final is not None and f.final.time == e.time
    assert f.config == steep_low and f.formulations == ["unmodified"]
    assert "completed" in repr(f) and "impact" in repr(e).lower()


def test_event_attributes(steep_low):
    e = nutate.run(steep_low, trajectory=False).impact
    assert set(e.as_dict()) == set(nutate.Event.UNITS)
    for name, unit in nutate.Event.UNITS.items():
        assert nutate.Event.unit(name) == unit
        value = getattr(e, name)
        if unit in ("", ) and name != "has_aero":
            assert isinstance(value, str)
    for vec, n in (("position", 3), ("velocity", 3), ("quaternion", 4),
                   ("body_rates", 3), ("velocity_ned", 3),
                   ("euler_angles", 3), ("position_fixed", 3),
                   ("velocity_body", 3), ("wind_ned", 3), ("aero_force", 3),
                   ("aero_moment", 3)):
        assert getattr(e, vec).shape == (n,)
    assert abs(e.altitude) < 1e-6 * FT
    assert math.isclose(np.linalg.norm(e.velocity), e.inertial_speed)
    assert e.value("time", "ms") == e.time * 1000
    assert e.value("speed", "ft/s") == e.speed / FT
    assert e.value("latitude", "deg") == e.latitude / (math.pi / 180)
    with pytest.raises(nutate.ConfigError):
        e.value("speed", "ft")
    assert e.has_aero and e.density > 0 and math.isnan(e.mach)
    assert e.name == "impact" and e.step > 0


def test_trajectory_columns(steep_low):
    f = nutate.run(steep_low)
    t = f.trajectory
    assert list(t.dtype.names) == list(f.columns)
    assert f.units["altitude"] == "ft" and f.units["time"] == "s"
    assert f.columns["dynamic_pressure"].header == "dynamic_pressure [lbf/ft^2]"
    assert f.columns["formulation"].unit == "1" and \
        f.columns["formulation"].header == "formulation [0 unmodified]"
    assert t["time"][0] == 0 and t["altitude"][0] == 500000
    assert abs(t["altitude"][-1]) < 1e-5
    assert np.all(np.diff(t["time"]) > 0)
    assert t["event"][-1] == 1 and t["event"].sum() == 2  # turbulence, impact
    assert set(t["formulation"]) == {0.0}
    assert t.dtype.kind == "V" and all(
        t.dtype[n].kind == "f" for n in t.dtype.names)  # numbers only
    named = nutate.run(steep_low, ["output.columns=time event_name "
                                   "formulation_name"]).trajectory
    assert named["event_name"][-1] == "impact"
    assert "turbulence" in set(named["event_name"])
    assert set(named["formulation_name"]) == {"unmodified"}
    assert len(t) == len(f.records)
    # In memory only: no directory was made.
    assert not os.path.exists("nutate-out")


def test_trajectory_si_is_the_library_columns(steep_low):
    """trajectory_si equals, bit for bit, what the library's observer
    hands out (nutate_columns(), nutate_observer.values)."""
    m = nutate.Model(steep_low)
    f = m.fly()
    n = ctypes.c_size_t()
    cols = _lib.nutate_columns(ctypes.byref(n))
    names = [_lib.text(cols[i].name) for i in range(n.value)]
    units = [_lib.text(cols[i].unit) for i in range(n.value)]
    si = f.trajectory_si
    assert list(si.dtype.names) == names
    assert [c.unit for c in f.columns_si().values()] == units
    assert [c.unit for c in nutate.columns_si().values()] == units

    rows = []

    @_lib.observer_values_fn
    def values(user, v, count, err):
        rows.append([v[i] for i in range(count)])
        return 0

    obs = _lib.nutate_observer(values=values)
    opts = _lib.nutate_fly_options(observer=ctypes.pointer(obs))
    raw = _lib.nutate_flight()
    err = _lib.nt_err()
    assert _lib.nutate_model_fly(m._handle, ctypes.byref(opts),
                                 ctypes.byref(raw), ctypes.byref(err)) == 0
    _lib.nutate_flight_clear(ctypes.byref(raw))
    lib_rows = np.array(rows)
    ours = np.array([list(r) for r in si.tolist()])
    assert lib_rows.shape == ours.shape
    assert np.array_equal(lib_rows, ours)


def test_rows(steep_low):
    m = nutate.Model(steep_low)
    every = m.fly(every_step=True)
    assert len(every.trajectory) == every.cost.steps + len(every.events) + 1
    five = m.fly(interval=5)
    t = five.trajectory
    plain = t["time"][t["event"] == 0]
    assert np.all(np.isclose(plain % 5, 0, atol=0.07) |
                  np.isclose(plain % 5, 5, atol=0.07))
    assert len(five.trajectory) < len(m.fly().trajectory)
    # as text with a unit, as in a config
    assert m.fly(interval="5 s").trajectory.tobytes() == t.tobytes()
    assert len(m.fly(interval="1/12 min").trajectory) == len(t)
    none = m.fly(trajectory=False)
    assert none.trajectory is None and none.records is None
    assert none.trajectory_si is None
    with pytest.raises(ValueError):
        none.trajectory_csv()
    assert none.impact.time == every.impact.time


def test_output_files(steep_low, tmp_path):
    out = tmp_path / "a" / "b"
    f = nutate.run(steep_low, output=str(out))
    assert (out / "trajectory.csv").exists() and (out / "summary.ini").exists()
    assert f.output_error is None
    other = tmp_path / "c"
    nutate.run(steep_low, {"output.directory": str(other)}, output=True)
    assert (other / "summary.ini").exists()
    nutate.run(steep_low, output=out / "p")  # a path object
    assert (out / "p" / "summary.ini").exists()


def test_model(steep_low, tmp_path):
    m = nutate.Model(steep_low, {"simulation.stop_altitude": "100000 ft"})
    a, b = m.fly(), m.fly()
    assert a.impact.time == b.impact.time
    assert np.array_equal(a.impact.position, b.impact.position)
    assert a.cost.rhs_evaluations == b.cost.rhs_evaluations
    assert a.trajectory.tobytes() == b.trajectory.tobytes()  # NaN too
    info = m.info
    assert info["integrator"] == "rk4" and info["policy"] == "fixed"
    assert info["formulations"] == ("unmodified",)
    assert info["imperial"] is True
    assert info["stop_altitude"] == 100000 * FT
    assert info["vehicle"]["mass"] > 0 and info["planet"]["gm"] > 0
    assert info["config"] == steep_low
    assert m.formulations == ["unmodified"]
    assert m.get("initial.speed") == "12000 ft/s"
    assert m.get("simulation.end_time") is None
    assert m.get("simulation.stop_altitude") == "100000 ft"
    assert "[initial]" in m.text() and "100000 ft" in m.text()
    assert "steep-low.ini" in repr(m)
    c = m.copy()
    assert c.fly().impact.time == a.impact.time
    with nutate.Model(steep_low) as w:
        assert w.fly(trajectory=False).completed
    with pytest.raises(ValueError):
        w.fly()


def test_set_and_fly_changes(steep_low):
    m = nutate.Model(steep_low)
    base = m.fly(trajectory=False)
    # fly(changes): this flight only.
    text = m.fly({"initial.flight_path_angle": "-74 deg"}, trajectory=False)
    assert text.impact.time != base.impact.time
    assert m.get("initial.flight_path_angle") == "-75 deg"
    assert m.fly(trajectory=False).impact.time == base.impact.time
    kw = m.fly(initial__flight_path_angle="-74 deg", trajectory=False)
    assert kw.impact.time == text.impact.time
    si = m.fly({"initial.flight_path_angle": math.radians(-74)},
               trajectory=False)
    assert si.impact.time == text.impact.time
    # set(changes): for good.
    m.set({"initial.flight_path_angle": "-74 deg"})
    assert m.get("initial.flight_path_angle") == "-74 deg"
    assert m.fly(trajectory=False).impact.time == text.impact.time
    m.set(initial__flight_path_angle="-75 deg")
    assert m.fly(trajectory=False).impact.time == base.impact.time
    # Booleans, integers, vectors.
    amp = m.fly({"output.amplitudes": True})
    assert "A1" in amp.trajectory.dtype.names
    assert "A1" not in m.fly().trajectory.dtype.names
    rates = m.fly({"initial.body_rates": [20.0, 0.005, -0.003]},
                  trajectory=False)
    assert rates.impact.time == base.impact.time
    rates = m.fly({"initial.body_rates": np.array([20.0, 0.005, -0.002])},
                  trajectory=False)
    assert rates.impact.time != base.impact.time


def test_from_text(steep_low):
    with open(steep_low) as f:
        text = f.read()
    m = nutate.Model.from_text(text, {"policy.step": "1/8 s"}, name="mine")
    f = m.fly(trajectory=False)
    assert f.completed and m.info["config"] == "mine"
    assert f.impact.time == nutate.run(
        steep_low, ["policy.step=1/8 s"], trajectory=False).impact.time
    bad = text.replace("speed = 12000 ft/s", "speed = 1 furlong/s")
    line = bad.splitlines().index("speed = 1 furlong/s") + 1
    with pytest.raises(nutate.ConfigError) as e:
        nutate.Model.from_text(bad, name="t")
    assert str(e.value).startswith("t:%d: [initial] speed" % line)
    assert (e.value.file, e.value.line) == ("t", line)


def test_overrides_as_numbers(steep_low):
    text = nutate.run(steep_low, {"initial.speed": "12100 ft/s"},
                      trajectory=False)
    number = nutate.run(steep_low, {"initial.speed": 12100 * FT},
                        trajectory=False)
    assert text.impact.time == number.impact.time
    vec = nutate.run(steep_low, {"initial.body_rates": [20, 0.005, -0.003],
                                 "output.amplitudes": False},
                     trajectory=False)
    assert vec.impact.time == nutate.run(steep_low,
                                         trajectory=False).impact.time
    # Anything changes before the model is built: another plugin, another
    # formulation instance.
    alt = nutate.run(steep_low, ["formulation.alt.plugin=angular-momentum",
                                 "policy.formulation=alt"], trajectory=False)
    assert alt.formulations == ["unmodified", "alt"]
    assert alt.impact.formulation == "alt"
    assert alt.impact.time != nutate.run(steep_low,
                                         trajectory=False).impact.time


def test_plugins_and_describe():
    found = {p.name: p for p in nutate.plugins()}
    # search-path order: one directory here, its files by name
    files = [os.path.basename(p.file) for p in nutate.plugins()]
    assert files == sorted(files) and len(set(files)) > 10
    for name in ("quaternion", "angular-momentum", "exponential",
                 "thesis-cone", "fixed", "us1976"):
        assert name in found
    cone = found["thesis-cone"]
    assert cone.kind == "aero" and cone.abi[0] == 1 and cone.version
    assert cone.file.endswith(".so") and os.path.exists(cone.file)
    p = cone.param("turbulence_altitude")
    assert p.type == "real" and p.unit == "ft"
    with pytest.raises(KeyError):
        cone.param("nothing")
    assert nutate.describe("thesis-cone") == cone
    init = nutate.describe("initial")
    assert init.kind == "section" and init.name == "initial"
    speed = init.param("speed")
    assert speed.type_name == "number with a unit" and speed.min == 0
    assert speed.min_exclusive and speed.max_exclusive
    body = init.param("body_rates")
    assert body.type == "vector" and body.count == 3 and body.required
    sim = nutate.describe("simulation")
    integ = sim.param("integrator")
    assert integ.type == "enum" and "dop853" in integ.choices
    assert integ.default == "rk4"
    fs = nutate.describe("formulation.fast")
    assert fs.kind == "plugin section" and \
        {p.kind for p in fs.plugins} == {"formulation"}
    disp = nutate.describe("dispersion")  # as `nutate describe dispersion`
    assert disp.kind == "section"
    assert {p.key for p in disp.params} >= {"seed", "runs"}
    assert disp.param("seed").type == "int"
    ctx = nutate.default_context()
    names = [s.name for s in ctx.sections()]
    assert names[:5] == ["simulation", "planet", "vehicle", "initial",
                         "output"]
    assert "dispersion" in names and "dispersion.*" in names
    assert ctx.broken() == []
    assert ctx.search_path()[-1].endswith("plugins")
    assert ctx.plugin("fixed").kind == "policy"


def test_describe_a_plugin_file(tmp_path):
    """A path describes that file's plugins, as `nutate describe PATH`
    and a config's `plugin = PATH`: a copy elsewhere is the copy, whatever
    the search path holds of its name."""
    cone = nutate.describe("thesis-cone")
    copy = tmp_path / "my-cone.so"
    shutil.copy(cone.file, copy)
    mine = nutate.describe(str(copy))
    assert mine.name == "thesis-cone" and mine.file == str(copy)
    assert mine.params == cone.params
    bands = nutate.describe("altitude-bands").file
    both = nutate.plugin_file(bands)
    assert [p.name for p in both] == ["altitude-bands", "adaptive"]
    with pytest.raises(nutate.ConfigError,
                       match=r"holds 2 plugins \(altitude-bands, adaptive\)"):
        nutate.describe(bands)
    text = tmp_path / "notes.so"
    text.write_text("not a plugin\n")
    with pytest.raises(nutate.ConfigError, match="notes.so"):
        nutate.describe(str(text))


def test_context_of_its_own(tmp_path, steep_low):
    ctx = nutate.Context(plugin_path=str(tmp_path))
    assert ctx.search_path()[0] == str(tmp_path)
    assert ctx.plugins() == nutate.plugins()
    f = nutate.run(steep_low, context=ctx, trajectory=False)
    assert f.impact.time == nutate.run(steep_low, trajectory=False).impact.time


def test_plugin_logs_reach_logging(config, caplog):
    with caplog.at_level(logging.INFO, logger="nutate"):
        f = nutate.run(config("formulations/angular-momentum-steep-low.ini"),
                       trajectory=False)
    assert f.completed
    records = [r for r in caplog.records if r.name == "nutate"]
    assert records and records[0].levelno == logging.INFO
    assert records[0].getMessage().startswith("angular-momentum: ")


def test_units():
    assert nutate.unit_factor("ft") == FT
    assert nutate.unit_factor("ft/s", like="m/s") == FT
    assert nutate.unit_factor("deg", like="rad") == math.pi / 180
    assert nutate.unit_factor("rad/rad", like="1") == 1
    assert nutate.quantity("1/16 s", "s") == 0.0625
    assert nutate.quantity("12000 ft/s", "m/s") == 12000 * FT
    assert nutate.quantity("0", "ft") == 0  # a bare number: 0 alone
    with pytest.raises(nutate.ConfigError, match="'3.5 ft'"):
        nutate.quantity("3.5", "ft")
    assert nutate.quantity("3.5", "") == 3.5
    assert nutate.si_unit("ft/s") == "m/s" and nutate.si_unit("deg") == "rad"
    assert nutate.si_unit("slug*ft^2") == "kg*m^2" and nutate.si_unit("") == ""
    assert nutate.quantity("8 63.9 64.1 slug*ft^2", "kg*m^2", 3)[0] == \
        8 * nutate.unit_factor("slug*ft^2")
    assert nutate.dimension("ft/s") == "speed"
    assert nutate.dimension("rad/rad") == "dimensionless"


def test_columns():
    imp = nutate.columns(True)
    si = nutate.columns(False, amplitudes=True)
    assert imp["altitude"].unit == "ft" and si["altitude"].unit == "m"
    assert si["latitude"].unit == "deg" and "Ph" in si
    assert si["H1"].unit == "kg*m^2/s"
    assert list(nutate.columns_si())[-1] == "event"


def test_summary_provenance(program, steep_low, tmp_path):
    """summary.ini's [provenance]: this nutate's version, a UTC date, the
    config's SHA-256 and every -s override, and each plugin's name,
    version, file and SHA-256, all checked against the files themselves
    (hashlib); configparser reads it (no key twice)."""
    import hashlib
    import re

    def sha256(path):
        with open(path, "rb") as f:
            return hashlib.sha256(f.read()).hexdigest()

    out = tmp_path / "run"
    status, _, err = program("run", steep_low, "-s", "initial.speed=12100 ft/s",
                             "-s", "policy.step=1/32 s", "-o", str(out))
    assert status == 0, err
    p = configparser.ConfigParser(interpolation=None)
    p.read(out / "summary.ini")
    prov = p["provenance"]
    assert prov["nutate"] == nutate.library_version()
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", prov["date"])
    assert prov["config_sha256"] == sha256(steep_low)
    sets = [v for k, v in prov.items() if k.startswith("override_")]
    assert "initial.speed=12100 ft/s" in sets
    assert "policy.step=1/32 s" in sets
    plugins = {k: v.split() for k, v in prov.items()
               if k.startswith("plugin.")}
    assert set(plugins) == {"plugin.atmosphere", "plugin.aero",
                            "plugin.formulation.unmodified", "plugin.policy"}
    for name, version, path, digest in plugins.values():
        assert os.path.isfile(path) and digest == sha256(path), name
    assert plugins["plugin.atmosphere"][0] == "exponential"


def test_wide_tolerance_one_event(steep_low):
    """An event tolerance wider than a step's fall (1000 ft at about 800
    ft a step) takes the turbulence boundary once: a guard taken inside
    its tolerance is not taken again until it has left it."""
    f = nutate.run(steep_low, {"simulation.event_tolerance": "1000 ft"},
                   trajectory=False)
    assert [e.name for e in f.events].count("turbulence") == 1
    assert f.completed


def test_event_mach_without_speed_of_sound(steep_low, config):
    """Where the atmosphere gives no speed of sound (the thesis' exponential
    one) an event's Mach number is NaN, as the trajectory's column is; with
    one (us1976) it is the trajectory's number."""
    m = nutate.Model(steep_low)
    f = m.fly()
    assert math.isnan(f.impact.mach)
    assert np.isnan(f.trajectory["mach"][-1])
    std = nutate.Model(config("nesc/case01.ini")).fly()  # us1976
    last = std.events[-1]
    assert last.mach > 0
    assert last.mach == std.trajectory_si["mach"][-1]
