#!/usr/bin/env python3
"""Draw the single-cell states written by `single_cell` as one PNG.

Usage: /usr/bin/python3 scripts/plot_single_cell.py DIR   (reads DIR/single_cell_*.vtp and
DIR/single_cell.csv, writes DIR/single_cell.png). Needs Debian's python3-matplotlib.
"""
import csv
import glob
import os
import sys
import xml.etree.ElementTree as ET

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_single_cell: matplotlib is missing (apt-get install python3-matplotlib)")


def read_vtp(path):
    """Points (x, y in um), the wall outline indices and the point arrays of a turgor .vtp."""
    root = ET.parse(path).getroot()
    piece = root.find("./PolyData/Piece")
    arrays = {}
    for section in ("PointData",):
        for node in piece.find(section).iter("DataArray"):
            arrays[node.get("Name")] = [float(v) for v in node.text.split()]
    pts = [float(v) for v in piece.find("Points/DataArray").text.split()]
    xs = [1e6 * v for v in pts[0::3]]
    ys = [1e6 * v for v in pts[1::3]]
    lines = piece.find("Lines")
    outline = []
    if lines is not None:
        for node in lines.iter("DataArray"):
            if node.get("Name") == "connectivity":
                outline = [int(v) for v in node.text.split()]
    return xs, ys, outline, arrays


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    files = sorted(glob.glob(os.path.join(folder, "single_cell_*.vtp")), reverse=True)
    if not files:
        sys.exit(f"plot_single_cell: no single_cell_*.vtp in {folder}")
    rows = {}
    csv_path = os.path.join(folder, "single_cell.csv")
    if os.path.exists(csv_path):
        with open(csv_path, newline="") as f:
            for row in csv.DictReader(f):
                rows[f"{float(row['x_over_x0']):.2f}"] = row
    fig, axes = plt.subplots(1, len(files), figsize=(3.0 * len(files), 3.4), squeeze=False)
    fresh = read_vtp(files[0])
    cx = sum(fresh[0][i] for i in fresh[2]) / max(1, len(fresh[2]))
    cy = sum(fresh[1][i] for i in fresh[2]) / max(1, len(fresh[2]))
    half = 0.6 * (max(fresh[0]) - min(fresh[0]))
    for ax, path in zip(axes[0], files):
        xs, ys, outline, arrays = read_vtp(path)
        kind = arrays.get("kind", [0] * len(xs))
        fluid = [i for i, k in enumerate(kind) if k == 0]
        ax.scatter([xs[i] for i in fluid], [ys[i] for i in fluid], s=3, c="#3b7dd8", lw=0)
        ax.plot([xs[i] for i in outline], [ys[i] for i in outline], "-", color="#2b6b2b", lw=1.4)
        tag = os.path.basename(path)[len("single_cell_"):-len(".vtp")]
        title = f"X/X0 = {tag}"
        if tag in rows:
            r = rows[tag]
            title += f"\nA/A0 {float(r['A_A0']):.2f}  solidity {float(r['solidity']):.3f}"
        ax.set_title(title, fontsize=9)
        ax.set_xlim(cx - half, cx + half)
        ax.set_ylim(cy - half, cy + half)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    axes[0][0].set_ylabel(f"{2 * half:.0f} um across")
    fig.suptitle("turgor single apple cell: wall (green) and fluid particles (blue)", fontsize=10)
    fig.tight_layout()
    out = os.path.join(folder, "single_cell.png")
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, out)
    print(f"plot_single_cell: wrote {out}")


if __name__ == "__main__":
    main()
