#!/usr/bin/env bash
# Campaigns as a user runs them: any split into shards, on any thread count, merges to the bytes of
# a single run; a killed shard resumes to the same bytes; bad campaign files and bad merges are
# refused with exit 2, a message, and no output.
#   campaign_test.sh QUAD_SIM WORK_DIR CASE [SANITIZED]   exit 0 passed, 77 skipped, else failed
set -u
exe=$1 work=$2 case=$3 sanitized=${4:-OFF}
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
. "$here/script_helpers.sh"

cp "$here/small_campaign.toml" small.toml  # 30 flights of 1 s

# Expects exit 2, MESSAGE on stderr and no file of the run: refused.sh MESSAGE ARGS...
refused() {
  local message=$1
  shift
  "$exe" "$@" >out.txt 2>err.txt
  local rc=$?
  [ $rc = 2 ] || fail "exit $rc (expected 2) for: $* ($(cat err.txt))"
  grep -qF -- "$message" err.txt || fail "message for $*: $(cat err.txt), expected '$message'"
  ls -A | grep -E "\.partial$|^result\.csv$|^merged\.csv$" && fail "a file was left by: $*"
  return 0
}

case $case in
shards_identical)
  "$exe" campaign small.toml --threads 1 --out whole.csv 2>err.txt || fail "single run: $(cat err.txt)"
  grep -q "engine: .* lanes, .* flights per packet" err.txt || fail "the summary names no lanes engine: $(cat err.txt)"
  # the flights flown one by one give the bytes of the lanes
  "$exe" campaign small.toml --threads 2 --engine scalar --out scalar.csv 2>err.txt || fail "scalar run: $(cat err.txt)"
  grep -q "engine: scalar (0 of 30 flights flown in lanes)" err.txt || fail "scalar summary: $(cat err.txt)"
  cmp whole.csv scalar.csv || fail "the scalar engine's flights differ from the lanes'"
  "$exe" merge --out merged_1.csv whole.csv >/dev/null 2>err.txt || fail "merge of one: $(cat err.txt)"
  for k in 3 4; do
    threads=$(( k == 3 ? 2 : 3 ))
    shards=()
    for ((i = 0; i < k; i++)); do
      "$exe" campaign small.toml --shard $i/$k --threads $threads --out shard_${i}of$k.csv 2>err.txt || fail "shard $i/$k: $(cat err.txt)"
      shards+=(shard_${i}of$k.csv)
    done
    # the order the shards are given in does not matter
    "$exe" merge --out merged_$k.csv $(printf '%s\n' "${shards[@]}" | sort -r) >summary_$k.txt 2>err.txt || fail "merge of $k: $(cat err.txt)"
    cmp merged_1.csv merged_$k.csv || fail "$k shards on $threads threads do not give the single run's bytes"
  done
  [ "$(grep -vc '^#' merged_1.csv)" = 31 ] || fail "merged rows: $(grep -vc '^#' merged_1.csv) (30 flights and the column line)"
  tail -n 1 merged_1.csv | grep -q "^# complete: 30 rows$" || fail "last line: $(tail -n 1 merged_1.csv)"
  grep -q "30 flights of campaign" summary_4.txt || fail "summary: $(cat summary_4.txt)" ;;
report)
  "$exe" campaign small.toml --out whole.csv 2>err.txt || fail "run: $(cat err.txt)"
  "$exe" merge --report report whole.csv >summary.txt 2>err.txt || fail "merge: $(cat err.txt)"
  for f in points.csv worst.csv summary.txt cdf_rms.png error_vs_parameter.png failure_map.png; do
    [ -s report/$f ] || fail "report/$f missing"
  done
  [ "$(wc -l <report/points.csv)" = 7 ] || fail "points.csv: $(wc -l <report/points.csv) lines, expected 6 points and a header"
  # the report is a function of the shards: a second merge writes the same bytes (no timing in it)
  "$exe" merge --report report2 whole.csv >summary2.txt 2>err.txt || fail "second merge: $(cat err.txt)"
  for f in points.csv worst.csv summary.txt cdf.csv heatmap.csv influence.csv; do
    cmp report/$f report2/$f || fail "report/$f differs between two merges of the same shard"
  done
  cmp summary.txt summary2.txt || fail "the merge's standard output differs between two merges"
  # the worst flight's command replays it alone: the same flight, so the same RMS as its row
  replay=$(sed -n 2p report/worst.csv | awk -F, '{print $NF}')
  flight=$(sed -n 2p report/worst.csv | cut -d, -f1)
  row_rms=$(sed -n 2p report/worst.csv | awk -F, '{print $(NF-3)}')
  ${replay/quad_sim/$exe} 2>replay.txt
  rc=$?
  [ $rc = 0 ] || [ $rc = 3 ] || fail "replay exit $rc: $(cat replay.txt)"
  [ -s "flight_$flight.csv" ] || [ -s "flight_$flight.FAILED.csv" ] || fail "the replay wrote no CSV"
  if grep -q "position error" replay.txt; then
    grep -qF "RMS $row_rms m" replay.txt || fail "replay of flight $flight: RMS $row_rms expected: $(cat replay.txt)"
  fi ;;
