"""Errors: every case of the catalogue of bad configurations (tests/bad)
through the package, with the message the nutate program prints, word
for word; the flights that do not complete; bad input of every kind,
which must raise, never crash."""
import ctypes
import glob
import logging
import os
import re
import signal
import shlex
import threading
import time

import numpy as np
import pytest

import nutate
from nutate import _model

CATALOGUE = os.path.join(os.environ.get("NUTATE_SOURCE_ROOT", ""), "tests",
                         "bad")
# Cases the package has no equivalent of: an option of the program,
# [dispersion] keys, which the mc application checks (not yet a library),
# and the files of the study and regress applications.
NOT_PYTHON = {"unexpected-argument": "an option of the program",
              "output-directory-twice":
                  "the program's -o, an override here, which a key the "
                  "file gives twice refuses",
              "dispersion-unknown-key": "checked by `nutate mc`",
              "dispersion-bare-number": "checked by `nutate mc`",
              "dispersion-number-underflow": "checked by `nutate mc`",
              "dispersion-seed-2p64": "checked by `nutate mc`",
              "dispersion-seed-negative": "checked by `nutate mc`",
              "dispersion-correlation-twice": "checked by `nutate mc`",
              "dispersion-sigma-negative": "checked by `nutate mc`",
              "dispersion-correlation-out-of-range":
                  "checked by `nutate mc`",
              "dispersion-correlation-nan": "checked by `nutate mc`",
              "dispersion-overflow": "checked by `nutate mc`",
              "check-study-bad-key": "a study file, checked by `nutate study`",
              "dispersion-correlations-inconsistent":
                  "checked by `nutate mc`",
              "check-study-bad-overlay":
                  "a study file, checked by `nutate study`",
              "check-study-bad-set":
                  "a study file, checked by `nutate study`",
              "check-manifest-bad-run":
                  "a regression manifest, checked by `nutate regress`",
              "check-manifest-bad-value":
                  "a regression manifest, checked by `nutate regress`",
              "check-study-missing-config":
                  "a study file, checked by `nutate study`",
              "check-manifest-missing-config":
                  "a regression manifest, checked by `nutate regress`",
              "check-manifest-axis-no-values":
                  "a regression manifest, checked by `nutate regress`",
              "check-manifest-case-without-config":
                  "a regression manifest, checked by `nutate regress`",
              "check-manifest-baselines-not-directory":
                  "a regression manifest, checked by `nutate regress`"}


def header(path):
    """The catalogue case's header: {"expect-status": ..., "args": ...}."""
    out = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^; ([a-z-]+): (.*)$", line.rstrip("\n"))
            if not m:
                if not line.startswith(";"):
                    break
                continue
            if m.group(1) == "setup":  # repeatable
                out.setdefault("setup", []).append(m.group(2))
            else:
                out[m.group(1)] = m.group(2)
    return out


def split_args(text):
    """The driver's reading of args: -s and -o take everything up to the
    next option; single quotes group words."""
    words = shlex.split(text)
    out, i = [], 0
    while i < len(words):
        opt = words[i]
        j = i + 1
        while j < len(words) and words[j] not in ("-s", "-o", "-v"):
            j += 1
        out.append((opt, " ".join(words[i + 1:j])))
        i = j
    return out


def substitute(text, tmp):
    return (text.replace("@TESTPLUGINS@", os.environ["NUTATE_TEST_PLUGINS"])
            .replace("@TMPDIR@", str(tmp)))


def do_setup(line):
    """One `; setup:` line of a case, as tests/tools/run_catalogue.c does
    it: `mkfifo PATH`, or `sparse PATH BYTES` (a file of that size)."""
    words = line.split()
    if words[0] == "mkfifo" and len(words) == 2:
        os.mkfifo(words[1])
    elif words[0] == "sparse" and len(words) == 3:
        with open(words[1], "wb") as f:
            f.truncate(int(words[2]))
    else:
        raise AssertionError("unknown setup line: " + line)


def cases():
    return sorted(os.path.basename(p)[:-4]
                  for p in glob.glob(os.path.join(CATALOGUE, "*.ini")))


