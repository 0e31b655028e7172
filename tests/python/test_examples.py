"""The Python examples run, short, and make what they say."""
import os
import subprocess
import sys


def run(source_dir, name, *args, cwd):
    path = os.path.join(source_dir, "examples", "python", name)
    return subprocess.run([sys.executable, path, *args], cwd=cwd, check=True, capture_output=True, text=True).stdout


def test_crazyflie_circle(source_dir, tmp_path):
    out = run(source_dir, "crazyflie_circle.py", str(tmp_path), "8", cwd=tmp_path)
    assert "RMS position error" in out
    assert (tmp_path / "crazyflie_circle.png").stat().st_size > 10000


def test_campaign_plot(source_dir, tmp_path):
    out = run(source_dir, "campaign_plot.py", str(tmp_path), "200", cwd=tmp_path)
    assert "200 flights" in out and "0 diverged" in out
    assert (tmp_path / "campaign_cdf.png").stat().st_size > 10000


def test_rotorpy_dropin(source_dir, tmp_path):
    out = run(source_dir, "rotorpy_dropin.py", "8", cwd=tmp_path)
    assert "quadsmc SMCControl" in out and "SE3Control" in out
