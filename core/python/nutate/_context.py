"""The plugins: a context scans the search path once; plugins() and
describe() read what it found, as data."""

import ctypes
import logging
import math
import os
import threading
from dataclasses import dataclass, field
from typing import Optional, Tuple

from . import _lib
from ._errors import ConfigError, argument_type

__all__ = ["Context", "Param", "PluginInfo", "SectionInfo", "plugins",
           "describe", "default_context"]

log = logging.getLogger("nutate")

_TYPES = {_lib.NT_P_REAL: "real", _lib.NT_P_VECTOR: "vector",
          _lib.NT_P_INT: "int", _lib.NT_P_BOOL: "bool",
          _lib.NT_P_ENUM: "enum", _lib.NT_P_STRING: "string",
          _lib.NT_P_PLUGIN: "plugin"}
_LEVELS = {_lib.NT_LOG_ERROR: logging.ERROR, _lib.NT_LOG_WARN: logging.WARNING,
           _lib.NT_LOG_INFO: logging.INFO}


@dataclass(frozen=True)
class Param:
    """One declared key of a section: what `nutate describe` lists.

    type is "real", "vector", "int", "bool", "enum", "string" or
    "plugin" (the name of a plugin it is built on)
    (type_name is the reference's wording, "number with a unit", ...).
    unit is the unit values are shown in ("" for none); min and max are in
    SI, or None without a range.  default is the default as written in a
    config, or None."""
    key: str
    type: str
    type_name: str
    unit: str
    default: Optional[str]
    required: bool
    repeatable: bool
    count: int
    min: Optional[float]
    max: Optional[float]
    min_exclusive: bool
    max_exclusive: bool
    choices: Tuple[str, ...]
    doc: str


@dataclass(frozen=True)
class PluginInfo:
    """A plugin found on the search path."""
    name: str
    kind: str       # "formulation", "atmosphere", "aero", "policy", "mass"
    version: str
    doc: str
    file: str
    abi: Tuple[int, int]
    params: Tuple[Param, ...] = field(repr=False)

    def param(self, key):
        """The parameter called key, or KeyError."""
        return _find_param(self.params, key, self.name)


@dataclass(frozen=True)
class SectionInfo:
    """A section whose keys the core, or an application, declares:
    [simulation], [planet], [vehicle], [initial], [output], [dispersion]...
    For a plugin section ([atmosphere], [formulation.NAME]) params is empty
    and plugins lists the plugins found for it."""
    name: str
    kind: str       # "section", or "plugin section" ([atmosphere], ...)
    doc: str
    params: Tuple[Param, ...] = field(repr=False)
    plugins: Tuple[PluginInfo, ...] = field(default=(), repr=False)

    def param(self, key):
        """The parameter called key, or KeyError."""
        return _find_param(self.params, key, self.name)


def _find_param(params, key, owner):
    for p in params:
        if p.key == key:
            return p
    raise KeyError("%s has no parameter %r" % (owner, key))


def _params(ptr):
    """The nt_param table at ptr (ended by a NULL key) as Params."""
    out = []
    i = 0
    while ptr and ptr[i].key is not None:
        p = ptr[i]
        choices = []
        k = 0
        while p.choices and p.choices[k] is not None:
            choices.append(_lib.text(p.choices[k]))
            k += 1
        has_range = bool(p.flags & _lib.NT_P_RANGE)
        out.append(Param(
            key=_lib.text(p.key), type=_TYPES.get(p.type, str(p.type)),
            type_name=_lib.text(_lib.nutate_param_type_name(p.type)) or "",
            unit=_lib.text(p.unit) or "", default=_lib.text(p.default_value),
            required=bool(p.flags & _lib.NT_P_REQUIRED),
            repeatable=bool(p.flags & _lib.NT_P_REPEATABLE),
            count=int(p.count),
            min=p.min if has_range else None,
            max=p.max if has_range else None,
            min_exclusive=has_range and (bool(p.flags & _lib.NT_P_MIN_EXCLUSIVE)
                                         or math.isinf(p.min)),
            max_exclusive=has_range and (bool(p.flags & _lib.NT_P_MAX_EXCLUSIVE)
                                         or math.isinf(p.max)),
            choices=tuple(choices), doc=_lib.text(p.doc) or ""))
        i += 1
    return tuple(out)


