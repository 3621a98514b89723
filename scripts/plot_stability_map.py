#!/usr/bin/env python3
"""Draws the stability map that Stress.SoundSpeedTimeStepMap writes.

usage: plot_stability_map.py build/tests/stress_map.md docs/img/stability_map.png
"""
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(path):
    rows = [l.strip().strip("|").split("|") for l in open(path) if l.startswith("|")]
    head = [c.strip() for c in rows[0]]
    courants = [float(re.sub(r"[^0-9.]", "", h.split("=")[1])) for h in head[3:]]
    table = {}
    for r in rows[2:]:
        cells = [c.strip() for c in r]
        aid, c = cells[0], float(cells[1])
        table.setdefault(aid, {})[c] = [x == "ok" for x in cells[3:]]
    return courants, table


def main(src, dst):
    courants, table = read(src)
    fig, axes = plt.subplots(1, len(table), figsize=(4 * len(table), 3.4), sharey=True)
    for ax, (aid, rows) in zip(axes, table.items()):
        for c, oks in rows.items():
            for cr, ok in zip(courants, oks):
                ax.scatter(cr, c, marker="o" if ok else "x", color="tab:green" if ok else "tab:red", s=60)
        ax.set_title(aid)
        ax.set_xlabel("Courant number c dt / d")
        ax.set_xscale("log")
        ax.minorticks_off()
        ax.set_xticks(courants)
        ax.set_xticklabels([f"{x:g}" for x in courants])
        ax.axvline(0.3 if aid == "plain" else 0.4, color="grey", ls="--", lw=1)
    axes[0].set_ylabel("sound speed c (m/s)")
    fig.suptitle("dam break with obstacle, d = 1 cm: o runs to 1.5 s, x blows up; dashed: limit the case reader enforces")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:3])