resume)
  # 240 flights, killed after 20; flights of 2 s under sanitizers (a minute and a half of ASan at 4 s)
  case $sanitized in ON | on | 1 | TRUE | true) seconds=2.0 ;; *) seconds=4.0 ;; esac
  sed "s/duration = 1.0/duration = $seconds/; s/flights = 5/flights = 40/" small.toml >long.toml
  "$exe" campaign long.toml --threads 2 --out whole.csv 2>err.txt || fail "run: $(cat err.txt)"
  "$exe" campaign long.toml --threads 2 --out killed.csv 2>err.txt &
  pid=$!
  # kill once 20 flights are written (at most 240 s: a sanitized build on a slow machine)
  for _ in $(seq 4800); do
    [ -f killed.csv.partial ] && [ "$(grep -vc '^#' killed.csv.partial)" -gt 20 ] && break
    sleep 0.05
  done
  [ -f killed.csv ] && fail "the shard finished before it could be killed"
  kill -9 $pid
  wait $pid 2>/dev/null
  [ -f killed.csv ] && fail "a killed shard left a file that looks complete"
  [ -f killed.csv.partial ] || fail "the killed shard's rows are gone"
  kept=$(grep -vc '^#' killed.csv.partial)
  "$exe" campaign long.toml --threads 1 --out killed.csv --resume 2>err.txt || fail "resume: $(cat err.txt)"
  [ -f killed.csv.partial ] && fail "the temporary is still there after the resume"
  cmp whole.csv killed.csv || fail "the resumed shard differs from an uninterrupted one (it kept $kept rows)" ;;
bad_files)
  sed 's/distribution = "uniform"/distribution = "lognormal"/' small.toml >bad1.toml
  refused 'distribution: expected "uniform" (low, high) or "normal" (mean, sigma), got '"'"'lognormal'"'" campaign bad1.toml --out result.csv
  sed 's/values = \[2.0, 4.0\]/values = []/' small.toml >bad2.toml
  refused "values: expected a non-empty array of numbers (an empty grid flies nothing)" campaign bad2.toml --out result.csv
  sed 's/flights = 5/flights = -3/' small.toml >bad3.toml
  refused "campaign.flights: expected a whole number in [1, 100000000], got -3" campaign bad3.toml --out result.csv
  refused "--shard: expected I/K with K in [1, 1000000] and 0 <= I < K, got '4/4'" campaign small.toml --shard 4/4 --out result.csv
  sed 's/key = "plant.mass_error"/key = "plant.mass_eror"/' small.toml >bad4.toml
  refused "'plant.mass_eror' is not a quad_sim parameter" campaign bad4.toml --out result.csv
  sed 's/low = -0.2/low = -0.95/' small.toml >bad5.toml
  refused "plant.mass_error: the bound -0.95 is outside the option's range" campaign bad5.toml --out result.csv
  sed '/^\[campaign\]/,$d' small.toml >bad6.toml
  refused "no [campaign] table" campaign bad6.toml --out result.csv
  # 64 sweeps of 2 values: 2^64 points would overflow the grid's size
  cp small.toml bad7.toml
  for i in $(seq 64); do printf '[[campaign.sweep]]\nkeys = ["gains.k[3]"]\nvalues = [1.0, 2.0]\n' >>bad7.toml; done
  refused "times flights gives more than 1e12 flights" campaign bad7.toml --out result.csv
  printf '[[campaign.sweep]]\nkeys = ["gains.k[2]"]\nvalues = [3.0]\n' >>small.toml.twice && cat small.toml small.toml.twice >bad8.toml
  refused "gains.k[2] is swept (campaign.sweep gains.k[2]) and also swept" campaign bad8.toml --out result.csv
  printf '[[campaign.sweep]]\nkeys = ["plant.mass_error"]\nvalues = [0.1]\n' >>bad9.toml && cat small.toml bad9.toml >bad10.toml
  refused "plant.mass_error is swept (campaign.sweep plant.mass_error) and also drawn" campaign bad10.toml --out result.csv
  # a batch's spread and how to run are not what a flight flies: not drawn nor swept
  sed 's/key = "plant.mass_error"/key = "batch.mass_error_sigma"/' small.toml >bad12.toml
  refused "'batch.mass_error_sigma' is not a parameter of a flight" campaign bad12.toml --out result.csv
  # a 1e9-point grid of 1 s flights: 1e12 physics steps, beyond the default budget of a --batch
  sed 's/flights = 5/flights = 100000000/' small.toml >bad11.toml
  refused "more than max_steps 1000000000 ([output] max_steps raises it)" campaign bad11.toml --out result.csv ;;
