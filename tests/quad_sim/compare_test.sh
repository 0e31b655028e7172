#!/usr/bin/env bash
# quad_sim compare as a user runs it: the report is the same bytes on one thread and on two, each
# group's figures are those of the same flight flown by quad_sim itself, the figures are drawn,
# and bad options are refused with exit 2 and a message naming the option, before anything flies.
#   compare_test.sh QUAD_SIM WORK_DIR CASE   exit 0 passed, else failed
set -u
exe=$1 work=$2 case=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
. "$here/script_helpers.sh"

small=(--vehicles crazyflie --scenarios step,circle,mass --flights 3)

refused() {
  local message=$1
  shift
  "$exe" compare "$@" --report refused >out.txt 2>err.txt
  local rc=$?
  [ $rc = 2 ] || fail "exit $rc (expected 2) for: $* ($(cat err.txt))"
  grep -qF -- "$message" err.txt || fail "message for $*: $(cat err.txt), expected '$message'"
  [ ! -e refused ] || fail "a refused compare wrote its report: $*"
}

case $case in
same_bytes)
  "$exe" compare "${small[@]}" --threads 1 --report one >one.md 2>err1.txt || fail "1 thread: $(cat err1.txt)"
  "$exe" compare "${small[@]}" --threads 2 --report two >two.md 2>err2.txt || fail "2 threads: $(cat err2.txt)"
  cmp one.md two.md || fail "the standard output differs between 1 and 2 threads"
  for f in compare.csv compare.md flights.csv bars_crazyflie.csv circle_crazyflie_pid.csv; do
    cmp "one/$f" "two/$f" || fail "$f differs between 1 and 2 threads"
  done
  cmp one.md one/compare.md || fail "the standard output is not compare.md"
  # 3 scenarios x 4 controllers; 1 + 1 + 3 flights of each controller
  [ "$(wc -l <one/compare.csv)" = 13 ] || fail "compare.csv has $(wc -l <one/compare.csv) lines, expected 13"
  [ "$(wc -l <one/flights.csv)" = 21 ] || fail "flights.csv has $(wc -l <one/flights.csv) lines, expected 21"
  # every controller meets the same draws: the mass scenario's flights differ from one another,
  # and a subset of the suite flies the same mass flights
  "$exe" compare --vehicles crazyflie --scenarios mass --controllers pid --flights 3 --report subset >/dev/null 2>&1 ||
    fail "the subset"
  grep "^crazyflie,mass,pid," one/flights.csv >a.txt
  grep "^crazyflie,mass,pid," subset/flights.csv >b.txt
  cmp a.txt b.txt || fail "the PID's mass flights depend on what else was compared"
  [ "$(cut -d, -f5 a.txt | sort -u | wc -l)" = 3 ] || fail "the 3 mass flights have the same RMS error: no draws"
  ;;
