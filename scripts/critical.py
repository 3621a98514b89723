#!/usr/bin/python3
"""Finds the value of one case key at which a block first moves (`./emps critical`).

Usage: critical.py EMPS_CLI CASE --vary KEY --from A --to B [--block N]
                   [--criterion first_motion|dislodged] [--tolerance REL] [--out DIR] [-- RUN OPTIONS]

The outcome must differ at A and B (the bracket). Each round runs the two
points that split the bracket in thirds, side by side (one OpenMP thread
each), and keeps the third where the outcome changes, until the bracket is
narrower than REL times its midpoint. Every run stays in DIR/KEY=V/ (default
out/critical_<case>_<KEY>); a finished one is read again, an interrupted one
resumed. An outcome that changes more than once along the values run is
reported as non-monotone, not hidden (a change between two runs is not
seen: the search reports what its runs show). Writes DIR/critical.json, critical.md and
critical.png.
"""
import argparse
import json
import os
import sys
import tomllib
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from runs import run_case  # noqa: E402
from tabulate import tabulate  # noqa: E402

INDICATORS = ("approach_velocity", "top_velocity", "isbash_c", "mobility", "mean_drag", "peak_drag", "mean_lift",
              "peak_lift", "first_motion_time", "max_displacement")


def label(v):
    return f"{v:.6g}"


def changes(points):
    """The neighbouring pairs (sorted by value) whose outcomes differ."""
    pts = sorted(points.items())
    return [(a, b) for (a, oa), (b, ob) in zip(pts, pts[1:]) if oa != ob]


def search(outcomes, lo, hi, tolerance):
    """Bracket and trisection. outcomes(values) -> list of booleans (True: moved).

    Returns (points, bracket or None, monotone): every value run with its
    outcome, the final bracket [a, b] (outcomes differ at its ends), and
    whether the outcome changed only once along the values run.
    """
    points = dict(zip((lo, hi), outcomes([lo, hi])))
    if points[lo] == points[hi]:
        return points, None, True
    a, b = lo, hi
    # Relative to the midpoint; a threshold near zero stops at 1e-9 of the first bracket.
    while abs(b - a) > max(tolerance * abs(0.5 * (a + b)), 1e-9 * (hi - lo)):
        t1, t2 = a + (b - a) / 3, a + 2 * (b - a) / 3
        points.update(zip((t1, t2), outcomes([t1, t2])))
        a, b = changes({v: points[v] for v in (a, t1, t2, b)})[0]
    return points, [a, b], len(changes(points)) == 1


class Runner:
    """Runs of CASE with KEY=V, two at a time, kept and reused in DIR."""

    def __init__(self, cli, case, key, top, block, criterion, options):
        self.cli, self.case, self.key, self.top = cli, case, key, top
        self.block, self.criterion, self.options = block, criterion, options
        self.summaries = {}

    def folder(self, v):
        return os.path.join(self.top, f"{self.key.replace('*', 'all')}={label(v)}")

    def run(self, v):
        out = self.folder(v)
        path = os.path.join(out, "summary.json")
        done = os.path.exists(path) and json.load(open(path)).get("status") == "ok"
        if not done:
            run_case(self.cli, self.case, out, ["--set", f"{self.key}={label(v)}", *self.options])
        if not os.path.exists(path):
            sys.exit(f"critical: the run at {self.key} = {label(v)} wrote no summary (see {out}/log.txt)")
        with open(path) as f:
            s = json.load(f)
        if s["status"] != "ok":
            sys.exit(f"critical: the run at {self.key} = {label(v)} stopped: {s['status']} (see {out}/log.txt)")
        blocks = s.get("blocks", [])
        if self.block >= len(blocks):
            sys.exit(f"critical: the case has {len(blocks)} blocks, no block {self.block}")
        self.summaries[v] = s
        b = blocks[self.block]
        moved = b["dislodged"] if self.criterion == "dislodged" else b["first_motion_time"] is not None
        print(f"critical: {self.key} = {label(v)}: block {self.block} {'moved' if moved else 'stayed'}"
              f"{' (dislodged)' if b['dislodged'] else ''}", flush=True)
        return moved

    def outcomes(self, values):
        with ThreadPoolExecutor(max_workers=min(len(values), os.cpu_count() or 1)) as pool:
            return list(pool.map(self.run, values))


