#!/usr/bin/env python3
"""Compares single_cell runs at two resolutions (or two settings) state by state: A/A0, P/P0,
R/R0 and solidity from single_cell.csv, and the dominant Fourier mode of the wall's r(theta)
from the .vtp snapshots.

Usage: /usr/bin/python3 scripts/resolution_check.py DIR_A DIR_B
Make the runs first, e.g. (docs/drying_methods.md):
  build/release/examples/single_cell --out sc96
  build/release/examples/single_cell --out sc192 --wall-particles 192 --max-steps 2000000
"""
import csv
import math
import os
import re
import sys


def wall_outline(vtp):
    text = open(vtp).read()
    pts = re.search(r"<Points>.*?format=\"ascii\">(.*?)</DataArray>", text, re.S).group(1).split()
    kind = re.search(r"Name=\"kind\"[^>]*format=\"ascii\">(.*?)</DataArray>", text, re.S).group(1).split()
    xy = [(float(pts[3 * i]), float(pts[3 * i + 1])) for i in range(len(kind))]
    return [p for p, k in zip(xy, kind) if int(float(k)) == 1]


def dominant_mode(wall):
    """The mode k >= 2 with the largest amplitude of r(theta) - mean r, sampled along the wall."""
    n = len(wall)
    cx = sum(p[0] for p in wall) / n
    cy = sum(p[1] for p in wall) / n
    th = [math.atan2(p[1] - cy, p[0] - cx) for p in wall]
    r = [math.hypot(p[0] - cx, p[1] - cy) for p in wall]
    rm = sum(r) / n
    best, amp = 0, 0.0
    for k in range(2, n // 4):
        c = sum((ri - rm) * math.cos(k * t) for ri, t in zip(r, th)) / n
        s = sum((ri - rm) * math.sin(k * t) for ri, t in zip(r, th)) / n
        a = math.hypot(c, s)
        if a > amp:
            best, amp = k, a
    return best, amp / rm


def rows(d):
    return {f"{float(r['x_over_x0']):.2f}": r for r in csv.DictReader(open(os.path.join(d, "single_cell.csv")))}


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a, b = sys.argv[1:]
    ra, rb = rows(a), rows(b)
    print(f"| X/X0 | A/A0 {a} / {b} | P/P0 | R/R0 | solidity | dominant mode (amplitude / mean r) | max difference of A, R, solidity |")
    print("|---|---|---|---|---|---|---|")
    for x in ra:
        if x not in rb:
            continue
        va, vb = ra[x], rb[x]
        ma = dominant_mode(wall_outline(os.path.join(a, f"single_cell_{x}.vtp")))
        mb = dominant_mode(wall_outline(os.path.join(b, f"single_cell_{x}.vtp")))
        diff = max(abs(float(va[k]) - float(vb[k])) for k in ("A_A0", "R_R0", "solidity"))
        cols = [f"{float(va[k]):.3f} / {float(vb[k]):.3f}" for k in ("A_A0", "P_P0", "R_R0", "solidity")]
        print(f"| {x} | " + " | ".join(cols) + f" | {ma[0]} ({ma[1]:.3f}) / {mb[0]} ({mb[1]:.3f}) | {diff:.3f} |")


if __name__ == "__main__":
    main()
