# The paper's Example 1 beam as a planar component (assumed-modes-paper.txt,
# Eqs. 29-33): rho A = 1, L = 1, EI = 1 in the x-y plane, pinned about z at
# the root. Same mesh as cantilever.yaml, but the section is chosen so that
# the first 20+ modes of each set are in-plane bending only, as in the paper:
#   in-plane    E Iz = 1e8 * 1e-8 = 1 (orientation [0,1,0]: local y = global y,
#               deflection along y bends about local z, so Iz is the in-plane one);
#               20th cantilever mode lambda^2 = 3753 rad/s (597 Hz)
#   out-of-plane Iy = 1: E Iy = 1e8, above 1e4 rad/s even with its rotary inertia
#   axial       sqrt(E/rho) = 1e4 m/s: first at (pi/2) 1e4 = 15708 rad/s
#   torsion     sqrt(G/rho) = 6202 m/s (J = Iy + Iz): first at 9742 rad/s
# so "modes: N" in a scene keeps the first N in-plane modes (N <= 20 at least).
#   genmodes ... -> planar_beam.cantilever.h5, planar_beam.pinned.h5, planar_beam.pinned-40.h5
# Rotary inertia rho Iz = 1e-8 is negligible in plane (slender, as Eq. 29 assumes).
#   genmodes planar_beam.yaml -o DIR
body: planar_beam
units: SI
mesh: cantilever.geo
mesh_options:
  parameters: {length: 1.0, n_elements: 80}
materials:
  unit: {E: 1.0e8, nu: 0.3, density: 1.0}
sets:
  beam:
    material: unit
    beam: {theory: euler-bernoulli, A: 1.0, Iy: 1.0, Iz: 1.0e-8, J: 1.00000001, orientation: [0, 1, 0]}
interfaces:
  - {name: root, node: root, role: inboard, joint: {type: revolute, axis: [0, 0, 1]}}
  - {name: tip, node: tip, role: outboard}
mode_sets:
  - name: cantilever
    boundary: {root: fixed}
    modes: 20
  - name: pinned
    boundary: {root: {pinned: [[0, 0, 1]]}}
    modes: 20
  # The truth model of sweeps/pinned_beam.yaml: 40 modes reach past the first
  # out-of-plane, torsion and axial modes, which planar motion leaves unexcited.
  - name: pinned-40
    boundary: {root: {pinned: [[0, 0, 1]]}}
    modes: 40
