"""The Python package's costs, measured side by side in one run (no test asserts a time):
  - one Controller.update from Python (numpy inputs, double and float) beside RotorPy's
    SE3Control.update on the same state, medians of repeated timings;
  - a batch of 10,000 flights flown from Python beside the same batch through quad_sim.

    .venv/bin/python bench/python_bench.py build/apps/quad_sim [FLIGHTS]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time
import timeit
import warnings

import numpy as np

import quadsmc
import quadsmc.sim


def median_us(fn, number=20000, repeat=7):
    return 1e6 * statistics.median(timeit.repeat(fn, number=number, repeat=repeat)) / number


def controller_costs():
    v = quadsmc.Vehicle.preset("crazyflie")
    config = quadsmc.design_config(v, 100.0)
    p, z, q = np.array([0.0, 0.0, 1.0]), np.zeros(3), np.array([1.0, 0.0, 0.0, 0.0])
    sp = quadsmc.Setpoint(position=[0.1, 0, 1])
    for precision in ("double", "float"):
        c = quadsmc.Controller(v, config, precision=precision)
        print(f"quadsmc Controller.update ({precision}): {median_us(lambda: c.update(p, z, q, z, sp, 0.01)):.2f} us")
    try:
        from rotorpy.controllers.quadrotor_control import SE3Control
        from rotorpy.vehicles.crazyflie_params import quad_params
    except ImportError:
        print("rotorpy not installed: no SE3Control figure")
        return
    se3 = SE3Control(quad_params)
    state = {"x": p, "v": z, "q": np.array([0, 0, 0, 1.0]), "w": z}
    flat = {"x": np.array([0.1, 0, 1]), "x_dot": z, "x_ddot": z, "x_dddot": z, "x_ddddot": z, "yaw": 0.0,
            "yaw_dot": 0.0}
    print(f"RotorPy SE3Control.update: {median_us(lambda: se3.update(0.0, state, flat), number=2000):.2f} us")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from quadsmc.rotorpy import SMCControl
        smc = SMCControl(quad_params, control_rate=100)
    clock = [0.0]
    def tick():
        clock[0] += 0.01
        smc.update(clock[0], state, flat)
    print(f"quadsmc.rotorpy SMCControl.update (RotorPy's dicts in and out): {median_us(tick, number=2000):.2f} us")


def batch_throughput(quad_sim, flights):
    options = dict(vehicle="crazyflie", design_gains=True, precision="float", mc_mass_error=0.1)
    start = time.perf_counter()
    table = quadsmc.sim.batch(flights, **options)
    python_seconds = time.perf_counter() - start
    with tempfile.TemporaryDirectory() as d:
        start = time.perf_counter()
        subprocess.run([quad_sim] + quadsmc.sim.command_line(**options, batch=flights), cwd=d, check=True,
                       capture_output=True)
        program_seconds = time.perf_counter() - start
        same = open(os.path.join(d, "quad_sim_circle_batch.csv"), "rb").read() == table.csv
    steps = table.flight_steps
    print(f"batch of {flights} flights ({steps} flight-steps, {table.engine}): from Python "
          f"{steps / python_seconds:.3g} flight-steps/s, quad_sim {steps / program_seconds:.3g} flight-steps/s "
          f"(ratio {program_seconds / python_seconds:.3f}); same bytes: {same}")


if __name__ == "__main__":
    controller_costs()
    batch_throughput(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 10000)
