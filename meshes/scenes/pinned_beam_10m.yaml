# The engine-speed case of issue 12: a 10 m pinned beam (rho A = 1.2 kg/m,
# EI = 14000 N m^2; meshes/beams/pinned_beam_10m.yaml), 5 pinned-free modes,
# driven by 1 N m at the pin for 0.075 s, 1.886 s simulated. The sweep
# sweeps/pinned_beam_speed.yaml measures run time against the integration
# error (a tight run of this same model as the reference).
#   genmodes ../beams/pinned_beam_10m.yaml -o .
description: 10 m pinned beam, 5 pinned-free modes, 1 N m pulse (issue 12 speed case)
units: SI
terms: {first_order: auto, second_order: auto}
bodies:
  - name: beam
    type: flexible
    modal_file: pinned_beam_10m.pinned.h5
    modes: 5
joints:
  - name: pin
    type: revolute
    parent: world
    child: beam
    axis: [0, 0, 1]
loads:
  - name: tau
    joint: pin
    profile: {type: pulse, amplitude: 1.0, start: 0, duration: 0.075}
integrator: {method: cvode-bdf, rtol: 1.0e-6, atol: 1.0e-8}
t_end: 1.886
output:
  interval: 0.002
  signals: [joints, modal, {body: beam, interface: tip}]
