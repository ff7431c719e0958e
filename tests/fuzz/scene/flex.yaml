# Seed for scene_fuzz: a flexible body on the modal file of tests/fuzz/modal_file.
units: SI
gravity: [0, -9.81, 0]
bodies:
  - {name: beam, type: flexible, modal_file: beam.pinned.h5, modes: 2, damping: 0.01, eta0: [0.001, 0]}
  - {name: tipmass, type: rigid, mass: 0.5, inertia: [0.01, 0.01, 0.01], interfaces: {p: [0.1, 0, 0]}}
joints:
  - {name: pin, type: revolute, parent: world, child: beam, axis: [0, 0, 1], q0: [10], u0: [0]}
  - {name: weld, type: locked, parent: beam, interface: tip, child: tipmass}
loads:
  - {name: tau, joint: pin, profile: {type: pulse, amplitude: 1, start: 0, duration: 0.1}}
  - {name: push, body: tipmass, interface: p, force: [0, 1, 0], frame: body}
integrator: {method: cvode-bdf, rtol: 1e-8, atol: 1e-10}
t_end: 1
output: {interval: 0.01, euler: "321", signals: [joints, modal, energy, {body: beam, interface: tip}]}
linearize: {inputs: [tau]}
