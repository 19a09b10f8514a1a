#!/usr/bin/python3
"""Two drying_in_time runs side by side: compare_drying_runs.py DIR_A DIR_B [MEAN ...]

For each tissue-average X/X0 (default 0.9, 0.8, ..., 0.3) that both runs reach, each run is taken
at that mean (linear interpolation between its two nearest outputs, cell by cell) and compared
layer by layer: X/X0 (the layer's water over its fresh water), A/A0, R/R0 and solidity (plain
means over the layer's cells), with the model time at which each run got there. Made for
resolution checks (the same scene at two wall-particle counts) and for comparing conditions;
the two runs need the same layout. Prints a Markdown table.
"""
import sys

from drying_runs import GEOMETRY, Run, layer_means


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    a, b = Run(sys.argv[1]), Run(sys.argv[2])
    try:
        targets = [float(v) for v in sys.argv[3:]] or [0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3]
    except ValueError as e:
        sys.exit(f"compare_drying_runs.py: a MEAN is not a number ({e})")
    keys = ["x_over_x0"] + GEOMETRY
    print(f"| mean X/X0 | layer | t [s] A / B | X/X0 A / B | A/A0 A / B | R/R0 A / B | solidity A / B |")
    print("|---|---|---|---|---|---|---|")
    for mean in targets:
        sa, sb = a.at_mean(mean, keys), b.at_mean(mean, keys)
        if sa is None or sb is None:
            who = " and ".join(d for d, s in ((a.directory, sa), (b.directory, sb)) if s is None)
            print(f"| {mean:.3f} | - | {who} did not reach this mean X/X0 |||||")
            continue
        if sorted(c["cell_id"] for c in sa[1]) != sorted(c["cell_id"] for c in sb[1]):
            sys.exit("compare_drying_runs.py: the two runs have different cells (not the same layout)")
        ma = layer_means(sa[1], keys, water_weighted=("x_over_x0",))
        mb = layer_means(sb[1], keys, water_weighted=("x_over_x0",))
        if sorted(ma) != sorted(mb):
            sys.exit(f"compare_drying_runs.py: the runs have different layers ({sorted(ma)} and {sorted(mb)})")
        first = f"{mean:.3f}"
        for layer in ma:
            cols = " | ".join(f"{ma[layer][k]:.3f} / {mb[layer][k]:.3f}" for k in keys)
            t = f"{sa[0]:.1f} / {sb[0]:.1f}" if first else ""
            print(f"| {first} | {layer} | {t} | {cols} |")
            first = ""


if __name__ == "__main__":
    main()
