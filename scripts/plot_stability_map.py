#!/usr/bin/python3
"""Draws the stability map that Stress.SoundSpeedTimeStepMap writes, and
prints it as the Markdown table of docs/stability.md.

usage: plot_stability_map.py build/tests/stress_map.csv docs/img/stability_map.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from tabulate import tabulate  # noqa: E402

# The Courant number each aid's case reader admits (cases/scene.cpp).
ADMITTED = {"plain": 0.3, "shifting": 0.3, "collision": 0.4}


def read(path):
    with open(path, newline="") as f:
        return [dict(r, sound_speed=float(r["sound_speed"]), courant=float(r["courant"]), ran=r["ran_to_end"] == "1")
                for r in csv.DictReader(f)]


def table(rows):
    lines = {}
    for r in rows:
        line = lines.setdefault((r["aid"], r["sound_speed"]), {"aid": r["aid"], "c (m/s)": f"{r['sound_speed']:g}",
                                                                "Mach": r["mach"]})
        line[f"{r['courant']:g}"] = "ok" if r["ran"] else f"fails at {float(r['simulated_time']):.2f} s"
    return tabulate(list(lines.values()), headers="keys", tablefmt="github")


def main(src, dst):
    rows = read(src)
    aids = list(dict.fromkeys(r["aid"] for r in rows))
    courants = sorted({r["courant"] for r in rows})
    fig, axes = plt.subplots(1, len(aids), figsize=(4 * len(aids), 3.4), sharey=True, squeeze=False)
    for ax, aid in zip(axes[0], aids):
        for r in rows:
            if r["aid"] == aid:
                ax.scatter(r["courant"], r["sound_speed"], marker="o" if r["ran"] else "x",
                           color="tab:green" if r["ran"] else "tab:red", s=60)
        ax.set_title(aid)
        ax.set_xlabel("Courant number c dt / d")
        ax.set_xscale("log")
        ax.minorticks_off()
        ax.set_xticks(courants)
        ax.set_xticklabels([f"{x:g}" for x in courants])
        ax.axvline(ADMITTED.get(aid, 0.3), color="grey", ls="--", lw=1)
    axes[0][0].set_ylabel("sound speed c (m/s)")
    fig.suptitle("dam break with obstacle, d = 1 cm: o runs to 1.5 s, x blows up; dashed: limit the case reader enforces")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)
    print(table(rows))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:3])
