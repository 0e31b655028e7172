"""quadsmc's controller with RotorPy's controller interface, built from RotorPy's vehicle dictionary.

:class:`SMCControl` drops into ``rotorpy.environments.Environment`` in place of ``SE3Control``
(and :class:`GeometricControl` and :class:`PidControl`, quadsmc's baselines, the same way)::

    from rotorpy.vehicles.crazyflie_params import quad_params
    from quadsmc.rotorpy import SMCControl
    controller = SMCControl(quad_params, control_rate=100)

The vehicle is read from the dictionary (``mass``, ``Ixx``.., ``rotor_pos``, ``rotor_directions``,
``k_eta``, ``k_m``, ``k_d``, ``k_z``, ``tau_m``, ``rotor_speed_min``/``max``): the rotors become a
custom airframe in RotorPy's own order, so ``cmd_motor_speeds`` is in that order. RotorPy's
world is z up and its body x forward, z up (quadsmc's ENU/FLU); its quaternions are
``[x, y, z, w]``. The time step is taken from RotorPy's clock (``t`` of successive updates). This
module imports nothing of RotorPy's: any dictionary of that form will do.
"""

import math
import warnings

import numpy as np

from . import (Budget, Controller, GeometricController, PidController, Setpoint, SlidingAlgorithm, design_config,
               design_geometric, design_pid)
from ._core import Airframe, AirframeLayout, Rotor, RotorModel, Vehicle

__all__ = ["GeometricControl", "PidControl", "SMCControl", "vehicle_from_rotorpy"]


def vehicle_from_rotorpy(quad_params):
    """A :class:`quadsmc.Vehicle` from a RotorPy parameter dictionary, rotors in its order.

    RotorPy's ``rotor_directions`` give the sign of each rotor's reaction torque about the body z
    axis (+1: counter-clockwise torque, so a clockwise rotor); quadsmc's spin is the rotor's own
    sense (+1 counter-clockwise seen from above), so ``spin = -rotor_directions``. RotorPy's
    quadratic parasitic drag (``c_D*``) has no place in quadsmc's linear body drag: the designed
    controller feeds forward the rotor drag and learns the rest.
    """
    p = quad_params
    missing = [k for k in ("mass", "Ixx", "Iyy", "Izz", "rotor_pos", "rotor_directions", "k_eta", "k_m",
                           "tau_m", "rotor_speed_max") if k not in p]
    if missing:
        raise ValueError("quad_params: missing " + ", ".join(missing) + " (RotorPy's vehicle dictionary)")
    if int(p.get("num_rotors", 4)) != 4 or len(p["rotor_pos"]) != 4:
        raise ValueError("quad_params: quadsmc controls quadrotors: num_rotors and rotor_pos must give 4 rotors")
    for key in ("Ixy", "Ixz", "Iyz"):
        if float(p.get(key, 0.0)) != 0.0:
            warnings.warn(f"quad_params: {key} = {p[key]} is not modelled (principal axes assumed)", UserWarning,
                          stacklevel=3)
    positions = [np.asarray(p["rotor_pos"][key], dtype=float).reshape(3) for key in p["rotor_pos"]]
    directions = np.asarray(p["rotor_directions"], dtype=float).reshape(4)
    heights = {float(r[2]) for r in positions}
    if len(heights) != 1:
        raise ValueError("quad_params: rotor_pos must put the four hubs at one height above the centre of mass")

    rotor = Rotor()
    rotor.model = RotorModel.first_order
    rotor.thrust_coeff = float(p["k_eta"])
    rotor.drag_coeff = float(p["k_m"])
    rotor.rotor_inertia = 0.0
    rotor.time_constant = float(p["tau_m"])
    rotor.speed_min = float(p.get("rotor_speed_min", 0.0))
    rotor.speed_max = float(p["rotor_speed_max"])
    rotor.thrust_curve = 1.0
    rotor.rotor_drag_coeff = float(p.get("k_d", 0.0))
    rotor.inflow_coeff = float(p.get("k_z", 0.0))

    frame = Airframe()
    frame.layout = AirframeLayout.custom
    frame.rotor_x = [r[0] for r in positions]
    frame.rotor_y = [r[1] for r in positions]
    frame.spin = -directions
    frame.rotor_height = heights.pop()

    vehicle = Vehicle.preset("crazyflie")  # every field is set below
    vehicle.mass = float(p["mass"])
    vehicle.gravity = 9.81  # RotorPy's
    vehicle.inertia = [float(p["Ixx"]), float(p["Iyy"]), float(p["Izz"])]
    vehicle.rotational_friction = [0.0, 0.0, 0.0]
    vehicle.translational_drag = [0.0, 0.0, 0.0]
    vehicle.arm_length = float(np.mean([math.hypot(r[0], r[1]) for r in positions]))
    vehicle.rotor = rotor
    vehicle.airframe = frame
    vehicle.validate()
    return vehicle


