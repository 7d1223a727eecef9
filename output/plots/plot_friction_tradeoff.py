"""Internal friction angle against angle of repose over the trials of two-target
`beltsim calibrate` runs: the trade-off between the two angles that spheres with
rolling resistance allow, with each material's target box (Table 2's angle of
repose, Table 1's internal friction angle with the run's tolerance).

usage: plot_friction_tradeoff.py SUMMARY.json [SUMMARY.json ...] OUT.png

One summary is what `beltsim calibrate` draws (tradeoff.png); several put
materials side by side (docs/validation.md).
"""
import json
import sys

import matplotlib.pyplot as plt
from matplotlib.patches import Rectangle

from figure_file import save_figure


def draw(ax, s, colour):
    trials = [t for t in s["trials"] if not t["failed"]]
    repose = [t["repose_angle_deg"] for t in trials]
    phi = [t["internal_friction_angle_deg"] for t in trials]
    tol = s["internal_friction_tolerance_deg"]
    ax.add_patch(Rectangle(
        (s["target_min_deg"], s["internal_friction_target_deg"] - tol),
        s["target_max_deg"] - s["target_min_deg"], 2 * tol,
        color=colour, alpha=0.2, label=f"{s['material']}: target"))
    ax.plot(repose, phi, "o", color=colour, label=f"{s['material']}: trials")
    for t, r, p in zip(trials, repose, phi):
        ax.annotate(f"{t['particle_friction']:.2g}/{t['rolling_friction']:.2g}", (r, p),
                    textcoords="offset points", xytext=(4, 3), fontsize=7, color=colour)
    ax.plot([s["repose_angle_deg"]], [s["internal_friction_angle_deg"]], "*", ms=14,
            color=colour, markeredgecolor="k",
            label=f"{s['material']}: chosen ({'converged' if s['converged'] else 'NOT converged'})")


def main(summary_paths, png_path):
    fig, ax = plt.subplots(figsize=(7, 5))
    for k, path in enumerate(summary_paths):
        with open(path) as f:
            draw(ax, json.load(f), f"C{k}")
    ax.autoscale_view()
    ax.set_xlabel("angle of repose, lifted cylinder [deg]")
    ax.set_ylabel("internal friction angle, shear cell [deg]")
    ax.set_title("Two-target calibration (labels: particle / rolling friction)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, png_path)


if __name__ == "__main__":
    main(sys.argv[1:-1], sys.argv[-1])
