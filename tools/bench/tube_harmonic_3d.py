#!/usr/bin/env python3
"""3-D elasticity reference for the issue-13 tube: semi-analytical (Fourier-harmonic) solid.

No shell theory and no shell element: the tube is a solid of revolution, so
each circumferential harmonic n decouples exactly. With

    u_r = U(r,x) cos n theta,  u_theta = V(r,x) sin n theta,  u_x = W(r,x) cos n theta

the six 3-D strains in cylindrical coordinates are (the theta factor dropped;
for n = 0 the V terms are the torsion class, decoupled from U, W)

    e_rr = U_r             e_tt = (U + n V) / r      e_xx = W_x
    g_rt = V_r - V/r - n U/r     g_tx = V_x - n W/r      g_rx = U_x + W_r

and the theta integral is a constant factor common to K and M. The (r, x) wall
section is meshed with Lagrange quadrilaterals of order p (p = 2: the 9-node
element), graded towards both ends, and each harmonic is solved with scipy's shift-invert Lanczos (eigsh).

End conditions (the rigid rings of the shell models, see tools/bench/README.md):
  x = 0: clamped ring on a clamped axis node: U = V = W = 0 on the end face.
  x = L: ring rigid on a free axis node without inertia: for n >= 2 the ring
         cannot move (U = V = W = 0); n = 1: rigid face, U = a, V = -a, W = -b r
         (lateral translation a, rotation b); n = 0: V = c r (twist), W = d, U = 0.
  --ends soft: the face tie of a shell's ring instead (the shell ties the
         mid-surface node and its rotations, and its plane-stress fibre may
         stretch): V, W as above over the face, U tied only at r = R, free
         elsewhere on the face (the face may thicken by Poisson's effect).

    tube_harmonic_3d.py verify                 # closed-form checks (exit 1 on failure); 'check': the quick ones
    tube_harmonic_3d.py study > data/tube/harmonic3d.out   # converged 20 frequencies
    tube_harmonic_3d.py solve --p 2 --level 1 --n 1        # one mesh, one harmonic
    tube_harmonic_3d.py energy                 # strain energy shares by component, per mode
"""
import argparse
import math
import sys
import time

import numpy as np

try:
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla
except ImportError:  # Debian python3-scipy; not a build dependency: the CTest check is skipped (77) without it
    print("tube_harmonic_3d.py: needs scipy (apt install python3-scipy)", file=sys.stderr)
    sys.exit(77)

E, NU, RHO = 1.1e11, 0.3, 1600.0
L, T = 6.4, 0.0023
R = (0.33 - T) / 2  # mid-surface radius
R_IN, R_OUT = R - T / 2, R + T / 2


# ---------------------------------------------------------------- meshes

def graded_edges(length, h_min, h_max, ratio, both_ends=True):
    """Element edges on [0, length]: geometric growth h_min * ratio^k from the end(s), capped at h_max."""
    grow = []
    h = h_min
    while h < h_max and sum(grow) + h < (length / 2 if both_ends else length):
        grow.append(h)
        h *= ratio
    span = length - (2 if both_ends else 1) * sum(grow)
    n_mid = max(1, math.ceil(span / h_max))
    mid = [span / n_mid] * n_mid
    sizes = grow + mid + (grow[::-1] if both_ends else [])
    return np.concatenate([[0.0], np.cumsum(sizes)]) * (length / sum(sizes))


def bisect(edges, times):
    for _ in range(times):
        mids = 0.5 * (edges[:-1] + edges[1:])
        edges = np.sort(np.concatenate([edges, mids]))
    return edges


def lagrange_1d(p, xi):
    """Shape functions and derivatives of order p on [-1, 1] with equispaced nodes, at points xi (their dtype)."""
    nodes = np.linspace(-1, 1, p + 1).astype(xi.dtype)
    N = np.ones((len(xi), p + 1), dtype=xi.dtype)
    dN = np.zeros((len(xi), p + 1), dtype=xi.dtype)
    for a in range(p + 1):
        others = [b for b in range(p + 1) if b != a]
        den = np.prod([nodes[a] - nodes[b] for b in others])
        for b in others:
            N[:, a] *= (xi - nodes[b])
        for c in others:
            term = np.ones(len(xi), dtype=xi.dtype)
            for b in others:
                if b != c:
                    term *= (xi - nodes[b])
            dN[:, a] += term
        N[:, a] /= den
        dN[:, a] /= den
    return N, dN


