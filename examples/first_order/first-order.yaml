# SRMS Example 2 (the paper's Sec. V, Figs. 5 and 6; issue 6 item 5): when do
# the first-order modal terms M_i, N_i, Y_ik (Eqs. 14, 15, 21) matter? Each
# case (the arm on a rigid spherical base, pitch joints at S and E, open-loop
# half-sine torques over 90 s) runs with the first-order terms on and off, and
# on at 1/100 of the tolerances (the noise floor: the integration's own share
# of the difference). Every run keeps the second-order terms and the geometric
# stiffening (issue 11) and is checked by its work-energy balance. Run by
# tools/run-main and tools/regen-reports (README.md here):
#   mbsweep examples/first_order/first-order.yaml -m out/example2/modes -o out/main/example2
title: SRMS Example 2, first-order terms, cut 100 Hz
cases:
  - {name: large, scene: ../../meshes/srms/example2/large.yaml}
  - {name: small, scene: ../../meshes/srms/example2/small.yaml}
repeats: 1
cut_hz: 100
energy_balance: true   # max_t |E - E0 - W| / max_t |E - E0|, W the joint torques' work
signals:
  # the upper arm's elastic deflection at E along its y axis [ft]:
  # rms(y - y_on) / rms(y_on) over the run, and its peak
  - {name: y at E, dataset: upper_arm.E.deflection, components: [y], metric: rms, summary: peak}
  # reported: the base's accumulated turn and the joints' largest excursions [deg]
  - {name: base turn, dataset: base.u, compare: false, summary: integral_of_norm, unit_factor: 57.29577951308232}
  - {name: shoulder, dataset: shoulder.q, change_from_start: true, compare: false, summary: peak,
     unit_factor: 57.29577951308232}
  - {name: elbow, dataset: elbow.q, change_from_start: true, compare: false, summary: peak,
     unit_factor: 57.29577951308232}
variants:
  - {name: on, terms: {first_order: on, geometric_stiffness: on}}
  - {name: off, terms: {first_order: off, geometric_stiffness: on}}
  - {name: noise_floor, terms: {first_order: on, geometric_stiffness: on}, tolerance_scale: 0.01}
reference: {variant: on}  # in each case: off's error is the terms' effect, noise_floor's the integration's
histories: true
plots:
  - {script: ../../tools/plot_first_order.py, output: first-order.png,
     args: ["{dir}/{name}-histories-100.csv", "{dir}/{name}.json", "{output}"]}
