#!/usr/bin/env bash
# quad_sim's outputs as a user meets them: what is not a regular file is written and never
# replaced, a symbolic link is followed, a read-only file is left alone, a signal leaves no
# temporary, a killed batch resumes to the same bytes.
#   output_safety.sh QUAD_SIM WORK_DIR CASE [SANITIZED]   exit 0 passed, 77 skipped, else failed
# SANITIZED=ON (an ASan build flies about 40 times slower) makes the killed batches smaller.
set -u
exe=$1 work=$2 case=$3 sanitized=${4:-OFF}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
. "$here/script_helpers.sh"
short=(--duration 1)
long=(--traj circle --duration 600 --log-every 1)   # about 20 s of flying: long enough to be killed

# The killed batches: long enough that a kill after the first flushes (every 0.5 s) lands
# mid-batch on a fast machine, short enough to fly three times under ASan on a slow one.
case $sanitized in ON | on | 1 | TRUE | true) flights=300 ;; *) flights=6000 ;; esac
# The cases that fly a batch three times (two writers, a full disk): a quarter of that under ASan.
case $sanitized in ON | on | 1 | TRUE | true) repeated_flights=200 ;; *) repeated_flights=6000 ;; esac

# Waits until FILE exists and holds at least BYTES bytes (at most 240 s: it returns as soon
# as the file is there, so only a slow or sanitized build waits long).
wait_for() {
  for _ in $(seq 2400); do
    [ -f "$1" ] && [ "$(stat -c %s "$1")" -ge "${2:-1}" ] && return 0
    sleep 0.1
  done
  fail "$1 never reached ${2:-1} bytes"
}

case $case in
device_node)
  [ "$(id -u)" = 0 ] || skip "making a device node needs root"
  mknod null c 1 3 || skip "mknod refused here"
  "$exe" "${short[@]}" --out null 2>err.txt || fail "exit $?: $(cat err.txt)"
  [ -c null ] || fail "the device node was replaced: $(ls -l null)"
  [ "$(ls -A | sort | tr '\n' ' ')" = "err.txt null " ] || fail "files left: $(ls -A)" ;;
dev_full_stdout)
  [ -w /dev/full ] || skip "no /dev/full"
  "$exe" "${short[@]}" --out - >/dev/full 2>err.txt
  rc=$?
  [ $rc = 1 ] || fail "exit $rc, expected 1"
  grep -q -- "--out: writing standard output failed: No space left on device" err.txt || fail "message: $(cat err.txt)" ;;
fifo)
  mkfifo pipe || skip "mkfifo refused here"
  cat pipe >received.txt &
  reader=$!
  "$exe" "${short[@]}" --out pipe 2>err.txt || fail "exit $?: $(cat err.txt)"
  wait $reader
  [ -p pipe ] || fail "the FIFO was replaced"
  tail -n 1 received.txt | grep -q "^# complete: 1001 rows$" || fail "the reader did not get the rows" ;;
dev_stdout)
  [ -e /dev/stdout ] || skip "no /dev/stdout"
  "$exe" "${short[@]}" --out /dev/stdout 2>err.txt | tail -n 1 >piped.txt
  grep -q "^# complete: 1001 rows$" piped.txt || fail "through a pipe: $(cat piped.txt err.txt)"
  "$exe" "${short[@]}" --out /dev/stdout >redirected.txt 2>err.txt || fail "exit $?: $(cat err.txt)"
  tail -n 1 redirected.txt | grep -q "^# complete: 1001 rows$" || fail "redirected to a file: $(tail -n 1 redirected.txt)"
  [ "$(ls -A | sort | tr '\n' ' ')" = "err.txt piped.txt redirected.txt " ] || fail "files left: $(ls -A)" ;;
symlink)
  echo old >target.csv
  ln -s target.csv link.csv
  "$exe" "${short[@]}" --out link.csv 2>err.txt || fail "exit $?: $(cat err.txt)"
  [ -L link.csv ] || fail "the link was replaced by a file"
  tail -n 1 target.csv | grep -q "^# complete: 1001 rows$" || fail "the link's target does not hold the run" ;;
readonly)
  echo precious >kept.csv
  chmod 444 kept.csv
  "$exe" "${short[@]}" --out kept.csv 2>err.txt
  rc=$?
  [ $rc = 2 ] || fail "exit $rc, expected 2"
  grep -q -- "--out: kept.csv exists and is read-only" err.txt || fail "message: $(cat err.txt)"
  [ "$(cat kept.csv)" = precious ] || fail "the read-only file was changed"
  [ ! -e kept.csv.partial ] || fail "a temporary was left" ;;
