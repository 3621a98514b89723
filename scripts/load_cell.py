#!/usr/bin/python3
"""What a load cell on a block read: a `block_force` probe's statistics.

Usage: load_cell.py RUN_DIR [--probe NAME] [--from T0] [--to T1] [--filter TAU] [--segment S]

For Fx and Fz over [T0, T1] (s): the mean and standard deviation of the raw
load; the load through an exponential filter of time constant TAU (s, as
Bullet integrates it with `rigid.load_filter_time`; default 0.02), its
standard deviation and its largest excursion from its mean; and the standard
deviation of the raw and of the filtered load in the bands below 1 Hz, 1-5,
5-20, 20-100 and above 100 Hz (a Welch estimate over Hann segments of S s,
half overlapping; default 1). Below 20 Hz lie the flow's scales; in the
shipped cases 20-100 Hz is the weakly compressible water's sound
(docs/validation.md, "The filtered load's own record").
"""
import argparse
import json
import os
import sys

import numpy as np
from tabulate import tabulate

EDGES = (0.0, 1.0, 5.0, 20.0, 100.0, np.inf)


def exponential_filter(x, dt, tau):
    """The coupling's low-pass: y += a (x - y) each step, a = 1 - exp(-dt/tau), from y = x[0]."""
    if tau <= 0:
        return x.copy()
    a = 1.0 - np.exp(-dt / tau)
    y = np.empty_like(x)
    v = x[0]
    for k, xk in enumerate(x):
        v += a * (xk - v)
        y[k] = v
    return y


def band_stds(x, dt, segment, edges=EDGES):
    """The standard deviation of x in each band [edges[k], edges[k+1]) Hz; their squares add up to x's variance."""
    x = x - x.mean()
    n = min(len(x), int(round(segment / dt)))
    w = np.hanning(n)
    power = sum(np.abs(np.fft.rfft(w * x[s:s + n])) ** 2 for s in range(0, len(x) - n + 1, max(1, n // 2)))
    f = np.fft.rfftfreq(n, dt)
    if power.sum() == 0:  # a constant load
        return [0.0] * (len(edges) - 1)
    share = power / power.sum()
    return [float(np.sqrt(x.var() * share[(f >= lo) & (f < hi)].sum())) for lo, hi in zip(edges[:-1], edges[1:])]


def statistics(times, loads, t0, t1, tau, segment):
    """{component: {...}} of the series (times, loads[k] = [Fx, Fz]) over [t0, t1]."""
    times, loads = np.asarray(times, float), np.asarray(loads, float)
    if len(times) < 2:
        raise ValueError(f"the load cell has {len(times)} sample(s): too few for statistics")
    dt = (times[-1] - times[0]) / (len(times) - 1)
    inside = (times >= t0) & (times <= t1)
    if inside.sum() < 2:
        raise ValueError(f"fewer than two samples in [{t0}, {t1}] s (the series covers {times[0]:g}-{times[-1]:g} s)")
    out = {}
    for c, name in enumerate(("Fx", "Fz")):
        filtered = exponential_filter(loads[:, c], dt, tau)[inside]
        raw = loads[inside, c]
        out[name] = {"mean": float(raw.mean()), "std": float(raw.std()), "filtered_std": float(filtered.std()),
                     "filtered_excursion": float(np.abs(filtered - filtered.mean()).max()),
                     "bands_raw": band_stds(raw, dt, segment), "bands_filtered": band_stds(filtered, dt, segment)}
    return out


def probe_series(run_dir, name):
    with open(os.path.join(run_dir, "summary.json")) as f:
        probes = json.load(f).get("probes", [])
    cells = [p for p in probes if p["quantity"] == "block_force" and (name is None or p["name"] == name)]
    if not cells:
        have = ", ".join(f"{p['name']} ({p['quantity']})" for p in probes) or "none"
        raise ValueError(f"{run_dir}/summary.json has no block_force probe{' named ' + name if name else ''} "
                         f"(probes: {have})")
    series = cells[0]["series"]
    return [s[0] for s in series], [s[1] for s in series]


def main(argv):
    p = argparse.ArgumentParser(prog="load_cell.py", description=__doc__.split("\n")[0])
    p.add_argument("run_dir")
    p.add_argument("--probe", help="the probe's name (default: the first block_force probe)")
    p.add_argument("--from", dest="t0", type=float, default=-np.inf)
    p.add_argument("--to", dest="t1", type=float, default=np.inf)
    p.add_argument("--filter", type=float, default=0.02, help="time constant of the exponential filter, s")
    p.add_argument("--segment", type=float, default=1.0, help="Welch segment, s")
    a = p.parse_args(argv)
    try:
        times, loads = probe_series(a.run_dir, a.probe)
        stats = statistics(times, loads, a.t0, a.t1, a.filter, a.segment)
    except (OSError, ValueError) as e:
        print(f"load_cell.py: {e}", file=sys.stderr)
        return 2
    bands = [f"{lo:g}-{hi:g} Hz" for lo, hi in zip(EDGES[:-1], EDGES[1:])]
    rows = [[c, s["mean"], s["std"], s["filtered_std"], s["filtered_excursion"],
             ", ".join(f"{v:.2f}" for v in s["bands_raw"]), ", ".join(f"{v:.2f}" for v in s["bands_filtered"])]
            for c, s in stats.items()]
    print(tabulate(rows, headers=["", "mean (N/m)", "std", f"std, filtered {a.filter:g} s", "largest excursion",
                                  "raw std by band (" + ", ".join(bands) + ")", "filtered std by band"],
                   floatfmt=".2f", tablefmt="github"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
