# The paper's Example 1 (assumed-modes-paper.txt, Eqs. 29-33, Fig. 2): the
# uniform beam rho A = 1, L = 1, EI = 1, elastic in the x-y plane, pinned about
# z at its root, driven by a torque pulse at the pin. The planar component
# (meshes/beams/planar_beam.yaml) keeps out-of-plane, axial and torsion modes
# above the 20th in-plane one, so `modes: N` keeps N in-plane bending modes.
# Generate the modal files beside this scene (or pass --modal-dir):
#   genmodes ../beams/planar_beam.yaml -o .
# The torque is small (0.01 N m, tip deflections ~1e-3 L) so that the linear
# elastic model holds and the mode sets differ only in their truncation.
# Pinned-free modes (this file) are the paper's recommended trial functions;
# the sweep sweeps/pinned_beam.yaml swaps in 1..20 cantilever modes.
description: pinned flexible beam (paper Example 1), pinned-free modes
units: SI
terms: {first_order: auto, second_order: auto}
bodies:
  - name: beam
    type: flexible
    modal_file: planar_beam.pinned.h5
    modes: 10
joints:
  - name: pin
    type: revolute
    parent: world
    child: beam
    axis: [0, 0, 1]
loads:
  - name: tau
    joint: pin
    profile: {type: half_sine, amplitude: 0.01, start: 0, duration: 0.2}
integrator: {method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}
t_end: 2
linearize: {inputs: [tau]}
output:
  interval: 0.005
  signals: [joints, modal, energy, {body: beam, interface: tip}]
