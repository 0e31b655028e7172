#!/bin/sh
# The Python package's tests. `install`: builds the package from this source tree and installs it
# into the virtual environment VENV (the README's first command makes it), as `pip install .`
# does; the build directory is kept in BUILD so that a rebuild is incremental. Any other mode
# runs that pytest file against the installed package.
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
  exec "$venv/bin/python" -m pip install --quiet --no-build-isolation --no-deps --force-reinstall \
    --config-settings=build-dir="$build/python-build" "$src"
fi
cd "$build"
QUADSMC_C_REPLAY=$5 QUAD_SIM=$6 QUADSMC_SOURCE_DIR=$src exec "$venv/bin/python" -m pytest -q -p no:cacheprovider \
  "$src/tests/python/$mode"
