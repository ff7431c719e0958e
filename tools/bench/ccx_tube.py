#!/usr/bin/env python3
"""CalculiX S8R reference for the issue-13 tube (tools/bench/tube_study.cpp).

Writes the same tube as an Abaqus/CalculiX deck: S8R shells (8-node,
reduced integration; midside nodes on the exact cylinder), both end rings in
*RIGID BODY with reference nodes on the axis, the one at x = 0 clamped, 20
lowest modes by *FREQUENCY (SPOOLES + ARPACK). Runs ccx under /usr/bin/time
and prints one line per mode and a summary line
    SUMMARY ccx-s8r AROUND ALONG EQUATIONS SECONDS PEAK_MIB THREADS CPU_SECONDS
(equations = 6 per shell node, ccx expands shells to C3D20R internally).

    tools/bench/ccx_tube.py --around 24 [--along N] [--threads 1] [--workdir DIR]

ccx comes from Debian (apt install calculix-ccx; tools/bench/README.md).
"""
import argparse
import math
import os
import re
import subprocess
import sys
import tempfile

L, D_OUT, WALL = 6.4, 0.33, 2.3e-3
R = (D_OUT - WALL) / 2
E, NU, RHO = 1.1e11, 0.3, 1600.0


def deck(around, along):
    na, nx = 2 * around, 2 * along  # node grid (midside positions included)
    ids = {}
    lines = ["*HEADING", f"issue 13 tube, S8R, {around} x {along}", "*NODE"]
    nid = 0
    for j in range(nx + 1):
        for i in range(na):
            if i % 2 == 1 and j % 2 == 1:
                continue  # S8R has no centre node
            nid += 1
            ids[(i, j)] = nid
            phi = 2 * math.pi * i / na
            lines.append(f"{nid}, {L * j / nx:.12g}, {R * math.cos(phi):.12g}, {R * math.sin(phi):.12g}")
    ref = [nid + 1, nid + 2, nid + 3, nid + 4]  # ref, rot at x=0; ref, rot at x=L
    lines.append(f"{ref[0]}, 0, 0, 0")
    lines.append(f"{ref[1]}, 0, 0, 0")
    lines.append(f"{ref[2]}, {L}, 0, 0")
    lines.append(f"{ref[3]}, {L}, 0, 0")
    node = lambda i, j: ids[(i % na, j)]
    lines.append("*ELEMENT, TYPE=S8R, ELSET=TUBE")
    eid = 0
    for j in range(along):
        for i in range(around):
            I, J = 2 * i, 2 * j
            eid += 1
            c = [node(I, J), node(I, J + 2), node(I + 2, J + 2), node(I + 2, J)]
            m = [node(I, J + 1), node(I + 1, J + 2), node(I + 2, J + 1), node(I + 1, J)]
            lines.append(", ".join(str(v) for v in [eid] + c + m))
    for name, j in (("RING0", 0), ("RINGL", nx)):
        lines.append(f"*NSET, NSET={name}")
        ring = [str(node(i, j)) for i in range(na)]
        for k in range(0, len(ring), 16):
            lines.append(", ".join(ring[k:k + 16]))
    lines += [
        "*MATERIAL, NAME=M", "*ELASTIC", f"{E}, {NU}", "*DENSITY", f"{RHO}",
        "*SHELL SECTION, ELSET=TUBE, MATERIAL=M", f"{WALL}",
        f"*RIGID BODY, NSET=RING0, REF NODE={ref[0]}, ROT NODE={ref[1]}",
        f"*RIGID BODY, NSET=RINGL, REF NODE={ref[2]}, ROT NODE={ref[3]}",
        "*BOUNDARY", f"{ref[0]}, 1, 3", f"{ref[1]}, 1, 3",
        "*STEP", "*FREQUENCY", "20", "*END STEP",
    ]
    return "\n".join(lines) + "\n", nid


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--around", type=int, required=True)
    ap.add_argument("--along", type=int, default=0)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--workdir", default="")
    a = ap.parse_args()
    if a.around < 4 or a.threads < 1:
        sys.exit("ccx_tube.py: expected --around >= 4 and --threads >= 1")
    along = a.along or round(a.around * L / (2 * math.pi * R))
    work = a.workdir or tempfile.mkdtemp(prefix="ccx_tube_")
    os.makedirs(work, exist_ok=True)
    text, shell_nodes = deck(a.around, along)
    with open(os.path.join(work, "tube.inp"), "w") as f:
        f.write(text)
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads), CCX_NPROC_EQUATION_SOLVER=str(a.threads),
               CCX_NPROC_RESULTS=str(a.threads))
    p = subprocess.run(["/usr/bin/time", "-f", "TIME %e %M %U %S", "ccx", "-i", "tube"], cwd=work, env=env,
                       capture_output=True, text=True)
    m = re.search(r"TIME ([\d.]+) (\d+) ([\d.]+) ([\d.]+)", p.stderr)
    if p.returncode != 0 or not m:
        sys.exit(f"ccx_tube.py: ccx failed in {work}:\n{p.stdout[-2000:]}\n{p.stderr[-2000:]}")
    freqs = []
    with open(os.path.join(work, "tube.dat")) as f:
        dat = f.read()
    block = dat.split("E I G E N V A L U E   O U T P U T")[1]
    for line in block.splitlines():
        parts = line.split()
        if len(parts) == 5 and parts[0].isdigit():
            freqs.append(float(parts[3]))
    for k, fr in enumerate(freqs[:20]):
        print(f"mode {k + 1:2d}  {fr:.9g} Hz")
    print(f"SUMMARY ccx-s8r {a.around} {along} {6 * shell_nodes} {float(m.group(1)):.2f} "
          f"{int(m.group(2)) / 1024:.1f} {a.threads} {float(m.group(3)) + float(m.group(4)):.2f}")


if __name__ == "__main__":
    main()
