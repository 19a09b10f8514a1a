#!/usr/bin/env bash
# Reproduces the apple calibration: runs single_cell for a list of contraction ratios a/b and
# compares the driest state (X/X0 = 0.3) with the measured Gala cells (A/A0 0.4, D/D0 0.6-0.65,
# P/P0 0.7, each +-0.1; docs/validation.md §1).
#   scripts/calibrate_apple.sh [BUILD_DIR] [METHOD] [a/b ...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
method=${2:-fixed_mass}
shift $(( $# > 2 ? 2 : $# )) || true
ratios=("$@")
[ ${#ratios[@]} -gt 0 ] || ratios=(0.4 0.5 0.6)
out=$(mktemp -d)
printf "%-6s %-10s %7s %7s %7s %9s  %s\n" "a/b" "method" "A/A0" "D/D0" "P/P0" "solidity" "within +-0.1 of the Gala end-point"
for r in "${ratios[@]}"; do
  "$build/examples/single_cell" --method "$method" --contraction-ratio "$r" --out "$out/$r" >/dev/null 2>&1 || true
  /usr/bin/python3 - "$out/$r/single_cell.csv" "$r" "$method" <<'PY'
import csv, sys
rows = {f"{float(r['x_over_x0']):.2f}": r for r in csv.DictReader(open(sys.argv[1]))}
r = rows["0.30"]
a, d, p, s = (float(r[k]) for k in ("A_A0", "D_D0", "P_P0", "solidity"))
ok = abs(a - 0.40) <= 0.1 and 0.5 <= d <= 0.75 and abs(p - 0.70) <= 0.1
print(f"{sys.argv[2]:<6} {sys.argv[3]:<10} {a:7.3f} {d:7.3f} {p:7.3f} {s:9.3f}  {'yes' if ok else 'no'}")
PY
done
rm -rf "$out"
