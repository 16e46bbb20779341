"""nutate from Python: fly, sweep and analyse 6-DOF re-entry trajectories
in process, on the library libnutate (docs/python.md).

    import nutate

    flight = nutate.run("configs/thesis/steep-low.ini",
                        {"policy.step": "1/32 s"})
    flight.impact.time, flight.impact.position     # SI: s, m
    flight.trajectory["altitude"]                  # as trajectory.csv: ft

    model = nutate.Model("configs/thesis/steep-low.ini")
    for fpa in (-75, -74, -73):
        f = model.fly({"initial.flight_path_angle": "%g deg" % fpa})

    nutate.plugins(), nutate.describe("thesis-cone")

    campaign = nutate.mc("configs/mc/steep-low.ini", runs=50)
    campaign.downrange, campaign.statistics["cep50_mean"]   # ft

Errors are nutate.ConfigError (a config, override or change at fault,
with its file, line, section and key) and nutate.SimulationError (a
flight that did not complete).

The package needs numpy, and matplotlib only for Flight.plot().  It loads
libnutate from $NUTATE_LIBRARY, else from the build tree or installation
meson configured it for, else through the dynamic loader; plugins come
from $NUTATE_PLUGIN_PATH and then that build tree or installation.
"""

from . import _lib
from ._context import (Context, Param, PluginInfo, SectionInfo,
                       default_context, describe, plugin_file, plugins)
from ._errors import ConfigError, NutateError, SimulationError
from ._flight import Cost, Event, Flight
from ._mc import Campaign, Quantity, mc
from ._model import Model, run
from ._trajectory import Column, columns, columns_si
from ._units import dimension, quantity, si_unit, unit_factor

__all__ = [
    "run", "Model", "mc", "Campaign", "Quantity", "Flight", "Event", "Cost", "Column", "plugins",
    "plugin_file", "describe", "Context", "Param", "PluginInfo", "SectionInfo",
    "default_context", "NutateError", "ConfigError", "SimulationError",
    "columns", "columns_si", "unit_factor", "quantity", "dimension",
    "si_unit",
    "library_version", "library_path", "__version__",
]

__version__ = _lib.text(_lib.nutate_version())


def library_version():
    """The version of the libnutate loaded ("0.1.0")."""
    return _lib.text(_lib.nutate_version())


def library_path():
    """The file libnutate was loaded from (as given to the loader)."""
    return _lib.lib._name