bad_merges)
  "$exe" campaign small.toml --shard 0/2 --out a.csv 2>/dev/null || fail "shard 0"
  "$exe" campaign small.toml --shard 1/2 --out b.csv 2>/dev/null || fail "shard 1"
  sed 's/seed = 11/seed = 12/' small.toml >other.toml
  "$exe" campaign other.toml --shard 1/2 --out c.csv 2>/dev/null || fail "other campaign"
  refused "is a shard of another campaign" merge --out merged.csv a.csv c.csv
  # a shard of another version is refused naming the versions
  sed '1s/(quadsmc [^)]*)/(quadsmc 0.0.1)/' b.csv >old.csv
  refused "written by quadsmc 0.0.1) than a.csv (" merge --out merged.csv a.csv old.csv
  version=$(sed -n '1s/.*(quadsmc \([^)]*\)).*/\1/p' a.csv)
  [ -n "$version" ] && grep -qF "written by quadsmc $version)" err.txt || fail "the versions are not named: $(cat err.txt)"
  refused "15 of 30 flights missing: 15 to 29 (a shard not given?)" merge --out merged.csv a.csv
  refused "flight 0 appears twice: in a.csv and in a.csv" merge --out merged.csv a.csv a.csv b.csv
  head -n -3 b.csv >cut.csv
  refused "cut.csv is incomplete" merge --out merged.csv a.csv cut.csv
  # shards are untrusted input: rows a campaign could not have written are refused, naming the field
  awk -F, -v OFS=, '/^[0-9]/ && ++n == 2 { $2 = "-1" } { print }' b.csv >neg.csv
  refused "field point of" merge --out merged.csv a.csv neg.csv
  awk -F, -v OFS=, '/^[0-9]/ && ++n == 3 { $7 = "nan" } { print }' b.csv >nan.csv
  refused "field rms_position of" merge --out merged.csv a.csv nan.csv
  awk -F, -v OFS=, '/^[0-9]/ && ++n == 1 { $1 = "3" } { print }' b.csv >outside.csv
  refused "field flight of" merge --out merged.csv a.csv outside.csv
  awk -F, -v OFS=, '/^flight,/ || /^[0-9]/ { $0 = $0 ",extra" } { print }' b.csv >extra.csv
  refused "its columns are not those of a.csv: a shard of another campaign or version (this shard: quadsmc " merge --out merged.csv a.csv extra.csv
  sed 's/^\(# campaign [0-9a-f]*\): 30 flights/\1: 999999999999 flights/' a.csv >huge.csv
  refused "999999999984 of 999999999999 flights missing: 15 to 999999999998" merge --out merged.csv huge.csv
  # a shard line's numbers are untrusted too: the last flight at the int64 limit is refused, not overflowed
  sed 's/^# shard 1\/2: flights 15 to 29$/# shard 1\/2: flights 15 to 9223372036854775807/' b.csv >endless.csv
  refused "a bad shard line (0 <= I < K <= 1000000, 0 <= B <= E < 1e12)" merge --out merged.csv a.csv endless.csv
  sed 's/^# shard 1\/2:/# shard 2\/2:/' b.csv >index.csv
  refused "a bad shard line (0 <= I < K <= 1000000" merge --out merged.csv a.csv index.csv
  cp a.csv a.kept
  refused "--out: a.csv is the shard a.csv: the merge writes a new file and never replaces its inputs" \
    merge --out a.csv a.csv b.csv
  ln -s a.csv link.csv
  refused "is the shard a.csv" merge --out link.csv a.csv b.csv
  cmp a.csv a.kept || fail "a refused merge changed its input"
  "$exe" merge --out merged.csv a.csv b.csv >/dev/null 2>err.txt || fail "the good merge: $(cat err.txt)" ;;
