"""A Monte-Carlo batch of the Crazyflie's circle from Python, in lanes on every core, and the
distribution of its tracking errors.

    python examples/python/campaign_plot.py [OUT_DIR] [FLIGHTS]
"""
import os
import sys

import numpy as np

import quadsmc.sim

out_dir = sys.argv[1] if len(sys.argv) > 1 else "out/python"
flights = int(sys.argv[2]) if len(sys.argv) > 2 else 2000
os.makedirs(out_dir, exist_ok=True)
table = quadsmc.sim.batch(flights, vehicle="crazyflie", design_gains=True, control_rate=100, duration=10,
                          rate=1.2566370614359172, initial_position=(1, 0, 1), settle_time=5,
                          mc_mass_error=0.15, mc_inertia_error=0.1, mc_wind=0.005, progress=True)
rms = 1000 * table["rms_position"]
print(f"{len(table)} flights, {table.flight_steps / table.seconds:.3g} flight-steps/s ({table.engine}); "
      f"RMS error median {np.median(rms):.2f} mm, 95th percentile {np.percentile(rms, 95):.2f} mm, "
      f"{int(table['diverged'].sum())} diverged")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no figure")
    sys.exit(0)
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(np.sort(rms), np.arange(1, len(rms) + 1) / len(rms))
ax.set_xlabel("RMS position error over t > 5 s (mm)")
ax.set_ylabel("fraction of flights")
ax.set_title(f"Crazyflie circle, {len(rms)} flights: mass σ 15 %, inertia σ 10 %, wind force σ 5 mN")
ax.grid(True)
fig.tight_layout()
path = os.path.join(out_dir, "campaign_cdf.png")
fig.savefig(path, dpi=100)
print("wrote", path)
