# SRMS-like arm as one body, shell model: both booms as thin tubes of MITC4
# quadrilaterals, their end rings tied by rigid links to S, E (both rings: the
# upper boom's end, and the lower boom's start through the elbow bracket) and
# W; the housings and the payload as in arm_beam.yaml (srms_common.yaml).
include: srms_common.yaml
body: arm
units: *units
mesh: arm_shell.geo
mesh_options: {parameters: *tube}
materials: {boom: *boom_material}
sets:
  upper_boom: {material: boom, shell: *boom_shell}
  lower_boom: {material: boom, shell: *boom_shell}
masses: [*shoulder_housing, *elbow_housing, *wrist_housing, *payload_at_W]
rigid_links:
  - {name: shoulder ring, reference: S, nodes: upper_ring_inboard}
  - {name: elbow ring, reference: E, nodes: upper_ring_outboard}
  - {name: elbow bracket and ring, reference: E, nodes: lower_ring_inboard}
  - {name: wrist ring, reference: W, nodes: lower_ring_outboard}
interfaces:
  - {name: S, node: S, role: inboard, joint: {type: free}}
  - {name: E, node: E, role: outboard}
  - {name: W, node: W, role: outboard}
mode_sets:
  - name: free-free
    cutoff_hz: 1000