def _plugin(info):
    return PluginInfo(name=_lib.text(info.name), kind=_lib.text(info.kind_name),
                      version=_lib.text(info.version) or "",
                      doc=_lib.text(info.doc) or "",
                      file=_lib.text(info.file) or "",
                      abi=(int(info.abi_major), int(info.abi_minor)),
                      params=_params(info.params))


def _section(info):
    return SectionInfo(name=_lib.text(info.name), kind="section",
                       doc=_lib.text(info.doc) or "",
                       params=_params(info.params))


@_lib.nutate_log_fn
def _on_log(user, level, plugin, message):
    # Called on the thread that builds or flies a model, with the GIL taken
    # by ctypes; an exception must not reach C.
    try:
        log.log(_LEVELS.get(level, logging.DEBUG), "%s: %s",
                _lib.text(plugin), _lib.text(message))
    except Exception:  # pragma: no cover - logging itself failed
        pass


# The sections the nutate program's applications read in a config, declared
# as the program declares them (core/apps/common/apps.c), so that the same
# configs build the same models here: [dispersion] and [dispersion.NAME],
# whose keys `nutate mc` checks itself.
_NO_PARAMS = (_lib.nt_param * 1)()
_APP_SECTIONS = (_lib.nutate_section_info * 2)(
    _lib.nutate_section_info(b"dispersion", _NO_PARAMS,
                             b"distributions of config values for `nutate "
                             b"mc` (docs/monte-carlo.md)"),
    _lib.nutate_section_info(b"dispersion.*", _NO_PARAMS,
                             b"more [dispersion] sections"))


def _declare_apps(handle):
    """The applications' own declarations of their sections, with their
    parameters (what `nutate describe dispersion` lists), where
    libnutate-apps loads; else the placeholders below stand in for them
    (a section declared already is left as it is)."""
    try:
        apps = _lib.apps()
    except ImportError:
        return
    apps.nutate_apps_declare(handle, None)


class _Owner:
    """A context's handle, freed once the Context and every model built
    from it are gone.  The garbage collector may finalise a context and
    its models in any order (a cycle), and a model must be freed before
    its context unloads the plugins its instances live in."""

    _free = staticmethod(_lib.nutate_context_free)

    def __init__(self, handle):
        self.handle = handle
        self.models = 0
        self.abandoned = False
        self.lock = threading.RLock()  # reentrant: the collector may run
        # a finaliser while this thread holds it

    def acquire(self):
        """A model was built from the context."""
        with self.lock:
            self.models += 1

    def release(self):
        """A model built from the context was freed."""
        with self.lock:
            self.models -= 1
            self._free_if_unused()

    def abandon(self):
        """The Context object is gone."""
        with self.lock:
            self.abandoned = True
            self._free_if_unused()

    def _free_if_unused(self):
        if self.abandoned and self.models == 0 and self.handle:
            h, self.handle = self.handle, None
            self._free(h)