@pytest.mark.parametrize("case", cases())
def test_catalogue(case, tmp_path, program):
    """The case flown by the package raises ConfigError (status 2) or
    SimulationError (status 1) whose message is what the program prints
    after "nutate: " on its first line of stderr."""
    if case in NOT_PYTHON:
        pytest.skip(NOT_PYTHON[case])
    src = os.path.join(CATALOGUE, case + ".ini")
    h = header(src)
    with open(src) as f:
        text = f.read()
    path = src
    if "@TESTPLUGINS@" in text or "@TMPDIR@" in text:
        path = str(tmp_path / (case + ".ini"))
        with open(path, "w") as f:
            f.write(substitute(text, tmp_path))
    for line in h.get("setup", []):
        do_setup(substitute(line, tmp_path))
    config = substitute(h["config"], tmp_path) if "config" in h else path
    args = split_args(substitute(h.get("args", ""), tmp_path))
    out_dir = str(tmp_path / "out")
    overrides = [v for o, v in args if o == "-s"]
    output = [v for o, v in args if o == "-o"]
    command = h.get("command", "run")

    cli = [command, config, "-o", out_dir]
    for o, v in args:
        cli += [o, v]
    status, _, stderr = program(*cli, cwd=str(tmp_path))
    assert status == int(h["expect-status"])
    first = stderr.splitlines()[0]

    expected = nutate.ConfigError if status == 2 else nutate.SimulationError
    with pytest.raises(expected) as e:
        # -o is an output directory: [output] directory, as the program
        # sets it, and where the files go.
        m = nutate.Model(config, overrides + ["output.directory=" +
                                              (output or [out_dir])[-1]])
        if command == "run":
            m.fly(output=True)
    assert "nutate: " + str(e.value) == first
    for word in h["expect-message"].split(" | "):
        assert substitute(word, tmp_path).strip() in str(e.value)
    if status == 1:
        assert e.value.flight.status == e.value.status
        assert e.value.flight.status in ("unstable", "failed")


def test_config_error_names_where(tmp_path, steep_low):
    """file, line, section and key of the message, as attributes."""
    with open(steep_low) as f:
        text = f.read().replace("speed = 12000 ft/s", "speed = 12000 furlong/s")
    bad = tmp_path / "bad.ini"
    bad.write_text(text)
    with pytest.raises(nutate.ConfigError) as e:
        nutate.run(str(bad))
    line = text.splitlines().index("speed = 12000 furlong/s") + 1
    assert str(e.value).startswith("%s:%d: [initial] speed = " % (bad, line))
    assert (e.value.file, e.value.line) == (str(bad), line)
    assert (e.value.section, e.value.key) == ("initial", "speed")
    assert e.value.message == str(e.value)
    assert isinstance(e.value, ValueError)

    with pytest.raises(nutate.ConfigError) as e:
        nutate.run(steep_low, {"initial.speed": "12 ft"})
    assert str(e.value).startswith("-s initial.speed=12 ft: [initial] speed")
    assert (e.value.section, e.value.key) == ("initial", "speed")
    assert e.value.file is None

    # what each kind of message names
    bad.write_text(text.replace("speed = 12000 furlong/s", "sped = 1 ft/s"))
    with pytest.raises(nutate.ConfigError) as e:
        nutate.run(str(bad))
    assert (e.value.file, e.value.section, e.value.key) == \
        (str(bad), "initial", "sped")
    with pytest.raises(nutate.ConfigError) as e:
        nutate.run(str(tmp_path / "none.ini"))
    assert e.value.file == str(tmp_path / "none.ini")
    with pytest.raises(nutate.ConfigError) as e:
        nutate.Model(steep_low).fly({"initial.body_rates": [1.0, 2.0]})
    assert (e.value.section, e.value.key) == ("initial", "body_rates")
    # a misspelt name is not read as a default
    m = nutate.Model(steep_low)
    assert m.get("vehicle.nose_radius") is None  # declared, not given
    with pytest.raises(nutate.ConfigError, match="did you mean 'speed'"):
        m.get("initial.sped")
    with pytest.raises(nutate.ConfigError, match="did you mean 'density0'"):
        m.get("atmosphere.densty0")


