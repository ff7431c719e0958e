"""The view and export files (issue 17 items 2, 3, 5), read by the readers users have.

genmodes --views --export mbdyn on the tiny beam of tests/tools/data, then
mbrun --views on a pinned beam carrying a rigid bob. Checked against what the
modal file and the engine's own output signals say (h5py), never against the
writers' earlier output:
  - VTKHDF (VTK's vtkHDFReader, what ParaView uses): point and cell counts, the
    section radius from the spec, interface positions and each mode's
    displacement and rotation at the interface nodes against /interfaces;
  - MSH 4.1 (gmsh's Python API): one view per mode, the same values;
  - a mode rendered off screen (VTK, under Xvfb) is not blank;
  - the MBDyn files, re-read by MBDyn's own grammar (read_fem below, more
    strictly than MBDyn): the default .fem by MBDyn 1.7.3's (groups 1-13,
    any other refused), the .invariants.fem by its development sources'
    (14-18 too, never with 11). Modal mass, stiffness and damping, mass,
    centre of mass, inertia (parallel-axis theorem back to q), shapes at
    interfaces; group 11's masses summing to /rigid/mass; on a lumped-mass
    beam, group 11 against the spec's numbers and MBDyn's node sums over it
    (mass, first moment, I_q, Inv3, Inv4, modal mass) against the modal
    file; invariants 3, 4 (groups 14, 15) against alpha, h, and 8, 5, 9
    (groups 16-18) recomputed as node sums over the file's own nodes and
    shapes with the spec's lumped masses and section inertias, by MBDyn's
    definitions and the rotary terms of modes/modal_integrals.hpp, and
    against the modal file's M_i, Y_ik, P_ik by the identities of
    modes/mbdyn_export.hpp;
  - with ParaView 5.11's Python (Debian python3-paraview, which replaces
    python3-vtk9: tools/setup-deps; skipped when absent), off screen under
    Xvfb: File > Open of the .modes.hdf (VTKHDF reader, "HDFReader") and the
    run's .views.xdmf with both XDMF readers (Xdmf3ReaderS and the legacy
    XDMFReader): time steps, points and every point field of a frame
    against the HDF5 datasets, the tip against the engine's signal, and a
    PNG of the frame that is not blank (and a blank one that the check sees);
  - the run's XDMF time series (read as an XDMF reader does: the XML and the
    HDF5 datasets it names, independently of ParaView's readers):
    at t = 0 the undeformed mesh turned by the pin's q0, later the beam's tip
    node where the engine's signal beam.tip.position puts it, and the rigid
    bob's frame at the deformed tip, its triad along beam.tip.quaternion.
Run by CTest as views.python (tests/tools/CMakeLists.txt) with GENMODES_EXE,
MBRUN_EXE and FMBD_SOURCE_DIR set.
"""
import math
import os
import re
import subprocess
import sys

import h5py
import numpy as np
import pytest

