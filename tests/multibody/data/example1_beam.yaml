# The paper's Example 1 beam (rho A = 1, L = 1, EI = 1) for the Tables 1-2
# checks (tests/multibody/genmodes_tables_test.cpp, tests/python/test_tables.py):
# EI_z = E I_z = 1 in the x-y plane (orientation [0, 1, 0]: element y = W y),
# 100 cubic elements; the mesh is meshes/beams/cantilever.geo, copied beside it.
body: beam
units: nondimensional
mesh: cantilever.geo
mesh_options:
  parameters: {length: 1.0, n_elements: 100}
materials:
  unit: {E: 1.0e8, nu: 0.3, density: 1.0}
sets:
  beam:
    material: unit
    beam: {theory: euler-bernoulli, A: 1.0, Iy: 1.0e-3, Iz: 1.0e-8, J: 2.0e-3, orientation: [0, 1, 0]}
interfaces:
  - {name: root, node: root, role: inboard, joint: {type: revolute, axis: [0, 0, 1]}}
  - {name: tip, node: tip, role: outboard}
mode_sets:
  - {name: cantilever, boundary: {root: fixed}, modes: 10}
  - {name: pinned, boundary: {root: {pinned: [[0, 0, 1]]}}, modes: 10}
