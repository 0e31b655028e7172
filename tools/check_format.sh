#!/bin/sh
# Checks (or, with --fix, applies) .clang-format on the project's C++ sources. The C sources,
# the Crazyflie app and the bare-metal firmware keep their own conventions.
# usage: tools/check_format.sh [--fix]     (run from the source tree; needs clang-format 14)
set -eu
files=$(git ls-files '*.cpp' '*.hpp' | grep -v '^examples/crazyflie/' | grep -v '^firmware/')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i $files
else
  clang-format --dry-run --Werror $files
  echo "$(echo "$files" | wc -l) C++ files follow .clang-format"
fi
