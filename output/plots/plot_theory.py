"""Trial-wedge thrust against slip angle, with the critical wedges marked.

usage: plot_theory.py THEORY.h5 SUMMARY.json OUT.png
"""
import json
import sys

import h5py
import matplotlib.pyplot as plt

from figure_file import save_figure


def main(h5_path, summary_path, png_path):
    with h5py.File(h5_path, "r") as f:
        theta = f["trial_wedge/slip_angle"][:]
        active = f["trial_wedge/active_thrust"][:]
        passive = f["trial_wedge/passive_thrust"][:]
    with open(summary_path) as f:
        s = json.load(f)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(theta, active, label="active trial wedges")
    ax.plot(theta, passive, label="passive trial wedges")
    ax.plot([s["theta_a_deg"]], [s["active_force_N_per_m"]], "o", color="C0",
            label=f"active: θa = {s['theta_a_deg']:.1f}°, {s['active_force_N_per_m']:.1f} N/m")
    ax.plot([s["theta_p_deg"]], [s["passive_force_N_per_m"]], "s", color="C1",
            label=f"passive: θp = {s['theta_p_deg']:.1f}°, {s['passive_force_N_per_m']:.1f} N/m")
    ax.set_ylim(0, 3 * s["passive_force_N_per_m"])
    ax.set_xlabel("slip plane angle θ [deg]")
    ax.set_ylabel("thrust on the wing [N/m]")
    ax.set_title(f"Krause–Hettler wedge: {s['material']}")
    ax.grid(alpha=0.3)
    ax.legend()
    save_figure(fig, png_path)


if __name__ == "__main__":
    main(*sys.argv[1:4])
