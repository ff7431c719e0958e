#!/usr/bin/python3
"""The distributed eigen backend against CHOLMOD on the SRMS shell tube (issue 18).

genmodes end to end (mesh, assembly, eigen stage, modal integrals, file) on the
tube of meshes/srms/upper_arm_shell.yaml clamped at S, at the mesh densities of
shell_bench (about 20k, 100k, 400k, 1M DOFs), for the lowest 20 modes
(`modes20`) and every mode below 1000 Hz (`cutoff1000Hz`), geometric stiffness
off, and the lowest 20 with the geometric-stiffness load cases (`modes20gs`:
18 unit load cases, E loaded; distributed on the SLEPc backend), and the
Craig-Bampton (`cb20`) and residual-flexibility (`rf20`) bases of 20 modes and
the 6 static shapes of E (static solves, products, integrals distributed on the
SLEPc backend). Backends:
cholmod (no MPI), slepc under mpirun with 1 and 2 ranks. Per run: wall time of
the process, genmodes' eigen seconds, and per rank the peak resident memory and
CPU time (/usr/bin/time around each rank). Prints a markdown table; nothing is
asserted.

    tools/bench/slepc_bench.py --sizes 100k 400k [--requests modes20 cutoff1000Hz] [--ranks 1 2]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GENMODES = os.path.join(ROOT, "build/release/tools/genmodes")
# quads around and along, as shell_bench's kSizes (6 n_around (n_along + 1) DOFs)
SIZES = {"20k": (24, 140), "100k": (52, 320), "400k": (104, 640), "1M": (164, 1010)}
REQUESTS = {"modes20": "modes: 20", "cutoff1000Hz": "cutoff_hz: 1000", "modes20gs": "modes: 20, geometric stiffness on",
            "cb20": "Craig-Bampton: 20 fixed-interface modes + 6 constraint modes of E",
            "rf20": "residual flexibility: 20 modes + 6 attachment shapes of E"}

SPEC = """include: {srms}/srms_common.yaml
body: upper_arm
units: *units
mesh: {srms}/upper_arm_shell.geo
mesh_options: {{parameters: {{outer_diameter: 1.0833333333333333, wall: 0.006666666666666667,
                             n_around: {n_around}, n_along_upper: {n_along}}}}}
materials: {{boom: *boom_material}}
sets:
  boom: {{material: boom, shell: *boom_shell}}
rigid_links:
  - {{name: shoulder ring, reference: S, nodes: ring_inboard}}
  - {{name: elbow ring, reference: E, nodes: ring_outboard}}
interfaces:
  - {{name: S, node: S, role: inboard, joint: {{type: fixed}}}}
  - {{name: E, node: E, role: outboard}}
mode_sets:
  - {{name: modes20, boundary: {{S: fixed}}, modes: 20, geometric_stiffness: false}}
  - {{name: cutoff1000Hz, boundary: {{S: fixed}}, cutoff_hz: 1000, geometric_stiffness: false}}
  - {{name: modes20gs, boundary: {{S: fixed}}, modes: 20, geometric_stiffness: true}}
  - {{name: cb20, boundary: {{S: fixed}}, craig_bampton: {{E: all}}, modes: 20, geometric_stiffness: false}}
  - {{name: rf20, boundary: {{S: fixed}}, residual_flexibility: [E], modes: 20, geometric_stiffness: false}}
"""


def run(size, request, backend, ranks, work, genmodes=GENMODES):
    n_around, n_along = SIZES[size]
    spec = os.path.join(work, f"tube_{size}.yaml")
    with open(spec, "w") as f:
        f.write(SPEC.format(srms=os.path.join(ROOT, "meshes/srms"), n_around=n_around, n_along=n_along))
    out = os.path.join(work, f"out_{size}_{request}_{backend}{ranks}")
    cmd = ["/usr/bin/time", "-f", "%M %e %U %S", "-o", os.path.join(work, "time_0.txt"),
           genmodes, spec, "--set", request, "-o", out, "--force", "--json"]
    if backend == "slepc":
        # each rank writes its own /usr/bin/time file, named by its rank
        wrapper = os.path.join(work, "rank_time.sh")
        with open(wrapper, "w") as f:
            f.write('#!/bin/sh\nexec /usr/bin/time -f "%M %e %U %S" -o "{}/time_$OMPI_COMM_WORLD_RANK.txt" "$@"\n'.format(work))
        os.chmod(wrapper, 0o755)
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n", str(ranks), wrapper, genmodes, spec,
               "--set", request, "-o", out, "--force", "--json", "--backend", "slepc"]
    load = os.getloadavg()[0]
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - t0
    if p.returncode != 0:
        sys.stderr.write(p.stderr[-3000:])
        return None
    j = json.loads(p.stdout)["sets"][0]
    per_rank = []
    for r in range(ranks if backend == "slepc" else 1):
        with open(os.path.join(work, f"time_{r}.txt")) as f:
            kib, _, user, sys_ = f.read().split()[-4:]
        per_rank.append((int(kib) / 1024.0, float(user) + float(sys_)))
    return {"size": size, "request": request, "backend": backend, "ranks": ranks, "dofs": j["reduced_dofs"],
            "modes": len(j["frequencies_hz"]), "fmax": max(j["frequencies_hz"]), "eigen_s": j["seconds_eigen"],
            "wall": wall, "per_rank": per_rank, "load": load, "freqs": j["frequencies_hz"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", nargs="+", default=["100k"], choices=list(SIZES))
    ap.add_argument("--requests", nargs="+", default=list(REQUESTS), choices=list(REQUESTS))
    ap.add_argument("--ranks", nargs="*", type=int, default=[1, 2], help="SLEPc runs (none: CHOLMOD only)")
    ap.add_argument("--genmodes", default=GENMODES, help="the genmodes to run (default: this tree's release build)")
    ap.add_argument("--no-cholmod", action="store_true")
    ap.add_argument("--json", help="append the results to this JSON-lines file")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="fmbd-slepc-bench-") as work:
        for size in a.sizes:
            for request in a.requests:
                cases = ([] if a.no_cholmod else [("cholmod", 1)]) + [("slepc", r) for r in a.ranks]
                ref = None
                for backend, ranks in cases:
                    r = run(size, request, backend, ranks, work, a.genmodes)
                    if r is None:
                        print(f"| {size} | {request} | {backend} {ranks} | failed |", flush=True)
                        continue
                    if backend == "cholmod":
                        ref = r["freqs"]
                    dev = "-"
                    if ref is not None and backend != "cholmod" and len(ref) == len(r["freqs"]):
                        dev = "%.1e" % max(abs(x - y) / y for x, y in zip(r["freqs"], ref))
                    mem = " / ".join("%.0f" % m for m, _ in r["per_rank"])
                    cpu = " / ".join("%.1f" % c for _, c in r["per_rank"])
                    print(f"| {size} | {request} | {backend} | {ranks if backend == 'slepc' else '-'} | {r['dofs']} | "
                          f"{r['modes']} ({r['fmax']:.1f}) | {dev} | {r['wall']:.1f} | {r['eigen_s']:.1f} | {cpu} | "
                          f"{mem} | {r['load']:.1f} |", flush=True)
                    if a.json:
                        with open(a.json, "a") as f:
                            f.write(json.dumps(r) + "\n")


if __name__ == "__main__":
    print("| mesh | request | backend | ranks | DOFs | modes (f max Hz) | max rel. freq. dev. | wall s | eigen s | "
          "CPU s per rank | peak MiB per rank | load |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    main()