same_as_quad_sim)
  # each circle group is quad_sim's own flight of the circle with that controller and the designed gains
  # (its summary prints the RMS with 9 decimals)
  "$exe" compare --vehicles hummingbird --scenarios circle,step --flights 1 --report r >/dev/null 2>err.txt ||
    fail "compare: $(cat err.txt)"
  for c in smc super-twisting geometric pid; do
    case $c in
    smc) args=() ;;
    super-twisting) args=(--law super-twisting) ;;
    *) args=(--controller "$c") ;;
    esac
    "$exe" --vehicle hummingbird --plant rigid --control-rate 500 --design-gains "${args[@]}" --traj circle \
      --rate 1.2566370614359172 --duration 25 --initial-position 1,0,1 --no-output >flight.txt 2>&1 ||
      fail "quad_sim $c: $(cat flight.txt)"
    rms=$(sed -n 's/.*position error (t >= 5 s): RMS \([0-9.e-]*\) m.*/\1/p' flight.txt)
    row=$(grep "^hummingbird,circle,$c," r/compare.csv) || fail "no circle row for $c"
    awk -F, -v rms="$rms" '{ d = $8 - rms; if (d < 0) d = -d; exit !(rms > 0 && d <= 1e-9) }' <<<"$row" ||
      fail "$c: compare's circle RMS $(cut -d, -f8 <<<"$row") m, quad_sim's $rms m"
    # the step: overshoot and settling as the flight's own positions give them
    "$exe" --vehicle hummingbird --plant rigid --control-rate 500 --design-gains "${args[@]}" --traj step \
      --center 0,0,1 --step-offset 1,0,0 --step-time 1 --duration 8 --initial-position 0,0,1 --out step.csv \
      >/dev/null 2>&1 || fail "quad_sim step $c"
    expected=$(awk -F, '/^#/ { next } !h { for (i = 1; i <= NF; ++i) c[$i] = i; h = 1; next }
      { x = $c["x"]; t = $c["t"]; e = sqrt(($c["x_ref"] - x)^2 + ($c["y_ref"] - $c["y"])^2 + ($c["z_ref"] - $c["z"])^2)
        if (t >= 1 && x - 1 > o) o = x - 1; if (e > 0.05) last = t }
      END { printf "%.9g %.9g", o, last - 1 }' step.csv)
    got=$(grep "^hummingbird,step,$c," r/compare.csv | awk -F, '{ printf "%.9g %.9g", $13, $14 }')
    [ "$got" = "$expected" ] || fail "$c step: compare's overshoot and settling $got, the flight's $expected"
  done
  ;;
figures)
  "$exe" compare --vehicles crazyflie --scenarios circle,wind --controllers smc,geometric --flights 2 --report fig \
    >/dev/null 2>err.txt || fail "compare: $(cat err.txt)"
  for png in rms_crazyflie circle_crazyflie; do
    [ -s "fig/$png.png" ] || fail "no $png.png"
    head -c 8 "fig/$png.png" | od -An -c | grep -q "P   N   G" || fail "$png.png is not a PNG"
  done
  grep -q "warning" err.txt && fail "gnuplot warned: $(cat err.txt)"
  # the circle of both controllers as one GIF: 25 s at 25 flight seconds per second of playback,
  # one frame at t = 0 and one every second after it (counted from the GIF's own blocks)
  "$exe" compare --vehicles hummingbird --scenarios circle --controllers smc,pid --animate 25 --report gif \
    >/dev/null 2>err.txt || fail "compare --animate: $(cat err.txt)"
  [ "$(python3 "$here/gif_frames.py" gif/circle_hummingbird.gif)" = "frames 26 delays 4" ] ||
    fail "circle_hummingbird.gif: $(python3 "$here/gif_frames.py" gif/circle_hummingbird.gif)"
  ls gif | grep -q partial && fail "a temporary was left: $(ls gif)"
  grep -q "warning" err.txt && fail "gnuplot warned: $(cat err.txt)"
  true
  ;;
refusals)
  refused "--controllers: 'lqr' is not one of smc, super-twisting, geometric, pid" --controllers smc,lqr
  refused "--vehicles: 'paper' is not one of crazyflie, hummingbird" --vehicles paper
  refused "--scenarios: circle is named twice" --scenarios circle,step,circle
  refused "--scenarios: '' is not one of" --scenarios circle,
  refused "--flights: expected a whole number in [1, 100000], got '0'" --flights 0
  refused "--seed: expected an integer in [0, 2^64), got '-1'" --seed -1
  refused "--control-rate: the physics rate 1/dt = 1000 Hz must be a whole multiple of the control rate 300 Hz" \
    --control-rate 300
  refused "--threads: expected a whole number in [0, 1024], got 'many'" --threads many
  refused "unexpected argument 'circle'" circle
  refused "--flight: unknown option of quad_sim compare" --flight 3
  refused "--animate: expected the playback speed in (0, 1000] (flight seconds per second), got '0'" --animate 0
  ;;
*) fail "unknown case $case" ;;
esac
echo "passed: $case"