SOURCE = os.environ.get("FMBD_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "../.."))
sys.path.insert(0, os.path.join(SOURCE, "tools"))
import render_views  # noqa: E402

GENMODES = os.environ.get("GENMODES_EXE", os.path.join(SOURCE, "build/release/tools/genmodes"))
MBRUN = os.environ.get("MBRUN_EXE", os.path.join(SOURCE, "build/release/tools/mbrun"))
TOL = 1e-12        # relative: values passed through text or HDF5 at full precision
TOL_TEXT = 1e-13   # relative: %.17e text
TOL_RUN = 1e-9     # relative to the beam length: two paths through the engine's kinematics
Q0_DEG = 30.0      # the pin's initial angle in the scene below

SCENE = """
description: views test, pinned beam with a rigid bob at its tip
units: SI
terms: {first_order: on, second_order: on, geometric_stiffness: off}
bodies:
  - {name: beam, type: flexible, modal_file: beam.pinned-augmented.h5}
  - {name: bob, type: rigid, mass: 0.5, centre: [0.05, 0, 0], inertia: [0.001, 0.001, 0.001],
     interfaces: {end: [0.1, 0, 0]}}
joints:
  - {name: pin, type: revolute, parent: world, child: beam, axis: [0, 0, 1], q0: [%g], u0: [0]}
  - {name: weld, type: locked, parent: beam, interface: tip, child: bob}
loads:
  - {name: push, body: beam, interface: tip, force: [0, 1.0, 0.2], frame: body,
     profile: {type: pulse, amplitude: 1.0, start: 0, duration: 0.05}}
integrator: {method: cvode-bdf, rtol: 1.0e-10, atol: 1.0e-13}
t_end: 0.5
output:
  interval: 0.05
  signals: [joints, {body: beam, interface: tip}]
""" % Q0_DEG


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    d = tmp_path_factory.mktemp("views")
    subprocess.run([GENMODES, os.path.join(SOURCE, "tests/tools/data/beam.yaml"), "-o", str(d), "--views",
                    "--export", "mbdyn", "-q"], check=True, stdout=subprocess.DEVNULL)
    return d


def modal(path):
    with h5py.File(path, "r") as f:
        d = {k: f[k][()] for k in ("/modes/frequency_hz", "/modes/modal_mass", "/modes/modal_stiffness",
                                   "/modes/modal_damping", "/zeroth/alpha", "/zeroth/h", "/rigid/mass",
                                   "/rigid/r_qc", "/rigid/I_q")}
        d["interfaces"] = {n: {k: f[f"/interfaces/{n}/{k}"][()] for k in ("node", "position", "phi", "phi_rot")}
                           for n in f["/interfaces"]}
    return d


def close(a, b, tol, scale=None):
    a, b = np.asarray(a, float), np.asarray(b, float)
    s = scale if scale is not None else max(np.abs(b).max(), 1e-300)
    return np.abs(a - b).max() <= tol * s


@pytest.mark.parametrize("mode_set", ["pinned", "pinned-augmented"])
def test_vtkhdf_opens_in_vtk_and_matches_the_modal_file(out, mode_set):
    path = str(out / f"beam.{mode_set}.modes.hdf")
    g = render_views.load_mode_grid(path)
    m = modal(str(out / f"beam.{mode_set}.h5"))
    # tests/tools/data/beam.geo: a unit line of 10 beam elements.
    assert g.GetNumberOfPoints() == 11 and g.GetNumberOfCells() == 10
    radius = g.GetCellData().GetArray("section_radius")
    # sqrt((Iy + Iz) / A) of the spec's section
    assert all(abs(radius.GetValue(c) - math.sqrt(5.0e-6)) < 1e-15 for c in range(10))
    disp, rot, freq = render_views.mode_fields(path)
    assert close(freq, m["/modes/frequency_hz"], TOL)
    for i, f in enumerate(m["/modes/frequency_hz"]):
        assert f"({f:.5g} Hz)" in disp[i]
    with h5py.File(path, "r") as f:
        tags = list(f["fmbd/node_tags"][()])
        origin = f["fmbd/origin"][()]
    pts = np.array([g.GetPoint(i) for i in range(g.GetNumberOfPoints())])
    for name, itf in m["interfaces"].items():
        n = tags.index(itf["node"])
        assert close(pts[n] - origin, itf["position"], TOL, scale=1.0), name
        for i in range(len(freq)):
            u = g.GetPointData().GetArray(disp[i]).GetTuple3(n)
            r = g.GetPointData().GetArray(rot[i]).GetTuple3(n)
            assert close(u, itf["phi"][i], TOL, scale=np.abs(itf["phi"]).max() + 1e-300), (name, i)
            assert close(r, itf["phi_rot"][i], TOL, scale=np.abs(itf["phi_rot"]).max() + 1e-300), (name, i)


def test_msh_opens_in_gmsh_with_one_view_per_mode(out):
    gmsh = pytest.importorskip("gmsh")
    m = modal(str(out / "beam.pinned.h5"))
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(str(out / "beam.pinned.modes.msh"))
        views = gmsh.view.getTags()
        assert len(views) == len(m["/modes/frequency_hz"])
        node_tags, coords, _ = gmsh.model.mesh.getNodes()
        assert len(node_tags) == 11
        xyz = dict(zip(node_tags, np.asarray(coords).reshape(-1, 3)))
        for i, v in enumerate(views):
            name = gmsh.option.getString(f"View[{gmsh.view.getIndex(v)}].Name")
            assert name.startswith(f"mode {i + 1} (")
            _, tags, data, time, ncomp = gmsh.view.getModelData(v, 0)
            assert ncomp == 3 and abs(time - m["/modes/frequency_hz"][i]) <= TOL * time
            by_tag = dict(zip(tags, np.asarray(data).reshape(-1, 3)))
            for itf in m["interfaces"].values():
                assert close(by_tag[itf["node"]], itf["phi"][i], TOL, scale=np.abs(itf["phi"]).max())
        # the root interface (q) sits at the mesh's own coordinates, the tip 1 further along x
        assert close(xyz[m["interfaces"]["tip"]["node"]] - xyz[m["interfaces"]["root"]["node"]],
                     m["interfaces"]["tip"]["position"], TOL, scale=1.0)
    finally:
        gmsh.finalize()


def test_one_mode_renders_off_screen_to_a_picture_that_is_not_blank(out, tmp_path):
    actors, _ = render_views.mode_actor(str(out / "beam.pinned.modes.hdf"), (0,), (0.8, 0.2, 0.1))
    png = str(tmp_path / "mode1.png")
    render_views.render_png([("mode 1", actors)], png, size=(300, 200))
    assert render_views.non_background_fraction(png) > 0.01
    blank = str(tmp_path / "blank.png")
    render_views.render_png([("", [])], blank, size=(300, 200))
    assert render_views.non_background_fraction(blank) < 0.001  # the check itself can fail


# MBDyn's modal FEM file as MBDyn's own reader takes it (struct/modal.cc; the
# input manual's "FEM File Format"): lines are skipped up to a "** RECORD GROUP n"
# line or "** END OF FILE"; group 1 comes first and skips exactly one comment
# line; every other group is a stream of whitespace-separated numbers whose
# count the header fixes, except that each mode of group 8 is led by one line
# that is empty or starts with "**". MBDyn 1.7.3 (the latest release) knows
# groups 1-13 and refuses any other; its development sources also read 14-18
# (and 19, stress stiffening) and add group 11's node sums to 14-18.
MBDYN_RELEASE_GROUPS = set(range(1, 14))
MBDYN_DEVELOP_GROUPS = set(range(1, 19))  # 19 (stress stiffening) is not written by us
MBDYN_REQUIRED = {1, 2, 5, 6, 7, 8, 9, 10}
NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?")


class FemStream:
    """The reader's two operations on the text: getline and operator>>."""

    def __init__(self, path):
        self.path, self.text, self.pos = path, open(path).read(), 0

    def at_end(self):
        return self.pos >= len(self.text)

    def line_number(self):
        return self.text.count("\n", 0, self.pos) + 1

    def getline(self):
        end = self.text.find("\n", self.pos)
        end = len(self.text) if end < 0 else end
        line, self.pos = self.text[self.pos:end], end + 1
        # MBDyn reads lines into a BUFSIZ buffer, and a longer one ends its reading of the file
        assert len(line) < 8192, f"{self.path}:{self.line_number() - 1}: a line MBDyn reads whole is too long"
        return line

    def token(self):
        m = re.compile(r"\s*(\S+)").match(self.text, self.pos)
        assert m, f"{self.path}: unexpected end of file"
        self.pos = m.end()
        return m.group(1)

    def numbers(self, count, group):
        out = []
        for _ in range(count):
            t = self.token()
            assert NUMBER.fullmatch(t), f"{self.path}:{self.line_number()}: group {group}: expected a number, found {t!r}"
            out.append(float(t))
        return np.array(out)


def read_fem(path, known):
    """The record groups of an MBDyn FEM file, read by MBDyn's grammar with the groups `known`, more strictly
    than MBDyn: a group must hold exactly the values its header counts (MBDyn would skip extra lines), and a
    node's three translational masses in group 11 must be equal (MBDyn warns and uses the first)."""
    f, groups = FemStream(path), {}
    while not f.at_end():
        line = f.getline()
        if line.startswith("** END OF FILE"):
            break
        if not line.startswith("** RECORD GROUP "):
            assert not line.strip() or line.startswith("**"), f"{path}:{f.line_number() - 1}: data outside a group"
            continue
        m = re.match(r"\d+", line[len("** RECORD GROUP "):])
        assert m, f"{path}: unable to parse RECORD GROUP number in {line!r}"
        rg = int(m.group())
        assert rg in known, f"{path}: RECORD GROUP {rg} unhandled"
        assert rg == 1 or 1 in groups, f"{path}: RECORD GROUP 1 not parsed yet; cannot parse RECORD GROUP {rg}"
        assert rg not in groups, f"{path}: RECORD GROUP {rg} already parsed"
        if rg == 1:
            f.getline()  # the one comment line
            rev = f.token()
            nn, nnormal, nattached, nconstraint, nrejected = (int(f.token()) for _ in range(5))
            assert nrejected == 0  # rejected modes would lead group 8: we write none
            nm = nnormal + nattached + nconstraint - nrejected
            groups[1] = (rev, nn, nm)
        elif rg == 8:
            shapes = []
            for j in range(nm):
                head = f.getline()
                assert not head or head.startswith("**"), f"{path}: '**' expected before mode #{j + 1} of {nm}"
                shapes.append(f.numbers(6 * nn, 8).reshape(nn, 6))
                assert not f.getline().strip(), f"{path}: group 8, mode #{j + 1}: more than {6 * nn} values"
            groups[8] = np.array(shapes)
            continue
        elif rg == 2:
            groups[2] = [f.token() for _ in range(nn)]
        else:
            size = {3: nm, 4: nm, 5: nn, 6: nn, 7: nn, 9: nm * nm, 10: nm * nm, 11: 6 * nn, 12: 13, 13: nm * nm,
                    14: 3 * nm, 15: 3 * nm, 16: 9 * nm, 17: 3 * nm * nm, 18: 9 * nm * nm}[rg]
            groups[rg] = f.numbers(size, rg)
        assert not f.getline().strip(), f"{path}:{f.line_number() - 1}: group {rg}: more values than the header counts"
    missing = MBDYN_REQUIRED - set(groups)
    assert not missing, f"{path}: incomplete input file, record groups {sorted(missing)} missing"
    rev, nn, nm = groups[1]
    fem = {"rev": rev, "nn": nn, "nm": nm, "groups": set(groups), "labels": [int(x) for x in groups[2]],
           "xyz": np.column_stack([groups[5], groups[6], groups[7]]), "shapes": groups[8],
           "M": groups[9].reshape(nm, nm), "K": groups[10].reshape(nm, nm)}
    for g in (3, 4):
        assert g not in groups or not groups[g].any()
    if 13 in groups:
        fem["D"] = groups[13].reshape(nm, nm)
    if 11 in groups:
        lumped = groups[11].reshape(nn, 6)
        assert (lumped[:, 1] == lumped[:, 0]).all() and (lumped[:, 2] == lumped[:, 0]).all()
        fem["node_mass"], fem["node_J"] = lumped[:, 0], lumped[:, 3:]
    if 12 in groups:
        rigid = groups[12]
        fem["mass"], fem["x_cm"], fem["J_cm"] = rigid[0], rigid[1:4], rigid[4:13].reshape(3, 3)
    if 14 in groups:  # three rows; columns: mode j slow, then mode k, then the 3x3's column
        fem["inv3"], fem["inv4"] = groups[14].reshape(3, nm), groups[15].reshape(3, nm)
        fem["inv8"] = groups[16].reshape(3, nm, 3).transpose(1, 0, 2)          # [j] 3x3
        fem["inv5"] = groups[17].reshape(3, nm, nm).transpose(1, 2, 0)         # [j, k] 3
        fem["inv9"] = groups[18].reshape(3, nm, nm, 3).transpose(1, 2, 0, 3)   # [j, k] 3x3
    return fem


def mbdyn_lumped_invariants(fem):
    """What MBDyn builds from group 11 (struct/modal.cc, the loop over FEM nodes): mass, first moment and
    inertia about the FEM origin, Inv3 = sum m phi, Inv4 = sum m x phi + J theta (J the node's diagonal),
    and the modal mass sum m phi_j . phi_k + theta_j . J theta_k that it compares with group 9."""
    m, x, J = fem["node_mass"], fem["xyz"], fem["node_J"]
    U, V = fem["shapes"][:, :, :3], fem["shapes"][:, :, 3:]
    inertia = sum(np.diag(J[n]) + m[n] * (x[n] @ x[n] * np.eye(3) - np.outer(x[n], x[n])) for n in range(len(m)))
    return {"mass": m.sum(), "first_moment": m @ x, "I_q": inertia,
            "inv3": np.einsum("n,jna->aj", m, U),
            "inv4": np.einsum("n,jna->aj", m, np.cross(x[None], U)) + np.einsum("na,jna->aj", J, V),
            "modal_mass": np.einsum("n,jna,kna->jk", m, U, U) + np.einsum("na,jna,kna->jk", J, V, V)}


@pytest.mark.parametrize("mode_set", ["pinned", "pinned-augmented"])
def test_mbdyn_fem_file_matches_the_modal_file(out, mode_set):
    fem = read_fem(str(out / f"beam.{mode_set}.fem"), MBDYN_RELEASE_GROUPS)
    assert fem["groups"] == set(range(1, 14))  # 11 (the lumped mass) included: MBDyn builds its invariants from it
    m = modal(str(out / f"beam.{mode_set}.h5"))
    nm = len(m["/modes/frequency_hz"])
    assert fem["nm"] == nm and fem["nn"] == 11 and len(fem["labels"]) == 11
    for key, ours in (("M", "/modes/modal_mass"), ("K", "/modes/modal_stiffness"), ("D", "/modes/modal_damping")):
        assert close(fem[key], m[ours], TOL_TEXT, scale=np.abs(m[ours]).max() + 1e-300), key
    # omega^2 of the stiffness diagonal over the mass-normalised-with-augmentation modes: K_ii = (2 pi f_i)^2
    assert close(np.diag(fem["K"]), (2 * np.pi * m["/modes/frequency_hz"]) ** 2, 1e-10)
    assert close(fem["mass"], m["/rigid/mass"], TOL_TEXT)
    assert close(fem["x_cm"], m["/rigid/r_qc"], TOL_TEXT, scale=1.0)
    r = m["/rigid/r_qc"]
    I_q = fem["J_cm"] + fem["mass"] * (r @ r * np.eye(3) - np.outer(r, r))  # parallel axes back to q
    assert close(I_q, m["/rigid/I_q"], 1e-12)
    # Group 11 is the consistent-mass body's lumped mass: the same total mass (the zeroth-order integral
    # /rigid/mass) and, on this straight uniform beam, the same first moment m r_qc; the body alone, the
    # augmentation's 0.5 at the tip not included.
    lumped = mbdyn_lumped_invariants(fem)
    assert close(lumped["mass"], m["/rigid/mass"], TOL_TEXT)
    assert close(lumped["first_moment"], m["/rigid/mass"] * r, 1e-12, scale=m["/rigid/mass"])
    # MBDyn's coupling invariants from the lumped mass are not the consistent-mass file's: the header says
    # by how much, as the node sums here find it (1.4e-2, 2.4e-2, 4.8e-2 on these 10 elements).
    said = re.search(r"modal mass by (\S+), (\S+), (\S+) \(relative\)", open(out / f"beam.{mode_set}.fem").read())
    rel = lambda a, b: np.abs(a - b).max() / np.abs(b).max()
    found = (rel(lumped["inv3"].T, m["/zeroth/alpha"]), rel(lumped["inv4"].T, m["/zeroth/h"]),
             rel(lumped["modal_mass"], m["/modes/modal_mass"]))
    # The header prints 4 significant digits (rounding below 5e-4 of each figure): 2e-3 is that with a margin.
    assert close([float(x) for x in said.groups()], found, 2e-3) and min(found) > 1e-3
    for name, itf in m["interfaces"].items():
        n = fem["labels"].index(itf["node"])
        assert close(fem["xyz"][n], itf["position"], TOL_TEXT, scale=1.0), name
        assert close(fem["shapes"][:, n, :3], itf["phi"], TOL_TEXT, scale=np.abs(itf["phi"]).max() + 1e-300), name
        assert close(fem["shapes"][:, n, 3:], itf["phi_rot"], TOL_TEXT, scale=np.abs(itf["phi_rot"]).max() + 1e-300)


def test_mbdyn_release_reader_refuses_the_invariants_flavour(out, tmp_path):
    # The grammar above is strict enough to fail: the development flavour's groups 14-18 are unknown to 1.7.3.
    subprocess.run([GENMODES, os.path.join(SOURCE, "tests/tools/data/beam.yaml"), "-o", str(tmp_path), "--set",
                    "pinned", "--export", "mbdyn-invariants", "-q"], check=True, stdout=subprocess.DEVNULL)
    path = str(tmp_path / "beam.pinned.invariants.fem")
    with pytest.raises(AssertionError, match="RECORD GROUP 14 unhandled"):
        read_fem(path, MBDYN_RELEASE_GROUPS)
    fem = read_fem(path, MBDYN_DEVELOP_GROUPS)
    # the development reader adds group 11's node sums to 14-18: the flavour must not hold both
    assert 11 not in fem["groups"] and {12, 13, 14, 15, 16, 17, 18} <= fem["groups"]
    assert not os.path.exists(tmp_path / "beam.pinned.fem")


# The tiny beam with a lumped mass: its integrals are node sums a test can redo.
LUMPED_SPEC = """
body: beam
units: SI
mesh: %s
mass_matrix: lumped
materials:
  unit: {E: 1.0e6, nu: 0.3, density: 1.0}
sets:
  beam:
    material: unit
    beam: {A: 1.0, Iy: 4.0e-6, Iz: 1.0e-6, J: 5.0e-6, orientation: [0, 1, 0]}
interfaces:
  - {name: root, node: root, role: inboard, joint: {type: revolute, axis: [0, 0, 1]}}
  - {name: tip, node: tip, role: outboard}
mode_sets:
  - {name: pinned, boundary: {root: {pinned: [[0, 0, 1]]}}, modes: 6}
""" % os.path.join(SOURCE, "tests/tools/data/beam.geo")


def skew(a):
    return np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])


