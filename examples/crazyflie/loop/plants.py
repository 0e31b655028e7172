"""The vehicles the firmware flies in the loop: quadsmc's plant and RotorPy's, behind one interface.

A plant takes the four motor thrusts in the firmware's motor order (M1 front right, M2 back
right, M3 back left, M4 front left; stabilizer_types.h's ``motors_thrust_pwm_t``) and answers
what the firmware's estimator would: position and velocity in the world frame (z up), the
attitude quaternion from body (x forward, y left, z up) to world, and the body rates.
"""

import math

import numpy as np

# The firmware's motors seen from above: M1 (+x, -y), M2 (-x, -y), M3 (-x, +y), M4 (+x, +y), and
# the sign of each motor's reaction torque about body z, read off power_distribution_quadrotor.c's
# force-torque mixer (yaw column -, +, -, +): M1 and M3 turn counter-clockwise.
FIRMWARE_MOTOR_QUADRANTS = ((1, -1), (-1, -1), (-1, 1), (1, 1))
FIRMWARE_REACTION_TORQUE_SIGNS = (-1, 1, -1, 1)


def quaternion_xyzw_from_zyx(yaw, pitch, roll):
    """Body-to-world quaternion [x, y, z, w] of the Z-Y-X Euler angles (rad)."""
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def zyx_from_quaternion_xyzw(q):
    """(yaw, pitch, roll) in rad of a body-to-world quaternion [x, y, z, w]."""
    x, y, z, w = q
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return yaw, pitch, roll


class Observation:
    """What the estimator reports: SI units, world z up, body FLU."""

    __slots__ = ("position", "velocity", "quaternion_xyzw", "body_rate", "yaw", "pitch", "roll")


class QuadsmcPlant:
    """quadsmc's rigid-body plant with its Crazyflie preset: first-order rotors, rotor drag and
    inflow, in a steady wind. The preset numbers its rotors as the firmware does (the X layout:
    1 FR, 2 BR, 3 BL, 4 FL, M1 counter-clockwise), so the thrusts go in unchanged."""

    name = "quadsmc"

    def __init__(self, wind_velocity):
        import quadsmc
        self.vehicle = quadsmc.Vehicle.preset("crazyflie")
        self.plant = quadsmc.Plant(self.vehicle, wind_velocity=list(wind_velocity))
        self.mass = self.vehicle.mass
        self.thrust_coeff = self.vehicle.rotor.thrust_coeff
        self.speed_limits = (self.vehicle.rotor.speed_min, self.vehicle.rotor.speed_max)
        self.state = None

    def reset(self, position):
        self.state = self.plant.hover_state(list(position), 0.0)

    def step(self, motor_thrust_N, dt):
        speed = np.sqrt(np.maximum(np.asarray(motor_thrust_N), 0.0) / self.thrust_coeff)
        self.state = self.plant.step(self.state, rotor_speed=np.clip(speed, *self.speed_limits), dt=dt)

    def observe(self):
        s = self.state
        yaw, yaw_d, pitch, pitch_d, roll, roll_d = s[6:12]
        o = Observation()
        o.position = (s[0], s[2], s[4])
        o.velocity = (s[1], s[3], s[5])
        o.yaw, o.pitch, o.roll = yaw, pitch, roll
        o.quaternion_xyzw = quaternion_xyzw_from_zyx(yaw, pitch, roll)
        # Body rates from the Z-Y-X angle rates (docs/frames.md).
        o.body_rate = (roll_d - yaw_d * math.sin(pitch),
                       pitch_d * math.cos(roll) + yaw_d * math.cos(pitch) * math.sin(roll),
                       -pitch_d * math.sin(roll) + yaw_d * math.cos(pitch) * math.cos(roll))
        return o


class RotorPyPlant:
    """RotorPy's Multirotor with its Crazyflie parameters (aerodynamics on) in a steady wind,
    commanded in motor thrusts. Its rotors are numbered differently: each firmware motor goes to
    the RotorPy rotor in the same quadrant, whose torque direction is checked to match."""

    name = "RotorPy"

    def __init__(self, wind_velocity):
        from rotorpy.vehicles.crazyflie_params import quad_params
        from rotorpy.vehicles.multirotor import Multirotor
        self.params = quad_params
        self.mass = quad_params["mass"]
        self.wind = np.asarray(wind_velocity, dtype=float)
        self.order = self.motor_order(quad_params)
        self.vehicle = Multirotor(quad_params, control_abstraction="cmd_motor_thrusts", aero=True)
        self.state = None

    @staticmethod
    def motor_order(quad_params):
        """RotorPy's rotor index of each firmware motor, by quadrant; ValueError when a spin differs."""
        positions = [np.asarray(p) for p in quad_params["rotor_pos"].values()]
        order = []
        for (sx, sy), torque in zip(FIRMWARE_MOTOR_QUADRANTS, FIRMWARE_REACTION_TORQUE_SIGNS):
            index = [i for i, p in enumerate(positions) if np.sign(p[0]) == sx and np.sign(p[1]) == sy]
            if len(index) != 1 or int(quad_params["rotor_directions"][index[0]]) != torque:
                raise ValueError("RotorPy's rotors do not match the firmware's motors in position and spin")
            order.append(index[0])
        return order

    def reset(self, position):
        hover = math.sqrt(self.mass * 9.81 / 4 / self.params["k_eta"])
        self.state = {"x": np.array(position, dtype=float), "v": np.zeros(3), "q": np.array([0.0, 0.0, 0.0, 1.0]),
                      "w": np.zeros(3), "wind": self.wind.copy(), "rotor_speeds": np.full(4, hover)}

    def step(self, motor_thrust_N, dt):
        thrust = np.zeros(4)
        thrust[self.order] = np.maximum(np.asarray(motor_thrust_N), 0.0)
        self.state["wind"] = self.wind.copy()
        self.state = self.vehicle.step(self.state, {"cmd_motor_thrusts": thrust}, dt)

    def observe(self):
        s = self.state
        o = Observation()
        o.position = tuple(s["x"])
        o.velocity = tuple(s["v"])
        o.quaternion_xyzw = tuple(s["q"])
        o.body_rate = tuple(s["w"])
        o.yaw, o.pitch, o.roll = zyx_from_quaternion_xyzw(s["q"])
        return o


def available_plants():
    """The plant classes this Python has: quadsmc's always, RotorPy's when it is installed."""
    plants = [QuadsmcPlant]
    try:
        import rotorpy.vehicles.multirotor  # noqa: F401
        plants.append(RotorPyPlant)
    except ImportError:
        pass
    return plants
