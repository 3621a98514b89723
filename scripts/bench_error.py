#!/usr/bin/env python3
"""Run time against error (issue 5): runs the cases that have an external
reference over resolutions and numerical options, one run per configuration,
and writes a table and a plot with the Pareto front of each case.

usage: bench_error.py CLI OUTDIR [--quick]
  CLI     the emps_cli binary;  OUTDIR  where runs, bench_error.md/.json/.png go
  --quick the three coarsest resolutions only (a few minutes)

References: the still tank against rho g H; the dam-break front against
Martin & Moyce (1952) (tests/data), mean |Z - Z_MM| / Z_MM over their
points with 0.5 < T < 3; the drop jet against the paper's tailwater
11.27 cm (|h / 11.27 cm - 1|, after 10 s); the dam-break impact's wall
probe P1 against Buchner (2002) (tests/data), mean |p - p_B| / (rho g H)
over t sqrt(g/H) = 2.4-5.2, as issue 16's criterion.

Beside the paper's scheme, the load options that the block cases use
(issue 16: "load options" = continuity density, wall pressure
extrapolated from the water, renormalized gradient, Wendland's gradient
weight, the collision model) on the still tank, the dam break and the
impact: what the load-accurate configuration costs and what it buys.
"""
import argparse
import json
import math
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from tabulate import tabulate  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import DATA, read_csv  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
C = 15.0  # m/s, the cases' sound speed; dt = courant * d / c
# The block cases' configuration, as cases/towed_block.toml has it
# (cases/critical_block.toml adds the density relaxation).
LOAD_OPTIONS = ["numerics.density=continuity", "numerics.wall_pressure=extrapolated", "numerics.gradient=renormalized",
                "numerics.gradient_weight=wendland", "stability.collision=true"]


def cases(quick):
    tank = [0.02, 0.01, 0.005] + ([] if quick else [0.0025])
    dam = [0.01, 0.005, 0.0025] + ([] if quick else [0.00125])
    jet = [0.0125, 0.01] + ([] if quick else [0.005])  # whole layers in the 5 cm inflow
    out = []
    for d in tank:
        out.append(("hydrostatic", f"d={d*1000:g}mm", [f"particles.spacing={d}", f"time.dt={0.3*d/C:.6g}"], None))
    for opt, sets in (("c=30", ["fluid.sound_speed=30", f"time.dt={0.3*0.01/30:.6g}"]),
                      ("courant=0.2", [f"time.dt={0.2*0.01/C:.6g}"]),
                      ("collision", ["stability.collision=true"]), ("shifting", ["stability.shifting=true"]),
                      ("load options", LOAD_OPTIONS)):
        out.append(("hydrostatic", f"d=10mm {opt}", ["particles.spacing=0.01", f"time.dt={0.3*0.01/C:.6g}"] + sets, None))
    out.append(("hydrostatic", "d=5mm load options", ["particles.spacing=0.005", f"time.dt={0.3*0.005/C:.6g}"] + LOAD_OPTIONS,
                None))
    for d in dam:
        out.append(("dam_break", f"d={d*1000:g}mm", [f"particles.spacing={d}", f"time.dt={0.3*d/C:.6g}"], None))
    for opt, sets in (("c=30", ["fluid.sound_speed=30", f"time.dt={0.3*0.005/30:.6g}"]),
                      ("collision", ["stability.collision=true"]), ("shifting", ["stability.shifting=true"]),
                      ("load options", LOAD_OPTIONS)):
        out.append(("dam_break", f"d=5mm {opt}", ["particles.spacing=0.005", f"time.dt={0.3*0.005/C:.6g}"] + sets, None))
    # The impact at c = 25 m/s as shipped (H/d = 80, d = 7.5 mm) and at H/d = 40, for both schemes (H/d = 160
    # would take a quarter of an hour: docs/validation.md has it).
    for scheme, sets in (("paper", []), ("load options", LOAD_OPTIONS)):
        for hd in (40, 80):
            d = 0.6 / hd
            out.append(("dam_break_impact", f"H/d={hd} {scheme}",  # c = 25 m/s, the case's
                        [f"particles.spacing={d:g}", f"time.dt={0.3*d/25:.6g}"] + sets, None))
    for d in jet:
        out.append(("drop_jet", f"d={d*1000:g}mm",
                    [f"particles.spacing={d}", f"time.dt={0.3*d/C:.6g}", "diagnostics.average_window=3",
                     f"diagnostics.grid_cell={max(0.01, d)}"], 10.0))
    return out


def martin_moyce():
    ref = read_csv(os.path.join(DATA, "martin_moyce_1952_n2.csv"))
    return list(zip(ref["T"], ref["Z"]))


