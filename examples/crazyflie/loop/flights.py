"""Flights through the firmware's own code: one stabilizer tick is what stabilizer.c does.

At the firmware's main-loop rate (1 kHz, RATE_MAIN_LOOP) each tick fills ``state_t`` and
``sensorData_t`` from the plant, calls the controller with the tick count (each controller runs
itself at its own rate with RATE_DO_EXECUTE and holds its output between), then
``powerDistribution`` and ``powerDistributionCap``. Battery compensation is taken as exact: each
motor makes the share of THRUST_MAX (``powerDistributionGetMaxThrust() / 4``) its capped ratio
asks for, and the plant flies those thrusts for the tick.
"""

import math

import numpy as np

MAIN_LOOP_RATE_HZ = 1000
GRAVITY = 9.81


class Scenario:
    """A flight: where it starts, the wind, the setpoint at each time, how long, what is measured."""

    def __init__(self, name, duration_s, start, setpoint, wind=(0.0, 0.0, 0.0), settle_s=2.0):
        self.name, self.duration_s, self.start, self.setpoint = name, duration_s, start, setpoint
        self.wind, self.settle_s = wind, settle_s


def hover_setpoint(point):
    return lambda t: (point, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))


def circle_setpoint(radius, rate, center):
    """The circle around ``center`` from (radius, 0) counter-clockwise: position, velocity, acceleration."""
    def at(t):
        c, s = math.cos(rate * t), math.sin(rate * t)
        return ((center[0] + radius * c, center[1] + radius * s, center[2]),
                (-radius * rate * s, radius * rate * c, 0.0),
                (-radius * rate * rate * c, -radius * rate * rate * s, 0.0))
    return at


def scenarios():
    """Hover, hover in a 2 m/s wind, RotorPy's 1 m circle at 0.2 Hz, and a 1 m step in x."""
    home = (0.0, 0.0, 1.0)
    rate = 2 * math.pi * 0.2
    return [
        Scenario("hover", 10.0, home, hover_setpoint(home)),
        Scenario("wind", 10.0, home, hover_setpoint(home), wind=(2.0, 0.0, 0.0)),
        Scenario("circle", 20.0, (1.0, 0.0, 1.0), circle_setpoint(1.0, rate, home), settle_s=5.0),
        Scenario("step", 10.0, home, hover_setpoint((1.0, 0.0, 1.0))),
    ]


class Controllers:
    """The firmware's controllers by name, each behind ``(reset(mass_kg), step(control, setpoint,
    sensors, state, tick))``, each told the plant's mass: Lee and Mellinger in their ``mass`` field,
    the app through its ``ctrlSmc.mass`` parameter and ``apply``, flown from the first tick. The app
    flies twice: its default first-order law ("quadsmc") and super-twisting ("quadsmc STA",
    ``ctrlSmc.law = 1`` with ``ki_*`` 0 in the same apply)."""

    def __init__(self, cf):
        self.cf = cf

    def names(self):
        return ["quadsmc", "quadsmc STA", "Lee", "Mellinger"]

    def make(self, name, mass_kg):
        cf = self.cf
        if name in ("quadsmc", "quadsmc STA"):
            cf.controllerOutOfTreeInit()
            if not cf.controllerOutOfTreeTest():
                raise RuntimeError("controllerOutOfTreeTest failed: the app refused its preset")
            if name == "quadsmc STA":
                cf.quadsmcSetLawParameter(1)
            cf.quadsmcSetMassParameter(mass_kg)
            return cf.controllerOutOfTree
        if name == "Lee":
            self_ = cf.controllerLee_t()
            cf.controllerLeeInit(self_)
            self_.mass = mass_kg
            return lambda *args: cf.controllerLee(self_, *args)
        if name == "Mellinger":
            self_ = cf.controllerMellinger_t()
            cf.controllerMellingerInit(self_)
            self_.mass = mass_kg
            return lambda *args: cf.controllerMellinger(self_, *args)
        raise ValueError(f"unknown controller {name}")


