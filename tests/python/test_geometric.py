"""quadsmc.GeometricController against an implementation nobody here wrote: RotorPy's SE3Control
(Lee et al. 2010 with W_d = the yaw rate). With RotorPy's gains and a setpoint of zero yaw rate the
two are the same law, so on random states within the tilt limit the thrust and moments must agree
to rounding; and in RotorPy's own simulator the two fly the same circle."""
import numpy as np
import pytest
from rotorpy.controllers.quadrotor_control import SE3Control
from scipy.spatial.transform import Rotation

import quadsmc
from quadsmc.rotorpy import vehicle_from_rotorpy


def rotorpy_params(name):
    if name == "crazyflie":
        from rotorpy.vehicles.crazyflie_params import quad_params
    else:
        from rotorpy.vehicles.hummingbird_params import quad_params
    return quad_params


def geometric_like(se3, vehicle, precision="double"):
    """quadsmc's geometric controller with SE3Control's gains (per unit mass and inertia)."""
    config = quadsmc.GeometricConfig()
    config.gains.position = tuple(se3.kp_pos)
    config.gains.velocity = tuple(se3.kd_pos)
    config.gains.attitude = (se3.kp_att,) * 3
    config.gains.rate = (se3.kd_att,) * 3
    config.limits.max_tilt = 1.4  # SE3Control has no limits: keep quadsmc's out of the way
    config.limits.min_vertical_accel = 1e-3
    return quadsmc.GeometricController(vehicle, config, precision=precision)


@pytest.mark.filterwarnings("ignore::UserWarning")
@pytest.mark.parametrize("name", ["crazyflie", "hummingbird"])
def test_thrust_and_moments_equal_se3control_on_random_states(name):
    p = rotorpy_params(name)
    se3 = SE3Control(p)
    vehicle = vehicle_from_rotorpy(p)
    vehicle.gravity = se3.g
    rng = np.random.default_rng(7)
    worst_thrust = worst_moment = 0.0
    for _ in range(200):
        # errors small enough that F stays upward: 15 x 0.3 + 9 x 0.4 + 1 < g
        x, v = rng.uniform(-0.15, 0.15, 3), rng.uniform(-0.2, 0.2, 3)
        q = Rotation.from_euler("ZYX", [rng.uniform(-3, 3), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)]).as_quat()
        w = rng.uniform(-2, 2, 3)
        flat = {"x": rng.uniform(-0.15, 0.15, 3), "x_dot": rng.uniform(-0.2, 0.2, 3), "x_ddot": rng.uniform(-1, 1, 3),
                "x_dddot": np.zeros(3), "x_ddddot": np.zeros(3), "yaw": rng.uniform(-3, 3), "yaw_dot": 0.0}
        theirs = se3.update(0.0, {"x": x, "v": v, "q": q, "w": w}, flat)
        controller = geometric_like(se3, vehicle)
        sp = quadsmc.Setpoint(position=tuple(flat["x"]), velocity=tuple(flat["x_dot"]),
                              acceleration=tuple(flat["x_ddot"]), yaw=flat["yaw"])
        ours = controller.update(tuple(x), tuple(v), (q[3], q[0], q[1], q[2]), tuple(w), sp, 0.01)
        # the mixer may saturate (random rates ask large moments); the requests are before it
        mixer = quadsmc.Status.THRUST_SATURATED | quadsmc.Status.ROLL_PITCH_SATURATED | quadsmc.Status.YAW_SATURATED
        assert ours.status & ~mixer == quadsmc.Status(0)
        worst_thrust = max(worst_thrust, abs(ours.thrust_request - theirs["cmd_thrust"]) / theirs["cmd_thrust"])
        scale = np.max(np.abs(theirs["cmd_moment"])) + 1e-12
        worst_moment = max(worst_moment, np.max(np.abs(np.array(ours.torque_request) - theirs["cmd_moment"])) / scale)
    print(f"{name}: worst relative difference to SE3Control: thrust {worst_thrust:.2e}, moments {worst_moment:.2e}")
    # measured 5.2e-16 and 2.4e-15: the same law, to rounding
    assert worst_thrust < 2e-15
    assert worst_moment < 5e-15


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_float_controller_matches_double_to_float_rounding():
    p = rotorpy_params("crazyflie")
    se3 = SE3Control(p)
    vehicle = vehicle_from_rotorpy(p)
    sp = quadsmc.Setpoint(position=(0.1, -0.2, 1.0), yaw=0.3)
    q = Rotation.from_euler("ZYX", [0.2, 0.1, -0.15]).as_quat()
    args = ((0.0, 0.0, 1.1), (0.2, 0.0, -0.1), (q[3], q[0], q[1], q[2]), (0.3, -0.2, 0.1), sp, 0.01)
    single = geometric_like(se3, vehicle, "float").update(*args)
    double = geometric_like(se3, vehicle, "double").update(*args)
    assert abs(single.thrust_request - double.thrust_request) < 1e-6 * double.thrust_request
    assert np.allclose(single.torque_request, double.torque_request, rtol=1e-4, atol=1e-9)


