#!/usr/bin/python3
"""Two drop-jet runs side by side (e.g. the 3D channel against the 2D solver).

Usage: compare_drop_jet.py RUN_A RUN_B [--labels A B] [--out PNG]

Draws the mean surfaces, both mean velocity fields with their eddy centres
(and the paper's marks), and the mean streamwise velocity u(z) at four
stations. A 3D run's mean-flow grid is averaged across the width; its
centre plane is added from the frames in the averaging window (a slab one
spacing thick, frames.side_view), so the two readings can be held side by side.
Uses Debian's /usr/bin/python3 with python3-h5py and python3-matplotlib.
"""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from frames import side_view  # noqa: E402
from plot_drop_jet import FLUID, PAPER_EDDIES, PAPER_TAILWATER  # noqa: E402

STATIONS = (0.1, 0.2, 0.3, 0.5)  # m, where u(z) is drawn


def read(run):
    with open(os.path.join(run, "summary.json")) as f:
        s = json.load(f)
    with h5py.File(os.path.join(run, "run.h5"), "r", locking=False) as h5:
        x0, z0, cell = h5["mean_flow/origin_cell"][:]
        grid = dict(x0=x0, z0=z0, cell=cell, u=h5["mean_flow/u"][:], w=h5["mean_flow/w"][:])
        centre = centre_plane(h5, s["averaging_window"], grid) if h5.attrs.get("dimension", [2])[0] == 3 else None
    return s, grid, centre


def centre_plane(h5, window, grid):
    """The mean streamwise velocity of the centre plane's slab on the run's
    grid, over the frames inside the averaging window (NaN where fewer than
    half the frames had water in a cell)."""
    nz, nx = grid["u"].shape
    su, n, frames = np.zeros((nz, nx)), np.zeros((nz, nx)), 0
    for name in sorted(h5["frames"].keys()):
        fr = h5["frames"][name]
        if not window[0] - 1e-9 <= fr.attrs["time"][0] <= window[1] + 1e-9:
            continue
        (xz, seen), kind = side_view(fr), fr["kind"][:]
        m = seen & (kind == FLUID)
        i = np.floor((xz[m, 0] - grid["x0"]) / grid["cell"]).astype(int)
        k = np.floor((xz[m, 1] - grid["z0"]) / grid["cell"]).astype(int)
        ok = (i >= 0) & (i < nx) & (k >= 0) & (k < nz)
        np.add.at(su, (k[ok], i[ok]), fr["velocity"][:][m][ok, 0])
        np.add.at(n, (k[ok], i[ok]), 1)
        frames += 1
    # A slab one spacing thick holds about (cell / d)^2 particles per wet cell and frame.
    d = float(h5.attrs["particles.spacing"][0])
    wet = n >= 0.5 * frames * (grid["cell"] / d) ** 2 if frames else np.zeros((nz, nx), dtype=bool)
    return np.where(wet, su / np.maximum(n, 1), np.nan)


def centres(g):
    nz, nx = g["u"].shape
    return g["x0"] + (np.arange(nx) + 0.5) * g["cell"], g["z0"] + (np.arange(nz) + 0.5) * g["cell"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs=2)
    ap.add_argument("--labels", nargs=2)
    ap.add_argument("--out", default="drop_jet_comparison.png")
    args = ap.parse_args()
    labels = args.labels or [os.path.basename(os.path.normpath(r)) for r in args.runs]
    data = [read(r) for r in args.runs]
    fig = plt.figure(figsize=(12, 11))
    gs = fig.add_gridspec(4, len(STATIONS))
    ax = fig.add_subplot(gs[0, :])
    for (s, _, _), label, style in zip(data, labels, ("b-", "r-")):
        prof = np.array(s["surface_profile"])
        t0, t1 = s["averaging_window"]
        ax.plot(prof[:, 0], prof[:, 1], style, lw=1.2,
                label=f"{label}: mean surface {t0:.0f}-{t1:.0f} s, tailwater {100 * s['tailwater_depth']:.2f} cm")
    ax.axhline(PAPER_TAILWATER, color="k", ls=":", lw=0.8, label="paper's tailwater 11.27 cm")
    ax.set_xlim(-0.15, 1.1)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.legend(fontsize=8, loc="lower right")
    for row, ((s, g, _), label) in enumerate(zip(data, labels), start=1):
        ax = fig.add_subplot(gs[row, :])
        xs, zs = centres(g)
        X, Z = np.meshgrid(xs, zs)
        u, w = g["u"], g["w"]
        keep = ~np.isnan(u) & (X > -0.15) & (X < 0.85)
        q = ax.quiver(X[keep], Z[keep], u[keep], w[keep], np.hypot(u, w)[keep], cmap="viridis", scale=15, width=0.0015,
                      clim=(0, 1.3))
        for key in ("roller", "corner_eddy"):
            if s.get(f"{key}_x") is not None:
                ax.plot(s[f"{key}_x"], s[f"{key}_z"], "yo", mfc="none", ms=14, mew=2)
        for x, z in PAPER_EDDIES:
            ax.plot(x, z, "r+", ms=12, mew=2)
        ax.set_xlim(-0.15, 0.85)
        ax.set_aspect("equal")
        ax.set_ylabel("z (m)")
        ax.set_title(f"{label}: mean velocity (yellow: eddy centroids; red +: the paper's)", fontsize=9)
        plt.colorbar(q, ax=ax, label="speed (m/s)", shrink=0.8)
    for j, xst in enumerate(STATIONS):
        ax = fig.add_subplot(gs[3, j])
        for (s, g, centre), label, colour in zip(data, labels, ("b", "r")):
            xs, zs = centres(g)
            i = int(np.argmin(np.abs(xs - xst)))
            ax.plot(g["u"][:, i], zs, colour + "-", lw=1.2, label=label + (", across the width" if centre is not None else ""))
            if centre is not None:
                ax.plot(centre[:, i], zs, colour + "--", lw=1, label=label + ", centre plane (frames)")
        ax.axvline(0, color="0.6", lw=0.6)
        ax.set_xlabel("mean u (m/s)")
        ax.set_title(f"x = {xst} m", fontsize=9)
        if j == 0:
            ax.set_ylabel("z (m)")
            ax.legend(fontsize=6, loc="upper left")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(args.out)
    (_, ga, ca), (_, gb, _) = data
    if ga["u"].shape == gb["u"].shape:  # the same grid: the fields' difference in one number
        xs, _ = centres(ga)
        inside = (xs > -0.15) & (xs < 0.85)
        for name, a, b in (("mean-flow grids", ga["u"], gb["u"]), ("A's centre plane against B", ca, gb["u"])):
            if a is None:
                continue
            both = ~np.isnan(a[:, inside]) & ~np.isnan(b[:, inside])
            diff = (a[:, inside] - b[:, inside])[both]
            print(f"u, {name}: rms difference {np.sqrt(np.mean(diff ** 2)):.3f} m/s over {both.sum()} cells "
                  f"(rms of B's u there {np.sqrt(np.mean(b[:, inside][both] ** 2)):.3f} m/s)")


if __name__ == "__main__":
    main()
