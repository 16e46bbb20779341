"""nutate.mc: a Monte Carlo campaign, `nutate mc` in process, on
libnutate-apps (nutate/apps.h; docs/python.md, section "Monte Carlo")."""

import csv
import ctypes
import os
import re
import shutil
import signal
import tempfile
import threading

import numpy as np

from . import _lib
from ._context import context_of
from ._errors import ConfigError, SimulationError, integer
from ._model import _interrupt_stops, _overrides, _si_resolver

__all__ = ["mc", "Campaign", "Quantity"]

# The impact columns of mc.csv, after the drawn inputs and status.
_IMPACT = ("time", "latitude", "longitude", "downrange", "crossrange",
           "speed")
_HEADER = re.compile(r"^(?P<name>.*?)(?: \((?P<unit>[^()]*)\))?$")
_NUMBER = re.compile(r"^[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?$|^[-+]?"
                     r"(?:nan|inf)$", re.IGNORECASE)


class Quantity(float):
    """A number of mc-summary.ini with its unit: a float (exactly the
    number the file prints) whose .unit is the unit it is printed in
    ("ft", "deg", "s"; "" for a pure number)."""

    def __new__(cls, value, unit=""):
        q = super().__new__(cls, value)
        q.unit = unit
        return q

    def __repr__(self):
        return "%r %s" % (float(self), self.unit) if self.unit else \
            repr(float(self))


def _value(text):
    """A value of mc-summary.ini: "40.917829 s" -> Quantity, "50" -> int,
    "837356.6 -5894.1 16924.1 ft^2" -> (array, unit), else the text."""
    text = text.split(";", 1)[0].strip()
    words = text.split()
    n = 0
    while n < len(words) and _NUMBER.match(words[n]):
        n += 1
    if n == 0 or n < len(words) - 1:
        return text
    unit = " ".join(words[n:])
    if n == 1:
        if not unit and re.match(r"^[-+]?\d+$", words[0]):
            return int(words[0])
        return Quantity(float(words[0]), unit)
    return np.array([float(w) for w in words[:n]]), unit


def read_summary(path):
    """mc-summary.ini as {section: {key: value}} (see _value)."""
    out, section = {}, None
    with open(path, encoding="utf-8") as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith(";"):
                continue
            if s.startswith("["):
                section = s[1:s.index("]")]
                out[section] = {}
            elif "=" in s and section is not None:
                k, v = s.split("=", 1)
                out[section][k.strip()] = _value(v)
    return out


class Campaign:
    """The result of nutate.mc: mc.csv as numpy arrays, mc-summary.ini
    as numbers with units.

    run, status, message       arrays: the run number, "ok", "unstable",
                               "failed", "error" or "no-impact", and why
    time, latitude, longitude, downrange, crossrange, speed
                               arrays of the impact, in mc.csv's units
                               (units["time"], ...: the config's
                               [output] units, angles in deg)
    rhs_evaluations            array: the cost of each run
    inputs                     {"initial.speed": array, ...}: the drawn
                               values, in the order of mc.csv, in
                               input_units[name]
    summary                    {section: {key: value}} of mc-summary.ini:
                               a number is a Quantity (a float with
                               .unit), a count an int, a vector (the
                               covariance) (array, unit), else text
    statistics                 summary["impact"], summary["cep"] and
                               summary["ellipse"] in one dict
    returncode                 0; 1 when the nominal run failed (the
                               rows are all there)
    output                     the directory of the files when kept, else
                               None
    """

    def __init__(self, directory, returncode, keep):
        self.returncode = returncode
        self.output = directory if keep else None
        self._read_csv(os.path.join(directory, "mc.csv"))
        self.summary = read_summary(os.path.join(directory,
                                                 "mc-summary.ini"))
        self.statistics = {}
        for s in ("impact", "cep", "ellipse"):
            self.statistics.update(self.summary.get(s, {}))

    def _read_csv(self, path):
        with open(path, newline="", encoding="utf-8") as f:
            rows = list(csv.reader(f))
        header, rows = rows[0], rows[1:]
        names, self.units = [], {}
        for h in header:
            m = _HEADER.match(h)
            names.append(m.group("name"))
            self.units[m.group("name")] = m.group("unit") or ""
        cols = {n: [r[i] for r in rows] for i, n in enumerate(names)}
        self.run = np.array(cols["run"], dtype=np.int64)
        self.status = np.array(cols["status"], dtype=str)
        self.message = np.array(cols["message"], dtype=str)
        self.rhs_evaluations = np.array(
            [int(v) if v else -1 for v in cols["rhs_evaluations"]],
            dtype=np.int64)

        def floats(values):
            return np.array([float(v) if v else np.nan for v in values])
        for n in _IMPACT:
            setattr(self, n, floats(cols[n]))
        first = names.index("status")
        self.inputs = {n: floats(cols[n]) for n in names[1:first]}
        self.input_units = {n: self.units[n] for n in self.inputs}

    def __len__(self):
        return len(self.run)

    def __repr__(self):
        """The counts as `nutate mc` prints them: the statuses as mc.csv
        spells them ("no-impact"), runs without a row as "not run"."""
        counts = dict(self.summary.get("status", {}))
        not_run = counts.pop("not_run", 0)
        text = ", ".join("%s %s" % (v, k.replace("_", "-"))
                         for k, v in counts.items())
        if not_run:
            text += ", %s not run" % not_run
        return "<nutate.Campaign: %d runs, %s>" % (len(self), text)


