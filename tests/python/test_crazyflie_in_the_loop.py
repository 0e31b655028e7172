"""examples/crazyflie/in_the_loop.py without a firmware checkout: what it says, what it refuses,
and its plants and measures, which the flights with the firmware rely on."""
import math
import os
import subprocess
import sys

import numpy as np
import pytest


@pytest.fixture(scope="module")
def example_dir(source_dir):
    path = os.path.join(source_dir, "examples", "crazyflie")
    sys.path.insert(0, path)
    yield path
    sys.path.remove(path)


def run_script(example_dir, args, cwd, env_firmware=None):
    env = {k: v for k, v in os.environ.items() if k != "CRAZYFLIE_FIRMWARE"}
    if env_firmware is not None:
        env["CRAZYFLIE_FIRMWARE"] = env_firmware
    return subprocess.run([sys.executable, os.path.join(example_dir, "in_the_loop.py"), *args], cwd=cwd, env=env,
                          capture_output=True, text=True)


def test_without_a_checkout_it_says_what_to_set_and_exits_0(example_dir, tmp_path):
    result = run_script(example_dir, [], cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "CRAZYFLIE_FIRMWARE=" in result.stdout and "--firmware" in result.stdout
    assert "nothing was built or flown" in result.stdout
    assert list(tmp_path.iterdir()) == []


def test_a_folder_that_is_no_checkout_is_refused_and_nothing_is_made(example_dir, tmp_path):
    not_firmware = tmp_path / "not-firmware"
    not_firmware.mkdir()
    result = run_script(example_dir, ["--work", str(tmp_path / "work")], cwd=tmp_path, env_firmware=str(not_firmware))
    assert result.returncode == 2
    assert f"--firmware {not_firmware}: no bindings/cffirmware.i" in result.stderr
    assert not (tmp_path / "work").exists()


def test_bad_options_name_the_option(example_dir, tmp_path):
    result = run_script(example_dir, ["--plants", "gazebo"], cwd=tmp_path)
    assert result.returncode == 2 and "--plants: 'gazebo' is not one of" in result.stderr
    result = run_script(example_dir, ["--jobs", "0"], cwd=tmp_path)
    assert result.returncode == 2 and "--jobs: 0 must be 1 or more" in result.stderr


def test_a_work_folder_it_did_not_make_is_left_alone(example_dir, tmp_path):
    import in_the_loop
    theirs = tmp_path / "theirs"
    theirs.mkdir()
    (theirs / "notes.txt").write_text("mine")
    assert "was not made by this script" in in_the_loop.claim_work_folder(theirs)
    assert (theirs / "notes.txt").read_text() == "mine" and not (theirs / in_the_loop.MARKER).exists()
    ours = tmp_path / "ours"
    assert in_the_loop.claim_work_folder(ours) is None
    (ours / "py").mkdir()
    assert in_the_loop.claim_work_folder(ours) is None  # its own folder, again


def body_rate_from_quaternions(q0, q1, dt):
    """Body rate of the rotation from q0 to q1 (both [x, y, z, w], body to world): 2 log(q0* q1) / dt."""
    x0, y0, z0, w0 = q0
    x1, y1, z1, w1 = q1
    # q0* (x) q1, Hamilton product
    w = w0 * w1 + x0 * x1 + y0 * y1 + z0 * z1
    x = w0 * x1 - x0 * w1 - y0 * z1 + z0 * y1
    y = w0 * y1 + x0 * z1 - y0 * w1 - z0 * x1
    z = w0 * z1 - x0 * y1 + y0 * x1 - z0 * w1
    return 2 * np.array([x, y, z]) / w / dt


@pytest.mark.parametrize("plant_name", ["QuadsmcPlant", "RotorPyPlant"])
def test_more_thrust_on_m1_rolls_right_pitches_up_and_yaws_clockwise(example_dir, plant_name):
    """M1 is front right and turns counter-clockwise (the firmware's numbering): more thrust on it
    lifts the front right corner (roll and pitch rates negative in FLU) and yaws the body clockwise.
    The rates are checked against the quaternions' own finite difference."""
    from loop import plants
    plant = getattr(plants, plant_name)((0.0, 0.0, 0.0))
    plant.reset((0.0, 0.0, 1.0))
    hover = plant.mass * 9.81 / 4
    dt = 0.001
    for _ in range(50):
        plant.step([1.3 * hover, hover, hover, hover], dt)
    before = plant.observe()
    plant.step([1.3 * hover, hover, hover, hover], dt)
    after = plant.observe()
    rate = np.array(after.body_rate)
    assert rate[0] < 0 and rate[1] < 0 and rate[2] < 0, rate
    assert abs(rate[0] - rate[1]) < 0.2 * abs(rate[0])  # the diagonal motor: equal roll and pitch
    finite_difference = body_rate_from_quaternions(before.quaternion_xyzw, after.quaternion_xyzw, dt)
    midpoint = (np.array(before.body_rate) + rate) / 2
    np.testing.assert_allclose(finite_difference, midpoint, rtol=2e-3, atol=1e-6)


def test_rotorpy_rotors_are_matched_by_quadrant_and_spin(example_dir):
    from loop import plants
    from rotorpy.vehicles.crazyflie_params import quad_params
    assert plants.RotorPyPlant.motor_order(quad_params) == [1, 2, 3, 0]
    flipped = dict(quad_params, rotor_directions=-np.asarray(quad_params["rotor_directions"]))
    with pytest.raises(ValueError, match="position and spin"):
        plants.RotorPyPlant.motor_order(flipped)


def test_zyx_quaternion_round_trip(example_dir):
    from loop import plants
    for angles in [(0.3, -0.2, 0.1), (-2.5, 0.7, -1.2), (3.0, 0.0, 0.0)]:
        q = plants.quaternion_xyzw_from_zyx(*angles)
        assert math.isclose(sum(c * c for c in q), 1.0, rel_tol=1e-12)
        np.testing.assert_allclose(plants.zyx_from_quaternion_xyzw(q), angles, atol=1e-12)


def test_measures_of_a_known_trace(example_dir):
    from loop import flights
    step = flights.Scenario("step", 1.0, (0, 0, 1), flights.hover_setpoint((1.0, 0.0, 1.0)))
    times = np.arange(1000) / 1000.0
    x = 1.0 + 0.02 * np.sin(8 * times) * np.exp(-times)  # 1 m target, overshoot below 20 mm
    x[:100] = np.linspace(0.0, 0.9, 100)
    positions = np.column_stack([x, np.zeros(1000), np.ones(1000)])
    references = np.tile([1.0, 0.0, 1.0], (1000, 1))
    figures = flights.measure(step, times, positions, references)
    assert math.isclose(figures["overshoot_mm"], 1000 * (x.max() - 1.0))
    assert math.isclose(figures["settle_s"], 0.099)  # last sample farther than 5 cm
    hover = flights.Scenario("hover", 1.0, (0, 0, 1), flights.hover_setpoint((0.0, 0.0, 1.0)), settle_s=0.5)
    positions = np.column_stack([np.full(1000, 0.003), np.full(1000, 0.004), np.ones(1000)])
    references = np.tile([0.0, 0.0, 1.0], (1000, 1))
    assert math.isclose(flights.measure(hover, times, positions, references)["rms_mm"], 5.0)
    assert flights.measure(hover, times[:10], positions[:10], references[:10]) == {"diverged": True}
