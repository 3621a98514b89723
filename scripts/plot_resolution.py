#!/usr/bin/python3
"""The dam break's resolution study: the surge front of runs at several
spacings against Martin & Moyce (1952), drawn and tabulated.

Usage: plot_resolution.py OUT.png RUNDIR [RUNDIR ...]
  (each RUNDIR a finished run of cases/dam_break.toml; docs/validation.md
  gives the commands). Prints the Markdown table of docs/validation.md.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from tabulate import tabulate  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import DATA, read_csv  # noqa: E402


def load(run):
    with open(os.path.join(run, "summary.json")) as f:
        s = json.load(f)
    with h5py.File(os.path.join(run, "run.h5"), "r", locking=False) as h5:
        d = float(h5.attrs["particles.spacing"][0])
    a = s["column_width"]
    front = np.array(s["front"])
    return {"label": f"a/{a / d:.0f}", "d": d, "T": front[:, 0] * np.sqrt(2 * 9.81 / a), "Z": front[:, 1] / a}


def main(png, runs):
    ref = read_csv(os.path.join(DATA, "martin_moyce_1952_n2.csv"))
    runs = sorted((load(r) for r in runs), key=lambda r: -r["d"])
    rows = []
    for T, Z in zip(ref["T"], ref["Z"]):
        row = [f"{T:.2f}", f"{Z:.3f}"]
        for r in runs:
            z = np.interp(T, r["T"], r["Z"])
            row.append(f"{z:.3f} ({100 * (z / Z - 1):+.0f}%)")
        rows.append(row)
    print(tabulate(rows, headers=["T", "Martin & Moyce"] + [r["label"] for r in runs], tablefmt="github"))
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.fill_between(ref["T"], 0.9 * ref["Z"], 1.1 * ref["Z"], color="0.88", label="±10% of the data")
    ax.plot(ref["T"], ref["Z"], "ko", label="Martin & Moyce (1952), n² = 2")
    for r in runs:
        ax.plot(r["T"], r["Z"], lw=1.2, label=f"E-MPS, d = {r['label']}")
    ax.set_xlabel(r"$T = t\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x_{front}/a$")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(1, 4.5)
    ax.legend(fontsize=8)
    ax.set_title("Dam break: the surge front at three resolutions")
    fig.tight_layout()
    fig.savefig(png, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
