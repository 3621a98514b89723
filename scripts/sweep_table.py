#!/usr/bin/python3
"""Tabulates a sweep made by `./emps sweep`: which blocks moved, when, how far.

Usage: sweep_table.py SWEEPDIR KEY   -> SWEEPDIR/sweep.csv, sweep.md, sweep.png
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(top, key):
    rows = []
    for d in sorted(os.listdir(top)):
        path = os.path.join(top, d, "summary.json")
        if not d.startswith(key + "=") or not os.path.exists(path):
            continue
        with open(path) as f:
            s = json.load(f)
        value = d.split("=", 1)[1]
        for b in s.get("blocks", []):
            rows.append((value, s["status"], b["id"], b["max_displacement"], b["max_rotation"],
                         b["first_motion_time"], b["dislodged"]))
    try:
        rows.sort(key=lambda r: (float(r[0]), r[2]))
    except ValueError:
        rows.sort()
    head = [key, "status", "block", "max_displacement_m", "max_rotation_rad", "first_motion_s", "dislodged"]
    with open(os.path.join(top, "sweep.csv"), "w") as f:
        f.write(",".join(head) + "\n")
        for r in rows:
            f.write(",".join("" if v is None else str(v) for v in r) + "\n")
    with open(os.path.join(top, "sweep.md"), "w") as f:
        f.write("| " + " | ".join(head) + " |\n|" + " --- |" * len(head) + "\n")
        for r in rows:
            cells = [r[0], r[1], r[2], f"{r[3]:.4g}", f"{r[4]:.3g}", "-" if r[5] is None else f"{r[5]:.2f}", str(r[6])]
            f.write("| " + " | ".join(str(c) for c in cells) + " |\n")
    fig, ax = plt.subplots(figsize=(6, 4))
    for block in sorted({r[2] for r in rows}):
        pts = [(r[0], r[3]) for r in rows if r[2] == block]
        ax.plot([p[0] for p in pts], [1000 * p[1] for p in pts], "o-", label=f"block {block}")
    ax.set_xlabel(key)
    ax.set_ylabel("largest displacement (mm)")
    ax.set_yscale("symlog", linthresh=0.1)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(top, "sweep.png"), dpi=120)
    print(open(os.path.join(top, "sweep.md")).read())


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