umask)
  (umask 027 && "$exe" "${short[@]}" --out run.csv 2>err.txt) || fail "exit $?"
  [ "$(stat -c %a run.csv)" = 640 ] || fail "mode $(stat -c %a run.csv), expected 640 from umask 027" ;;
signal_INT | signal_TERM | signal_HUP)
  sig=${case#signal_}
  "$exe" "${long[@]}" --out run.csv 2>err.txt &
  pid=$!
  wait_for run.csv.partial 100000
  kill -s "$sig" $pid
  wait $pid
  rc=$?
  [ $rc = $((128 + $(kill -l "$sig"))) ] || fail "exit $rc after SIG$sig"
  [ ! -e run.csv.partial ] && [ ! -e run.csv ] || fail "files left after SIG$sig: $(ls)" ;;
sigpipe)
  "$exe" "${short[@]}" --out - 2>err.txt | head -n 1 >/dev/null
  rc=${PIPESTATUS[0]}
  [ $rc = 141 ] || [ $rc = 0 ] || fail "exit $rc, expected 141 (SIGPIPE) or 0 (all written before head closed)"
  "$exe" "${long[@]}" --out - 2>err.txt | head -n 1 >/dev/null
  rc=${PIPESTATUS[0]}
  [ $rc = 141 ] || fail "exit $rc after the reader closed, expected 141" ;;
orphan)
  echo "cut mid-li" >run.csv.partial
  "$exe" "${short[@]}" --out run.csv 2>err.txt
  rc=$?
  [ $rc = 2 ] || fail "exit $rc, expected 2"
  grep -q "run.csv.partial is there: a run writing run.csv was killed; remove it" err.txt || fail "message: $(cat err.txt)"
  [ "$(cat run.csv.partial)" = "cut mid-li" ] || fail "the orphan was changed" ;;
batch_resume)
  batch=(--batch $flights --duration 2 --mc-mass-error 0.1 --mc-wind 0.1 --seed 3 --out b.csv)
  mkdir whole && (cd whole && "$exe" "${batch[@]}" --threads 2 2>err.txt) || fail "uninterrupted batch failed"
  "$exe" "${batch[@]}" --threads 2 2>err.txt &
  pid=$!
  wait_for b.csv.partial 3000
  kill -KILL $pid
  wait $pid 2>/dev/null
  rows=$(grep -c '^[0-9]' b.csv.partial)
  [ -n "$(tail -c 1 b.csv.partial)" ] && rows=$((rows - 1))  # a row the kill cut is flown again
  [ "$rows" -gt 0 ] && [ "$rows" -lt $flights ] || fail "$rows rows kept by the killed batch"
  "$exe" "${batch[@]}" 2>err.txt
  [ $? = 2 ] || fail "a new run over the killed one's temporary must be refused"
  grep -q "continues with --resume" err.txt || fail "message: $(cat err.txt)"
  cp b.csv.partial kept.partial
  "$exe" "${batch[@]}" --mc-inertia-error 0.1 --resume 2>err.txt
  [ $? = 2 ] && grep -q "not a batch of these parameters" err.txt || fail "a resume with other parameters must be refused: $(cat err.txt)"
  cmp b.csv.partial kept.partial || fail "a refused resume changed or removed the killed batch's flights"
  "$exe" "${batch[@]}" --threads 1 --resume 2>err.txt || fail "resume failed: $(cat err.txt)"
  grep -q "resumed: $rows flights were kept, $((flights - rows)) flown now" err.txt || fail "resume summary: $(cat err.txt)"
  cmp b.csv whole/b.csv || fail "the resumed batch differs from the uninterrupted one"
  [ ! -e b.csv.partial ] || fail "the temporary is left after the resume" ;;
batch_signal)
  "$exe" --batch $flights --duration 2 --out b.csv 2>err.txt &
  pid=$!
  wait_for b.csv.partial 3000
  kill -TERM $pid
  wait $pid
  rc=$?
  [ $rc = 143 ] || fail "exit $rc after SIGTERM"
  grep -q "the finished flights are kept in .*b.csv.partial" err.txt || fail "message: $(cat err.txt)"
  [ ! -e b.csv ] || fail "an interrupted batch left a file that looks complete"
  grep -q '^[0-9]' b.csv.partial || fail "no finished flight was kept" ;;
failed_readonly)
  echo precious >run.FAILED.csv
  chmod 444 run.FAILED.csv
  "$exe" --plant rigid --disturbance-torque 2,0,0 --max-tracking-tilt 3 --out run.csv 2>err.txt
  rc=$?
  [ $rc = 1 ] || fail "exit $rc, expected 1: $(cat err.txt)"
  grep -q "run.FAILED.csv exists and is read-only .* the rows are kept in .*run.csv.partial" err.txt ||
    fail "message: $(cat err.txt)"
  [ "$(cat run.FAILED.csv)" = precious ] || fail "the read-only FAILED file was replaced"
  grep -q "^# FAILED at t = " run.csv.partial || fail "the failed run's rows are gone" ;;