def lumped_beam(x):
    """The lumped mass of LUMPED_SPEC's beam from the spec's numbers (rho A = 1, density 1): half of each
    element at its nodes, and half its section inertia rho L diag(Iy + Iz, Iy, Iz) (element axes = model
    axes: the beam lies along x with v along y)."""
    order = np.argsort(x[:, 0])
    m, J = np.zeros(len(x)), np.zeros((len(x), 3, 3))
    for a, b in zip(order[:-1], order[1:]):
        L = np.linalg.norm(x[b] - x[a])
        for n in (a, b):
            m[n] += 0.5 * L
            J[n] += 0.5 * L * np.diag([5.0e-6, 4.0e-6, 1.0e-6])
    assert abs(m.sum() - 1.0) < 1e-14
    return m, J


def test_mbdyn_invariants_from_group_11_are_the_modal_files_on_a_lumped_mass(tmp_path):
    (tmp_path / "lumped.yaml").write_text(LUMPED_SPEC)
    subprocess.run([GENMODES, str(tmp_path / "lumped.yaml"), "-o", str(tmp_path), "--export", "mbdyn", "-q"],
                   check=True, stdout=subprocess.DEVNULL)
    fem = read_fem(str(tmp_path / "beam.pinned.fem"), MBDYN_RELEASE_GROUPS)
    m_spec, J_spec = lumped_beam(fem["xyz"])
    assert close(fem["node_mass"], m_spec, 1e-12) and close(fem["node_J"], np.diagonal(J_spec, axis1=1, axis2=2), 1e-12)
    got = mbdyn_lumped_invariants(fem)
    want = modal(str(tmp_path / "beam.pinned.h5"))
    assert close(got["mass"], want["/rigid/mass"], 1e-13)
    assert close(got["first_moment"], want["/rigid/mass"] * want["/rigid/r_qc"], 1e-12, scale=1.0)
    assert close(got["I_q"], want["/rigid/I_q"], 1e-12)
    assert close(got["inv3"].T, want["/zeroth/alpha"], 1e-12)
    assert close(got["inv4"].T, want["/zeroth/h"], 1e-12)
    assert close(got["modal_mass"], want["/modes/modal_mass"], 1e-12)  # group 9's constraint (input manual)
    assert close(fem["M"], want["/modes/modal_mass"], TOL_TEXT)


