#!/usr/bin/python3
"""Runs emps_bench binaries interleaved, round after round, and reports each
one's best and median throughput and its 2-thread speed-up.

The VM's speed drifts within minutes (docs/benchmarks.md): figures of two
builds compare only when they are timed in the same rounds, and a speed-up
only when both thread counts are timed seconds apart.

The two vCPUs of the VM do not always run at the same speed (in session 7
one ran 1.47x slower than the other for a while, then they swapped), and
then no code reaches a speed-up of 2 over the faster one. With --cores, each round also times the
1-thread runs pinned to each CPU in turn (taskset), and the table gives each
CPU's throughput and the parallel efficiency: the 2-thread throughput over
the sum of the two CPUs' 1-thread throughputs. On two equal cores, twice the
efficiency is the speed-up.

Usage: bench_rounds.py [--cores] ROUNDS FILTER BENCH [BENCH ...]
  e.g. bench_rounds.py 8 'DamBreak|DropJet' build/bench/emps_bench /tmp/old/emps_bench
"""
import csv
import io
import statistics
import subprocess
import sys
from collections import defaultdict


def one_round(binary, pattern, cpu=None):
    """{(scene, threads): (seconds per step, particles)} from one run of binary,
    pinned to one CPU if cpu is given."""
    pin = [] if cpu is None else ["taskset", "-c", str(cpu)]
    out = subprocess.run(pin + [binary, f"--benchmark_filter={pattern}", "--benchmark_format=csv"],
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


def main(rounds, pattern, binaries, cores):
    times = {b: defaultdict(list) for b in binaries}
    pinned = {b: defaultdict(list) for b in binaries}  # (scene, cpu): seconds per 1-thread step
    particles = {}
    for r in range(rounds):
        for b in binaries:
            for key, (t, n) in one_round(b, pattern).items():
                times[b][key].append(t)
                particles[key[0]] = n
            for cpu in cores:
                for (scene, threads), (t, _) in one_round(b, f"({pattern})/1/", cpu).items():
                    pinned[b][(scene, cpu)].append(t)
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
    if not cores:
        return
    print()
    print("| binary | scene | " + " | ".join(f"CPU {c} alone, 1 thread median" for c in cores) +
          " | efficiency, median of rounds | 2 x efficiency |")
    print("| --- | --- | " + " | ".join("---" for _ in cores) + " | --- | --- |")
    for b in binaries:
        for scene in sorted({s for s, _ in times[b]}):
            n = particles[scene]
            per_cpu = [pinned[b][(scene, c)] for c in cores]
            eff = [(1 / two) / sum(1 / rounds_[k] for rounds_ in per_cpu)
                   for k, two in enumerate(times[b][(scene, 2)])]
            med = statistics.median(eff)
            print(f"| {b} | {scene} | " + " | ".join(f"{n / statistics.median(t) / 1e6:.2f}e6" for t in per_cpu) +
                  f" | {med:.3f} ({min(eff):.3f}-{max(eff):.3f}) | {2 * med:.2f} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    cores = []
    if args[:1] == ["--cores"]:
        args, cores = args[1:], [0, 1]
    if len(args) < 3:
        sys.exit(__doc__)
    main(int(args[0]), args[1], args[2:], cores)
