# Work-precision sweep of the paper's Example 1 (tools/mbsweep.cpp): the pinned
# beam with 1..20 cantilever modes against pinned-free modes, error against the
# truth model (40 pinned-free modes, tight tolerance: 20 are not enough to
# resolve the 20-cantilever-mode error, ~5e-6) and run time.
#   genmodes ../../beams/planar_beam.yaml -o DIR
#   mbsweep pinned_beam.yaml --modal-dir DIR -o ../../../docs/reports/scenes   # pinned_beam.{csv,md,png}
# Signal: the tip's y position in W, a physical quantity that means the same
# for every mode set and whose modal series converges. The pin angle and rate
# (root tangent at the driven point) converge slowly for both sets (their
# influence coefficients psi_i'(0) grow with i), so even the 20-mode truth is
# not converged there: add pin.q, pin.u to see it.
description: paper Example 1, cantilever against pinned-free modes
scene: ../pinned_beam_example1.yaml
t_end: 1
repeats: 3
signals: ["beam.tip.position[y]"]
integrators:
  - {method: cvode-bdf, rtol: [1.0e-4, 1.0e-6, 1.0e-8]}
  - {method: arkode-erk, rtol: [1.0e-4, 1.0e-6]}
  - {method: fixed-erk, order: 4, step: [5.0e-4, 2.5e-4]}
  - {method: generalized-alpha, rho_inf: 0.8, step: [5.0e-4, 2.5e-4]}
variants:
  - name: cantilever
    bodies: {beam: {modal_file: planar_beam.cantilever.h5}}
    modes: [1, 2, 3, 5, 8, 10, 15, 20]
  - name: pinned
    bodies: {beam: {modal_file: planar_beam.pinned.h5}}
    modes: [1, 2, 3, 5, 10, 20]
reference:
  bodies: {beam: {modal_file: planar_beam.pinned-40.h5, modes: 40}}
  integrator: {method: cvode-bdf, rtol: 1.0e-12, atol: 1.0e-14}
