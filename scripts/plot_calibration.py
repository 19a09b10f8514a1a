#!/usr/bin/env python3
"""Table and figure of scripts/calibrate_transport.sh: OUT/{middle,low,high,held}/fit.csv and
calibration.csv -> the printed table and OUT/figures/calibration_transport.png."""
import csv
import os
import sys

runs = [("middle", "D_eff 3.36e-10, L_p and h_m fitted"), ("low", "D_eff 2.27e-10, both fitted"),
        ("high", "D_eff 4.97e-10, both fitted"), ("held", "D_eff 3.36e-10, h_m held at 0.030")]


def read_fit(path):
    return {r["quantity"]: float(r["value"]) for r in csv.DictReader(open(path))}


def main(out):
    print(f"{'run':<7} {'L_p [m/(s Pa)]':>15} {'+-%':>5} {'h_m [m/s]':>10} {'+-%':>5} {'corr':>6} "
          f"{'RMSE':>7} {'max|r|':>7} {'Biot':>6}")
    for name, _ in runs:
        v = read_fit(os.path.join(out, name, "fit.csv"))
        hm_sd = f"{100 * v['mass_transfer_relative_sd']:5.1f}" if v["mass_transfer_relative_sd"] > 0 else " held"
        print(f"{name:<7} {v['permeability_m_per_s_pa']:15.3e} {100 * v['permeability_relative_sd']:5.1f} "
              f"{v['mass_transfer_m_per_s']:10.3e} {hm_sd} {v['correlation']:6.3f} {v['rmse']:7.4f} "
              f"{v['max_abs_residual']:7.4f} {v['biot']:6.1f}")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_calibration.py: matplotlib is missing for /usr/bin/python3 (Debian python3-matplotlib); "
              "no figure drawn", file=sys.stderr)
        return
    fig, (ax, ar) = plt.subplots(2, 1, figsize=(6.4, 6.4), sharex=False, gridspec_kw={"height_ratios": [2, 1]})
    for (name, label), colour in zip(runs, ("C0", "C1", "C2", "C3")):
        rows = list(csv.DictReader(open(os.path.join(out, name, "calibration.csv"))))
        t = [0.0] + [float(r["time_s"]) / 3600 for r in rows]  # MR = 1 at t = 0 for both
        if name != "held":  # the held run's target is the middle one's
            ax.plot(t, [1.0] + [float(r["mr_target"]) for r in rows], "o", color=colour, ms=3.5)
        ax.plot(t, [1.0] + [float(r["mr_model"]) for r in rows], "-", color=colour, label=label)
        t = t[1:]
        ar.plot(t, [float(r["residual"]) for r in rows], "o-", color=colour, ms=3)
    ax.set_ylabel("moisture ratio MR")
    ax.set_title("Apple slice 5 mm, 50 °C, RH 0.25: Fick target (dots), fitted cell column (lines)", fontsize=9)
    ax.legend(fontsize=8)
    ar.axhline(0, color="k", lw=0.5)
    ar.set_xlabel("time [h]")
    ar.set_ylabel("model - target")
    fig.tight_layout()
    os.makedirs(os.path.join(out, "figures"), exist_ok=True)
    path = os.path.join(out, "figures", "calibration_transport.png")
    fig.savefig(path + ".tmp.png", dpi=120)
    os.replace(path + ".tmp.png", path)
    print(f"figure: {path}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "calibration")