def test_mbdyn_invariants_8_5_9_are_the_node_sums_of_a_lumped_mass(tmp_path):
    (tmp_path / "lumped.yaml").write_text(LUMPED_SPEC)
    subprocess.run([GENMODES, str(tmp_path / "lumped.yaml"), "-o", str(tmp_path), "--export", "mbdyn-invariants",
                    "-q"], check=True, stdout=subprocess.DEVNULL)
    fem = read_fem(str(tmp_path / "beam.pinned.invariants.fem"), MBDYN_DEVELOP_GROUPS)
    nm, x = fem["nm"], fem["xyz"]
    m, J = lumped_beam(x)
    U, V = fem["shapes"][:, :, :3], fem["shapes"][:, :, 3:]  # [mode, node, 3]
    inv8 = np.zeros((nm, 3, 3))
    inv5 = np.zeros((nm, nm, 3))
    inv9 = np.zeros((nm, nm, 3, 3))
    for n in range(len(x)):
        f, Jn = x[n], J[n]
        for j in range(nm):
            # MBDyn's Inv8_j = -sum m [f]x [U_j]x; rotary: the transpose of M_j's
            # 1/2([th]J - J[th]) + 1/2 [J th]x (modes/modal_integrals.hpp)
            th = V[j, n]
            rot_M = 0.5 * (skew(th) @ Jn - Jn @ skew(th)) + 0.5 * skew(Jn @ th)
            inv8[j] += -m[n] * skew(f) @ skew(U[j, n]) + rot_M.T
            for k in range(nm):
                tk = V[k, n]
                # Inv5_jk = sum m U_j x U_k; rotary: Y_jk's th_j x (J th_k) - 1/2 J (th_j x th_k)
                inv5[j, k] += m[n] * np.cross(U[j, n], U[k, n]) + np.cross(th, Jn @ tk) - 0.5 * Jn @ np.cross(th, tk)
                # Inv9_jk = sum m [U_j]x [U_k]x; rotary: -P_kj's
                # 1/2([th_k][th_j]J + J[th_j][th_k]) - [th_k]J[th_j]
                rot_P_kj = 0.5 * (skew(tk) @ skew(th) @ Jn + Jn @ skew(th) @ skew(tk)) - skew(tk) @ Jn @ skew(th)
                inv9[j, k] += m[n] * skew(U[j, n]) @ skew(U[k, n]) - rot_P_kj
    for name, ours, want in (("inv8", fem["inv8"], inv8), ("inv5", fem["inv5"], inv5), ("inv9", fem["inv9"], inv9)):
        assert np.abs(want).max() > 0, name
        assert close(ours, want, 1e-11), (name, np.abs(ours - want).max(), np.abs(want).max())
    # The same groups against the modal file's datasets by the identities of modes/mbdyn_export.hpp.
    with h5py.File(tmp_path / "beam.pinned.h5", "r") as h:
        M, Y, P = h["/first/M"][()], h["/first/Y"][()], h["/second/P"][()]
        assert h["/first"].attrs["includes_rotary_terms"] == 1
    assert close(fem["inv8"], M.transpose(0, 2, 1), TOL_TEXT)
    assert close(fem["inv5"], Y, TOL_TEXT)
    assert close(fem["inv9"], -P.transpose(1, 0, 2, 3), TOL_TEXT)
    want = modal(str(tmp_path / "beam.pinned.h5"))
    assert close(fem["inv3"].T, want["/zeroth/alpha"], TOL_TEXT, scale=np.abs(want["/zeroth/alpha"]).max())
    assert close(fem["inv4"].T, want["/zeroth/h"], TOL_TEXT, scale=np.abs(want["/zeroth/h"]).max())


