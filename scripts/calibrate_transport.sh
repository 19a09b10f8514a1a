#!/usr/bin/env bash
# Reproduces the transport calibration of docs/transport.md §8: builds calibrate_transport,
# fits L_p and h_m to the Fick curve of a 5 mm apple slice at the middle and both ends of the
# measured D_eff range, and once with h_m held at its flat-plate value, then prints the table
# and draws figures/ in OUT (default ./calibration).
#   scripts/calibrate_transport.sh [OUT]
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:-calibration}")
scripts/install-deps.sh
build=${TURGOR_BUILD_DIR:-build/release}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --parallel "$(nproc)" --target calibrate_transport > /dev/null
exe="$build/examples/calibrate_transport"
mkdir -p "$out"
"$exe" --out "$out/middle" > /dev/null
"$exe" --diffusivity 2.27e-10 --out "$out/low" > /dev/null
"$exe" --diffusivity 4.97e-10 --out "$out/high" > /dev/null
"$exe" --hold-surface --out "$out/held" > /dev/null
/usr/bin/python3 scripts/plot_calibration.py "$out"
