"""Rig run plots: pad traces like the paper's Figs 7-9 and load profiles like Figs 10-12, with
the Krause-Hettler active and passive pressures drawn on them.

usage: plot_rig.py RIG.h5 SUMMARY.json OUTDIR
"""
import json
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from figure_file import save_figure


def kh_lines(ax, s, vertical=False):
    # Black: at the paper's bulk density (Table 3); grey: at the density the DEM fill reached.
    for key, label, style in (("kh_active_pressure", "Krause–Hettler active", "--"),
                              ("kh_passive_pressure", "Krause–Hettler passive", ":")):
        ax.axhline(s[key + "_Pa"], color="k", ls=style, lw=1,
                   label=f"{label} {s[key + '_Pa']:.0f} Pa")
        if key + "_dem_density_Pa" in s:
            v = s[key + "_dem_density_Pa"]
            ax.axhline(v, color="0.5", ls=style, lw=1,
                       label=f"{label}, DEM bulk density {v:.0f} Pa")


def pad_traces(f, s, out):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7))
    for name, colour in (("bottom", "C0"), ("top", "C1")):
        g = f["pads/" + name]
        top.plot(g["time"][:], g["pressure"][:], color=colour, lw=0.8, label=f"{name} pad")
        ph = g["phase"][:]
        bottom.plot(ph, g["phase_mean"][:], color=colour, label=f"{name} pad, cycle mean")
        bottom.fill_between(ph, g["phase_min"][:], g["phase_max"][:], color=colour, alpha=0.25,
                            label=f"{name} pad, min–max over cycles")
    top.set_xlabel("time [s]")
    top.set_ylabel("pad pressure [Pa]")
    top.set_title(f"Pad pressures (both sides' mean): {s['material']}, {s['particles']} particles")
    ax2 = bottom.twinx()
    ax2.plot(f["motion/phase"][:], f["motion/side_angle"][:], color="0.5", lw=1)
    ax2.set_ylabel("side angle [deg] (grey)")
    for ax in (top, bottom):
        kh_lines(ax, s)
        ax.grid(alpha=0.3)
    bottom.set_xlabel("cycle phase (0.25 closed = steepest, 0.75 open = flattest)")
    bottom.set_ylabel("pad pressure [Pa]")
    top.legend(fontsize=7)
    bottom.legend(fontsize=7, loc="upper right")
    save_figure(fig, os.path.join(out, "pad_traces.png"))


def profiles(f, s, out):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    x = f["profile/distance"][:]
    for state, colour in (("open", "C0"), ("closed", "C3")):
        ax.plot(x, f["profile/" + state][:], "o-", color=colour, label=f"{state} (both sides)")
        for side in ("left", "right"):
            ax.plot(x, f[f"profile/{side}_{state}"][:], color=colour, lw=0.6, alpha=0.5)
    kh_lines(ax, s)
    ax.axvline(0.13, color="0.6", lw=0.8)
    ax.set_xlabel("distance from the idler junction along the side [m]")
    ax.set_ylabel("normal pressure [Pa]")
    ax.set_title(f"Average load profile on the inclined side: {s['material']}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, os.path.join(out, "load_profiles.png"))


def main(h5_path, summary_path, out):
    with open(summary_path) as fh:
        s = json.load(fh)
    with h5py.File(h5_path, "r") as f:
        pad_traces(f, s, out)
        profiles(f, s, out)


if __name__ == "__main__":
    main(*sys.argv[1:4])
