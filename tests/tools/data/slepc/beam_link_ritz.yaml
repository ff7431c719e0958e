# The beam link of beam_link.yaml in Craig-Bampton and residual-flexibility
# sets, whose bases the SLEPc backend computes across the ranks as it does
# the normal modes (static shapes by MUMPS static solves, K Psi and M_aug Psi
# by the PETSc matrices, the small Ritz eigenproblem on rank 0, integrals and
# geometric stiffness per rank; modes/basis_operators.hpp). The sets take
# every path of the serial code: fixed-interface and free (the constraint
# modes span the six rigid motions, dropped), orthogonalised and raw, and the
# residual flexibility clamped and free (inertia relief, modal damping of the
# reduced model), both also with the payload augmentation at W: the free set's
# kept modes carry all but 4e-4 of the transverse interface flexibility, so
# the shapes hold the kept modes' error magnified unless computed as
# G_e (F - M_aug Phi Phi^T F) (modes/residual_flexibility.hpp).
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
  - {name: craig-bampton-raw, boundary: {E: fixed}, craig_bampton: {W: [ux, uz, ry]}, basis: raw, modes: 6,
     damping: 0.02}
  - {name: craig-bampton-free, craig_bampton: {E: all}, modes: 6}
  - {name: residual, boundary: {E: fixed}, residual_flexibility: [W], cutoff_hz: 300}
  - {name: residual-free, residual_flexibility: [W], modes: 8, damping: 0.01}
  - {name: residual-free-augmented, residual_flexibility: [W], augmentation: {W: *payload}, modes: 8,
     damping: 0.01}
  - {name: residual-augmented, boundary: {E: fixed}, residual_flexibility: [W], augmentation: {W: *payload},
     cutoff_hz: 300}
