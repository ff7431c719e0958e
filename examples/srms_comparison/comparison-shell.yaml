# The SRMS locked-joint comparison (the paper's Sec. V, Example 1; issues 6
# and 15), shell link models (the shell specs hold the normal-mode sets only): the
# one-body truth against the non-augmented and augmented three-body models at
# 100, 300 and 1000 Hz over 0.5 s (the truth and the 1000 Hz runs, 242-244
# modes, about 8 minutes each). Run by tools/run-main --shells and
# tools/regen-reports --shells (README.md here):
#   mbsweep examples/srms_comparison/comparison-shell.yaml -m out/srms/shell -o out/main/shell
title: SRMS locked joints, shell link models, 0.5 s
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
reference:
  scene: ../../meshes/srms/scenes/truth.yaml  # the one-body truth, its own integrator
  rename: {lower_arm: arm, upper_arm: arm}    # the same nodes on the one body
histories: [1000]
plots:
  - {script: ../../tools/plot_srms_comparison.py, output: comparison-shell.png,
     args: ["{dir}/{name}-histories-1000.csv", "{output}", shell]}
  - {script: ../../tools/plot_srms_work_precision.py, output: work-precision-shell.png,
     args: ["{dir}/{name}.json", "{output}"]}
