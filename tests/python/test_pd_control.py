# A PD controller closing a loop on the pinned beam from Python (the example
# examples/python/pinned_beam_slew.py, run here with its own function: the
# beam clamped to a rigid hub on the pin, 4 cantilever modes, 200 Hz control):
#  - the slew reaches the target and settles: over the last second the angle
#    stays within TARGET_TOLERANCE of the slew (the rigid closed loop has
#    decayed to 0.2 %; what is left is the lightly damped elastic vibration);
#  - energy balance: with the torque held over each control step its work is
#    exactly tau * (angle turned), so kinetic + strain energy at every sample
#    equals the summed work (undamped beam, no gravity; the hub's energy included) up to the integrator's
#    error (ENERGY_TOLERANCE, relative to the peak energy);
#  - a 1 deg slew against the linear closed loop from Scene.linearize() (M, K,
#    C, B, Eq. 32), discretised exactly with the torque held (zero-order hold):
#    rotation about a fixed axis without gravity is linear up to terms in the
#    squared rate over the modal frequencies; measured 1e-11 of the slew, the
#    rounding of the finite-difference K and C (LINEAR_TOLERANCE).
import math
import pathlib
import sys

import numpy as np

import fmbd

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples/python"))
from pinned_beam_slew import pd_gains, slew, slew_scene  # noqa: E402

TARGET_TOLERANCE = 0.01   # of the 30 deg slew, over the last of 12 s
ENERGY_TOLERANCE = 1e-6   # RK4 at 1e-3 s, relative to the peak energy
LINEAR_TOLERANCE = 1e-8   # relative to the slew


def expm(A):
    """Matrix exponential by scaling and squaring of the Taylor series (independent of the engine)."""
    s = max(0, int(np.ceil(np.log2(max(np.abs(A).sum(axis=1).max(), 1e-300)))) + 1)
    X = A / 2**s
    E, term = np.eye(len(A)), np.eye(len(A))
    for k in range(1, 25):
        term = term @ X / k
        E = E + term
    for _ in range(s):
        E = E @ E
    return E


def test_slew_reaches_the_target_with_the_energy_balanced(planar_cantilever):
    r = slew(planar_cantilever.file, target_deg=30.0)
    settled = r["time"] > r["time"][-1] - 1.0
    assert np.abs(r["theta"][settled] - r["target"]).max() < TARGET_TOLERANCE * r["target"]
    assert np.abs(r["rate"][settled]).max() < TARGET_TOLERANCE * r["target"]  # rad/s against rad per s
    mechanical = r["energy"][:, 0] + r["energy"][:, 1]  # kinetic + strain
    gap = np.abs(mechanical - mechanical[0] - r["work"]).max() / mechanical.max()
    print(f"slew: largest error over the last second {np.abs(r['theta'][settled] - r['target']).max():.2e} rad, "
          f"energy balance {gap:.2e} of the peak")
    assert gap < ENERGY_TOLERANCE


def test_small_slew_follows_the_linear_closed_loop(planar_cantilever):
    dt, t_end, target = 0.005, 3.0, math.radians(1.0)
    r = slew(planar_cantilever.file, target_deg=1.0, t_end=t_end, dt=dt)
    lin = fmbd.Scene(slew_scene(planar_cantilever.file)).linearize(["tau"])
    assert lin.dof_names[0].startswith("pin")
    n = lin.M.shape[0]
    Minv = np.linalg.inv(lin.M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ lin.K, -Minv @ lin.C]])
    Bc = np.concatenate([np.zeros(n), Minv @ lin.B[:, 0]])
    # zero-order hold: exp([[A, B], [0, 0]] dt) gives (Ad, Bd)
    aug = np.zeros((2 * n + 1, 2 * n + 1))
    aug[:2 * n, :2 * n], aug[:2 * n, 2 * n] = A * dt, Bc * dt
    E = expm(aug)
    Ad, Bd = E[:2 * n, :2 * n], E[:2 * n, 2 * n]
    kp, kd = pd_gains(r["inertia"])
    x = np.zeros(2 * n)
    theta = [0.0]
    for _ in range(int(round(t_end / dt))):
        tau = kp * (target - x[0]) - kd * x[n]
        x = Ad @ x + Bd * tau
        theta.append(x[0])
    theta = np.array(theta)
    err = np.abs(theta - r["theta"]).max() / target
    print(f"1 deg slew: nonlinear against linear closed loop {err:.2e} of the slew")
    assert err < LINEAR_TOLERANCE
