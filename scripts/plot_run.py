#!/usr/bin/python3
"""Plots of a finished run, drawn from its summary.json and run.h5.

Usage: plot_run.py OUTDIR   (writes PNG files into OUTDIR)
Uses Debian's /usr/bin/python3 with python3-h5py and python3-matplotlib.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from frames import side_view  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "data")  # reference data shipped with the repository
FLUID, WALL, DUMMY, BLOCK, INFLOW = 0, 1, 2, 3, 4


def read_csv(path):
    """A CSV with '#' comment lines and a header row: returns {column: array}."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return {name: np.array([float(r[name]) for r in rows]) for name in rows[0]}


def last_frames(h5, fraction):
    """The frames of the last `fraction` of the run."""
    names = sorted(h5["frames"].keys())
    return [h5["frames"][n] for n in names[int(len(names) * (1 - fraction)):]]


SOLIDS = ((WALL, "0.45", "wall"), (DUMMY, "0.8", "dummy"), (BLOCK, "tab:brown", "block"), (INFLOW, "tab:cyan", "inflow buffer"))


def draw_frame(ax, frame, values, lo, hi, size=1):
    """One frame: walls, blocks and the inflow buffer in colours of their own,
    the water coloured by `values` (one per particle) from lo to hi; in 3D
    the centre plane's slab (side_view)."""
    (pos, seen), kind = side_view(frame), frame["kind"][:]
    for k, colour, name in SOLIDS:
        m = (kind == k) & seen
        if m.any():
            ax.scatter(pos[m, 0], pos[m, 1], s=size, c=colour, label=name)
    water = (kind == FLUID) & seen
    return ax.scatter(pos[water, 0], pos[water, 1], s=size, c=values[water], cmap="viridis", vmin=lo, vmax=max(hi, lo + 1e-9))


def snapshot(ax, frame, title):
    """Water coloured by pressure over the 1st to the 99th percentile: one
    spike of a weakly compressible impact would otherwise leave the field dark."""
    p, water = frame["pressure"][:], frame["kind"][:] == FLUID
    lo, hi = (np.percentile(p[water], [1, 99]) if water.any() else (0.0, 1.0))
    sc = draw_frame(ax, frame, p, lo, hi)
    plt.colorbar(sc, ax=ax, label="pressure (Pa), 1st-99th percentile", extend="both", shrink=0.6)
    ax.legend(fontsize=7, markerscale=6, loc="upper right")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_title(title)


def hydrostatic(out, s, h5):
    depth, rho_g = s["water_depth"], s["bottom_pressure_expected"] / s["water_depth"]
    frames = last_frames(h5, 0.5)
    zs, ps = [], []
    for fr in frames:
        pos, kind, p = side_view(fr)[0], fr["kind"][:], fr["pressure"][:]
        x0, x1 = pos[kind == WALL, 0].min(), pos[kind == WALL, 0].max()
        m = (kind == FLUID) & (np.abs(pos[:, 0] - 0.5 * (x0 + x1)) < 0.25 * (x1 - x0))
        zs.append(pos[m, 1])
        ps.append(p[m])
    z, p = np.concatenate(zs), np.concatenate(ps)
    fig, ax = plt.subplots(figsize=(5, 6))
    ax.plot(p, z, ".", ms=2, alpha=0.3, label="fluid particles, middle half, last half of run")
    zz = np.linspace(0, depth, 50)
    ax.plot(rho_g * (depth - zz), zz, "k-", label=r"$\rho g (H - z)$")
    ax.plot([s["bottom_pressure"]], [0], "rs", label="bottom pressure (time-averaged, walls)")
    if s.get("pressure_profile"):
        prof = np.array(s["pressure_profile"])
        ax.plot(prof[:, 1], prof[:, 0], "r.-", ms=3, lw=0.8, label="pressure_profile (layers of d, time mean)")
    ax.set_xlabel("pressure (Pa)")
    ax.set_ylabel("z (m)")
    ax.legend(fontsize=8)
    ax.set_title("Still tank: pressure profile")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "pressure_profile.png"), dpi=120)


def dam_break(out, s, h5):
    a = s["column_width"]
    g = 9.81
    front = np.array(s["front"])
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(front[:, 0] * np.sqrt(2 * g / a), front[:, 1] / a, "b-", label="E-MPS")
    ref = os.path.join(DATA, "martin_moyce_1952_n2.csv")
    if os.path.exists(ref):
        d = read_csv(ref)
        ax.plot(d["T"], d["Z"], "ko", label="Martin & Moyce (1952), n$^2$ = 2")
        ax.fill_between(d["T"], 0.9 * d["Z"], 1.1 * d["Z"], color="0.85", label="±10%")
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x_{front}/a$")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 4.5)
    ax.legend()
    ax.set_title("Dam break: surge front")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "front.png"), dpi=120)


