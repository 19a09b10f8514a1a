#!/usr/bin/env bash
# calibrate_transport fits the model's own curve back: with --synthetic L_p h_m the target is
# the column's drying curve at those values, so the fit must return them (from a first guess
# a factor of 3-4 away in each), with residuals at the transport's error level. And bad input is
# refused with the parameter named.
# Usage: synthetic.sh CALIBRATE_TRANSPORT_EXE SCRATCH_DIR
set -euo pipefail
exe=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
"$exe" --synthetic 4e-14 0.08 --start-permeability 1.2e-14 --start-mass-transfer 0.3 --points 8 --thickness-mm 2 \
       --out "$work/fit" > "$work/fit.log"
/usr/bin/python3 - "$work/fit/fit.csv" <<'PY'
import csv, sys
v = {r["quantity"]: float(r["value"]) for r in csv.DictReader(open(sys.argv[1]))}
bad = []
for key, want in (("permeability_m_per_s_pa", 4e-14), ("mass_transfer_m_per_s", 0.08)):
    if abs(v[key] / want - 1.0) > 1e-3:
        bad.append(f"{key} {v[key]:.6g}, set {want:g}")
if v["rmse"] > 1e-4:
    bad.append(f"rmse {v['rmse']:.3g} > 1e-4")
if bad:
    sys.exit("FAIL: the fit did not return the model's own parameters: " + "; ".join(bad))
print(f"ok: L_p {v['permeability_m_per_s_pa']:.5g}, h_m {v['mass_transfer_m_per_s']:.5g}, rmse {v['rmse']:.2g}")
PY
# Bad input: the parameter is named.
for args in "--diffusivity -1" "--until-mr 1.5" "--points 2" "--synthetic 4e-14 -1"; do
  # shellcheck disable=SC2086
  if "$exe" $args --out "$work/bad" > "$work/bad.log" 2>&1; then
    echo "FAIL: $args was accepted"; exit 1
  fi
  name=${args%% *}
  grep -q -- "$name" "$work/bad.log" || { echo "FAIL: $args: the error does not name $name"; cat "$work/bad.log"; exit 1; }
done
[ ! -e "$work/bad/fit.txt" ] || { echo "FAIL: a refused run left fit.txt behind"; exit 1; }
echo "ok: bad input refused"
