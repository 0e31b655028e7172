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

# Whether this machine lets the test mount a tmpfs of its own (root, or user namespaces).
tmpfs_available() { unshare -rm sh -c 'd=$(mktemp -d) && mount -t tmpfs -o size=64k tmpfs "$d"' 2>/dev/null; }

# run_on_full_tmpfs FREE_KIB OUT ARGS...: a real full disk. In a mount namespace of its own, a
# 1 MiB tmpfs at ./disk is filled but FREE_KIB; there `quad_sim ARGS` runs (its exit status in
# full_rc.txt, stderr in full_err.txt, what it left of OUT.partial in kept/), then the filler is
# removed and `quad_sim ARGS --resume` runs (resume_rc.txt, resume_err.txt, OUT in resumed/).
# The *.toml files of this folder are copied in first.
run_on_full_tmpfs() {
  local free=$1 out=$2
  shift 2
  rm -rf disk kept resumed && mkdir disk kept resumed
  unshare -rm bash -s "$exe" "$free" "$out" "$PWD" "$@" <<'INNER'
exe=$1 free=$2 out=$3 dir=$4
shift 4
mount -t tmpfs -o size=1m tmpfs "$dir/disk" && cd "$dir/disk" || exit 90
for f in "$dir"/*.toml; do [ -e "$f" ] && cp "$f" .; done
avail=$(df -k --output=avail . | tail -n 1)
head -c $(( (avail - free) * 1024 )) /dev/zero >filler 2>/dev/null
"$exe" "$@" 2>"$dir/full_err.txt"
echo $? >"$dir/full_rc.txt"
[ -e "$out.partial" ] && cp "$out.partial" "$dir/kept/"
rm filler
"$exe" "$@" --resume 2>"$dir/resume_err.txt"
echo $? >"$dir/resume_rc.txt"
[ -e "$out" ] && cp "$out" "$dir/resumed/"
exit 0
INNER
  [ $? = 0 ] || fail "could not mount the tmpfs"
}

# expect_full_disk_resumed FREE_KIB OUT SINGLE: what run_on_full_tmpfs left must be a refusal naming
# the full disk and OUT.partial (exit 1), a kept temporary, and a resume (exit 0) to the bytes
# of SINGLE, a single run's OUT. Prints how many finished flights the temporary kept.
expect_full_disk_resumed() {
  local free=$1 out=$2 single=$3
  [ "$(cat full_rc.txt)" = 1 ] || fail "$free KiB free: exit $(cat full_rc.txt), expected 1: $(cat full_err.txt)"
  grep -q "writing $out.partial failed: No space left on device; the finished flights are kept in $out.partial" \
    full_err.txt || fail "$free KiB free: message: $(cat full_err.txt)"
  [ -e "kept/$out.partial" ] || fail "$free KiB free: the temporary is gone"
  [ "$(cat resume_rc.txt)" = 0 ] || fail "$free KiB free: resume exit $(cat resume_rc.txt): $(cat resume_err.txt)"
  cmp -s "resumed/$out" "$single" || fail "$free KiB free: the resumed run differs from a single run"
  local rows
  rows=$(grep -c '^[0-9]' "kept/$out.partial")  # finished flights: a last row without its newline is not one
  [ "$rows" -gt 0 ] && [ -n "$(tail -c 1 "kept/$out.partial")" ] && rows=$((rows - 1))
  echo "$rows"
}
