"""Closed-loop slew of the pinned beam (the paper's Example 1) from Python.

A PD controller, run at 200 Hz with its torque held between samples, turns the
flexible beam (rho A = L = EI = 1, meshes/beams/planar_beam.yaml) by 30 degrees
about its pin. The beam is clamped to a rigid hub (inertia 1, three times the
beam's) that turns on the pin, so its cantilever modes (4 kept) are the ones
to use; the pin torque acts on the hub. (Without a hub the inertia the pin
torque meets at high frequency is that of the root alone, and a sampled
rate feedback of useful gain on the root angle is unstable.) The loop is
closed in Python through the step-wise simulator: read the pin angle and
rate, set the torque load "tau", step. Writes pinned_beam_slew.png (angle,
torque, tip deflection) into --output.

    PYTHONPATH=build/release/python python3 examples/python/pinned_beam_slew.py --output out
"""
import argparse
import math
import os
import pathlib

import numpy as np

import fmbd

SOURCE = pathlib.Path(__file__).resolve().parents[2]


def pd_gains(inertia, bandwidth_hz=0.1, damping_ratio=0.9):
    """kp, kd placing the rigid closed loop J s^2 + kd s + kp at the given frequency and damping.

    0.1 Hz sits well below the beam's first cantilever mode (0.56 Hz), so the
    slew keeps the tip deflection near 2 % of the length (linear elasticity)."""
    w = 2 * math.pi * bandwidth_hz
    return inertia * w * w, 2 * damping_ratio * w * inertia


HUB_INERTIA = 1.0  # about the pin, kg m^2


def slew_scene(modal_file, modes=4, step=1e-3):
    """Hub on a revolute pin about z, the beam clamped to it, a pin torque 'tau' that the controller sets."""
    return {
        "units": "SI",
        "bodies": [{"name": "hub", "type": "rigid", "mass": 1.0, "inertia": [HUB_INERTIA] * 3,
                    "interfaces": {"root": [0, 0, 0]}},
                   {"name": "beam", "type": "flexible", "modal_file": str(modal_file), "modes": modes}],
        "joints": [{"name": "pin", "type": "revolute", "parent": "world", "child": "hub", "axis": [0, 0, 1]},
                   {"name": "clamp", "type": "locked", "parent": "hub", "interface": "root", "child": "beam"}],
        "loads": [{"name": "tau", "joint": "pin", "profile": {"type": "constant", "amplitude": 0.0}}],
        "integrator": {"method": "fixed-erk", "step": step, "order": 4},
        "output": {"signals": ["joints", "modal", "energy", {"body": "beam", "interface": "tip"}]},
    }


def slew(modal_file, target_deg=30.0, t_end=12.0, dt=0.005, modes=4):
    """Runs the closed loop; returns the time histories and the controller's work."""
    inertia = HUB_INERTIA + fmbd.read_modal(str(modal_file)).I_q[2, 2]  # rigid, about the pin axis z
    kp, kd = pd_gains(inertia)
    target = math.radians(target_deg)
    sim = fmbd.Scene(slew_scene(modal_file, modes)).simulator()
    sim.sample()
    taus, work = [], [0.0]
    for _ in range(int(round(t_end / dt))):
        theta, rate = sim.joint_q("pin")[0], sim.joint_u("pin")[0]
        tau = kp * (target - theta) - kd * rate
        sim.step(dt, {"tau": tau}, sample=True)
        # the torque is constant over the step: its work is tau times the angle turned
        work.append(work[-1] + tau * (sim.joint_q("pin")[0] - theta))
        taus.append(tau)
    h = sim.history()
    return {"time": h["time"], "theta": h["pin.q"][:, 0], "rate": h["pin.u"][:, 0], "tau": np.array(taus),
            "energy": h["energy"], "work": np.array(work), "tip": h["beam.tip.deflection"], "target": target,
            "kp": kp, "kd": kd, "inertia": inertia, "stats": sim.stats}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-o", "--output", default=".", help="output folder (created when missing): modes/, the plot")
    args = ap.parse_args()
    out = pathlib.Path(args.output)
    (modes,) = fmbd.genmodes(str(SOURCE / "meshes/beams/planar_beam.yaml"), set="cantilever",
                             out_dir=str(out / "modes"), progress=False)
    r = slew(modes.file)
    t = r["time"]
    print(f"slew to {math.degrees(r['target']):.1f} deg: final angle {math.degrees(r['theta'][-1]):.4f} deg, "
          f"peak tip deflection {np.abs(r['tip'][:, 1]).max():.3e} m, kp {r['kp']:.4g}, kd {r['kd']:.4g}, "
          f"{r['stats']['steps']} integrator steps")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(3, 1, figsize=(7, 7.5), sharex=True)
    ax[0].plot(t, np.degrees(r["theta"]), label="pin angle")
    ax[0].axhline(math.degrees(r["target"]), color="k", ls="--", lw=0.8, label="target")
    ax[0].set_ylabel("angle [deg]")
    ax[0].legend()
    ax[1].step(t[:-1], r["tau"], where="post")
    ax[1].set_ylabel("pin torque [N m]")
    ax[2].plot(t, r["tip"][:, 1] * 1e3)
    ax[2].set_ylabel("tip deflection y [mm]")
    ax[2].set_xlabel("time [s]")
    fig.suptitle("PD slew closed from Python at 200 Hz\n(paper Example 1 beam clamped to a hub, 4 cantilever modes)", fontsize=11)
    fig.tight_layout()
    png = out / "pinned_beam_slew.png"
    tmp = png.with_name(f"{png.stem}.tmp-{os.getpid()}.png")  # renamed when complete, as the tools do
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, png)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
