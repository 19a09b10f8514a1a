"""Reading drying_in_time outputs, shared by the comparison scripts (not run on its own).

A run's state at a tissue-average X/X0 between two outputs is interpolated linearly, cell by
cell, between the two outputs nearest that mean.
"""
import csv
import os
import sys
from collections import defaultdict

GEOMETRY = ["a_over_a0", "r_over_r0", "solidity"]


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class Run:
    """DIR/tissue.csv and DIR/drying.csv of one drying_in_time run."""

    def __init__(self, directory):
        self.directory = directory
        for name in ("tissue.csv", "drying.csv"):
            if not os.path.isfile(os.path.join(directory, name)):
                sys.exit(f"{os.path.basename(sys.argv[0])}: {directory} has no {name} (not a drying_in_time output)")
        tissue = read(f"{directory}/tissue.csv")
        self.times = [float(r["time_s"]) for r in tissue]
        self.means = [float(r["x_over_x0_mean"]) for r in tissue]
        self.by_time = defaultdict(list)
        for r in read(f"{directory}/drying.csv"):
            self.by_time[float(r["time_s"])].append(r)
        if not self.times or self.times[0] not in self.by_time:
            sys.exit(f"{os.path.basename(sys.argv[0])}: {directory}/drying.csv has no rows for the first output")
        # The fresh water of each cell, from the first output (the fresh tissue).
        self.fresh_water = {int(r["cell_id"]): float(r["water_kg"]) for r in self.by_time[self.times[0]]}

    def at_mean(self, mean, keys):
        """(time, cells) where the tissue average first reaches `mean`, or None if it never does.
        Each cell is a dict of its layer, id, fresh water (that of the first output) and `keys`
        interpolated."""
        k = next((i for i in range(1, len(self.means)) if self.means[i] <= mean), None)
        if k is None or self.means[k - 1] < mean:
            return None
        span = self.means[k - 1] - self.means[k]
        w = (self.means[k - 1] - mean) / span if span > 0 else 1.0
        a = {int(r["cell_id"]): r for r in self.by_time[self.times[k - 1]]}
        b = {int(r["cell_id"]): r for r in self.by_time[self.times[k]]}
        if a.keys() != b.keys() or a.keys() != self.fresh_water.keys():
            sys.exit(f"{os.path.basename(sys.argv[0])}: {self.directory}/drying.csv: the outputs at t = "
                     f"{self.times[k - 1]} s and {self.times[k]} s do not hold the same cells as the first")
        cells = []
        for i in a:
            c = dict(layer=int(a[i]["layer"]), cell_id=i, fresh_water=self.fresh_water[i])
            for q in keys:
                c[q] = (1 - w) * float(a[i][q]) + w * float(b[i][q])
            cells.append(c)
        return (1 - w) * self.times[k - 1] + w * self.times[k], cells


def layer_means(cells, keys, water_weighted=()):
    """Per layer, the plain mean of each key, except the keys in `water_weighted` (X/X0), which
    are weighted by the cells' fresh water (the layer's water over its fresh water)."""
    acc = defaultdict(list)
    for c in cells:
        acc[int(c["layer"])].append(c)
    out = {}
    for layer, cs in sorted(acc.items()):
        m = {}
        for k in keys:
            if k in water_weighted:
                m[k] = sum(c[k] * c["fresh_water"] for c in cs) / sum(c["fresh_water"] for c in cs)
            else:
                m[k] = sum(float(c[k]) for c in cs) / len(cs)
        out[layer] = m
    return out
