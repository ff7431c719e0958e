# The SRMS locked-joint comparison (the paper's Sec. V, Example 1; issues 6
# and 15), beam link models: the one-body truth against the three-body models
# of four component-mode families at modal cuts of 100, 300 and 1000 Hz over
# 0.5 s. Run by tools/run-main and tools/regen-reports (README.md here):
#   mbsweep examples/srms_comparison/comparison-beam.yaml -m out/srms/beam -o out/main/beam
title: SRMS locked joints, beam link models, 0.5 s
scene: ../../meshes/srms/scenes/augmented.yaml
repeats: 1
cut_hz: [100, 300, 1000]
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
histories: [100, 1000]
plots:
  - {script: ../../tools/plot_srms_comparison.py, output: comparison-beam.png,
     args: ["{dir}/{name}-histories-1000.csv", "{output}", beam]}
  - {script: ../../tools/plot_srms_comparison.py, output: comparison-beam-100Hz.png,
     args: ["{dir}/{name}-histories-100.csv", "{output}", beam]}
  - {script: ../../tools/plot_srms_work_precision.py, output: work-precision-beam.png,
     args: ["{dir}/{name}.json", "{output}"]}
