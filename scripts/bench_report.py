#!/usr/bin/python3
"""Summarise `turgor_bench --benchmark_format=json` output (standard library only).

    turgor_bench --benchmark_format=json --benchmark_out=bench.json ...
    scripts/bench_report.py bench.json          # or: turgor_bench ... | scripts/bench_report.py

Prints ns per particle-step of every step benchmark (from wall-clock time, as the counters,
and from CPU time, which is the better guide on a loaded machine), the thread speedup of
fluid_block, the growth exponent of tissue_step cost with particle count (least-squares
slope of log time against log particles), bytes per particle, the neighbour-search and
kernel figures, and the issue's targets met or missed.

With --benchmark_repetitions=N (best with --benchmark_enable_random_interleaving=true) each
benchmark's fastest repetition is used: other work on a shared machine only adds time.

"cpu" is Google Benchmark's cpu_time: the CPU time of the benchmark's own thread, so for a
threads:2 row it leaves out the OpenMP worker. Compare threads with the wall-clock column.
"""
import json
import math
import re
import sys

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}

TARGET_BLOCK_NS = 120.0      # fluid block, one thread, ns per particle-step
TARGET_SPEEDUP = 1.8         # fluid block, two threads against one
TARGET_TISSUE_RATIO = 1.5    # 23-cell tissue per-particle cost / fluid block's
TARGET_EXPONENT = 1.05       # cost ~ particles^exponent over the tissue series


def load(stream):
    """Rows of the JSON. With --benchmark_repetitions=N each benchmark keeps its fastest
    repetition (by wall clock), and the aggregates are dropped: on a shared machine other work
    only ever adds time, so the minimum is the figure least disturbed by it. The row records
    how many repetitions it was chosen from ("repetitions")."""
    data = json.load(stream)
    best = {}  # run_name -> fastest repetition, in first-seen order
    for b in data.get("benchmarks", []):
        if b.get("run_type") == "aggregate":
            continue
        scale = UNIT_NS[b.get("time_unit", "ns")]
        b["real_ns"] = b["real_time"] * scale
        b["cpu_ns"] = b["cpu_time"] * scale
        key = b.get("run_name", b["name"])
        if key not in best:
            b["repetitions"] = 1
            best[key] = b
            continue
        seen = best[key]["repetitions"] + 1
        if b["real_ns"] < best[key]["real_ns"]:
            best[key] = b
        best[key]["repetitions"] = seen
    rows = list(best.values())
    # Random interleaving shuffles the output; report in the benchmarks' registration order.
    rows.sort(key=lambda b: (b.get("family_index", 0), b.get("per_family_instance_index", 0)))
    return data.get("context", {}), rows


def arg(name, key):
    m = re.search(r"(?:^|/)" + key + r":(\d+)", name)
    return int(m.group(1)) if m else None


def slope(xs, ys):
    lx = [math.log(x) for x in xs]
    ly = [math.log(y) for y in ys]
    mx = sum(lx) / len(lx)
    my = sum(ly) / len(ly)
    sxx = sum((a - mx) ** 2 for a in lx)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sxx


def arg_of(name):
    """The resolution argument of a cell_step row: cell_step/<what>/<wall>[/real_time]."""
    parts = [p for p in name.split("/") if p not in ("real_time",) and not p.endswith("_median")]
    return parts[2] if len(parts) > 2 else None


def verdict(ok):
    return "met" if ok else "MISSED"


