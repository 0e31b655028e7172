#!/bin/sh
# The Python package's tests. `install`: builds a wheel of the package from this source tree and
# installs it into the virtual environment VENV (the README's first command makes it); its build
# directory is kept in BUILD, so a rebuild is incremental. Any other mode runs that pytest file
# against the installed package.
#   run.sh install SRC BUILD VENV
#   run.sh TEST_FILE SRC BUILD VENV C_API_REPLAY QUAD_SIM
set -eu
mode=$1 src=$2 build=$3 venv=$4
if [ ! -x "$venv/bin/python" ]; then
  echo "no virtual environment at $venv: make it with the README's first command" >&2
  echo "(python3 -m venv .venv && .venv/bin/pip install -r python/requirements-test.txt)" >&2
  exit 1
fi
if [ "$mode" = install ]; then
  # a wheel, as `pip wheel .` makes it, then that wheel installed: what a user of the wheel gets
  rm -rf "$build/python-wheel"
  "$venv/bin/python" -m pip wheel --quiet --no-build-isolation --no-deps --wheel-dir "$build/python-wheel" \
    --config-settings=build-dir="$build/python-build" "$src"
  "$venv/bin/python" -m pip install --quiet --no-deps --force-reinstall "$build"/python-wheel/quadsmc-*.whl
  cd "$build"
  exec "$venv/bin/python" -c "import quadsmc, quadsmc.sim, quadsmc.rotorpy; print('quadsmc', quadsmc.__version__, 'from', quadsmc.__file__)"
fi
cd "$build"
QUADSMC_C_REPLAY=$5 QUAD_SIM=$6 QUADSMC_SOURCE_DIR=$src exec "$venv/bin/python" -m pytest -q -p no:cacheprovider \
  "$src/tests/python/$mode"