class Mesh:
    """Tensor-product Lagrange mesh of order p on the wall section [R_IN, R_OUT] x [0, L]."""

    def __init__(self, r_edges, x_edges, p):
        self.p, self.re, self.xe = p, np.asarray(r_edges), np.asarray(x_edges)
        loc = np.linspace(0, 1, p + 1)[:-1]
        nodes = lambda e: np.concatenate([(e[:-1, None] + np.diff(e)[:, None] * loc).ravel(), e[-1:]])
        self.r, self.x = nodes(self.re), nodes(self.xe)
        self.nr, self.nx = len(self.r), len(self.x)
        self.ndof = 3 * self.nr * self.nx

    def node(self, ir, ix):
        return ix * self.nr + ir


def elasticity_matrix(dtype=float):
    lam = E * NU / ((1 + NU) * (1 - 2 * NU))
    mu = E / (2 * (1 + NU))
    D = np.zeros((6, 6), dtype=dtype)
    D[:3, :3] = lam
    D[:3, :3] += 2 * mu * np.eye(3)
    D[3:, 3:] = mu * np.eye(3)
    return D


def element_columns(mesh, n, dtype=float):
    """Per column of elements through the wall (er): strain matrices B (ne_x, qr, qx, 6, 3 nen), quadrature
    weights times r (ne_x, qr, qx), shape values N (qr, qx, nen) and the elements' global DOFs (ne_x, 3 nen)."""
    p = mesh.p
    g, wg = np.polynomial.legendre.leggauss(p + 2)
    g, wg = g.astype(dtype), wg.astype(dtype)
    N1, dN1 = lagrange_1d(p, g)
    ne_r, ne_x = len(mesh.re) - 1, len(mesh.xe) - 1
    nen = (p + 1) ** 2
    xe = mesh.xe.astype(dtype)
    hx = xe[1:] - xe[:-1]
    a_idx, b_idx = np.meshgrid(np.arange(p + 1), np.arange(p + 1), indexing="ij")  # local node (a in r, b in x)
    a_idx, b_idx = a_idx.ravel(), b_idx.ravel()
    U, V, W = slice(0, None, 3), slice(1, None, 3), slice(2, None, 3)
    for er in range(ne_r):
        r0, r1 = dtype(mesh.re[er]), dtype(mesh.re[er + 1])
        hr = r1 - r0
        rq = r0 + (g + 1) * hr / 2
        N = N1[:, None, a_idx] * N1[None, :, b_idx]  # (qr, qx, nen)
        Ndr = (dN1[:, None, a_idx] * N1[None, :, b_idx]) * (2 / hr)
        Ndx = (N1[:, None, a_idx] * dN1[None, :, b_idx])[None] * (2 / hx)[:, None, None, None]
        Nr = (N / rq[:, None, None])[None]
        B = np.zeros((ne_x, len(g), len(g), 6, 3 * nen), dtype=dtype)
        B[..., 0, U] = Ndr[None]  # e_rr
        B[..., 1, U] = Nr  # e_tt
        B[..., 1, V] = n * Nr
        B[..., 2, W] = Ndx  # e_xx
        B[..., 3, U] = -n * Nr  # g_rt
        B[..., 3, V] = Ndr[None] - Nr
        B[..., 4, V] = Ndx  # g_tx
        B[..., 4, W] = -n * Nr
        B[..., 5, U] = Ndx  # g_rx
        B[..., 5, W] = Ndr[None]
        w = (wg[:, None] * wg[None, :] * rq[:, None])[None] * (hr / 2) * (hx / 2)[:, None, None]
        gn = (np.arange(ne_x)[:, None] * p + b_idx[None]) * mesh.nr + er * p + a_idx[None]
        gd = (3 * gn[:, :, None] + np.arange(3)[None, None]).reshape(ne_x, -1)
        yield B, w, N, gd


