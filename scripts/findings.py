#!/usr/bin/env python3
"""Check the paper's findings T13-T17 (docs/validation.md §6) against study outputs.

Usage: /usr/bin/python3 scripts/findings.py DIR [DIR ...]
Each DIR is a case_hardening_study output folder (summary.csv, study.csv); several folders are
merged (e.g. one run per material). Prints a Markdown table: finding, numbers, holds or not.
Comparisons use the driest common boundary state (0.3 by default).
"""
import csv
import os
import sys


def load(dirs):
    summary, cells = [], []
    for d in dirs:
        with open(os.path.join(d, "summary.csv"), newline="") as f:
            summary += list(csv.DictReader(f))
        with open(os.path.join(d, "study.csv"), newline="") as f:
            cells += list(csv.DictReader(f))
    return summary, cells


def value(summary, material, condition, x, layer, key):
    for r in summary:
        if (r["material"] == material and r["condition"] == condition and r["layer"] == layer
                and abs(float(r["x_over_x0_boundary"]) - x) < 1e-9):
            return float(r[key])
    return None


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    summary, cells = load(sys.argv[1:])
    materials = sorted({r["material"] for r in summary})
    xs = sorted({float(r["x_over_x0_boundary"]) for r in summary})
    x = min(xs)
    x_mid = min((v for v in xs if v > x + 1e-9 and v < 1.0), default=None)
    rows = []

    def a(m, cond="uniform", layer="all", key="A_A0", at=x):
        return value(summary, m, cond, at, layer, key)

    have = lambda *ms: all(m in materials for m in ms)
    if have("grape", "apple", "potato"):
        g, ap, p = a("grape"), a("apple"), a("potato")
        rows.append(("T13 shrinkage grape > apple > potato (uniform A/A0)",
                     f"grape {g:.3f}, apple {ap:.3f}, potato {p:.3f}", g < ap < p))
    if have("potato", "apple", "grape", "carrot"):
        size = {m: sum(float(c["area_um2"]) for c in cells if c["material"] == m
                       and c["condition"] == "uniform" and float(c["x_over_x0_boundary"]) == 1.0)
                for m in ("potato", "apple", "grape", "carrot")}
        rows.append(("T14 fresh tissue potato > apple ~ grape > carrot (total cell area, um^2)",
                     ", ".join(f"{m} {v:.3g}" for m, v in size.items()),
                     size["potato"] > size["apple"] > size["carrot"] and size["potato"] > size["grape"] > size["carrot"]))
    if "carrot" in materials and len(materials) > 1:
        sol = {m: a(m, key="solidity") for m in materials}
        rr = {m: a(m, key="R_R0") for m in materials}
        rows.append(("T15 dried carrot stays inflated (highest solidity and R/R0)",
                     "solidity " + ", ".join(f"{m} {v:.3f}" for m, v in sol.items()) +
                     "; R/R0 " + ", ".join(f"{m} {v:.3f}" for m, v in rr.items()),
                     max(sol, key=sol.get) == "carrot" and max(rr, key=rr.get) == "carrot"))
    for m in materials:
        ui, ci = a(m, "uniform", "1"), a(m, "case_hardened", "1")
        uc, cc = a(m, "uniform", "2"), a(m, "case_hardened", "2")
        us, cs = a(m, "uniform", "1", "solidity"), a(m, "case_hardened", "1", "solidity")
        if None in (ui, ci, uc, cc, us, cs):
            continue
        gap = ci - ui
        gap_mid = None
        if x_mid is not None:
            um, cm = a(m, "uniform", "1", at=x_mid), a(m, "case_hardened", "1", at=x_mid)
            if None not in (um, cm):
                gap_mid = cm - um
        text = (f"layer 1 A/A0 {ui:.3f} -> {ci:.3f}, centre {uc:.3f} -> {cc:.3f}, layer-1 solidity "
                f"{us:.3f} -> {cs:.3f}" + (f"; layer-1 gap {gap:.3f} at {x}, {gap_mid:.3f} at {x_mid}"
                                             if gap_mid is not None else ""))
        ok = ci > ui and cc > uc and cs >= us and (gap_mid is None or gap > gap_mid)
        rows.append((f"T16 {m}: case-hardened interior shrinks and wrinkles less, most at X/X0 = {x}", text, ok))
    if "carrot" in materials:
        keys = ("R_R0", "C_C0", "EL_EL0")
        u = {k: a("carrot", "uniform", key=k) for k in keys}
        c = {k: a("carrot", "case_hardened", key=k) for k in keys}
        if None not in u.values() and None not in c.values():
            rows.append(("T17 case-hardened carrot: R and C higher, EL lower (tissue average)",
                         ", ".join(f"{k} {u[k]:.3f} -> {c[k]:.3f}" for k in keys),
                         c["R_R0"] > u["R_R0"] and c["C_C0"] > u["C_C0"] and c["EL_EL0"] < u["EL_EL0"]))
    print(f"| finding | numbers (boundary X/X0 = {x}) | holds |")
    print("|---|---|---|")
    for name, text, ok in rows:
        print(f"| {name} | {text} | {'yes' if ok else 'no'} |")
    print("| T18 resistance rises with size, E x T0, turgor; falls with contraction | needs a parameter sweep, not part of the study | not evaluated |")


if __name__ == "__main__":
    main()
