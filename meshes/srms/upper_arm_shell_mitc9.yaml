# SRMS-like upper arm, quadratic shell model: upper_arm_shell.yaml meshed at
# second order (9-node MITC9 shells, midside nodes on the cylinder, no facets;
# rings of 3-node lines tied by the same rigid links); everything else as there.
include: srms_common.yaml
body: upper_arm
units: *units
mesh: upper_arm_shell.geo
mesh_options: {parameters: *tube}
materials: {boom: *boom_material}
sets:
  boom: {material: boom, shell: {thickness: *wall, element: mitc9}}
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
      E: {rigid_of: [{spec: lower_arm_shell_mitc9.yaml, mode_set: fixed-augmented}]}
    cutoff_hz: 1000
