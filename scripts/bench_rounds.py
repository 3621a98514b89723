#!/usr/bin/python3
"""Runs emps_bench binaries interleaved, round after round, and reports each
one's best and median throughput and its 2-thread speed-up.

The VM's speed drifts within minutes (docs/benchmarks.md): figures of two
builds compare only when they are timed in the same rounds, and a speed-up
only when both thread counts are timed seconds apart.

Usage: bench_rounds.py ROUNDS FILTER BENCH [BENCH ...]
  e.g. bench_rounds.py 8 'DamBreak|DropJet' build/bench/emps_bench /tmp/old/emps_bench
"""
import csv
import io
import statistics
import subprocess
import sys
from collections import defaultdict


def one_round(binary, pattern):
    """{(scene, threads): (seconds per step, particles)} from one run of binary."""
    out = subprocess.run([binary, f"--benchmark_filter={pattern}", "--benchmark_format=csv"],
                         check=True, capture_output=True, text=True).stdout
    rows = list(csv.reader(io.StringIO(out)))
    header = rows[0]
    at = {name: k for k, name in enumerate(header)}
    found = {}
    for row in rows[1:]:
        scene, threads = row[0].split("/")[:2]
        unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[row[at["time_unit"]]]
        found[(scene, int(threads))] = (float(row[at["real_time"]]) * unit, float(row[at["particles"]]))
    return found


def main(rounds, pattern, binaries):
    times = {b: defaultdict(list) for b in binaries}
    particles = {}
    for r in range(rounds):
        for b in binaries:
            for key, (t, n) in one_round(b, pattern).items():
                times[b][key].append(t)
                particles[key[0]] = n
        print(f"round {r + 1} of {rounds} done", file=sys.stderr)
    print("| binary | scene | 1 thread best / median | 2 threads best / median | speed-up best/best | median of rounds |")
    print("| --- | --- | --- | --- | --- | --- |")
    for b in binaries:
        for scene in sorted({s for s, _ in times[b]}):
            one, two = times[b][(scene, 1)], times[b][(scene, 2)]
            n = particles[scene]
            rate = lambda t: f"{n / t / 1e6:.2f}e6"  # noqa: E731
            ratios = [a / c for a, c in zip(one, two)]
            print(f"| {b} | {scene} | {rate(min(one))} / {rate(statistics.median(one))} | "
                  f"{rate(min(two))} / {rate(statistics.median(two))} | {min(one) / min(two):.2f} | "
                  f"{statistics.median(ratios):.2f} ({min(ratios):.2f}-{max(ratios):.2f}) |")


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(int(sys.argv[1]), sys.argv[2], sys.argv[3:])
