"""The C library through ctypes: finding libnutate, the mirrors of the
public structs of nutate/nutate.h and nutate/plugin.h, and the prototypes
of the functions the package calls.

Every struct here is laid out exactly as in C (tests/python checks each
size and offset against a program compiled from the headers).  Nothing in
this module is public API: the rest of the package is built on it.
"""

import ctypes
import os

import numpy as np

# ---- status codes and enums (nutate/plugin.h, nutate/nutate.h) ----------

NT_OK = 0
NT_EINVAL = -1
NT_ENOMEM = -2
NT_ERANGE = -3
NT_EFAIL = -4
NT_ESINGULAR = -5

NT_KIND_FORMULATION = 1
NT_KIND_ATMOSPHERE = 2
NT_KIND_AERO = 3
NT_KIND_POLICY = 4
NT_KIND_MASS = 5

NT_P_REAL = 1
NT_P_VECTOR = 2
NT_P_INT = 3
NT_P_BOOL = 4
NT_P_ENUM = 5
NT_P_STRING = 6
NT_P_PLUGIN = 7

NT_P_REQUIRED = 1 << 0
NT_P_REPEATABLE = 1 << 1
NT_P_MIN_EXCLUSIVE = 1 << 2
NT_P_MAX_EXCLUSIVE = 1 << 3
NT_P_RANGE = 1 << 4

NT_LOG_ERROR = 0
NT_LOG_WARN = 1
NT_LOG_INFO = 2
NT_LOG_DEBUG = 3

NUTATE_COMPLETED = 0
NUTATE_UNSTABLE = 1
NUTATE_FAILED = 2
NUTATE_INTERRUPTED = 3

c_double3 = ctypes.c_double * 3
c_double4 = ctypes.c_double * 4
c_double33 = (ctypes.c_double * 3) * 3

# ---- nutate/plugin.h ----------------------------------------------------


class nt_err(ctypes.Structure):
    _fields_ = [("msg", ctypes.c_char * 512)]


class nt_param(ctypes.Structure):
    _fields_ = [
        ("key", ctypes.c_char_p),
        ("type", ctypes.c_int),
        ("unit", ctypes.c_char_p),
        ("default_value", ctypes.c_char_p),
        ("flags", ctypes.c_uint32),
        ("count", ctypes.c_uint32),
        ("min", ctypes.c_double),
        ("max", ctypes.c_double),
        ("choices", ctypes.POINTER(ctypes.c_char_p)),
        ("doc", ctypes.c_char_p),
    ]


class nt_vehicle(ctypes.Structure):
    _fields_ = [
        ("mass", ctypes.c_double),
        ("length", ctypes.c_double),
        ("diameter", ctypes.c_double),
        ("inertia", c_double33),
        ("inertia_inv", c_double33),
        ("cm", ctypes.c_double * 3),
    ]


class nt_planet(ctypes.Structure):
    _fields_ = [
        ("radius", ctypes.c_double),
        ("gm", ctypes.c_double),
        ("flattening", ctypes.c_double),
        ("j2", ctypes.c_double),
        ("rotation_rate", ctypes.c_double),
    ]


class nt_canonical(ctypes.Structure):
    _fields_ = [("P", c_double3), ("V", c_double3), ("q", c_double4),
                ("omega", c_double3)]


class nt_atmosphere(ctypes.Structure):
    _fields_ = [
        ("temperature", ctypes.c_double),
        ("pressure", ctypes.c_double),
        ("density", ctypes.c_double),
        ("speed_of_sound", ctypes.c_double),
        ("wind_ned", c_double3),
    ]


class nt_aero_loads(ctypes.Structure):
    _fields_ = [("force", c_double3), ("moment", c_double3)]


# ---- nutate/nutate.h ----------------------------------------------------

nutate_log_fn = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int,
                                 ctypes.c_char_p, ctypes.c_char_p)


class nutate_context_options(ctypes.Structure):
    _fields_ = [
        ("plugin_path", ctypes.c_char_p),
        ("no_default_path", ctypes.c_int),
        ("log", nutate_log_fn),
        ("log_user", ctypes.c_void_p),
    ]


class nutate_plugin_info(ctypes.Structure):
    _fields_ = [
        ("name", ctypes.c_char_p),
        ("version", ctypes.c_char_p),
        ("doc", ctypes.c_char_p),
        ("file", ctypes.c_char_p),
        ("kind", ctypes.c_int),
        ("kind_name", ctypes.c_char_p),
        ("params", ctypes.POINTER(nt_param)),
        ("abi_major", ctypes.c_uint),
        ("abi_minor", ctypes.c_uint),
    ]