def test_simulation_error(steep_low, program, tmp_path):
    status, _, stderr = program("run", steep_low, "-s", "policy.step=2 s",
                                "-o", str(tmp_path))
    with pytest.raises(nutate.SimulationError) as e:
        nutate.run(steep_low, {"policy.step": "2 s"})
    assert "nutate: " + str(e.value) == stderr.splitlines()[0]
    assert e.value.status == "unstable"
    assert isinstance(e.value, RuntimeError)
    f = e.value.flight
    assert f.status == "unstable" and not f.completed and not f.impacted
    assert f.impact is None and f.message == str(e.value)
    # check=False: the flight, whatever its status.
    g = nutate.run(steep_low, {"policy.step": 2.0}, check=False)
    assert g.status == "unstable" and g.message == f.message
    assert g.trajectory is not None and len(g.trajectory) >= 1


def test_changes_that_fail_leave_the_model(steep_low):
    m = nutate.Model(steep_low)
    base = m.fly(trajectory=False)
    text = m.text()
    for changes in ({"initial.speed": "12 ft"}, {"initial.sped": "1"},
                    {"atmosfere.x": "1"}, {"atmosphere.plugin": "us1976"},
                    {"initial.flight_path_angle": -3.0},
                    {"policy.step": "1/8 s", "initial.speed": "-1 ft/s"},
                    {"vehicle.inertia": [1.0, 2.0]},
                    {"vehicle.inertia_products": "0 0 100 slug*ft^2"}):
        with pytest.raises(nutate.ConfigError):
            m.fly(changes)
        assert m.text() == text
        again = m.fly(trajectory=False)
        assert again.impact.time == base.impact.time
        assert again.cost.rhs_evaluations == base.cost.rhs_evaluations


@pytest.mark.parametrize("config, error", [
    (None, TypeError), (42, TypeError), (b"no\0such.ini", ValueError),
    ("no\0such.ini", ValueError), ("", nutate.ConfigError),
    ("/", nutate.ConfigError), ("/dev/null", nutate.ConfigError),
])
def test_bad_configs(config, error):
    with pytest.raises(error):
        nutate.run(config)


def test_garbage_files(tmp_path):
    for i, content in enumerate([b"\xff\xfe\x00garbage\n[[[", b"[x\n" * 1000,
                                 b"=" * 100000, os.urandom(4096)]):
        p = tmp_path / ("g%d.ini" % i)
        p.write_bytes(content)
        with pytest.raises(nutate.ConfigError):
            nutate.run(str(p))


@pytest.mark.parametrize("overrides, error", [
    ({"initial.speed": None}, TypeError),
    ({"initial.speed": object()}, TypeError),
    ({1: "x"}, TypeError), ([1], TypeError),
    ({"initial.speed": "1\0 ft/s"}, ValueError),
    ({"initial.speed": "x" * 1000000}, nutate.ConfigError),
    ({"noseparator": "1"}, nutate.ConfigError),
    (["initial.speed"], nutate.ConfigError),
    ({"initial.speed": "12000 ft/s\n[x]"}, nutate.ConfigError),
    ({"initial.speed": "\u00e9\u00e8 ft/s"}, nutate.ConfigError),
])
def test_bad_overrides(steep_low, overrides, error):
    with pytest.raises(error):
        nutate.Model(steep_low, overrides)


@pytest.mark.parametrize("changes, error", [
    ({"initial.speed": None}, TypeError),
    ({"initial.speed": [object()]}, (TypeError, ValueError)),
    ({"initial": 1.0}, nutate.ConfigError),
    ({".speed": 1.0}, nutate.ConfigError),
    ({"initial.": 1.0}, nutate.ConfigError),
    ({"initial.speed": float("nan")}, nutate.ConfigError),
    ({"initial.speed": float("inf")}, nutate.ConfigError),
    ({"initial.speed": "x" * 1000000}, nutate.ConfigError),
    ({"initial.speed": "1\0"}, ValueError),
    ({"simulation.integrator": 3.0}, nutate.ConfigError),
    ({"x" * 100000 + ".y": "1"}, nutate.ConfigError),
    ({"initial.body_rates": np.zeros(7)}, nutate.ConfigError),
    ([("initial.speed", 1.0)], TypeError),
])
def test_bad_changes(steep_low, changes, error):
    m = nutate.Model(steep_low)
    with pytest.raises(error):
        m.fly(changes)
    assert m.fly(trajectory=False).completed


