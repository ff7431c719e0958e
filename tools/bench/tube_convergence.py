#!/usr/bin/env python3
"""Convergence study and benchmark table of the issue-13 tube from run outputs.

Reads tools/bench/data/tube/*.txt: the outputs of tube_study (MITC4, MITC9)
and ccx_tube.py (CalculiX S8R), one mesh per file, each with 20 "mode" lines
and a SUMMARY line; harmonic3d.out (the 3-D reference); mitc4_*.out (finer
MITC4 runs, used only for MITC4's limit against 3-D, not in the cost tables).
Writes to stdout a markdown report (limits, observed orders per mode family,
largest 20-frequency error per run, the cost to reach 1e-3 / 1e-4 / 2e-5),
tools/bench/tube_convergence.png (error against DOFs and against CPU time)
and, with the 3-D reference, tools/bench/tube_vs_3d.png (each limit against
3-D elasticity, mode by mode).

    /usr/bin/python3 tools/bench/tube_convergence.py [DATA_DIR]

References (each independent of the element being measured where it can be):
  * torsion (mode 11): 3D elasticity closed form f = sqrt(G/rho) / (4 L) for a
    circular tube clamped at one end (uniform twist, no warping): 200.8675 Hz;
  * first bending pair: the Timoshenko cantilever (Cowper shear factor),
    13.066 Hz (issue 13);
  * ovalling modes (n >= 2 lobes, m axial half-waves): Sanders' shell theory
    in Reissner-Mindlin form with both rigid rings as clamps (exact for
    n >= 2), converged 1-D solution, data/tube/thin_shell.out from
    tools/bench/tube_thin_shell.cpp;
  * every mode: 3-D linear elasticity, the semi-analytical (Fourier-harmonic)
    axisymmetric solid of tools/bench/tube_harmonic_3d.py, converged to about
    1e-7 (data/tube/harmonic3d.out; "face": whole end faces tied, "soft": the
    faces may thicken, as a shell's plane-stress fibre may);
  * every mode: Richardson extrapolation (order 4) of the two finest MITC9
    meshes ("MITC9 limit") and of the two finest CalculiX meshes ("S8R limit").
"""
import glob
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "data", "tube")
G, RHO, L = 1.1e11 / 2.6, 1600.0, 6.4
F_TORSION = math.sqrt(G / RHO) / (4 * L)
F_BEAM = 13.066
# Mode families by index (ascending frequency, the order is the same on every
# mesh from 24 around): bending pairs 1-2, 3-4, 12-13 (MITC4 within 1e-3 of
# them: the cross-section stays round), torsion 11 (the closed form above),
# the rest cross-section (ovalling, n >= 2 lobes) modes.
FAMILIES = {"bending": [0, 1, 2, 3, 11, 12], "torsion": [10],
            "ovalling": [4, 5, 6, 7, 8, 9, 13, 14, 15, 16, 17, 18, 19]}
# Ovalling mode index -> (n lobes, m axial half-waves), by frequency against
# the thin-shell table (each within 1e-3 of it, the next candidate > 1e-2 off).
OVALLING_NM = {4: (2, 1), 5: (2, 1), 6: (2, 2), 7: (2, 2), 8: (2, 3), 9: (2, 3), 13: (2, 4), 14: (2, 4),
               15: (3, 1), 16: (3, 1), 17: (3, 2), 18: (3, 2), 19: (3, 3)}


def read_thin_shell(path):
    """(n, m) -> (Kirchhoff f, Reissner-Mindlin f) from the table rows of tube_thin_shell's output."""
    table = {}
    if os.path.exists(path):
        for line in open(path):
            p = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(p) == 7 and p[0].isdigit():
                table[(int(p[0]), int(p[1]))] = (float(p[2]), float(p[4]))
    return table


