"""Units, through the library's own parser: the same units and messages as
a config file."""

import ctypes
import numbers

from . import _lib
from ._errors import ConfigError, argument_type

__all__ = ["unit_factor", "quantity", "dimension", "si_unit"]

_SI = {}
_SECONDS = "a number of seconds > 0, or text with a unit ('5 s')"


def si_unit(unit):
    """The SI unit of unit's dimension: si_unit("ft/s") == "m/s",
    si_unit("deg") == "rad", "" for a plain number; what a number in SI
    is written with in a config ("3657.6 m/s": a bare number is taken for
    a plain value or 0 alone).  ConfigError for an unknown unit."""
    si = _SI.get(unit)
    if si is None:
        buf = ctypes.create_string_buffer(64)
        err = _lib.nt_err()
        if _lib.nutate_unit_si(_lib.encode(unit or "", "a unit"), buf,
                               len(buf), ctypes.byref(err)) < 0:
            raise ConfigError(_lib.text(err.msg))
        si = _SI[unit] = buf.value.decode()
    return si


def unit_factor(unit, like=None):
    """SI per unit: unit_factor("ft") == 0.3048 ("" or "1": a plain
    number, as Event.UNITS and the columns name it).  With like (a unit
    expression), unit must be of its dimension.
    ConfigError for an unknown unit or a wrong dimension."""
    f = ctypes.c_double()
    err = _lib.nt_err()
    u = _lib.encode(unit, "a unit")
    if like is None:
        rc = _lib.nutate_unit_factor(u, ctypes.byref(f), ctypes.byref(err))
    else:
        rc = _lib.nutate_unit_factor_like(u, _lib.encode(like, "a unit"),
                                          ctypes.byref(f), ctypes.byref(err))
    if rc:
        raise ConfigError(_lib.text(err.msg))
    return f.value


def quantity(text, unit, n=1):
    """Parse "12000 ft/s", "1/16 s" or "8 63.9 64 slug*ft^2" (n numbers and
    one unit of the dimension of unit) into SI: a float for n = 1, else a
    list.  A bare number is taken for a plain value, or 0."""
    if not isinstance(n, int) or n < 1 or n > 64:
        raise ValueError("n must be an int from 1 to 64")
    si = (ctypes.c_double * n)()
    err = _lib.nt_err()
    if _lib.nutate_quantity_parse(_lib.encode(text, "a quantity"),
                                  _lib.encode(unit, "a unit"), si, n, None,
                                  ctypes.byref(err)):
        raise ConfigError(_lib.text(err.msg))
    return si[0] if n == 1 else list(si)


def dimension(unit):
    """A person's name for the dimension of unit ("speed", "inertia",
    "dimensionless"); ConfigError for an unknown unit."""
    buf = ctypes.create_string_buffer(128)
    r = _lib.nutate_unit_dimension(_lib.encode(unit, "a unit"), buf,
                                   len(buf))
    if r is None:
        unit_factor(unit)  # raises with the library's message
        raise ConfigError("unknown unit '%s'" % unit)
    return _lib.text(r)


def seconds(value, name):
    """The duration argument name: text with a unit as in a config
    ("5 s", "1/16 s") or a number of seconds, > 0, as a float.  Its
    errors name the argument."""
    if isinstance(value, str):
        try:
            t = quantity(value, "s")
        except ConfigError as e:
            raise ConfigError("%s=%r: %s (a duration: %s)" % (
                name, value, e, _SECONDS)) from None
    elif isinstance(value, numbers.Real) and not isinstance(value, bool):
        try:
            t = float(value)
        except OverflowError:
            raise ConfigError("%s=<an integer of %d digits>: expected %s"
                              % (name, len(str(value)), _SECONDS)) from None
    else:
        raise argument_type(name, _SECONDS, value)
    if not 0 < t < float("inf"):
        raise ConfigError("%s=%r: expected %s" % (name, value, _SECONDS))
    return t
