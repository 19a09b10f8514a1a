#!/usr/bin/env bash
# Fuzzes the scene parser (tests/fuzz/scene_fuzz.cpp) with libFuzzer for a bounded number of
# iterations: configures a clang++ build in build/fuzz (ASan + UBSan + libFuzzer on the target),
# builds only the fuzz target and runs it over the seed corpus tests/fuzz/corpus. Exits non-zero
# on a crash, leak, sanitizer report or an exception other than SceneError; the input that
# caused it is left in build/fuzz/artifacts/.
# Environment: FUZZ_RUNS (default 20000), FUZZ_SECONDS (default 60), TURGOR_FUZZ_BUILD_DIR.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${TURGOR_FUZZ_BUILD_DIR:-build/fuzz}
runs=${FUZZ_RUNS:-20000}
seconds=${FUZZ_SECONDS:-60}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ \
  -DTURGOR_WARNINGS_AS_ERRORS=ON -DTURGOR_BUILD_FUZZERS=ON \
  -DTURGOR_BUILD_EXAMPLES=OFF -DTURGOR_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" --target scene_fuzz --parallel "$(nproc)"
# New inputs go to a scratch corpus, never into the seed corpus in the source tree.
work="$build/corpus"
mkdir -p "$work" "$build/artifacts"
"$build/tests/scene_fuzz" -runs="$runs" -max_total_time="$seconds" -max_len=4096 \
  -artifact_prefix="$build/artifacts/" -print_final_stats=1 "$work" tests/fuzz/corpus
