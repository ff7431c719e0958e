# SRMS-like upper arm, beam model, for Example 2 (issue 6 item 5): the same
# link as upper_arm_beam.yaml, on a pitch joint at S (about the upper arm's y
# axis) from the rigid base. Its modes are pinned about y at S, consistent with
# that joint, and augmented at E with the effective inertia of everything
# outboard of E in the Example 2 scene at its initial configuration (elbow at
# 135 deg): the articulated-body inertia of the lower arm and payload across the
# elbow pitch joint (scene/outboard_inertia.hpp). genmodes reads the lower
# arm's modal file for it, so generate lower_arm_pitch_beam.yaml first.
include: srms_common.yaml
body: upper_arm
units: *units
mesh: upper_arm_beam.geo
materials: {boom: *boom_material}
sets:
  boom: {material: boom, beam: *boom_beam}
masses: [*shoulder_housing, *elbow_housing]
interfaces:
  - {name: S, node: S, role: inboard, joint: {type: revolute, axis: [0, 1, 0]}}
  - {name: E, node: E, role: outboard}
mode_sets:
  - name: pinned
    boundary: {S: {pinned: [[0, 1, 0]]}}
    cutoff_hz: 1000
  - name: pinned-augmented
    boundary: {S: {pinned: [[0, 1, 0]]}}
    augmentation:
      E: {from_scene: {scene: example2/large.yaml, body: upper_arm}}
    cutoff_hz: 1000
