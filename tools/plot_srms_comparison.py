#!/usr/bin/env python3
"""Plot of the SRMS locked-joint comparison (the paper's Fig. 4): the
payload's three Euler angles and its position, the inertial displacements of
E and W, and the rotation of the shoulder node S, for the one-body truth and
the non-augmented and augmented three-body models.

usage: plot_srms_comparison.py HISTORIES.csv OUT.png [LABEL]
(HISTORIES.csv: mbsweep's NAME-histories-CUT.csv of examples/srms_comparison,
columns "MODEL:SIGNAL:COLUMN", MODEL "reference" for the truth; a signal's
components are taken in column order.)"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    path, out = sys.argv[1], sys.argv[2]
    label = sys.argv[3] if len(sys.argv) > 3 else ""
    with open(path) as f:
        title = f.readline().lstrip("# ").strip()
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=2)
    # (model, signal) -> the signal's columns in order
    col = {}
    for k, name in enumerate(header[1:], start=1):
        model, sig, _ = name.rsplit(":", 2)
        col.setdefault((model, sig), []).append(k)
    t = data[:, 0]
    styles = {"reference": dict(color="k", lw=2.0, label="truth (one body)"),
              "nonaugmented": dict(color="tab:red", lw=1.2, ls="--", label="three bodies, non-augmented"),
              "augmented": dict(color="tab:blue", lw=1.2, ls=":", label="three bodies, augmented"),
              "craig_bampton": dict(color="tab:green", lw=1.0, ls="-.", label="three bodies, Craig-Bampton"),
              "residual_flexibility": dict(color="tab:orange", lw=1.0, ls=(0, (1, 2)),
                                           label="three bodies, free + residual flexibility")}
    panels = [("payload rotation", 0, "payload Euler angle 1 (deg)", 180 / np.pi),
              ("payload rotation", 1, "payload Euler angle 2 (deg)", 180 / np.pi),
              ("payload rotation", 2, "payload Euler angle 3 (deg)", 180 / np.pi),
              ("payload position", 0, "payload centre x (ft)", 1.0),
              ("payload position", 1, "payload centre y (ft)", 1.0),
              ("payload position", 2, "payload centre z (ft)", 1.0),
              ("E displacement", 1, "E displacement y (ft)", 1.0),
              ("W displacement", 1, "W displacement y (ft)", 1.0),
              ("S rotation", 2, "shoulder node S rotation z (deg)", 180 / np.pi)]
    fig, axes = plt.subplots(3, 3, figsize=(14, 10), sharex=True)
    for ax, (sig, comp, ylabel, scale) in zip(axes.flat, panels):
        for model, st in styles.items():
            if (model, sig) in col:
                ax.plot(t, scale * data[:, col[(model, sig)][comp]], **st)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    axes[0, 0].legend(fontsize=8, loc="best")
    fig.suptitle(f"SRMS arm, locked joints, 5 ft lbf about z at S for 0.2 s ({label} links)\n{title}", fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
