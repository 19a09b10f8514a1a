#!/usr/bin/env bash
# Finding T18 of docs/validation.md §6 on single apple cells: resistance to shrinkage
# rises with cell size, wall stiffness (E x T0) and turgor, and falls with wall contraction.
# Runs single_cell once per variant (one parameter changed from the apple preset) for the
# water-content and osmotic readings and prints A/A0, P/P0 and solidity at X/X0 = 0.3 beside
# the baseline. Under water_content a slack cell's area is its contents' volume, so the wall's
# resistance shows in its perimeter and shape rather than in its area.
# usage: scripts/t18_sweep.sh [BUILD_DIR] [WALL_PARTICLES]   (defaults: build/release, 48)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
nw=${2:-48}
exe="$build/examples/single_cell"
[ -x "$exe" ] || { echo "t18_sweep: no $exe; build it first (scripts/run.sh builds build/release)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# name | [cell] overrides (apple preset: perimeter 456.959 um, Z0 106.667 um, G 22.329 MPa,
# P_T0 200 kPa, a/b 0.5)
variants=(
  "baseline|"
  "size x1.5|hexagon_perimeter_um = 685.4385\nheight_um = 160.0"
  "E*T0 x2|shear_modulus_mpa = 44.658"
  "turgor x1.5|turgor_kpa = 300.0\nosmotic_potential_kpa = -300.0"
  "contraction a/b 0.7|contraction_ratio = 0.7"
)
printf "| variant | method | A/A0 at X/X0 = 0.3 | change | P/P0 | change | solidity |\n|---|---|---|---|---|---|---|\n"
for method in water_content osmotic; do
  base=""
  for v in "${variants[@]}"; do
    name=${v%%|*}
    body=${v#*|}
    scene="$work/scene.toml"
    printf 'material = "apple"\n[cell]\n%b\n' "$body" > "$scene"
    out="$work/out"
    rm -rf "$out"
    if ! "$exe" --scene "$scene" --method "$method" --wall-particles "$nw" --out "$out" > "$work/log" 2>&1; then
      echo "t18_sweep: $name ($method) did not finish cleanly; see below" >&2
      tail -n 3 "$work/log" >&2
    fi
    read -r a p s < <(/usr/bin/python3 - "$out/single_cell.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
row = min(rows, key=lambda r: abs(float(r["x_over_x0"]) - 0.3))
print(f"{float(row['A_A0']):.4f} {float(row['P_P0']):.4f} {float(row['solidity']):.3f}")
PY
)
    [ -z "$base" ] && { base=$a; pbase=$p; }
    printf "| %s | %s | %s | %+.4f | %s | %+.4f | %s |\n" "$name" "$method" "$a" "$(awk -v a="$a" -v b="$base" 'BEGIN{print a-b}')" \
           "$p" "$(awk -v a="$p" -v b="$pbase" 'BEGIN{print a-b}')" "$s"
  done
done