def main():
    with (open(sys.argv[1]) if len(sys.argv) > 1 else sys.stdin) as f:
        context, rows = load(f)
    print("host: {} CPUs at {} MHz, load average {}".format(
        context.get("num_cpus"), context.get("mhz_per_cpu"),
        " ".join("%.2f" % x for x in context.get("load_avg", []))))

    steps = [r for r in rows if "particles" in r and "ns_per_particle_step" in r]
    if steps:
        print("\nstep benchmarks (ns per particle-step; particles = every point of the step's "
              "neighbour search)")
        print("%-52s %9s %9s %9s %9s %8s" % ("benchmark", "particles", "real", "cpu",
                                            "real/fluid", "B/part"))
        for r in steps:
            n = r["particles"]
            print("%-52s %9d %9.1f %9.1f %9.1f %8.1f" % (
                r["name"], n, r["real_ns"] / n, r["cpu_ns"] / n,
                r["real_ns"] / r.get("fluid_particles", n), r.get("bytes_per_particle", float("nan"))))

    block = {}
    for r in rows:
        if r["name"].startswith("fluid_block/"):
            block[(arg(r["name"], "N"), arg(r["name"], "threads"))] = r
    if block:
        print("\nfluid_block thread speedup (wall clock, threads:1 / threads:2)")
        for n in sorted({k[0] for k in block}):
            one, two = block.get((n, 1)), block.get((n, 2))
            if one and two:
                s = one["real_ns"] / two["real_ns"]
                print("  N = %6d: %.2fx  (target >= %.1fx: %s)" % (n, s, TARGET_SPEEDUP,
                                                                  verdict(s >= TARGET_SPEEDUP)))
        for n in sorted({k[0] for k in block}):
            one = block.get((n, 1))
            if one:
                v = one["real_ns"] / one["particles"]
                print("  N = %6d, one thread: %.1f ns/particle-step wall, %.1f cpu (target <= %.0f: %s)" % (
                    n, v, one["cpu_ns"] / one["particles"], TARGET_BLOCK_NS, verdict(v <= TARGET_BLOCK_NS)))

    tissue = [r for r in rows if r["name"].startswith("tissue_step/")]
    for threads in sorted({arg(r["name"], "threads") for r in tissue}):
        series = sorted((r for r in tissue if arg(r["name"], "threads") == threads),
                        key=lambda r: r["particles"])
        if len(series) < 2:
            continue
        xs = [r["particles"] for r in series]
        e_real = slope(xs, [r["real_ns"] for r in series])
        e_cpu = slope(xs, [r["cpu_ns"] for r in series])
        cells = ", ".join(str(arg(r["name"], "cells")) for r in series)
        print("\ntissue_step threads:%s, cells %s: cost ~ particles^%.3f (wall), ^%.3f (cpu) "
              "(target <= %.2f: %s)" % (threads, cells, e_real, e_cpu, TARGET_EXPONENT,
                                        verdict(e_real <= TARGET_EXPONENT)))
        print("  bytes per particle: " + ", ".join(
            "%s cells %.1f" % (arg(r["name"], "cells"), r.get("bytes_per_particle", float("nan")))
            for r in series))

    t23 = [r for r in tissue if arg(r["name"], "cells") == 23 and arg(r["name"], "threads") == 1]
    ref = [r for k, r in block.items() if k[1] == 1]
    if t23 and ref:
        b = min(ref, key=lambda r: r["particles"])
        ratio = (t23[0]["real_ns"] / t23[0]["particles"]) / (b["real_ns"] / b["particles"])
        print("\n23-cell tissue / %s per particle-step: %.2f (target <= %.1f: %s)" % (
            b["name"], ratio, TARGET_TISSUE_RATIO, verdict(ratio <= TARGET_TISSUE_RATIO)))

    cell = {r["name"]: r for r in rows if r["name"].startswith("cell_step/")}
    full = {arg_of(n): r for n, r in cell.items() if n.startswith("cell_step/full/")}
    if full:
        print("\ncell_step, time saved against the full step of the same resolution (wall, cpu);")
        print("  negative: slower. (skin:X and the full step are the same code at skin 0.10 = default.)")
        for n, r in cell.items():
            base = full.get(arg_of(n))
            if n.startswith("cell_step/full") or base is None:
                continue
            print("  %-44s %+6.1f %%  %+6.1f %%" % (
                n, 100 * (1 - r["real_ns"] / base["real_ns"]), 100 * (1 - r["cpu_ns"] / base["cpu_ns"])))

    nb = [r for r in rows if r["name"].startswith("neighbors/")]
    if nb:
        print("\nneighbour search (build + every pair), ns per particle (wall, cpu), pairs per particle")
        for r in nb:
            n = r["particles"]
            print("  %-44s %10.1f %10.1f %6.1f" % (r["name"], r["real_ns"] / n, r["cpu_ns"] / n,
                                                   r.get("pairs_per_particle", float("nan"))))
    kern = [r for r in rows if r["name"].startswith("kernel/")]
    if kern:
        print("\nkernels, ns per evaluation (wall)")
        for r in kern:
            print("  %-44s %6.2f" % (r["name"], r["ns_per_evaluation"]))


if __name__ == "__main__":
    main()
