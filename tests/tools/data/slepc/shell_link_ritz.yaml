# The shell link of shell_link.yaml (MITC4 tube, rigid links to E and W,
# about 1.8k DOFs) in Craig-Bampton and residual-flexibility sets for the
# backend comparison (slepc_backend_test): free with the constraint modes of
# E (spanning the six rigid motions, dropped), clamped at E with those of W
# and the payload augmentation there (M_aug in the Ritz reduction; the
# tube's exactly degenerate bending pairs among the fixed-interface modes),
# and the residual flexibility of W clamped at E, and free with the payload
# augmentation at W (inertia relief; the shapes by
# G_e (F - M_aug Phi Phi^T F), modes/residual_flexibility.hpp).
#
# The clamped residual-flexibility set with the payload augmentation is the
# hardest case: its kept modes carry all but 2e-6 to 8e-5 (M_aug-norm) of the
# interface flexibility, so its Ritz shapes hold the kept modes' error
# magnified. It agrees at the issue's tolerances only since solve_eigen checks
# the block Lanczos pairs and refines them (fem/eigensolver.cpp): the block
# run alone stopped with the 0.6 Hz pair at residuals 8e-7, and the set then
# differed by 1.6e-6 in frequency and 3e-5 in geometric stiffness.
include: ../../../../meshes/srms/srms_common.yaml
body: lower_arm
units: *units
mesh: ../../../../meshes/srms/lower_arm_shell.geo
mesh_options:
  parameters: {outer_diameter: 1.0833333333333333, wall: 0.006666666666666667, n_around: 12, n_along_lower: 24}
materials: {boom: *boom_material}
sets:
  boom: {material: boom, shell: *boom_shell}
masses: [*wrist_housing]
rigid_links:
  - {name: elbow bracket and ring, reference: E, nodes: ring_inboard}
  - {name: wrist ring, reference: W, nodes: ring_outboard}
interfaces:
  - {name: E, node: E, role: inboard, joint: {type: free}}
  - {name: W, node: W, role: outboard}
mode_sets:
  - {name: craig-bampton-free, craig_bampton: {E: all}, modes: 8}
  - {name: craig-bampton-fixed-augmented, boundary: {E: fixed}, craig_bampton: {W: all},
     augmentation: {W: *payload}, cutoff_hz: 150}
  - {name: residual-fixed, boundary: {E: fixed}, residual_flexibility: [W], modes: 10}
  - {name: residual-free-augmented, residual_flexibility: [W], augmentation: {W: *payload}, modes: 10}
  - {name: residual-fixed-augmented, boundary: {E: fixed}, residual_flexibility: [W], augmentation: {W: *payload}, modes: 10}
