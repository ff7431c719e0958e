#!/usr/bin/python3
"""CPU time and peak memory per rank of the SLEPc backend against CHOLMOD for
plain, Craig-Bampton and residual-flexibility sets (issue 18), from the JSON
lines of slepc_bench.py:

    tools/bench/slepc_bench.py --sizes 400k --requests modes20 cb20 rf20 --json runs.jsonl
    tools/bench/plot_slepc_ritz.py runs.jsonl out.png

Grouped bars per request: CHOLMOD, SLEPc on 1 rank, SLEPc on 2 ranks (for 2
ranks the larger of the two ranks' figures, rank 0's as a dot)."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CASES = [("cholmod", 1, "CHOLMOD"), ("slepc", 1, "SLEPc, 1 rank"), ("slepc", 2, "SLEPc, 2 ranks")]


def main(path, out):
    runs = [json.loads(line) for line in open(path) if line.strip()]
    requests = [r for r in ("modes20", "cb20", "rf20") if any(x["request"] == r for x in runs)]
    size = runs[0]["size"]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    width = 0.27
    for k, (backend, ranks, label) in enumerate(CASES):
        for ax, field, unit in ((axes[0], 1, "CPU s per rank"), (axes[1], 0, "peak MiB per rank")):
            xs, ys, zero = [], [], []
            for i, req in enumerate(requests):
                hit = [x for x in runs if x["request"] == req and x["backend"] == backend and x["ranks"] == ranks]
                if not hit:
                    continue
                per_rank = hit[-1]["per_rank"]
                xs.append(i + (k - 1) * width)
                ys.append(max(p[field] for p in per_rank))
                zero.append(per_rank[0][field])
            ax.bar(xs, ys, width, label=label)
            if ranks > 1:
                ax.plot(xs, zero, "k.", label="rank 0" if field == 1 else None)
            ax.set_ylabel(unit)
    for ax in axes:
        ax.set_xticks(range(len(requests)))
        ax.set_xticklabels(requests)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle(f"SRMS shell tube, {size} DOFs: 20 modes, Craig-Bampton (+6 constraint modes), "
                 "residual flexibility (+6 shapes)", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
