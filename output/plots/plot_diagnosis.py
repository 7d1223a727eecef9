"""Diagnosis plots: the z map by pad and phase bin, and the phase-averaged traces of every pad,
recorded, simulated before and after the fitted mechanism.

usage: plot_diagnosis.py SUMMARY.json OUT.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from figure_file import save_figure


def main(summary_path, png):
    with open(summary_path) as f:
        s = json.load(f)
    traces = s["traces"]
    fitted = " + ".join([s["mechanism"]] + [b["mechanism"] for b in s.get("besides", [])
                                            if b["fitted"]])
    bins = s["phase_bins"]
    z = np.array(s["z"][: len(traces) * bins]).reshape(len(traces), bins)
    fig, axes = plt.subplots(1 + len(traces), 1, figsize=(7, 2.2 * (1 + len(traces))))
    im = axes[0].imshow(z, aspect="auto", cmap="RdBu_r", vmin=-5, vmax=5,
                        extent=(0, 1, len(traces), 0))
    axes[0].set_yticks(np.arange(len(traces)) + 0.5, [t["pad"] for t in traces])
    axes[0].set_xlabel("phase [cycles]")
    axes[0].set_title(s["sentence"][:110] + ("..." if len(s["sentence"]) > 110 else ""),
                      fontsize=7)
    fig.colorbar(im, ax=axes[0], label="z")
    for ax, t in zip(axes[1:], traces):
        ax.plot(t["phase"], t["recording_Pa"], "k.-", label="recording")
        ax.plot(t["phase"], t["before_Pa"], "C0--", label="simulation")
        ax.plot(t["phase"], t["after_Pa"], "C3-", label=f"with {fitted}")
        ax.set_ylabel(f"{t['pad']} [Pa]")
        ax.set_xlabel("phase [cycles]")
    axes[1].legend(fontsize=7)
    save_figure(fig, png)


if __name__ == "__main__":
    main(*sys.argv[1:3])
