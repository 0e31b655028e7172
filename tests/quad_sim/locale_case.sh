#!/usr/bin/env bash
# quad_sim reads and writes numbers the same in a locale with a decimal comma (de_DE.UTF-8, from
# LOCPATH): the parameter file, a flight's CSV and summary, a batch's rows and summary. Fails when the locale is not in force.
#   locale_case.sh QUAD_SIM WORK_DIR
set -u
exe=$1 work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAILED: $*"; exit 1; }
export LC_ALL=de_DE.UTF-8
[ "$(/usr/bin/printf '%.1f' 0.5)" = "0,5" ] || fail "the locale $LC_ALL is not in force (LOCPATH=${LOCPATH:-}): nothing would be tested"
printf '[scenario]\nduration = 0.5\ndt = 0.002\n' >config.toml
"$exe" --config config.toml --noise-attitude 0.004 --out o.csv 2>err.txt || fail "exit $?: $(cat err.txt)"
[ "$(tail -1 o.csv)" = "# complete: 251 rows" ] || fail "last line: $(tail -1 o.csv)"
grep -q "^# duration = 0.5$" o.csv || fail "the provenance's duration: $(grep '^# duration' o.csv)"
columns=$(grep -m1 '^t,' o.csv | tr ',' '\n' | wc -l)
awk -F, -v n="$columns" '!/^#/ && NF != n { bad = 1 } END { exit bad }' o.csv ||
  fail "a row with other than $columns fields: a decimal comma?"
grep -q '^0\.002,' o.csv || fail "no row at t = 0.002 s: $(sed -n '/^t,/{n;n;p}' o.csv)"
grep -qE "[0-9],[0-9]" err.txt && fail "the summary has a decimal comma: $(cat err.txt)"
grep -qE "mean thrust [0-9]+\.[0-9]+ N" err.txt || fail "summary: $(cat err.txt)"
# a batch's rows and its summary's rates (printf-formatted)
"$exe" --config config.toml --batch 4 --mc-mass-error 0.1 --out b.csv 2>err.txt || fail "batch exit $?: $(cat err.txt)"
grep -qE "flight-steps in [0-9]+\.[0-9]+ s: [0-9.e+]+ flight-steps/s" err.txt || fail "batch summary: $(cat err.txt)"
grep -qE "[0-9],[0-9]" err.txt && fail "the batch summary has a decimal comma: $(cat err.txt)"
columns=$(grep -m1 '^flight,' b.csv | tr ',' '\n' | wc -l)
awk -F, -v n="$columns" '!/^#/ && NF != n { bad = 1 } END { exit bad }' b.csv || fail "a batch row with other than $columns fields"
echo passed
