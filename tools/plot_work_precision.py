#!/usr/bin/env python3
"""Work-precision plot of an mbsweep CSV: error against run time, log-log.

    plot_work_precision.py SWEEP.csv OUT.png [--title TEXT]

One line per (variant, integrator), its points ordered by run time; one colour
map per variant family (the variant's name in the sweep file), shaded by the
variant's place in it (e.g. modes kept); marker by integrator. Runs that stopped early, or whose error is zero
or missing, are left out (listed on stderr)."""
import argparse
import csv
import os
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        sys.exit(f"plot_work_precision.py: error: matplotlib is not available ({e})")
    with open(a.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_work_precision.py: error: {a.csv} has no rows")
    series, skipped, family = {}, [], {}
    for r in rows:
        err = r.get("error", "")
        ok = r.get("complete") == "1" and err not in ("", "nan") and float(err) > 0
        if not ok:
            skipped.append(f"{r['variant']} {r['method']}")
            continue
        series.setdefault((r["variant"], r["method"]), []).append((float(r["wall_median_s"]), float(err)))
        family[r["variant"]] = r.get("family") or r["variant"].split(" ")[0]  # older CSVs: the first word
    variants = list(dict.fromkeys(k[0] for k in series))
    families = list(dict.fromkeys(family[v] for v in variants))
    methods = list(dict.fromkeys(k[1] for k in series))
    markers = "os^vD<>px*h"
    maps = ["Blues", "Oranges", "Greens", "Purples", "Reds", "Greys"]

    def colour(v):  # darker = later in its family
        members = [x for x in variants if family[x] == family[v]]
        cmap = plt.get_cmap(maps[families.index(family[v]) % len(maps)])
        return cmap(0.35 + 0.65 * members.index(v) / max(1, len(members) - 1))
    fig, ax = plt.subplots(figsize=(9, 6.5))
    for (v, m), pts in series.items():
        pts.sort()
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker=markers[methods.index(m) % len(markers)],
                  color=colour(v), lw=1, ms=5, label=f"{v}, {m}")
    ax.set_xlabel("run time [s] (median of repeats)")
    ax.set_ylabel("error (max |x - x_ref| / max |x_ref|)")
    ax.set_title(a.title or os.path.basename(a.csv))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6, ncol=2 if len(series) > 12 else 1, loc="best")
    fig.tight_layout()
    tmp = a.png + f".tmp-{os.getpid()}.png"
    fig.savefig(tmp, dpi=130)
    os.replace(tmp, a.png)  # written under a temporary name, renamed when complete
    if skipped:
        print(f"plot_work_precision.py: left out (stopped early or zero error): {', '.join(skipped)}", file=sys.stderr)


if __name__ == "__main__":
    main()
