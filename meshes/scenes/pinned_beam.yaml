# The paper's Example 1 beam (meshes/beams/cantilever.yaml: rho A = 1, L = 1,
# EI = 1) pinned about z at its root, with its pinned-free modes, driven by a
# torque pulse at the pin. Generate the modal file beside this scene first:
#   genmodes ../beams/cantilever.yaml --set pinned -o .
# `mbrun pinned_beam.yaml --linearize` then gives one rigid mode (0 Hz) and the
# modal file's pinned-free frequencies (rigid and modal equations decouple).
description: pinned flexible beam, pinned-free modes
units: SI
terms: {first_order: auto, second_order: auto}
bodies:
  - name: beam
    type: flexible
    modal_file: beam.pinned.h5
    modes: 6
    damping: 0.0
joints:
  - name: pin
    type: revolute
    parent: world
    child: beam
    axis: [0, 0, 1]
loads:
  - name: tau
    joint: pin
    profile: {type: half_sine, amplitude: 1.0, start: 0, duration: 0.2}
  - name: tip_push
    body: beam
    interface: tip
    force: [0, 0, 0.1]
    frame: body
    profile: {type: pulse, amplitude: 1.0, start: 0.5, duration: 0.05}
integrator: {method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}
t_end: 2
linearize: {inputs: [tau, tip_push]}
output:
  interval: 0.005
  signals: [joints, modal, energy, momentum, {body: beam, interface: tip}]
