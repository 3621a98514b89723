#!/usr/bin/python3
"""Critical velocities of several `./emps critical` searches against Isbash and Shields.

    scripts/critical_study.py DIR [DIR ...] [--out PREFIX]

Each DIR holds one search over the inflow velocity (critical.json and the
runs' summary.json). Writes PREFIX.md (a table) and PREFIX.png: the critical
velocity of each search as an Isbash coefficient C = U / sqrt(2 g Delta D),
on the depth-mean inflow velocity and on the block's approach velocity,
against Isbash's band (0.86 exposed stones to 1.20 embedded ones) and
against a Shields criterion theta_c = 0.03-0.06 carried to a depth-mean
velocity by the rough-bed log law (k_s = D).
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from tabulate import tabulate  # noqa: E402

G = 9.81
ISBASH = (0.86, 1.20)
SHIELDS = (0.03, 0.06)


def shields_c(theta, depth, size):
    """Isbash's C of the depth-mean velocity at which theta = u*^2 / (g Delta D),
    with u* = U / (5.75 log10(12 h / k_s)), k_s = D (Keulegan's rough log law)."""
    return math.sqrt(theta / 2.0) * 5.75 * math.log10(12.0 * depth / size)


def study(folder):
    """One search: the block, the bracket and the indicators at its two ends."""
    with open(os.path.join(folder, "critical.json")) as f:
        c = json.load(f)
    if c["key"] != "inflow.velocity":
        sys.exit(f"critical_study: {folder} varies {c['key']}, not inflow.velocity")
    if not c["bracket"]:
        sys.exit(f"critical_study: {folder} has no bracket: {c.get('note', '')}")
    below = c["last_without_motion"]
    with open(os.path.join(folder, below["dir"], "summary.json")) as f:
        s = json.load(f)
    b = s["blocks"][c["block"]]
    size, delta = min(b["size"]), b["relative_density"]
    scale = math.sqrt(2.0 * G * delta * size)
    depth = s["target_depth"]
    lo, hi = c["bracket"]
    return {"dir": os.path.basename(os.path.normpath(folder)), "size": size, "density": b["density"], "delta": delta,
            "depth": depth, "bracket": [lo, hi], "critical": c["critical_value"], "monotone": c["monotone"],
            "runs": len(c["runs"]), "approach": below["approach_velocity"], "top": below["top_velocity"],
            "mobility": below["mobility"], "drag": below["mean_drag"], "lift": below["mean_lift"],
            "c_mean": c["critical_value"] / scale, "c_bracket": [lo / scale, hi / scale],
            "c_approach": below["approach_velocity"] / scale if below["approach_velocity"] is not None else None,
            "c_shields": [shields_c(t, depth, size) for t in SHIELDS]}


def main(argv):
    p = argparse.ArgumentParser(prog="critical_study.py", description=__doc__.split("\n")[0])
    p.add_argument("dirs", nargs="+")
    p.add_argument("--out", default="critical_study")
    args = p.parse_args(argv)
    rows = [study(d) for d in args.dirs]
    table = tabulate([[r["dir"], 100 * r["size"], f"{r['density']:.0f}", f"{r['delta']:.2f}", 100 * r["depth"],
                       f"{r['critical']:.4g} [{r['bracket'][0]:.4g}, {r['bracket'][1]:.4g}]",
                       f"{(r['bracket'][1] - r['bracket'][0]) / r['critical']:.1%}", r["monotone"], r["runs"],
                       r["approach"], r["top"], r["mobility"], r["drag"], r["lift"], r["c_mean"], r["c_approach"],
                       f"{r['c_shields'][0]:.2f}-{r['c_shields'][1]:.2f}"] for r in rows],
                     headers=["search", "D (cm)", "ρ_b (kg/m³)", "Δ", "h (cm)", "critical inflow U (m/s) [bracket]",
                              "width", "monotone", "runs", "approach U below (m/s)", "top U below (m/s)",
                              "mobility below", "drag below (N/m)", "lift below (N/m)", "C on inflow U",
                              "C on approach U", "C of Shields 0.03-0.06"],
                     tablefmt="github", floatfmt=".3g")
    with open(args.out + ".md", "w") as f:
        f.write("Isbash's C = U / sqrt(2 g Δ D): 0.86 (exposed) to 1.20 (embedded). 'below': the run nearest the "
                "threshold in which the block stayed (indicators over its free window).\n\n" + table + "\n")
    with open(args.out + ".json", "w") as f:
        json.dump(rows, f, indent=1)
    fig, ax = plt.subplots(figsize=(7, 4))
    x = range(len(rows))
    ax.axhspan(*ISBASH, color="tab:green", alpha=0.2, label="Isbash 0.86-1.20")
    for i, r in enumerate(rows):
        ax.plot([i, i], r["c_shields"], color="tab:purple", lw=6, alpha=0.4, label="Shields 0.03-0.06" if i == 0 else None)
        ax.errorbar(i - 0.1, r["c_mean"], yerr=[[r["c_mean"] - r["c_bracket"][0]], [r["c_bracket"][1] - r["c_mean"]]], fmt="o", color="tab:blue",
                    label="on the inflow velocity (bracket)" if i == 0 else None)
        if r["c_approach"] is not None:
            ax.plot(i + 0.1, r["c_approach"], "s", color="tab:red", label="on the approach velocity" if i == 0 else None)
    ax.set_xticks(list(x), [f"D {100 * r['size']:.0f} cm\nρ_b {r['density']:.0f}" for r in rows])
    ax.set_xlim(-0.5, len(rows) - 0.5)
    ax.set_ylabel("C = U_c / sqrt(2 g Δ D)")
    ax.set_ylim(0, max(1.5, max(max(r["c_shields"]) for r in rows) * 1.1))
    ax.legend(fontsize=8)
    ax.set_title("single block on a flat permeable bed: critical velocity", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out + ".png", dpi=120)
    print(open(args.out + ".md").read())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
