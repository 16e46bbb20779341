"""The exceptions of the package, and the checks of arguments that raise
them."""

import numbers
import re

__all__ = ["NutateError", "ConfigError", "SimulationError"]

# "file.ini:27: [initial] speed = ..." and "-s initial.speed=12 ft: ..."
_FILE_LINE = re.compile(r"^(?P<file>[^:\n]+):(?P<line>\d+): ")
_OVERRIDE = re.compile(r"^-s (?P<section>[^=\s]+)\.(?P<key>[^.=\s]+)=")
_SECTION_KEY = re.compile(r"\[(?P<section>[^\]\s]+)\](?: (?P<key>[A-Za-z0-9_]+)"
                          r"(?: =|:| '))?")
# "file.ini: cannot read file: ...", "mine: [planet] ...", and the
# package's own "initial.body_rates: expected 3 numbers, ..." (not an
# argument's "interval='abc': ...")
_LEADING_NAME = re.compile(r"^(?P<name>[^\s:\[=-][^\s:=]*): ")
_KEY_NAMED = re.compile(r"(?:unknown|missing required) key '(?P<key>[^']+)'")


class NutateError(Exception):
    """Base of the package's exceptions.  str(e) and e.message are the
    message exactly as the nutate program prints it after "nutate: "."""

    def __init__(self, message):
        super().__init__(message)
        self.message = message

    def __str__(self):
        return self.message


class ConfigError(NutateError, ValueError):
    """A config, an override, a change or an argument is at fault; nothing
    was flown.  The message names the file, line, section and key as the
    nutate program does, e.g.

        steep-low.ini:27: [initial] speed = 12000 furlong/s: unknown unit ...
        -s initial.speed=12 ft: [initial] speed = 12 ft: 'ft' is a length, ...

    and the attributes file, line, section and key hold what the message
    names (None for what it does not)."""

    def __init__(self, message):
        super().__init__(message)
        self.file = self.line = self.section = self.key = None
        m = _FILE_LINE.match(message)
        if m:
            self.file, self.line = m.group("file"), int(m.group("line"))
        m = _OVERRIDE.match(message)
        if m:
            self.section, self.key = m.group("section"), m.group("key")
        else:
            m = _SECTION_KEY.search(message)
            if m:
                self.section, self.key = m.group("section"), m.group("key")
        m = None if self.file else _LEADING_NAME.match(message)
        if m:
            name = m.group("name")
            if "/" in name or name.endswith(".ini") or "." not in name:
                self.file = name
            elif self.section is None:
                self.section, self.key = name.rsplit(".", 1)
        if self.key is None:
            m = _KEY_NAMED.search(message)
            if m:
                self.key = m.group("key")


class SimulationError(NutateError, RuntimeError):
    """A flight was flown but did not complete (status "unstable", "failed"
    or "interrupted"), or its files could not be finished.  The message is
    the flight's, as the nutate program prints it ("unstable: formulation
    'unmodified' at t = ..."); e.flight is the Flight, with its status,
    events and the trajectory up to where it stopped."""

    def __init__(self, message, flight=None):
        super().__init__(message)
        self.flight = flight

    @property
    def status(self):
        """The flight's status: "unstable", "failed" or "interrupted"."""
        return self.flight.status if self.flight is not None else "failed"


def argument_type(name, expected, value):
    """The TypeError of an argument of the wrong type: the argument's
    name, what it takes, and the type it was given."""
    return TypeError("%s: expected %s, not %s" % (name, expected,
                                                  type(value).__name__))


def integer(value, name, lo, hi, expected):
    """value, an integer (numpy's too; not a bool, not a float even if
    whole) from lo to hi (None: no bound), as an int.  TypeError for
    another type, ConfigError out of range; both say expected."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise argument_type(name, expected, value)
    v = int(value)
    if v < lo or (hi is not None and v > hi):
        raise ConfigError("%s %d: expected %s" % (name, v, expected))
    return v
