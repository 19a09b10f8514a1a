#!/usr/bin/env bash
# The fluid block against its peer, PySPH, and against itself on two threads, in one run
# (docs/performance.md "Against PySPH").
#
#   scripts/compare_pysph.sh [TURGOR_BENCH] [ROUNDS]
#
# TURGOR_BENCH defaults to build/release/bench/turgor_bench (a Release build); ROUNDS (5)
# alternates PySPH's 2-D dam break and turgor's fluid block, N = 4,096, on one and two
# threads, so that a slow spell of a shared machine falls on both; each figure is the fastest
# of its rounds (other work only adds time). The peer is PySPH 1.0b1 from Debian
# (python3-pysph, for /usr/bin/python3):
#   /usr/bin/python3 -m pysph.examples.dam_break_2d --no-openmp --max-steps 300 --disable-output
# whose "Run took" (the solver alone: its set-up and Cython compilation are timed apart) is
# divided by the 300 steps and by its particle count, fluid and boundary. Its integrator
# (PECIntegrator) evaluates the rates once per step, as turgor's leapfrog does, so per step and
# per rate evaluation are the same figure for both. Run it on an otherwise idle machine.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bench="${1:-$here/build/release/bench/turgor_bench}"
rounds="${2:-5}"
py=/usr/bin/python3
if ! [[ -x "$bench" ]]; then
  echo "compare_pysph: no turgor_bench at $bench (build it: cmake --build build/release --target turgor_bench)" >&2
  exit 2
fi
bench="$(realpath "$bench")"
if ! [[ "$rounds" =~ ^[1-9][0-9]*$ ]]; then
  echo "compare_pysph: ROUNDS = '$rounds' is invalid; valid range: a whole number >= 1" >&2
  exit 2
fi
if ! "$py" -c 'import pysph' 2>/dev/null; then
  echo "compare_pysph: PySPH is missing for $py (Debian: sudo apt-get install python3-pysph)" >&2
  exit 2
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
# The first run compiles PySPH's kernels (into ~/.pysph); it is not timed.
OMP_NUM_THREADS=1 "$py" -m pysph.examples.dam_break_2d --no-openmp --max-steps 10 --disable-output \
  > warmup.txt 2>&1 || { cat warmup.txt >&2; echo "compare_pysph: PySPH's first run failed (above)" >&2; exit 1; }
for r in $(seq 1 "$rounds"); do
  OMP_NUM_THREADS=1 "$py" -m pysph.examples.dam_break_2d --no-openmp --max-steps 300 --disable-output \
    > "pysph_$r.txt" 2>&1 || { cat "pysph_$r.txt" >&2; echo "compare_pysph: PySPH failed in round $r (above)" >&2; exit 1; }
  "$bench" --benchmark_filter='^fluid_block/N:4096/' --benchmark_min_time=0.5 \
    --benchmark_format=json --benchmark_out="turgor_$r.json" > /dev/null \
    || { echo "compare_pysph: turgor_bench failed in round $r" >&2; exit 1; }
  echo "compare_pysph: round $r of $rounds done" >&2
done
"$py" - "$rounds" <<'EOF'
import json, re, sys
rounds = int(sys.argv[1])
pysph, turgor = [], {1: [], 2: []}
for r in range(1, rounds + 1):
    text = open(f"pysph_{r}.txt").read()
    found = [re.search(pattern, text) for pattern in
             (r"Run took: ([0-9.eE+-]+) secs", r"Total: (\d+)", r"fluid: (\d+)")]
    if not all(found):
        sys.exit(f"compare_pysph: PySPH's output of round {r} has no 'Run took', 'Total' or 'fluid' line:\n{text}")
    run, total, fluid = float(found[0].group(1)), int(found[1].group(1)), int(found[2].group(1))
    pysph.append((run / 300 / total * 1e9, run / 300 / fluid * 1e9, total, fluid))
    for b in json.load(open(f"turgor_{r}.json"))["benchmarks"]:
        threads = 2 if "threads:2" in b["name"] else 1
        turgor[threads].append((b["ns_per_particle_step"], b["ns_per_fluid_particle_step"], int(b["particles"]),
                                int(b["fluid_particles"])))
p = min(pysph); t1 = min(turgor[1]); t2 = min(turgor[2])
print(f"fastest of {rounds} alternating rounds, ns per particle-step (per fluid particle-step):")
print(f"| code | particles (fluid) | ns per particle-step | per fluid particle | PySPH / this |")
print(f"|---|---|---|---|---|")
print(f"| PySPH 1.0b1 dam_break_2d, one thread | {p[2]} ({p[3]}) | {p[0]:.1f} | {p[1]:.1f} | 1 |")
print(f"| turgor fluid_block N = 4096, one thread | {t1[2]} ({t1[3]}) | {t1[0]:.1f} | {t1[1]:.1f} | {p[0] / t1[0]:.2f} ({p[1] / t1[1]:.2f}) |")
print(f"| turgor fluid_block N = 4096, two threads | {t2[2]} ({t2[3]}) | {t2[0]:.1f} | {t2[1]:.1f} | {p[0] / t2[0]:.2f} ({p[1] / t2[1]:.2f}) |")
print(f"two-thread speed-up of the fluid block: {t1[0] / t2[0]:.2f}")
print("every round (PySPH, turgor 1 thread, turgor 2 threads, ns per particle-step):")
for r in range(rounds):
    print(f"  {r + 1}: {pysph[r][0]:.1f} {turgor[1][r][0]:.1f} {turgor[2][r][0]:.1f}")
EOF