class nutate_section_info(ctypes.Structure):
    _fields_ = [
        ("name", ctypes.c_char_p),
        ("params", ctypes.POINTER(nt_param)),
        ("doc", ctypes.c_char_p),
    ]


class nutate_doc_entry(ctypes.Structure):
    _fields_ = [
        ("section", ctypes.c_char_p),
        ("key", ctypes.c_char_p),
        ("value", ctypes.c_char_p),
        ("file", ctypes.c_char_p),
        ("line", ctypes.c_int),
    ]


class nutate_model_info(ctypes.Structure):
    _fields_ = [
        ("config", ctypes.c_char_p),
        ("integrator", ctypes.c_char_p),
        ("policy", ctypes.c_char_p),
        ("n_formulations", ctypes.c_size_t),
        ("output_dir", ctypes.c_char_p),
        ("imperial", ctypes.c_int),
        ("stop_altitude", ctypes.c_double),
        ("planet", nt_planet),
        ("vehicle", nt_vehicle),
    ]


class nutate_conditions(ctypes.Structure):
    _fields_ = [
        ("altitude", ctypes.c_double),
        ("latitude", ctypes.c_double),
        ("longitude", ctypes.c_double),
        ("speed", ctypes.c_double),
        ("flight_path_angle", ctypes.c_double),
        ("inertial_speed", ctypes.c_double),
        ("velocity_ned", c_double3),
        ("euler", c_double3),
        ("gravity", ctypes.c_double),
        ("position_fixed", c_double3),
        ("air", nt_atmosphere),
        ("velocity_body", c_double3),
        ("air_speed", ctypes.c_double),
        ("alpha", ctypes.c_double),
        ("theta_v", ctypes.c_double),
        ("dynamic_pressure", ctypes.c_double),
        ("mach", ctypes.c_double),
        ("has_aero", ctypes.c_int),
        ("aero", nt_aero_loads),
    ]


class nutate_event(ctypes.Structure):
    _fields_ = [
        ("name", ctypes.c_char * 64),
        ("t", ctypes.c_double),
        ("state", nt_canonical),
        ("env", nutate_conditions),
        ("downrange", ctypes.c_double),
        ("formulation", ctypes.c_char * 64),
        ("step", ctypes.c_double),
        ("heat_load", ctypes.c_double),
        ("body", nt_vehicle),
    ]


class nutate_flight(ctypes.Structure):
    _fields_ = [
        ("status", ctypes.c_int),
        ("message", ctypes.c_char * 600),
        ("impacted", ctypes.c_int),
        ("impact", nutate_event),
        ("has_final", ctypes.c_int),
        ("final", nutate_event),
        ("events", ctypes.POINTER(nutate_event)),
        ("n_events", ctypes.c_size_t),
        ("cap_events", ctypes.c_size_t),
        ("rhs_evaluations", ctypes.c_ulong),
        ("steps", ctypes.c_ulong),
        ("rejected_steps", ctypes.c_ulong),
        ("rereferences", ctypes.c_ulong),
        ("switches", ctypes.c_ulong),
        ("wall_time", ctypes.c_double),
        ("cpu_time", ctypes.c_double),
    ]


observer_event_fn = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p,
                                     ctypes.POINTER(nutate_event),
                                     ctypes.POINTER(nt_err))
observer_values_fn = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p,
                                      ctypes.POINTER(ctypes.c_double),
                                      ctypes.c_size_t, ctypes.POINTER(nt_err))


class nutate_observer(ctypes.Structure):
    _fields_ = [
        ("event", observer_event_fn),
        ("values", observer_values_fn),
        ("user", ctypes.c_void_p),
        ("interval", ctypes.c_double),
        ("every_step", ctypes.c_int),
    ]


class nutate_column(ctypes.Structure):
    _fields_ = [
        ("name", ctypes.c_char_p),
        ("unit", ctypes.c_char_p),
        ("doc", ctypes.c_char_p),
    ]


class nutate_fly_options(ctypes.Structure):
    _fields_ = [
        ("observer", ctypes.POINTER(nutate_observer)),
        ("stop", ctypes.POINTER(ctypes.c_int)),  # volatile sig_atomic_t
        ("output_dir", ctypes.c_char_p),
        ("skip_events", ctypes.c_int),
    ]