def assemble(mesh, n):
    """Stiffness and mass of harmonic n (3 DOFs U, V, W per node; the theta factor dropped)."""
    D = elasticity_matrix()
    rows, cols, kv, mv = [], [], [], []
    for B, w, N, gd in element_columns(mesh, n):
        Ke = np.einsum("eqs,eqsia,ij,eqsjb->eab", w, B, D, B, optimize=True)
        Mn = np.einsum("eqs,qsa,qsb->eab", w, N, N, optimize=True) * RHO
        Me = np.zeros_like(Ke)
        for c in range(3):
            Me[:, c::3, c::3] = Mn
        k = gd.shape[1]
        rows.append(np.repeat(gd, k, axis=1).ravel())
        cols.append(np.tile(gd, (1, k)).ravel())
        kv.append(Ke.ravel())
        mv.append(Me.ravel())
    rows, cols = np.concatenate(rows), np.concatenate(cols)
    K = sp.coo_matrix((np.concatenate(kv), (rows, cols)), shape=(mesh.ndof,) * 2).tocsc()
    M = sp.coo_matrix((np.concatenate(mv), (rows, cols)), shape=(mesh.ndof,) * 2).tocsc()
    return K, M


def energy_shares(mesh, n, u):
    """Share of each mode's strain energy carried by each strain component (1/2 sigma_i e_i, i = rr, tt, xx,
    rt, tx, rx; they sum to 1)."""
    D = elasticity_matrix()
    u = np.asarray(u).reshape(mesh.ndof, -1)
    parts = np.zeros((6, u.shape[1]))
    for B, w, N, gd in element_columns(mesh, n):
        eps = np.einsum("eqsia,eam->eqsim", B, u[gd])
        sig = np.einsum("ij,eqsjm->eqsim", D, eps)
        parts += np.einsum("eqs,eqsim,eqsim->im", w, sig, eps)
    return parts / parts.sum(axis=0)


def rayleigh_quotients(mesh, n, u):
    """Rayleigh quotients u^T K u / u^T M u of the columns of u, in extended precision (numpy longdouble).

    Why: a 3-D model of a 2.3 mm wall has lambda_max / lambda_1 of order 1e13, and double-precision shift-invert
    leaves an absolute eigenvalue error of about eps * lambda_max (the rigid motions of a free tube come out at
    0.05-0.4 Hz, the first bending mode moves by up to 4e-4 between meshes). The Rayleigh quotient is stationary,
    so with the double-precision eigenvector and strains evaluated in 64-bit-mantissa arithmetic the error falls
    to second order (the rigid motions come out below 3e-6 Hz; 'verify' checks them)."""
    ld = np.longdouble
    D = elasticity_matrix(ld)
    u = np.asarray(u, dtype=ld).reshape(mesh.ndof, -1)
    num = np.zeros(u.shape[1], dtype=ld)
    den = np.zeros(u.shape[1], dtype=ld)
    for B, w, N, gd in element_columns(mesh, n, ld):
        ue = u[gd]  # (ne_x, 3 nen, modes)
        eps = np.einsum("eqsia,eam->eqsim", B, ue)
        num += np.einsum("eqs,eqsim,ij,eqsjm->m", w, eps, D, eps)
        for c in range(3):
            uc = np.einsum("qsa,eam->eqsm", N, ue[:, c::3])
            den += RHO * np.einsum("eqs,eqsm->m", w, uc * uc)
    return num / den


# ---------------------------------------------------------------- end conditions

def end_map(mesh, n, ends="face", free_ends=False, fix_w=False):
    """Sparse T with u = T q: the tube's rigid-ring end conditions (module docstring)."""
    nd = mesh.ndof
    tie = {}  # dof -> list of (master column name, coefficient); absent = free, [] = fixed
    i_mid = int(np.argmin(abs(mesh.r - R)))
    if ends == "soft" and abs(mesh.r[i_mid] - R) > 1e-12:
        sys.exit("--ends soft needs a node at the mid-surface radius (an even number of elements through the wall)")
    if not free_ends:
        for ix, at_free_end in ((0, False), (mesh.nx - 1, True)):
            for ir, r in enumerate(mesh.r):
                d = 3 * mesh.node(ir, ix)
                u_free = ends == "soft" and ir != i_mid
                if not at_free_end or n >= 2:
                    if not u_free:
                        tie[d] = []
                    tie[d + 1], tie[d + 2] = [], []
                elif n == 1:
                    if not u_free:
                        tie[d] = [("a", 1.0)]
                    tie[d + 1], tie[d + 2] = [("a", -1.0)], [("b", -r)]
                else:
                    if not u_free:
                        tie[d] = []
                    tie[d + 1], tie[d + 2] = [("c", r)], [("d", 1.0)]
    if fix_w:
        for d in range(2, nd, 3):
            tie[d] = []
    free = [d for d in range(nd) if d not in tie]
    col = {d: k for k, d in enumerate(free)}
    masters = sorted({m for v in tie.values() for m, _ in v})
    mcol = {m: len(free) + k for k, m in enumerate(masters)}
    ri = list(free) + [d for d, v in tie.items() for _ in v]
    ci = [col[d] for d in free] + [mcol[m] for d, v in tie.items() for m, _ in v]
    vi = [1.0] * len(free) + [c for d, v in tie.items() for _, c in v]
    return sp.csc_matrix((vi, (ri, ci)), shape=(nd, len(free) + len(masters)))