def test_bad_keywords(steep_low):
    m = nutate.Model(steep_low)
    with pytest.raises(TypeError):
        m.fly(speed=1.0)
    with pytest.raises(ValueError):
        m.fly(interval=-1)
    with pytest.raises(ValueError):  # ConfigError is a ValueError
        m.fly(interval="x")
    with pytest.raises(nutate.ConfigError, match="expected a time"):
        m.fly(interval="5 ft")


def test_closed_model(steep_low):
    m = nutate.Model(steep_low)
    m.close()
    m.close()
    for call in (m.fly, m.text, m.copy, lambda: m.get("initial.speed"),
                 lambda: m.set({"initial.speed": 1.0}), lambda: m.info):
        with pytest.raises(ValueError):
            call()
    assert repr(m) == "Model(closed)"


def test_output_not_writable(steep_low, program, tmp_path):
    # A directory under a regular file cannot be made (ENOTDIR).
    (tmp_path / "file").write_text("")
    bad = str(tmp_path / "file" / "out")
    status, _, stderr = program("run", steep_low, "-o", bad)
    with pytest.raises(nutate.ConfigError) as e:
        nutate.run(steep_low, {"output.directory": bad}, output=True)
    assert "nutate: " + str(e.value) == stderr.splitlines()[0]
    # output= given: the argument is named, not the config
    with pytest.raises(nutate.ConfigError) as e:
        nutate.run(steep_low, output=bad)
    assert str(e.value).startswith("output=%r: " % bad)
    assert steep_low not in str(e.value) and e.value.file is None
    with pytest.raises(TypeError):
        nutate.run(steep_low, output=3)


def test_model_used_from_its_own_flight(config):
    """A logging handler that flies the model it is called from (the log
    callback runs inside the flight) gets an error, not a crash."""
    m = nutate.Model(config("formulations/angular-momentum-steep-low.ini"))
    seen = []

    class Reenter(logging.Handler):
        def emit(self, record):
            try:
                m.fly()
            except RuntimeError as e:
                seen.append(str(e))

    h = Reenter(logging.INFO)
    log = logging.getLogger("nutate")
    log.addHandler(h)
    old = log.level
    log.setLevel(logging.INFO)
    try:
        f = m.fly(trajectory=False)
    finally:
        log.removeHandler(h)
        log.setLevel(old)
    assert f.completed
    assert seen and "being flown" in seen[0]


def test_ctrl_c_during_a_flight(steep_low, monkeypatch):
    """A real SIGINT in the middle of a flight with a trajectory stops it
    at its next step and raises KeyboardInterrupt once it has returned:
    Python's handler runs between the observer's bytecodes, where a
    KeyboardInterrupt could escape the ctypes callback and be lost."""
    m = nutate.Model(steep_low, {"policy.step": "1/256 s"})
    rows = len(m.fly(every_step=True).trajectory)  # a long flight
    calls = []
    keep = _model._Rows._keep
    sent = threading.Event()

    def ctrl_c():
        time.sleep(0.005)  # the flight back in C, as at a real Ctrl-C
        os.kill(os.getpid(), signal.SIGINT)
        sent.set()

    sender = threading.Thread(target=ctrl_c)

    def signal_at_five(self, row):
        calls.append(1)
        if len(calls) == 5:
            sender.start()
        elif len(calls) == rows // 2:
            # a loaded machine may not have run the sender yet: the
            # flight must not end before the signal, which would then
            # reach pytest itself
            assert sent.wait(60)
        keep(self, row)

    monkeypatch.setattr(_model._Rows, "_keep", signal_at_five)
    with pytest.raises(KeyboardInterrupt) as e:
        m.fly(every_step=True)
    sender.join()
    assert e.value.flight.status == "interrupted"
    assert str(e.value) == e.value.flight.message
    assert 5 <= len(e.value.flight.trajectory) < rows
    assert 5 <= len(calls) < rows
    monkeypatch.undo()
    assert m.fly().completed


