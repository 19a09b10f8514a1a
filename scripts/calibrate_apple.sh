#!/usr/bin/env bash
# Reproduces the apple calibration: runs single_cell for a list of contraction ratios a/b and
# compares the dried states X/X0 = 0.3 and 0.2 with the measured Gala end-point (A/A0 0.40,
# P/P0 0.70, each +-0.05; docs/validation.md §1). The Gala source does not state the end-point's
# X/X0: 0.3 is the assumption used, 0.2 is reported beside it.
#   scripts/calibrate_apple.sh [BUILD_DIR] [METHOD] [a/b ...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
method=${2:-water_content}
shift $(( $# > 2 ? 2 : $# )) || true
ratios=("$@")
[ ${#ratios[@]} -gt 0 ] || ratios=(0.4 0.5 0.6)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf 'states = [1.0, 0.8, 0.6, 0.4, 0.3, 0.2]\n' > "$out/scene.toml"
printf "%-6s %-13s %5s %7s %7s %7s %7s %9s  %s\n" "a/b" "method" "X/X0" "A/A0" "D/D0" "P/P0" "R/R0" "solidity" \
       "A and P within +-0.05 of the Gala end-point"
for r in "${ratios[@]}"; do
  "$build/examples/single_cell" --scene "$out/scene.toml" --method "$method" --contraction-ratio "$r" \
      --out "$out/$r" >/dev/null 2>&1 || true
  /usr/bin/python3 - "$out/$r/single_cell.csv" "$r" "$method" <<'PY'
import csv, sys
rows = {f"{float(r['x_over_x0']):.2f}": r for r in csv.DictReader(open(sys.argv[1]))}
for x in ("0.30", "0.20"):
    r = rows[x]
    a, d, p, rr, s = (float(r[k]) for k in ("A_A0", "D_D0", "P_P0", "R_R0", "solidity"))
    ok = abs(a - 0.40) <= 0.05 and abs(p - 0.70) <= 0.05
    print(f"{sys.argv[2]:<6} {sys.argv[3]:<13} {x:>5} {a:7.3f} {d:7.3f} {p:7.3f} {rr:7.3f} {s:9.3f}  {'yes' if ok else 'no'}")
PY
done