def running_mean(t, v, seconds=0.5):
    """The centred mean of v over `seconds` (NaN samples left out)."""
    n = max(1, int(round(seconds / max(np.median(np.diff(t)), 1e-12)))) if len(t) > 1 else 1
    n = min(n, len(t))  # a run shorter than the window: np.convolve would return the kernel's length
    kernel = np.ones(n)
    good = ~np.isnan(v)
    total = np.convolve(np.where(good, v, 0.0), kernel, "same")
    count = np.convolve(good.astype(float), kernel, "same")
    return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def blocks(out, s, h5, most=6):
    """The blocks that moved most (up to `most`): path in x-z, displacement,
    rotation (3D: about any axis), and the fluid's forces (0.5 s running means over the raw
    samples) against what holds the block: its weight m g, the buoyancy
    rho g V, and the friction capacity mu (m g - Fz)."""
    if "blocks" not in h5 or not s.get("blocks"):
        return
    g = float(np.linalg.norm(h5.attrs["gravity"])) if "gravity" in h5.attrs else 9.81
    rho = float(h5.attrs["fluid.density"][0]) if "fluid.density" in h5.attrs else 1000.0
    listed = sorted(s["blocks"], key=lambda b: -b["max_displacement"])[:most]
    fig = plt.figure(figsize=(11, 8))
    grid = fig.add_gridspec(4, 2, width_ratios=[1.5, 1])
    ax_d, ax_r, ax_x, ax_z = (fig.add_subplot(grid[k, 0]) for k in range(4))
    ax_path = fig.add_subplot(grid[:, 1])
    force_unit = "N/m"
    for b in sorted(listed, key=lambda b: b["id"]):
        dataset = h5["blocks"][str(b["id"])]["series"]
        a = dataset[:]
        # The columns by name (a 3D series has more of them: README, "Output").
        names = dataset.attrs["columns"]
        names = (names.decode() if isinstance(names, bytes) else str(names)).split(",")
        col = {name: a[:, k] for k, name in enumerate(names)}
        units = dataset.attrs["units"]
        force_unit = (units.decode() if isinstance(units, bytes) else str(units)).split(",")[names.index("fx")]
        t, fx, fz = col["t"], col["fx"], col["fz"]
        dx, dz = 1000 * (col["x"] - col["x"][0]), 1000 * (col["z"] - col["z"][0])
        dy = 1000 * (col["y"] - col["y"][0]) if "y" in col else 0.0
        line, = ax_d.plot(t, np.sqrt(dx ** 2 + dy ** 2 + dz ** 2), lw=1,
                          label=f"block {b['id']} (x0 = {100 * b['initial'][0]:.1f} cm)")
        colour = line.get_color()
        ax_path.plot(dx, dz, color=colour, lw=1)
        ax_path.plot(dx[-1:], dz[-1:], "o", color=colour, ms=4)
        if "angle" in col:
            # Bullet's angle wraps at +-180 degrees; a block that tumbles keeps turning.
            turn = np.unwrap(col["angle"]) - col["angle"][0]
        else:
            # 3D: the angle of the turn from the first orientation, about any axis.
            q = np.stack([col[k] for k in ("qw", "qx", "qy", "qz")], axis=1)
            turn = 2 * np.arccos(np.clip(np.abs(q @ q[0]), 0.0, 1.0))
        ax_r.plot(t, np.degrees(turn), color=colour, lw=1)
        ax_x.plot(t, fx, color=colour, lw=0.4, alpha=0.3)
        ax_x.plot(t, running_mean(t, fx), color=colour, lw=1.3)
        weight = b["mass"] * g
        mu = b.get("friction", h5.attrs.get(f"blocks.{b['id']}.friction", [np.nan])[0])  # summaries before 'friction'
        capacity = mu * np.maximum(weight - fz, 0.0)
        ax_x.plot(t, running_mean(t, capacity), color=colour, lw=1, ls="--")
        ax_z.plot(t, fz, color=colour, lw=0.4, alpha=0.3)
        ax_z.plot(t, running_mean(t, fz), color=colour, lw=1.3)
        ax_z.axhline(weight, color=colour, ls=":", lw=1)
        ax_z.axhline(rho * g * np.prod(b["size"]), color=colour, ls="-.", lw=0.8)
    threshold = 1000 * float(h5.attrs["rigid.motion_threshold"][0]) if "rigid.motion_threshold" in h5.attrs else 1.0
    ax_d.axhline(threshold, color="k", ls=":", lw=0.8, label="first-motion threshold")
    ax_d.set_ylim(0, max(ax_d.get_ylim()[1], 2 * threshold))
    ax_d.set_ylabel("displacement (mm)")
    ax_d.legend(fontsize=7)
    ax_d.set_title(f"{len(listed)} of {len(s['blocks'])} blocks, those that moved most", fontsize=9)
    ax_r.set_ylabel("rotation (deg)")
    lo, hi = ax_r.get_ylim()
    ax_r.set_ylim(min(lo, -1.0), max(hi, 1.0))  # round-off rotations are not a signal
    ax_x.set_ylabel(f"Fx ({force_unit})")
    ax_x.set_title("fluid force: 0.5 s running mean over raw samples; dashed: friction capacity mu (m g - Fz)", fontsize=8)
    ax_z.set_ylabel(f"Fz ({force_unit})")
    ax_z.set_title("dotted: weight m g; dash-dot: buoyancy rho g V", fontsize=8)
    ax_z.set_xlabel("t (s)")
    for ax in (ax_d, ax_r, ax_x):
        ax.sharex(ax_z)
    ax_path.set_xlabel("x - x0 (mm)")
    ax_path.set_ylabel("z - z0 (mm)")
    ax_path.set_title("path of the centre (dot: end)", fontsize=9)
    (x0, x1), (z0, z1) = ax_path.get_xlim(), ax_path.get_ylim()  # at least the threshold around the start
    ax_path.set_xlim(min(x0, -threshold), max(x1, threshold))
    ax_path.set_ylim(min(z0, -threshold), max(z1, threshold))
    ax_path.set_aspect("equal", adjustable="datalim")
    ax_path.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "blocks.png"), dpi=120)
    plt.close(fig)


