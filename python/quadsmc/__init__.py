"""quadsmc: sliding-mode control of quadrotors.

The controller, in float or double, fed a flight stack's estimator state (ENU/FLU or NED/FRD,
quaternion ``[w, x, y, z]``); vehicles and their presets; gains designed from the vehicle;
quadsmc's plants with RK4; and ``quad_sim``'s flights, batches and campaigns as numpy arrays
(:mod:`quadsmc.sim`). :mod:`quadsmc.rotorpy` drops the controller into RotorPy.

>>> import quadsmc
>>> vehicle = quadsmc.Vehicle.preset("crazyflie")
>>> controller = quadsmc.Controller(vehicle, quadsmc.design_config(vehicle, control_rate=100))
>>> out = controller.update([0, 0, 1], [0, 0, 0], [1, 0, 0, 0], [0, 0, 0],
...                         quadsmc.Setpoint(position=[0, 0, 1]), dt=0.01)
"""

import enum as _enum

from . import _core
from ._core import (  # noqa: F401
    AirframeLayout,
    Airframe,
    AttitudeExtraction,
    Budget,
    Config,
    Controller,
    DesiredAngleDerivatives,
    Gains,
    GeometricConfig,
    GeometricController,
    GeometricGains,
    Limits,
    Output,
    PidConfig,
    PidController,
    PidGains,
    Plant,
    PlantModel,
    ReferenceModel,
    Rotor,
    RotorModel,
    Setpoint,
    SlidingAlgorithm,
    SwitchingFunction,
    Vehicle,
    check_design,
    design_config,
    design_geometric,
    design_pid,
)

__version__ = _core.__version__

#: The controller's status bits (include/quadsmc/control/status.hpp), as named flags.
Status = _enum.IntFlag("Status", dict(_core.STATUS_BITS))
Status.__doc__ = "Which guard or limit acted in one update; Status(0) means the laws ran as written."
Status.FALLBACK = Status(_core.STATUS_FALLBACK_MASK)

#: The quaternion conversion's bits.
ConversionStatus = _enum.IntFlag("ConversionStatus", dict(_core.CONVERSION_BITS))
ConversionStatus.__doc__ = "What the conversion of the estimator's quaternion met."


def _status(self):
    """The status bits as :class:`Status` flags."""
    return Status(self.status_bits)


def _conversion_status(self):
    """The quaternion conversion's bits as :class:`ConversionStatus` flags."""
    return ConversionStatus(self.conversion_status_bits)


Output.status = property(_status)
Output.conversion_status = property(_conversion_status)

__all__ = [
    "AirframeLayout", "Airframe", "AttitudeExtraction", "Budget", "Config", "ConversionStatus", "Controller",
    "DesiredAngleDerivatives", "Gains", "GeometricConfig", "GeometricController", "GeometricGains", "Limits", "Output", "PidConfig", "PidController", "PidGains", "Plant", "PlantModel", "ReferenceModel", "Rotor",
    "RotorModel", "Setpoint", "SlidingAlgorithm", "Status", "SwitchingFunction", "Vehicle", "check_design",
    "design_config", "design_geometric", "design_pid",
]
