#!/usr/bin/env python3
"""Error against run time and against shapes kept (log-log) of the SRMS
three-body models, from mbsweep's NAME.json of examples/srms_comparison: one line per family
(non-augmented, augmented, Craig-Bampton, residual flexibility) through its
modal cuts, one column per gated signal, the truth's run time as a vertical
line (issue 7 item 1, issue 15 item 3).

usage: plot_srms_work_precision.py STUDY.json OUT.png"""
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


FAMILIES = (("nonaugmented", dict(color="tab:red", marker="o", ls="--")),
            ("augmented", dict(color="tab:blue", marker="s", ls="-")),
            ("craig_bampton", dict(color="tab:green", marker="^", ls="-.")),
            ("residual_flexibility", dict(color="tab:orange", marker="v", ls=":")))


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        report = json.load(f)
    signals = ["payload rotation", "payload position", "E displacement", "W displacement"]
    fig, axes = plt.subplots(2, 4, figsize=(16, 8))
    for col, sig in enumerate(signals):
        for row, (key, xlabel) in enumerate((("wall_seconds", "run time (s)"),
                                            ("modes_total", "shapes kept (upper + lower)"))):
            ax = axes[row, col]
            for model, style in FAMILIES:
                runs = sorted((r for r in report["runs"] if r["model"] == model), key=lambda r: r["cut_hz"])
                if not runs:
                    continue
                x = [r[key] for r in runs]
                y = [r["error"][sig] for r in runs]
                ax.loglog(x, y, label=model.replace("_", " "), **style)
                for r, xi, yi in zip(runs, x, y):
                    ax.annotate(f'{r["cut_hz"]:.0f} Hz', (xi, yi), textcoords="offset points", xytext=(4, 4),
                                fontsize=7)
            if row == 0:
                ax.axvline(report["reference"]["wall_seconds"], color="k", lw=0.8, ls=":", label="truth run time")
                ax.set_title(sig)
            ax.set_xlabel(xlabel)
            ax.grid(True, which="both", alpha=0.3)
        axes[0, 0].set_ylabel("error against the truth")
        axes[1, 0].set_ylabel("error against the truth")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f'{report["title"]}: error against run time and against shapes kept', fontsize=11)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
