# The SRMS locked-joint scene (meshes/srms/scenes/augmented.yaml, the paper's
# Sec. V Example 1 arm) at the 100 Hz cut, run from Python and by the C++ tool:
# the modal files made by fmbd.genmodes, the cut given as the Scene's
# cutoff_hz override in Python and written into the scene file for mbrun.
# The two are the same computation, so every sampled signal must agree to
# rounding (AGREEMENT, relative to the signal's peak).
import os
import subprocess

import h5py
import numpy as np
import pytest
import yaml

import fmbd

AGREEMENT = 1e-12
CUT_HZ = 100.0


@pytest.fixture(scope="module")
def srms(scratch, source):
    modes = scratch / "srms"
    for spec, set_name in [("upper_arm_beam.yaml", "free-augmented"), ("lower_arm_beam.yaml", "fixed-augmented")]:
        fmbd.genmodes(str(source / "meshes/srms" / spec), set=set_name, out_dir=str(modes), progress=False)
    return modes


def test_python_run_matches_mbrun_at_the_100_hz_cut(srms, scratch, source):
    scene_path = source / "meshes/srms/scenes/augmented.yaml"
    scene = yaml.safe_load(scene_path.read_text())
    for b in scene["bodies"]:
        if b["type"] == "flexible":
            b["cutoff_hz"] = CUT_HZ
    cut_scene = scratch / "augmented-100.yaml"
    cut_scene.write_text(yaml.safe_dump(scene))
    out = scratch / "mbrun" / "augmented-100.h5"  # -o a folder, the file named after the scene
    subprocess.run([os.environ["FMBD_MBRUN"], str(cut_scene), "-m", str(srms), "-o", str(out.parent), "-q"],
                   check=True, capture_output=True, text=True)

    py_out = scratch / "python-100.h5"
    run = fmbd.Scene(str(scene_path), modal_dir=str(srms),
                     cutoff_hz={"upper_arm": CUT_HZ, "lower_arm": CUT_HZ}).run(output=str(py_out))
    assert run.complete, run.message
    assert any("override: 5 of" in n for n in fmbd.Scene(str(scene_path), modal_dir=str(srms),
                                                          cutoff_hz={"upper_arm": CUT_HZ}).notes)
    with h5py.File(out, "r") as f:
        assert f.attrs["complete"] == 1
        np.testing.assert_array_equal(f["time"][()], run.time)
        names = list(f["signals"].keys())
        assert sorted(names) == sorted(run.signals)
        worst = 0.0
        for name in names:
            ref = f["signals"][name][()]
            got = run[name]
            assert got.shape == ref.shape, name
            scale = max(np.abs(ref).max(), 1e-300)
            worst = max(worst, np.abs(got - ref).max() / scale)
        print(f"{len(names)} signals x {len(run.time)} samples: largest difference {worst:.3g} of the peak")
        assert worst <= AGREEMENT
    # Scene.run(output=...) writes mbrun's file: the same datasets and options
    with h5py.File(out, "r") as f, h5py.File(py_out, "r") as g:
        assert sorted(f.attrs) == sorted(g.attrs)
        for name in f["signals"]:
            np.testing.assert_array_equal(g["signals"][name][()], f["signals"][name][()])
        for key in ("integrator", "rtol", "atol", "t_end", "terms", "units"):
            assert f.attrs[key] == g.attrs[key], key
    # the statistics of the run are mbrun's
    assert run.stats["integrator"]["method"] == "cvode-bdf" and run.stats["integrator"]["steps"] > 0