def _quiet_context(context):
    """A C context on the same search path as context, with no log
    callback: forked workers must not call into Python."""
    dirs = context.search_path()
    opt = _lib.nutate_context_options(
        plugin_path=os.fsencode(":".join(dirs)) if dirs else None,
        no_default_path=1)
    handle = ctypes.c_void_p()
    err = _lib.nt_err()
    if _lib.nutate_context_new(ctypes.byref(handle), ctypes.byref(opt),
                               ctypes.byref(err)):
        raise ConfigError(_lib.text(err.msg))
    return handle


def _overrides_of(path, overrides, context):
    """The overrides as assignments, numbers in SI written with their
    keys' SI units (the config read to find its plugins' keys)."""
    if not overrides or isinstance(overrides, (str, list, tuple)):
        return _overrides(overrides)
    doc = ctypes.c_void_p()
    err = _lib.nt_err()
    if _lib.nutate_doc_read(ctypes.byref(doc), path, ctypes.byref(err)):
        return _overrides(overrides)  # the campaign says what is wrong
    try:
        return _overrides(overrides, _si_resolver(context, doc))
    finally:
        _lib.nutate_doc_free(doc)


def _interruptible(call, stop):
    """call() (a C call that releases the GIL and polls the library's
    stop flag, stop) with Ctrl-C taking effect at once: no Python runs
    during a campaign, so Python's SIGINT handler would wait for its end.
    call() runs on a thread of its own while this one waits, where the
    handler of _interrupt_stops runs at a SIGINT and sets stop; the call
    winds down (the runs in flight stop, the rows so far are written) and
    returns.  Returns (call's value, whether it was interrupted).  Outside
    the main thread, or under a SIGINT handler of the program's own,
    call() runs on this thread as it is."""
    if (threading.current_thread() is not threading.main_thread() or
            signal.getsignal(signal.SIGINT) is not signal.default_int_handler):
        return call(), False
    box, done = {}, threading.Event()

    def target():
        try:
            box["value"] = call()
        except BaseException as e:  # a ctypes error: the caller's
            box["error"] = e
        finally:
            done.set()

    with _interrupt_stops(stop) as hit:
        # the handler sets stop and returns, so the wait goes on (no
        # KeyboardInterrupt can leave the campaign running behind us)
        worker = threading.Thread(target=target, name="nutate-mc",
                                  daemon=True)
        worker.start()
        done.wait()
        worker.join()
    if "error" in box:
        raise box["error"]
    return box["value"], bool(hit)


