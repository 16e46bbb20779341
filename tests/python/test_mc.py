"""nutate.mc (docs/python.md, "Monte Carlo"): the campaign in process is
`nutate mc`'s, file for file, whatever the number of workers."""
import os
import re

import numpy as np
import pytest

import nutate

RUNS = 50


@pytest.fixture(scope="module")
def mc_config(config):
    return config("mc/steep-low.ini")


@pytest.fixture(scope="module")
def program_mc(program, mc_config, tmp_path_factory):
    """`nutate mc configs/mc/steep-low.ini -n 50 -j 1`: its directory."""
    d = str(tmp_path_factory.mktemp("program") / "out")
    rc, out, err = program("mc", mc_config, "-n", str(RUNS), "-j", "1",
                           "-o", d, "--no-plot")
    assert rc == 0, err
    return d


def read(path):
    """The file's bytes, without the date of its [provenance] (the one
    line two equal campaigns differ in)."""
    with open(path, "rb") as f:
        return re.sub(rb"\ndate = [^\n]*", b"", f.read())


def test_files_are_the_programs(mc_config, program_mc, tmp_path):
    c = nutate.mc(mc_config, runs=RUNS, output=str(tmp_path))
    assert c.output == str(tmp_path) and c.returncode == 0
    for name in ("mc.csv", "mc-summary.ini", "footprint.dat"):
        assert read(os.path.join(tmp_path, name)) == \
            read(os.path.join(program_mc, name)), name


def test_arrays_and_statistics(mc_config, program_mc):
    c = nutate.mc(mc_config, runs=RUNS)
    assert c.output is None and len(c) == RUNS
    want = nutate._mc.read_summary(os.path.join(program_mc,
                                                "mc-summary.ini"))
    assert set(c.summary) == set(want)
    for section, values in want.items():
        for key, v in values.items():
            got = c.summary[section][key]
            if (section, key) == ("provenance", "date"):
                # the two campaigns may straddle a second
                assert type(got) is type(v) and len(got) == len(v)
                continue
            if isinstance(v, tuple):
                assert np.array_equal(got[0], v[0]) and got[1] == v[1]
            else:
                assert got == v and type(got) is type(v), (section, key)
                if isinstance(v, nutate.Quantity):
                    assert got.unit == v.unit
    s = c.statistics
    assert s["cep50_mean"].unit == "ft" and s["n"] == RUNS
    assert s["mean_downrange"] == pytest.approx(np.mean(c.downrange),
                                                rel=1e-9)
    assert c.summary["status"]["ok"] == RUNS
    assert (c.status == "ok").all() and (c.run == np.arange(RUNS)).all()
    assert c.units["downrange"] == "ft" and c.units["latitude"] == "deg"
    assert list(c.inputs)[0] == "initial.flight_path_angle"
    assert c.input_units["initial.speed"] == "ft/s"
    assert c.inputs["initial.speed"].shape == (RUNS,)
    assert abs(np.mean(c.inputs["initial.speed"]) - 12000) < 10
    # the counts as `nutate mc` prints them, statuses as mc.csv spells them
    assert repr(c) == ("<nutate.Campaign: %d runs, %d ok, 0 unstable, "
                       "0 failed, 0 error, 0 no-impact>" % (RUNS, RUNS))


def test_jobs_do_not_change_the_files(mc_config, tmp_path):
    one = nutate.mc(mc_config, runs=RUNS, jobs=1, output=str(tmp_path / "1"))
    two = nutate.mc(mc_config, runs=RUNS, jobs=2, output=str(tmp_path / "2"))
    for name in ("mc.csv", "mc-summary.ini"):
        assert read(tmp_path / "1" / name) == read(tmp_path / "2" / name)
    assert np.array_equal(one.downrange, two.downrange)


def test_seed_and_overrides(mc_config, program, tmp_path):
    c = nutate.mc(mc_config, runs=10, seed=7,
                  overrides={"vehicle.length": "8.5 ft"},
                  output=str(tmp_path / "py"))
    rc, _, err = program("mc", mc_config, "-n", "10", "-s",
                         "vehicle.length=8.5 ft", "-s", "dispersion.seed=7",
                         "-o", str(tmp_path / "prog"), "--no-plot")
    assert rc == 0, err
    assert read(tmp_path / "py" / "mc.csv") == \
        read(tmp_path / "prog" / "mc.csv")
    assert c.summary["campaign"]["seed"] == 7