def _attitude_xyzw(accel, yaw):
    """[x, y, z, w] of the attitude whose thrust axis is along ``accel`` (the commanded mass-normalised
    thrust, world frame) with its x axis heading ``yaw``: what RotorPy's attitude loop tracks."""
    b3 = accel / np.linalg.norm(accel)
    b2 = np.cross(b3, [math.cos(yaw), math.sin(yaw), 0.0])
    b2 /= np.linalg.norm(b2)
    r = np.column_stack([np.cross(b2, b3), b2, b3])
    w = math.sqrt(max(0.0, 1.0 + r[0, 0] + r[1, 1] + r[2, 2])) / 2
    if w > 0.1:
        return np.array([(r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w), w])
    i = int(np.argmax(np.diag(r)))  # Shepperd: from the largest diagonal entry
    j, k = (i + 1) % 3, (i + 2) % 3
    q = np.zeros(4)
    q[i] = math.sqrt(max(0.0, 1.0 + r[i, i] - r[j, j] - r[k, k])) / 2
    q[j] = (r[j, i] + r[i, j]) / (4 * q[i])
    q[k] = (r[k, i] + r[i, k]) / (4 * q[i])
    q[3] = (r[k, j] - r[j, k]) / (4 * q[i])
    return q


class _RotorPyAdapter:
    """What both adapters share: RotorPy's clock, state and flat outputs in, its control dictionary out."""

    def _setup(self, quad_params, control_rate):
        if not (float(control_rate) > 0):
            raise ValueError(f"control_rate must be > 0 Hz, got {control_rate}")
        self.control_rate = float(control_rate)
        self.vehicle = vehicle_from_rotorpy(quad_params)
        self._inertia = np.array(self.vehicle.inertia)
        self._kf = self.vehicle.rotor.thrust_coeff
        self._k_w = float(quad_params.get("k_w", 1.0))  # RotorPy's body-rate gain of cmd_ctbr
        self._k_v = float(quad_params.get("k_v", 1.0))  # its velocity gain of cmd_vel
        self._last_t = None
        self.last_output = None

    def reset(self):
        """Forgets the controller's filters and integrals, and the clock."""
        self.controller.reset()
        self._last_t = None

    def update(self, t, state, flat_output):
        """One control tick: RotorPy's ``state`` (x, v, q [x, y, z, w], w) and ``flat_output``.

        Returns RotorPy's control dictionary: ``cmd_motor_speeds`` (rad/s, RotorPy's rotor order),
        ``cmd_motor_thrusts`` (N), ``cmd_thrust`` (N), ``cmd_moment`` (N m, body), ``cmd_q``
        (the attitude that points the thrust along ``cmd_acc`` at the setpoint's yaw, [x, y, z, w]), ``cmd_w`` (body rates that make RotorPy's rate loop give
        ``cmd_moment``), ``cmd_v`` (velocity that makes its velocity loop give ``cmd_acc``) and
        ``cmd_acc`` (mass-normalised thrust vector, world frame).
        """
        t = float(t)
        if self._last_t is None or not (t > self._last_t):
            if self._last_t is not None:  # RotorPy's clock went back: a new run
                self.controller.reset()
            dt = 1.0 / self.control_rate
        else:
            dt = t - self._last_t
        self._last_t = t
        q = state["q"]
        setpoint = Setpoint(position=flat_output["x"], velocity=flat_output.get("x_dot", (0.0, 0.0, 0.0)),
                            acceleration=flat_output.get("x_ddot", (0.0, 0.0, 0.0)),
                            yaw=float(flat_output.get("yaw", 0.0)), yaw_rate=float(flat_output.get("yaw_dot", 0.0)),
                            yaw_accel=float(flat_output.get("yaw_ddot", 0.0)))
        out = self.controller.update(state["x"], state["v"], (q[3], q[0], q[1], q[2]), state["w"], setpoint, dt)
        self.last_output = out
        speeds = out.rotor_speed
        w = np.asarray(state["w"], dtype=float)
        moment = out.torque
        # the rates RotorPy's cmd_ctbr loop, I k_w (cmd_w - w), turns into this moment
        angular_accel = moment / self._inertia
        accel = out.accel_command
        return {
            "cmd_motor_speeds": speeds,
            "cmd_motor_thrusts": self._kf * speeds * speeds,
            "cmd_thrust": out.thrust,
            "cmd_moment": moment,
            "cmd_q": _attitude_xyzw(accel, setpoint.yaw),
            "cmd_w": w + angular_accel / self._k_w,
            "cmd_v": np.asarray(state["v"], dtype=float) + (accel - np.array([0.0, 0.0, 9.81])) / self._k_v,
            "cmd_acc": accel,
        }