def frequencies(mesh, n, k, ends="face", free_ends=False, fix_w=False, shift=0.0, vectors=False):
    K, M = assemble(mesh, n)
    Tm = end_map(mesh, n, ends, free_ends, fix_w)
    Kr, Mr = (Tm.T @ K @ Tm).tocsc(), (Tm.T @ M @ Tm).tocsc()
    sigma = math.copysign((2 * math.pi * shift) ** 2, shift)
    lam, vec = spla.eigsh(Kr, k=k, M=Mr, sigma=sigma, which="LM")
    order = np.argsort(lam)
    u = Tm @ vec[:, order]
    lam = rayleigh_quotients(mesh, n, u)
    f = np.array([math.copysign(math.sqrt(abs(v)), v) for v in lam]) / (2 * math.pi)
    return (f, u) if vectors else f


# ---------------------------------------------------------------- the study's meshes

def tube_mesh(p, level, h_min=T / 4, h_max=0.2, ratio=1.5, nr0=2):
    """Level 0: nr0 elements through the wall, x graded from h_min at both ends to h_max; each level bisects all."""
    xe = graded_edges(L, h_min, h_max, ratio)
    re = np.linspace(R_IN, R_OUT, nr0 + 1)
    return Mesh(bisect(re, level), bisect(xe, level), p)


# Harmonic content of the tube's 20 lowest modes: (n, m-th eigenvalue of that harmonic) per mode number;
# n >= 1 harmonics come as cos/sin pairs. n = 0: the lowest is torsion (the first axial mode is at 324 Hz).
MODES = [(1, 0), (1, 0), (1, 1), (1, 1), (2, 0), (2, 0), (2, 1), (2, 1), (2, 2), (2, 2), (0, 0),
         (1, 2), (1, 2), (2, 3), (2, 3), (3, 0), (3, 0), (3, 1), (3, 1), (3, 2)]
PER_N = {0: 3, 1: 4, 2: 5, 3: 4, 4: 2}  # eigenvalues asked for per harmonic (more than used: shows the gap)


def solve_all(p, level, ends="face", **kw):
    mesh = tube_mesh(p, level, **kw)
    t0 = time.process_time()
    out = {n: frequencies(mesh, n, k, ends) for n, k in PER_N.items()}
    return mesh, out, time.process_time() - t0


# ---------------------------------------------------------------- closed forms for verification

def lame_static(mesh, pressure=1e6):
    """Plane-strain thick cylinder under internal pressure: U(r_in), U(r_out) against Lame."""
    K, _ = assemble(mesh, 0)
    Tm = end_map(mesh, 0, free_ends=True, fix_w=True)
    f = np.zeros(mesh.ndof)
    # consistent load of p on r = R_IN: integral p N r dx, r = R_IN (theta factor dropped as in K)
    gx, wx = np.polynomial.legendre.leggauss(mesh.p + 1)
    Nx, _ = lagrange_1d(mesh.p, gx)
    for ex in range(len(mesh.xe) - 1):
        hx = mesh.xe[ex + 1] - mesh.xe[ex]
        for b in range(mesh.p + 1):
            f[3 * mesh.node(0, ex * mesh.p + b)] += pressure * R_IN * hx / 2 * np.dot(wx, Nx[:, b])
    Kr = (Tm.T @ K @ Tm).tocsc()
    # the torsion class (V) is free and unloaded: pin it at one node to remove its rigid twist
    Kr = Kr + sp.diags(np.where(np.arange(Kr.shape[0]) == 1, E, 0.0))
    u = Tm @ spla.spsolve(Kr, Tm.T @ f)
    a, b = R_IN, R_OUT
    A = (1 + NU) * (1 - 2 * NU) * pressure * a**2 / (E * (b**2 - a**2))
    Bc = (1 + NU) * pressure * a**2 * b**2 / (E * (b**2 - a**2))
    exact = lambda r: A * r + Bc / r
    return (u[0], exact(a)), (u[3 * (mesh.nr - 1)], exact(b))


