#!/usr/bin/python3
"""An animation of a run's frames (`./emps animate DIR`): the water coloured
by its speed on one scale for the whole film (0 to the 99th percentile of
the frames' speeds), walls, blocks and the inflow buffer in colours of
their own, the time in the title.

Usage: animate.py DIR [--every N] [--fps F] [--out FILE]
Writes DIR/animation.mp4 when ffmpeg is on the PATH, DIR/animation.gif
otherwise (or FILE; its ending chooses the format).
"""
import argparse
import os
import shutil
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FFMpegWriter, PillowWriter  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import FLUID, draw_frame  # noqa: E402


def speed(frame):
    v = frame["velocity"][:]
    return np.hypot(v[:, 0], v[:, -1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--every", type=int, default=1, help="draw every Nth frame (default: all)")
    ap.add_argument("--fps", type=float, default=10.0, help="frames per second of the film (default 10)")
    ap.add_argument("--out", help="output file (.mp4 needs ffmpeg; .gif always works)")
    args = ap.parse_args()
    if args.every < 1 or args.fps <= 0:
        ap.error("--every must be >= 1 and --fps > 0")
    path = os.path.join(args.dir, "run.h5")
    if not os.path.exists(path):
        ap.exit(2, f"animate: no run.h5 in {args.dir}\n")
    out = args.out or os.path.join(args.dir, "animation.mp4" if shutil.which("ffmpeg") else "animation.gif")
    if out.endswith(".mp4") and not shutil.which("ffmpeg"):
        ap.exit(2, "animate: an MP4 needs ffmpeg on the PATH (apt install ffmpeg); ask for a .gif instead\n")
    with h5py.File(path, "r", locking=False) as h5:
        names = sorted(h5["frames"].keys())[:: args.every]
        if not names:
            ap.exit(2, f"animate: {path} has no frames\n")
        # One colour scale for the film, from a sample of up to 20 frames.
        sample = names[:: max(1, len(names) // 20)]
        top = max(np.percentile(speed(h5["frames"][n])[h5["frames"][n]["kind"][:] == FLUID], 99)
                  if (h5["frames"][n]["kind"][:] == FLUID).any() else 0.0 for n in sample)
        first = h5["frames"][names[0]]["position"][:]
        x0, z0 = first.min(axis=0)[[0, -1]]
        x1, z1 = first.max(axis=0)[[0, -1]]
        aspect = (z1 - z0) / max(x1 - x0, 1e-9)
        fig, ax = plt.subplots(figsize=(10, max(2.5, min(8, 10 * aspect + 1.2))))
        writer = FFMpegWriter(fps=args.fps) if out.endswith(".mp4") else PillowWriter(fps=args.fps)
        with writer.saving(fig, out, dpi=100):
            for k, name in enumerate(names):
                frame = h5["frames"][name]
                ax.clear()
                shown = draw_frame(ax, frame, speed(frame), 0.0, max(top, 1e-6), size=0.5)
                if k == 0:
                    fig.colorbar(shown, ax=ax, label="speed (m/s)", extend="max", shrink=0.8)
                ax.legend(fontsize=7, markerscale=8, loc="upper right")
                ax.set_xlim(x0, x1)
                ax.set_ylim(z0, z1)
                ax.set_aspect("equal")
                ax.set_xlabel("x (m)")
                ax.set_ylabel("z (m)")
                ax.set_title(f"t = {frame.attrs['time'][0]:.3f} s")
                writer.grab_frame()
                print(f"\ranimate: frame {k + 1} / {len(names)}", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    print(out)


if __name__ == "__main__":
    main()
