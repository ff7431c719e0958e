"""Payload-mass sweep of the SRMS arm's first frequencies from Python.

The three-body SRMS-like arm of the locked-joint comparison (meshes/srms/scenes/
nonaugmented.yaml: upper arm free-free modes, lower arm fixed at the elbow,
rigid payload at the wrist, joints locked, free base), cut at 100 Hz, with the
payload mass swept from 1 to 3000 slug (its inertia scaled with it). Each
point is Scene.linearize() on the scene given as a dict; the six rigid modes
of the free arm are dropped. Writes srms_payload_sweep.png into --output.

    PYTHONPATH=build/release/python python3 examples/python/srms_payload_sweep.py --output out
"""
import argparse
import os
import pathlib

import numpy as np
import yaml

import fmbd

SOURCE = pathlib.Path(__file__).resolve().parents[2]
SCENE = SOURCE / "meshes/srms/scenes/nonaugmented.yaml"
RIGID_MODES = 6  # the free base joint


def first_frequencies(scene, modal_dir, payload_mass, count=3, cut_hz=100.0):
    """The first `count` elastic frequencies [Hz] with the payload's mass (and inertia) scaled to payload_mass."""
    s = dict(scene)
    s["bodies"] = [dict(b) for b in scene["bodies"]]
    for b in s["bodies"]:
        if b["name"] == "payload":
            ratio = payload_mass / b["mass"]
            b["mass"] = payload_mass
            b["inertia"] = [i * ratio for i in b["inertia"]]
    lin = fmbd.Scene(s, modal_dir=str(modal_dir), name=f"{SCENE.name} (payload {payload_mass:g} slug)",
                     cutoff_hz={"upper_arm": cut_hz, "lower_arm": cut_hz}).linearize()
    return np.array(lin.frequencies_hz[RIGID_MODES:RIGID_MODES + count])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", default=".", help="output folder (created when missing): srms-modes/, the plot")
    ap.add_argument("--points", type=int, default=13)
    args = ap.parse_args()
    out = pathlib.Path(args.output)
    modal_dir = out / "srms-modes"
    for spec, set_name in [("upper_arm_beam.yaml", "free-free"), ("lower_arm_beam.yaml", "fixed")]:
        fmbd.genmodes(str(SOURCE / "meshes/srms" / spec), set=set_name, out_dir=str(modal_dir), progress=False)
    scene = yaml.safe_load(SCENE.read_text())
    masses = np.logspace(0, np.log10(3000), args.points)
    f = np.array([first_frequencies(scene, modal_dir, m) for m in masses])
    for m, row in zip(masses, f):
        print(f"payload {m:8.1f} slug: " + ", ".join(f"{x:.4f}" for x in row) + " Hz")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for k in range(f.shape[1]):
        ax.loglog(masses, f[:, k], "o-", ms=4, label=f"mode {k + 1}")
    ax.axvline(100, color="k", ls=":", lw=0.8, label="100 slug (the comparison's payload)")
    ax.set_xlabel("payload mass [slug]")
    ax.set_ylabel("frequency [Hz]")
    ax.set_title("SRMS-like arm, locked joints, free base: first elastic frequencies")
    ax.grid(True, which="both", lw=0.3)
    ax.legend()
    fig.tight_layout()
    png = out / "srms_payload_sweep.png"
    tmp = png.with_name(f"{png.stem}.tmp-{os.getpid()}.png")  # renamed when complete, as the tools do
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, png)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
