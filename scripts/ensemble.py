#!/usr/bin/python3
"""Runs an ensemble of one case and tabulates its spread (`./emps ensemble`).

Usage: ensemble.py EMPS_CLI CASE --members N [--out DIR] [--jitter J] [RUN OPTIONS]
       ensemble.py --table DIR        (tabulate and plot a finished ensemble again)

Member 0 is the case unchanged; member k >= 1 starts with every fluid particle
moved by a random vector of length J spacings (seed k; case keys
perturbation.jitter and perturbation.seed). The members run side by side, one
OpenMP thread each, as many at a time as there are cores, each in
DIR/member_K/. A member with a checkpoint is resumed (the run refuses a
checkpoint of another case). Writes DIR/ensemble.json, ensemble.md and
ensemble.png.
"""
import argparse
import json
import math
import os
import sys
import time
import tomllib
from concurrent.futures import ThreadPoolExecutor, as_completed

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from runs import run_case  # noqa: E402
from tabulate import tabulate  # noqa: E402

# The surface spread is judged where the paper calls the tailwater flat (issue 3).
FLAT_REACH = (0.3, 0.7)


def member_dir(top, k):
    return os.path.join(top, f"member_{k}")


def run_member(cli, case, top, k, jitter, options):
    extra = ["--set", f"perturbation.jitter={jitter}", "--set", f"perturbation.seed={k}"] if k > 0 else []
    start = time.monotonic()
    rc = run_case(cli, case, member_dir(top, k), [*options, *extra])
    return k, rc, time.monotonic() - start


def run_all(cli, case, top, members, jitter, options):
    workers = min(members, os.cpu_count() or 1)
    print(f"ensemble: {members} members of {case} in {top}, {workers} at a time, jitter {jitter} d", flush=True)
    done, times = 0, []
    with ThreadPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(run_member, cli, case, top, k, jitter, options) for k in range(members)]
        for f in as_completed(futures):
            k, rc, seconds = f.result()
            done += 1
            times.append(seconds)
            left = math.ceil((members - done) / workers) * (sum(times) / len(times))
            state = "ok" if rc == 0 else f"exit {rc} (see {member_dir(top, k)}/log.txt)"
            print(f"ensemble: member {k} {state} after {seconds:.0f} s; {done}/{members} done, "
                  f"about {left:.0f} s left", flush=True)


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def load_members(top):
    members = []
    k = 0
    while os.path.isdir(member_dir(top, k)):
        path = os.path.join(member_dir(top, k), "summary.json")
        if os.path.exists(path):
            with open(path) as f:
                members.append((k, json.load(f)))
        k += 1
    if not members:
        sys.exit(f"ensemble: no member summary.json in {top}")
    return members


def surface_spread(members):
    """Largest max - min over the members of the mean surface, and the mean surface."""
    profiles = [np.array(s["surface_profile"]) for _, s in members if s.get("surface_profile")]
    if len(profiles) != len(members):
        return None, None
    x = profiles[0][:, 0]
    if any(p.shape != profiles[0].shape or not np.allclose(p[:, 0], x) for p in profiles):
        return None, None
    z = np.array([p[:, 1] for p in profiles])
    reach = (x > FLAT_REACH[0]) & (x < FLAT_REACH[1])
    return float(np.max(z.max(axis=0)[reach] - z.min(axis=0)[reach])), (x, z)


def statistics(members):
    keys = []
    for _, s in members:
        keys += [k for k, v in s.items() if (is_number(v) or v is None) and k not in keys]
    out = {}
    for key in keys:
        values = [s.get(key) for _, s in members]
        present = np.array([v for v in values if is_number(v)], dtype=float)
        if present.size == 0:
            continue
        out[key] = {"mean": float(present.mean()),
                    "std": float(present.std(ddof=1)) if present.size > 1 else 0.0,
                    "min": float(present.min()), "max": float(present.max()),
                    "spread": float(present.max() - present.min()),
                    "values": values, "missing": len(values) - int(present.size)}
    return out


