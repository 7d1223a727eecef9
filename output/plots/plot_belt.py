"""Centre-line sag and trough opening (wing rotation) along one idler span.

usage: plot_belt.py BELT_PROFILES.h5 OUT.png
"""
import sys

import h5py
import matplotlib.pyplot as plt

from figure_file import save_figure


def main(h5_path, png_path):
    with h5py.File(h5_path, "r") as f:
        x = f["profiles/x"][:]
        sag = f["profiles/centre_sag"][:]
        rotation = f["profiles/wing_rotation"][:]
    fig, (ax_sag, ax_rot) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    ax_sag.plot(x, 1e3 * sag)
    ax_sag.set_ylabel("centre-line sag [mm]")
    ax_sag.invert_yaxis()  # sag downwards, as the belt hangs
    ax_rot.plot(x, rotation, color="C1")
    ax_rot.set_ylabel("wing rotation (opening) [deg]")
    ax_rot.set_xlabel("x from idler [m]")
    for ax in (ax_sag, ax_rot):
        ax.grid(True, alpha=0.3)
    fig.suptitle("FE belt span between idlers")
    save_figure(fig, png_path)


if __name__ == "__main__":
    main(*sys.argv[1:3])