def ring_plane_strain_exact(n, f_guess):
    """Lowest in-plane (plane-strain, x-independent) frequency of harmonic n of a thick ring, 3-D elasticity.

    Displacement potentials phi = f(r) cos n theta, psi = g(r) sin n theta with f, g Bessel J_n, Y_n of the
    dilatational and shear wave numbers; traction-free at both radii: a 4 x 4 determinant (mpmath, 40 digits,
    since Y_n and J_n differ by many orders at these small arguments)."""
    import mpmath as mp
    mp.mp.dps = 40
    lam = mp.mpf(E) * NU / ((1 + NU) * (1 - 2 * NU))
    mu = mp.mpf(E) / (2 * (1 + NU))
    cl, ct = mp.sqrt((lam + 2 * mu) / RHO), mp.sqrt(mu / RHO)

    def det(freq):
        w = 2 * mp.pi * freq
        al, be = w / cl, w / ct
        rows = []
        for r in (mp.mpf(R_IN), mp.mpf(R_OUT)):
            row_s, row_t = [], []
            for Z, k, is_phi in ((mp.besselj, al, True), (mp.bessely, al, True),
                                 (mp.besselj, be, False), (mp.bessely, be, False)):
                z0 = Z(n, k * r)
                z1 = k * mp.diff(lambda s: Z(n, s), k * r)
                z2 = k**2 * mp.diff(lambda s: Z(n, s), k * r, 2)
                if is_phi:  # u_r = f' , u_t = -n f / r
                    Ur, Ur1 = z1, z2
                    Vt, Vt1 = -n * z0 / r, -n * z1 / r + n * z0 / r**2
                else:  # u_r = n g / r, u_t = -g'
                    Ur, Ur1 = n * z0 / r, n * z1 / r - n * z0 / r**2
                    Vt, Vt1 = -z1, -z2
                err, ett = Ur1, (Ur + n * Vt) / r
                grt = Vt1 - Vt / r - n * Ur / r
                row_s.append(lam * (err + ett) + 2 * mu * err)
                row_t.append(mu * grt)
            rows += [row_s, row_t]
        Mx = mp.matrix(rows)
        for j in range(4):  # column scaling: only the roots matter
            s = max(abs(Mx[i, j]) for i in range(4))
            for i in range(4):
                Mx[i, j] /= s
        return mp.det(Mx)

    return float(mp.findroot(det, (mp.mpf(f_guess) * 0.98, mp.mpf(f_guess) * 1.02), solver="secant"))


