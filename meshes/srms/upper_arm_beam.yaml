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
  # Issue 15, cut when generated at 100, 300 and 1000 Hz (the study reads
  # each): Craig-Bampton, the modes with E clamped (S free) plus the six
  # constraint modes of E, whose rigid motions are dropped; and free-free modes
  # plus the six inertia-relief residual-flexibility shapes of E.
  - {name: craig-bampton-100, craig_bampton: {E: all}, cutoff_hz: 100}
  - {name: craig-bampton-300, craig_bampton: {E: all}, cutoff_hz: 300}
  - {name: craig-bampton-1000, craig_bampton: {E: all}, cutoff_hz: 1000}
  - {name: residual-100, residual_flexibility: [E], cutoff_hz: 100}
  - {name: residual-300, residual_flexibility: [E], cutoff_hz: 300}
  - {name: residual-1000, residual_flexibility: [E], cutoff_hz: 1000}
