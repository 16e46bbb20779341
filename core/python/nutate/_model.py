"""Models: a config built once and flown many times; run() for one flight.
"""

import contextlib
import ctypes
import math
import numbers
import signal
import threading

import numpy as np

from . import _lib
from ._context import context_of
from ._units import seconds, si_unit
from ._errors import ConfigError, SimulationError, argument_type
from ._flight import Flight
from . import _trajectory

__all__ = ["Model", "run"]

_EVENT_SIZE = ctypes.sizeof(_lib.nutate_event)
_fly_c = _lib.nutate_model_fly
_set_real_c = _lib.nutate_model_set_real
_clear_c = _lib.nutate_flight_clear


_EVENT_ARRAYS = {}


def _EVENTS(n):
    """The ctypes array type of n events, made once for each n (making
    one costs more than copying a flight's events)."""
    t = _EVENT_ARRAYS.get(n)
    if t is None:
        t = _EVENT_ARRAYS[n] = _lib.nutate_event * n
    return t
_TRUE = ("true", "yes", "on", "1")


def _raise_config(err):
    raise ConfigError(_lib.text(err.msg))


def _split_key(name):
    """"section.key" (the section may contain dots) -> (section, key)."""
    if not isinstance(name, str):
        raise TypeError("a change is named 'section.key', not %r" % (name,))
    section, dot, key = name.rpartition(".")
    if not dot or not section or not key:
        raise ConfigError("'%s': a change is named section.key, e.g. "
                          "'initial.speed'" % name)
    return section, key


def _changes(changes, kw):
    """The changes of a call as [("section", "key", value)], in order:
    a dict {"section.key": value} and keywords section__key=value (every
    "__" stands for a "."; "formulation__fast__step" is
    formulation.fast.step)."""
    out = []
    if changes is not None:
        if not hasattr(changes, "items"):
            raise argument_type("changes", "a dict {'section.key': value}",
                                changes)
        for name, value in changes.items():
            out.append(_split_key(name) + (value,))
    for name, value in kw.items():
        if "__" not in name:
            raise TypeError("unexpected keyword argument %r (a change is "
                            "written section__key=value)" % name)
        out.append(_split_key(name.replace("__", ".")) + (value,))
    return out


def _real(x, what):
    """x (a number) as a float; an integer too large for a double is
    refused, naming the key, rather than raising OverflowError."""
    try:
        return float(x)
    except OverflowError:
        raise ConfigError("%s: an integer of %d digits does not fit in a "
                          "double" % (what, len(str(abs(x)))))


def _numbers(value, what):
    """A number or vector of numbers of the caller: an int (kept exact,
    for an integer key), a float, or for a list, tuple or 1-D array a
    list of floats; a 0-d array is its one number.  None for a value
    that is not numbers (text, a bool, ...).  A nested list or an array
    of another shape is refused, not flattened: its numbers would land
    in components they were not meant for."""
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value.item()
    if isinstance(value, (bool, np.bool_, str)):
        return None
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        return _real(value, what)
    if isinstance(value, np.ndarray) and value.ndim != 1:
        raise TypeError("%s: a vector is a list or 1-D array of numbers, "
                        "not an array of shape %s" % (what, value.shape))
    if not isinstance(value, (list, tuple, np.ndarray)):
        return None
    items = value.tolist() if isinstance(value, np.ndarray) else value
    if not all(isinstance(v, numbers.Real) and
               not isinstance(v, (bool, np.bool_)) for v in items):
        raise TypeError("%s: a vector is a flat list of numbers, not %r"
                        % (what, value))
    return [_real(v, what) for v in items]


def _count_check(found, count, what):
    """A vector key of count numbers takes exactly count: a single number
    would set the first component alone (the words of the config
    reader's message)."""
    if count and found != count:
        raise ConfigError("%s: expected %d numbers, found %d" %
                          (what, count, found))


def _override_text(value, what, si=""):
    """A value for a config document: text as it is; numbers (SI) as the
    shortest text that reads back as exactly the same double, with si,
    the SI unit of the key (a bare number is taken for a plain value or 0
    alone); vectors of numbers blank-separated; booleans as true/false."""
    unit = " " + si if si else ""
    if isinstance(value, str):
        return value
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    x = _numbers(value, what)
    if isinstance(x, list) and x:
        return " ".join(repr(v) for v in x) + unit
    if isinstance(x, int):
        return str(x) + unit
    if isinstance(x, float):
        return repr(x) + unit
    raise TypeError("%s: a value is text ('12000 ft/s'), a number in SI, or "
                    "a list of numbers in SI, not %r" % (what, value))


