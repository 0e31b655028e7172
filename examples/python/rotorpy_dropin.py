"""quadsmc's controller in RotorPy, next to RotorPy's SE3Control, on its Crazyflie and its 1 m circle.

    python examples/python/rotorpy_dropin.py [DURATION_S]

Needs rotorpy (pip install rotorpy).
"""
import sys
import warnings

import numpy as np
from rotorpy.controllers.quadrotor_control import SE3Control
from rotorpy.environments import Environment
from rotorpy.trajectories.circular_traj import ThreeDCircularTraj
from rotorpy.vehicles.crazyflie_params import quad_params
from rotorpy.vehicles.multirotor import Multirotor
from rotorpy.wind.default_winds import NoWind

from quadsmc.rotorpy import SMCControl

duration = float(sys.argv[1]) if len(sys.argv) > 1 else 20.0
circle = ThreeDCircularTraj(center=np.zeros(3), radius=np.array([1, 1, 0]), freq=np.array([0.2, 0.2, 0]))
with warnings.catch_warnings():
    warnings.simplefilter("ignore")  # RotorPy's Crazyflie inertia: Izz 1 % above Ixx + Iyy
    controllers = {"quadsmc SMCControl": SMCControl(quad_params, control_rate=100), "SE3Control": SE3Control(quad_params)}
for name, controller in controllers.items():
    start = {"x": np.array([1.0, 0, 0]), "v": np.zeros(3), "q": np.array([0, 0, 0, 1.0]), "w": np.zeros(3),
             "wind": np.zeros(3), "rotor_speeds": np.full(4, np.sqrt(quad_params["mass"] * 9.81 / (4 * quad_params["k_eta"])))}
    env = Environment(vehicle=Multirotor(quad_params, initial_state=start, aero=True), controller=controller,
                      trajectory=circle, wind_profile=NoWind(), sim_rate=100)
    result = env.run(t_final=duration, plot=False, animate_bool=False, verbose=False)
    error = np.linalg.norm(result["state"]["x"] - result["flat"]["x"], axis=1)
    late = result["time"] > min(5.0, duration / 2)
    print(f"{name:20s} RMS error over the last part: {1000 * np.sqrt(np.mean(error[late] ** 2)):.2f} mm")
