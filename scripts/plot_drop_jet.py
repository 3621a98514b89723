"""Plots of the drop-jet case, like the paper's Figures 1 and 2."""
import os

import matplotlib.pyplot as plt
import numpy as np

from frames import side_view

FLUID, WALL, DUMMY, BLOCK, INFLOW = 0, 1, 2, 3, 4
# The paper's scene: its tailwater and eddy marks are drawn only for it.
PAPER = {"channel.step_height": 0.10, "inflow.depth": 0.05, "inflow.velocity": 0.8}
PAPER_TAILWATER = 0.1127                       # m
PAPER_EDDIES = ((0.25, 0.10), (0.05, 0.05))    # m: the surface roller and the corner eddy


def is_paper_scene(h5):
    return all(k in h5.attrs and abs(float(h5.attrs[k][0]) - v) < 1e-9 for k, v in PAPER.items())


def limits(frame, prof):
    """The view: the water's x range over the profile, z from below the
    lowest solid near the water (a scour hole shows) to above the surface."""
    pos, kind = side_view(frame)[0], frame["kind"][:]
    water = pos[kind == FLUID]
    z_lo = min(pos[(kind == WALL) | (kind == DUMMY), 1].min(), water[:, 1].min()) if len(water) else -0.02
    z_hi = max(np.nanmax(prof[:, 1]), water[:, 1].max() if len(water) else 0.0)
    return (prof[0, 0], prof[-1, 0]), (max(z_lo, -0.05), z_hi + 0.05)


def _solids(ax, frame):
    """Walls in grey, blocks (where they were at the last frame) in brown; in
    3D those in the centre plane's slab (side_view)."""
    (pos, seen), kind = side_view(frame), frame["kind"][:]
    for m, colour in (((kind == WALL) | (kind == DUMMY), "0.55"), (kind == BLOCK, "tab:brown")):
        m = m & seen
        if m.any():
            ax.scatter(pos[m, 0], pos[m, 1], s=0.5, c=colour, marker="s")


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
    paper = is_paper_scene(h5)
    if paper:
        ax.axhline(PAPER_TAILWATER, color="k", ls=":", lw=0.8, label="paper's tailwater 11.27 cm")
    (x0, x1), (z0, z1) = limits(last, prof)
    ax.set_xlim(x0, x1)
    ax.set_ylim(z0, z1)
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
        # The paper's Fig. 2 shows x = -0.15...0.85 m; another scene, all its water.
        wet = ~np.isnan(u)
        xr = (-0.15, 0.85) if paper else (X[wet].min() - cell, X[wet].max() + cell)
        keep = wet & (X > xr[0]) & (X < xr[1])
        fig, ax = plt.subplots(figsize=(10, 3.6))
        _solids(ax, last)
        sp = np.hypot(u, w)
        q = ax.quiver(X[keep], Z[keep], u[keep], w[keep], sp[keep], cmap="viridis", scale=15, width=0.0015)
        plt.colorbar(q, ax=ax, label="speed (m/s)", shrink=0.7)
        for e in s["vortices"]:
            ax.plot(e["x"], e["z"], "o", mfc="none", mec="y", ms=14, mew=2)
            ax.annotate(f"Γ={e['circulation']:+.3f}", (e["x"], e["z"]), xytext=(8, 8), textcoords="offset points", fontsize=7)
        title = "Mean velocity; yellow: eddy centres found"
        if paper:
            for x, z in PAPER_EDDIES:
                ax.plot(x, z, "r+", ms=12, mew=2)
            title += ", red +: the paper's (25, 10) and (5, 5) cm"
        ax.set_xlim(*xr)
        ax.set_ylim(z0, z1)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)")
        ax.set_title(title)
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