@pytest.mark.filterwarnings("ignore::UserWarning")
@pytest.mark.parametrize("name", ["crazyflie", "hummingbird"])
def test_in_rotorpy_it_flies_se3controls_circle(name):
    """RotorPy's 1 m circle at 0.2 Hz, 100 Hz, aerodynamics on: quadsmc's geometric controller with
    SE3Control's gains flies as SE3Control does (its mixer and guards are the only difference)."""
    from rotorpy.environments import Environment
    from rotorpy.trajectories.circular_traj import ThreeDCircularTraj
    from rotorpy.vehicles.multirotor import Multirotor
    from rotorpy.wind.default_winds import NoWind

    from quadsmc.rotorpy import GeometricControl

    p = rotorpy_params(name)
    se3 = SE3Control(p)
    same_gains = geometric_like(se3, vehicle_from_rotorpy(p)).config
    circle = ThreeDCircularTraj(center=np.zeros(3), radius=np.array([1, 1, 0]), freq=np.array([0.2, 0.2, 0]))
    hover = np.sqrt(p["mass"] * 9.81 / (4 * p["k_eta"]))
    rms = {}
    for label, controller in (("se3", se3), ("quadsmc", GeometricControl(p, 100, config=same_gains)),
                              ("designed", GeometricControl(p, 100))):
        x0 = {"x": np.array([1.0, 0, 0]), "v": np.zeros(3), "q": np.array([0, 0, 0, 1.0]), "w": np.zeros(3),
              "wind": np.zeros(3), "rotor_speeds": np.full(4, hover)}
        env = Environment(vehicle=Multirotor(p, initial_state=x0, aero=True, control_abstraction="cmd_motor_speeds"),
                          controller=controller, trajectory=circle, wind_profile=NoWind(), sim_rate=100)
        r = env.run(t_final=20.0, plot=False, animate_bool=False, verbose=False)
        e = np.linalg.norm(r["state"]["x"] - r["flat"]["x"], axis=1)[r["time"] > 5]
        rms[label] = 1000 * np.sqrt(np.mean(e ** 2))
    print(f"{name} circle RMS over t > 5 s: SE3Control {rms['se3']:.2f} mm, quadsmc geometric with its gains "
          f"{rms['quadsmc']:.2f} mm, with designed gains {rms['designed']:.2f} mm")
    assert abs(rms["quadsmc"] - rms["se3"]) < 0.01 * rms["se3"]  # measured equal to 0.01 mm


@pytest.mark.filterwarnings("ignore::UserWarning")
def test_pid_flies_rotorpys_circle_and_refuses_a_bad_gain():
    """The designed cascaded PID in RotorPy's simulator (Crazyflie, 100 Hz, aerodynamics on):
    measured 13.7 mm RMS over t > 5 s on its 1 m circle at 0.2 Hz (SE3Control: 12.5 mm)."""
    from rotorpy.environments import Environment
    from rotorpy.trajectories.circular_traj import ThreeDCircularTraj
    from rotorpy.vehicles.multirotor import Multirotor
    from rotorpy.wind.default_winds import NoWind

    from quadsmc.rotorpy import PidControl

    p = rotorpy_params("crazyflie")
    circle = ThreeDCircularTraj(center=np.zeros(3), radius=np.array([1, 1, 0]), freq=np.array([0.2, 0.2, 0]))
    hover = np.sqrt(p["mass"] * 9.81 / (4 * p["k_eta"]))
    x0 = {"x": np.array([1.0, 0, 0]), "v": np.zeros(3), "q": np.array([0, 0, 0, 1.0]), "w": np.zeros(3),
          "wind": np.zeros(3), "rotor_speeds": np.full(4, hover)}
    env = Environment(vehicle=Multirotor(p, initial_state=x0, aero=True, control_abstraction="cmd_motor_speeds"),
                      controller=PidControl(p, 100), trajectory=circle, wind_profile=NoWind(), sim_rate=100)
    r = env.run(t_final=20.0, plot=False, animate_bool=False, verbose=False)
    e = np.linalg.norm(r["state"]["x"] - r["flat"]["x"], axis=1)[r["time"] > 5]
    rms = 1000 * np.sqrt(np.mean(e ** 2))
    print(f"crazyflie circle RMS over t > 5 s, quadsmc PID with designed gains: {rms:.2f} mm")
    assert rms < 25.0
    config = quadsmc.design_pid(vehicle_from_rotorpy(p), 100.0)
    gains = config.gains
    gains.rate_p = (0.0, 1.0, 1.0)
    config.gains = gains
    with pytest.raises(ValueError, match="gains.rate_p"):
        quadsmc.PidController(vehicle_from_rotorpy(p), config)

