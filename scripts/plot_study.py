#!/usr/bin/env python3
"""Figures of a case_hardening_study run (matplotlib, Debian's python3-matplotlib).

Usage: /usr/bin/python3 scripts/plot_study.py DIR
Reads DIR/summary.csv and DIR/snapshots/*.vtp; writes into DIR/figures/:
  <material>_tissue.png      rows uniform / case hardened, one tissue per state, cells
                             coloured by their X/X0 (like the paper's Figs. 5-8);
  <material>_parameters.png  A/A0, D/D0, P/P0, R/R0, EL/EL0, C/C0 against the tissue-average
                             X/X0, uniform vs case hardened (like Figs. 11, 16, 20, 24), with
                             the measured Gala apple end-point where it exists.
"""
import csv
import glob
import os
import re
import sys
import xml.etree.ElementTree as ET

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection
except ImportError:
    sys.exit("plot_study: matplotlib is missing (apt-get install python3-matplotlib)")

# Measured Gala apple end of drying (Drying Technology 32(4), 2014; docs/validation.md §1):
# area -60 %, Feret diameter -40 %, perimeter -30 %, roundness and elongation +5 %, compactness
# unchanged. The end moisture content is not stated.
APPLE_END = {"A_A0": 0.40, "D_D0": 0.60, "P_P0": 0.70, "R_R0": 1.05, "EL_EL0": 1.05, "C_C0": 1.00}
PANELS = [("A_A0", "A/A0"), ("D_D0", "D/D0"), ("P_P0", "P/P0"),
          ("R_R0", "R/R0"), ("EL_EL0", "EL/EL0"), ("C_C0", "C/C0")]


def save(fig, path):
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, path)
    plt.close(fig)
    print(f"plot_study: wrote {path}")


def read_cells(path):
    """Wall outlines (um) and X/X0 per cell of a study snapshot."""
    piece = ET.parse(path).getroot().find("./PolyData/Piece")
    pts = [float(v) for v in piece.find("Points/DataArray").text.split()]
    arrays = {n.get("Name"): n.text.split() for n in piece.find("PointData").iter("DataArray")}
    moisture = [float(v) for v in arrays["x_over_x0"]]
    conn = offs = []
    for n in piece.find("Lines").iter("DataArray"):
        if n.get("Name") == "connectivity":
            conn = [int(v) for v in n.text.split()]
        elif n.get("Name") == "offsets":
            offs = [int(v) for v in n.text.split()]
    cells, start = [], 0
    for end in offs:
        idx = conn[start:end]
        cells.append(([(1e6 * pts[3 * i], 1e6 * pts[3 * i + 1]) for i in idx], moisture[idx[0]]))
        start = end
    return cells


def tissue_figure(folder, material):
    rows = []
    for condition in ("uniform", "case_hardened"):
        files = glob.glob(os.path.join(folder, "snapshots", f"{material}_{condition}_*.vtp"))
        files.sort(key=lambda f: -float(re.search(r"_([0-9.]+)\.vtp$", f).group(1)))
        rows.append((condition, files))
    ncol = max(len(f) for _, f in rows)
    if ncol == 0:
        return
    fig, axes = plt.subplots(2, ncol, figsize=(2.6 * ncol, 5.6), squeeze=False)
    cmap = plt.get_cmap("Blues")
    extent = None
    for r, (condition, files) in enumerate(rows):
        for c in range(ncol):
            ax = axes[r][c]
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_aspect("equal")
            if c >= len(files):
                ax.axis("off")
                continue
            cells = read_cells(files[c])
            polys = [p for p, _ in cells]
            colours = [cmap(m) for _, m in cells]
            ax.add_collection(PolyCollection(polys, facecolors=colours, edgecolors="#1f4d1f", linewidths=0.6))
            if extent is None:
                xs = [x for p in polys for x, _ in p]
                ys = [y for p in polys for _, y in p]
                pad = 0.05 * (max(xs) - min(xs))
                extent = (min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad)
            ax.set_xlim(extent[0], extent[1])
            ax.set_ylim(extent[2], extent[3])
            x = re.search(r"_([0-9.]+)\.vtp$", files[c]).group(1)
            ax.set_title(f"boundary X/X0 = {x}", fontsize=8)
        axes[r][0].set_ylabel(condition.replace("_", " "))
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, 1))
    fig.colorbar(sm, ax=axes, shrink=0.6, label="cell X/X0")
    fig.suptitle(f"{material}: 23-cell tissue drying, uniform vs case hardened "
                 f"({extent[1] - extent[0]:.0f} um across)", fontsize=10)
    save(fig, os.path.join(folder, "figures", f"{material}_tissue.png"))


def parameter_figure(folder, material, summary):
    fig, axes = plt.subplots(2, 3, figsize=(11, 6.5))
    for ax, (key, label) in zip(axes.flat, PANELS):
        for condition, style in (("uniform", "o-"), ("case_hardened", "s--")):
            # against the water the cells actually hold (the mean water_mass_ratio: X/X0 unless the
            # valve let water out), or the tissue-average X/X0 for tables without it
            water = "water_mass_ratio" if summary and "water_mass_ratio" in summary[0] else "x_over_x0_mean"
            pts = sorted((float(r[water]), float(r[key])) for r in summary
                         if r["material"] == material and r["condition"] == condition and r["layer"] == "all")
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=condition.replace("_", " "))
        if material == "apple":
            ax.axhline(APPLE_END[key], color="#b03030", ls=":", lw=1.2,
                       label="Gala, end of drying (X/X0 not stated)")
        ax.set_xlabel("tissue-mean water W/W0")
        ax.set_ylabel(label)
        ax.set_xlim(1.02, 0.2)
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle(f"{material}: normalised cell parameters (mean over the 23 cells of each cell's "
                 f"ratio to its fresh state)", fontsize=10)
    fig.tight_layout()
    save(fig, os.path.join(folder, "figures", f"{material}_parameters.png"))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        summary = list(csv.DictReader(f))
    os.makedirs(os.path.join(folder, "figures"), exist_ok=True)
    materials = []
    for r in summary:
        if r["material"] not in materials:
            materials.append(r["material"])
    for m in materials:
        tissue_figure(folder, m)
        parameter_figure(folder, m, summary)


if __name__ == "__main__":
    main()
