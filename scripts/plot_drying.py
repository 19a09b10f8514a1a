#!/usr/bin/python3
"""Figures of a drying_in_time run: plot_drying.py DIR [--strip N]

Reads DIR/tissue.csv, DIR/drying.csv and DIR/outlines.csv and writes into DIR/figures/:
  drying_curve.png   tissue-average X/X0 against time, and the mean of each layer
  geometry.png       A/A0, R/R0 and solidity of each layer against time
  moisture_map.png   a strip of tissue snapshots, cells coloured by X/X0
  moisture_map.gif   the same for every output, an animation a browser plays
Needs Debian's python3-matplotlib, python3-numpy and python3-pil (scripts/install-deps.sh).
"""
import csv
import os
import sys
from collections import defaultdict

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection
    import numpy as np
    from PIL import Image
except ImportError as e:  # say what is missing instead of a traceback
    sys.exit(f"plot_drying.py: {e.name} is missing (Debian: python3-matplotlib python3-numpy python3-pil)")


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    strip = int(sys.argv[3]) if len(sys.argv) > 3 and sys.argv[2] == "--strip" else 6
    figs = os.path.join(out, "figures")
    os.makedirs(figs, exist_ok=True)
    tissue = read(os.path.join(out, "tissue.csv"))
    cells = read(os.path.join(out, "drying.csv"))
    times = [float(r["time_s"]) for r in tissue]
    if len(times) < 2:
        sys.exit("plot_drying.py: fewer than two outputs; nothing to plot")
    # One linear time axis in the unit that suits the run's length.
    span = max(times)
    unit, scale = ("s", 1.0) if span < 600 else ("min", 60.0) if span < 3 * 3600 else ("h", 3600.0)
    hours = np.array(times) / scale
    by_time = defaultdict(list)
    for r in cells:
        by_time[float(r["time_s"])].append(r)
    layers = sorted({int(r["layer"]) for r in cells})

    def layer_mean(key):
        return {L: [np.mean([float(r[key]) for r in by_time[t] if int(r["layer"]) == L]) for t in times]
                for L in layers}

    def layer_moisture():  # water over fresh water per layer, as the tissue's mean
        def one(rows):
            return sum(float(r["water_kg"]) for r in rows) / sum(float(r["water_kg"]) / float(r["x_over_x0"]) for r in rows)
        return {L: [one([r for r in by_time[t] if int(r["layer"]) == L]) for t in times] for L in layers}

    # Drying curve.
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(hours, [float(r["x_over_x0_mean"]) for r in tissue], "k-", lw=2, label="tissue")
    for L, v in layer_moisture().items():
        ax.plot(hours, v, "--", label=f"layer {L}" + (" (boundary)" if L == 0 else ""))
    ax.set_xlabel(f"time [{unit}]")
    ax.set_ylabel("X/X0")
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("drying curve (water of the cells)")
    fig.tight_layout()
    fig.savefig(os.path.join(figs, "drying_curve.png"), dpi=130)
    plt.close(fig)

    # Geometry per layer.
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6))
    for ax, key, label in zip(axes, ["a_over_a0", "r_over_r0", "solidity"], ["A/A0", "R/R0", "solidity"]):
        for L, v in layer_mean(key).items():
            ax.plot(hours, v, label=f"layer {L}")
        ax.set_xlabel(f"time [{unit}]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(figs, "geometry.png"), dpi=130)
    plt.close(fig)

    # Moisture maps from the wall outlines.
    outlines = defaultdict(lambda: defaultdict(list))
    with open(os.path.join(out, "outlines.csv"), newline="") as f:
        for r in csv.DictReader(f):
            outlines[float(r["time_s"])][int(r["cell_id"])].append((float(r["x_um"]), float(r["y_um"])))
    xy = np.array([p for t in outlines.values() for c in t.values() for p in c])
    lo, hi = xy.min(axis=0) - 10, xy.max(axis=0) + 10
    cmap = plt.get_cmap("viridis")
    # One colour scale for every frame, from 0 to the wettest cell (a cell can take up water
    # and pass 1).
    x_top = max(1.0, max(float(r["x_over_x0"]) for rows in by_time.values() for r in rows))

    def draw(ax, t):
        polys = [outlines[t][i] for i in sorted(outlines[t])]
        x = [float(r["x_over_x0"]) for r in sorted(by_time[t], key=lambda r: int(r["cell_id"]))]
        pc = PolyCollection(polys, array=np.array(x), cmap=cmap, edgecolors="k", linewidths=0.4)
        pc.set_clim(0, x_top)
        ax.add_collection(pc)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        mean = float(next(r["x_over_x0_mean"] for r in tissue if float(r["time_s"]) == t))
        ax.set_title(f"t = {t / scale:.3g} {unit}, X/X0 = {mean:.2f}", fontsize=8)
        return pc

    picks = sorted({times[int(round(k * (len(times) - 1) / (strip - 1)))] for k in range(strip)})
    fig, axes = plt.subplots(1, len(picks), figsize=(2.4 * len(picks), 2.8))
    axes = np.atleast_1d(axes)
    for ax, t in zip(axes, picks):
        pc = draw(ax, t)
    fig.colorbar(pc, ax=list(axes), shrink=0.8, label="X/X0 of the cell")
    fig.savefig(os.path.join(figs, "moisture_map.png"), dpi=130)
    plt.close(fig)

    frames = []
    for t in times:
        fig, ax = plt.subplots(figsize=(4, 3.6))
        pc = draw(ax, t)
        fig.colorbar(pc, ax=ax, shrink=0.8, label="X/X0")
        fig.canvas.draw()
        frames.append(Image.fromarray(np.asarray(fig.canvas.buffer_rgba())).convert("P", palette=Image.ADAPTIVE))
        plt.close(fig)
    frames[0].save(os.path.join(figs, "moisture_map.gif"), save_all=True, append_images=frames[1:], duration=300,
                   loop=0)
    print(f"plot_drying.py: wrote {figs}/drying_curve.png, geometry.png, moisture_map.png, moisture_map.gif")


if __name__ == "__main__":
    main()
