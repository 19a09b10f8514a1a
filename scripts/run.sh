#!/usr/bin/env bash
# Builds turgor in Release and runs the main job (the README's run command): the four-material
# case-hardening study with its built-in defaults, written to ./study. Arguments are passed to
# case_hardening_study (e.g. --resolution coarse for a quick run, --resume after an interrupt).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${TURGOR_BUILD_DIR:-build/release}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --parallel "$(nproc)" --target case_hardening_study
"$build/examples/case_hardening_study" "$@"