two_writers)
  # one writer at a time on a batch's output: a second run, a --resume while the first runs, and
  # two --resume of a killed batch at once; what is left is the bytes of a single run
  batch=(--batch $repeated_flights --duration 2 --mc-mass-error 0.1 --seed 5 --out b.csv)
  mkdir whole && (cd whole && "$exe" "${batch[@]}" 2>err.txt) || fail "uninterrupted batch failed"
  "$exe" "${batch[@]}" 2>first.txt &
  pid=$!
  wait_for b.csv.partial 3000
  "$exe" "${batch[@]}" --resume 2>err.txt
  rc=$?
  [ $rc = 2 ] && grep -q "b.csv.partial is being written by another run (process $pid on host $(uname -n))" err.txt ||
    fail "a --resume beside the running batch: exit $rc: $(cat err.txt)"
  "$exe" "${batch[@]}" 2>err.txt
  rc=$?
  [ $rc = 2 ] && grep -q "being written by another run (process $pid on host $(uname -n))" err.txt ||
    fail "a second run beside the running batch: exit $rc: $(cat err.txt)"
  kill -0 $pid 2>/dev/null || fail "the batch ended before the second writers were tried: a faster machine needs more flights"
  wait $pid || fail "the first batch failed: $(cat first.txt)"
  cmp b.csv whole/b.csv || fail "the batch differs from a single run"
  [ ! -e b.csv.partial.writer ] || fail "the writer's note outlived the run"
  mkdir killed && cd killed || fail "mkdir"
  "$exe" "${batch[@]}" 2>err.txt &
  pid=$!
  wait_for b.csv.partial 3000
  kill -KILL $pid
  wait $pid 2>/dev/null
  "$exe" "${batch[@]}" --resume 2>one.txt &
  one=$!
  "$exe" "${batch[@]}" --resume 2>two.txt &
  two=$!
  wait $one
  rc_one=$?
  wait $two
  rc_two=$?
  [ "$rc_one,$rc_two" = "0,2" ] || [ "$rc_one,$rc_two" = "2,0" ] ||
    fail "two resumes at once: exits $rc_one and $rc_two: $(cat one.txt two.txt)"
  cat one.txt two.txt | grep -q "being written by another run (process " || fail "message: $(cat one.txt two.txt)"
  cmp b.csv ../whole/b.csv || fail "the resumed batch differs from a single run" ;;
flight_two_writers)
  # one writer at a time on a single flight's output too
  "$exe" --duration 3000 --log-every 1000 --out f.csv 2>first.txt &
  pid=$!
  wait_for f.csv.partial
  "$exe" --duration 1 --out f.csv 2>err.txt
  rc=$?
  [ $rc = 2 ] && grep -qF "f.csv.partial is being written by another run (process $pid on host $(uname -n))" err.txt ||
    fail "a second flight on the same output: exit $rc: $(cat err.txt)"
  kill -0 $pid 2>/dev/null || fail "the first flight ended before the second was tried"
  kill -TERM $pid
  wait $pid 2>/dev/null
  [ ! -e f.csv.partial ] && [ ! -e f.csv.partial.writer ] || fail "the interrupted flight left its temporary or note" ;;
bad_resume_rows)
  # a temporary is untrusted input: every row --resume keeps must be one the batch could have
  # written; anything else is refused (exit 2) naming the line and the field, and left as it is
  batch=(--batch 20 --duration 1 --mc-mass-error 0.1 --seed 4 --out b.csv)
  mkdir whole && (cd whole && "$exe" "${batch[@]}" 2>err.txt) || fail "the batch failed"
  head -n -1 whole/b.csv >good.partial   # all its rows, no complete line: what a kill at the end leaves
  first=$(grep -n '^0,' good.partial | cut -d: -f1)
  refused_resume() { expect_refused_resume "$1" "$2" good.partial b.csv -- "${batch[@]}" --resume; }
  refused_resume "b.csv.partial:$((first + 3)): field rms_position" 'NR == first + 3 { $7 = "abc" } { print }'
  refused_resume "b.csv.partial:$((first + 1)): field mass_error" 'NR == first + 1 { $3 = "0.5" } { print }'
  refused_resume "field steps" 'NR == first + 2 { $12 = "-4" } { print }'
  refused_resume "field rms_position" 'NR == first + 2 { $7 = "1e999" } { print }'
  refused_resume "field flight" 'NR == first + 2 { $1 = "7" } { print }'
  refused_resume "field failure_time" 'NR == first { $14 = "0.5" } { print }'
  refused_resume "a row beyond the batch's 20 flights" '{ print } END { print "20,1,0,0,0,0,0,0,0,0,0,1000,0,0" }'
  cp good.partial b.csv.partial
  "$exe" "${batch[@]}" --resume 2>err.txt || fail "the good temporary: $(cat err.txt)"
  cmp b.csv whole/b.csv || fail "the resumed batch differs" ;;
