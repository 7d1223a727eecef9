"""Bulk-solid flexure resistance per metre against belt tension, idler spacing and belt speed
(scripts/span_sweep.sh), with its standard error, beside DIN 22101's main resistance.

usage: plot_span_sweep.py SWEEP_DIR
"""
import glob
import json
import os
import sys
from collections import Counter

import matplotlib.pyplot as plt

from figure_file import save_figure


def main(sweep_dir):
    groups = {"tension_N": ("belt tension [kN]", 1e-3),
              "idler_spacing_m": ("idler spacing [m]", 1.0),
              "belt_speed_m_s": ("belt speed [m/s]", 1.0)}
    runs = []
    for path in glob.glob(os.path.join(sweep_dir, "*.json")):
        with open(path) as f:
            text = f.read().strip()
        if text:  # a run still going (or stopped) has written no summary yet
            runs.append(json.loads(text))
    # The base case is the value most runs share; each panel varies one quantity about it.
    base = {k: Counter(r[k] for r in runs).most_common(1)[0][0] for k in groups} if runs else {}
    fig, axes = plt.subplots(1, 3, figsize=(12, 4), sharey=True)
    for ax, (key, (label, scale)) in zip(axes, groups.items()):
        rows = []
        for s in runs:
            if any(s[k] != base[k] for k in groups if k != key):
                continue
            # The summary's resistances are per idler span.
            per_m = 1.0 / s["idler_spacing_m"]
            rows.append((s[key] * scale, s["flexure_resistance_N"] * per_m,
                         s["flexure_resistance_standard_error_N"] * per_m,
                         s["din22101_main_resistance_N"] / s["idler_spacing_m"]))
        rows.sort()
        if not rows:
            continue
        x, r, e, din = zip(*rows)
        ax.errorbar(x, r, yerr=e, fmt="o-", capsize=3, label="bulk flexure (energy)")
        ax.plot(x, [0.1 * d for d in din], "k--", label="10 % of DIN 22101 F_H")
        ax.set_xlabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("resistance per metre [N/m]")
    axes[0].legend(fontsize=8)
    save_figure(fig, os.path.join(sweep_dir, "flexure_resistance.png"))


if __name__ == "__main__":
    main(sys.argv[1])
