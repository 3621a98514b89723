#!/usr/bin/python3
"""Tabulates a sweep made by `./emps sweep`: which blocks moved, when, how far.

Usage: sweep_table.py SWEEPDIR KEY   -> SWEEPDIR/sweep.csv, sweep.md, sweep.png
The plot puts the swept values on a numeric axis with the key's unit; where
the blocks have an approach velocity, a second panel shows the Isbash
coefficient it implies against Isbash's band (0.86-1.20), moved blocks filled.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from tabulate import tabulate  # noqa: E402

# The unit of a case key, by its last part (README, "Case files").
UNITS = {"velocity": "m/s", "density": "kg/m³", "friction": "-", "spacing": "m", "height": "m", "width": "m",
         "depth": "m", "size": "m", "length": "m", "end": "s", "dt": "s", "sound_speed": "m/s", "viscosity": "m²/s"}
HEAD = ["status", "block", "max_displacement_m", "max_rotation_rad", "first_motion_s", "dislodged", "isbash_c"]


def unit(key):
    last = key.split(".")[-1]
    return next((u for name, u in UNITS.items() if last == name or last.endswith("_" + name)), None)


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def rows_of(top, key):
    rows = []
    for d in sorted(os.listdir(top)):
        path = os.path.join(top, d, "summary.json")
        if not d.startswith(key + "=") or not os.path.exists(path):
            continue
        with open(path) as f:
            s = json.load(f)
        value = d.split("=", 1)[1]
        for b in s.get("blocks", []):
            # x_m, width_m and discharge_in (of the run) are for scripts/armour_study.py, not the table.
            rows.append({key: value, "status": s["status"], "block": b["id"],
                         "max_displacement_m": b["max_displacement"], "max_rotation_rad": b["max_rotation"],
                         "first_motion_s": b["first_motion_time"],
                         "dislodged": b["dislodged"], "isbash_c": b.get("isbash_c"), "x_m": b["initial"][0],
                         "width_m": b["size"][0], "discharge_in": s.get("discharge_in")})
    numeric = all(number(r[key]) is not None for r in rows)
    rows.sort(key=lambda r: ((number(r[key]) if numeric else r[key]), r["block"]))
    return rows, numeric


def main(top, key):
    rows, numeric = rows_of(top, key)
    with open(os.path.join(top, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=[key] + HEAD, extrasaction="ignore")
        w.writeheader()
        w.writerows({k: ("" if v is None else v) for k, v in r.items()} for r in rows)
    shown = [[r[key], r["status"], r["block"], f"{r['max_displacement_m']:.4g}", f"{r['max_rotation_rad']:.3g}",
              "-" if r["first_motion_s"] is None else f"{r['first_motion_s']:.2f}", r["dislodged"],
              "-" if r["isbash_c"] is None else f"{r['isbash_c']:.3g}"] for r in rows]
    text = tabulate(shown, headers=[key] + HEAD, tablefmt="github")
    with open(os.path.join(top, "sweep.md"), "w") as f:
        f.write(text + "\n")
    isbash = any(r["isbash_c"] is not None for r in rows)
    fig, axes = plt.subplots(2 if isbash else 1, 1, figsize=(7, 7 if isbash else 4), sharex=True, squeeze=False)
    ax = axes[0][0]
    x_of = (lambda r: number(r[key])) if numeric else (lambda r: r[key])
    for block in sorted({r["block"] for r in rows}):
        mine = [r for r in rows if r["block"] == block]
        line, = ax.plot([x_of(r) for r in mine], [1000 * r["max_displacement_m"] for r in mine], "o-", ms=4,
                        label=f"block {block}")
        if isbash:
            moved = [r for r in mine if r["first_motion_s"] is not None and r["isbash_c"] is not None]
            stayed = [r for r in mine if r["first_motion_s"] is None and r["isbash_c"] is not None]
            axes[1][0].plot([x_of(r) for r in moved], [r["isbash_c"] for r in moved], "o", color=line.get_color())
            axes[1][0].plot([x_of(r) for r in stayed], [r["isbash_c"] for r in stayed], "o", mfc="none",
                            color=line.get_color())
    ax.set_ylabel("largest displacement (mm)")
    ax.set_yscale("symlog", linthresh=0.1)
    ax.legend(fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    if isbash:
        low = axes[1][0]
        low.axhspan(0.86, 1.20, color="tab:green", alpha=0.15, label="Isbash's band, C = 0.86-1.20")
        low.set_ylabel("Isbash C = U / sqrt(2 g Δ D)")
        low.set_title("filled: the block moved (U up to first motion); open: it stayed", fontsize=8)
        low.legend(fontsize=8)
        low.grid(alpha=0.3)
    u = unit(key)
    axes[-1][0].set_xlabel(f"{key} ({u})" if u else key)
    fig.tight_layout()
    fig.savefig(os.path.join(top, "sweep.png"), dpi=120)
    print(text)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