def test_temporary_directory_is_removed(mc_config, monkeypatch, tmp_path):
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    import tempfile
    monkeypatch.setattr(tempfile, "tempdir", None)
    nutate.mc(mc_config, runs=3)
    assert os.listdir(tmp_path) == []


def test_bad_config_is_the_programs_message(config, program, tmp_path):
    bad = tmp_path / "bad.ini"
    with open(config("mc/steep-low.ini")) as f:
        text = f.read()
    bad.write_text(text.replace("initial.speed = normal 12000 ft/s",
                                "initial.speed = normal 12000 furlong/s"))
    rc, _, err = program("mc", str(bad), "-n", "5", "-o",
                         str(tmp_path / "prog"), "--no-plot")
    assert rc != 0 and err.startswith("nutate: ")
    with pytest.raises(nutate.ConfigError) as e:
        nutate.mc(str(bad), runs=5)
    assert "nutate: " + str(e.value) + "\n" == err
    # no [dispersion]: the program's message too
    thesis = config("thesis/steep-low.ini")
    rc, _, err = program("mc", thesis, "-n", "5", "-o",
                         str(tmp_path / "prog2"), "--no-plot")
    with pytest.raises(nutate.ConfigError) as e:
        nutate.mc(thesis, runs=5)
    assert "nutate: " + str(e.value) + "\n" == err


@pytest.mark.parametrize("kw", [{"runs": 0}, {"runs": 10 ** 12},
                                {"jobs": 0}, {"seed": -1}])
def test_bad_arguments(mc_config, kw):
    with pytest.raises(nutate.ConfigError):
        nutate.mc(mc_config, **kw)


@pytest.mark.parametrize("kw", [{"runs": "5"}, {"runs": 5.0},
                                {"runs": True}, {"jobs": 1.0},
                                {"seed": 1.5}, {"seed": np.float64(7)}])
def test_arguments_of_the_wrong_type(mc_config, kw):
    """A number of runs, workers or a seed is an integer: the message
    names the argument and the type given."""
    name, value = next(iter(kw.items()))
    with pytest.raises(TypeError, match="mc: %s: expected .*, not %s$" %
                       (name, type(value).__name__)):
        nutate.mc(mc_config, **kw)


def test_numpy_integers(mc_config):
    c = nutate.mc(mc_config, runs=np.int64(3), jobs=np.int32(1),
                  seed=np.uint64(7))
    assert len(c) == 3 and list(c.time) == list(
        nutate.mc(mc_config, runs=3, seed=7).time)


def test_a_campaign_in_output_is_kept(mc_config, tmp_path):
    """A campaign already in output= is refused, as `nutate mc` refuses
    it, unless resume= continues it or force= replaces it."""
    d = str(tmp_path)
    first = nutate.mc(mc_config, runs=5, output=d)
    before = read(os.path.join(d, "mc.csv"))
    with pytest.raises(nutate.ConfigError, match="holds a campaign "
                       r"\(mc.csv\): continue it with resume"):
        nutate.mc(mc_config, runs=5, output=d, seed=3)
    assert read(os.path.join(d, "mc.csv")) == before
    more = nutate.mc(mc_config, runs=8, output=d, resume=True)
    assert len(more) == 8 and list(more.time[:5]) == list(first.time)
    again = nutate.mc(mc_config, runs=3, output=d, seed=3, force=True)
    assert len(again) == 3
    with pytest.raises(nutate.ConfigError, match="output=DIR"):
        nutate.mc(mc_config, runs=3, force=True)
    # a resume by another seed names the arguments, not the options
    with pytest.raises(nutate.ConfigError,
                       match="config, overrides and plugins it was started "
                       "with, or start it again with force") as e:
        nutate.mc(mc_config, runs=5, output=d, seed=4, resume=True)
    assert "--" not in str(e.value) and "-s" not in str(e.value)