def mc(config, runs=None, jobs=1, overrides=None, seed=None, output=None,
       context=None, *, resume=False, force=False):
    """Run the Monte Carlo campaign of config (a config with a
    [dispersion] section: docs/monte-carlo.md) in this process, as
    `nutate mc config -n runs -j jobs -s ...` does, and return a Campaign.

    runs      the number of runs (None: the config's [dispersion] runs)
    jobs      worker processes, forked after the model is built (1: every
              run in this process).  With jobs > 1 no other Python thread
              should be running: the workers are forked from C and run C
              alone; the plugins' log messages of the runs are dropped
    overrides as for run(): {"section.key": value} or ["section.key=v"]
    seed      the [dispersion] seed (an override of dispersion.seed)
    output    a directory to write the files into and keep (mc.csv,
              mc-summary.ini, footprint.dat, footprint.gp, histograms.dat,
              histograms.gp); None: a
              temporary directory, removed.  A campaign already in
              output (mc.csv, mc-summary.ini or mc-provenance.ini) is
              refused, as by the program, unless
    resume    True: its rows are kept and the other runs flown (nutate mc
              --resume: the same config, overrides and seed), or
    force     True: it is replaced (nutate mc --force)

    The files, and so the arrays, are those of the nutate program for the
    same config, runs, overrides and seed, whatever jobs.  ConfigError
    (the program's message) for a bad config, [dispersion] or argument,
    before anything flies; SimulationError (its flight None) when the runs
    flew but their files could not all be written (a full disk).
    Ctrl-C stops the campaign at once and raises KeyboardInterrupt, which
    says where the rows flown are: in output (resume=True goes on from
    them), or gone with the temporary directory."""
    path = _lib.encode(config, "config")
    if runs is not None:
        runs = integer(runs, "mc: runs", 1, 100000000,
                       "a number of runs from 1 to 100000000")
    jobs = integer(jobs, "mc: jobs", 1, 4096,
                   "a number of workers from 1 to 4096")
    context = context_of(context)
    sets = _overrides_of(path, overrides, context)
    if seed is not None:
        seed = integer(seed, "mc: seed", 0, None, "an integer >= 0")
        sets.append("dispersion.seed=%d" % seed)
    encoded = [_lib.encode(s, "an override") for s in sets]
    apps = _lib.apps()

    keep = output is not None
    if (resume or force) and not keep:
        raise ConfigError("mc: resume and force are for a campaign in "
                          "output=DIR")
    directory = os.fspath(output) if keep else tempfile.mkdtemp(
        prefix="nutate-mc-")
    quiet = None
    try:
        handle = context.handle
        if jobs > 1:
            quiet = _quiet_context(context)
            handle = quiet
        err = _lib.nt_err()
        if apps.nutate_apps_declare(handle, ctypes.byref(err)):
            raise ConfigError(_lib.text(err.msg))
        array = (ctypes.c_char_p * max(1, len(encoded)))(*encoded)
        stop = ctypes.c_int(0)
        opt = _lib.nutate_mc_options(
            runs=runs or 0, jobs=jobs,
            output_dir=_lib.encode(directory, "output"),
            overrides=array, n_overrides=len(encoded),
            stop=ctypes.pointer(stop),
            resume=1 if resume else 0, force=1 if force else 0)
        rc, interrupted = _interruptible(
            lambda: apps.nutate_mc_run(handle, path, ctypes.byref(opt),
                                       ctypes.byref(err)), stop)
        if interrupted and rc in (0, 1):
            raise KeyboardInterrupt(
                "mc: interrupted: the rows flown are in %s; resume=True "
                "goes on from them" % os.path.join(directory, "mc.csv")
                if keep else
                "mc: interrupted: the rows flown were in a temporary "
                "directory, removed; with output=DIR they are kept, and "
                "resume=True goes on from them")
        if rc == 2:
            raise ConfigError(_lib.text(err.msg))
        if rc == 3:  # flown, and the files could not all be written
            raise SimulationError(_lib.text(err.msg))
        return Campaign(directory, rc, keep)
    finally:
        if quiet is not None:
            _lib.nutate_context_free(quiet)
        if not keep:
            shutil.rmtree(directory, ignore_errors=True)
