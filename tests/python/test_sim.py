"""quad_sim from Python: the same bytes as the program for a flight, a batch and a campaign
shard; the same rows whatever the threads; errors that name the option; Ctrl-C."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import quadsmc.sim as sim
from conftest import run_quad_sim

FLIGHT = dict(traj="circle", vehicle="crazyflie", design_gains=True, control_rate=100, duration=3,
              initial_position=(1, 0, 1), log_every=10)


def test_a_flight_is_the_same_bytes_as_quad_sim(quad_sim, tmp_path):
    flight = sim.fly(**FLIGHT)
    run_quad_sim(quad_sim, sim.command_line(**FLIGHT), tmp_path)
    assert flight.csv == (tmp_path / "quad_sim_circle.csv").read_bytes()
    assert flight.complete and not flight.diverged
    assert flight.columns[0] == "t" and len(flight["t"]) == len(flight) > 10
    assert flight.provenance["vehicle.mass"] == "0.027"
    assert flight.summary["steps"] == 3000


def test_a_parameter_dict_is_a_parameter_file(tmp_path):
    (tmp_path / "p.toml").write_text('[vehicle]\npreset = "hummingbird"\nmass = 0.7\n[scenario]\nduration = 1.0\n')
    from_file = sim.fly(config=tmp_path / "p.toml")
    from_dict = sim.fly(params={"vehicle": {"preset": "hummingbird", "mass": 0.7}, "scenario": {"duration": 1.0}})
    assert from_file.data.tobytes() == from_dict.data.tobytes()
    assert from_dict.provenance["vehicle.mass"] == "0.7"


def test_a_batch_is_the_same_bytes_as_quad_sim_whatever_the_threads(quad_sim, tmp_path):
    options = dict(vehicle="crazyflie", design_gains=True, duration=2, mc_mass_error=0.1, mc_wind=0.002)
    one = sim.batch(64, threads=1, **options)
    two = sim.batch(64, threads=2, **options)
    run_quad_sim(quad_sim, sim.command_line(threads=1, **options, batch=64), tmp_path)
    assert one.csv == (tmp_path / "quad_sim_circle_batch.csv").read_bytes()
    assert one["rms_position"].tobytes() == two["rms_position"].tobytes()
    assert len(one) == 64 and one.complete and one.flight_steps == 64 * 2000


def test_a_campaign_shard_is_the_same_bytes_as_quad_sim(quad_sim, source_dir, tmp_path):
    file = os.path.join(source_dir, "data", "campaigns", "paper_robustness.toml")
    table = sim.campaign(file, shard=5, shards=64)
    run_quad_sim(quad_sim, ["campaign", file, "--shard", "5/64", "--out", "shard.csv"], tmp_path)
    assert table.csv == (tmp_path / "shard.csv").read_bytes()
    assert len(table) > 0


def test_invalid_options_raise_value_error_naming_the_option():
    with pytest.raises(ValueError, match="--duration"):
        sim.fly(duration=-1)
    with pytest.raises(ValueError, match="--no-such-option: unknown option"):
        sim.fly(no_such_option=1)
    with pytest.raises(ValueError, match="out is quad_sim's"):
        sim.fly(out="x.csv")
    with pytest.raises(ValueError, match="animate is quad_sim's"):
        sim.fly(animate="x.gif")
    with pytest.raises(ValueError, match="call batch"):
        sim.fly(batch=3)
    with pytest.raises(ValueError, match="config.*params|params.*config"):
        sim.fly(config="a.toml", params={})
    with pytest.raises(TypeError, match="params"):
        sim.fly(params={"vehicle": 3})


def test_progress_reaches_the_caller():
    seen = []
    sim.batch(40, vehicle="crazyflie", design_gains=True, duration=1, progress=lambda d, n: seen.append((d, n)))
    assert seen[-1] == (40, 40)


def test_ctrl_c_stops_a_batch():
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        sim.batch(200000, vehicle="crazyflie", design_gains=True, duration=5)
    assert time.monotonic() - start < 20  # it would take minutes uninterrupted