# Every mirror, by its C name, for the layout test.
STRUCTS = {cls.__name__: cls for cls in (
    nt_err, nt_param, nt_vehicle, nt_planet, nt_canonical, nt_atmosphere,
    nt_aero_loads, nutate_context_options, nutate_plugin_info,
    nutate_section_info, nutate_doc_entry, nutate_model_info,
    nutate_conditions, nutate_event, nutate_flight, nutate_observer,
    nutate_column, nutate_fly_options)}


def numpy_dtype(cls):
    """The numpy dtype of a ctypes structure, field for field at the same
    offsets; char arrays become bytes fields ('S64')."""
    names, formats, offsets = [], [], []
    for name, ctype in cls._fields_:
        names.append(name)
        offsets.append(getattr(cls, name).offset)
        formats.append(_numpy_format(ctype))
    return np.dtype({"names": names, "formats": formats,
                     "offsets": offsets, "itemsize": ctypes.sizeof(cls)})


def _numpy_format(ctype):
    if isinstance(ctype, type) and issubclass(ctype, ctypes.Structure):
        return numpy_dtype(ctype)
    if isinstance(ctype, type) and issubclass(ctype, ctypes.Array):
        if ctype._type_ is ctypes.c_char:
            return np.dtype("S%d" % ctype._length_)
        inner = np.dtype(_numpy_format(ctype._type_))
        return np.dtype((inner, (ctype._length_,)))
    return np.dtype(ctype)


EVENT_DTYPE = numpy_dtype(nutate_event)

# ---- finding and loading the library -----------------------------------


def _configured_paths():
    """The paths meson wrote for this copy of the package: the build
    tree's library and plugins, or the installed library and plugin
    directory.  None when the package is used from the source tree."""
    try:
        from . import _paths
    except ImportError:
        return None
    return _paths


def library_path():
    """The libnutate file to load: $NUTATE_LIBRARY, else the one meson
    configured this package for (the build tree's or the installed one),
    else 'libnutate.so.0' through the dynamic loader's search."""
    env = os.environ.get("NUTATE_LIBRARY")
    if env:
        return env
    paths = _configured_paths()
    if paths is not None and os.path.exists(paths.LIBRARY):
        return paths.LIBRARY
    return "libnutate.so.0"


def plugin_path():
    """The plugin directories, searched in this order (the first plugin of
    a name wins), as the nutate program searches them: $NUTATE_PLUGIN_PATH,
    then the plugins of the build tree or of the installation this copy of
    the package belongs to."""
    dirs = [d for d in os.environ.get("NUTATE_PLUGIN_PATH", "").split(":")
            if d]
    paths = _configured_paths()
    if paths is not None and paths.PLUGIN_DIR:
        dirs.append(paths.PLUGIN_DIR)
    return dirs


def _load():
    path = library_path()
    try:
        return ctypes.CDLL(path)
    except OSError as e:
        raise ImportError(
            "nutate: cannot load the library %s: %s (set NUTATE_LIBRARY to "
            "the path of libnutate.so.0)" % (path, e)) from None


lib = _load()

_P = ctypes.POINTER
_vp = ctypes.c_void_p
_cp = ctypes.c_char_p
_int = ctypes.c_int
_size = ctypes.c_size_t
_dbl = ctypes.c_double
_err = _P(nt_err)


def _proto(name, restype, *argtypes):
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)
    return f


nutate_version = _proto("nutate_version", _cp)
nutate_context_new = _proto("nutate_context_new", _int, _P(_vp),
                            _P(nutate_context_options), _err)
nutate_context_free = _proto("nutate_context_free", None, _vp)
nutate_plugin_count = _proto("nutate_plugin_count", _size, _vp)
nutate_plugin_get = _proto("nutate_plugin_get", _int, _vp, _size,
                           _P(nutate_plugin_info))
nutate_plugin_find = _proto("nutate_plugin_find", _int, _vp, _cp,
                            _P(nutate_plugin_info), _err)
nutate_broken_count = _proto("nutate_broken_count", _size, _vp)
nutate_broken_get = _proto("nutate_broken_get", _cp, _vp, _size)
nutate_broken_find = _proto("nutate_broken_find", _cp, _vp, _cp)
nutate_suggest = _proto("nutate_suggest", _cp, _cp, _P(_cp), _size)
nutate_did_you_mean = _proto("nutate_did_you_mean", _cp, _cp, _size, _cp,
                             ctypes.c_char, _cp)
nutate_plugin_file = _proto("nutate_plugin_file", _int, _vp, _cp, _size,
                            _P(nutate_plugin_info), _err)
