# The shell link of shell_link.yaml (MITC4 tube, rigid links to E and W,
# about 1.8k DOFs) in Craig-Bampton and residual-flexibility sets for the
# backend comparison (slepc_backend_test): free with the constraint modes of
# E (spanning the six rigid motions, dropped), clamped at E with those of W
# (the tube's exactly degenerate bending pairs among the fixed-interface
# modes), and the residual flexibility of W clamped at E with the payload
# augmentation (M_aug in the Ritz reduction). Left out: the free residual
# flexibility with the payload, whose highest Ritz pair (454 Hz) holds its
# frequency to 1.5e-9 and its interface motions to 3e-8 only: MUMPS on 1 and
# on 2 ranks differ by 0.9e-9 and 1e-8 themselves, so that is the round-off of
# the set (its relief against a payload heavier than the tube), not a
# difference of the backends; beam_link_ritz.yaml has the free one unaugmented.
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
  - {name: craig-bampton-fixed, boundary: {E: fixed}, craig_bampton: {W: all}, cutoff_hz: 150}
  - {name: residual-fixed-augmented, boundary: {E: fixed}, residual_flexibility: [W], augmentation: {W: *payload},
     modes: 10}
