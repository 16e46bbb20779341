"""The result of one flight: Flight, its events and its cost."""

from dataclasses import dataclass

import numpy as np

from . import _lib, _trajectory
from ._errors import argument_type

__all__ = ["Event", "Cost", "Flight"]


class Event:
    """The state at one instant: a located event, the impact, the end.
    Every attribute is SI (m, m/s, rad, Pa, N, s); Event.UNITS, or
    event.unit(name), gives the unit of each, and event.value(name, unit)
    the value in another unit of the same dimension:

        flight.impact.time                  # s
        flight.impact.position              # m, geocentric inertial (3,)
        flight.impact.value("downrange", "ft")
    """

    # attribute -> SI unit; "" for text, "1" for a dimensionless number.
    UNITS = {
        "name": "", "time": "s", "altitude": "m", "latitude": "rad",
        "longitude": "rad", "downrange": "m", "speed": "m/s",
        "flight_path_angle": "rad", "angle_of_attack": "rad",
        "dynamic_pressure": "Pa", "mach": "1", "position": "m",
        "velocity": "m/s", "quaternion": "1", "body_rates": "rad/s",
        "inertial_speed": "m/s", "velocity_ned": "m/s",
        "euler_angles": "rad", "gravity": "m/s^2", "position_fixed": "m",
        "velocity_body": "m/s", "air_speed": "m/s", "theta_v": "rad",
        "density": "kg/m^3", "temperature": "K", "pressure": "Pa",
        "speed_of_sound": "m/s", "wind_ned": "m/s", "has_aero": "",
        "aero_force": "N", "aero_moment": "N*m", "formulation": "",
        "step": "s", "heat_load": "J/m^2", "mass": "kg",
        "inertia": "kg*m^2", "centre_of_mass": "m",
    }

    __slots__ = ("_e", "_vectors")

    def __init__(self, e):
        """From a nutate_event (ctypes; the Event keeps it, read-only) or
        one record of EVENT_DTYPE."""
        if isinstance(e, np.void):
            e = _lib.nutate_event.from_buffer_copy(e.tobytes())
        object.__setattr__(self, "_e", e)  # past the read-only guard
        object.__setattr__(self, "_vectors", {})

    def __setattr__(self, name, value):
        if name in Event.UNITS:
            raise AttributeError("an Event is read-only")
        object.__setattr__(self, name, value)

    @classmethod
    def unit(cls, name):
        """The SI unit of attribute name ("m", "rad", ...); KeyError, with
        the nearest name, for a name that is no attribute."""
        try:
            return cls.UNITS[name]
        except (KeyError, TypeError):
            near = _lib.nearest(str(name), cls.UNITS)
            raise KeyError("an event has no attribute %r%s (Event.UNITS "
                           "lists them)" % (name, _lib.did_you_mean(near))) \
                from None

    def value(self, name, unit):
        """Attribute name in unit ("ft", "deg", "ft/s", "lbf/ft^2"), which
        must be of its dimension (ConfigError otherwise)."""
        from ._units import unit_factor
        if not self.unit(name):  # "": text, or a bool
            raise argument_type("Event.value(%r)" % name,
                                "the name of a number", getattr(self, name))
        return getattr(self, name) / unit_factor(unit, like=self.UNITS[name])

    def as_dict(self):
        """Every attribute, name -> value (SI)."""
        return {k: getattr(self, k) for k in self.UNITS}

    def __repr__(self):
        return ("Event(%r, time=%.6f s, altitude=%.3f m, speed=%.4f m/s, "
                "formulation=%r)" % (self.name, self.time, self.altitude,
                                     self.speed, self.formulation))