class Context:
    """The plugin search path, scanned once: every plugin file is opened
    and checked when the context is made, never again.

    Context() searches what the nutate program searches:
    $NUTATE_PLUGIN_PATH, then the plugins of the build tree or installation
    this package belongs to.  Context(plugin_path=[...]) searches those
    directories first; with default_path=False, only those.  Plugin log
    messages go to the logging module's "nutate" logger.

    A context may be shared by any number of threads; every model keeps
    its context alive.  Most programs need only the default one
    (default_context()), which run() and Model use when given none."""

    def __init__(self, plugin_path=None, default_path=True):
        dirs = []
        if plugin_path is not None:
            if isinstance(plugin_path, (str, bytes)):
                plugin_path = [plugin_path]
            dirs = [os.fsdecode(_lib.encode(d, "a plugin directory"))
                    for d in plugin_path]
        if default_path:
            dirs += _lib.plugin_path()
        opt = _lib.nutate_context_options(
            plugin_path=os.fsencode(":".join(dirs)) if dirs else None,
            no_default_path=1, log=_on_log, log_user=None)
        err = _lib.nt_err()
        handle = ctypes.c_void_p()
        if _lib.nutate_context_new(ctypes.byref(handle), ctypes.byref(opt),
                                   ctypes.byref(err)):
            raise ConfigError(_lib.text(err.msg))
        _declare_apps(handle)
        declared = {_lib.text(_lib.nutate_declared_get(handle, i)[0].name)
                    for i in range(_lib.nutate_declared_count(handle))}
        for i in range(len(_APP_SECTIONS)):
            if _lib.text(_APP_SECTIONS[i].name) in declared:
                continue
            if _lib.nutate_context_declare(handle, _APP_SECTIONS[i],
                                           ctypes.byref(err)):
                _lib.nutate_context_free(handle)
                raise ConfigError(_lib.text(err.msg))
        self._handle = handle
        self._sections = None
        self.owner = _Owner(handle)
        self._log_level = None
        self.sync_log_level()

    def sync_log_level(self):
        """Information crosses into Python only when the "nutate" logger
        would keep it: the library drops it otherwise (models call this
        before they are built and flown, so a level set later counts)."""
        level = 2 if log.isEnabledFor(logging.INFO) else 1
        if level != self._log_level:
            _lib.nutate_context_set_log_level(self._handle, level)
            self._log_level = level

    def __del__(self):
        owner = getattr(self, "owner", None)
        if owner is not None:
            owner.abandon()

    @property
    def handle(self):
        return self._handle

    def plugins(self):
        """Every plugin found, as PluginInfo, in search-path order: the
        directories in turn, the files of each by name, a file's plugins
        in its own order (the first of a name wins)."""
        out = []
        info = _lib.nutate_plugin_info()
        for i in range(_lib.nutate_plugin_count(self._handle)):
            if _lib.nutate_plugin_get(self._handle, i, ctypes.byref(info)) == 0:
                out.append(_plugin(info))
        return out

    def plugin(self, name):
        """The plugin called name; ConfigError (suggesting the nearest
        names) when there is none."""
        info = _lib.nutate_plugin_info()
        err = _lib.nt_err()
        if _lib.nutate_plugin_find(self._handle,
                                   _lib.encode(name, "a plugin name"),
                                   ctypes.byref(info), ctypes.byref(err)):
            raise ConfigError(_lib.text(err.msg))
        return _plugin(info)

    def sections(self):
        """The core's sections and the applications' declared ones, as
        SectionInfo."""
        out = []
        core = _lib.nutate_core_sections()
        i = 0
        while core[i].name is not None:
            out.append(_section(core[i]))
            i += 1
        for i in range(_lib.nutate_declared_count(self._handle)):
            out.append(_section(_lib.nutate_declared_get(self._handle, i)[0]))
        return out

    def section(self, name):
        """The SectionInfo of the core's or an application's section name
        (a declared family "NAME.*" covers "NAME.ANY"), or None: a plugin
        section, or no section of theirs."""
        if self._sections is None:
            self._sections = self.sections()
        for s in self._sections:
            if s.name == name or (s.name.endswith(".*") and
                                  name.startswith(s.name[:-1])):
                return s
        return None

    def broken(self):
        """Plugin files that could not be used: "file: reason"."""
        return [_lib.text(_lib.nutate_broken_get(self._handle, i))
                for i in range(_lib.nutate_broken_count(self._handle))]

    def search_path(self):
        """The directories searched, in order."""
        return [_lib.text(_lib.nutate_search_dir_get(self._handle, i))
                for i in range(_lib.nutate_search_dir_count(self._handle))]

    def plugin_file(self, path):
        """The plugins of the file at path, which holds a '/'
        ("./my_atmosphere.so"), opened and checked as a config's `plugin =
        PATH` is, whatever the search path holds: a tuple of PluginInfo.
        ConfigError with the reason when the file is refused."""
        raw = _lib.encode(path, "a path")
        info = _lib.nutate_plugin_info()
        err = _lib.nt_err()
        if _lib.nutate_plugin_file(self._handle, raw, 0, ctypes.byref(info),
                                   ctypes.byref(err)):
            raise ConfigError(_lib.text(err.msg))
        out = [_plugin(info)]
        while not _lib.nutate_plugin_file(self._handle, raw, len(out),
                                          ctypes.byref(info), None):
            out.append(_plugin(info))
        return tuple(out)

    def section_owner(self, section, doc):
        """What declares the keys of section in the document doc (a
        nutate_doc handle): the core's or an application's SectionInfo, or
        the PluginInfo of the plugin a model built from doc loads for it
        (the library's nutate_section_plugin: by name, or in the file of a
        path, and for a plugin built on another through its parent's
        parameter); None when doc gives the section no plugin."""
        owner = self.section(section)
        if owner is not None:
            return owner
        info = _lib.nutate_plugin_info()
        if _lib.nutate_section_plugin(self._handle, doc,
                                      _lib.encode(section, "a section"),
                                      ctypes.byref(info), None):
            return None
        return _plugin(info)

    def describe(self, name):
        """What `nutate describe NAME` shows, as data: a core section
        ("initial") or an application's ("dispersion") as a SectionInfo
        with its params; a plugin ("thesis-cone") as a PluginInfo; a plugin
        section ("atmosphere", "formulation.fast") as a SectionInfo of kind
        "plugin section" whose plugins are those found for it; a path
        with a '/' ("./my_atmosphere.so") as the PluginInfo of the plugin
        that file holds (plugin_file() for a file of several).
        ConfigError when it is none of these (saying the file and why
        it was refused when a broken plugin file declares name)."""
        name = _lib.encode(name, "a name").decode()
        if "/" in name:
            found = self.plugin_file(name)
            if len(found) > 1:
                raise ConfigError(
                    "%s holds %d plugins (%s): plugin_file() gives each" % (
                        name, len(found), ", ".join(p.name for p in found)))
            return found[0]
        for s in self.sections():
            if s.name == name:
                return s
        found = self.plugins()
        for p in found:
            if p.name == name:
                return p
        for kind, section in _PLUGIN_SECTIONS:
            if name == kind or name.startswith(kind + "."):
                return SectionInfo(
                    name=name, kind="plugin section",
                    doc="%s: 'plugin = NAME' (or a path to a .so file) and "
                        "that plugin's parameters" % section, params=(),
                    plugins=tuple(p for p in found if p.kind == kind))
        if _lib.nutate_broken_find(self._handle, _lib.encode(name, "a name")):
            self.plugin(name)  # raises the library's words: file, reason
        names = ([s.name for s in self.sections()] +
                 [kind for kind, _ in _PLUGIN_SECTIONS] +
                 [p.name for p in found])
        raise ConfigError("no plugin or section named '%s'%s (nutate."
                          "plugins() lists the plugins)" % (
                              name, _lib.did_you_mean(
                                  _lib.nearest(name, names))))


