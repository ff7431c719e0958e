# The step-wise interface (Scene.simulator()) against Scene.run() on the
# pinned beam (paper Example 1, 4 pinned-free modes) driven by a torque pulse.
#  - fixed-step RK4, steps of the output interval (a multiple of the RK step):
#    the integrator restarts at every step() but takes the same steps as the
#    full run, so the histories agree to rounding (EXACT_AGREEMENT);
#  - cvode-bdf, which restarts its order and step selection at every step():
#    the stepped run is as accurate as the full one, its error against a run
#    at rtol 1e-12 at most ADAPTIVE_RATIO times the full run's (measured 1.01
#    at rtol 1e-8; both ~3e-5 of the peak rate, the integrators' global error).
# Inputs set from Python replace the load's profile, state get/set round-trips,
# and bad calls raise fmbd.InputError (a ValueError) naming what is wrong.
import numpy as np
import pytest

import fmbd
from conftest import pinned_beam_scene

EXACT_AGREEMENT = 1e-12     # relative to each signal's peak
ADAPTIVE_RATIO = 2.0        # stepped error / full-run error, cvode-bdf at rtol 1e-8
DT = 0.01
T_END = 1.0
PULSE = {"type": "half_sine", "amplitude": 0.01, "start": 0, "duration": 0.2}


def scene(planar_beam, integrator, profile=PULSE):
    return fmbd.Scene(pinned_beam_scene(planar_beam.file, 4, profile, integrator=integrator, t_end=T_END,
                                        output={"interval": DT, "signals": ["joints", "modal", "energy"]}))


def stepped(sc, inputs=None):
    sim = sc.simulator()
    sim.sample()
    for _ in range(int(round(T_END / DT))):
        sim.step(DT, inputs, sample=True)
    return sim, sim.history()


NAMES = ("pin.q", "pin.u", "beam.eta", "beam.eta_dot", "energy")


def worst(run, hist, names=NAMES):
    np.testing.assert_allclose(hist["time"], run.time, rtol=0, atol=1e-12)
    return max(np.abs(hist[n] - run[n]).max() / np.abs(run[n]).max() for n in names)


def test_fixed_step_stepping_reproduces_the_full_run(planar_beam):
    sc = scene(planar_beam, {"method": "fixed-erk", "step": 1e-3, "order": 4})
    run = sc.run()
    sim, hist = stepped(sc)
    w = worst(run, hist)
    print(f"fixed-erk: largest difference {w:.3g} of the peak; {sim.stats['steps']} steps stepped, "
          f"{run.stats['integrator']['steps']} in the full run")
    assert w <= EXACT_AGREEMENT
    assert sim.stats["steps"] == run.stats["integrator"]["steps"]
    assert sim.stats["calls"] == 100


def test_adaptive_stepping_is_as_accurate_as_the_full_run(planar_beam):
    def cvode(rtol):
        return scene(planar_beam, {"method": "cvode-bdf", "rtol": rtol, "atol": rtol * 1e-2})
    reference = cvode(1e-12).run()
    sc = cvode(1e-8)
    full = worst(reference, {"time": reference.time, **{n: sc.run()[n] for n in NAMES}})
    _, hist = stepped(sc)
    step = worst(reference, hist)
    print(f"cvode-bdf rtol 1e-8 against rtol 1e-12: full run {full:.3g}, stepped {step:.3g} of the peak")
    assert step <= ADAPTIVE_RATIO * full


def test_inputs_replace_the_profile_and_release_restores_it(planar_beam):
    fixed = {"method": "fixed-erk", "step": 1e-3, "order": 4}
    reference = scene(planar_beam, fixed, {"type": "constant", "amplitude": 0.02}).run()
    sc = scene(planar_beam, fixed, {"type": "constant", "amplitude": 0.0})
    sim, hist = stepped(sc, {"tau": 0.02})
    assert sim.inputs == {"tau": 0.02} and sim.input_names == ["tau"]
    assert worst(reference, hist) <= EXACT_AGREEMENT
    # released: the load follows its profile (zero) again, as a held zero would
    t, q, u = sim.t, sim.q, sim.u
    for _ in range(10):
        sim.step(DT, {"tau": None})
    assert sim.inputs == {}
    other = sc.simulator()
    other.set_state(t, q, u)
    for _ in range(10):
        other.step(DT, {"tau": 0.0})
    np.testing.assert_array_equal(sim.q, other.q)
    np.testing.assert_array_equal(sim.u, other.u)


def test_state_round_trip_and_errors(planar_beam):
    sc = scene(planar_beam, {"method": "fixed-erk", "step": 1e-3, "order": 4})
    sim = sc.simulator()
    for _ in range(5):
        sim.step(DT)
    t, q, u = sim.t, sim.q, sim.u
    sim.step(DT)
    q1 = sim.q
    sim.set_state(t, q, u)
    sim.step(DT)
    np.testing.assert_array_equal(sim.q, q1)  # the same step from the same state
    assert q.shape == (1 + 4,) and sim.eta("beam").shape == (4,)
    with pytest.raises(fmbd.InputError, match=r"no load 'thrust'.*loads: tau") as e:
        sim.step(DT, {"thrust": 1.0})
    assert isinstance(e.value, ValueError)
    with pytest.raises(fmbd.InputError, match=r"q: expected 5 coordinates, found 3"):
        sim.q = np.zeros(3)
    with pytest.raises(fmbd.InputError, match=r"no joint 'hinge'"):
        sim.joint_q("hinge")
    with pytest.raises(fmbd.InputError, match=r"dt > 0"):
        sim.step(0.0)


def test_scene_errors_carry_the_parser_messages(planar_beam, scratch):
    bad = pinned_beam_scene(planar_beam.file, 4, PULSE)
    bad["bodies"][0]["modez"] = 3
    with pytest.raises(ValueError, match=r"<scene dict>:\d+: body 'beam': unknown field 'modez'"):
        fmbd.Scene(bad)
    with pytest.raises(fmbd.InputError, match=r"rtol: expected a relative tolerance in \(0, 0.5\]"):
        fmbd.Scene(pinned_beam_scene(planar_beam.file, 4, PULSE), rtol=2.0)
    with pytest.raises(fmbd.InputError, match=r"body 'arm': the scene .* has no such body \(bodies: .*beam"):
        fmbd.Scene(pinned_beam_scene(planar_beam.file, 4, PULSE), modes={"arm": 2})
    missing = scratch / "absent.h5"
    with pytest.raises(fmbd.InputError, match="absent.h5"):
        fmbd.read_modal(str(missing))
    with pytest.raises(fmbd.InputError, match=r"absent\.yaml"):
        fmbd.genmodes(str(scratch / "absent.yaml"), out_dir=str(scratch / "none"), progress=False)


def test_overrides_are_the_command_line_ones(planar_beam):
    sc = fmbd.Scene(pinned_beam_scene(planar_beam.file, 4, PULSE), t_end=0.3, integrator="arkode-erk", rtol=1e-6,
                    atol=1e-9, max_steps=1000, modes={"beam": 2})
    assert sc.t_end == 0.3
    assert sc.integrator["method"] == "arkode-erk" and sc.integrator["rtol"] == 1e-6
    assert sc.integrator["max_steps"] == 1000
    run = sc.run()
    assert run["beam.eta"].shape[1] == 2 and run.time[-1] == pytest.approx(0.3)