class SMCControl(_RotorPyAdapter):
    """quadsmc's designed sliding-mode controller behind RotorPy's controller interface.

    Parameters
    ----------
    quad_params : dict
        RotorPy's vehicle dictionary (``crazyflie_params.quad_params``, ``hummingbird_params``...).
    control_rate : float
        The rate RotorPy calls :meth:`update` at (its ``sim_rate``), Hz: the gains are designed for it.
    budget : quadsmc.Budget, optional
        Model errors and wind the gains must tolerate (quadsmc's defaults otherwise).
    precision : "double" or "float"
        The controller's scalar; "float" computes as a flight controller's firmware does.
    algorithm : quadsmc.SlidingAlgorithm
        The law the gains are designed for: ``first_order`` (eq. (25), the default) or
        ``super_twisting``.
    """

    def __init__(self, quad_params, control_rate=100.0, budget=None, precision="double",
                 algorithm=SlidingAlgorithm.first_order):
        self._setup(quad_params, control_rate)
        self.config = design_config(self.vehicle, self.control_rate, budget if budget is not None else Budget(),
                                    algorithm=algorithm)
        self.controller = Controller(self.vehicle, self.config, frame="enu_flu", precision=precision)


class GeometricControl(_RotorPyAdapter):
    """quadsmc's geometric baseline (Lee et al. 2010) behind RotorPy's controller interface.

    Parameters
    ----------
    quad_params : dict
        RotorPy's vehicle dictionary.
    control_rate : float
        The rate RotorPy calls :meth:`update` at, Hz: the designed gains are for it.
    config : quadsmc.GeometricConfig, optional
        Gains and limits; by default ``design_geometric`` of the vehicle at ``control_rate`` with
        ``budget``, the poles quadsmc's sliding-mode design places.
    budget : quadsmc.Budget, optional
        For the designed gains (quadsmc's defaults otherwise).
    precision : "double" or "float"
        The controller's scalar.
    """

    def __init__(self, quad_params, control_rate=100.0, config=None, budget=None, precision="double"):
        self._setup(quad_params, control_rate)
        if config is None:
            config = design_geometric(self.vehicle, self.control_rate, budget if budget is not None else Budget())
        self.config = config
        self.controller = GeometricController(self.vehicle, self.config, frame="enu_flu", precision=precision)


class PidControl(_RotorPyAdapter):
    """quadsmc's cascaded PID (crazyflie-firmware's controller_pid structure) behind RotorPy's
    controller interface; ``config`` a :class:`quadsmc.PidConfig`, by default ``design_pid`` of the
    vehicle at ``control_rate`` with ``budget``."""

    def __init__(self, quad_params, control_rate=100.0, config=None, budget=None, precision="double"):
        self._setup(quad_params, control_rate)
        if config is None:
            config = design_pid(self.vehicle, self.control_rate, budget if budget is not None else Budget())
        self.config = config
        self.controller = PidController(self.vehicle, self.config, frame="enu_flu", precision=precision)
