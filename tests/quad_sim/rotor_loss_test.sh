#!/usr/bin/env bash
# --rotor-thrust-loss weakens the plant's rotor, not the controller's model: hovering at its
# setpoint with rotor 1 at 90 % of its thrust, the plant's rotor forces kf (1 - L_i) w_i^2 carry
# the weight (to 1e-4), where the nominal kf w_i^2 would carry 2.7 % more, and the weak rotor
# turns faster than the other three.
#   rotor_loss_test.sh QUAD_SIM WORK_DIR   exit 0 passed, else failed
set -u
exe=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
. "$here/script_helpers.sh"

"$exe" --vehicle crazyflie --design-gains --control-rate 500 --rotor-thrust-loss 0.1,0,0,0 --traj hover \
  --initial-position 0,0,1 --duration 10 --out hover.csv >out.txt 2>&1 || fail "the flight: $(cat out.txt)"
grep -q '^# rotor_thrust_loss = \[0.1, 0, 0, 0\]$' hover.csv || fail "the provenance does not record the loss"
awk -F, '
  /^# thrust_coeff = / { kf = $0; sub(/.*= /, "", kf) }
  /^# mass = / { m = $0; sub(/.*= /, "", m) }
  /^# gravity = / { g = $0; sub(/.*= /, "", g) }
  /^#/ { next }
  !header { for (i = 1; i <= NF; ++i) col[$i] = i; header = 1; next }
  { for (i = 1; i <= 4; ++i) w[i] = $col["w" i]; tilt = $col["theta"]^2 + $col["phi"]^2 }
  END {
    weight = m * g
    carried = kf * (0.9 * w[1]^2 + w[2]^2 + w[3]^2 + w[4]^2)
    nominal = kf * (w[1]^2 + w[2]^2 + w[3]^2 + w[4]^2)
    d = carried / weight - 1; if (d < 0) d = -d
    printf "weight %.6g N, carried %.6g N, nominal kf would give %.6g N, tilt^2 %.3g\n", weight, carried, nominal, tilt
    if (!(kf > 0 && m > 0 && d < 1e-4 && nominal / weight - 1 > 0.02 && tilt < 1e-8)) exit 1
    for (i = 2; i <= 4; ++i) if (!(w[1] > w[i])) exit 1
  }' hover.csv || fail "the plant's forces do not carry the weight with rotor 1 weakened"
echo passed
