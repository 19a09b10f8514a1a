#!/usr/bin/env bash
# capacity_check end to end at a coarse resolution: one line with every key, the column mode's
# per-cell lines, and bad options refused with the option named.
#   smoke.sh EXE WORKDIR
set -euo pipefail
exe=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

keys='wall_particles tolerance capacity_ratio tangent_ratio fluid_per_wall young_laplace young_laplace_last
      pressure_response tension_response fluid_fill w0_ratio solution_error equilibria'
check_line() {  # the one output line of a run: every key, each with a number
  local line=$1
  for k in $keys; do
    echo "$line" | grep -Eq "(^| )$k=[-0-9.e+]+( |$)" || fail "key $k missing or not a number: $line"
  done
}

# One cell, and a column of two, at 24 wall particles; the options are passed through.
"$exe" --wall-particles 24 --tolerance 1e-3 > "$work/one.out" 2> "$work/one.log" || fail "one cell: exit $?"
[ "$(wc -l < "$work/one.out")" -eq 1 ] || fail "one cell: expected one line: $(cat "$work/one.out")"
check_line "$(cat "$work/one.out")"
grep -q '^wall_particles=24 ' "$work/one.out" || fail "wall_particles not 24: $(cat "$work/one.out")"
"$exe" --wall-particles 24 --tolerance 1e-3 --cells 2 --permeability 9e-14 --pressure-moment-correction \
  > "$work/column.out" 2> "$work/column.log" || fail "column: exit $?"
check_line "$(cat "$work/column.out")"
# Five samples, two cells each, on standard error.
[ "$(grep -c '^t=.* s cell [01]: W - W0 .* kg, round cells .* kg$' "$work/column.log")" -eq 10 ] ||
  fail "column: expected 10 per-cell lines: $(cat "$work/column.log")"

# Bad input: exit status 1, the option named, nothing on standard output.
refused() {  # refused OPTION VALUE: the program refuses OPTION=VALUE naming OPTION
  local status=0
  "$exe" --wall-particles 24 "$1" "$2" > "$work/bad.out" 2> "$work/bad.log" || status=$?
  [ "$status" -eq 1 ] || fail "$1 $2: exit $status, expected 1"
  grep -q -- "$1" "$work/bad.log" || fail "$1 $2: the message does not name it: $(cat "$work/bad.log")"
  [ ! -s "$work/bad.out" ] || fail "$1 $2: wrote output: $(cat "$work/bad.out")"
}
refused --cells 0
refused --cells 21
refused --permeability -1
refused --tolerance 0
refused --air-potential-kpa 5
echo "capacity_check smoke: ok"
