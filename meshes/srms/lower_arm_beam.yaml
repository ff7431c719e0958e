# SRMS-like lower arm, beam model: the elbow bracket (a rigid link from the
# elbow joint E to the lower boom's first node B), the lower boom B -> W as 40
# Timoshenko elements, the wrist and end-effector housing on W. Every number
# comes from srms_common.yaml; the geometry from lower_arm_beam.geo. The
# inboard joint E is locked in the Example 1 scenes.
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
  - {name: E, node: E, role: inboard, joint: {type: fixed}}
  - {name: W, node: W, role: outboard}
mode_sets:
  - name: fixed
    boundary: {E: fixed}
    cutoff_hz: 1000
  # Fixed at E, augmented at W with the payload (rigidly attached there).
  - name: fixed-augmented
    boundary: {E: fixed}
    augmentation: {W: *payload}
    cutoff_hz: 1000
  # Issue 15, cut when generated at 100, 300 and 1000 Hz (the study reads
  # each): Craig-Bampton, the modes with E and W clamped plus the six
  # constraint modes of W; and the fixed-free modes plus the six
  # residual-flexibility shapes of W.
  - {name: craig-bampton-100, boundary: {E: fixed}, craig_bampton: {W: all}, cutoff_hz: 100}
  - {name: craig-bampton-300, boundary: {E: fixed}, craig_bampton: {W: all}, cutoff_hz: 300}
  - {name: craig-bampton-1000, boundary: {E: fixed}, craig_bampton: {W: all}, cutoff_hz: 1000}
  - {name: residual-100, boundary: {E: fixed}, residual_flexibility: [W], cutoff_hz: 100}
  - {name: residual-300, boundary: {E: fixed}, residual_flexibility: [W], cutoff_hz: 300}
  - {name: residual-1000, boundary: {E: fixed}, residual_flexibility: [W], cutoff_hz: 1000}