def test_exceptions_in_the_observer(steep_low, monkeypatch):
    """KeyboardInterrupt in the middle of a flight stops it as interrupted
    and reaches the caller; any other exception stops it as failed.  The
    model flies normally afterwards."""
    m = nutate.Model(steep_low)
    base = m.fly()
    calls = []

    def interrupt(self, row):
        calls.append(1)
        if len(calls) == 5:
            raise KeyboardInterrupt
        self.buf += ctypes.string_at(row, ctypes.sizeof(
            nutate._lib.nutate_event))

    monkeypatch.setattr(_model._Rows, "_keep", interrupt)
    with pytest.raises(KeyboardInterrupt) as e:
        m.fly()
    # the part flown is not lost: the interrupted Flight rides on it
    assert e.value.flight.status == "interrupted"
    assert len(e.value.flight.trajectory) >= 4

    def no_memory(self, row):
        raise MemoryError

    monkeypatch.setattr(_model._Rows, "_keep", no_memory)
    with pytest.raises(MemoryError):
        m.fly()
    monkeypatch.undo()
    again = m.fly()
    assert again.impact.time == base.impact.time
    assert again.trajectory.tobytes() == base.trajectory.tobytes()


def test_describe_and_units_errors():
    with pytest.raises(nutate.ConfigError) as e:
        nutate.describe("thesis-con")
    assert str(e.value) == ("no plugin or section named 'thesis-con'; did "
                            "you mean 'thesis-cone'? (nutate.plugins() lists "
                            "the plugins)")
    with pytest.raises(nutate.ConfigError) as e:
        nutate.default_context().plugin("thesis-con")
    assert "thesis-cone" in str(e.value)
    with pytest.raises(TypeError):
        nutate.describe(None)
    # a name that a refused file declares: that file and why
    broken = nutate.Context(plugin_path=[os.environ["NUTATE_TEST_PLUGINS"]],
                            default_path=False)
    with pytest.raises(nutate.ConfigError) as e:
        broken.describe("null-create")
    assert str(e.value).startswith(
        "plugin 'null-create' is in a broken file, which was skipped: ")
    assert "null_create.so: descriptor 'null-create' has no create" in \
        str(e.value)
    with pytest.raises(nutate.ConfigError) as e:
        broken.describe("no-such")
    assert str(e.value).startswith("no plugin or section named 'no-such'")
    with pytest.raises(nutate.ConfigError):
        nutate.unit_factor("furlong")
    with pytest.raises(nutate.ConfigError) as e:
        nutate.unit_factor("ft", like="ft/s")
    assert "'ft' is length, expected speed" in str(e.value)
    with pytest.raises(nutate.ConfigError):
        nutate.quantity("12 ft", "s")
    with pytest.raises(nutate.ConfigError):
        nutate.quantity("1 2 ft", "ft", 3)
    with pytest.raises(ValueError):
        nutate.quantity("1 ft", "ft", 0)
    with pytest.raises(nutate.ConfigError):
        nutate.dimension("furlong")


def test_context_without_plugins(tmp_path, steep_low):
    ctx = nutate.Context(plugin_path=[str(tmp_path)], default_path=False)
    assert ctx.plugins() == [] and ctx.search_path() == [str(tmp_path)]
    with pytest.raises(nutate.ConfigError) as e:
        nutate.Model(steep_low, context=ctx)
    assert "unknown plugin" in str(e.value)
    with pytest.raises(TypeError):
        nutate.Context(plugin_path=[None])


