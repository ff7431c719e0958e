# genmodes bad input: an eigen backend that does not exist (line 5).
body: beam
units: SI
mesh: ../beam.geo
eigen_backend: petsc
materials:
  unit: {E: 1.0e6, nu: 0.3, density: 1.0}
sets:
  beam:
    material: unit
    beam: {A: 1.0, Iy: 4.0e-6, Iz: 1.0e-6, J: 5.0e-6, orientation: [0, 1, 0]}
interfaces:
  - {name: root, node: root, role: inboard, joint: {type: revolute, axis: [0, 0, 1]}}
mode_sets:
  - {name: pinned, boundary: {root: {pinned: [[0, 0, 1]]}}, modes: 4}
