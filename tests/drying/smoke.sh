#!/usr/bin/env bash
# drying_in_time end to end on two coarse cells: the tables' columns, the water balance, bad
# input refused with the parameter named, and a run stopped at its last output and resumed
# (--resume, longer --hours) gives the tables of an uninterrupted run.
# Usage: smoke.sh DRYING_IN_TIME_EXE SCRATCH_DIR
set -euo pipefail
exe=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
common=(--rows 1 --columns 2 --output-interval 4 --no-figures)

"$exe" "${common[@]}" --hours 0.004 --out "$work/whole" 2> "$work/whole.log"
# The same run stopped by SIGINT once it has written a few outputs, then resumed.
"$exe" "${common[@]}" --hours 0.004 --out "$work/parts" 2> "$work/parts1.log" &
pid=$!
for _ in $(seq 1 6000); do  # up to 5 min (a sanitizer build is slow)
  [ -f "$work/parts/tissue.csv" ] && [ "$(wc -l < "$work/parts/tissue.csv")" -ge 5 ] && break
  sleep 0.05
done
kill -INT "$pid" 2> /dev/null || true
status=0
wait "$pid" || status=$?
[ "$status" -eq 130 ] || { echo "FAIL: the run was not stopped by SIGINT (exit $status)"; cat "$work/parts1.log"; exit 1; }
"$exe" "${common[@]}" --hours 0.004 --out "$work/parts" --resume 2> "$work/parts2.log"
grep -q "resumed at t = " "$work/parts2.log" || { echo "FAIL: the second run did not resume"; exit 1; }

/usr/bin/python3 - "$work" <<'PY'
import csv, sys
work = sys.argv[1]
def rows(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))
ok = True
def check(cond, what):
    global ok
    if not cond:
        print("FAIL:", what)
        ok = False
for run in ("whole", "parts"):
    d = rows(f"{work}/{run}/drying.csv")
    t = rows(f"{work}/{run}/tissue.csv")
    check(d[0][:6] == "time_s,cell_id,layer,x_over_x0,turgor_kpa,area_um2".split(","), f"{run}: drying.csv columns")
    for c in ("water_kg", "osmotic_potential_kpa", "water_potential_kpa", "water_activity"):
        check(c in d[0], f"{run}: drying.csv has {c}")
    check(t[0][:4] == "time_s,x_over_x0_mean,water_lost_kg,evaporated_kg".split(","), f"{run}: tissue.csv columns")
    lost, evap, bal = t[0].index("water_lost_kg"), t[0].index("evaporated_kg"), t[0].index("balance_error")
    for r in t[1:]:
        l, e = float(r[lost]), float(r[evap])
        check(abs(l - e) <= 1e-9 * max(l, 1e-300), f"{run}: water lost {l} = evaporated {e} at t = {r[0]}")
        check(abs(float(r[bal])) <= 1e-12, f"{run}: balance_error {r[bal]} at t = {r[0]}")
    check(len(t) > 3, f"{run}: several outputs ({len(t) - 1})")
    check(float(t[-1][1]) < 0.99, f"{run}: the cells dried ({t[-1][1]})")
# The resumed run is the uninterrupted one (wall_seconds aside).
a, b = rows(f"{work}/whole/tissue.csv"), rows(f"{work}/parts/tissue.csv")
wall = a[0].index("wall_seconds")
strip = lambda t: [r[:wall] + r[wall + 1:] for r in t]
check(strip(a) == strip(b), "tissue.csv: resumed run differs from the uninterrupted one")
for f in ("drying.csv", "outlines.csv", "snapshots/drying.pvd"):
    check(open(f"{work}/whole/{f}").read() == open(f"{work}/parts/{f}").read(),
          f"{f}: resumed run differs from the uninterrupted one")
sys.exit(0 if ok else 1)
PY

# Bad input: refused, the parameter named, nothing simulated.
if "$exe" --humidity 1.5 --out "$work/bad" 2> "$work/bad.log"; then echo "FAIL: humidity 1.5 accepted"; exit 1; fi
grep -q "relative_humidity" "$work/bad.log" || { echo "FAIL: the humidity error does not name it"; cat "$work/bad.log"; exit 1; }
if "$exe" --rows 3 --out "$work/bad" 2> "$work/bad2.log"; then echo "FAIL: --rows without --columns accepted"; exit 1; fi
grep -q "columns" "$work/bad2.log" || { echo "FAIL: the --rows error does not name --columns"; exit 1; }
if "$exe" "${common[@]}" --hours 0.004 --wall-particles 25 --out "$work/bad3" 2> "$work/bad3.log"; then echo "FAIL: 25 wall particles accepted"; exit 1; fi
grep -q "wall_particles' = 25" "$work/bad3.log" || { echo "FAIL: the wall-particle error does not name it"; cat "$work/bad3.log"; exit 1; }
[ ! -e "$work/bad3" ] || { echo "FAIL: a refused run left $work/bad3 behind"; exit 1; }
echo "drying_in_time smoke: ok"
