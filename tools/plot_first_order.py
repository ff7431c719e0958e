#!/usr/bin/env python3
"""Plot of the SRMS Example 2 first-order study (the paper's Figs. 5 and 6):
the upper arm's y deflection at E with and without the first-order terms, one
panel per case, with the relative RMS difference in the panel title.

usage: plot_first_order.py HISTORIES.csv FIRST_ORDER.json OUT.png
(both inputs are written by first_order_study.)"""
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    path, summary_path, out = sys.argv[1:4]
    with open(path) as f:
        f.readline()
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=2, ndmin=2)
    with open(summary_path) as f:
        summary = json.load(f)
    col = {name: k for k, name in enumerate(header)}
    cases = [h[:-3] for h in header if h.endswith(":on")]
    t = data[:, 0]
    fig, axes = plt.subplots(len(cases), 1, figsize=(9, 3.2 * len(cases)), squeeze=False)
    for ax, case in zip(axes[:, 0], cases):
        c = summary["cases"][case]
        on = c["first_order_on"]
        ax.plot(t, data[:, col[case + ":on"]] * 12, color="tab:blue", lw=1.2, label="first-order terms on")
        ax.plot(t, data[:, col[case + ":off"]] * 12, color="tab:red", lw=1.0, ls="--", label="first-order terms off")
        ax.set_title(f"{case} torques: base turns {on['base_turn_deg']:.0f} deg, elbow {on['elbow_max_deg']:.0f} deg; "
                     f"relative RMS difference {c['relative_rms_difference']:.3g} "
                     f"(noise {c['noise_floor']:.1g})", fontsize=9)
        ax.set_ylabel("upper arm y deflection at E [in]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    axes[-1, 0].set_xlabel("time [s]")
    stiff = summary.get("geometric_stiffness", "auto")
    both = ", both with second-order terms and geometric stiffening" if stiff == "on" else ""
    fig.suptitle(f"SRMS Example 2, with and without first-order modal terms (cut {summary['cut_hz']:g} Hz{both})",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110, format="png")


if __name__ == "__main__":
    main()
