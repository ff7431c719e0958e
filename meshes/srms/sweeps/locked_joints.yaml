# Work-precision sweep of the SRMS locked-joint scenes (issue 7 item 1,
# tools/mbsweep.cpp): augmented against non-augmented three-body models, modes
# kept per component (cuts at 100, 300 and 1000 Hz), over integrators and
# tolerances; error against the one-body truth on the payload's rotation.
#   genmodes ../{lower_arm,upper_arm,arm}_beam.yaml -o DIR
#   mbsweep locked_joints.yaml --modal-dir DIR -o ../../../docs/reports/srms   # locked_joints.{csv,md,png}
description: SRMS locked joints, augmented against non-augmented modes
scene: ../scenes/augmented.yaml
t_end: 0.5
repeats: 1
signals: [lower_arm.W.euler123]
integrators:
  - {method: cvode-bdf, rtol: [1.0e-6, 1.0e-8], atol: [1.0e-9, 1.0e-11]}
  - {method: arkode-erk, rtol: [1.0e-6, 1.0e-8], atol: [1.0e-9, 1.0e-11]}
variants:
  - name: nonaugmented 100 Hz
    scene: ../scenes/nonaugmented.yaml
    bodies: {upper_arm: {cutoff_hz: 100}, lower_arm: {cutoff_hz: 100}}
  - name: nonaugmented 300 Hz
    scene: ../scenes/nonaugmented.yaml
    bodies: {upper_arm: {cutoff_hz: 300}, lower_arm: {cutoff_hz: 300}}
  - name: nonaugmented 1000 Hz
    scene: ../scenes/nonaugmented.yaml
    bodies: {upper_arm: {cutoff_hz: 1000}, lower_arm: {cutoff_hz: 1000}}
  - name: augmented 100 Hz
    scene: ../scenes/augmented.yaml
    bodies: {upper_arm: {cutoff_hz: 100}, lower_arm: {cutoff_hz: 100}}
  - name: augmented 300 Hz
    scene: ../scenes/augmented.yaml
    bodies: {upper_arm: {cutoff_hz: 300}, lower_arm: {cutoff_hz: 300}}
  - name: augmented 1000 Hz
    scene: ../scenes/augmented.yaml
    bodies: {upper_arm: {cutoff_hz: 1000}, lower_arm: {cutoff_hz: 1000}}
reference:
  scene: ../scenes/truth.yaml
  signals: [arm.W.euler123]
  integrator: {method: cvode-bdf, rtol: 1.0e-10, atol: 1.0e-13}