# Event's attributes: where each is in the nutate_event record.  Scalars
# are read from it when asked for; vectors become numpy arrays once.
_SCALARS = {
    "time": ("t",), "altitude": ("env", "altitude"),
    "latitude": ("env", "latitude"), "longitude": ("env", "longitude"),
    "downrange": ("downrange",), "speed": ("env", "speed"),
    "flight_path_angle": ("env", "flight_path_angle"),
    "angle_of_attack": ("env", "alpha"),
    "dynamic_pressure": ("env", "dynamic_pressure"), "mach": ("env", "mach"),
    "inertial_speed": ("env", "inertial_speed"),
    "gravity": ("env", "gravity"), "air_speed": ("env", "air_speed"),
    "theta_v": ("env", "theta_v"), "density": ("env", "air", "density"),
    "temperature": ("env", "air", "temperature"),
    "pressure": ("env", "air", "pressure"),
    "speed_of_sound": ("env", "air", "speed_of_sound"), "step": ("step",),
    "heat_load": ("heat_load",), "mass": ("body", "mass"),
}
_VECTORS = {
    "position": ("state", "P"), "velocity": ("state", "V"),
    "quaternion": ("state", "q"), "body_rates": ("state", "omega"),
    "velocity_ned": ("env", "velocity_ned"), "euler_angles": ("env", "euler"),
    "position_fixed": ("env", "position_fixed"),
    "velocity_body": ("env", "velocity_body"),
    "wind_ned": ("env", "air", "wind_ned"),
    "aero_force": ("env", "aero", "force"),
    "aero_moment": ("env", "aero", "moment"),
    # the body here: [vehicle]'s, or the [mass] plugin's (docs/mass.md)
    "inertia": ("body", "inertia"), "centre_of_mass": ("body", "cm"),
}


def _field(e, path):
    for p in path:
        e = getattr(e, p)
    return e


def _scalar(name, path):
    def get(self):
        return _field(self._e, path)
    get.__name__ = name
    return property(get, doc="%s (%s)" % (name, Event.UNITS[name]))


def _vector(name, path):
    def get(self):
        v = self._vectors.get(name)
        if v is None:
            v = np.array(_field(self._e, path), dtype=float)
            v.flags.writeable = False
            self._vectors[name] = v
        return v
    get.__name__ = name
    return property(get, doc="%s (%s), a numpy array" % (name,
                                                        Event.UNITS[name]))


for _n, _p in _SCALARS.items():
    setattr(Event, _n, _scalar(_n, _p))
for _n, _p in _VECTORS.items():
    setattr(Event, _n, _vector(_n, _p))
Event.mach = property(
    lambda self: float(_trajectory.mach_where_defined(
        self._e.env.mach, self._e.env.air.speed_of_sound)),
    doc="mach (1); NaN where the atmosphere gives no speed of sound")
Event.name = property(lambda self: _lib.text(self._e.name),
                      doc="the event's name ('impact', 'turbulence', 'end')")
Event.formulation = property(lambda self: _lib.text(self._e.formulation),
                             doc="the formulation instance flying")
Event.has_aero = property(lambda self: bool(self._e.env.has_aero),
                          doc="whether the aero loads could be evaluated")
assert set(_SCALARS) | set(_VECTORS) | {"name", "formulation", "has_aero"} \
    == set(Event.UNITS)



@dataclass(frozen=True)
class Cost:
    """What a flight cost: exact counts, and the times of the flying
    thread (s)."""
    rhs_evaluations: int
    steps: int
    rejected_steps: int
    rereferences: int
    switches: int
    wall_time: float
    cpu_time: float


_STATUS = {k: _lib.text(_lib.nutate_status_name(k)) for k in (
    _lib.NUTATE_COMPLETED, _lib.NUTATE_UNSTABLE, _lib.NUTATE_FAILED,
    _lib.NUTATE_INTERRUPTED)}


