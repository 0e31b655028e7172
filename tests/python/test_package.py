"""The package as installed: its version is the project's, it carries type stubs and documents
every public call, and its vehicles are quad_sim's."""
import os
import re
import warnings

import pytest

import quadsmc


def test_version_is_the_cmake_projects(source_dir):
    with open(os.path.join(source_dir, "CMakeLists.txt"), encoding="utf-8") as f:
        version = re.search(r"project\(quadsmc VERSION ([0-9.]+)", f.read()).group(1)
    assert quadsmc.__version__ == version


def test_type_stubs_are_installed_and_name_the_api():
    package = os.path.dirname(quadsmc.__file__)
    assert os.path.exists(os.path.join(package, "py.typed"))
    with open(os.path.join(package, "_core.pyi"), encoding="utf-8") as f:
        stub = f.read()
    for name in ("class Controller", "def update(", "def design_config(", "class Vehicle", "class Plant"):
        assert name in stub


def test_every_public_call_has_a_docstring():
    undocumented = []
    for name in quadsmc.__all__:
        thing = getattr(quadsmc, name)
        if not (thing.__doc__ or "").strip():
            undocumented.append(name)
        for attr in ("update", "update_state", "set_config", "reset", "step", "derivative", "validate"):
            method = getattr(thing, attr, None)
            if method is not None and not (method.__doc__ or "").strip():
                undocumented.append(f"{name}.{attr}")
    assert undocumented == []


def test_presets_match_quad_sims_provenance(quad_sim, tmp_path):
    from conftest import run_quad_sim
    run_quad_sim(quad_sim, ["--vehicle", "hummingbird", "--duration", "0.01", "--out", "h.csv"], tmp_path)
    text = (tmp_path / "h.csv").read_text()
    def value(key):
        return float(re.search(r"^# " + key + r" = ([^\n]+)$", text, re.M).group(1))
    v = quadsmc.Vehicle.preset("hummingbird")
    assert v.mass == value("mass")
    assert v.arm_length == value("arm_length")
    assert v.rotor.thrust_coeff == value("thrust_coeff")
    assert v.rotor.rotor_drag_coeff == value("rotor_drag_coeff")


def test_invalid_fields_raise_value_error_with_field_and_range():
    v = quadsmc.Vehicle.preset("crazyflie")
    v.mass = -1.0
    with pytest.raises(ValueError, match=r"mass must be in \(0, 1e9\] kg"):
        v.validate()
    with pytest.raises(ValueError, match="mass must be in"):
        quadsmc.Controller(v, quadsmc.Config.preset("crazyflie"))
    c = quadsmc.Config.preset("crazyflie")
    c.limits.max_tilt = 2.0
    with pytest.raises(ValueError, match=r"limits.max_tilt must be in \[0.001, 1.5\) rad"):
        c.validate()
    with pytest.raises(ValueError, match="frame must be 'enu_flu' or 'ned_frd'"):
        quadsmc.Controller(quadsmc.Vehicle.preset("crazyflie"), quadsmc.Config.preset("crazyflie"), frame="nwu")
    with pytest.raises(ValueError, match="vehicle preset 'x500' is unknown"):
        quadsmc.Vehicle.preset("x500")


def test_the_cpp_warnings_reach_python():
    v = quadsmc.Vehicle.preset("crazyflie")
    v.inertia = [1.43e-5, 1.43e-5, 2.89e-5]  # Izz 1 % above Ixx + Iyy, as identified
    with pytest.warns(UserWarning, match="triangle inequality by less than 5 %"):
        v.validate()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        quadsmc.Vehicle.preset("hummingbird").validate()  # no warning for a valid inertia


def test_design_and_check_design_have_the_cpp_defaults():
    v = quadsmc.Vehicle.preset("crazyflie")
    designed = quadsmc.design_config(v)  # 500 Hz, budget mass 0.5, inertia 0.3, wind 2 m/s
    preset = quadsmc.Config.preset("crazyflie")
    assert list(designed.gains.lambda_) == list(preset.gains.lambda_)
    assert quadsmc.check_design(v, designed) is None
    too_fast = quadsmc.design_config(v, control_rate=500)
    too_fast.gains.lambda_ = [x * 10 for x in too_fast.gains.lambda_]
    assert quadsmc.check_design(v, too_fast) is not None


def test_configurations_that_cannot_fly_are_refused_naming_the_rule():
    import quadsmc.sim as quadsmc_sim

    v = quadsmc.Vehicle.preset("crazyflie")
    with pytest.raises(ValueError, match=r"a control rate of at least 9.55 Hz"):
        quadsmc.design_config(v, control_rate=5)
    with pytest.raises(ValueError, match="the wind budget's drag"):
        quadsmc.design_config(v, budget=quadsmc.Budget(wind_speed=50))
    slow = quadsmc.Vehicle.preset("crazyflie")
    slow.rotor.time_constant = 1.0
    with pytest.raises(ValueError, match=r"time_constant at most 0.167 s"):
        quadsmc.design_config(slow)
    idle = quadsmc.Vehicle.preset("crazyflie")
    idle.rotor.speed_min = 2000.0  # above the Crazyflie's hover speed
    with pytest.raises(ValueError, match="at or above a rotor's hover speed"):
        idle.validate()
    with pytest.raises(ValueError, match=r"--dt: 0.001 s is above half the motor time constant"):
        quadsmc_sim.fly(vehicle="crazyflie", motor_time_constant=0.0001, duration=1)
