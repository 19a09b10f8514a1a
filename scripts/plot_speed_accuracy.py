#!/usr/bin/python3
"""Pareto plot of speed_accuracy.csv: error against wall time, one column per case (top: A/A0;
bottom: the largest error of A/A0, P/P0, R/R0 and solidity).

Usage: /usr/bin/python3 scripts/plot_speed_accuracy.py DIR   (reads DIR/speed_accuracy.csv,
writes DIR/pareto.png). Needs Debian's python3-matplotlib.

Each point is one run; its label is the setting changed from the baseline. The line joins the
Pareto-optimal runs (no other run is both faster and more accurate). The reference itself has
zero error by definition and is drawn at the bottom edge. Errors are absolute differences of
the ratio from the reference's; a zero error of a non-reference run is drawn at the floor too.
"""
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    sys.exit("plot_speed_accuracy.py: matplotlib is missing (Debian: apt install python3-matplotlib)")


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def pareto(points):
    """Indices of the points not dominated in (time, error), sorted by time."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], float("inf")
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_speed_accuracy.py DIR")
    folder = sys.argv[1]
    rows = [r for r in read(os.path.join(folder, "speed_accuracy.csv")) if r["err_A"] != ""]
    if not rows:
        sys.exit("plot_speed_accuracy.py: no row with an error yet (the reference has not run)")
    cases = sorted({r["case"] for r in rows}, key=lambda c: (c != "cell", c))
    metrics = [("|A/A0 - A/A0 of the reference|", lambda r: float(r["err_A"])),
               ("largest error of A/A0, P/P0, R/R0, solidity",
                lambda r: max(float(r[k]) for k in ("err_A", "err_P", "err_R", "err_solidity")))]
    fig, axes = plt.subplots(len(metrics), len(cases), figsize=(6.4 * len(cases), 4.4 * len(metrics)),
                             squeeze=False)
    for row, (ylabel, metric) in enumerate(metrics):
        for col, case in enumerate(cases):
            panel(axes[row][col], [r for r in rows if r["case"] == case], case, ylabel, metric)
    fig.tight_layout()
    out = os.path.join(folder, "pareto.png")
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, out)  # no half-written figure
    print(f"plot_speed_accuracy.py: wrote {out}")


def panel(ax, rs, case, ylabel, metric):
    errors = [metric(r) for r in rs if r["setting"] != "reference" and metric(r) > 0]
    floor = min(errors) / 3 if errors else 1e-6
    pts = [(float(r["wall_s"]), max(metric(r), floor)) for r in rs]
    for (t, e), r in zip(pts, rs):
        ref = r["setting"] == "reference"
        base = r["setting"] == "baseline"
        ok = r["converged"] == "true"
        ax.scatter([t], [e], s=60 if (ref or base) else 30,
                   marker="*" if ref else ("s" if base else "o"),
                   color="black" if ref else ("tab:red" if base else "tab:blue"),
                   facecolors=None if ok else "none", zorder=3)
        label = "reference" if ref else ("baseline" if base else f'{r["setting"]} {r["value"]}')
        if not ok:
            label += " (not converged)"
        ax.annotate(label, (t, e), textcoords="offset points", xytext=(4, 3), fontsize=7)
    front = pareto(pts)
    ax.plot([pts[i][0] for i in front], [pts[i][1] for i in front], color="tab:gray", lw=1,
            zorder=2, label="Pareto front")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the run [s] (fresh + dried to X/X0 = 0.3)")
    ax.set_ylabel(ylabel)
    wp = {r["wall_particles"] for r in rs if r["setting"] == "baseline"}
    ax.set_title(f"{case} (apple, osmotic), baseline {'/'.join(sorted(wp))} wall particles")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="upper right", fontsize=8)


if __name__ == "__main__":
    main()