bad_resume_rows)
  # a shard's temporary is untrusted input: a kept row must be one the campaign could have written
  "$exe" campaign small.toml --out whole.csv 2>err.txt || fail "single run: $(cat err.txt)"
  head -n -1 whole.csv >good.partial
  first=$(grep -n '^0,' good.partial | cut -d: -f1)
  refused_resume() { expect_refused_resume "$1" "$2" good.partial r.csv -- campaign small.toml --out r.csv --resume; }
  refused_resume "r.csv.partial:$((first + 2)): field plant.mass_error" 'NR == first + 2 { $5 = "0.1" } { print }'
  refused_resume "r.csv.partial:$((first + 4)): field rms_position" 'NR == first + 4 { $7 = "x" } { print }'
  refused_resume "field point" 'NR == first + 1 { $2 = "-3" } { print }'
  refused_resume "field lambda_xyz" 'NR == first { $3 = "2.5" } { print }'
  refused_resume "field outcome" 'NR == first + 5 { $NF = "great" } { print }'
  refused_resume "field the number of fields" 'NR == first + 5 { $0 = $0 ",1" } { print }'
  refused_resume "a row beyond the shard's last flight 29" '{ print } END { print "30,0,2,2,0,0,0,0,0,0,1000,ok" }'
  refused_resume "its column line is not this campaign's" 'NR == first - 1 { $3 = "lambda_xy" } { print }'
  cp good.partial r.csv.partial
  "$exe" campaign small.toml --out r.csv --resume 2>err.txt || fail "the good temporary: $(cat err.txt)"
  tail -n +1 r.csv | grep -v '^# file: ' >a.txt; grep -v '^# file: ' whole.csv >b.txt
  cmp a.txt b.txt || fail "the resumed shard differs" ;;
full_disk)
  # a full disk mid-shard (a 5 KiB file-size limit: EFBIG, SIGXFSZ ignored) keeps its flights;
  # --resume then completes the shard to a single run's bytes
  "$exe" campaign small.toml --out whole.csv 2>err.txt || fail "single run: $(cat err.txt)"
  mkdir full && cd full && cp ../small.toml . || fail "mkdir"
  (trap '' XFSZ; ulimit -f 5; exec "$exe" campaign small.toml --out whole.csv) 2>err.txt
  rc=$?
  [ $rc = 1 ] || fail "exit $rc on a full disk, expected 1: $(cat err.txt)"
  grep -q "whole.csv.partial failed: File too large; the finished flights are kept in whole.csv.partial" err.txt ||
    fail "message: $(cat err.txt)"
  [ ! -e whole.csv ] || fail "a shard that could not be written left a file that looks complete"
  [ "$(grep -vc '^#' whole.csv.partial)" -gt 3 ] || fail "the finished flights are gone"
  "$exe" campaign small.toml --out whole.csv --resume 2>err.txt || fail "resume once there is room: $(cat err.txt)"
  cmp whole.csv ../whole.csv || fail "the resumed shard differs from a single run" ;;
full_tmpfs)
  # a real full disk (a tmpfs of the test's own), filled at several points of the shard: in its
  # header, after some rows; once there is room --resume completes it to a single run's bytes
  tmpfs_available || skip "this machine lets no test mount a tmpfs (neither root nor user namespaces)"
  sed "s/flights = 5/flights = 40/" small.toml >long.toml && rm small.toml
  "$exe" campaign long.toml --out whole.csv 2>err.txt || fail "single run: $(cat err.txt)"
  mkdir single && mv whole.csv single/
  kept_some=0
  for free in 0 4 8 16; do
    run_on_full_tmpfs $free whole.csv campaign long.toml --out whole.csv
    rows=$(expect_full_disk_resumed $free whole.csv single/whole.csv) || { echo "$rows"; exit 1; }
    [ "$rows" -gt 0 ] && kept_some=1
  done
  [ $kept_some = 1 ] || fail "no size left the disk full after some finished flights" ;;
two_writers)
  # one writer at a time on a shard: a --resume beside the running shard is refused naming the
  # process and host, and the shard is the bytes of a single run
  # long enough that the second writer comes while the first runs, short enough under sanitizers
  case $sanitized in ON | on | 1 | TRUE | true) per_point=100 ;; *) per_point=5000 ;; esac
  sed "s/^flights = 5/flights = $per_point/; s/^duration = 1.0/duration = 2.0/" small.toml >big.toml
  mkdir whole && cp big.toml whole/ && (cd whole && "$exe" campaign big.toml --shard 1/2 --out s.csv 2>err.txt) || fail "single run"
  "$exe" campaign big.toml --shard 1/2 --out s.csv 2>first.txt &
  pid=$!
  for _ in $(seq 2400); do [ -s s.csv.partial ] && break; sleep 0.1; done
  "$exe" campaign big.toml --shard 1/2 --out s.csv --resume >out.txt 2>err.txt
  rc=$?
  [ $rc = 2 ] && grep -qF "s.csv.partial is being written by another run (process $pid on host $(uname -n))" err.txt ||
    fail "a --resume beside the running shard: exit $rc: $(cat err.txt)"
  kill -0 $pid 2>/dev/null || fail "the shard ended before the second writer was tried: a faster machine needs more flights"
  wait $pid || fail "the first shard failed: $(cat first.txt)"
  cmp s.csv whole/s.csv || fail "the shard differs from a single run"
  [ ! -e s.csv.partial.writer ] || fail "the writer's note outlived the run" ;;
