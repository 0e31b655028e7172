#!/bin/sh
# The same runs give byte-identical CSVs from gcc -O0, gcc -O2 and clang -O2 builds: the paper's
# first-order law on a noisy figure-8, and the Crazyflie's designed super-twisting on a windy circle.
# usage: tests/build_determinism/check.sh [WORK_DIR [QUAD_SIM]]   (run from the source tree; needs clang)
# QUAD_SIM, a quad_sim already built by gcc in Release (-O3), stands in for the gcc -O2 build.
set -eu
work=${1:-build-determinism}
release=${2:-}
mkdir -p "$work"
work=$(cd "$work" && pwd)
run="--traj figure8 --plant rigid --yaw sinusoid --duration 5 --noise-attitude 0.004 --noise-rates 0.01 --wind 0.2,0,0 --seed 11 --mass-error 0.05 --out run.csv"
run_twisting="--vehicle crazyflie --design-gains --law super-twisting --control-rate 500 --traj circle --duration 5 --noise-attitude 0.004 --seed 5 --wind-speed 2,0,0 --mass-error 0.3 --out twisting.csv"
build() {  # name, compiler, flags
  cmake -S . -B "$work/$1" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER="$2" -DCMAKE_CXX_FLAGS="$3" \
    -DQUADSMC_BUILD_TESTS=OFF -DQUADSMC_BUILD_BENCH=OFF -DQUADSMC_INSTALL=OFF > "$work/$1.log"
  cmake --build "$work/$1" --target quad_sim >> "$work/$1.log"
  fly "$1" "$work/$1/apps/quad_sim"
}
fly() {  # name, quad_sim
  mkdir -p "$work/out-$1"
  (cd "$work/out-$1" && "$2" $run 2> summary.txt && "$2" $run_twisting 2> summary_twisting.txt)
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
  for csv in run.csv twisting.csv; do
    if cmp -s "$work/out-gcc-O0/$csv" "$work/out-$other/$csv"; then
      echo "gcc -O0 and $other, $csv: identical ($(grep -c '^[0-9]' "$work/out-$other/$csv") rows)"
    else
      echo "gcc -O0 and $other, $csv: DIFFERENT"; cmp "$work/out-gcc-O0/$csv" "$work/out-$other/$csv" || true
      status=1
    fi
  done
done
exit $status