nutate_section_plugin = _proto("nutate_section_plugin", _int, _vp, _vp, _cp,
                               _P(nutate_plugin_info), _err)
nutate_search_dir_count = _proto("nutate_search_dir_count", _size, _vp)
nutate_search_dir_get = _proto("nutate_search_dir_get", _cp, _vp, _size)
nutate_context_declare = _proto("nutate_context_declare", _int, _vp,
                                _P(nutate_section_info), _err)
nutate_declared_count = _proto("nutate_declared_count", _size, _vp)
nutate_declared_get = _proto("nutate_declared_get", _P(nutate_section_info),
                             _vp, _size)
nutate_core_sections = _proto("nutate_core_sections",
                              _P(nutate_section_info))
nutate_param_type_name = _proto("nutate_param_type_name", _cp, _int)

nutate_quantity_parse = _proto("nutate_quantity_parse", _int, _cp, _cp,
                               _P(_dbl), _size, _P(_cp), _err)
nutate_unit_factor = _proto("nutate_unit_factor", _int, _cp, _P(_dbl), _err)
nutate_unit_si = _proto("nutate_unit_si", _int, _cp, ctypes.c_char_p,
                        ctypes.c_size_t, _err)
nutate_unit_factor_like = _proto("nutate_unit_factor_like", _int, _cp, _cp,
                                 _P(_dbl), _err)
nutate_unit_dimension = _proto("nutate_unit_dimension", _cp, _cp,
                               ctypes.c_char_p, _size)

nutate_doc_read = _proto("nutate_doc_read", _int, _P(_vp), _cp, _err)
nutate_doc_parse = _proto("nutate_doc_parse", _int, _P(_vp), _cp, _cp, _err)
nutate_doc_copy = _proto("nutate_doc_copy", _int, _P(_vp), _vp, _err)
nutate_doc_free = _proto("nutate_doc_free", None, _vp)
nutate_doc_name = _proto("nutate_doc_name", _cp, _vp)
nutate_doc_assign = _proto("nutate_doc_assign", _int, _vp, _cp, _err)
nutate_doc_set = _proto("nutate_doc_set", _int, _vp, _cp, _cp, _cp, _err)
nutate_doc_remove = _proto("nutate_doc_remove", _size, _vp, _cp, _cp)
nutate_doc_count = _proto("nutate_doc_count", _size, _vp, _cp, _cp)
nutate_doc_get = _proto("nutate_doc_get", _cp, _vp, _cp, _cp, _size)
nutate_doc_has_section = _proto("nutate_doc_has_section", _int, _vp, _cp)
nutate_doc_section_count = _proto("nutate_doc_section_count", _size, _vp)
nutate_doc_section_name = _proto("nutate_doc_section_name", _cp, _vp, _size)
nutate_doc_entry_count = _proto("nutate_doc_entry_count", _size, _vp)
nutate_doc_entry_get = _proto("nutate_doc_entry_get", _int, _vp, _size,
                              _P(nutate_doc_entry))
# The returned text is malloc'ed: a void pointer, so that it can be freed.
nutate_doc_text = _proto("nutate_doc_text", _vp, _vp)

nutate_model_new = _proto("nutate_model_new", _int, _P(_vp), _vp, _vp, _err)
nutate_model_free = _proto("nutate_model_free", None, _vp)
nutate_model_doc = _proto("nutate_model_doc", _vp, _vp)
nutate_model_set = _proto("nutate_model_set", _int, _vp, _cp, _cp, _cp, _err)
nutate_context_set_log_level = _proto("nutate_context_set_log_level", None,
                                      _vp, _int)
nutate_model_set_real = _proto("nutate_model_set_real", _int, _vp, _cp, _cp,
                               _size, _dbl, _err)


class nutate_real(ctypes.Structure):
    _fields_ = [("section", ctypes.c_char_p), ("key", ctypes.c_char_p),
                ("component", ctypes.c_size_t), ("si", ctypes.c_double)]


nutate_model_set_reals = _proto("nutate_model_set_reals", _int, _vp,
                                ctypes.POINTER(nutate_real), _size, _err)
nutate_model_info_get = _proto("nutate_model_info_get", None, _vp,
                               _P(nutate_model_info))
nutate_model_formulation = _proto("nutate_model_formulation", _cp, _vp,
                                  _size)