class Flight:
    """The result of one flight (nutate.run, Model.fly).

    status       "completed", "unstable", "failed" or "interrupted"
    message      why it did not complete ("" when it did), as the nutate
                 program prints it
    output_error why the files of output= could not be finished, or None
    completed    status == "completed"
    impacted     whether it reached [simulation] stop_altitude
    impact       the Event there (None without: a flight to end_time, or
                 one that stopped)
    final        the last accepted state (None when nothing was flown)
    events       every located event but the impact, in order (Events)
    cost         a Cost: evaluations, steps, rejected steps, re-references,
                 formulation switches, wall and CPU time
    trajectory   the rows of trajectory.csv as a numpy structured array:
                 the same columns (fields), in the same units ([output]
                 units of the config); formulation is a float64, the
                 index into formulations, and event a float64, 1 on an
                 event's row and 0 elsewhere (the columns
                 formulation_name and event_name are str).
                 None when the flight was flown without one.
    columns      name -> Column(name, unit, header, format, doc) of the
                 trajectory, in order; units: name -> unit
    records      the rows' whole records in SI (nutate_event as a numpy
                 structured array: t, state, env, downrange, ...), or None
    formulations the model's [formulation.NAME] names, in order
    """

    def __init__(self, raw, records, info):
        """raw: a copy of the nutate_flight, the Flight's own (its events
        pointer is not used: events are the copies of the flight's
        events); records: the rows' nutate_event records (a numpy array of
        EVENT_DTYPE) or None; info: the model's (config, imperial,
        amplitudes, inertia, formulations)."""
        raw, events = raw
        self._raw = raw
        self._events = events
        self.status = _STATUS[raw.status]
        self.message = raw.message.decode("utf-8", "replace")
        self.completed = raw.status == _lib.NUTATE_COMPLETED
        self.impacted = bool(raw.impacted)
        self.has_final = bool(raw.has_final)
        self._impact = self._final = self._event_objects = self._cost = None
        self.output_error = None
        self._info = info
        self.records = records
        self._trajectory = None

    @property
    def config(self):
        return self._info["config"]

    @property
    def formulations(self):
        return list(self._info["formulations"])

    @property
    def cost(self):
        if self._cost is None:
            r = self._raw
            self._cost = Cost(int(r.rhs_evaluations), int(r.steps),
                              int(r.rejected_steps), int(r.rereferences),
                              int(r.switches), r.wall_time, r.cpu_time)
        return self._cost

    @property
    def impact(self):
        if self.impacted and self._impact is None:
            self._impact = Event(self._raw.impact)
        return self._impact

    @property
    def final(self):
        if self.has_final and self._final is None:
            self._final = Event(self._raw.final)
        return self._final

    @property
    def events(self):
        if self._event_objects is None:
            self._event_objects = [Event(e) for e in self._events]
        return list(self._event_objects)

    @property
    def columns(self):
        return _trajectory.columns(self._info["imperial"],
                                   names=self._info["columns"],
                                   formulations=self._info["formulations"])

    @property
    def units(self):
        return {n: c.unit for n, c in self.columns.items()}

    @property
    def trajectory(self):
        if self.records is None:
            return None
        if self._trajectory is None:
            i = self._info
            self._trajectory = _trajectory.trajectory(
                self.records, i["imperial"], i["amplitudes"], i.get("inertia"),
                i["columns"], i.get("reentry_values"), i["formulations"])
        return self._trajectory

    @property
    def trajectory_si(self):
        """The same rows in the library's columns (nutate_columns()): SI
        with angles in rad, formulation as an index into formulations,
        event 1.0 on an event's row.  columns_si() names their units."""
        if self.records is None:
            return None
        return _trajectory.trajectory_si(self.records, self.formulations)

    @staticmethod
    def columns_si():
        """name -> Column of trajectory_si, in order."""
        return _trajectory.columns_si()

    def event(self, name):
        """The first event called name ("turbulence", "end"), or None."""
        for e in self.events:
            if e.name == name:
                return e
        return None

    def trajectory_csv(self):
        """The trajectory as the text of trajectory.csv, formatted as the
        library writes it (header and rows)."""
        if self.records is None:
            raise ValueError("this flight was flown without a trajectory")
        return _trajectory.format_csv(self.trajectory, self.columns)

    def plot(self, path=None, show=None, title=None):
        """A quick look with matplotlib (when it is installed): altitude,
        speed, Mach, dynamic pressure, angle of attack and body rates
        against time.  Saves the figure to path when given; returns the
        matplotlib Figure."""
        from ._plot import plot_flight
        return plot_flight(self, path=path, show=show, title=title)

    def __repr__(self):
        where = ""
        if self.impact is not None:
            where = ", impact at t = %.6f s" % self.impact.time
        rows = "" if self.records is None else ", %d rows" % len(self.records)
        return "Flight(%s%s%s, %d evaluations)" % (
            self.status, where, rows, self.cost.rhs_evaluations)

