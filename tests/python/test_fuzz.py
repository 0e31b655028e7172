"""Random values for every setter, plant and simulator entry point: each call succeeds with finite
results or raises TypeError or ValueError; the process never crashes."""
import math

import numpy as np
import pytest

import quadsmc
import quadsmc.sim

RNG = np.random.default_rng(2026)
SPECIALS = [math.nan, math.inf, -math.inf, -1.0, 0.0, 1e300, 1e-300, 3]


def random_value(length):
    kind = RNG.integers(0, 6)
    if kind == 0:
        return float(RNG.choice(SPECIALS))
    if kind == 1:
        return list(RNG.normal(0, 1, length))
    if kind == 2:
        return list(RNG.normal(0, 1, int(RNG.integers(0, 7))))
    if kind == 3:
        return "x"
    if kind == 4:
        return None
    return [float(RNG.choice(SPECIALS)) for _ in range(length)]


def vector_length(obj, name):
    value = getattr(obj, name)
    return len(value) if hasattr(value, "__len__") else 0


def test_vehicle_and_config_setters_then_controller_and_plant():
    outcomes = {"built": 0, "refused": 0}
    for _ in range(600):
        v = quadsmc.Vehicle.preset(str(RNG.choice(["crazyflie", "hummingbird", "paper"])))
        c = quadsmc.design_config(v, 200.0)
        targets = [(v, n) for n in ("mass", "arm_length", "gravity", "inertia", "rotational_friction",
                                    "translational_drag")]
        targets += [(v.rotor, n) for n in ("thrust_coeff", "drag_coeff", "time_constant", "speed_max",
                                           "rotor_drag_coeff")]
        targets += [(c.gains, n) for n in ("lambda_", "k", "boundary_layer", "integral_gain",
                                           "command_filter_frequency")]
        targets += [(c.limits, n) for n in ("max_tilt", "max_dt", "max_tracking_error")]
        rotor, gains, limits = v.rotor, c.gains, c.limits
        for _ in range(int(RNG.integers(1, 4))):
            obj, name = targets[int(RNG.integers(0, len(targets)))]
            try:
                setattr(obj, name, random_value(vector_length(obj, name)))
            except (TypeError, ValueError):
                pass
        v.rotor, c.gains, c.limits = rotor, gains, limits
        try:
            controller = quadsmc.Controller(v, c, precision=str(RNG.choice(["float", "double"])))
            plant = quadsmc.Plant(v)
        except (TypeError, ValueError):
            outcomes["refused"] += 1
            continue
        x = plant.hover_state([0, 0, 1])
        out = controller.update_state(x[:12], quadsmc.Setpoint(position=[0.5, 0, 1]), 0.005)
        assert np.all(np.isfinite(out.rotor_speed))
        x = plant.step(x, rotor_speed=out.rotor_speed, voltage=out.voltage, dt=0.001)
        outcomes["built"] += 1
    assert min(outcomes.values()) > 30, outcomes


OPTIONS = {"duration": [0.05, -1, math.nan, "x", 1e12], "dt": [0.001, 0, 1, "a"], "vehicle": ["crazyflie", "x500", 3],
           "mass_error": [0.1, -2, math.inf], "initial_position": [(0, 0, 1), (1, 2), "a,b,c"],
           "traj": ["circle", "step", "helix", "nope"], "noise_position": [0.01, -1], "seed": [1, -1, 2**70],
           "control_rate": [100, 0, -5, 1e9]}


def test_random_simulator_options():
    outcomes = {"flown": 0, "ValueError": 0, "TypeError": 0}
    for _ in range(150):
        options = {k: v[int(RNG.integers(0, len(v)))] for k, v in OPTIONS.items() if RNG.random() < 0.4}
        options.setdefault("duration", 0.05)
        try:
            with _quiet():
                flight = quadsmc.sim.fly(**options)
        except (ValueError, TypeError) as e:
            outcomes[type(e).__name__] += 1
            assert str(e)
            continue
        assert flight.complete or flight.diverged
        outcomes["flown"] += 1
    assert outcomes["flown"] > 10 and outcomes["ValueError"] > 10, outcomes


class _quiet:
    def __enter__(self):
        import warnings
        self._w = warnings.catch_warnings()
        self._w.__enter__()
        warnings.simplefilter("ignore")

    def __exit__(self, *exc):
        self._w.__exit__(*exc)
