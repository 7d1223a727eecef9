"""Angle of repose of each calibration trial against the adjusted parameter.

usage: plot_calibration.py SUMMARY.json OUT.png
"""
import json
import sys

import matplotlib.pyplot as plt

from figure_file import save_figure


def main(summary_path, png_path):
    with open(summary_path) as f:
        s = json.load(f)
    values = [t["value"] for t in s["trials"]]
    angles = [t["angle_deg"] for t in s["trials"]]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.axhspan(s["target_min_deg"], s["target_max_deg"], color="C2", alpha=0.2,
               label="target (Table 2)")
    ax.plot(values, angles, "o-", color="C0", label="trials, in order")
    for k, (v, a) in enumerate(zip(values, angles)):
        ax.annotate(str(k + 1), (v, a), textcoords="offset points", xytext=(4, 4))
    ax.plot([s["value"]], [s["angle_of_repose_deg"]], "*", ms=14, color="C3",
            label=f"chosen: {s['value']:.3g} -> {s['angle_of_repose_deg']:.1f}°")
    ax.set_xlabel(s["parameter"] + " [-]")
    ax.set_ylabel("angle of repose [deg]")
    ax.set_title(f"Lifted-cylinder calibration: {s['material']}")
    ax.grid(alpha=0.3)
    ax.legend()
    save_figure(fig, png_path)


if __name__ == "__main__":
    main(*sys.argv[1:3])
