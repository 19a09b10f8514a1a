#!/usr/bin/env bash
# Builds turgor in Release and runs the main job (the README's run command). Arguments are
# passed to the program.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${TURGOR_BUILD_DIR:-build/release}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --parallel "$(nproc)" --target single_cell
"$build/examples/single_cell" "$@"