fifo_no_reader)
  mkfifo pipe || skip "mkfifo refused here"
  start=$(date +%s)
  timeout 60 "$exe" "${short[@]}" --out pipe 2>err.txt
  rc=$?
  [ $rc = 2 ] || fail "exit $rc with no reader on the FIFO, expected 2 (124: it blocked)"
  grep -q -- "--out: no process reads the FIFO pipe (waited 10 s)" err.txt || fail "message: $(cat err.txt)"
  [ $(( $(date +%s) - start )) -lt 30 ] || fail "it waited more than the 10 s it says"
  [ -p pipe ] || fail "the FIFO was replaced" ;;
plot_child)
  # SIGTERM while gnuplot draws ends gnuplot too (a stand-in gnuplot that records its pid and waits)
  mkdir bin
  printf '#!/bin/sh\necho $$ >"%s/gnuplot.pid"\nexec sleep 60\n' "$PWD" >bin/gnuplot
  chmod +x bin/gnuplot
  PATH="$PWD/bin:$PATH" "$exe" "${short[@]}" --out run.csv --plot figs 2>err.txt &
  pid=$!
  wait_for gnuplot.pid 1
  kill -TERM $pid
  wait $pid
  rc=$?
  [ $rc = 143 ] || fail "exit $rc after SIGTERM, expected 143: $(cat err.txt)"
  child=$(cat gnuplot.pid)
  for _ in $(seq 50); do kill -0 "$child" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$child" 2>/dev/null; then kill -KILL "$child"; fail "gnuplot (pid $child) outlived quad_sim"; fi ;;
full_disk)
  # a full disk mid-batch: the finished flights stay in the temporary, and once there is room
  # --resume completes it to a single run's bytes. A file-size limit stands in for the full
  # disk (writes past 16 KiB, about 100 rows, fail with EFBIG, SIGXFSZ ignored): no mount needed.
  batch=(--batch $repeated_flights --duration 2 --mc-mass-error 0.1 --seed 9 --out b.csv)
  mkdir whole && (cd whole && "$exe" "${batch[@]}" 2>err.txt) || fail "uninterrupted batch failed"
  (trap '' XFSZ; ulimit -f 16; exec "$exe" "${batch[@]}") 2>err.txt
  rc=$?
  [ $rc = 1 ] || fail "exit $rc on a full disk, expected 1: $(cat err.txt)"
  grep -q "writing .*b.csv.partial failed: File too large; the finished flights are kept in .*b.csv.partial" err.txt ||
    fail "message: $(cat err.txt)"
  [ ! -e b.csv ] || fail "a batch that could not be written left a file that looks complete"
  [ "$(grep -c '^[0-9]' b.csv.partial)" -gt 10 ] || fail "the finished flights are gone"
  "$exe" "${batch[@]}" --resume 2>err.txt || fail "resume once there is room: $(cat err.txt)"
  cmp b.csv whole/b.csv || fail "the resumed batch differs from a single run" ;;
full_tmpfs)
  # a real full disk (a tmpfs of the test's own), filled at several points of the batch: in its
  # header, after some rows. No finished flight is lost: the temporary is kept, and once there is
  # room --resume flies only the rest, to a single run's bytes
  tmpfs_available || skip "this machine lets no test mount a tmpfs (neither root nor user namespaces)"
  batch=(--batch 400 --duration 1 --mc-mass-error 0.1 --seed 9 --out b.csv)
  mkdir whole && (cd whole && "$exe" "${batch[@]}" 2>err.txt) || fail "uninterrupted batch failed"
  kept_some=0
  for free in 0 4 8 16 24; do
    run_on_full_tmpfs $free b.csv "${batch[@]}"
    rows=$(expect_full_disk_resumed $free b.csv whole/b.csv) || { echo "$rows"; exit 1; }
    if [ "$rows" -gt 0 ]; then
      kept_some=1
      grep -q "resumed: $rows flights were kept" resume_err.txt || fail "$free KiB free: $rows rows kept: $(cat resume_err.txt)"
    fi
  done
  [ $kept_some = 1 ] || fail "no size left the disk full after some finished flights" ;;
*) fail "unknown case $case" ;;
esac
echo "passed: $case"
