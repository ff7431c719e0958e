# The SRMS-like lower arm shell link (meshes/srms/lower_arm_shell.yaml: a
# tube of MITC4 quadrilaterals, rigid links to E and W) on a coarse mesh
# (12 around, 24 along: about 1.8k DOFs) for the backend comparison
# (slepc_backend_test): free (six rigid modes, exactly degenerate bending
# pairs of the axisymmetric tube) and fixed by cutoff. It asks for the SLEPc
# backend in the spec (eigen_backend); the CHOLMOD run overrides it with --backend.
include: ../../../../meshes/srms/srms_common.yaml
body: lower_arm
units: *units
eigen_backend: slepc
mesh: ../../../../meshes/srms/lower_arm_shell.geo
mesh_options:
  parameters: {outer_diameter: 1.0833333333333333, wall: 0.006666666666666667, n_around: 12, n_along_lower: 24}
materials: {boom: *boom_material}
sets:
  boom: {material: boom, shell: *boom_shell}
masses: [*wrist_housing]
rigid_links:
  - {name: elbow bracket and ring, reference: E, nodes: ring_inboard}
  - {name: wrist ring, reference: W, nodes: ring_outboard}
interfaces:
  - {name: E, node: E, role: inboard, joint: {type: free}}
  - {name: W, node: W, role: outboard}
mode_sets:
  - {name: free, modes: 12}
  - {name: fixed-cutoff, boundary: {E: fixed}, cutoff_hz: 150}