def plot(top, members, profiles, stats):
    fig, axes = plt.subplots(1, 2 if profiles else 1, figsize=(12 if profiles else 6, 4.5), squeeze=False)
    ax = axes[0][0]
    names = [k for k, v in stats.items() if abs(v["mean"]) > 0 and v["missing"] == 0 and k != "members"]
    for row, key in enumerate(names):
        rel = [100 * (v / stats[key]["mean"] - 1) for v in stats[key]["values"]]
        ax.plot(rel, [row] * len(rel), "o", ms=4, color="tab:blue", alpha=0.7)
    ax.set_yticks(range(len(names)), names, fontsize=7)
    ax.axvline(0, color="k", lw=0.5)
    ax.set_xlabel("member value / ensemble mean - 1 (%)")
    ax.set_title(f"{len(members)} members: spread of each scalar result", fontsize=9)
    if profiles:
        x, z = profiles
        ax = axes[0][1]
        for (k, s), zk in zip(members, z):
            line, = ax.plot(100 * x, 100 * zk, lw=1, label=f"member {k}")
            for name, mark in (("roller", "o"), ("corner_eddy", "s")):
                if is_number(s.get(f"{name}_x")):
                    ax.plot(100 * s[f"{name}_x"], 100 * s[f"{name}_z"], mark, color=line.get_color(), ms=6, mfc="none")
        ax.set_xlabel("x (cm)")
        ax.set_ylabel("z (cm)")
        ax.set_title("mean surfaces; eddy centres: o roller, \u25a1 corner eddy", fontsize=9)
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(top, "ensemble.png"), dpi=120)
    plt.close(fig)


def table(top):
    members = load_members(top)
    stats = statistics(members)
    spread, profiles = surface_spread(members)
    result = dict(stats)
    command = os.path.join(top, "command.json")
    if os.path.exists(command):
        with open(command) as f:
            result["command"] = json.load(f)
    result["members"] = [{"member": k, "dir": f"member_{k}", "status": s.get("status")} for k, s in members]
    if spread is not None:
        result["surface_spread"] = {"reach": list(FLAT_REACH), "max_minus_min": spread}
    with open(os.path.join(top, "ensemble.json"), "w") as f:
        json.dump(result, f, indent=1)
    rows = [[k, f"{v['mean']:.6g}", f"{v['std']:.3g}", f"{v['min']:.6g}", f"{v['max']:.6g}", f"{v['spread']:.3g}",
             v["missing"]] for k, v in stats.items()]
    text = tabulate(rows, headers=["result", "mean", "std", "min", "max", "max - min", "missing"], tablefmt="github")
    with open(os.path.join(top, "ensemble.md"), "w") as f:
        f.write(f"# Ensemble of {len(members)} members ({top})\n\n")
        f.write(f"Statuses: {', '.join(str(m['status']) for m in result['members'])}. std with ddof = 1.\n\n")
        f.write(text + "\n")
        if spread is not None:
            f.write(f"\nMean surface over x = {FLAT_REACH[0]}-{FLAT_REACH[1]} m: largest max - min over the members "
                    f"{1000 * spread:.2f} mm.\n")
    plot(top, members, profiles, stats)
    print(open(os.path.join(top, "ensemble.md")).read())


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--table":
        table(sys.argv[2])
        return
    p = argparse.ArgumentParser(prog="emps ensemble", description=__doc__.split("\n")[0])
    p.add_argument("cli")
    p.add_argument("case")
    p.add_argument("--members", type=int, required=True)
    p.add_argument("--out")
    p.add_argument("--jitter", type=float, default=1e-6, help="displacement of member k >= 1, in spacings")
    args, options = p.parse_known_args()
    if args.members < 1:
        p.error("--members must be >= 1")
    if "--resume" in options:
        p.error("--resume is implied: members with a checkpoint are resumed")
    with open(args.case, "rb") as f:
        name = tomllib.load(f)["name"]
    top = args.out or os.path.join("out", f"ensemble_{name}")
    os.makedirs(top, exist_ok=True)
    with open(os.path.join(top, "command.json"), "w") as f:
        json.dump({"case": args.case, "members": args.members, "jitter": args.jitter, "options": options}, f)
    run_all(args.cli, args.case, top, args.members, args.jitter, options)
    table(top)


if __name__ == "__main__":
    main()
