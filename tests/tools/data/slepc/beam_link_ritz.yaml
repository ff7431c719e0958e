# The beam link of beam_link.yaml in the sets whose bases the SLEPc backend
# still completes on rank 0 with the serial K, M and CHOLMOD (Craig-Bampton
# constraint modes, residual-flexibility attachment shapes, their Ritz
# reduction and geometric stiffness; README): the normal modes come from
# SLEPc, the rest as on the CHOLMOD path, so the files must agree as closely.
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
  - {name: E, node: E, role: inboard, joint: {type: fixed}}
  - {name: W, node: W, role: outboard}
mode_sets:
  - {name: craig-bampton, boundary: {E: fixed}, craig_bampton: {W: all}, cutoff_hz: 300}
  - {name: residual, boundary: {E: fixed}, residual_flexibility: [W], cutoff_hz: 300}
