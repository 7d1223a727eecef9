"""Writes a matplotlib figure atomically: to a hidden temporary beside the
target, then renamed, so an interrupted run never leaves a half-written PNG."""
import os

import matplotlib.pyplot as plt


def save_figure(fig, path, dpi=120):
    tmp = os.path.join(os.path.dirname(path) or ".", "." + os.path.basename(path) + ".tmp.png")
    fig.tight_layout()
    fig.savefig(tmp, dpi=dpi)
    os.replace(tmp, path)
    plt.close(fig)
