"""What the Python tests share: the programs ctest passes in, and a scratch directory."""
import os
import subprocess

import pytest


def _program(variable):
    path = os.environ.get(variable)
    if not path or not os.access(path, os.X_OK):
        pytest.fail(f"{variable} must name the program (ctest sets it: tests/CMakeLists.txt)")
    return path


@pytest.fixture(scope="session")
def quad_sim():
    return _program("QUAD_SIM")


@pytest.fixture(scope="session")
def c_api_replay():
    return _program("QUADSMC_C_REPLAY")


@pytest.fixture(scope="session")
def source_dir():
    return os.environ.get("QUADSMC_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def run_quad_sim(quad_sim, args, cwd):
    """Runs quad_sim in cwd; returns the completed process (check=True)."""
    return subprocess.run([quad_sim] + args, cwd=cwd, check=True, capture_output=True, text=True)