@pytest.mark.parametrize("value, error", [
    (5.0, nutate.ConfigError), (np.float64(5.0), nutate.ConfigError),
    ([1.0, 2.0], nutate.ConfigError), ([[1.0, 2.0, 3.0]], TypeError),
    (np.ones((3, 1)), TypeError), (np.ones((1, 3)), TypeError),
    (["1", "2", "3"], TypeError),
])
def test_vector_keys_take_their_count(steep_low, value, error):
    """A vector key takes exactly its count of numbers, flat: one number
    would change its first component alone, and a nested list would be
    flattened into components it was not meant for."""
    m = nutate.Model(steep_low)
    text = m.text()
    for key in ("initial.body_rates", "vehicle.inertia"):
        with pytest.raises(error, match=key):
            m.set({key: value})
        with pytest.raises(error, match=key):
            m.fly({key: value})
        with pytest.raises(error):
            nutate.run(steep_low, {key: value})
        assert m.text() == text
    m.set({"initial.body_rates": np.array([19.0, 0.01, 0.0])})
    assert m.get("initial.body_rates") == "19 0.01 0 rad/s"


def test_numbers_of_any_kind(steep_low):
    """A 0-d array is its number, for run() as for fly(); an integer no
    double holds names its key."""
    m = nutate.Model(steep_low)
    t = m.fly({"initial.speed": np.array(3700.0)}, trajectory=False)
    assert nutate.run(steep_low, {"initial.speed": np.array(3700.0)},
                      trajectory=False).impact.time == t.impact.time
    with pytest.raises(nutate.ConfigError, match="initial.speed: an integer"):
        m.fly({"initial.speed": 10 ** 400})


def test_set_refused_leaves_the_model(steep_low):
    """set() with several changes is all or nothing: a change refused
    puts back those before it."""
    m = nutate.Model(steep_low)
    base = m.fly(trajectory=False)
    text = m.text()
    for changes in ({"initial.speed": "12100 ft/s", "vehicle.mass": -1.0},
                    {"initial.speed": 3700.0, "policy.step": 1 / 32,
                     "vehicle.mass": "-50 slug"},
                    {"simulation.rtol": 1e-9, "initial.sped": 1.0}):
        with pytest.raises(nutate.ConfigError):
            m.set(changes)
        assert m.text() == text
        assert m.get("initial.speed") == "12000 ft/s"
        assert m.fly(trajectory=False).impact.time == base.impact.time
    m.set({"initial.speed": "12100 ft/s"})
    assert m.get("initial.speed") == "12100 ft/s"
    m.fly({"initial.speed": "11000 ft/s"}, trajectory=False)
    assert m.get("initial.speed") == "12100 ft/s"


def test_unknown_section_in_a_change(steep_low):
    """A key taken for a section is an unknown section, as run() says,
    not the section of a plugin another is built on."""
    m = nutate.Model(steep_low)
    with pytest.raises(nutate.ConfigError) as e:
        m.fly({"initial.speed.x": 1})
    assert str(e.value).endswith("unknown section [initial.speed]")
    with pytest.raises(nutate.ConfigError, match="unknown section"):
        nutate.run(steep_low, {"initial.speed.x": 1})


def test_get_unknown_section(steep_low):
    """get() of a section the model has not raises, as for a key its
    section does not declare: None would read as a default."""
    m = nutate.Model(steep_low)
    with pytest.raises(nutate.ConfigError, match=r"unknown section \[nosuch\]"):
        m.get("nosuch.key")
    with pytest.raises(nutate.ConfigError, match=r"did you mean \[atmosphere\]"):
        m.get("atmosfere.density0")
    assert m.get("simulation.rtol") is None  # a default


def test_get_unknown_dispersion_key(config):
    """[dispersion]'s own keys are declared (seed, runs, correlation): a
    misspelt one raises with the nearest, where it read as a default."""
    m = nutate.Model(config("mc/steep-low.ini"))
    assert m.get("dispersion.seed") == "20240611"
    with pytest.raises(nutate.ConfigError,
                       match=r"\[dispersion\] unknown key 'sed'; did you "
                             r"mean 'seed'\?"):
        m.get("dispersion.sed")
    with pytest.raises(nutate.ConfigError,
                       match=r"unknown section \[dispersion.entry\]"):
        m.get("dispersion.entry.seed")  # no such group in the file


