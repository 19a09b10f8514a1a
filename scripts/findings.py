#!/usr/bin/env python3
"""Check the paper's trend findings T1-T18 (docs/validation.md §6) and the water-content
reading's acceptance bounds against case_hardening_study outputs.

Usage: /usr/bin/python3 scripts/findings.py DIR [DIR ...] [--extra DIR]
Each DIR is a case_hardening_study output folder (summary.csv, study.csv); several folders are
merged (e.g. one run per material). An --extra folder only supplies uniform states for the
comparison of the case-hardened centre cell with a uniform tissue at the centre's own X/X0
(e.g. --states 1.0,0.8,0.6,0.475 for the paper's profile at 0.3). Prints Markdown tables: the
fluid bounds per state, each finding with its numbers and whether it holds, and apple against
the Gala end-point. Comparisons use the driest common boundary state (0.3 by default).
"""
import csv
import os
import sys
from collections import defaultdict


def load(dirs):
    summary, cells = [], []
    for d in dirs:
        with open(os.path.join(d, "summary.csv"), newline="") as f:
            summary += list(csv.DictReader(f))
        with open(os.path.join(d, "study.csv"), newline="") as f:
            cells += list(csv.DictReader(f))
    return summary, cells


def close(a, b):
    return abs(float(a) - b) < 1e-6


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    args = sys.argv[1:]
    extra = []
    if "--extra" in args:
        i = args.index("--extra")
        extra = args[i + 1:i + 2]
        args = args[:i] + args[i + 2:]
    summary, cells = load(args)
    extra_cells = load(extra)[1] if extra else []
    materials = sorted({r["material"] for r in summary})
    xs = sorted({float(r["x_over_x0_boundary"]) for r in summary})
    x = min(xs)
    x_mid = min((v for v in xs if x + 1e-9 < v < 1.0), default=None)

    def a(m, cond="uniform", layer="all", key="A_A0", at=x):
        for r in summary:
            if (r["material"] == m and r["condition"] == cond and r["layer"] == layer
                    and close(r["x_over_x0_boundary"], at)):
                return float(r[key])
        return None

    def group(m, cond, at, layers=None):
        return [c for c in cells if c["material"] == m and c["condition"] == cond
                and close(c["x_over_x0_boundary"], at) and (layers is None or int(c["layer"]) in layers)]

    fresh = {(c["material"], c["condition"], c["cell_id"]): c for c in cells if close(c["x_over_x0_boundary"], 1.0)}

    def mean(rows, key, ratio=False):
        if not rows:
            return None
        vals = []
        for c in rows:
            v = float(c[key])
            if ratio:
                v /= float(fresh[(c["material"], c["condition"], c["cell_id"])][key])
            vals.append(v)
        return sum(vals) / len(vals)

    # --- the fluid bounds of every state -------------------------------------------------------
    print("| material | condition | X/X0 | cells | water vs X/X0 (max dev) | expelled (max) | max density error | min fluid fill | max void | converged |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    groups = defaultdict(list)
    for c in cells:
        groups[(c["material"], c["condition"], float(c["x_over_x0_boundary"]))].append(c)
    for (m, cond, bx), rows in sorted(groups.items(), key=lambda k: (k[0][0], k[0][1], -k[0][2])):
        dev = max(abs(float(c["water_mass_ratio"]) - float(c["x_over_x0_cell"])) / float(c["x_over_x0_cell"]) for c in rows)
        expelled = max(max(0.0, 1.0 - float(c["water_mass_ratio"]) / float(c["x_over_x0_cell"])) for c in rows)
        print(f"| {m} | {cond} | {bx:.3g} | {len(rows)} | {dev:.4f} | {expelled:.4f} | "
              f"{max(float(c['density_error']) for c in rows):.4f} | {min(float(c['fluid_fill']) for c in rows):.3f} | "
              f"{max(float(c['void_fraction']) for c in rows):.4f} | {all(c['converged'] == 'true' for c in rows)} |")
    print()

    rows = []
    have = lambda *ms: all(mm in materials for mm in ms)
    for m in materials:
        seq = [(v, a(m, at=v), a(m, key="D_D0", at=v), a(m, key="P_P0", at=v)) for v in sorted(xs, reverse=True)]
        mono = all(seq[i][k] > seq[i + 1][k] for i in range(len(seq) - 1) for k in (1, 2, 3))
        rows.append((f"T1 {m}: A, D, P fall with X/X0 (uniform)",
                     "A/A0 " + ", ".join(f"{s[1]:.3f}" for s in seq), mono))
        ar, dr, pr = 1 - a(m), 1 - a(m, key="D_D0"), 1 - a(m, key="P_P0")
        rows.append((f"T2 {m}: reductions area > Feret > perimeter", f"{ar:.3f} > {dr:.3f} > {pr:.3f}", ar > dr > pr))
        c_, r_, el = a(m, key="C_C0"), a(m, key="R_R0"), a(m, key="EL_EL0")
        rows.append((f"T3/T4 {m}: C/C0 ~ 1, |R/R0 - 1| and |EL/EL0 - 1| of order 0.05",
                     f"C/C0 {c_:.3f}, R/R0 {r_:.3f}, EL/EL0 {el:.3f}",
                     abs(c_ - 1) <= 0.1 and abs(r_ - 1) <= 0.1 and abs(el - 1) <= 0.1))
        seq_el = [(v, a(m, key="EL_EL0", at=v)) for v in sorted(xs, reverse=True)]
        rates = [(seq_el[i + 1][1] - seq_el[i][1]) / (seq_el[i][0] - seq_el[i + 1][0]) for i in range(len(seq_el) - 1)]
        if len(rates) >= 2:
            rows.append((f"T6 {m}: elongation rises mainly in the final stage (rate dEL/d(-X/X0) per interval)",
                         ", ".join(f"{r:.2f}" for r in rates), rates[-1] == max(rates) and rates[-1] > 0))
    rows.append(("T7-T11 temperature, bulk shrinkage, porosity, carrot core", "not modelled (no temperature, no tissue outline metric, no intercellular space)", None))
    rows.append(("T12 ripe grape turgor < 0.1 MPa", "input (grape preset 80 kPa)", None))
    if have("grape", "apple", "potato"):
        g, ap, p = a("grape"), a("apple"), a("potato")
        rows.append(("T13 shrinkage grape > apple > potato (uniform A/A0); a/b chosen from the paper's explanation of T13",
                     f"grape {g:.3f}, apple {ap:.3f}, potato {p:.3f}", g < ap < p))
    if have("potato", "apple", "grape", "carrot"):
        size = {m: sum(float(c["area_um2"]) for c in group(m, "uniform", 1.0)) for m in ("potato", "apple", "grape", "carrot")}
        rows.append(("T14 fresh tissue potato > apple ~ grape > carrot (total cell area, um^2; by construction)",
                     ", ".join(f"{m} {v:.3g}" for m, v in size.items()),
                     size["potato"] > size["apple"] > size["carrot"] and size["potato"] > size["grape"] > size["carrot"]))
    if "carrot" in materials and len(materials) > 1:
        sol = {m: a(m, key="solidity") for m in materials}
        rr = {m: a(m, key="R_R0") for m in materials}
        rows.append(("T15 dried carrot stays inflated (highest solidity and R/R0)",
                     "solidity " + ", ".join(f"{m} {v:.3f}" for m, v in sol.items()) +
                     "; R/R0 " + ", ".join(f"{m} {v:.3f}" for m, v in rr.items()),
                     max(sol, key=sol.get) == "carrot" and max(rr, key=rr.get) == "carrot"))
    less_wrinkled = 0
    for m in materials:
        interior = {1, 2}
        us, cs = mean(group(m, "uniform", x, interior), "solidity"), mean(group(m, "case_hardened", x, interior), "solidity")
        ur, cr = mean(group(m, "uniform", x, interior), "roundness", True), mean(group(m, "case_hardened", x, interior), "roundness", True)
        ua, ca = mean(group(m, "uniform", x, interior), "area_um2", True), mean(group(m, "case_hardened", x, interior), "area_um2", True)
        os_, cos_ = mean(group(m, "case_hardened", x, {0}), "solidity"), cs
        if None in (us, cs, ur, cr):
            continue
        ok = cs > us and cr > ur
        less_wrinkled += ok
        rows.append((f"T16 {m}: case-hardened interior (layers 1-2) shrinks and wrinkles less than uniform",
                     f"A/A0 {ua:.3f} -> {ca:.3f}, solidity {us:.3f} -> {cs:.3f}, R/R0 {ur:.3f} -> {cr:.3f}; "
                     f"case-hardened outer layer solidity {os_:.3f}", ok and ca > ua))
        ui, ci = a(m, "uniform", "1"), a(m, "case_hardened", "1")
        if x_mid is not None and None not in (ui, ci):
            um, cm = a(m, "uniform", "1", at=x_mid), a(m, "case_hardened", "1", at=x_mid)
            rows.append((f"T16 {m}: the layer-1 size gap is largest at the driest state",
                         f"{ci - ui:.3f} at {x:.3g}, {cm - um:.3f} at {x_mid:.3g}", ci - ui > cm - um))
        centre = group(m, "case_hardened", x, {2})
        if centre:
            cx = float(centre[0]["x_over_x0_cell"])
            uc = group(m, "uniform", cx) or [c for c in extra_cells if c["material"] == m and c["condition"] == "uniform"
                                              and close(c["x_over_x0_boundary"], cx)]
            for c in extra_cells:
                fresh.setdefault((c["material"], c["condition"], c["cell_id"]), c) if close(c["x_over_x0_boundary"], 1.0) else None
            if uc:
                rows.append((f"T16 {m}: case-hardened centre cell (X/X0 {cx:.3g}) against a uniform tissue at {cx:.3g}",
                             f"solidity {float(centre[0]['solidity']):.3f} vs uniform mean {mean(uc, 'solidity'):.3f}; "
                             f"R/R0 {float(centre[0]['roundness']) / float(fresh[(m, 'case_hardened', centre[0]['cell_id'])]['roundness']):.3f} "
                             f"vs {mean(uc, 'roundness', True):.3f}", None))
    if "carrot" in materials:
        keys = ("R_R0", "C_C0", "EL_EL0")
        u = {k: a("carrot", "uniform", key=k) for k in keys}
        c = {k: a("carrot", "case_hardened", key=k) for k in keys}
        if None not in u.values() and None not in c.values():
            rows.append(("T17 case-hardened carrot: R and C higher, EL lower (tissue average)",
                         ", ".join(f"{k} {u[k]:.3f} -> {c[k]:.3f}" for k in keys),
                         c["R_R0"] > u["R_R0"] and c["C_C0"] > u["C_C0"] and c["EL_EL0"] < u["EL_EL0"]))
    rows.append(("T18 resistance rises with size, E x T0, turgor; falls with contraction", "a parameter sweep (scripts/t18_sweep.sh), not part of the study", None))
    print(f"| finding | numbers (boundary X/X0 = {x:.3g}) | holds |")
    print("|---|---|---|")
    for name, text, ok in rows:
        print(f"| {name} | {text} | {'—' if ok is None else ('yes' if ok else 'no')} |")
    print(f"\nCase-hardened interior less wrinkled (solidity and R/R0) in {less_wrinkled} of {len(materials)} materials.\n")
    if "apple" in materials:
        print("| apple, uniform tissue | A/A0 | D/D0 (Feret) | P/P0 | R/R0 | C/C0 | EL/EL0 | solidity |")
        print("|---|---|---|---|---|---|---|---|")
        print("| Gala end-point (X/X0 not stated) | 0.40 | 0.60-0.65 | 0.70 | ~1.05 | — | up | — |")
        for v in sorted(xs):
            if v < 1.0:
                print(f"| X/X0 = {v:.3g} | " + " | ".join(f"{a('apple', key=k, at=v):.3f}" for k in ("A_A0", "D_D0", "P_P0", "R_R0", "C_C0", "EL_EL0", "solidity")) + " |")


if __name__ == "__main__":
    main()
