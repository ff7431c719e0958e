#!/usr/bin/env python3
"""Cost of one right-hand-side evaluation against modes and against bodies
(issue 12, item 4), from mb_bench's Google Benchmark JSON:

    mb_bench --benchmark_filter=BM_Algorithm --benchmark_repetitions=5 \\
        --benchmark_out=mb.json --benchmark_out_format=json
    plot_mb_bench.py mb.json out.png

Log-log, the median CPU time of each case, one line per algorithm, with the
slope of a least-squares fit over the larger half of each sweep (the order of
the cost there: 1 = linear)."""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NAMES = {0: "composite (reference)", 1: "articulated (default)"}


def load(path):
    runs = json.load(open(path))["benchmarks"]
    out = {}
    for r in runs:
        if r.get("run_type") == "aggregate" and r.get("aggregate_name") != "median":
            continue
        name = r["run_name"] if "run_name" in r else r["name"]
        parts = name.split("/")
        if not parts[0].startswith("BM_Algorithm"):
            continue
        size = int(parts[1].split(":")[1])
        alg = int(parts[2].split(":")[1])
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[r["time_unit"]]
        key = (parts[0], alg)
        out.setdefault(key, {}).setdefault(size, []).append(r["cpu_time"] * scale)
    return {k: sorted((s, sorted(v)[len(v) // 2]) for s, v in d.items()) for k, d in out.items()}


def slope(points):
    pts = points[len(points) // 2:] if len(points) > 3 else points
    xs = [math.log(p[0]) for p in pts]
    ys = [math.log(p[1]) for p in pts]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def main():
    data = load(sys.argv[1])
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, bench, xlabel, title in [
        (axes[0], "BM_AlgorithmModes", "modes NM (one body)", "one flexible body, every term"),
        (axes[1], "BM_AlgorithmChain", "bodies NB (5 modes each)", "chain of flexible bodies, every term"),
    ]:
        for alg in (0, 1):
            pts = data.get((bench, alg))
            if not pts:
                continue
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"{NAMES[alg]}: slope {slope(pts):.2f}")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("CPU time per evaluation [us]")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)
    for k, pts in sorted(data.items()):
        print(k[0], NAMES[k[1]], " ".join(f"{s}:{t:.3g}" for s, t in pts), f"slope {slope(pts):.2f}")


if __name__ == "__main__":
    main()