def blocks_overview(out, s):
    """Every block at its initial x: how far it went, and the flow it stood in."""
    bl = s.get("blocks", [])
    if not bl:
        return
    x = np.array([b["initial"][0] for b in bl])
    w = np.array([b.get("size", [0.01, 0.01])[0] for b in bl])
    disp = np.array([1000 * b["max_displacement"] for b in bl])
    color = ["tab:red" if b["dislodged"] else "tab:orange" if b["first_motion_time"] is not None else "tab:gray" for b in bl]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax1.bar(100 * x, np.maximum(disp, 1e-3), width=100 * w, color=color, edgecolor="k", lw=0.4)
    ax1.set_yscale("log")
    ax1.set_ylabel("largest displacement (mm)")
    ax1.set_title("Blocks: grey stayed, orange moved, red dislodged (bar width: block width)", fontsize=9)
    for key, mark, label in (("approach_velocity", "o-", "approach velocity (m/s)"), ("top_velocity", "s--", "velocity above the top (m/s)")):
        v = [b.get(key) for b in bl]
        ax2.plot(100 * x, [np.nan if e is None else e for e in v], mark, ms=3, lw=0.8, label=label)
    c = [b.get("isbash_c") for b in bl]
    ax2.plot(100 * x, [np.nan if e is None else e for e in c], "k^", ms=4, label="Isbash C = U / sqrt(2 g Delta D)")
    ax2.axhspan(0.86, 1.20, color="tab:green", alpha=0.15, label="Isbash's band 0.86-1.20")
    ax2.set_xlabel("initial x of the block centre (cm)")
    ax2.legend(fontsize=7)
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "blocks_overview.png"), dpi=120)
    plt.close(fig)


def probes(out, s, h5):
    """The probes' series; a dam break's P1 against Buchner (2002) in p / (rho g H)."""
    if not any(p["quantity"] == "pressure" for p in s.get("probes", [])):
        return
    attrs = h5.attrs
    scaled = "column.height" in attrs and any(p["name"] == "P1" for p in s["probes"])
    if scaled:
        H, rho, g = attrs["column.height"][0], attrs["fluid.density"][0], 9.81
        tscale, pscale = np.sqrt(g / H), rho * g * H
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for p in s["probes"]:
        if p["quantity"] != "pressure":
            continue
        ser = np.array(p["series"])
        if scaled:
            ax.plot(ser[:, 0] * tscale, ser[:, 1] / pscale, lw=0.8, label=f"{p['name']} (E-MPS)")
        else:
            ax.plot(ser[:, 0], ser[:, 1], lw=0.8, label=p["name"])
    if scaled:
        d = read_csv(os.path.join(DATA, "buchner2002_P1.csv"))
        ax.plot(d["time"], d["P1"], "k.", ms=4, label="P1, Buchner (2002)")
        ax.set_xlabel(r"$t\sqrt{g/H}$")
        ax.set_ylabel(r"$p / \rho g H$")
        ax.set_xlim(0, ser[-1, 0] * tscale)
    else:
        ax.set_xlabel("t (s)")
        ax.set_ylabel("pressure (Pa)")
    ax.legend(fontsize=8)
    ax.set_title(f"{s['case']}: pressure probes")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "probes.png"), dpi=120)
    plt.close(fig)


def main(out):
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    path = os.path.join(out, "run.h5")
    if not os.path.exists(path):
        return
    with h5py.File(path, "r") as h5:
        names = sorted(h5["frames"].keys())
        fig, ax = plt.subplots(figsize=(8, 4))
        snapshot(ax, h5["frames"][names[-1]], f"{s['case']}: t = {h5['frames'][names[-1]].attrs['time'][0]:.3f} s")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "snapshot.png"), dpi=120)
        plt.close(fig)
        scene = s.get("scene")
        if scene == "hydrostatic":
            hydrostatic(out, s, h5)
        elif scene == "dam_break":
            dam_break(out, s, h5)
        elif scene == "drop_jet":
            import plot_drop_jet

            plot_drop_jet.plot(out, s, h5)
        blocks(out, s, h5)
        blocks_overview(out, s)
        probes(out, s, h5)
    print(f"plots written to {out}")


if __name__ == "__main__":
    sys.path.insert(0, HERE)
    main(sys.argv[1])
