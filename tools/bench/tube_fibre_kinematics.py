#!/usr/bin/python3
"""Which shell kinematics the tube's ovalling modes need (issue 13): the 3-D wall section of
tube_harmonic_3d.py (one element of order p through the wall, the same axial grading, whole end faces
tied, n = 2 and 3) with its displacements restricted through the wall:

  fibre:   U_r constant, U_theta and U_x linear through the wall, plane stress in the tangent plane,
           5/6 G transverse shear, the exact 3-D metric (1/r, r dr): the continuum that the degenerated
           shell MITC9 discretises when its fibres keep their length;
  stretch: U_r quadratic (the wall may thin, a 7-parameter shell), U_theta and U_x linear, full 3-D law.

Prints each frequency against harmonic3d.out (3-D elasticity). Measured (p = 4, level 0): 'fibre' is
+1.7, +4.4, +4.5, +3.5e-4 (n = 2, m = 1-4) and +0.2, +1.0, +2.3e-4 (n = 3) above 3-D, the MITC9 limit
of issue 13 to 1.5e-5; 'stretch' is within +1.3 to +3.7e-5 (its 3-D shear stiffness on linear
tangential displacements). So the excess is the fixed-length fibre, not a discretisation defect.

  /usr/bin/python3 tools/bench/tube_fibre_kinematics.py fibre|stretch [p] [level]   (about 20 s)
"""
import os
import sys

import numpy as np
import scipy.sparse as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tube_harmonic_3d as h  # noqa: E402


def plane_stress_shell(dtype=float):
    """[rr, tt, xx, rt, tx, rx]: no stiffness on e_rr (U_r constant makes it zero), k G on rt, rx."""
    G, C = h.E / (2 * (1 + h.NU)), h.E / (1 - h.NU ** 2)
    D = np.zeros((6, 6), dtype=dtype)
    D[1, 1] = D[2, 2] = C
    D[1, 2] = D[2, 1] = C * h.NU
    D[4, 4] = G
    D[3, 3] = D[5, 5] = 5.0 / 6 * G
    return D


def through_wall(mesh, radial_terms):
    """u = P q: per axial node column, U_r a polynomial of radial_terms terms in (r - R) / T, U_theta and
    U_x linear."""
    rows, cols, vals, ncol = [], [], [], 0
    for ix in range(mesh.nx):
        for c in range(3):
            terms = radial_terms if c == 0 else 2
            for ir in range(mesh.nr):
                for q in range(terms):
                    rows.append(3 * mesh.node(ir, ix) + c)
                    cols.append(ncol + q)
                    vals.append(((mesh.r[ir] - h.R) / h.T) ** q)
            ncol += terms
    return sp.csc_matrix((vals, (rows, cols)), shape=(mesh.ndof, ncol))


def main():
    kind = sys.argv[1] if len(sys.argv) > 1 else "fibre"
    p = int(sys.argv[2]) if len(sys.argv) > 2 else 4
    level = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    if kind not in ("fibre", "stretch"):
        sys.exit("usage: tube_fibre_kinematics.py fibre|stretch [p] [level]")
    if kind == "fibre":
        h.elasticity_matrix = plane_stress_shell
    mesh = h.tube_mesh(p, level, nr0=1)
    P = through_wall(mesh, 1 if kind == "fibre" else 3)
    faces = h.end_map

    def end_map(mesh_, n, ends="face", free_ends=False, fix_w=False):
        # n >= 2: the end columns are fixed; keep the columns of P that move free DOFs only
        free = np.asarray(abs(faces(mesh_, n, ends, free_ends, fix_w)).sum(axis=1)).ravel() > 0
        return P[:, [j for j in range(P.shape[1]) if free[P[:, j].indices].all()]]

    h.end_map = end_map
    ref = {}
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "tube", "harmonic3d.out")) as f:
        for line in f:
            t = line.split()
            if t[:1] == ["mode"] and "face" in t:
                ref[(int(t[3]), int(t[5]))] = float(t[7])
    for n in (2, 3):
        for m, fm in enumerate(h.frequencies(mesh, n, 4), start=1):
            rel = f"  / 3-D - 1 = {fm / ref[(n, m)] - 1:+.2e}" if (n, m) in ref else ""
            print(f"{kind} p {p} level {level}  n {n} m {m}  {fm:.7f} Hz{rel}")


if __name__ == "__main__":
    main()
