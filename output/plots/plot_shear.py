"""Shear and normal stress against plate travel for each test of `beltsim shear`, and the
Mohr-Coulomb line through the tests' steady shear stresses.

usage: plot_shear.py SUMMARY.json OUT.png
"""
import json
import math
import sys

import matplotlib.pyplot as plt

from figure_file import save_figure


def main(summary_path, png_path):
    with open(summary_path) as f:
        s = json.load(f)
    fig, (trace_ax, line_ax) = plt.subplots(1, 2, figsize=(11, 4.2))
    for k, t in enumerate(s["tests"]):
        d = [1e3 * p[0] for p in t["trace_displacement_shear_normal"]]
        ratio = [p[1] / p[2] if p[2] > 0 else float("nan")
                 for p in t["trace_displacement_shear_normal"]]
        trace_ax.plot(d, ratio, color=f"C{k}", lw=0.8,
                      label=f"{t['normal_stress_target_Pa']:.0f} Pa: "
                            f"{t['friction_coefficient']:.3f}")
    trace_ax.axhline(s["friction_coefficient"], color="k", ls="--", lw=1,
                     label=f"fit: tan φ = {s['friction_coefficient']:.3f}")
    trace_ax.set_xlabel("top plate travel [mm] (second half averaged)")
    trace_ax.set_ylabel("shear / normal stress [-]")
    trace_ax.grid(alpha=0.3)
    trace_ax.legend(fontsize=8)
    sigma = [t["normal_stress_Pa"] for t in s["tests"]]
    tau = [t["shear_stress_Pa"] for t in s["tests"]]
    line_ax.plot(sigma, tau, "o", color="C0", label="steady shear stress")
    top = 1.1 * max(sigma)
    line_ax.plot([0, top], [0, s["friction_coefficient"] * top], "k--",
                 label=f"φ = {s['internal_friction_angle_deg']:.1f}° (DEM)")
    table = math.tan(math.radians(s["material_file_internal_friction_angle_deg"]))
    line_ax.plot([0, top], [0, table * top], color="C3", lw=1,
                 label=f"φ = {s['material_file_internal_friction_angle_deg']:.1f}° (material file)")
    line_ax.set_xlabel("normal stress [Pa]")
    line_ax.set_ylabel("shear stress [Pa]")
    line_ax.set_xlim(0, top)
    line_ax.set_ylim(bottom=0)
    line_ax.grid(alpha=0.3)
    line_ax.legend(fontsize=8)
    fig.suptitle(f"Periodic shear cell: {s['material']}")
    save_figure(fig, png_path)


if __name__ == "__main__":
    main(*sys.argv[1:3])