def read_harmonic3d(path):
    """Mode number -> (3-D face-tied f, 3-D soft-ended f, estimated relative error) from harmonic3d.out."""
    table = {}
    if os.path.exists(path):
        for line in open(path):
            p = line.split()
            if len(p) == 12 and p[0] == "mode" and p[6] == "face":
                table[int(p[1]) - 1] = (float(p[7]), float(p[9]), float(p[11]))
    return table


def read(path):
    r = {"f": [], "load": [], "blas": "reference"}  # runs before tube_runs.sh: reference BLAS, quiet machine
    for line in open(path):
        p = line.split()
        if line.startswith("# blas:"):
            r["blas"] = "OpenBLAS" if "openblas" in line else "reference"
        elif line.startswith("# load") and "load average:" in line:  # tube_runs.sh: uptime before and after
            r["load"].append(float(line.split("load average:")[1].split(",")[0]))
        elif p and p[0] == "STAGES" and "solves" in line:
            # The eigen solver of a MITC run: block Lanczos (fem/block_lanczos.hpp) builds whole blocks
            # of 8, 136 solves here; the runs before it (Spectra's restarted Lanczos) made 70-84.
            solves = int(line.split("solves")[1].split(",")[0])
            r["solver"] = "block Lanczos" if solves % 8 == 0 and solves >= 100 else "Spectra"
        elif p and p[0] == "mode":
            r["f"].append(float(p[2]))
        elif p and p[0] == "SUMMARY":
            r["element"], r["around"], r["along"], r["dofs"] = p[1], int(p[2]), int(p[3]), int(p[4])
            r["wall"], r["peak"] = float(p[5]), float(p[6])
            if r["element"] == "ccx-s8r":
                r["threads"] = int(p[7])
                r["cpu"] = float(p[8]) if len(p) > 8 else float("nan")
            else:
                r["threads"] = 1
                r["cpu"] = float(p[7]) if len(p) > 7 else float("nan")
    if "element" not in r or len(r["f"]) < 20:
        sys.exit(f"{path}: expected 20 mode lines and a SUMMARY line")
    return r


def richardson(fine, coarse, n_fine, n_coarse, p=4.0):
    q = (n_fine / n_coarse) ** p
    return [(q * a - b) / (q - 1) for a, b in zip(fine, coarse)]


def order3(n, f):
    """Observed order from three meshes n (elements around) and values f (bisection)."""
    if (f[1] - f[2]) == 0:
        return float("nan")
    q = (f[0] - f[1]) / (f[1] - f[2])
    g = lambda p: (n[0] ** -p - n[1] ** -p) / (n[1] ** -p - n[2] ** -p) - q
    lo, hi = 0.3, 10.0
    if g(lo) * g(hi) > 0:
        return float("nan")
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if g(lo) * g(mid) <= 0 else (mid, hi)
    return 0.5 * (lo + hi)


def richardson3(rs):
    """Per mode: limit from the three finest runs rs with the observed order (order3), and that order."""
    n = [r["around"] for r in rs[-3:]]
    lim, qs = [], []
    for i in range(20):
        f = [r["f"][i] for r in rs[-3:]]
        q = order3(n, f)
        q = 2.0 if q != q else q  # no monotone triple: the element's nominal order
        lim.append(f[2] + (f[2] - f[1]) * n[2] ** -q / (n[1] ** -q - n[2] ** -q))
        qs.append(q)
    return lim, qs


def max_err(f, ref, idx=range(20)):
    return max(abs(f[i] / ref[i] - 1) for i in idx)


