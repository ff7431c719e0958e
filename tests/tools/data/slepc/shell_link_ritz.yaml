# The shell link of shell_link.yaml (MITC4 tube, rigid links to E and W,
# about 1.8k DOFs) in Craig-Bampton and residual-flexibility sets for the
# backend comparison (slepc_backend_test): free with the constraint modes of
# E (spanning the six rigid motions, dropped), clamped at E with those of W
# and the payload augmentation there (M_aug in the Ritz reduction; the
# tube's exactly degenerate bending pairs among the fixed-interface modes),
# and the residual flexibility of W clamped at E.
#
# Left out: residual-flexibility sets with the payload augmentation. Their
# highest Ritz pair holds its frequency to 2e-8 only (clamped, 10 modes), and
# MUMPS on 1 rank against MUMPS on 2 differs by as much (2.2e-8; a tighter
# eigen tolerance changes nothing): the round-off of the set, not a
# difference of the backends. The augmented modes carry nearly all of the
# interface flexibility, so Psi_r = G F - Phi Lambda^-1 Phi^T F is a small
# difference of large terms and holds the static solve's round-off magnified.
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
