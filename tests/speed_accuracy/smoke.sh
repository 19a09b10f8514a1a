#!/usr/bin/env bash
# speed_accuracy end to end at a tiny resolution: the CSV header the issue names, one row per
# run, the reference's own errors zero and every other row's errors present, bad options
# refused with the option named, nothing half-written left behind.
#   smoke.sh EXE WORKDIR
set -euo pipefail
exe=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$exe" --out "$work/run" --cases cell --cell-base 24 --settings continuation 2> "$work/log" ||
  fail "exit $? (log: $work/log)"
csv="$work/run/speed_accuracy.csv"
expected='case,setting,value,wall_s,steps,A_A0,P_P0,R_R0,solidity,err_A,err_P,err_R,err_solidity'
head -1 "$csv" | grep -q "^$expected" || fail "header: $(head -1 "$csv")"
[ "$(wc -l < "$csv")" -eq 4 ] || fail "expected 3 rows (baseline, continuation off, reference)"
grep -q '^cell,reference,all,.*,0,0,0,0,true,48,quasi_static,0,equilibrium$' "$csv" || fail "reference row: $(grep reference "$csv")"
# Every non-reference row carries four errors, not all zero (the runs differ from the reference).
awk -F, 'NR > 1 && $2 != "reference" { if ($10 == "" || $13 == "" || ($10 + $11 + $12 + $13) == 0) bad = 1 }
         END { exit bad }' "$csv" || fail "a row without errors"
# A/A0 of the water-content apple cell at X/X0 = 0.3 lies in the band the single cell gives
# elsewhere, for the runs that dry through the states. The 24-particle cell taken straight from
# fresh to 0.3 (continuation off) folds further with K = 60 MPa (A/A0 0.264, solidity 0.84,
# against 0.345 through the states); it is held to [0.2, 0.45].
awk -F, 'NR > 1 && $2 != "continuation" { if ($6 < 0.3 || $6 > 0.7) bad = 1 }
         NR > 1 && $2 == "continuation" { if ($6 < 0.2 || $6 > 0.45) bad = 1 } END { exit bad }' "$csv" ||
  fail "A/A0 out of [0.3, 0.7] (continuation off: [0.2, 0.45])"
find "$work/run" -name '*.tmp*' | grep -q . && fail "temporary file left"

# --resume over the finished sweep loads every state from its checkpoint: the same rows (but
# for wall_s), each with its resumed states counted, and not one relaxation run again.
cp "$csv" "$work/first.csv"
"$exe" --out "$work/run" --cases cell --cell-base 24 --settings continuation --resume 2> "$work/log2" ||
  fail "--resume: exit $? (log: $work/log2)"
cols() { cut -d, -f1-3,5-16,18 "$1"; }
[ "$(cols "$work/first.csv")" = "$(cols "$csv")" ] || fail "--resume changed a row: $(diff <(cols "$work/first.csv") <(cols "$csv"))"
# Every state loaded: fresh + 4 dried with continuation (baseline), fresh + 1 without (the
# other two; the cell's reference dries straight to 0.3).
awk -F, 'NR > 1 { want = ($2 == "baseline") ? 5 : 2; if ($17 != want) bad = 1 } END { exit bad }' "$csv" ||
  fail "--resume: resumed_states $(cut -d, -f2,17 "$csv" | tr '\n' ' ')"

set +e
"$exe" --out "$work/bad" --settings resolution,bogus 2> "$work/bad.log"; rc=$?
set -e
[ $rc -eq 1 ] || fail "unknown setting: exit $rc"
grep -q "bogus" "$work/bad.log" || fail "unknown setting not named"
set +e
"$exe" --out "$work/bad" --cell-base 30 2> "$work/bad2.log"; rc=$?
set -e
[ $rc -eq 1 ] || fail "--cell-base 30: exit $rc"
grep -q -- "--cell-base = 30" "$work/bad2.log" || fail "--cell-base not named"
[ -e "$work/bad" ] && fail "a refused run created its output directory"
echo "speed_accuracy smoke: ok"
