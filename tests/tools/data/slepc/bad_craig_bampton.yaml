# A Craig-Bampton set of the free beam link (beam_link.yaml) whose one
# boundary DOF (W ux) leaves five rigid motions free: K_ii is singular, and
# the SLEPc backend's MUMPS factor must say so by its inertia
# (slepc_backend_test, SlepcBackendErrors).
include: ../../../../meshes/srms/srms_common.yaml
body: lower_arm
units: *units
mesh: ../../../../meshes/srms/lower_arm_beam.geo
materials: {boom: *boom_material}
sets:
  boom: {material: boom, beam: *boom_beam}
masses: [*wrist_housing]
rigid_links:
  - {name: elbow bracket, reference: E, nodes: boom_inboard}
interfaces:
  - {name: E, node: E, role: inboard, joint: {type: free}}
  - {name: W, node: W, role: outboard}
mode_sets:
  - {name: one-dof, craig_bampton: {W: [ux]}, modes: 4}
