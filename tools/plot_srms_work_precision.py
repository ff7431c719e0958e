#!/usr/bin/env python3
"""Error against run time (log-log) of the SRMS three-body models, from
srms_compare's comparison.json: one line per model (non-augmented,
augmented) through its modal cuts, one panel per gated signal, the truth's
run time as a vertical line (issue 7 item 1 for the SRMS scenes).

usage: plot_srms_work_precision.py COMPARISON.json OUT.png"""
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        report = json.load(f)
    signals = ["payload rotation", "payload position", "E displacement", "W displacement"]
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.2))
    for ax, sig in zip(axes, signals):
        for model, style in (("nonaugmented", dict(color="tab:red", marker="o", ls="--")),
                             ("augmented", dict(color="tab:blue", marker="s", ls="-"))):
            runs = sorted((r for r in report["runs"] if r["model"] == model), key=lambda r: r["cut_hz"])
            x = [r["wall_seconds"] for r in runs]
            y = [r["error"][sig] for r in runs]
            ax.loglog(x, y, label=model, **style)
            for r, xi, yi in zip(runs, x, y):
                ax.annotate(f'{r["cut_hz"]:.0f} Hz', (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.axvline(report["truth"]["wall_seconds"], color="k", lw=0.8, ls=":", label="truth run time")
        ax.set_title(sig)
        ax.set_xlabel("run time (s)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("error against the truth")
    axes[0].legend(fontsize=8)
    fig.suptitle(f'SRMS locked joints, {report["label"]} links, {report["t_end"]} s: error against run time', fontsize=11)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
