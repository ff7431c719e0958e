#!/usr/bin/env python3
"""Plot of the SRMS Example 2 first-order study (the paper's Figs. 5 and 6):
the upper arm's y deflection at E with and without the first-order terms, one
panel per case, with the relative RMS difference in the panel title.

usage: plot_first_order.py HISTORIES.csv STUDY.json OUT.png
(both written by mbsweep from examples/first_order/first-order.yaml: columns
"CASE/VARIANT:SIGNAL:COLUMN", variants on, off and noise_floor; the JSON's runs
carry each run's error against the case's "on" run and its summaries.)"""
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

SIGNAL = "y at E"


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    path, summary_path, out = sys.argv[1:4]
    with open(path) as f:
        f.readline()
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=2, ndmin=2)
    with open(summary_path) as f:
        study = json.load(f)
    col = {name.rsplit(":", 2)[0]: k for k, name in enumerate(header) if name.endswith(":" + SIGNAL + ":y")}
    runs = {(r["case"], r["model"]): r for r in study["runs"]}
    cases = []
    for r in study["runs"]:
        if r["case"] not in cases:
            cases.append(r["case"])
    t = data[:, 0]
    fig, axes = plt.subplots(len(cases), 1, figsize=(9, 3.2 * len(cases)), squeeze=False)
    for ax, case in zip(axes[:, 0], cases):
        on, off, noise = runs[(case, "on")], runs[(case, "off")], runs[(case, "noise_floor")]
        ax.plot(t, data[:, col[case + "/on"]] * 12, color="tab:blue", lw=1.2, label="first-order terms on")
        ax.plot(t, data[:, col[case + "/off"]] * 12, color="tab:red", lw=1.0, ls="--", label="first-order terms off")
        ax.set_title(f"{case} torques: base turns {on['summary']['base turn']:.0f} deg, "
                     f"elbow {on['summary']['elbow']:.0f} deg; relative RMS difference {off['error'][SIGNAL]:.3g} "
                     f"(noise {noise['error'][SIGNAL]:.1g})", fontsize=9)
        ax.set_ylabel("upper arm y deflection at E [in]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle(f"{study['title']}, both with second-order terms and geometric stiffening", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110, format="png")


if __name__ == "__main__":
    main()
