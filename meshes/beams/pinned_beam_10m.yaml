# The engine-speed benchmark beam of issue 12 (the Kane-Ryan-Banerjee beam):
# L = 10 m, rho A = 1.2 kg/m, EI = 14000 N m^2, planar in x-y, pinned about z
# at the root. As in planar_beam.yaml the section keeps out-of-plane, axial and
# torsion modes far above the in-plane ones, so "modes: N" keeps N in-plane
# bending modes:
#   in-plane     E Iz = 1.4e10 * 1e-6 = 14000; density 1.2 with A = 1: rho A = 1.2
#   out-of-plane E Iy = 1.4e10 * 1e-2: first at 60 Hz, above the 5th in-plane (47 Hz)
#   torsion and axial: sqrt(G/rho), sqrt(E/rho) ~ 7e4, 1e5 m/s, above 1e4 rad/s
#   genmodes pinned_beam_10m.yaml -o DIR     -> pinned_beam_10m.pinned.h5
body: pinned_beam_10m
units: SI
mesh: cantilever.geo
mesh_options:
  parameters: {length: 10.0, n_elements: 80}
materials:
  steel_like: {E: 1.4e10, nu: 0.3, density: 1.2}
sets:
  beam:
    material: steel_like
    beam: {theory: euler-bernoulli, A: 1.0, Iy: 1.0e-2, Iz: 1.0e-6, J: 1.0001e-2, orientation: [0, 1, 0]}
interfaces:
  - {name: root, node: root, role: inboard, joint: {type: revolute, axis: [0, 0, 1]}}
  - {name: tip, node: tip, role: outboard}
mode_sets:
  - name: pinned
    boundary: {root: {pinned: [[0, 0, 1]]}}
    modes: 5
