# Shared fixtures of the Python module's tests: the source tree, a scratch
# folder under the build tree, and the modal files the tests need, generated
# here through fmbd.genmodes (once per session).
import os
import pathlib
import shutil

import pytest

import fmbd

SOURCE = pathlib.Path(os.environ.get("FMBD_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
OUTPUT = pathlib.Path(os.environ.get("FMBD_TEST_OUTPUT", pathlib.Path.cwd() / "out"))


@pytest.fixture(scope="session")
def source():
    return SOURCE


@pytest.fixture(scope="session")
def scratch():
    """A folder of this test session under the build tree, emptied first."""
    d = OUTPUT / f"session-{os.getpid()}"
    shutil.rmtree(d, ignore_errors=True)
    d.mkdir(parents=True)
    yield d
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture(scope="session")
def planar_beam(scratch):
    """The paper's Example 1 beam, pinned-free modes (meshes/beams/planar_beam.yaml)."""
    out = scratch / "planar_beam"
    spec = SOURCE / "meshes/beams/planar_beam.yaml"
    (s,) = fmbd.genmodes(str(spec), set="pinned", out_dir=str(out), progress=False)
    return s


@pytest.fixture(scope="session")
def planar_cantilever(scratch):
    """The same beam's cantilever modes (clamped at the root), for the slew on a hub."""
    (s,) = fmbd.genmodes(str(SOURCE / "meshes/beams/planar_beam.yaml"), set="cantilever",
                         out_dir=str(scratch / "planar_beam"), progress=False)
    return s


def pinned_beam_scene(modal_file, modes, load_profile, **fields):
    """The beam pinned about z at its root, joint 'pin', a pin torque 'tau' (a dict scene)."""
    scene = {
        "units": "SI",
        "terms": {"first_order": "auto", "second_order": "auto"},
        "bodies": [{"name": "beam", "type": "flexible", "modal_file": str(modal_file), "modes": modes}],
        "joints": [{"name": "pin", "type": "revolute", "parent": "world", "child": "beam", "axis": [0, 0, 1]}],
        "loads": [{"name": "tau", "joint": "pin", "profile": load_profile}],
    }
    scene.update(fields)
    return scene
