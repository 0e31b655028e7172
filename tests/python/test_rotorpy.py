"""quadsmc.rotorpy in RotorPy's own simulator (its Multirotor with aerodynamics on, 100 Hz): the
Crazyflie and the Hummingbird fly hover, a 1 m step and RotorPy's 1 m circle at 0.2 Hz, beside
RotorPy's SE3Control on the same runs. Bounds about 1.5-2x what was measured with RotorPy 3.0.0."""
import importlib.metadata
import warnings

import numpy as np
import pytest

from rotorpy.controllers.quadrotor_control import SE3Control  # noqa: E402
from rotorpy.environments import Environment  # noqa: E402
from rotorpy.trajectories.circular_traj import ThreeDCircularTraj  # noqa: E402
from rotorpy.trajectories.hover_traj import HoverTraj  # noqa: E402
from rotorpy.vehicles.multirotor import Multirotor  # noqa: E402
from rotorpy.wind.default_winds import NoWind  # noqa: E402

from quadsmc import SlidingAlgorithm  # noqa: E402
from quadsmc.rotorpy import SMCControl, vehicle_from_rotorpy  # noqa: E402


ROTORPY = "RotorPy " + importlib.metadata.version("rotorpy")


def vehicle_params(name):
    if name == "crazyflie":
        from rotorpy.vehicles.crazyflie_params import quad_params
    else:
        from rotorpy.vehicles.hummingbird_params import quad_params
    return quad_params


def fly(quad_params, controller, trajectory, start, t_final, abstraction="cmd_motor_speeds"):
    hover = np.sqrt(quad_params["mass"] * 9.81 / (4 * quad_params["k_eta"]))
    x0 = {"x": np.array(start, dtype=float), "v": np.zeros(3), "q": np.array([0, 0, 0, 1.0]), "w": np.zeros(3),
          "wind": np.zeros(3), "rotor_speeds": np.full(4, hover)}
    vehicle = Multirotor(quad_params, initial_state=x0, aero=True, control_abstraction=abstraction)
    env = Environment(vehicle=vehicle, controller=controller,
                      trajectory=trajectory, wind_profile=NoWind(), sim_rate=100)
    r = env.run(t_final=t_final, plot=False, animate_bool=False, verbose=False)
    return r["time"], r["state"]["x"], r["flat"]["x"]


def smc(quad_params, algorithm=SlidingAlgorithm.first_order):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the Crazyflie's identified inertia: Izz 1 % above Ixx + Iyy
        return SMCControl(quad_params, control_rate=100, algorithm=algorithm)


# (vehicle, circle RMS bound over t > 5 s): measured 4.5 mm and 10.1 mm (SE3Control: 12.5, 55.7 mm)
@pytest.mark.parametrize("name,bound_mm", [("crazyflie", 7.0), ("hummingbird", 15.0)])
def test_circle_1m_at_0_2hz_beside_se3(name, bound_mm):
    p = vehicle_params(name)
    circle = ThreeDCircularTraj(center=np.zeros(3), radius=np.array([1, 1, 0]), freq=np.array([0.2, 0.2, 0]))
    errors = {}
    for label, controller in (("smc", smc(p)), ("se3", SE3Control(p))):
        t, x, ref = fly(p, controller, circle, [1.0, 0, 0], 20.0)
        e = np.linalg.norm(x - ref, axis=1)[t > 5]
        errors[label] = 1000 * np.sqrt(np.mean(e ** 2))
    print(f"{ROTORPY}, {name} circle RMS over t > 5 s: quadsmc {errors['smc']:.2f} mm, SE3Control {errors['se3']:.2f} mm")
    assert errors["smc"] < bound_mm
    assert errors["smc"] < 0.5 * errors["se3"]


# super-twisting designed for the same vehicle: measured 2.26 and 6.77 mm, where the first-order law
# gives 4.47 and 10.14 mm
@pytest.mark.parametrize("name,bound_mm", [("crazyflie", 4.5), ("hummingbird", 13.0)])
def test_super_twisting_circle_beside_the_first_order_law(name, bound_mm):
    p = vehicle_params(name)
    circle = ThreeDCircularTraj(center=np.zeros(3), radius=np.array([1, 1, 0]), freq=np.array([0.2, 0.2, 0]))
    errors = {}
    for algorithm in (SlidingAlgorithm.first_order, SlidingAlgorithm.super_twisting):
        t, x, ref = fly(p, smc(p, algorithm), circle, [1.0, 0, 0], 20.0)
        e = np.linalg.norm(x - ref, axis=1)[t > 5]
        errors[algorithm] = 1000 * np.sqrt(np.mean(e ** 2))
    sta, first = errors[SlidingAlgorithm.super_twisting], errors[SlidingAlgorithm.first_order]
    print(f"{ROTORPY}, {name} circle RMS over t > 5 s: super-twisting {sta:.2f} mm, first-order {first:.2f} mm")
    assert sta < bound_mm
    assert sta < 0.85 * first