def report(top, args, runner, points, bracket, monotone):
    def indicators(v):
        if v is None:
            return None
        b = runner.summaries[v]["blocks"][args.block]
        return {"value": v, "dir": os.path.basename(runner.folder(v)), **{k: b.get(k) for k in INDICATORS}}

    still = [v for v, m in points.items() if not m]
    moved = [v for v, m in points.items() if m]
    # Nearest the threshold on each side: the bracket's ends.
    below = next((v for v in (bracket or []) if not points[v]), None)
    above = next((v for v in (bracket or []) if points[v]), None)
    result = {"case": args.case, "key": args.vary, "block": args.block, "criterion": args.criterion,
              "tolerance": args.tolerance, "options": args.options,
              "critical_value": 0.5 * sum(bracket) if bracket else None, "bracket": bracket, "monotone": monotone,
              "runs": [{"value": v, "moved": m, "dir": os.path.basename(runner.folder(v))} for v, m in sorted(points.items())],
              "last_without_motion": indicators(below), "first_with_motion": indicators(above)}
    if bracket is None:
        result["note"] = f"not bracketed: the block {'moved' if moved else 'stayed'} at both ends"
    elif not monotone:
        result["note"] = "non-monotone: the outcome changes more than once along the values run"
    with open(os.path.join(top, "critical.json"), "w") as f:
        json.dump(result, f, indent=1)
    rows = []
    for v, m in sorted(points.items()):
        b = runner.summaries[v]["blocks"][args.block]
        rows.append([label(v), "moved" if m else "stayed", b["dislodged"], b["first_motion_time"], b.get("approach_velocity"),
                     b.get("isbash_c"), b.get("mean_drag")])
    table = tabulate(rows, headers=[args.vary, "outcome", "dislodged", "first motion (s)", "approach U (m/s)", "Isbash C",
                                    "mean drag (N/m)"], tablefmt="github", floatfmt=".4g")
    with open(os.path.join(top, "critical.md"), "w") as f:
        f.write(f"# Critical {args.vary} for block {args.block} of {args.case} ({args.criterion})\n\n")
        if bracket:
            f.write(f"Critical value {label(result['critical_value'])}, bracket [{label(bracket[0])}, {label(bracket[1])}]"
                    f" (tolerance {args.tolerance:g}); monotone: {monotone}.\n\n")
        if "note" in result:
            f.write(f"**{result['note']}**\n\n")
        f.write(table + "\n")
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(still, [0] * len(still), "o", color="tab:gray", label="stayed")
    ax.plot(moved, [1] * len(moved), "o", color="tab:red", label="moved")
    if bracket:
        ax.axvspan(*bracket, color="tab:orange", alpha=0.3, label="bracket")
    ax.set_yticks([0, 1], ["stayed", "moved"])
    ax.set_ylim(-0.5, 1.5)
    ax.set_xlabel(args.vary)
    ax.set_title(f"block {args.block}: {args.criterion}", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(top, "critical.png"), dpi=120)
    plt.close(fig)
    print(open(os.path.join(top, "critical.md")).read())
    return result


def main(argv):
    p = argparse.ArgumentParser(prog="emps critical", description=__doc__.split("\n")[0])
    p.add_argument("cli")
    p.add_argument("case")
    p.add_argument("--vary", required=True)
    p.add_argument("--from", dest="lo", type=float, required=True)
    p.add_argument("--to", dest="hi", type=float, required=True)
    p.add_argument("--block", type=int, default=0)
    p.add_argument("--criterion", choices=["first_motion", "dislodged"], default="first_motion")
    p.add_argument("--tolerance", type=float, default=0.05, help="bracket width / critical value to stop at")
    p.add_argument("--out")
    if "--" in argv:
        k = argv.index("--")
        args, options = p.parse_args(argv[:k]), argv[k + 1:]
    else:
        args, options = p.parse_args(argv), []
    args.options = options
    if not args.tolerance > 0:
        p.error("--tolerance must be > 0")
    if args.lo == args.hi:
        p.error("--from and --to must differ")
    with open(args.case, "rb") as f:
        name = tomllib.load(f)["name"]
    top = args.out or os.path.join("out", f"critical_{name}_{args.vary.replace('*', 'all')}")
    os.makedirs(top, exist_ok=True)
    runner = Runner(args.cli, args.case, args.vary, top, args.block, args.criterion, options)
    points, bracket, monotone = search(runner.outcomes, min(args.lo, args.hi), max(args.lo, args.hi), args.tolerance)
    report(top, args, runner, points, bracket, monotone)
    return 0 if bracket else 4


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
