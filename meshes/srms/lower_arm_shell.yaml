# SRMS-like lower arm, shell model: the lower boom as a thin tube of MITC4
# quadrilaterals; its inboard ring is tied to E by one rigid link (the elbow
# bracket and the ring in one), its outboard ring to W. The same housing,
# material and tube as lower_arm_beam.yaml (all from srms_common.yaml).
include: srms_common.yaml
body: lower_arm
units: *units
mesh: lower_arm_shell.geo
mesh_options: {parameters: *tube}
materials: {boom: *boom_material}
sets:
  boom: {material: boom, shell: *boom_shell}
masses: [*wrist_housing]
rigid_links:
  - {name: elbow bracket and ring, reference: E, nodes: ring_inboard}
  - {name: wrist ring, reference: W, nodes: ring_outboard}
interfaces:
  - {name: E, node: E, role: inboard, joint: {type: fixed}}
  - {name: W, node: W, role: outboard}
mode_sets:
  - name: fixed
    boundary: {E: fixed}
    cutoff_hz: 1000
  - name: fixed-augmented
    boundary: {E: fixed}
    augmentation: {W: *payload}
    cutoff_hz: 1000
