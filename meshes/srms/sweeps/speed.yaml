# Engine speed (issue 12, item 4): run time against integration error of the
# SRMS augmented three-body model at the 100 Hz cut (0.5 s), the reference a
# tight run of the same model, so the error is the integrator's.
#   genmodes ../{lower_arm,upper_arm}_beam.yaml -o DIR
#   mbsweep speed.yaml --modal-dir DIR -o ../../../docs/reports/srms   # speed.{csv,md,png}
description: SRMS augmented model at 100 Hz, run time against integration error
scene: ../scenes/augmented.yaml
t_end: 0.5
repeats: 3
signals: [lower_arm.W.euler123]
integrators:
  - {method: cvode-bdf, rtol: [1.0e-4, 1.0e-5, 1.0e-6, 1.0e-7], atol: [1.0e-7, 1.0e-8, 1.0e-9, 1.0e-10]}
  - {method: arkode-erk, rtol: [1.0e-4, 1.0e-5, 1.0e-6], atol: [1.0e-7, 1.0e-8, 1.0e-9]}
  - {method: generalized-alpha, rho_inf: 0.8, step: [1.0e-3, 5.0e-4, 2.5e-4]}
variants:
  - name: augmented 100 Hz
    bodies: {upper_arm: {cutoff_hz: 100}, lower_arm: {cutoff_hz: 100}}
reference:
  integrator: {method: cvode-bdf, rtol: 1.0e-11, atol: 1.0e-14}
