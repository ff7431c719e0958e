# The spinning cantilever of issue 11: the unit beam (meshes/beams/cantilever.yaml:
# rho A = 1, L = 1, EI = 1) clamped to a hub spun at a constant 3 rad/s about z,
# the normal of its bending plane, with a 1 kg rigid body locked at its tip.
# The tip body's centrifugal force tensions the beam while it rides the deformed
# tip node, softening the lead-lag modes; without geometric stiffening the
# first mode's effective stiffness turns negative and the run diverges.
# Generate the modal file beside this scene first (the cantilever set carries
# its /geometric_stiffness load cases):
#   genmodes ../beams/cantilever.yaml --set cantilever -o .
# `mbrun spinning_cantilever.yaml` keeps the stiffening on `auto` and says why;
# `mbrun spinning_cantilever.yaml --linearize` gives the lead-lag frequencies
# about the steady spin (the prescribed rate held).
description: spinning cantilever with a tip body
units: SI
terms: {first_order: auto, second_order: auto, geometric_stiffness: auto}
bodies:
  - name: beam
    type: flexible
    modal_file: beam.cantilever.h5
    modes: 10          # five per bending plane (the section is round: the modes come in pairs)
    eta0: [0.001, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  - {name: tip_body, type: rigid, mass: 1.0, centre: [0, 0, 0], inertia: [1.0e-6, 1.0e-6, 1.0e-6]}
joints:
  - name: hub
    type: revolute
    parent: world
    child: beam
    axis: [0, 0, 1]
    prescribed: {rate: {type: constant, amplitude: 171.88733853924697}}   # 3 rad/s in deg/s
  - {name: tip_lock, type: locked, parent: beam, interface: tip, child: tip_body}
integrator: {method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}
t_end: 6
output:
  interval: 0.01
  signals: [joints, modal, {body: beam, interface: tip}]
