#!/usr/bin/python3
"""Which blocks of an armour layer go first as the discharge rises.

Usage: armour_study.py SWEEPDIR KEY --out PREFIX
SWEEPDIR holds the runs of a sweep over KEY (`./emps sweep CASE KEY V1 V2 ...`),
each KEY=V/summary.json. Per run: the discharge it delivered (`discharge_in`),
the blocks that first moved (`first_motion_time` not null: 1 mm) or were
dislodged, the first of them to move; the figure puts each block's largest
displacement along the bed, one line per run. Writes PREFIX.md, .json, .png.
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from tabulate import tabulate  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweep_table  # noqa: E402


def runs_of(top, key):
    """The runs of the sweep, each with its blocks (sweep_table.py reads them)."""
    rows, _ = sweep_table.rows_of(top, key)
    runs = []
    for value in dict.fromkeys(r[key] for r in rows):  # in the sweep table's order
        mine = [r for r in rows if r[key] == value]
        blocks = [{"id": r["block"], "x": r["x_m"], "width": r["width_m"], "max_displacement": r["max_displacement_m"],
                   "first_motion_time": r["first_motion_s"], "dislodged": r["dislodged"]} for r in mine]
        moved = sorted((b for b in blocks if b["first_motion_time"] is not None), key=lambda b: b["first_motion_time"])
        runs.append({"value": float(value), "status": mine[0]["status"], "discharge": mine[0]["discharge_in"],
                     "blocks": blocks, "moved": [b["id"] for b in moved],
                     "dislodged": [b["id"] for b in blocks if b["dislodged"]], "first": moved[0] if moved else None})
    return sorted(runs, key=lambda r: r["value"])


def table(runs, key):
    rows = []
    for r in runs:
        f = r["first"]
        first = "-" if f is None else (f"{f['id']} (x = {100 * f['x']:.1f} cm, {100 * f['width']:.1f} cm, "
                                       f"{f['first_motion_time']:.2f} s)")
        where = sorted(100 * b["x"] for b in r["blocks"] if b["id"] in r["moved"])
        span = "-" if not where else f"{where[0]:.1f}-{where[-1]:.1f}"
        q = "-" if r["discharge"] is None else f"{r['discharge']:.4f}"
        rows.append([f"{r['value']:g}", q, r["status"], f"{len(r['moved'])} of {len(r['blocks'])}", len(r["dislodged"]),
                     first, span])
    head = [key, "q_in (m²/s)", "status", "moved (1 mm)", "dislodged", "first to move: block (x, width, time)",
            "moved blocks' x (cm)"]
    return tabulate(rows, headers=head, tablefmt="github")


FLOOR_MM = 1e-3  # displacements below it (a micrometre) drawn at it, on the log axis


def figure(runs, key, path):
    fig, ax = plt.subplots(figsize=(8, 4))
    mm = lambda b: max(FLOOR_MM, 1000 * b["max_displacement"])  # noqa: E731
    for r in runs:
        bs = sorted(r["blocks"], key=lambda b: b["x"])
        q = "" if r["discharge"] is None else f", q = {r['discharge']:.3f} m²/s"
        line, = ax.plot([100 * b["x"] for b in bs], [mm(b) for b in bs], "-", lw=1,
                        label=f"{key} = {r['value']:g}{q}")
        moved = [b for b in bs if b["first_motion_time"] is not None]
        ax.plot([100 * b["x"] for b in moved], [mm(b) for b in moved], "o", color=line.get_color())
    ax.axhline(1.0, color="grey", ls=":", lw=1)
    ax.set_yscale("log")
    ax.set_ylim(bottom=FLOOR_MM)
    ax.set_xlabel("block centre at the start, x (cm from the drop face)")
    ax.set_ylabel("largest displacement (mm)")
    ax.set_title("armour layer: blocks moved (dots: first motion, 1 mm, dotted line)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("top")
    ap.add_argument("key")
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    runs = runs_of(a.top, a.key)
    if not runs:
        raise SystemExit(f"armour_study: no {a.key}=V/summary.json in {a.top}")
    text = table(runs, a.key)
    with open(a.out + ".md", "w") as f:
        f.write(text + "\n")
    with open(a.out + ".json", "w") as f:
        json.dump([{k: r[k] for k in ("value", "status", "discharge", "moved", "dislodged", "first")} for r in runs], f,
                  indent=1)
    figure(runs, a.key, a.out + ".png")
    print(text)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
