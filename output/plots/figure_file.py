"""Writes a matplotlib figure atomically: to a hidden temporary beside the
target, then renamed, so an interrupted run never leaves a half-written PNG.
A run that stopped before it measured anything to draw says so with exit code 3
(NOTHING_TO_PLOT), which beltsim reports as a skipped plot, not a failure."""
import os
import sys

import matplotlib.pyplot as plt


def save_figure(fig, path, dpi=120):
    tmp = os.path.join(os.path.dirname(path) or ".", "." + os.path.basename(path) + ".tmp.png")
    fig.tight_layout()
    fig.savefig(tmp, dpi=dpi)
    os.replace(tmp, path)
    plt.close(fig)


NOTHING_TO_PLOT = 3


def nothing_to_plot(reason):
    print(reason, file=sys.stderr)
    sys.exit(NOTHING_TO_PLOT)
