"""Plots of the drop-jet case, like the paper's Figures 1 and 2."""
import os

import matplotlib.pyplot as plt
import numpy as np

FLUID, WALL, DUMMY, BLOCK, INFLOW = 0, 1, 2, 3, 4


def _solids(ax, frame):
    pos, kind = frame["position"][:], frame["kind"][:]
    m = (kind == WALL) | (kind == DUMMY)
    ax.scatter(pos[m, 0], pos[m, 1], s=0.5, c="0.55", marker="s")


def plot(out, s, h5, measured=None):
    names = sorted(h5["frames"].keys())
    last = h5["frames"][names[-1]]
    t0, t1 = s["averaging_window"]
    prof = np.array(s["surface_profile"])
    # Figure 1: the mean surface profile (and a measured one, if given).
    fig, ax = plt.subplots(figsize=(10, 3.6))
    _solids(ax, last)
    ax.plot(prof[:, 0], prof[:, 1], "b-", lw=1.5, label=f"E-MPS mean surface, t = {t0:.1f}-{t1:.1f} s")
    measured = measured or os.environ.get("EMPS_MEASURED_PROFILE")
    if measured and os.path.exists(measured):
        m = np.loadtxt(measured, delimiter=",", comments="#", ndmin=2)
        ax.plot(m[:, 0], m[:, 1], "y-", lw=2, label=f"measured ({os.path.basename(measured)})")
    ax.axhline(0.1127, color="k", ls=":", lw=0.8, label="paper's tailwater 11.27 cm")
    ax.set_xlim(prof[0, 0], prof[-1, 0])
    ax.set_ylim(-0.02, 0.25)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title(f"Surface profile (tailwater {100 * s['tailwater_depth']:.2f} cm at x = {s['tailwater_station']} m)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "surface_profile.png"), dpi=130)
    plt.close(fig)
    # Figure 2: mean velocity vectors with the eddy centres.
    if "mean_flow" in h5:
        x0, z0, cell = h5["mean_flow/origin_cell"][:]
        u, w = h5["mean_flow/u"][:], h5["mean_flow/w"][:]
        nz, nx = u.shape
        X, Z = np.meshgrid(x0 + (np.arange(nx) + 0.5) * cell, z0 + (np.arange(nz) + 0.5) * cell)
        keep = (X > -0.15) & (X < 0.85) & ~np.isnan(u)
        fig, ax = plt.subplots(figsize=(10, 3.6))
        _solids(ax, last)
        sp = np.hypot(u, w)
        q = ax.quiver(X[keep], Z[keep], u[keep], w[keep], sp[keep], cmap="viridis", scale=15, width=0.0015)
        plt.colorbar(q, ax=ax, label="speed (m/s)")
        for e in s["vortices"]:
            ax.plot(e["x"], e["z"], "o", mfc="none", mec="y", ms=14, mew=2)
            ax.annotate(f"Γ={e['circulation']:+.3f}", (e["x"], e["z"]), xytext=(8, 8), textcoords="offset points", fontsize=7)
        for x, z in ((0.25, 0.10), (0.05, 0.05)):
            ax.plot(x, z, "r+", ms=12, mew=2)
        ax.set_xlim(-0.15, 0.85)
        ax.set_ylim(-0.02, 0.22)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_title("Mean velocity; yellow: eddy centres found, red +: the paper's (25, 10) and (5, 5) cm")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "velocity_vectors.png"), dpi=130)
        plt.close(fig)
    # Discharge time series.
    ser = s.get("series", {})
    if "discharge_in" in ser:
        fig, ax = plt.subplots(figsize=(7, 3.5))
        for key, style in (("discharge_in", "b-"), ("discharge_out", "r-")):
            a = np.array(ser[key])
            ax.plot(a[:, 0], a[:, 1], style, lw=1, label=key.replace("_", " "))
        ax.axhline(s["discharge_in_target"], color="k", ls=":", label="q set at the inflow")
        ax.axvspan(t0, t1, color="0.9", label="averaging window")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("q (m²/s)")
        ax.set_ylim(0, 3 * s["discharge_in_target"])
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "discharge.png"), dpi=130)
        plt.close(fig)
