# The SRMS-like lower arm beam link (meshes/srms/lower_arm_beam.yaml, 40
# Timoshenko elements, a rigid link E -> B) in the sets the backend comparison
# (slepc_backend_test) needs: free (six rigid modes), pinned about y, and
# fixed with the payload augmentation by cutoff. The boom is a circular tube,
# so its bending modes come in nearly degenerate pairs.
include: ../../../../meshes/srms/srms_common.yaml
body: lower_arm
units: *units
mesh: ../../../../meshes/srms/lower_arm_beam.geo
materials: {boom: *boom_material}
sets:
  boom: {material: boom, beam: *boom_beam}
masses: [*wrist_housing]
rigid_links:
  - {name: elbow bracket, reference: E, nodes: boom_inboard}
interfaces:
  - {name: E, node: E, role: inboard, joint: {type: free}}
  - {name: W, node: W, role: outboard}
mode_sets:
  - {name: free, modes: 10}
  - {name: pinned, boundary: {E: {pinned: [[0, 1, 0]]}}, modes: 8}
  - {name: fixed-augmented-cutoff, boundary: {E: fixed}, augmentation: {W: *payload}, cutoff_hz: 300}