def _si_resolver(context, doc):
    """si_of(section, key) for the overrides of a document: the SI unit of
    the key as its section declares it (a core section, or the plugin the
    document names for the section), "" when unknown (the key's error is
    then the library's to give)."""
    def si_of(section, key):
        try:
            owner = context.section(section)
            if owner is None:
                count = _lib.nutate_doc_count(doc, section.encode(),
                                              b"plugin")
                plugin = _lib.text(_lib.nutate_doc_get(
                    doc, section.encode(), b"plugin", 0)) if count else None
                owner = context.plugin(plugin) if plugin else None
            p = owner.param(key) if owner is not None else None
            return si_unit(p.unit) if p is not None and p.unit else ""
        except (ConfigError, KeyError, ValueError, TypeError):
            return ""
    return si_of


def _overrides(overrides, si_of=None):
    """run()'s and Model()'s overrides as "section.key=value" assignments:
    a dict {"section.key": value} or a list of "section.key=value".
    si_of(section, key): the SI unit a number for that key is written
    with ("" for none)."""
    if overrides is None:
        return []
    if isinstance(overrides, str):
        overrides = [overrides]
    if hasattr(overrides, "items"):
        out = []
        for k, v in overrides.items():
            if not isinstance(k, str):
                raise TypeError("an override is named 'section.key', not %r"
                                % (k,))
            si = ""
            if si_of is not None and not isinstance(v, (str, bool)):
                section, key = _split_key(k)
                si = si_of(section, key)
            out.append("%s=%s" % (k, _override_text(v, k, si)))
        return out
    if not isinstance(overrides, (list, tuple)):
        raise argument_type("overrides", "a dict {'section.key': value} or "
                            "a list of 'section.key=value'", overrides)
    out = []
    for a in overrides:
        if not isinstance(a, str):
            raise TypeError("an override is 'section.key=value', not %r" %
                            (a,))
        out.append(a)
    return out


class _Rows:
    """The observer: every row's whole record, copied as bytes."""

    def __init__(self):
        self.stop = ctypes.c_int(0)
        self.event_fn = _lib.observer_event_fn(self._on_event)
        self.observer = _lib.nutate_observer(
            event=self.event_fn, values=_lib.observer_values_fn(), user=None)
        self.options = _lib.nutate_fly_options(
            observer=ctypes.pointer(self.observer),
            stop=ctypes.pointer(self.stop))
        self.reset(0.0, False)

    def reset(self, interval, every_step):
        """Ready for a flight (a model reuses its observer)."""
        self.buf = bytearray()
        self.error = None
        self.stop.value = 0
        self.observer.interval = interval
        self.observer.every_step = 1 if every_step else 0

    def _on_event(self, user, row, err):
        # On the flying thread, with the GIL: nothing may reach C.
        try:
            self._keep(row)
            return 0
        except BaseException as e:  # KeyboardInterrupt, MemoryError
            self.error = e
            if isinstance(e, KeyboardInterrupt):
                self.stop.value = 1  # ends the flight as interrupted
                return 0
            err[0].msg = ("python: %s" % type(e).__name__).encode()[:500]
            return 1

    def _keep(self, row):
        self.buf += ctypes.string_at(row, _EVENT_SIZE)

    def records(self):
        return np.frombuffer(bytes(self.buf), dtype=_lib.EVENT_DTYPE)


@contextlib.contextmanager
def _interrupt_stops(stop):
    """Ctrl-C during a flight with an observer: Python runs its SIGINT
    handler between two bytecodes of the observer, and a KeyboardInterrupt
    raised on entering the ctypes callback, before its try, would escape
    it (ctypes prints it and the flight goes on).  For the flight the
    handler only sets the library's stop flag, so the flight ends as
    interrupted at its next step; the caller raises KeyboardInterrupt
    when it has returned.  Yields a list that is non-empty after a
    Ctrl-C.  Outside the main thread, or under a handler of the
    program's own, nothing changes."""
    hit = []
    if (threading.current_thread() is not threading.main_thread() or
            signal.getsignal(signal.SIGINT) is not signal.default_int_handler):
        yield hit
        return

    def on_sigint(signum, frame):
        stop.value = 1
        hit.append(signum)

    old = signal.signal(signal.SIGINT, on_sigint)
    try:
        yield hit
    finally:
        signal.signal(signal.SIGINT, old)


