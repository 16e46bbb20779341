"""Sweeps: a model built once and flown with values changed, against a
model built afresh from the config with each value, bit for bit; the
model as it was after every flight; no config read and no plugin file
opened again."""
import math
import os
import shutil

import numpy as np

import nutate

FT = 0.3048


def same(a, b):
    """Two flights are the same, bit for bit: impact, events, cost,
    trajectory."""
    assert a.status == b.status and a.message == b.message
    ea, eb = a.impact or a.final, b.impact or b.final
    assert ea.time == eb.time
    assert np.array_equal(ea.position, eb.position)
    assert np.array_equal(ea.velocity, eb.velocity)
    assert np.array_equal(ea.quaternion, eb.quaternion)
    assert np.array_equal(ea.body_rates, eb.body_rates)
    assert [e.time for e in a.events] == [e.time for e in b.events]
    for k in ("rhs_evaluations", "steps", "rejected_steps", "rereferences",
              "switches"):
        assert getattr(a.cost, k) == getattr(b.cost, k)
    if a.records is not None and b.records is not None:
        assert a.records.tobytes() == b.records.tobytes()


STEPS = ["1/16 s", "1/8 s", "1/32 s", "0.1 s", "1/8 s"]


def test_step_sweep(steep_low):
    model = nutate.Model(steep_low)
    for step in STEPS:
        swept = model.fly({"policy.step": step}, check=False)
        fresh = nutate.run(steep_low, {"policy.step": step}, check=False)
        same(swept, fresh)


def test_sweep_in_si(steep_low):
    """Numbers are SI (nutate_model_set_real): the same flights as text."""
    model = nutate.Model(steep_low)
    for deg in (-75.0, -60.0, -45.5, -30.25):
        by_number = model.fly({"initial.flight_path_angle": math.radians(deg)},
                              trajectory=False)
        by_text = nutate.run(steep_low, {"initial.flight_path_angle":
                                         repr(math.radians(deg)) + " rad"},
                             trajectory=False)
        same(by_number, by_text)
        assert math.isclose(by_number.impact.time, nutate.run(
            steep_low, {"initial.flight_path_angle": "%r deg" % deg},
            trajectory=False).impact.time, rel_tol=1e-12)


def test_two_keys_and_vectors(steep_low):
    model = nutate.Model(steep_low)
    grid = [({"initial.speed": "12100 ft/s", "policy.step": "1/32 s"}),
            ({"vehicle.inertia": [8 * 1.3558179483314004, 70.0, 70.0]}),
            ({"initial.speed": 3700.0}),
            ({"atmosphere.density0": "2.6e-6 slug/ft^3"}),
            ({"vehicle.inertia": "8 63.9 64.1 slug*ft^2",
              "atmosphere.halving_altitude": "14000 ft"}),
            ({})]
    for changes in grid:
        swept = model.fly(changes)
        fresh = nutate.run(steep_low, changes)
        same(swept, fresh)


def test_a_sweep_of_numbers(steep_low):
    """The same keys set to new numbers at every flight (a campaign's
    sweep, which skips parsing the names after the first flight) fly as
    models built from the text, also when a flight of the sweep changes a
    value to text, to a numpy number or to an int, or changes nothing."""
    model = nutate.Model(steep_low)
    base = model.fly(trajectory=False)
    rates = [20.0, 0.005, -0.003]
    sweep = []
    for i in range(6):
        sweep.append({"initial.speed": 3650.0 + 10.0 * i,
                      "initial.body_rates": [r * (1 + 0.01 * i)
                                             for r in rates]})
    sweep[3]["initial.speed"] = "12000 ft/s"
    sweep[4]["initial.speed"] = np.float64(3700.0)
    sweep[5]["initial.body_rates"] = [20, 0, 0]
    for changes in sweep + [{}] + sweep[:2]:
        swept = model.fly(changes, trajectory=False)
        si = {"initial.speed": " m/s", "initial.body_rates": " rad/s"}
        text = {k: (" ".join(repr(float(x)) for x in v) + si[k]
                    if isinstance(v, list) else
                    v if isinstance(v, str) else repr(float(v)) + si[k])
                for k, v in changes.items()}
        same(swept, nutate.run(steep_low, text, trajectory=False))
        if not changes:
            same(swept, base)
    same(model.fly(trajectory=False), base)


def test_the_model_is_restored(steep_low, config):
    """After fly(changes) the model flies as built; keys the config does
    not have (with a default, or without one) are undone too."""
    model = nutate.Model(steep_low)
    base = model.fly()
    text = model.text()
    for changes in ({"initial.speed": "13000 ft/s"},
                    {"simulation.rtol": 1e-6},            # has a default
                    {"simulation.end_time": "10 s"},      # has none
                    {"initial.velocity_frame": "earth"},
                    {"policy.step": "1/8 s", "simulation.end_time": 5.0}):
        changed = model.fly(changes)
        fresh = nutate.run(steep_low, changes)
        same(changed, fresh)
        same(model.fly(), base)
        assert model.text() == text
        assert model.get("simulation.end_time") is None
    ended = model.fly({"simulation.end_time": "10 s"})
    assert not ended.impacted and ended.event("end") is not None
    assert ended.final.time == 10


def test_no_config_read_and_no_plugin_loaded(steep_low, tmp_path):
    """The config and the plugin files may go once the model is built:
    changes never read the one nor open the other again (a plugin's
    section re-creates its instance from the file already loaded)."""
    cfg = tmp_path / "case.ini"
    shutil.copy(steep_low, cfg)
    plugins = tmp_path / "plugins"
    shutil.copytree(os.path.dirname(nutate.describe("quaternion").file),
                    plugins, ignore=shutil.ignore_patterns("*.p"))
    ctx = nutate.Context(plugin_path=[str(plugins)], default_path=False)
    model = nutate.Model(str(cfg), context=ctx)
    base = model.fly(trajectory=False)
    os.remove(cfg)
    shutil.rmtree(plugins)
    for changes in ({"atmosphere.density0": "2.6e-6 slug/ft^3"},
                    {"aero.turbulence_factor": 5},
                    {"vehicle.mass": "51 slug"},
                    {"initial.speed": "12100 ft/s"}, {}):
        f = model.fly(changes, trajectory=False)
        assert f.completed
    same(model.fly(trajectory=False), base)


def test_set_persists(steep_low):
    model = nutate.Model(steep_low)
    model.set({"policy.step": "1/32 s"})
    fine = nutate.run(steep_low, {"policy.step": "1/32 s"})
    same(model.fly(), fine)
    same(model.fly({"initial.speed": "12100 ft/s"}),
         nutate.run(steep_low, {"policy.step": "1/32 s",
                                "initial.speed": "12100 ft/s"}))
    same(model.fly(), fine)
    same(model.copy().fly(), fine)


def test_a_longer_sweep(steep_low):
    """200 flights of one model: the same as every tenth flown afresh."""
    model = nutate.Model(steep_low, {"simulation.stop_altitude":
                                     "100000 ft"})
    speeds = np.linspace(11000, 13000, 200) * FT
    times = []
    for i, v in enumerate(speeds):
        f = model.fly({"initial.speed": float(v)}, trajectory=False)
        times.append(f.impact.time)
        if i % 10 == 0:
            same(f, nutate.run(steep_low, {"simulation.stop_altitude":
                                           "100000 ft",
                                           "initial.speed": float(v)},
                               trajectory=False))
    assert np.all(np.diff(times) < 0)  # faster: there sooner
