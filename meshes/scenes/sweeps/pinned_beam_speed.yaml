# Engine speed (issue 12, item 4): run time against integration error on the
# 10 m pinned beam with 5 pinned-free modes (../pinned_beam_10m.yaml); the
# reference is a tight run of the same model, so the error is the integrator's.
#   genmodes ../../beams/pinned_beam_10m.yaml -o DIR
#   mbsweep pinned_beam_speed.yaml --modal-dir DIR -o ../../../docs/reports/scenes   # pinned_beam_speed.{csv,md,png}
description: 10 m pinned beam, 5 modes, run time against integration error
scene: ../pinned_beam_10m.yaml
t_end: 1.886
repeats: 5
signals: ["beam.tip.position[y]"]
integrators:
  - {method: cvode-bdf, rtol: [1.0e-3, 1.0e-4, 1.0e-5, 1.0e-6], atol: [1.0e-5, 1.0e-6, 1.0e-7, 1.0e-8]}
  - {method: arkode-erk, rtol: [1.0e-3, 1.0e-4, 1.0e-5, 1.0e-6], atol: [1.0e-5, 1.0e-6, 1.0e-7, 1.0e-8]}
  - {method: generalized-alpha, rho_inf: 0.8, step: [2.0e-3, 1.0e-3, 5.0e-4, 2.5e-4]}
  - {method: fixed-erk, order: 4, step: [2.0e-3, 1.0e-3]}
variants:
  - name: pinned NM=5
    bodies: {beam: {modal_file: pinned_beam_10m.pinned.h5, modes: 5}}
reference:
  integrator: {method: cvode-bdf, rtol: 1.0e-12, atol: 1.0e-14}