def _reentry_values(handle, records):
    """The re-entry columns of each record, computed by the library with
    the model as it flew (a later change of the model does not reach
    them): name -> array in the file's units, NaN for an empty cell."""
    n = len(records)
    out = np.empty((n, _lib.TRAJECTORY_COLUMNS))
    base = records.ctypes.data
    ev = ctypes.POINTER(_lib.nutate_event)
    dbl = ctypes.POINTER(ctypes.c_double)
    for i in range(n):
        _lib.nutate_trajectory_values(
            handle, ctypes.cast(base + i * _EVENT_SIZE, ev),
            ctypes.cast(out[i].ctypes.data, dbl))
    first = _trajectory.REENTRY_FIRST
    return {name: out[:, first + j].copy()
            for j, name in enumerate(_trajectory.REENTRY_NAMES)}


class _Guard:
    __slots__ = ("model",)

    def __init__(self, model):
        self.model = model

    def __enter__(self):
        m = self.model
        m._lock.acquire()
        if m._handle is None:
            m._lock.release()
            raise ValueError("the model is closed")
        if m._busy:
            m._lock.release()
            raise RuntimeError("the model is being flown: it cannot be used "
                               "from inside its own flight")
        return m

    def __exit__(self, *exc):
        self.model._lock.release()


class Model:
    """A config validated and built once: the core settings and one instance
    of every plugin it names, flown any number of times.

        model = nutate.Model("configs/thesis/steep-low.ini",
                             {"simulation.stop_altitude": "100000 ft"})
        for step in (1/16, 1/8, 1/32):
            f = model.fly({"policy.step": step})   # a number: SI, seconds
        f = model.fly(initial__speed="12100 ft/s") # text, as in a config

    config is the path of a config file; overrides change it before the
    model is built, as `nutate run -s section.key=value` does, and may
    change anything (another plugin, a new formulation): a dict
    {"section.key": value} or a list of "section.key=value".  A value is
    text as in a config file ("12100 ft/s"), or a number (or list of
    numbers) in SI.

    fly(changes) changes values for that flight only (see fly); set(changes)
    changes the model for good.  Neither reads the config again or loads a
    plugin file: a change re-reads its section, and re-creates that
    section's plugin instance ([vehicle] and [planet]: every plugin's).
    Undoing a change of a key the config leaves out builds the model again
    from its document (new instances of the plugins already loaded).

    A model belongs to one thread at a time: calls from several threads
    are serialised.  Fly one model per thread to fly in parallel (copy()
    makes another); ctypes releases the GIL while the library flies."""

    def __init__(self, config, overrides=None, context=None, *, _doc=None):
        self._lock = threading.RLock()
        self._guard_obj = _Guard(self)
        self._raw = _lib.nutate_flight()  # flown into, copied, cleared
        self._err = _lib.nt_err()
        self._handle = None
        self._busy = False
        self._context = context_of(context)
        self._pending = {}   # (section, key) -> text before the change
        self._info = None
        self._params = {}
        self._names = {}     # (section, key) -> their bytes
        self._rows = None    # the observer, made on the first trajectory
        err = _lib.nt_err()
        if _doc is None:
            doc = ctypes.c_void_p()
            path = _lib.encode(config, "config")
            if _lib.nutate_doc_read(ctypes.byref(doc), path,
                                    ctypes.byref(err)):
                _raise_config(err)
        else:
            doc = _doc
        try:
            for a in _overrides(overrides, _si_resolver(self._context, doc)):
                if _lib.nutate_doc_assign(doc, _lib.encode(a, "an override"),
                                          ctypes.byref(err)):
                    _raise_config(err)
            self._build(doc)
        finally:
            _lib.nutate_doc_free(doc)

    @classmethod
    def from_text(cls, text, overrides=None, context=None, name="<text>"):
        """A model from config text (named name in messages)."""
        doc = ctypes.c_void_p()
        err = _lib.nt_err()
        if _lib.nutate_doc_parse(ctypes.byref(doc), _lib.encode(name, "name"),
                                 _lib.encode(text, "config text"),
                                 ctypes.byref(err)):
            _raise_config(err)
        return cls(None, overrides, context, _doc=doc)

    def _build(self, doc):
        self._context.sync_log_level()
        handle = ctypes.c_void_p()
        err = _lib.nt_err()
        if _lib.nutate_model_new(ctypes.byref(handle), self._context.handle,
                                 doc, ctypes.byref(err)):
            _raise_config(err)
        old, self._handle = self._handle, handle
        self._present = set()  # keys known to be in the model's document
        if old:
            _lib.nutate_model_free(old)
        else:
            self._owner = self._context.owner
            self._owner.acquire()
        self._info = None

    def copy(self):
        """Another model built from this one's document (with every change
        set() made): for another thread."""
        with self._guard():
            self._restore()
            doc = ctypes.c_void_p()
            err = _lib.nt_err()
            if _lib.nutate_doc_copy(ctypes.byref(doc),
                                    _lib.nutate_model_doc(self._handle),
                                    ctypes.byref(err)):
                _raise_config(err)
            return Model(None, None, self._context, _doc=doc)

    # ---- lifetime ----

    _free = staticmethod(_lib.nutate_model_free)

    def _release(self):
        h, self._handle = self._handle, None
        if h:
            self._free(h)
            self._owner.release()

    def close(self):
        """Free the model now (also done when it is garbage)."""
        with self._lock:
            self._release()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        if getattr(self, "_handle", None):
            self._release()

    def _guard(self):
        """with self._guard(): the model's lock, refusing a closed model
        and one used from inside its own flight."""
        return self._guard_obj

    # ---- what the model holds ----

    def _doc(self):
        return _lib.nutate_model_doc(self._handle)

    def _get(self, section, key):
        doc = self._doc()
        s, k = section.encode(), key.encode()
        n = _lib.nutate_doc_count(doc, s, k)
        return _lib.text(_lib.nutate_doc_get(doc, s, k, 0)) if n else None

    def get(self, name):
        """The model's value of "section.key" as text, or None when the
        config does not give it (its default then applies)."""
        section, key = _split_key(name)
        with self._guard():
            self._restore()
            value = self._get(section, key)
            if value is None and key != "plugin":
                self._check_declared(section, key)
            return value

    def _check_declared(self, section, key):
        """ConfigError for a key its section does not declare, or a
        section neither declared nor in the document (a misspelt name
        would otherwise read as a default), with the nearest names; a
        section of the document that declares no keys passes (an
        application's, where libnutate-apps is not loaded)."""
        owner = self._declarer(section)
        doc = self._doc()
        family = owner is not None and owner.name.endswith(".*")
        if (owner is None or family) and not _lib.nutate_doc_has_section(
                doc, section.encode()):
            names = [_lib.text(_lib.nutate_doc_section_name(doc, i)) for i
                     in range(_lib.nutate_doc_section_count(doc))]
            raise ConfigError("unknown section [%s]%s" % (
                section, _lib.did_you_mean(_lib.nearest(section, names),
                                           "[")))
        keys = [p.key for p in owner.params] if owner is not None else []
        if not keys or key in keys:
            return
        raise ConfigError("[%s] unknown key '%s'%s" % (
            section, key, _lib.did_you_mean(_lib.nearest(key, keys))))

    def text(self):
        """The model's document as INI text, with every set() change."""
        with self._guard():
            self._restore()
            p = _lib.nutate_doc_text(self._doc())
            if not p:
                raise MemoryError("nutate_doc_text")
            try:
                return _lib.text(ctypes.string_at(p))
            finally:
                _lib.free(p)

    @property
    def info(self):
        """What the model holds: a dict with config, integrator, policy,
        formulations, output_dir, imperial, stop_altitude (m), planet and
        vehicle (SI)."""
        with self._guard():
            self._restore()
            return dict(self._model_info())

    @property
    def formulations(self):
        """The NAMEs of the [formulation.NAME] sections, in order (the
        index trajectory_si's formulation column counts)."""
        return list(self.info["formulations"])

    def _vehicle_info(self, mi):
        """The planet's and the vehicle's numbers of mi, as info has them."""
        v, p = mi.vehicle, mi.planet
        return {
            "stop_altitude": mi.stop_altitude,
            "planet": {"radius": p.radius, "gm": p.gm,
                       "flattening": p.flattening, "j2": p.j2,
                       "rotation_rate": p.rotation_rate},
            "vehicle": {"mass": v.mass, "length": v.length,
                        "diameter": v.diameter,
                        "inertia": np.array(v.inertia, dtype=float)},
            "inertia": np.array(v.inertia, dtype=float),
        }

    def _flight_info(self, trajectory):
        """What a Flight needs of the model, its own (a later change of
        the model does not reach a flight already flown): the config,
        formulations, units and amplitudes, and the inertia the amplitude
        columns of its trajectory are computed with (only then: reading
        the vehicle's numbers at every flight of a sweep costs more than
        the binding's call)."""
        if self._info is None:
            self._model_info()
        i = self._info
        out = {k: i[k] for k in ("config", "formulations", "imperial",
                                 "amplitudes", "columns", "reentry")}
        if trajectory and i["amplitudes"]:
            out["inertia"] = self._model_info()["inertia"].copy()
        return out

    def _model_info(self):
        if self._info is not None and getattr(self, "_numbers_stale", False):
            # Numbers set between flights: read them again, not the
            # document (which would have to be brought up to date).
            mi = _lib.nutate_model_info()
            _lib.nutate_model_info_get(self._handle, ctypes.byref(mi))
            self._info.update(self._vehicle_info(mi))
            self._numbers_stale = False
        if self._info is not None:
            return self._info
        mi = _lib.nutate_model_info()
        _lib.nutate_model_info_get(self._handle, ctypes.byref(mi))
        forms = []
        for i in range(mi.n_formulations):
            forms.append(_lib.text(_lib.nutate_model_formulation(
                self._handle, i)))
        amp = (self._get("output", "amplitudes") or "false").strip().lower()
        self._info = {
            "config": _lib.text(mi.config),
            "integrator": _lib.text(mi.integrator),
            "policy": _lib.text(mi.policy),
            "formulations": tuple(forms),
            "output_dir": _lib.text(mi.output_dir),
            "imperial": bool(mi.imperial),
        }
        names = _trajectory.chosen(self._get("output", "columns"),
                                   amp in _TRUE)
        self._info["columns"] = names
        # the inertia is read for the amplitude columns only
        self._info["amplitudes"] = any(
            n in _trajectory.AMPLITUDE_NAMES for n in names)
        self._info["reentry"] = any(
            n in _trajectory.REENTRY_NAMES for n in names)
        self._info.update(self._vehicle_info(mi))
        self._numbers_stale = False
        return self._info

    def _declarer(self, section):
        """What declares section's keys: the core's or an application's
        SectionInfo, the section's plugin's PluginInfo, or None."""
        return self._context.section_owner(section, self._doc())

    def _param(self, section, key):
        """The declared parameter section.key (a Param), or None."""
        found = self._params.get((section, key), False)
        if found is not False:
            return found
        found = None
        try:
            owner = self._declarer(section)
            if owner is not None:
                found = owner.param(key)
        except (ConfigError, KeyError, ValueError, TypeError):
            found = None
        self._params[(section, key)] = found
        return found

    # ---- changes ----

    def _vector_count(self, section, key):
        """How many numbers the vector key section.key takes; 0 for a key
        that is no vector (or not declared)."""
        p = self._param(section, key)
        return p.count if p is not None and p.type == "vector" else 0

    def _set_one(self, section, key, value):
        err = self._err
        names = self._names.get((section, key))
        if names is None:
            names = (_lib.encode(section, "a section"),
                     _lib.encode(key, "a key"))
        s, k = names
        if type(value) is float and (section, key) in self._present and \
                not self._vector_count(section, key):
            # The sweep's case, first: a number for a key the model has.
            if _set_real_c(self._handle, s, k, 0, value, ctypes.byref(err)):
                _raise_config(err)
            return
        what = "%s.%s" % (section, key)
        if isinstance(value, (bool, np.bool_)):
            value = "true" if value else "false"
        if not isinstance(value, str):
            x = _numbers(value, what)
            if x is None:
                raise TypeError("%s: a value is text ('12000 ft/s'), a "
                                "number in SI or a list of numbers in SI, "
                                "not %r" % (what, value))
            value = self._number_or_text(section, key, x, what)
        if isinstance(value, str):
            rc = _lib.nutate_model_set(self._handle, s, k,
                                       _lib.encode(value, what),
                                       ctypes.byref(err))
        elif isinstance(value, list):
            rc = self._set_vector(s, k, value)
        else:
            rc = _lib.nutate_model_set_real(self._handle, s, k, 0, value,
                                            ctypes.byref(err))
        if rc:
            _raise_config(err)
        if section in ("output", "vehicle"):
            self._info = None
        self._names[(section, key)] = names
        self._present.add((section, key))  # the document has it now

    def _number_or_text(self, section, key, x, what):
        """The number or vector x for section.key, checked against the
        key: as text for an integer key, and for a key the config leaves
        out (nutate_model_set_real changes a value the model has; text
        that reads back as exactly the same doubles, in SI); else x as
        float(s)."""
        many = isinstance(x, list)
        _count_check(len(x) if many else 1,
                     self._vector_count(section, key), what)
        p = self._param(section, key)
        if p is not None and p.type == "int" and not many:
            if x != int(x):
                raise ConfigError("%s: %r is not an integer" % (what, x))
            return str(int(x))
        x = x if many else _real(x, what)
        if self._get(section, key) is None and \
                all(math.isfinite(v) for v in (x if many else [x])):
            si = si_unit(p.unit) if p is not None and p.unit else ""
            return _override_text(x, what, si)
        return x

    def _set_vector(self, s, k, values):
        """Every component at once: the section is checked with the whole
        new vector, never with a mix of old and new components (an
        inertia half changed need not be a body's)."""
        reals = (_lib.nutate_real * len(values))()
        for i, x in enumerate(values):
            reals[i].section, reals[i].key = s, k
            reals[i].component, reals[i].si = i, x
        return _lib.nutate_model_set_reals(self._handle, reals, len(values),
                                           ctypes.byref(self._err))

    def _restore_one(self, section, key, old):
        """Put section.key back to its text before the change.  A key the
        document did not have cannot be taken out of a model: the model is
        built again from its document without it (the same plugin files,
        new instances)."""
        if old is not None:
            self._set_one(section, key, old)
            return
        doc = ctypes.c_void_p()
        err = _lib.nt_err()
        if _lib.nutate_doc_copy(ctypes.byref(doc), self._doc(),
                                ctypes.byref(err)):
            _raise_config(err)
        try:
            _lib.nutate_doc_remove(doc, section.encode(), key.encode())
            self._build(doc)
        finally:
            _lib.nutate_doc_free(doc)

    def _restore(self, keep=()):
        """Undo fly()'s changes, but those of the keys in keep (which the
        next flight sets anyway)."""
        for sk in [sk for sk in self._pending if sk not in keep]:
            old = self._pending.pop(sk)
            self._restore_one(sk[0], sk[1], old)

    def _number_count(self, section, key, value):
        """How many numbers value sets at once for a key the model has
        (1 for a float, the vector's count for a list), or 0."""
        if (section, key) not in self._present or \
                (section, key) not in self._names:
            return 0
        count = self._vector_count(section, key)
        if type(value) is float:
            return 0 if count else 1  # _set_one refuses it for a vector
        if not isinstance(value, (list, tuple, np.ndarray)):
            return 0
        # a nested list or another shape is refused, not flattened
        x = _numbers(value, "%s.%s" % (section, key))
        if not isinstance(x, list):  # a 0-d array: one number
            return 0 if count else 1
        return count if len(x) == count else 0

    def _numbers_at_once(self, changes):
        """Of changes, the numbers for keys the model has, set in one call
        (nutate_model_set_reals: each section read again once, each plugin
        created again at most once); returns the others.  The call's
        array is made once for each set of keys (a sweep's), and only its
        numbers are filled in at each flight."""
        counts = [self._number_count(s, k, v) for s, k, v in changes]
        plan_key = tuple((s, k, n) for (s, k, _), n in zip(changes, counts))
        plan = self._plans.get(plan_key) if hasattr(self, "_plans") else None
        if plan is None:
            total = sum(counts)
            if total < 2:
                return changes
            reals = (_lib.nutate_real * total)()
            i = 0
            for (section, key, _), n in zip(changes, counts):
                s, k = self._names.get((section, key), (None, None))
                for comp in range(n):
                    reals[i] = _lib.nutate_real(s, k, comp, 0.0)
                    i += 1
            if not hasattr(self, "_plans"):
                self._plans = {}
            plan = self._plans[plan_key] = reals
        i = 0
        for (section, key, value), n in zip(changes, counts):
            if n and (section, key) not in self._pending:
                self._pending[(section, key)] = self._get(section, key)
            if n == 1:
                plan[i].si = value
            elif n:
                for x in value:
                    plan[i].si = float(x)
                    i += 1
                continue
            i += n
        if _lib.nutate_model_set_reals(self._handle, plan, len(plan),
                                       ctypes.byref(self._err)):
            _raise_config(self._err)
        self._numbers_stale = True  # the vehicle's, the stop altitude
        if all(counts):  # every change a number: the sweep's fast path
            if not hasattr(self, "_sweeps"):
                self._sweeps = {}
            names = tuple("%s.%s" % (s_, k_) for s_, k_, _ in changes)
            self._sweeps[names] = (plan, tuple(counts),
                                   {(s_, k_) for s_, k_, _ in changes})
        return [c for c, n in zip(changes, counts) if n == 0]

    def _sweep_step(self, changes):
        """A sweep's next flight: changes (a dict) are numbers for the very
        keys the model holds changed, in the same order, as the last call
        set them all at once (_numbers_at_once left a plan for them).  Then
        only the numbers go into the plan and one nutate_model_set_reals
        call: no name is parsed, nothing is restored.  False (nothing
        done) for anything else."""
        plans = getattr(self, "_sweeps", None)
        plan = plans.get(tuple(changes)) if plans else None
        if plan is None:
            return False
        reals, layout, keys = plan
        if self._pending.keys() != keys:
            return False
        i = 0
        for value, n in zip(changes.values(), layout):
            if n == 1:
                if type(value) is not float:
                    return False
                reals[i].si = value
            elif type(value) in (list, tuple) and len(value) == n:
                for j, x in enumerate(value):
                    if type(x) is not float:
                        return False
                    reals[i + j].si = x
            else:
                return False
            i += n
        if _lib.nutate_model_set_reals(self._handle, reals, len(reals),
                                       ctypes.byref(self._err)):
            _raise_config(self._err)
        self._numbers_stale = True
        return True

    def _apply(self, changes):
        """fly()'s changes, each remembered to be undone."""
        self._restore(keep={(s, k) for s, k, _ in changes})
        try:
            changes = self._numbers_at_once(changes)
            for section, key, value in changes:
                if (section, key) not in self._pending:
                    old = self._get(section, key)
                    self._set_one(section, key, value)
                    self._pending[(section, key)] = old
                else:
                    self._set_one(section, key, value)
        except BaseException:
            self._restore()
            raise

    def set(self, changes=None, **kw):
        """Change the model for good: the same changes as fly() takes, kept
        for every later flight (and by copy()).  All or nothing: when one
        is refused, the model is left as it was."""
        changes = _changes(changes, kw)
        with self._guard():
            self._restore()
            # as fly() does, so that a change refused puts back those
            # before it: all or nothing
            self._apply(changes)
            self._pending.clear()  # kept: nothing to undo

    # ---- flying ----

    def fly(self, changes=None, *, trajectory=True, interval=None,
            every_step=False, output=None, check=True, **kw):
        """Fly the model from its initial state; returns a Flight.

        changes: {"section.key": value} or keywords section__key=value
        (each "__" is a "."), applied for this flight only: the next call
        flies the model as it was, unless it changes the same keys again.
        A value is text as in a config ("12100 ft/s", "1/32 s"), a number
        in SI (nutate_model_set_real: no text, exactly that double), or a
        list of numbers in SI for a vector key ("vehicle.inertia").  A
        plugin (`plugin`) or a repeatable key cannot change: build another
        Model with it in its overrides.

        trajectory: True keeps the rows in memory (flight.trajectory): at
        the model's [output] interval, or every interval (seconds, or text
        with a unit: "5 s"), or at
        every accepted step with every_step=True; rows at every event too.
        False flies without them (the cheapest flight).

        output: a directory to write trajectory.csv and summary.ini in, as
        `nutate run` does (True: the config's [output] directory).  No file
        is written without it.

        check: raise SimulationError (carrying the flight) when the flight
        did not complete; with check=False the Flight is returned whatever
        its status."""
        fast = type(changes) is dict and not kw and changes
        changes = None if fast else _changes(changes, kw)
        # a directory refused is the config's [output] directory, or the
        # caller's output=
        where = None if output is None or output is True else \
            "output=%r" % (output,)
        if output is True:
            output = None if self._handle is None else self.info["output_dir"]
        out_dir = None if output is None else _lib.encode(output, "output")
        if interval is not None:
            interval = seconds(interval, "interval")
        with self._guard():
            if fast and not self._sweep_step(fast):
                changes = _changes(fast, kw)
            if changes:
                self._apply(changes)
            elif not fast:
                self._restore()
            info = self._flight_info(trajectory)
            self._busy = True
            try:
                return self._fly(info, trajectory, interval, every_step,
                                 out_dir, check, where)
            finally:
                self._busy = False

    def _fly(self, info, trajectory, interval, every_step, out_dir, check,
             where=None):
        self._context.sync_log_level()
        rows = opts = None
        if trajectory:
            if self._rows is None:
                self._rows = _Rows()
            rows = self._rows
            rows.reset(interval or 0.0, every_step)
            rows.options.output_dir = out_dir
            opts = ctypes.byref(rows.options)
        elif out_dir is not None:
            opts = ctypes.byref(_lib.nutate_fly_options(output_dir=out_dir))
        raw, err = self._raw, self._err
        if rows is None:
            rc = _fly_c(self._handle, opts, ctypes.byref(raw),
                        ctypes.byref(err))
        else:
            with _interrupt_stops(rows.stop) as hit:
                rc = _fly_c(self._handle, opts, ctypes.byref(raw),
                            ctypes.byref(err))
            if hit and rows.error is None:
                rows.error = KeyboardInterrupt()
        try:
            if rc == _lib.NT_EINVAL:
                raise ConfigError("%s: %s" % (where or info["config"],
                                              _lib.text(err.msg)))
            n = raw.n_events
            events = (_EVENTS(n).from_buffer_copy(ctypes.string_at(
                raw.events, n * _EVENT_SIZE)) if n else ())
            saved = _lib.nutate_flight.from_buffer_copy(raw)
        finally:
            _clear_c(ctypes.byref(raw))
        records = rows.records() if rows else None
        if records is not None and info["reentry"]:
            info = dict(info, reentry_values=_reentry_values(self._handle,
                                                             records))
        flight = Flight((saved, events), records, info)
        if rows is not None and rows.error is not None:
            if isinstance(rows.error, KeyboardInterrupt):
                # the flown part is the caller's: e.flight, as for a
                # SimulationError
                rows.error.flight = flight
                if not rows.error.args:
                    rows.error.args = (flight.message,)
            raise rows.error
        if rc == _lib.NT_EFAIL:
            flight.output_error = "output: " + _lib.text(err.msg)
            if check:
                raise SimulationError(flight.output_error, flight)
        if check and not flight.completed:
            raise SimulationError(flight.message, flight)
        return flight

    def __repr__(self):
        if self._handle is None:
            return "Model(closed)"
        return "Model(%r)" % self.info["config"]


def run(config, overrides=None, output=None, *, trajectory=True,
        interval=None, every_step=False, check=True, context=None):
    """Fly a config once, as `nutate run CONFIG -s ...` does, in memory:
    returns a Flight (status, message, impact, events, cost, trajectory).

    overrides: {"section.key": value} or ["section.key=value", ...],
    applied to the config before it is built (anything may change).
    output: a directory for trajectory.csv and summary.ini (True: the
    config's [output] directory); None writes no file.  trajectory,
    interval, every_step and check: as Model.fly.  ConfigError for a bad
    config or override, SimulationError for a flight that did not
    complete (unless check=False)."""
    with Model(config, overrides, context) as m:
        return m.fly(trajectory=trajectory, interval=interval,
                     every_step=every_step, output=output, check=check)

