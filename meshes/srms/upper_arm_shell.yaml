# SRMS-like upper arm, shell model: the upper boom as a thin tube of MITC4
# quadrilaterals whose end rings are tied by rigid links to S and E; the same
# housings, material and tube as upper_arm_beam.yaml (all from srms_common.yaml).
include: srms_common.yaml
body: upper_arm
units: *units
mesh: upper_arm_shell.geo
mesh_options: {parameters: *tube}
materials: {boom: *boom_material}
sets:
  boom: {material: boom, shell: *boom_shell}
masses: [*shoulder_housing, *elbow_housing]
rigid_links:
  - {name: shoulder ring, reference: S, nodes: ring_inboard}
  - {name: elbow ring, reference: E, nodes: ring_outboard}
interfaces:
  - {name: S, node: S, role: inboard, joint: {type: free}}
  - {name: E, node: E, role: outboard}
mode_sets:
  - name: free-free
    cutoff_hz: 1000
  - name: free-augmented
    augmentation:
      E: {rigid_of: [{spec: lower_arm_shell.yaml, mode_set: fixed-augmented}]}
    cutoff_hz: 1000
