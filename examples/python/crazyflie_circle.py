"""The Crazyflie's 1 m circle in quad_sim, from Python: tracking error and rotor speeds as figures.

    python examples/python/crazyflie_circle.py [OUT_DIR] [DURATION_S]

Needs matplotlib for the figures (pip install matplotlib); without it, prints the figures' numbers.
"""
import os
import sys

import numpy as np

import quadsmc.sim

out_dir = sys.argv[1] if len(sys.argv) > 1 else "out/python"
duration = float(sys.argv[2]) if len(sys.argv) > 2 else 20.0
os.makedirs(out_dir, exist_ok=True)

flight = quadsmc.sim.fly(traj="circle", vehicle="crazyflie", design_gains=True, control_rate=100,
                         rate=1.2566370614359172, initial_position=(1, 0, 1), duration=duration)
t = flight["t"]
error = np.hypot(np.hypot(flight["x"] - flight["x_ref"], flight["y"] - flight["y_ref"]), flight["z"] - flight["z_ref"])
print(f"RMS position error over t > 5 s: {1000 * flight.summary['rms_position']:.2f} mm")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no figures")
    sys.exit(0)
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
ax1.plot(flight["x_ref"], flight["y_ref"], "k--", label="reference")
ax1.plot(flight["x"], flight["y"], label="flown")
ax1.set_aspect("equal")
ax1.set_xlabel("x (m)")
ax1.set_ylabel("y (m)")
ax1.legend()
ax1.set_title("Crazyflie 2.x, 1 m circle at 1.26 m/s, 100 Hz")
ax2.semilogy(t[1:], 1000 * error[1:])
ax2.set_xlabel("t (s)")
ax2.set_ylabel("position error (mm)")
ax2.grid(True, which="both")
fig.tight_layout()
path = os.path.join(out_dir, "crazyflie_circle.png")
fig.savefig(path, dpi=100)
print("wrote", path)
