# The SRMS locked-joint comparison over 5 s, the longer check (README.md
# here): the models of comparison-beam.yaml at the 300 Hz cut, every run
# (the truth too) at rtol 1e-8, atol 1e-11. Run by tools/run-main and
# tools/regen-reports:
#   mbsweep examples/srms_comparison/comparison-beam-5s.yaml -m out/srms/beam -o out/main/beam
title: SRMS locked joints, beam link models, 5 s
t_end: 5
scene: ../../meshes/srms/scenes/augmented.yaml
repeats: 1
cut_hz: 300
integrators: [{method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-11}]
# Every signal at the same physical points of the two models; each signal's
# components share one scale (a component near zero in the planar motion does
# not divide by zero). Angles in rad (the relative errors do not depend on it).
metric: max_relative
scale: shared
signals:
  - {name: payload rotation, dataset: lower_arm.W.euler123, unit_factor: 0.017453292519943295}  # Euler 1-2-3, deg -> rad
  - {name: payload position, point: {frame: lower_arm.W, offset: [1.5, 0, 0]}, change_from_start: true}  # the payload centre
  - {name: E displacement, dataset: upper_arm.E.position, change_from_start: true}
  - {name: W displacement, dataset: lower_arm.W.position, change_from_start: true}
  # the shoulder node's own rotation, dominated by the modes near the cut in every truncated model
  - {name: S rotation, dataset: upper_arm.S.euler123, unit_factor: 0.017453292519943295, gated: false}
variants:
  - {name: nonaugmented, scene: ../../meshes/srms/scenes/nonaugmented.yaml}
  - {name: augmented, scene: ../../meshes/srms/scenes/augmented.yaml}
  # cut when generated (the static shapes lie above any cut): at a cut of N Hz
  # the sets "<body>.<set>-N.h5" are read, all of their shapes kept
  - {name: craig_bampton, scene: ../../meshes/srms/scenes/craig_bampton.yaml, per_cut_files: true}
  - {name: residual_flexibility, scene: ../../meshes/srms/scenes/residual_flexibility.yaml, per_cut_files: true}
reference:
  scene: ../../meshes/srms/scenes/truth.yaml  # the one-body truth, its own integrator
  rename: {lower_arm: arm, upper_arm: arm}    # the same nodes on the one body
  integrator: {method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-11}
histories: true
plots:
  - {script: ../../tools/plot_srms_comparison.py, output: comparison-beam-5s.png,
     args: ["{dir}/{name}-histories-300.csv", "{output}", beam]}