def error(scene, s):
    if scene == "dam_break_impact":
        H, g, rho = 0.6, 9.81, 1000.0
        p1 = np.array(next(p for p in s["probes"] if p["name"] == "P1")["series"])
        ref = read_csv(os.path.join(DATA, "buchner2002_P1.csv"))
        window = (ref["time"] >= 2.4) & (ref["time"] <= 5.2)
        run = np.interp(ref["time"][window], p1[:, 0] * math.sqrt(g / H), p1[:, 1] / (rho * g * H))
        return float(np.mean(np.abs(run - ref["P1"][window]))), "P1: mean |p - p_B| / rho g H"
    if scene == "hydrostatic":
        return abs(s["bottom_pressure"] / s["bottom_pressure_expected"] - 1), "|p_bed / rho g H - 1|"
    if scene == "dam_break":
        a = s["column_width"]
        k = math.sqrt(2 * 9.81 / a)
        front = s["front"]
        errs = []
        for T, Z in martin_moyce():
            if not 0.5 < T < 3:
                continue
            t = T / k
            for (t0, x0), (t1, x1) in zip(front, front[1:]):
                if t1 >= t:
                    x = x0 + (t - t0) / (t1 - t0) * (x1 - x0)
                    errs.append(abs(x / a - Z) / Z)
                    break
        return sum(errs) / len(errs), "mean |Z - Z_MM| / Z_MM"
    return abs(s["tailwater_depth"] / 0.1127 - 1), "|h_tail / 11.27 cm - 1|"


def colour(config):
    """Resolutions of the paper's scheme blue, the load options green, other options orange."""
    if "load options" in config:
        return "tab:green"
    return "tab:blue" if " " not in config or config.endswith(" paper") else "tab:orange"


def pareto(points):
    best, front = float("inf"), []
    for p in sorted(points, key=lambda p: (p["wall"], p["error"])):
        if p["error"] < best:
            best = p["error"]
            front.append(p)
    return front


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cli")
    ap.add_argument("outdir")
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    results = []
    for scene, label, sets, end in cases(args.quick):
        case = os.path.join(ROOT, "cases", scene + ".toml")
        run_dir = os.path.join(args.outdir, scene + "_" + label.replace(" ", "_").replace("=", "").replace("/", ""))
        cmd = [args.cli, "run", case, "--out", run_dir, "--quiet"]
        for s in sets:
            cmd += ["--set", s]
        if end:
            cmd += ["--end-time", str(end)]
        # A configuration already run with the same command is not run again
        # (rerun a point by deleting its folder).
        stamp = os.path.join(run_dir, "command.txt")
        if os.path.exists(stamp) and open(stamp).read() == " ".join(cmd[1:]):
            code, err_text = 0, ""
        else:
            proc = subprocess.run(cmd, capture_output=True, text=True)
            code, err_text = proc.returncode, proc.stderr
            if code == 0:
                open(stamp, "w").write(" ".join(cmd[1:]))
        summary = json.load(open(os.path.join(run_dir, "summary.json"))) if code in (0, 3) else None
        if summary is None or summary["status"] != "ok":
            print(f"{scene} {label}: failed ({err_text.strip().splitlines()[-1] if err_text else code})")
            continue
        err, what = error(scene, summary)
        row = {"scene": scene, "config": label, "wall": summary["wall_seconds"], "error": err, "measure": what,
               "particles": summary["particles"], "steps": summary["steps"],
               "particle_steps_per_second": summary["particle_steps_per_second"]}
        if scene == "drop_jet":
            row["balance"] = abs(summary["discharge_out"] / summary["discharge_in"] - 1)
        results.append(row)
        print(f"{scene:16s} {label:20s} {row['wall']:8.1f} s  error {err:.4f}", flush=True)
    json.dump(results, open(os.path.join(args.outdir, "bench_error.json"), "w"), indent=1)
    scenes = sorted({r["scene"] for r in results}, key=["hydrostatic", "dam_break", "dam_break_impact", "drop_jet"].index)
    table = []
    for sc in scenes:
        pts = [r for r in results if r["scene"] == sc]
        front = pareto(pts)
        for r in pts:
            extra = f" (discharge balance {r['balance']:.4f})" if "balance" in r else ""
            table.append([sc, r["config"], r["particles"], r["steps"], f"{r['wall']:.1f}", f"{r['error']:.4f}{extra}",
                          r["measure"], "yes" if r in front else ""])
    with open(os.path.join(args.outdir, "bench_error.md"), "w") as md:
        md.write(tabulate(table, headers=["case", "configuration", "particles", "steps", "wall time (s)", "error", "measure",
                                          "on the Pareto front"], tablefmt="github") + "\n")
    fig, axes = plt.subplots(1, len(scenes), figsize=(5 * len(scenes), 4))
    for ax, sc in zip(axes if len(scenes) > 1 else [axes], scenes):
        pts = [r for r in results if r["scene"] == sc]
        front = pareto(pts)
        for r in pts:
            ax.scatter(r["wall"], max(r["error"], 1e-5), color=colour(r["config"]))
            ax.annotate(r["config"], (r["wall"], max(r["error"], 1e-5)), fontsize=7, xytext=(3, 3), textcoords="offset points")
        ax.plot([r["wall"] for r in front], [max(r["error"], 1e-5) for r in front], "k--", lw=1, label="Pareto front")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time (s), 2 threads")
        ax.set_ylabel(pts[0]["measure"])
        ax.set_title(sc)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.outdir, "bench_error.png"), dpi=110)
    print("table, data and plot in", args.outdir)


if __name__ == "__main__":
    sys.exit(main())
