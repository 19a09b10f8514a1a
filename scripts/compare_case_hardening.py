#!/usr/bin/python3
"""Emergent against prescribed case hardening: compare_case_hardening.py DRYING_DIR STUDY_DIR [MATERIAL]

DRYING_DIR is a drying_in_time output, STUDY_DIR a case_hardening_study output of the same
material and resolution. For every case-hardened state of the study, the drying run is taken at
the same tissue-average X/X0 (linear interpolation between its two nearest outputs, cell by
cell) and the two are compared layer by layer: X/X0, A/A0, R/R0 and solidity. The prescribed
profile is the paper's (the boundary layer dries 100 %, the next 87.5 %, the interior 75 % of the
boundary's loss); the emergent one is what the transport made. Prints a Markdown table.
"""
import sys

from drying_runs import GEOMETRY, Run, layer_means, read


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    drying_dir, study_dir = sys.argv[1], sys.argv[2]
    material = sys.argv[3] if len(sys.argv) > 3 else "apple"
    run = Run(drying_dir)

    study = [r for r in read(f"{study_dir}/study.csv") if r["material"] == material]
    fresh = {int(r["cell_id"]): r for r in study if r["condition"] == "case_hardened" and float(r["x_over_x0_boundary"]) == 1.0}
    if not fresh:
        sys.exit(f"compare_case_hardening.py: no case-hardened {material} rows in {study_dir}/study.csv")
    states = sorted({float(r["x_over_x0_boundary"]) for r in study if r["condition"] == "case_hardened"}, reverse=True)
    print(f"| state | layer | X/X0 prescribed | X/X0 emergent | A/A0 prescribed | A/A0 emergent | R/R0 prescribed "
          f"| R/R0 emergent | solidity prescribed | solidity emergent |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for xb in states[1:]:
        rows = [r for r in study if r["condition"] == "case_hardened" and float(r["x_over_x0_boundary"]) == xb]
        for r in rows:
            f = fresh[int(r["cell_id"])]
            r["x_over_x0"] = r["x_over_x0_cell"]
            r["a_over_a0"] = float(r["area_um2"]) / float(f["area_um2"])
            r["r_over_r0"] = float(r["roundness"]) / float(f["roundness"])
        mean = sum(float(r["x_over_x0_cell"]) for r in rows) / len(rows)
        keys = ["x_over_x0"] + GEOMETRY
        found = run.at_mean(mean, keys)
        if found is None:
            print(f"| boundary {xb:.2f} (mean {mean:.3f}) | - | the drying run did not reach this mean X/X0 |||||||")
            continue
        t, emergent = found
        pre, emg = layer_means(rows, keys), layer_means(emergent, keys)
        for L in pre:
            p, e = pre[L], emg.get(L)
            if e is None:
                continue
            print(f"| mean {mean:.3f} (t = {t:.0f} s) | {L} | {p['x_over_x0']:.3f} | {e['x_over_x0']:.3f} | "
                  f"{p['a_over_a0']:.3f} | {e['a_over_a0']:.3f} | {p['r_over_r0']:.3f} | {e['r_over_r0']:.3f} | "
                  f"{p['solidity']:.3f} | {e['solidity']:.3f} |")


if __name__ == "__main__":
    main()
