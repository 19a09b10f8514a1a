#!/usr/bin/env bash
# Builds the tests under AddressSanitizer + UndefinedBehaviorSanitizer (warnings as errors on
# turgor's own targets) and runs the "fast" label. Any report aborts the test that made it.
# CI runs this after scripts/test.sh; extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${TURGOR_SANITIZE_BUILD_DIR:-build/sanitize}
flags="-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DTURGOR_WARNINGS_AS_ERRORS=ON \
  -DTURGOR_BUILD_EXAMPLES=OFF -DTURGOR_BUILD_BENCHMARKS=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" --parallel "$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The package tests configure an uninstrumented consumer; they already ran in scripts/test.sh.
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" -L fast -LE package "$@"
