# Tiny component spec for the genmodes smoke tests (rho A = 1, L = 1, E I = 1).
body: beam
units: SI
mesh: beam.geo
materials:
  unit: {E: 1.0e6, nu: 0.3, density: 1.0}
sets:
  beam:
    material: unit
    beam: {A: 1.0, Iy: 4.0e-6, Iz: 1.0e-6, J: 5.0e-6, orientation: [0, 1, 0]}
interfaces:
  - {name: root, node: root, role: inboard, joint: {type: revolute, axis: [0, 0, 1]}}
  - {name: tip, node: tip, role: outboard}
mode_sets:
  - name: pinned
    boundary: {root: {pinned: [[0, 0, 1]]}}
    modes: 4
  - name: pinned-augmented
    boundary: {root: {pinned: [[0, 0, 1]]}}
    augmentation:
      tip: {mass: 0.5}
    modes: 4
    damping: 0.01
