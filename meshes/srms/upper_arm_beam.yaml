# SRMS-like upper arm, beam model: the upper boom S -> E as 40 Timoshenko
# elements, the shoulder and elbow housings on S and E. Every number comes from
# srms_common.yaml; the geometry from upper_arm_beam.geo. In the Example 1
# scenes the shoulder S sits on a free joint from the inertial frame.
include: srms_common.yaml
body: upper_arm
units: *units
mesh: upper_arm_beam.geo
materials: {boom: *boom_material}
sets:
  boom: {material: boom, beam: *boom_beam}
masses: [*shoulder_housing, *elbow_housing]
interfaces:
  - {name: S, node: S, role: inboard, joint: {type: free}}
  - {name: E, node: E, role: outboard}
mode_sets:
  - name: free-free
    cutoff_hz: 1000
  # Free at S, augmented at E with everything outboard of the locked elbow:
  # the lower arm's rigid mass about E with its own augmentation (the payload at W).
  - name: free-augmented
    augmentation:
      E: {rigid_of: [{spec: lower_arm_beam.yaml, mode_set: fixed-augmented}]}
    cutoff_hz: 1000