_PLUGIN_SECTIONS = (("atmosphere", "[atmosphere]"), ("aero", "[aero]"),
                    ("formulation", "[formulation.NAME]"),
                    ("policy", "[policy]"), ("mass", "[mass]"))


_default = None
_default_lock = threading.Lock()


def default_context():
    """The context run(), Model, plugins() and describe() use when given
    none: made on first use, shared by every thread."""
    global _default
    with _default_lock:
        if _default is None:
            _default = Context()
        return _default


def context_of(context):
    """The context argument of a call: a Context, or None for the default
    one."""
    if context is None:
        return default_context()
    if not isinstance(context, Context):
        raise argument_type("context", "a nutate.Context or None", context)
    return context


def plugins(context=None):
    """Every plugin found on the search path, as PluginInfo (name, kind,
    version, doc, file, abi, params), in Context.plugins' order."""
    return context_of(context).plugins()


def plugin_file(path, context=None):
    """The plugins of the plugin file at path (with a '/'), as a config's
    `plugin = PATH` opens it: a tuple of PluginInfo."""
    return context_of(context).plugin_file(path)


def describe(name, context=None):
    """What `nutate describe NAME` prints, as data: a SectionInfo for a
    section ("simulation", "initial", ...) or a PluginInfo for a plugin,
    each with its params (key, type, unit, default, range, choices, doc).
    ConfigError, suggesting the nearest plugin names, for anything else."""
    return context_of(context).describe(name)