def verify(args):
    """Closed-form checks; 'check' (the CTest case, a few seconds) runs the coarse ones."""
    quick = args.what == "check"
    ok = True

    def check(name, got, ref, tol):
        nonlocal ok
        e = got / ref - 1
        good = abs(e) <= tol
        ok &= good
        print(f"{'ok  ' if good else 'FAIL'} {name}: {got:.9g} against {ref:.9g}: {e:+.2e} (tolerance {tol:.0e})")

    G = E / (2 * (1 + NU))
    f_t = math.sqrt(G / RHO) / (4 * L)
    # torsion: exact in r (V = r phi(x) is in the quadratic space); x converges at order 2p
    for p, level, tol in ((2, 0, 1e-6),) + (() if quick else ((2, 1, 1e-7),)):
        m = tube_mesh(p, level)
        f = frequencies(m, 0, 1)
        check(f"torsion n = 0, p = {p}, level {level}, {m.ndof} DOFs", f[0], f_t, tol)
    # Lame thick cylinder (plane strain), exercises e_rr, e_tt = U/r
    m = Mesh(np.linspace(R_IN, R_OUT, 3), np.array([0.0, 0.01]), 2)
    (ui, ei), (uo, eo) = lame_static(m)
    check("Lame plane strain, U(r_in), 2 quadratic elements through the wall", ui, ei, 1e-6)
    check("Lame plane strain, U(r_out)", uo, eo, 1e-6)
    # rigid motions: n = 1 with free ends has exactly two (lateral translation, rotation about a transverse axis)
    m = tube_mesh(2, 0, h_max=0.4)
    f = frequencies(m, 1, 3, free_ends=True, shift=-1.0)
    # then the free-free bending: 82.11 Hz from Sanders' shell (tube_thin_shell's check line, 4 digits)
    zero_ok = abs(f[0]) < 1e-3 and abs(f[1]) < 1e-3 and abs(f[2] / 82.11 - 1) < 1e-3
    ok &= zero_ok
    print(f"{'ok  ' if zero_ok else 'FAIL'} n = 1, free ends: lowest {f[0]:.2e} {f[1]:.2e} {f[2]:.6g} Hz "
          "(two rigid motions below 1e-3 Hz expected: 0.05-0.4 Hz without the extended-precision Rayleigh "
          "quotient; then the free-free bending within 1e-3 of Sanders' 82.11 Hz)")
    # plane-strain ring (x-independent, W = 0), harmonics 2 and 3 against the Bessel frequency equation
    for n, guess in ((2, 91.8),) + (() if quick else ((3, 259.7),)):
        exact = ring_plane_strain_exact(n, guess)
        for nr in (2,) if quick else (2, 4):
            m = Mesh(np.linspace(R_IN, R_OUT, nr + 1), np.array([0.0, 0.001]), 2)
            f = frequencies(m, n, 1, free_ends=True, fix_w=True)
            check(f"plane-strain ring n = {n}, {nr} quadratic elements through the wall", f[0], exact,
                  1e-5 if nr == 2 else 1e-6)
    return ok


# ---------------------------------------------------------------- the study

def twenty(out):
    """The tube's 20 lowest frequencies from the per-harmonic solutions (MODES)."""
    return [out[n][m] for n, m in MODES]


def observed_order(f0, f1, f2):
    """Order q of a sequence halving h, from three values; nan when not monotone."""
    d0, d1 = f0 - f1, f1 - f2
    return math.log2(d0 / d1) if d0 * d1 > 0 and abs(d1) > 1e-12 * abs(f2) else float("nan")


