#!/bin/sh
# The same run gives a byte-identical CSV from gcc -O0, gcc -O2 and clang -O2 builds.
# usage: tests/build_determinism/check.sh [WORK_DIR [QUAD_SIM]]   (run from the source tree; needs clang)
# QUAD_SIM, a quad_sim already built by gcc in Release (-O3), stands in for the gcc -O2 build.
set -eu
work=${1:-build-determinism}
release=${2:-}
mkdir -p "$work"
work=$(cd "$work" && pwd)
run="--traj figure8 --plant rigid --yaw sinusoid --duration 5 --noise-attitude 0.004 --noise-rates 0.01 --wind 0.2,0,0 --seed 11 --mass-error 0.05 --out run.csv"
build() {  # name, compiler, flags
  cmake -S . -B "$work/$1" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER="$2" -DCMAKE_CXX_FLAGS="$3" \
    -DQUADSMC_BUILD_TESTS=OFF -DQUADSMC_BUILD_BENCH=OFF -DQUADSMC_INSTALL=OFF > "$work/$1.log"
  cmake --build "$work/$1" --target quad_sim >> "$work/$1.log"
  fly "$1" "$work/$1/apps/quad_sim"
}
fly() {  # name, quad_sim
  mkdir -p "$work/out-$1"
  (cd "$work/out-$1" && "$2" $run 2> summary.txt)
}
build gcc-O0 g++ -O0
if [ -n "$release" ]; then
  fly gcc-Release "$(cd "$(dirname "$release")" && pwd)/$(basename "$release")"
  others="gcc-Release clang-O2"
else
  build gcc-O2 g++ -O2
  others="gcc-O2 clang-O2"
fi
build clang-O2 clang++ -O2
status=0
for other in $others; do
  if cmp -s "$work/out-gcc-O0/run.csv" "$work/out-$other/run.csv"; then
    echo "gcc -O0 and $other: identical ($(grep -c '^[0-9]' "$work/out-$other/run.csv") rows)"
  else
    echo "gcc -O0 and $other: DIFFERENT"; cmp "$work/out-gcc-O0/run.csv" "$work/out-$other/run.csv" || true
    status=1
  fi
done
exit $status
