# SRMS-like lower arm, beam model, for Example 2 (issue 6 item 5): the same
# link as lower_arm_beam.yaml, on the elbow pitch joint at E (about the lower
# arm's y axis). Its modes are pinned about y at E, consistent with that joint,
# and augmented at W with what is outboard of W in the Example 2 scene: the
# payload, rigidly attached (the composite rigid inertia across the locked
# wrist, scene/outboard_inertia.hpp).
include: srms_common.yaml
body: lower_arm
units: *units
mesh: lower_arm_beam.geo
materials: {boom: *boom_material}
sets:
  boom: {material: boom, beam: *boom_beam}
masses: [*wrist_housing]
rigid_links:
  - {name: elbow bracket, reference: E, nodes: boom_inboard}
interfaces:
  - {name: E, node: E, role: inboard, joint: {type: revolute, axis: [0, 1, 0]}}
  - {name: W, node: W, role: outboard}
mode_sets:
  - name: pinned
    boundary: {E: {pinned: [[0, 1, 0]]}}
    cutoff_hz: 1000
  - name: pinned-augmented
    boundary: {E: {pinned: [[0, 1, 0]]}}
    augmentation:
      W: {from_scene: {scene: example2/large.yaml, body: lower_arm}}
    cutoff_hz: 1000
