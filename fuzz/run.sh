#!/bin/sh
# Runs every libFuzzer target for SECONDS each (default 30) from a copy of the corpus; a crash
# is saved into fuzz/regressions/<target>/ to be kept as a regression input, and fails the run.
# usage: fuzz/run.sh [SECONDS] [BUILD_DIR]      (BUILD_DIR configured with clang and -DQUADSMC_FUZZ=ON)
set -u
seconds=${1:-30}
build=$(cd "${2:-build-fuzz}" && pwd)  # absolute: some targets work in a directory of their own
here=$(cd "$(dirname "$0")" && pwd)
status=0
for t in cli config trajectory controller c_api batch_resume merge campaign campaign_resume; do
  corpus="$build/fuzz-corpus/$t"
  mkdir -p "$corpus" "$here/regressions/$t"
  cp "$here/corpus/$t/"* "$corpus/" 2>/dev/null
  echo "fuzz_$t: $seconds s"
  if ! "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$here/regressions/$t/" "$corpus" > "$build/fuzz-$t.log" 2>&1; then
    echo "fuzz_$t FOUND A FAILURE: see $build/fuzz-$t.log; the input is in fuzz/regressions/$t/"
    tail -30 "$build/fuzz-$t.log"
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/fuzz-$t.log" | tail -2
  fi
done
exit $status
