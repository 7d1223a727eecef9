"""Coupled idler span: wing pressure and K along the span with active/passive shading, belt sag
and trough opening, and the coupling iterations' convergence.

usage: plot_span.py SPAN.h5 OUTDIR
"""
import os
import sys

import h5py
import matplotlib.pyplot as plt
import numpy as np

from figure_file import nothing_to_plot, save_figure


def shade_states(ax, x, k, k_rigid, width):
    for xb, kb in zip(x, k):
        ax.axvspan(xb - width / 2, xb + width / 2, color="C3" if kb > k_rigid else "C0",
                   alpha=0.12, lw=0)


def main(h5_path, out_dir):
    with h5py.File(h5_path, "r") as f:
        if any(key not in f or len(f[key]) == 0 for key in ("profiles/x", "history/iteration")):
            nothing_to_plot("plot_span.py: no profile yet (the run stopped before its first window)")
        x = f["profiles/x"][:]
        p = {s: f[f"profiles/{s}_wing_pressure"][:] for s in ("left", "right")}
        k = {s: f[f"profiles/{s}_lateral_ratio"][:] for s in ("left", "right")}
        k0 = {s: f[f"profiles/{s}_rigid_lateral_ratio"][0] for s in ("left", "right")}
        bx, sag, rot = f["belt/x"][:], f["belt/centre_sag"][:], f["belt/wing_rotation"][:]
        it = f["history/iteration"][:]
        du, dl = f["history/displacement_change"][:], f["history/load_change"][:]
        nu, nl = f["history/displacement_noise"][:], f["history/load_noise"][:]
    a = x[-1] + x[0]
    width = x[1] - x[0] if len(x) > 1 else a
    k_mean = 0.5 * (k["left"] + k["right"])
    k_rigid = 0.5 * (k0["left"] + k0["right"])

    fig, (ax_p, ax_k) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    for ax in (ax_p, ax_k):
        shade_states(ax, x / a, k_mean, k_rigid, width / a)
    for s in ("left", "right"):
        ax_p.plot(x / a, p[s], "o-", ms=3, label=f"{s} wing")
        ax_k.plot(x / a, k[s], "o-", ms=3, label=f"{s} wing")
    ax_k.axhline(k_rigid, color="k", ls="--", lw=1, label="rigid control")
    ax_p.set_ylabel("wing pressure [Pa]")
    ax_k.set_ylabel("K = sigma_yy / sigma_zz [-]")
    ax_k.set_xlabel("x / a from the idler (blue: active, red: passive)")
    for ax in (ax_p, ax_k):
        ax.legend(fontsize=8)
        ax.grid(True, alpha=0.3)
    save_figure(fig, os.path.join(out_dir, "span_states.png"))

    fig, (ax_s, ax_r) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    ax_s.plot(bx / a, 1e3 * sag)
    ax_s.invert_yaxis()
    ax_s.set_ylabel("centre-line sag [mm]")
    ax_r.plot(bx / a, rot, color="C1")
    ax_r.set_ylabel("trough opening [deg]")
    ax_r.set_xlabel("x / a")
    for ax in (ax_s, ax_r):
        ax.grid(True, alpha=0.3)
    save_figure(fig, os.path.join(out_dir, "span_belt.png"))

    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogy(it, np.maximum(du, 1e-6), "o-", label="displacement change")
    ax.semilogy(it, np.maximum(dl, 1e-6), "s-", label="load change")
    ax.semilogy(it, np.maximum(nu, 1e-6), "o:", color="C0", alpha=0.5, label="displacement noise")
    ax.semilogy(it, np.maximum(nl, 1e-6), "s:", color="C1", alpha=0.5, label="load noise")
    ax.set_xlabel("iteration")
    ax.set_ylabel("relative change [-]")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    save_figure(fig, os.path.join(out_dir, "span_convergence.png"))


if __name__ == "__main__":
    main(*sys.argv[1:3])