def test_files_that_cannot_be_written(mc_config, tmp_path):
    """Runs that flew but whose files could not all be written (a full
    disk: here a 16 KiB file size limit, which footprint.dat outgrows)
    raise SimulationError, not the ConfigError of input refused before
    anything flew (which it was); mc.csv keeps its complete rows."""
    import resource
    import subprocess
    import sys
    code = (
        "import resource, signal, sys, nutate\n"
        "signal.signal(signal.SIGXFSZ, signal.SIG_IGN)\n"
        "hard = resource.getrlimit(resource.RLIMIT_FSIZE)[1]\n"
        "resource.setrlimit(resource.RLIMIT_FSIZE, (16384, hard))\n"
        "try:\n"
        "    nutate.mc(sys.argv[1], runs=50, output=sys.argv[2])\n"
        "except nutate.SimulationError as e:\n"
        "    print('SimulationError', e.flight, e)\n"
        "except nutate.NutateError as e:\n"
        "    print(type(e).__name__, e)\n")
    hard = resource.getrlimit(resource.RLIMIT_FSIZE)[1]
    if hard != resource.RLIM_INFINITY and hard < 16384:
        pytest.skip("the file size limit is already below 16 KiB")
    out = subprocess.run([sys.executable, "-c", code, mc_config,
                          str(tmp_path / "out")], capture_output=True,
                         text=True, env=os.environ, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("SimulationError None "), out.stdout
    assert "footprint.dat" in out.stdout and "File too large" in out.stdout
    with open(tmp_path / "out" / "mc.csv") as f:
        assert len(f.read().splitlines()) == 51


def _interrupted_campaign(mc_config, mc_args, csv_files, env=None):
    """Run nutate.mc(mc_config, runs=1000000, mc_args) in a Python of its
    own, send it SIGINT once csv_files() finds an mc.csv of three lines,
    and return what it printed: the KeyboardInterrupt's message."""
    import signal
    import subprocess
    import sys
    import time
    code = ("import sys, nutate\n"
            "try:\n"
            "    nutate.mc(sys.argv[1], runs=1000000%s)\n"
            "except KeyboardInterrupt as e:\n"
            "    print(e)\n" % mc_args)
    proc = subprocess.Popen([sys.executable, "-c", code, mc_config],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env or os.environ)
    try:
        deadline = time.monotonic() + 120
        while not any(csv.read_text().count("\n") >= 3
                      for csv in csv_files()):
            assert proc.poll() is None and time.monotonic() < deadline
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=300)
    finally:
        proc.kill()
    assert proc.returncode == 0, stderr
    return stdout


@pytest.mark.parametrize("jobs", [1, 2])
def test_ctrl_c_stops_the_campaign(mc_config, tmp_path, jobs):
    """A SIGINT in the middle of a campaign stops it then, not when every
    run has flown: no Python runs during a campaign, so the package waits
    for it on another thread and sets the library's stop flag.  The runs
    flown are in mc.csv, the caller gets KeyboardInterrupt, and a resume
    goes on from the rows kept."""
    runs = 1000000  # far more than fly before the signal
    out = tmp_path / "out"
    csv = out / "mc.csv"
    stdout = _interrupted_campaign(
        mc_config, ", jobs=%d, output=%r" % (jobs, str(out)),
        lambda: [csv] if csv.exists() else [])
    # it says where the rows are and how to go on
    assert stdout == ("mc: interrupted: the rows flown are in %s; "
                      "resume=True goes on from them\n" % csv)
    lines = csv.read_text().splitlines()
    assert 3 <= len(lines) < runs + 1
    # workers leave gaps: the resume flies them, up to the last run kept
    last = max(int(line.split(",")[0]) for line in lines[1:])
    more = nutate.mc(mc_config, runs=last + 2, output=str(out), resume=True)
    assert list(more.run) == list(range(last + 2))  # run 0: nominal


def test_ctrl_c_without_output_says_the_rows_are_gone(mc_config, tmp_path):
    """Without output= the rows of an interrupted campaign go with its
    temporary directory: KeyboardInterrupt says so, and how to keep
    them, and the directory is removed."""
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    stdout = _interrupted_campaign(
        mc_config, "", lambda: tmp.glob("nutate-mc-*/mc.csv"),
        env=dict(os.environ, TMPDIR=str(tmp)))
    assert stdout == ("mc: interrupted: the rows flown were in a temporary "
                      "directory, removed; with output=DIR they are kept, "
                      "and resume=True goes on from them\n")
    assert list(tmp.iterdir()) == []