def print_energy_shares():
    """Where each mode's strain energy is, by strain component (p = 4, level 1)."""
    m = tube_mesh(4, 1)
    print("Strain energy shares by component (1/2 sigma_i e_i; p = 4, level 1, face-tied ends):\n")
    print("| n | m | f (Hz) | e_rr | e_tt | e_xx | g_rt | g_tx | g_rx |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n, k in PER_N.items():
        f, u = frequencies(m, n, k, vectors=True)
        sh = energy_shares(m, n, u)
        for j in range(k):
            print(f"| {n} | {j + 1} | {f[j]:.4f} | " + " | ".join(f"{v:.4f}" for v in sh[:, j]) + " |")
    print()


def study(args):
    """Every mesh of the study, then the limits: h-Richardson (p = 2 and p = 4) and p-refinement at level 0."""
    print("made by: /usr/bin/python3 tools/bench/tube_harmonic_3d.py study > tools/bench/data/tube/harmonic3d.out\n")
    print("Closed-form checks (tube_harmonic_3d.py verify):")
    if not verify(args):
        sys.exit("tube_harmonic_3d.py: a closed-form check failed: no study")
    print()
    runs = {}
    plan = [("face", 2, lv) for lv in (0, 1, 2, 3)] + [("face", p, 0) for p in (3, 4, 5, 6)] + \
           [("face", 4, lv) for lv in (1, 2)] + [("face", 5, 1)] + [("soft", 4, lv) for lv in (0, 1, 2)]
    print("tube_harmonic_3d: 3-D elasticity, Fourier harmonics n = 0-4, Lagrange quadrilaterals of order p on the "
          f"(r, x) wall section; L = {L}, R = {R:.6f}, t = {T}, E = {E:g}, nu = {NU}, rho = {RHO:g}")
    print("mesh level 0: 2 elements through the wall, along x graded from t/4 at both ends by 1.5 up to 0.2 m; "
          "level k bisects every element k times. ends face: whole end faces tied; soft: U tied at r = R only.\n")
    print("| ends | p | level | nodes r x x | DOFs | CPU s | f (Hz), harmonic n = 0..4, lowest per n |")
    print("|---|---|---|---|---|---|---|")
    for ends, p, lv in plan:
        mesh, out, cpu = solve_all(p, lv, ends)
        runs[(ends, p, lv)] = out
        cells = "; ".join(f"n={n}: " + " ".join(f"{v:.7f}" for v in out[n]) for n in out)
        print(f"| {ends} | {p} | {lv} | {mesh.nr} x {mesh.nx} | {mesh.ndof} | {cpu:.1f} | {cells} |", flush=True)
        print(f"done {ends} p={p} level={lv}: {mesh.ndof} DOFs, {cpu:.1f} s", file=sys.stderr, flush=True)
    f = {k: twenty(v) for k, v in runs.items()}
    # limits
    h2 = [f[("face", 2, lv)] for lv in (1, 2, 3)]
    h4 = [f[("face", 4, lv)] for lv in (0, 1, 2)]
    pp = [f[("face", p, 0)] for p in (4, 5, 6)]

    def rich(seq):
        q = [observed_order(a, b, c) for a, b, c in zip(*seq)]
        lim = [c + (c - b) / (2 ** qi - 1) if qi == qi and qi > 0.5 else c for b, c, qi in zip(seq[1], seq[2], q)]
        return lim, q

    lim2, q2 = rich(h2)
    lim4, q4 = rich(h4)
    best = lim4
    # soft ends: U is tied at one point of the section, a constraint whose effect fades only logarithmically
    # with refinement (a point constraint in 2-D elasticity); the finest run is given, with its last change
    soft = [f[("soft", 4, lv)] for lv in (0, 1, 2)]
    lims = soft[2]
    print("\nLimits. h2: Richardson of p = 2 at levels 1, 2, 3 with the observed order q; h4: of p = 4 at levels "
          "0, 1, 2; p6: p = 6 at level 0 (no extrapolation). Reference = h4; its error estimate = the largest "
          "distance to h2, p6 and the finest p = 5 run (all upper bounds converge from above).\n")
    print("| mode | n | m | reference (Hz) | est. error | q (p=2) | q (p=4) | h2 / ref - 1 | p6 / ref - 1 "
          "| p5 level 1 / ref - 1 | soft ends, p = 4 level 2 (Hz) | soft / face - 1 | soft: last change |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for i, (n, m) in enumerate(MODES):
        others = [lim2[i], pp[2][i], f[("face", 5, 1)][i]]
        err = max(abs(o / best[i] - 1) for o in others)
        print(f"| {i + 1} | {n} | {m + 1} | {best[i]:.7f} | {err:.1e} | {q2[i]:.2f} | {q4[i]:.2f} | "
              f"{lim2[i] / best[i] - 1:+.1e} | {pp[2][i] / best[i] - 1:+.1e} | "
              f"{f[('face', 5, 1)][i] / best[i] - 1:+.1e} | {lims[i]:.7f} | {lims[i] / best[i] - 1:+.1e} | "
              f"{soft[2][i] / soft[1][i] - 1:+.1e} |")
    print()
    print_energy_shares()
    for i, (n, m) in enumerate(MODES):
        others = [lim2[i], pp[2][i], f[("face", 5, 1)][i]]
        err = max(abs(o / best[i] - 1) for o in others)
        print(f"mode {i + 1:2d} n {n} m {m + 1} face {best[i]:.7f} soft {lims[i]:.7f} err {err:.1e}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["verify", "check", "solve", "study", "energy"])
    ap.add_argument("--p", type=int, default=2)
    ap.add_argument("--level", type=int, default=0)
    ap.add_argument("--n", type=int, default=1)
    ap.add_argument("--ends", choices=["face", "soft"], default="face")
    args = ap.parse_args()
    if args.what in ("verify", "check"):
        sys.exit(0 if verify(args) else 1)
    if args.what == "study":
        study(args)
        return
    if args.what == "energy":
        print_energy_shares()
        return
    if args.what == "solve":
        m = tube_mesh(args.p, args.level)
        t0 = time.process_time()
        f = frequencies(m, args.n, PER_N.get(args.n, 3), args.ends)
        print(f"p {args.p} level {args.level}: {len(m.r)} x {len(m.x)} nodes, {m.ndof} DOFs, "
              f"{time.process_time() - t0:.1f} s CPU:", " ".join(f"{v:.9f}" for v in f))
        return


if __name__ == "__main__":
    main()
