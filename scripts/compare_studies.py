#!/usr/bin/python3
"""Two case_hardening_study outputs, state by state: compare_studies.py DIR_A DIR_B [MATERIAL]

For every (material, condition, boundary X/X0) state in both DIR_A/study.csv and DIR_B/study.csv
it prints the worst max |rho/rho0 - 1| over the state's cells in each run, and the tissue means
(layer "all" of summary.csv) of A/A0, R/R0 and solidity in each run with their difference B - A;
then the largest |B - A| of each quantity over all states. Use it to see what a change of model
(a fluid modulus, a kernel) does to the study's numbers, with both runs made the same way.
"""
import os
import sys

from drying_runs import read

GEOMETRY = [("A_A0", "A/A0"), ("R_R0", "R/R0"), ("solidity", "solidity")]


def states(directory, material):
    """{(material, condition, X/X0): {"density": worst, "A_A0": ..., ...}} of one output."""
    for name in ("study.csv", "summary.csv"):
        path = os.path.join(directory, name)
        if not os.path.isfile(path):
            sys.exit(f"compare_studies.py: {path} not found (not a case_hardening_study output?)")
    out = {}
    for r in read(os.path.join(directory, "study.csv")):
        if material and r["material"] != material:
            continue
        key = (r["material"], r["condition"], round(float(r["x_over_x0_boundary"]), 6))
        s = out.setdefault(key, {"density": 0.0})
        s["density"] = max(s["density"], float(r["density_error"]))
    for r in read(os.path.join(directory, "summary.csv")):
        key = (r["material"], r["condition"], round(float(r["x_over_x0_boundary"]), 6))
        if key in out and r["layer"] == "all":
            for q, _ in GEOMETRY:
                out[key][q] = float(r[q])
    return out


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    material = sys.argv[3] if len(sys.argv) > 3 else None
    a, b = states(sys.argv[1], material), states(sys.argv[2], material)
    common = sorted(set(a) & set(b), key=lambda k: (k[0], k[1], -k[2]))
    if not common:
        sys.exit("compare_studies.py: the two outputs share no state")
    head = " | ".join(f"{n} A | {n} B | B − A" for _, n in GEOMETRY)
    print(f"| material | condition | X/X0 | max density error A | B | {head} |")
    print("|---|---|---|---|---|" + "---|" * (3 * len(GEOMETRY)))
    worst = {q: 0.0 for q, _ in GEOMETRY}
    for k in common:
        cells = []
        for q, _ in GEOMETRY:
            d = b[k][q] - a[k][q]
            worst[q] = max(worst[q], abs(d))
            cells.append(f"{a[k][q]:.3f} | {b[k][q]:.3f} | {d:+.3f}")
        print(f"| {k[0]} | {k[1]} | {k[2]:g} | {100 * a[k]['density']:.2f} % | {100 * b[k]['density']:.2f} % | "
              + " | ".join(cells) + " |")
    only = sorted(set(a) ^ set(b))
    print(f"\n{len(common)} states in both; largest |B − A|: "
          + ", ".join(f"{n} {worst[q]:.3f}" for q, n in GEOMETRY)
          + (f"; {len(only)} states in one output only" if only else ""))


if __name__ == "__main__":
    main()
