# SRMS-like lower arm, quadratic shell model: lower_arm_shell.yaml meshed at
# second order (9-node MITC9 shells, midside nodes on the cylinder, no facets;
# rings of 3-node lines tied by the same rigid links); everything else as there.
include: srms_common.yaml
body: lower_arm
units: *units
mesh: lower_arm_shell.geo
mesh_options: {parameters: *tube}
materials: {boom: *boom_material}
sets:
  boom: {material: boom, shell: {thickness: *wall, element: mitc9}}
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