grammar)
  # one argument grammar in every command: --k=v, each option once, --help exits 0
  "$exe" campaign small.toml --threads=1 --out=c.csv 2>err.txt || fail "campaign --out=FILE: $(cat err.txt)"
  [ -f c.csv ] || fail "campaign --out=c.csv wrote no c.csv"
  "$exe" merge --out=m.csv --report=r c.csv >out.txt 2>err.txt || fail "merge --out=FILE: $(cat err.txt)"
  [ -f m.csv ] && [ -f r/points.csv ] || fail "merge --out=m.csv --report=r wrote $(ls)"
  refused "--threads: given twice" campaign small.toml --threads 1 --threads=2 --out result.csv
  refused "--out: given twice" merge --out merged.csv --out=merged.csv c.csv
  refused "--resume: takes no value" campaign small.toml --resume=yes --out result.csv
  for command in campaign merge; do
    "$exe" $command --help >help.txt 2>err.txt || fail "$command --help: exit $?"
    grep -q "^usage: quad_sim $command" help.txt || fail "$command --help printed: $(cat help.txt)"
  done ;;
flight_diverges)
  # a campaign's flight flown alone is written as quad_sim writes a flight: kept as .FAILED.csv, exit 3
  sed 's/^model = "rigid"/model = "rigid"\ndisturbance_torque = [2.0, 0.0, 0.0]\n[controller]\nmax_tracking_tilt = 3.0/' \
    small.toml >diverging.toml
  "$exe" campaign diverging.toml --flight 3 --out f.csv 2>err.txt
  rc=$?
  [ $rc = 3 ] || fail "exit $rc for a diverging --flight, expected 3: $(cat err.txt)"
  grep -q "quad_sim campaign: the flight diverged at t = " err.txt || fail "message: $(cat err.txt)"
  [ ! -e f.csv ] && grep -q "^# FAILED at t = " f.FAILED.csv || fail "the diverged flight is not in f.FAILED.csv: $(ls)" ;;
degenerate_uncertain)
  # an uncertain parameter with low == high is uncertain, not swept: the report's grid is the sweeps'
  awk '/^\[\[campaign.uncertain\]\]/ && !done { print "[[campaign.uncertain]]\nkey = \"plant.inertia_error\"\ndistribution = \"uniform\"\nlow = 0.1\nhigh = 0.1\n"; done = 1 } { print }' \
    small.toml >degenerate.toml
  "$exe" campaign degenerate.toml --out d.csv 2>err.txt || fail "run: $(cat err.txt)"
  grep -q "^flight,point,lambda_xyz,gains.k\[2\],plant.inertia_error," d.csv || fail "columns: $(grep ^flight d.csv)"
  "$exe" merge --report r d.csv >out.txt 2>err.txt || fail "merge: $(cat err.txt)"
  [ "$(head -1 r/points.csv | cut -d, -f1-4)" = "point,lambda_xyz,gains.k[2],flights" ] ||
    fail "points.csv's grid columns: $(head -1 r/points.csv)"
  [ -f r/failure_map.png ] || fail "two sweeps draw a failure map: $(ls r)" ;;
short_flights)
  # flights that end before settle_time measure no error: the report says so instead of failing on the CDF
  sed 's/^settle_time = 0.5/settle_time = 5.0/' small.toml >short.toml
  "$exe" campaign short.toml --out s.csv 2>err.txt || fail "run: $(cat err.txt)"
  "$exe" merge --report r s.csv >out.txt 2>err.txt || fail "merge exit $?: $(cat err.txt)"
  grep -q "no flight has an RMS error above 0" err.txt || fail "message: $(cat err.txt)"
  [ -f r/points.csv ] && [ ! -e r/cdf_rms.png ] || fail "report: $(ls r)" ;;
*)
  fail "unknown case $case" ;;
esac
echo passed