@pytest.fixture(scope="module")
def run(out):
    (out / "run.yaml").write_text(SCENE)  # mbrun -o DIR writes DIR/run.h5, DIR/run.views.xdmf
    subprocess.run([MBRUN, str(out / "run.yaml"), "-o", str(out), "--views", "-q"], check=True,
                   stdout=subprocess.DEVNULL, cwd=str(out))
    return out


def rot_z(deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def quat_matrix(w, x, y, z):
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def test_run_views_follow_the_engine(run):
    steps = render_views.xdmf_steps(str(run / "run.views.xdmf"))
    with h5py.File(run / "run.h5", "r") as f:
        time = f["time"][()]
        tip = f["signals/beam.tip.position"][()]
        tip_q = f["signals/beam.tip.quaternion"][()]
    assert len(steps) == len(time) and close([t for t, _ in steps], time, TOL, scale=1.0)
    g = render_views.load_mode_grid(str(run / "beam.pinned-augmented.modes.hdf"))
    x0 = np.array([g.GetPoint(i) for i in range(g.GetNumberOfPoints())])
    with h5py.File(run / "beam.pinned-augmented.modes.hdf", "r") as f:
        origin, tags = f["fmbd/origin"][()], list(f["fmbd/node_tags"][()])
    with h5py.File(run / "beam.pinned-augmented.h5", "r") as f:
        tip_node = int(f["/interfaces/tip/node"][()])
    # t = 0: the undeformed mesh about q, turned by the pin's q0 about z at W's origin
    beam0 = steps[0][1]["beam"]
    assert len(beam0["cells"]) == 10 and beam0["points"].shape == (11, 3)
    assert close(beam0["points"], (rot_z(Q0_DEG) @ (x0 - origin).T).T, TOL_RUN, scale=1.0)
    assert not np.abs(beam0["elastic_displacement"]).any()
    moved = 0
    for k, (t, bodies) in enumerate(steps):
        n = tags.index(tip_node)
        assert close(bodies["beam"]["points"][n], tip[k], TOL_RUN, scale=1.0), t
        # the bob's frame origin (point 0) is the deformed tip; its x triad (cells 0..2 from point 0) along R_WN x
        bob = bodies["bob"]
        assert close(bob["points"][0], tip[k], TOL_RUN, scale=1.0), t
        R = quat_matrix(*tip_q[k])
        x_axis = bob["points"][bob["cells"][0][1][1]] - bob["points"][0]
        assert close(x_axis / np.linalg.norm(x_axis), R[:, 0], TOL_RUN, scale=1.0), t
        moved = max(moved, np.abs(bodies["beam"]["elastic_displacement"]).max())
    assert moved > 1e-4  # the push deflects the beam: the comparison above saw elastic motion


def test_run_views_refuse_a_body_without_mode_views(run, tmp_path):
    # the modal file alone, copied without its views
    import shutil
    shutil.copy(run / "beam.pinned-augmented.h5", tmp_path)
    (tmp_path / "run.yaml").write_text(SCENE)
    p = subprocess.run([MBRUN, str(tmp_path / "run.yaml"), "-o", str(tmp_path), "--views", "-q"],
                       capture_output=True, text=True, cwd=str(tmp_path))
    assert p.returncode == 1
    assert "beam.pinned-augmented.modes.hdf" in p.stderr and "genmodes --views" in p.stderr
    assert not (tmp_path / "run.views.xdmf").exists() and not (tmp_path / "run.h5").exists()


def test_run_views_refuse_mode_views_of_another_set(run, tmp_path):
    # the pinned set's views under the augmented set's name: same mesh and source, other frequencies
    import shutil
    shutil.copy(run / "beam.pinned-augmented.h5", tmp_path)
    shutil.copy(run / "beam.pinned.modes.hdf", tmp_path / "beam.pinned-augmented.modes.hdf")
    (tmp_path / "run.yaml").write_text(SCENE)
    p = subprocess.run([MBRUN, str(tmp_path / "run.yaml"), "-o", str(tmp_path), "--views", "-q"],
                       capture_output=True, text=True, cwd=str(tmp_path))
    assert p.returncode == 1 and "mode 1 at" in p.stderr and "the modal file has" in p.stderr, p.stderr
    assert not (tmp_path / "run.views.xdmf").exists()


@pytest.fixture(scope="module")
def plate(tmp_path_factory):
    d = tmp_path_factory.mktemp("plate")
    subprocess.run([GENMODES, os.path.join(SOURCE, "tests/views/data/plate.yaml"), "-o", str(d), "--views", "-q"],
                   check=True, stdout=subprocess.DEVNULL)
    return d


def test_shell_views_hold_the_faces_and_the_rigid_link_motion(plate):
    import vtkmodules.all as vtk
    path = str(plate / "plate.free.modes.hdf")
    g = render_views.load_mode_grid(path)
    types = [g.GetCellType(c) for c in range(g.GetNumberOfCells())]
    # tests/views/data/plate.geo: 4 x 2 quadrilaterals, triangles in the second surface, 3 edge nodes tied to root
    assert types.count(vtk.VTK_QUAD) == 8 and types.count(vtk.VTK_TRIANGLE) > 0
    assert types.count(vtk.VTK_LINE) == 3
    kind = g.GetCellData().GetArray("kind")
    thickness = g.GetCellData().GetArray("thickness")
    for c, t in enumerate(types):
        assert (kind.GetValue(c) == 1) == (t != vtk.VTK_LINE)
        assert thickness.GetValue(c) == (0.01 if t != vtk.VTK_LINE else 0.0)
    disp, rot, _ = render_views.mode_fields(path)
    with h5py.File(path, "r") as f:
        tags = list(f["fmbd/node_tags"][()])
    m = modal(str(plate / "plate.free.h5"))
    r = tags.index(m["interfaces"]["root"]["node"])
    x = np.array([g.GetPoint(i) for i in range(g.GetNumberOfPoints())])
    links = [g.GetCell(c) for c in range(g.GetNumberOfCells()) if types[c] == vtk.VTK_LINE]
    for i in range(len(disp)):
        u = np.array([g.GetPointData().GetArray(disp[i]).GetTuple3(n) for n in range(len(x))])
        w = np.array([g.GetPointData().GetArray(rot[i]).GetTuple3(n) for n in range(len(x))])
        scale = np.abs(u).max()
        assert scale > 0
        for cell in links:
            a, b = cell.GetPointId(0), cell.GetPointId(1)
            assert a == r
            # RBE2: the dependent follows the reference's rigid motion
            assert close(u[b], u[a] + np.cross(w[a], x[b] - x[a]), 1e-10, scale=scale)
            assert close(w[b], w[a], 1e-10, scale=np.abs(w).max())
    gmsh = pytest.importorskip("gmsh")
    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(str(plate / "plate.free.modes.msh"))
        etypes, etags, _ = gmsh.model.mesh.getElements()
        counts = dict(zip(etypes, (len(t) for t in etags)))
        assert counts.get(3) == 8 and counts.get(2, 0) == types.count(vtk.VTK_TRIANGLE) and counts.get(1) == 3
        assert len(gmsh.view.getTags()) == len(disp)
    finally:
        gmsh.finalize()


def paraview_open(path, *options):
    """What ParaView's readers make of a file (tests/views/paraview_open.py in its own process, options as
    there), or skip when ParaView's Python (Debian python3-paraview) is not installed."""
    import importlib.util
    import json
    if importlib.util.find_spec("paraview") is None:
        pytest.skip("ParaView's Python (python3-paraview) is not installed")
    cmd = [sys.executable, os.path.join(os.path.dirname(__file__), "paraview_open.py"), str(path), *map(str, options)]
    for _ in range(3):
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        # ParaView's X window now and then fails to connect to the shared Xvfb ("bad X server connection",
        # about one run in ten on this busy machine): that is the display, not the reader, so try again
        if "bad X server connection" not in p.stderr:
            break
    for line in p.stdout.splitlines():
        if line.startswith("PARAVIEW_JSON "):
            return json.loads(line[len("PARAVIEW_JSON "):])
    raise AssertionError(f"ParaView could not open {path} (exit {p.returncode}): {p.stdout[:2000]} {p.stderr[:3000]}")


def test_paraview_opens_the_mode_views_by_their_extension(out, tmp_path):
    path = out / "beam.pinned.modes.hdf"
    png = tmp_path / "mode.png"
    got = paraview_open(path, "--png", png)
    disp, rot, _ = render_views.mode_fields(str(path))
    assert got["reader"] == "HDFReader" and got["points"] == 11 and got["cells"] == 10
    assert set(disp + rot) <= set(got["point_arrays"])
    assert {"section_radius", "thickness", "kind"} <= set(got["cell_arrays"])
    (block,) = got["blocks"]
    with h5py.File(path, "r") as f:  # what ParaView shows is what the file holds
        assert close(block["points"], f["VTKHDF/Points"][()], TOL, scale=1.0)
        for name in disp + rot:
            want = f[f"VTKHDF/PointData/{name}"][()]
            assert close(block["point_data"][name], want, TOL, scale=np.abs(want).max()), name
        tags = list(f["fmbd/node_tags"][()])
    m = modal(str(out / "beam.pinned.h5"))  # and, at the interfaces, what the modal file says
    for itf in m["interfaces"].values():
        n = tags.index(itf["node"])
        for i in range(len(disp)):
            assert close(block["point_data"][disp[i]][n], itf["phi"][i], TOL, scale=np.abs(itf["phi"]).max())
    assert render_views.non_background_fraction(str(png)) > 0.01
    blank = tmp_path / "blank.png"
    paraview_open(path, "--png", blank, "--blank")
    assert render_views.non_background_fraction(str(blank)) < 0.001  # the check itself can fail


@pytest.mark.parametrize("reader", ["Xdmf3ReaderS", "XDMFReader"])  # ParaView's XDMF 3 reader and its legacy XDMF 2 one
def test_paraview_plays_the_run_views(run, reader, tmp_path):
    with h5py.File(run / "run.h5", "r") as f:
        time = f["time"][()]
        tip = f["signals/beam.tip.position"][()]
    k = len(time) // 2
    png = tmp_path / "frame.png"
    got = paraview_open(run / "run.views.xdmf", "--reader", reader, "--time", repr(time[k]), "--png", png)
    assert close(got["times"], time, TOL, scale=1.0)
    assert got["points"] == 11 + 9 and got["cells"] == 10 + 7  # beam; bob: q and 'end', triads and one link
    assert {"elastic_displacement", "elastic_displacement_W"} <= set(got["point_arrays"])
    beam, bob = got["blocks"]
    with h5py.File(run / "run.views.h5", "r") as f:  # the step at time[k], as the HDF5 file holds it
        assert close(beam["points"], f[f"steps/{k}/beam/points"][()], TOL, scale=1.0)
        assert close(bob["points"], f[f"steps/{k}/bob/points"][()], TOL, scale=1.0)
        for name in ("elastic_displacement", "elastic_displacement_W"):
            want = f[f"steps/{k}/beam/{name}"][()]
            assert np.abs(want).max() > 0 and close(beam["point_data"][name], want, TOL, scale=np.abs(want).max())
    with h5py.File(run / "beam.pinned-augmented.modes.hdf", "r") as f:
        tags = list(f["fmbd/node_tags"][()])
    with h5py.File(run / "beam.pinned-augmented.h5", "r") as f:
        tip_node = int(f["/interfaces/tip/node"][()])
    # and where the engine's own signal puts the tip
    assert close(beam["points"][tags.index(tip_node)], tip[k], TOL_RUN, scale=1.0)
    assert render_views.non_background_fraction(str(png)) > 0.005


def test_views_asked_for_later_recompute_the_set_and_are_then_up_to_date(tmp_path):
    import json
    spec = os.path.join(SOURCE, "tests/tools/data/beam.yaml")
    run = lambda *extra: json.loads(subprocess.run([GENMODES, spec, "-o", str(tmp_path), "--set", "pinned", "-q",
                                                    "--json", *extra], check=True, capture_output=True,
                                                   text=True).stdout)
    assert not run()["sets"][0]["skipped"]
    assert run()["sets"][0]["skipped"]  # up to date
    again = run("--views")["sets"][0]  # the views are missing: the set is recomputed and they are written
    assert not again["skipped"] and len(again["extra_files"]) == 2
    assert all(os.path.exists(f) for f in again["extra_files"])
    assert run("--views")["sets"][0]["skipped"]
    assert not [f for f in os.listdir(tmp_path) if ".tmp-" in f]