def fill_state(cf_state, sensors, o):
    """The estimator's outputs in the firmware's units: legacy attitude in degrees with pitch
    inverted (stabilizer_types.h), gyro in deg/s, acceleration in g."""
    cf_state.position.x, cf_state.position.y, cf_state.position.z = o.position
    cf_state.velocity.x, cf_state.velocity.y, cf_state.velocity.z = o.velocity
    q = cf_state.attitudeQuaternion
    q.x, q.y, q.z, q.w = o.quaternion_xyzw
    cf_state.attitude.roll = math.degrees(o.roll)
    cf_state.attitude.pitch = -math.degrees(o.pitch)
    cf_state.attitude.yaw = math.degrees(o.yaw)
    sensors.gyro.x, sensors.gyro.y, sensors.gyro.z = (math.degrees(w) for w in o.body_rate)
    sensors.acc.z = 1.0


def fill_setpoint(cf, setpoint, position, velocity, acceleration):
    """A full-state setpoint as the commander sends it: position with velocity and acceleration
    feed-forward (modeAbs on x, y, z), yaw 0 (modeAbs)."""
    setpoint.mode.x = setpoint.mode.y = setpoint.mode.z = cf.modeAbs
    setpoint.mode.yaw = cf.modeAbs
    setpoint.mode.roll = setpoint.mode.pitch = setpoint.mode.quat = cf.modeDisable
    setpoint.position.x, setpoint.position.y, setpoint.position.z = position
    setpoint.velocity.x, setpoint.velocity.y, setpoint.velocity.z = velocity
    setpoint.acceleration.x, setpoint.acceleration.y, setpoint.acceleration.z = acceleration
    setpoint.attitude.yaw = 0.0
    setpoint.attitudeRate.yaw = 0.0


def fly(cf, controller_step, plant, scenario):
    """One flight; returns (times s, positions m, setpoint positions m), one row per tick."""
    dt = 1.0 / MAIN_LOOP_RATE_HZ
    max_motor_thrust_N = cf.powerDistributionGetMaxThrust() / 4
    control, setpoint = cf.control_t(), cf.setpoint_t()
    sensors, cf_state = cf.sensorData_t(), cf.state_t()
    uncapped, pwm = cf.motors_thrust_uncapped_t(), cf.motors_thrust_pwm_t()
    plant.reset(scenario.start)
    ticks = int(round(scenario.duration_s * MAIN_LOOP_RATE_HZ))
    times, positions, references = np.zeros(ticks), np.zeros((ticks, 3)), np.zeros((ticks, 3))
    for tick in range(ticks):
        t = tick * dt
        reference = scenario.setpoint(t)
        o = plant.observe()
        times[tick], positions[tick], references[tick] = t, o.position, reference[0]
        if not all(math.isfinite(v) for v in o.position) or abs(o.position[2]) > 100:
            return times[:tick + 1], positions[:tick + 1], references[:tick + 1]
        fill_state(cf_state, sensors, o)
        fill_setpoint(cf, setpoint, *reference)
        controller_step(control, setpoint, sensors, cf_state, tick)
        cf.powerDistribution(control, uncapped)
        cf.powerDistributionCap(uncapped, pwm)
        thrust = [pwm.motors.m1, pwm.motors.m2, pwm.motors.m3, pwm.motors.m4]
        plant.step([p / 65535.0 * max_motor_thrust_N for p in thrust], dt)
    return times, positions, references


def measure(scenario, times, positions, references):
    """The scenario's figures: RMS error after settle_s (mm) for hover, wind and circle; for the
    step, its overshoot (mm) and when it was last outside 5 cm of the target (s)."""
    if len(times) < int(round(scenario.duration_s * MAIN_LOOP_RATE_HZ)):
        return {"diverged": True}
    error = np.linalg.norm(positions - references, axis=1)
    if scenario.name == "step":
        overshoot = max(0.0, float(np.max(positions[:, 0]) - references[-1, 0]))
        outside = np.nonzero(error > 0.05)[0]
        return {"overshoot_mm": 1000 * overshoot, "settle_s": float(times[outside[-1]]) if len(outside) else 0.0}
    settled = times >= scenario.settle_s
    figures = {"rms_mm": 1000 * float(np.sqrt(np.mean(error[settled] ** 2)))}
    if scenario.name == "wind":
        figures["max_mm"] = 1000 * float(np.max(error))
    return figures