@pytest.mark.parametrize("name", ["crazyflie", "hummingbird"])
def test_hover_and_a_1m_step(name):
    p = vehicle_params(name)
    t, x, _ = fly(p, smc(p), HoverTraj(x0=np.array([0, 0, 1.0])), [0, 0, 1.0], 4.0)
    assert np.max(np.abs(x - [0, 0, 1.0])) < 1e-3  # holds hover from rest within 1 mm
    t, x, _ = fly(p, smc(p), HoverTraj(x0=np.array([1.0, 0, 1.0])), [0, 0, 1.0], 6.0)
    overshoot = np.max(x[:, 0]) - 1.0
    inside = t[np.abs(x[:, 0] - 1.0) > 0.05]
    print(f"{ROTORPY}, {name} 1 m step: overshoot {1000 * overshoot:.1f} mm, within 5 cm after {inside[-1]:.2f} s")
    assert overshoot < 0.012
    assert inside[-1] < 2.0
    assert np.abs(x[-1, 0] - 1.0) < 2e-3


def test_the_vehicle_is_rotorpys_in_its_rotor_order():
    p = vehicle_params("crazyflie")
    v = vehicle_from_rotorpy(p)
    positions = np.array([p["rotor_pos"][k] for k in p["rotor_pos"]])
    assert list(v.airframe.rotor_x) == list(positions[:, 0]) and list(v.airframe.rotor_y) == list(positions[:, 1])
    assert list(v.airframe.spin) == list(-np.asarray(p["rotor_directions"], dtype=float))
    assert v.rotor.thrust_coeff == p["k_eta"] and v.rotor.rotor_drag_coeff == p["k_d"]
    assert v.rotor.inflow_coeff == p["k_z"] and v.rotor.time_constant == p["tau_m"]
    # a pure yaw torque: quadsmc's mixer and RotorPy's own allocation agree on its sign
    ctl = smc(p)
    out = ctl.update(0.0, {"x": np.array([0, 0, 1.0]), "v": np.zeros(3), "q": np.array([0, 0, np.sin(0.05), np.cos(0.05)]),
                           "w": np.zeros(3)}, {"x": np.array([0, 0, 1.0]), "yaw": 0.0, "yaw_dot": 0.0})
    f = out["cmd_motor_thrusts"]
    yaw_moment = p["k_m"] / p["k_eta"] * float(np.dot(p["rotor_directions"], f))
    assert yaw_moment < 0  # yawed +0.1 rad: RotorPy's moment from these rotors turns it back
    assert np.sign(yaw_moment) == np.sign(out["cmd_moment"][2])


# RotorPy's other control abstractions read the thrust, moment, rates, attitude or acceleration
# of the same dictionary; measured 4.5, 4.5, 7.1 and 7.1 mm on the Crazyflie's circle (cmd_ctatt
# and cmd_acc go through RotorPy's own attitude loop)
@pytest.mark.parametrize("abstraction,bound_mm", [("cmd_ctbm", 7.0), ("cmd_ctbr", 7.0), ("cmd_ctatt", 12.0),
                                                  ("cmd_acc", 12.0)])
def test_rotorpys_other_control_abstractions(abstraction, bound_mm):
    p = vehicle_params("crazyflie")
    circle = ThreeDCircularTraj(center=np.zeros(3), radius=np.array([1, 1, 0]), freq=np.array([0.2, 0.2, 0]))
    t, x, ref = fly(p, smc(p), circle, [1.0, 0, 0], 20.0, abstraction)
    rms_mm = 1000 * np.sqrt(np.mean(np.linalg.norm(x - ref, axis=1)[t > 5] ** 2))
    print(f"{ROTORPY}, crazyflie circle under {abstraction}: {rms_mm:.2f} mm")
    assert rms_mm < bound_mm
