# Helpers of the program's test scripts (sourced; they set exe before).

fail() { echo "FAILED: $*"; exit 1; }
skip() { echo "SKIPPED: $*"; exit 77; }

# expect_refused_resume MESSAGE AWK_PROGRAM GOOD OUT -- ARGS...: OUT.partial is GOOD edited by
# AWK_PROGRAM (awk -F, with `first` the line of flight 0); quad_sim ARGS (a --resume) must exit 2
# naming MESSAGE, leave the temporary as it was and write no OUT.
expect_refused_resume() {
  local message=$1 program=$2 good=$3 out=$4
  shift 5
  awk -F, -v OFS=, -v first="$first" "$program" "$good" >"$out.partial"
  cp "$out.partial" before.partial
  "$exe" "$@" >out.txt 2>err.txt
  local rc=$?
  [ $rc = 2 ] || fail "exit $rc for '$program', expected 2: $(cat err.txt)"
  grep -qF -- "$message" err.txt || fail "message for '$program': $(cat err.txt), expected '$message'"
  cmp "$out.partial" before.partial || fail "a refused resume changed the temporary"
  [ ! -e "$out" ] || fail "a refused resume wrote $out"
}