def test_get_unknown_key_of_a_plugin_built_on(config):
    """The section of a plugin built on another ([atmosphere.base])
    declares the keys of the plugin its parent names: a misspelt one
    raises with the nearest, where it read as a default."""
    m = nutate.Model(config("mc/steep-low-perturbed.ini"))
    assert m.get("atmosphere.base.halving_altitude") == "13000 ft"
    with pytest.raises(nutate.ConfigError,
                       match=r"\[atmosphere.base\] unknown key "
                             r"'halving_altitud'; did you mean "
                             r"'halving_altitude'\?"):
        m.get("atmosphere.base.halving_altitud")


def test_keys_of_a_plugin_given_by_path(steep_low):
    """A section whose plugin = PATH declares that file's keys: a number
    in SI takes their unit, and a misspelt key is named as such, where
    the path was called an unknown plugin."""
    path = nutate.describe("exponential").file
    m = nutate.Model(steep_low, {"atmosphere.plugin": path,
                                 "atmosphere.density0": 1.29})
    assert m.get("atmosphere.density0") == "1.29 kg/m^3"
    with pytest.raises(nutate.ConfigError,
                       match=r"\[atmosphere\] unknown key 'densty0'; did "
                             r"you mean 'density0'\?"):
        m.get("atmosphere.densty0")


def test_units_handed_out_are_taken_back(steep_low):
    """Every unit the package names (Event.unit, a column's unit) is one
    value() and unit_factor() take: "1" for a plain number too."""
    f = nutate.run(steep_low)
    e = f.impact
    for name, unit in nutate.Event.UNITS.items():
        if unit:  # "" names text
            np.testing.assert_array_equal(  # NaN == NaN: mach here
                e.value(name, nutate.Event.unit(name)), getattr(e, name),
                err_msg=name)
    assert nutate.unit_factor(f.columns_si()["mach"].unit) == 1.0
    assert nutate.si_unit("1") == "" and nutate.quantity("0.5", "1") == 0.5


def _flight_of(path):
    return nutate.run(path, trajectory=False)


@pytest.mark.parametrize("call, error, words", [
    (lambda m, c: m.fly(interval="abc"), nutate.ConfigError,
     "interval='abc': expected 1 number.*a duration: a number of seconds"),
    (lambda m, c: m.fly(interval=[1]), TypeError,
     "interval: expected a number of seconds > 0, .*not list"),
    (lambda m, c: m.fly(interval=10 ** 400), nutate.ConfigError,
     "interval=<an integer of 401 digits>: expected"),
    (lambda m, c: m.fly(interval=True), TypeError, "interval: .*not bool"),
    (lambda m, c: _flight_of(c).impact.value("formulation", ""), TypeError,
     r"Event.value\('formulation'\): expected the name of a number, not str"),
    (lambda m, c: nutate.Model(c, 5), TypeError,
     "overrides: expected a dict .* or a list of 'section.key=value', "
     "not int"),
    (lambda m, c: nutate.run(c, context="x"), TypeError,
     "context: expected a nutate.Context or None, not str"),
    (lambda m, c: nutate.plugins(context=1), TypeError, "context: "),
    (lambda m, c: m.fly(5), TypeError, "changes: expected a dict"),
])
def test_arguments_are_named(steep_low, call, error, words):
    """A wrong argument raises TypeError, ValueError or ConfigError that
    names it and what it takes, never a bare error of Python's."""
    m = nutate.Model(steep_low)
    with pytest.raises(error, match="^" + words) as e:
        call(m, steep_low)
    if isinstance(e.value, nutate.ConfigError):
        assert e.value.file is None  # an argument, not a file


def test_event_names_not_attributes(steep_low):
    """Event.unit and value() of a name that is no attribute: a KeyError
    that says so and suggests the nearest."""
    e = nutate.run(steep_low).impact
    for call in (lambda: nutate.Event.unit("sped"),
                 lambda: e.value("sped", "ft/s")):
        with pytest.raises(KeyError, match="no attribute 'sped'.*'speed'"):
            call()
    with pytest.raises(KeyError, match="Event.UNITS"):
        nutate.Event.unit("zzzzzz")
