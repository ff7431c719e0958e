# SRMS-like arm as one body, beam model: the truth model of the locked-joint
# comparison (issue 6). Both booms (40 Timoshenko elements each), the elbow
# bracket (rigid link E -> the lower boom's first node), the three housings and
# the payload as a concentrated mass at W with its centre offset, all from
# srms_common.yaml. The shoulder S sits on a free joint.
include: srms_common.yaml
body: arm
units: *units
mesh: arm_beam.geo
materials: {boom: *boom_material}
sets:
  upper_boom: {material: boom, beam: *boom_beam}
  lower_boom: {material: boom, beam: *boom_beam}
masses: [*shoulder_housing, *elbow_housing, *wrist_housing, *payload_at_W]
rigid_links:
  - {name: elbow bracket, reference: E, nodes: lower_boom_inboard}
interfaces:
  - {name: S, node: S, role: inboard, joint: {type: free}}
  - {name: E, node: E, role: outboard}
  - {name: W, node: W, role: outboard}
mode_sets:
  - name: free-free
    cutoff_hz: 1000