nutate_status_name = _proto("nutate_status_name", _cp, _int)
nutate_flight_clear = _proto("nutate_flight_clear", None, _P(nutate_flight))
nutate_columns = _proto("nutate_columns", _P(nutate_column), _P(_size))
nutate_event_values = _proto("nutate_event_values", None, _vp,
                             _P(nutate_event), _P(_dbl))
nutate_trajectory_values = _proto("nutate_trajectory_values", None, _vp,
                                  _P(nutate_event), _P(_dbl))
nutate_trajectory_column = _proto("nutate_trajectory_column", _cp, _size,
                                  _int, _P(_cp), _P(_cp))


def _count_trajectory_columns():
    unit, doc = _cp(), _cp()
    n = 0
    while nutate_trajectory_column(n, 0, ctypes.byref(unit),
                                   ctypes.byref(doc)):
        n += 1
    return n


# how many values nutate_trajectory_values() writes
TRAJECTORY_COLUMNS = _count_trajectory_columns()

nutate_model_fly = _proto("nutate_model_fly", _int, _vp,
                          _P(nutate_fly_options), _P(nutate_flight), _err)

_libc = ctypes.CDLL(None)
free = _libc.free
free.restype = None
free.argtypes = [_vp]


def text(b):
    """A C string (bytes or None) as str."""
    return None if b is None else b.decode("utf-8", "replace")


def nearest(word, names):
    """The nearest of names to word, by the library's rule, or None."""
    words = [n.encode() for n in names]
    near = nutate_suggest(word.encode(), (_cp * len(words))(*words),
                          len(words))
    return text(near)


def did_you_mean(near, quote="'"):
    """The library's words for the nearest name, for after the unknown
    one: "; did you mean 'NEAR'?" (quote "[": [NEAR]), or "" for None."""
    buf = ctypes.create_string_buffer(256)
    return text(nutate_did_you_mean(
        buf, len(buf), b"; ", quote.encode(),
        None if near is None else near.encode()))


def encode(s, what="a value"):
    """str -> bytes for a C string, refusing what C cannot hold."""
    if isinstance(s, os.PathLike):
        s = os.fspath(s)
    if isinstance(s, bytes):
        b = s
    elif isinstance(s, str):
        b = s.encode("utf-8")
    else:
        raise TypeError("%s must be a string, not %s" %
                        (what, type(s).__name__))
    if b"\0" in b:
        raise ValueError("%s must not contain a NUL character: %r" % (what, s))
    return b


# ---- libnutate-apps (nutate/apps.h): the applications, for nutate.mc ------


class nutate_mc_options(ctypes.Structure):
    _fields_ = [
        ("runs", ctypes.c_size_t),
        ("jobs", ctypes.c_uint),
        ("output_dir", ctypes.c_char_p),
        ("overrides", _P(ctypes.c_char_p)),
        ("n_overrides", ctypes.c_size_t),
        ("log", _vp),
        ("out", _vp),
        ("stop", _P(ctypes.c_int)),   # sig_atomic_t is int on Linux
        ("resume", ctypes.c_int),
        ("force", ctypes.c_int),
    ]


STRUCTS[nutate_mc_options.__name__] = nutate_mc_options  # test_layout


def apps_library_path():
    """The libnutate-apps file to load: $NUTATE_APPS_LIBRARY, else the one
    meson configured this package for, else the libnutate-apps.so.0 beside
    the libnutate loaded, else the dynamic loader's search."""
    env = os.environ.get("NUTATE_APPS_LIBRARY")
    if env:
        return env
    paths = _configured_paths()
    configured = getattr(paths, "APPS_LIBRARY", None) if paths else None
    if configured and os.path.exists(configured):
        return configured
    beside = os.path.join(os.path.dirname(lib._name), "libnutate-apps.so.0")
    if os.path.dirname(lib._name) and os.path.exists(beside):
        return beside
    return "libnutate-apps.so.0"


_apps = None


def apps():
    """libnutate-apps, loaded on first use (only nutate.mc needs it), with
    its prototypes."""
    global _apps
    if _apps is None:
        path = apps_library_path()
        try:
            a = ctypes.CDLL(path)
        except OSError as e:
            raise ImportError(
                "nutate: cannot load the library %s: %s (set "
                "NUTATE_APPS_LIBRARY to the path of libnutate-apps.so.0)"
                % (path, e)) from None
        a.nutate_apps_declare.restype = _int
        a.nutate_apps_declare.argtypes = [_vp, _err]
        a.nutate_mc_run.restype = _int
        a.nutate_mc_run.argtypes = [_vp, _cp, _P(nutate_mc_options), _err]
        _apps = a
    return _apps
