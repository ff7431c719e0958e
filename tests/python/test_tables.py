# The paper's Example 1, Tables 1 and 2 (assumed-modes-paper.txt, Eqs. 29-33),
# through the Python module: fmbd.genmodes writes the cantilever and
# pinned-free sets of the uniform beam (rho A = L = EI = 1), fmbd.Scene from a
# dict pins it about z, Scene.linearize() gives gamma = Omega^(1/2) (Table 1)
# and |Phi^T B| of the pin torque (Table 2). References, computed here: the
# continuum result of Eq. 32 with the closed-form cantilever modes (H_i = 2 /
# lambda_i^2, Eq. 31; trusted over printed Table 1, whose NM = 5 entry 21.2565
# should read 21.1301), and printed Table 2's pinned-free column. The spec
# (tests/multibody/data/example1_beam.yaml) and tolerances are those of
# tests/multibody/genmodes_tables_test.cpp.
import math

import numpy as np
import pytest

import fmbd
from conftest import pinned_beam_scene

CONTINUUM_TOLERANCE = 1e-4      # relative, the C++ test's (100 elements)
PRINTED_TABLE2_TOLERANCE = 1e-4  # Table 2 as printed (4 decimals)
COMPONENT_TOLERANCE = 1e-5      # FE frequencies against lambda^2
TABLE2_PINNED_FREE = [5.4004, 10.0085, 14.4386, 18.8823, 23.3251]



def newton(f, df, x):
    for _ in range(50):
        x -= f(x) / df(x)
    return x


def cantilever_root(i):  # cos(l) cosh(l) = -1
    return newton(lambda l: math.cos(l) * math.cosh(l) + 1,
                  lambda l: -math.sin(l) * math.cosh(l) + math.cos(l) * math.sinh(l), (2 * i - 1) * math.pi / 2)


def pinned_free_root(i):  # tan(l) = tanh(l)
    return newton(lambda l: math.sin(l) * math.cosh(l) - math.cos(l) * math.sinh(l),
                  lambda l: 2 * math.sin(l) * math.sinh(l), (4 * i + 1) * math.pi / 4)


def continuum(nm):
    """Eq. 32 with the closed-form cantilever modes: gamma_i and |Phi^T B|_i (i = 0 the rigid mode)."""
    M = np.eye(nm + 1)
    K = np.zeros((nm + 1, nm + 1))
    M[0, 0] = 1 / 3
    for i in range(1, nm + 1):
        lam = cantilever_root(i)
        M[0, i] = M[i, 0] = 2 / lam**2  # Eq. 31
        K[i, i] = lam**4                # Eq. 33
    L = np.linalg.cholesky(M)
    Li = np.linalg.inv(L)
    w2, V = np.linalg.eigh(Li @ K @ Li.T)
    phi = Li.T @ V  # mass-normalised
    return np.sqrt(np.sqrt(np.maximum(w2, 0))), np.abs(phi[0, :])


@pytest.fixture(scope="module")
def sets(scratch, source):
    d = scratch / "tables"
    d.mkdir()
    (d / "cantilever.geo").write_text((source / "meshes/beams/cantilever.geo").read_text())
    (d / "beam.yaml").write_text((source / "tests/multibody/data/example1_beam.yaml").read_text())
    return {s.name: s for s in fmbd.genmodes(str(d / "beam.yaml"), out_dir=str(d), progress=False)}


def scene(modal_file, nm):
    s = pinned_beam_scene(modal_file, nm, {"type": "constant", "amplitude": 1.0})
    s["units"] = "nondimensional"
    return fmbd.Scene(s)


def test_mode_sets_are_the_in_plane_beam_modes(sets):
    c, p = sets["cantilever"], sets["pinned"]
    assert not c.skipped and c.diagnostics["rigid_modes_expected"] == 0
    assert p.diagnostics["rigid_modes_found"] == 1  # the rotation about the pin
    for i in range(1, 9):
        fc = cantilever_root(i) ** 2 / (2 * math.pi)
        fp = pinned_free_root(i) ** 2 / (2 * math.pi)
        assert c.frequency_hz[i - 1] == pytest.approx(fc, rel=COMPONENT_TOLERANCE)
        assert p.frequency_hz[i - 1] == pytest.approx(fp, rel=COMPONENT_TOLERANCE)
    # what the file holds is what genmodes returned
    back = fmbd.read_modal(c.file)
    assert np.array_equal(back.frequency_hz, c.frequency_hz)
    assert np.array_equal(back.alpha, c.alpha) and np.array_equal(back.M, c.M)
    assert back.M.shape == (10, 3, 3) and back.Y.shape == (10, 10, 3) and back.P.shape == (10, 10, 3, 3)


def test_table1_and_table2_against_the_continuum(sets):
    for nm in range(1, 6):
        lin = scene(sets["cantilever"].file, nm).linearize(["tau"])
        g_ref, b_ref = continuum(nm)
        assert lin.omega2.shape == (nm + 1,)
        assert abs(lin.omega2[0]) < 1e-8  # the rigid mode
        gamma = np.sqrt(np.sqrt(np.maximum(lin.omega2, 0)))
        infl = np.abs(lin.influence[:, 0])
        np.testing.assert_allclose(gamma[1:], g_ref[1:], rtol=CONTINUUM_TOLERANCE, err_msg=f"Table 1, NM = {nm}")
        np.testing.assert_allclose(infl[1:], b_ref[1:], rtol=CONTINUUM_TOLERANCE, err_msg=f"Table 2, NM = {nm}")
        print(f"NM = {nm}: gamma {np.round(gamma[1:], 4)}, |Phi^T B| {np.round(infl[1:], 4)}")


def test_table2_pinned_free_column(sets):
    lin = scene(sets["pinned"].file, 5).linearize()
    infl = np.abs(lin.influence[1:, 0])
    np.testing.assert_allclose(infl, TABLE2_PINNED_FREE, rtol=PRINTED_TABLE2_TOLERANCE)
    # pinned-free modes decouple from the rotation: the system frequencies are the file's
    np.testing.assert_allclose(lin.frequencies_hz[1:], sets["pinned"].frequency_hz[:5], rtol=1e-6)
    assert lin.input_names == ["tau"]
    assert lin.modes.shape == (6, 6) and lin.M.shape == (6, 6) and lin.B.shape == (6, 1)


def test_arrays_are_read_only_views_kept_alive(sets):
    data = fmbd.read_modal(sets["pinned"].file)
    alpha = data.alpha
    assert not alpha.flags.writeable and alpha.base is not None
    with pytest.raises(ValueError):
        alpha[0, 0] = 1.0
    expected = np.array(alpha)
    del data  # the view keeps the data alive
    assert np.array_equal(alpha, expected)
    itf = sets["pinned"].interface("tip")
    assert itf["role"] == "outboard" and itf["phi"].shape == (10, 3)