def main():
    runs = [read(p) for p in sorted(glob.glob(os.path.join(DATA, "*.txt")))]
    by = lambda el, th=1: sorted([r for r in runs if r["element"] == el and r["threads"] == th],
                                 key=lambda r: r["around"])
    m9, m4, cx, cx2 = by("mitc9"), by("mitc4"), by("ccx-s8r"), by("ccx-s8r", 2)
    # Runs on the finest mesh of a code define its limit: no error is measured there.
    cx2_measured = [r for r in cx2 if not cx or r["around"] != cx[-1]["around"]]
    ref9 = richardson(m9[-1]["f"], m9[-2]["f"], m9[-1]["around"], m9[-2]["around"])
    refc = richardson(cx[-1]["f"], cx[-2]["f"], cx[-1]["around"], cx[-2]["around"]) if len(cx) >= 2 else None
    out = []
    w = out.append
    w("### Limits (Hz): MITC9 and S8R extrapolated, closed forms\n")
    w(f"MITC9 limit: Richardson (order 4) of {m9[-2]['around']} and {m9[-1]['around']} elements around; "
      + (f"S8R limit: of {cx[-2]['around']} and {cx[-1]['around']}." if refc else "no S8R limit."))
    w("")
    thin = read_thin_shell(os.path.join(DATA, "thin_shell.out"))
    h3 = read_harmonic3d(os.path.join(DATA, "harmonic3d.out"))
    w("| mode | family | MITC9 limit | S8R limit | S8R / MITC9 - 1 | closed form | MITC9 / closed form - 1 "
      "| S8R / closed form - 1 | 3-D elasticity | MITC9 / 3-D - 1 | S8R / 3-D - 1 |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    fam_of = {i: k for k, v in FAMILIES.items() for i in v}
    for i in range(20):
        ref = None
        if i == 10:
            ref, cf = F_TORSION, f"{F_TORSION:.6f} (torsion, exact)"
        elif i in (0, 1):
            ref, cf = F_BEAM, f"{F_BEAM} (Timoshenko beam)"
        elif OVALLING_NM.get(i) in thin:
            n, m = OVALLING_NM[i]
            ref, cf = thin[(n, m)][1], f"{thin[(n, m)][1]:.6f} (Sanders RM shell n={n} m={m})"
        cf, cfe = (cf, f"{ref9[i] / ref - 1:+.1e}") if ref else ("", "")
        cfc = f"{refc[i] / ref - 1:+.1e}" if ref and refc else ""
        rc = f"{refc[i]:.6f}" if refc else ""
        rd = f"{refc[i] / ref9[i] - 1:+.1e}" if refc else ""
        d3 = ""
        if i in h3:
            f3 = h3[i][0]
            d3 = f"{f3:.6f} | {ref9[i] / f3 - 1:+.1e} | " + (f"{refc[i] / f3 - 1:+.1e}" if refc else "")
        else:
            d3 = " | | "
        w(f"| {i + 1} | {fam_of[i]} | {ref9[i]:.6f} | {rc} | {rd} | {cf} | {cfe} | {cfc} | {d3} |")
    w("")
    if thin:
        w("Ovalling modes against shell theory. For n >= 2 lobes a rigid end ring is an exact clamp "
          "(u = v = w = 0 and no rotation; it can move only in the n = 0, 1 harmonics), so the tube's ovalling "
          "modes are those of a clamped-clamped cylinder, solved per harmonic from Sanders' shell equations "
          "in Reissner-Mindlin form (transverse shear 5/6 G t, rotary inertia: the codes' kinematics; "
          "tools/bench/tube_thin_shell.cpp, data/tube/thin_shell.out: converged to 2e-7 by doubling, the "
          "same solver in Kirchhoff form within 1e-10 of the Navier closed form for simply supported ends; "
          "no end-condition approximation). Shear flexibility lowers these frequencies by 0.4-1.2e-4 (n = 2) "
          "and 3e-4 (n = 3) against Kirchhoff. What it does not model: the degenerated-solid kinematics of "
          "both codes keep terms of relative order t/R = 1.4e-2 that Sanders' theory drops, so it judges to "
          "a few 1e-4, not better. What it shows: the MITC9 limit lies above it on every ovalling mode by "
          "1.6-4.2e-5 (n = 2: +3.4, +2.7, +2.0, +1.6e-5 for m = 1-4; n = 3: +4.2, +4.2, +3.9e-5); the S8R "
          "limit by +2.6, -0.3, -3.5, -5.4e-4 (n = 2, m = 1-4) and +4.1, +3.9, +3.3e-4 (n = 3); 3-D "
          "elasticity (next paragraph) lies above Sanders' theory by a constant 5-6.5e-5. Before the "
          "Poisson thickness change of curved shells entered MITC9's in-plane strains (issue 13, "
          "fem/shell_mitc9.cpp) its limit was above Sanders' by 0.6-4.9e-4 and above 3-D by up to 4.4e-4: "
          "fibres of fixed length in a curved wall under plane stress, a coupling of the membrane strains "
          "to the hoop curvature that neither flat-faceted shells nor Sanders' theory have (they drop the "
          "wall's metric too). The MITC9 runs (data/tube/mitc9_*.txt) are of the current element; "
          "data/tube/mitc9_centreframe_*.out (not read here) are the element before that change.")
        w("")
    if h3:
        w("3-D elasticity (last three columns): the semi-analytical (Fourier-harmonic) axisymmetric solid of "
          "tools/bench/tube_harmonic_3d.py, data/tube/harmonic3d.out (Lagrange quadrilaterals of order 2-6 on "
          "the wall section, whole end faces tied, Richardson of the p = 4 sequence; its estimated error is "
          f"at most {max(v[2] for v in h3.values()):.0e}). Per family, the range of each limit against it "
          "(and of Sanders' Reissner-Mindlin shell on the ovalling modes); 'soft' is the 3-D model with end "
          "faces free to thicken, as a shell's ring allows:")
        w("")
        # MITC4 on finer meshes than the cost study's (data/tube/mitc4_*.out, the same format, not in the
        # tables above): a limit with the observed order from its three finest runs
        m4x = sorted(m4 + [read(p) for p in glob.glob(os.path.join(DATA, "mitc4_*.out"))], key=lambda r: r["around"])
        lim4, q4 = richardson3(m4x) if len(m4x) >= 3 else (None, None)
        w("| family | MITC9 / 3-D - 1 | S8R / 3-D - 1 | Sanders RM / 3-D - 1 | 3-D soft / face - 1 | "
          + (f"MITC4 ({', '.join(str(r['around']) for r in m4x[-3:])} around, order "
             f"{min(q4):.2f}-{max(q4):.2f}) / 3-D - 1 |" if lim4 else ""))
        w("|---|---|---|---|---|" + ("---|" if lim4 else ""))
        span = lambda v: f"{min(v):+.1e} to {max(v):+.1e}" if v else ""
        for fam, idx in FAMILIES.items():
            idx = [i for i in idx if i in h3]
            d9 = [ref9[i] / h3[i][0] - 1 for i in idx]
            dc = [refc[i] / h3[i][0] - 1 for i in idx] if refc else []
            dt = [thin[OVALLING_NM[i]][1] / h3[i][0] - 1 for i in idx if OVALLING_NM.get(i) in thin]
            ds = [h3[i][1] / h3[i][0] - 1 for i in idx]
            d4 = f" {span([lim4[i] / h3[i][0] - 1 for i in idx])} |" if lim4 else ""
            w(f"| {fam} | {span(d9)} | {span(dc)} | {span(dt)} | {span(ds)} |{d4}")
            if lim4 and fam == "ovalling":
                ov4 = ", ".join(f"{i + 1}: {lim4[i] / h3[i][0] - 1:+.1e}" for i in idx)
        w("")
        if lim4:
            w("MITC4 limit against 3-D on the ovalling modes, by mode number: " + ov4 + ".")
            w("")
    w("### Observed order per mode family (largest error of the family against the MITC9 limit)\n")
    w("| element | meshes (around) | bending | torsion | ovalling |")
    w("|---|---|---|---|---|")
    for name, rs, ref in (("MITC9", m9, ref9), ("MITC4", m4, ref9), ("S8R", cx, refc or ref9)):
        if len(rs) < 2:
            continue
        cells = []
        for fam, idx in FAMILIES.items():
            a, b = rs[-2], rs[-1]
            if name == "MITC9":  # its own limit: orders from three meshes, mode by mode
                if len(rs) >= 3:
                    c = rs[-3]
                    ps = [order3([c["around"], a["around"], b["around"]], [c["f"][i], a["f"][i], b["f"][i]])
                          for i in idx]
                    ps = [p for p in ps if p == p]
                    cells.append(f"{min(ps):.1f}-{max(ps):.1f}" if ps else "-")
                else:
                    cells.append("-")
                continue
            ea, eb = max_err(a["f"], ref, idx), max_err(b["f"], ref, idx)
            cells.append(f"{math.log(ea / eb) / math.log(b['around'] / a['around']):.1f}" if eb > 0 else "-")
        w(f"| {name} | {', '.join(str(r['around']) for r in rs)} | " + " | ".join(cells) + " |")
    w("")
    w("### Largest relative error of the 20 frequencies, per run\n")
    w("| element | threads | around x along | DOFs / equations | wall s | CPU s | peak MiB | vs MITC9 limit | "
      "vs S8R limit | BLAS | eigen solver | load before / after (1 min) |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in m4 + m9 + cx + cx2:
        e9 = max_err(r["f"], ref9)
        ec = f"{max_err(r['f'], refc):.1e}" if refc else ""
        ld = " / ".join(f"{v:.2f}" for v in r["load"])
        w(f"| {r['element']} | {r['threads']} | {r['around']} x {r['along']} | {r['dofs']} | {r['wall']:.1f} | "
          f"{r['cpu']:.1f} | {r['peak']:.0f} | {e9:.1e} | {ec} | {r['blas']} | {r.get('solver', '')} | {ld} |")
    w("")
    w("### Cost to reach a largest 20-frequency error (each code against its own limit; log-log interpolation "
      "between runs, '>' = not reached by the finest run)\n")
    w("| element | target | DOFs | CPU s | wall s | peak MiB |")
    w("|---|---|---|---|---|---|")
    for name, rs, ref in (("MITC4", m4, ref9), ("MITC9", m9, ref9), ("S8R 1 thread", cx, refc),
                          ("S8R 2 threads", cx2_measured, refc)):
        if not rs or ref is None:
            continue
        pts = [(max_err(r["f"], ref), r) for r in rs]
        if name in ("MITC9", "S8R 1 thread"):
            pts = pts[:-1]  # the finest run defines the limit: its error against it is not a measurement
        for target in (1e-3, 1e-4, 2e-5):
            hit = None
            for (ea, ra), (eb, rb) in zip(pts, pts[1:]):
                if ea >= target >= eb:
                    t = math.log(ea / target) / math.log(ea / eb)
                    li = lambda x, y: math.exp(math.log(x) + t * (math.log(y) - math.log(x)))
                    hit = (li(ra["dofs"], rb["dofs"]), li(ra["cpu"], rb["cpu"]), li(ra["peak"], rb["peak"]),
                           li(ra["wall"], rb["wall"]))
            if pts and pts[0][0] <= target:
                r = pts[0][1]
                hit = (r["dofs"], r["cpu"], r["peak"], r["wall"])
                w(f"| {name} | {target:g} | <= {hit[0]:.0f} | <= {hit[1]:.1f} | <= {hit[3]:.1f} | <= {hit[2]:.0f} |")
            elif hit:
                w(f"| {name} | {target:g} | {hit[0]:.0f} | {hit[1]:.1f} | {hit[3]:.1f} | {hit[2]:.0f} |")
            else:
                last = pts[-1][1] if pts else rs[-1]
                w(f"| {name} | {target:g} | > {last['dofs']} | > {last['cpu']:.1f} | > {last['wall']:.1f} | "
                  f"> {last['peak']:.0f} |")
    print("\n".join(out))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("(matplotlib missing: no plot)", file=sys.stderr)
        return
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for name, rs, ref, mk in (("MITC4", m4, ref9, "s-"), ("MITC9", m9[:-1], ref9, "o-"),
                              ("CalculiX S8R, 1 thread", cx[:-1], refc, "^-"),
                              ("CalculiX S8R, 2 threads", cx2_measured, refc, "v--")):
        if not rs or ref is None:
            continue
        e = [max_err(r["f"], ref) for r in rs]
        ax[0].loglog([r["dofs"] for r in rs], e, mk, label=name)
        ax[1].loglog([r["cpu"] for r in rs], e, mk, label=name)
        if name == "MITC9":  # the runs made before block Lanczos (Spectra's solver), ringed
            old = [(r, x) for r, x in zip(rs, e) if r.get("solver") == "Spectra"]
            for a, key in zip(ax, ("dofs", "cpu")):
                a.loglog([r[key] for r, _ in old], [x for _, x in old], "o", ms=11, mfc="none", color="k",
                         label="MITC9 run with Spectra's solver (before block Lanczos)" if key == "dofs" else None)
    for a, xl in zip(ax, ("DOFs (CalculiX: 6 x shell nodes)", "CPU time, s (whole run)")):
        for t in (1e-3, 1e-4, 2e-5):
            a.axhline(t, color="grey", lw=0.5, ls=":")
        a.set_xlabel(xl)
        a.set_ylabel("largest relative error, 20 frequencies")
        a.grid(True, which="both", lw=0.3)
    ax[0].legend(fontsize=8)
    ax[0].set_title("issue-13 tube: error vs size (own limits)")
    ax[1].set_title("error vs CPU time (2 cores shared, under load)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "tube_convergence.png"), dpi=110)
    if h3:
        plot_against_3d(plt, h3, ref9, refc, thin, lim4)


def plot_against_3d(plt, h3, ref9, refc, thin, lim4):
    """tube_vs_3d.png: each distinct mode's limit against 3-D elasticity (one point per cos/sin pair)."""
    modes = [i for i in range(20) if i in h3 and (i == 0 or h3[i][0] != h3[i - 1][0])]
    labels = [f"{i + 1}" + ("" if i == 10 or i == 19 else f"-{i + 2}") for i in modes]
    x = range(len(modes))
    fig, ax = plt.subplots(figsize=(9, 4.2))
    ax.axhline(0, color="k", lw=0.6)
    ax.plot(x, [ref9[i] / h3[i][0] - 1 for i in modes], "o", label="MITC9 limit")
    if refc:
        ax.plot(x, [refc[i] / h3[i][0] - 1 for i in modes], "^", label="CalculiX S8R limit")
    if lim4:
        ax.plot(x, [lim4[i] / h3[i][0] - 1 for i in modes], "x", label="MITC4 limit (three finest meshes)")
    ov = [(k, i) for k, i in enumerate(modes) if OVALLING_NM.get(i) in thin]
    ax.plot([k for k, _ in ov], [thin[OVALLING_NM[i]][1] / h3[i][0] - 1 for _, i in ov], "s", mfc="none",
            label="Sanders shell, Reissner-Mindlin (converged 1-D)")
    ax.plot(x, [h3[i][1] / h3[i][0] - 1 for i in modes], "_", ms=12, color="grey",
            label="3-D with end faces free to thicken")
    fam = {i: k for k, v in FAMILIES.items() for i in v}
    ax.set_xticks(list(x))
    ax.set_xticklabels([f"{lab}\n{fam[i][:4]}" for lab, i in zip(labels, modes)], fontsize=7)
    ax.set_xlabel("mode numbers (family)")
    ax.set_ylabel("f / f(3-D elasticity) - 1")
    ax.set_title("issue-13 tube: converged limits against 3-D elasticity (tube_harmonic_3d.py)")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "tube_vs_3d.png"), dpi=110)


if __name__ == "__main__":
    main()
