# SRMS Example 2 (issue 6 item 5; paper Sec. V, Figs. 5 and 6), large torques.
# The upper and lower arm of Example 1 and the payload locked at W, on a rigid
# spherical base body (200 slug, 200 slug ft^2) that has three rotational DOFs
# and no translation: a spherical joint at the base's centre, fixed in W.
# Pitch joints: S (base -> upper arm, about the upper arm's y axis) and E
# (upper -> lower arm, about the lower arm's y axis), the elbow starting at
# 135 deg. Mode sets pinned about y at S and at E (consistent with the
# joints), augmented with the outboard effective inertia at E (across the
# elbow pitch joint) and at W (the payload): ../upper_arm_pitch_beam.yaml,
# ../lower_arm_pitch_beam.yaml. Units slug-ft-s.
#
# Choices the paper leaves open, and why:
# - The shoulder S is at the base's centre. With S on the base's surface
#   (1.58 ft out) the rigid motion under these torques is chaotic: tightening
#   rtol from 1e-8 to 1e-10 moves the elbow angle by 124 deg, so a comparison
#   of two models would measure the chaos, not the terms.
# - Open-loop torques, each a half-sine over the whole run, on the base (in
#   base axes) and on both pitch joints. Their sizes give the paper's kind of
#   maneuver: in the rigid system the base turns about 1650 deg (the
#   accumulated angle, the integral of |w_base|) and the elbow about 560 deg.
#   A rigid system's motion is the same at any duration T with torques scaled
#   by 1/T^2; T = 90 s is the shortest of 20, 60 and 90 s at which both runs
#   of the study stay valid (at 20 s the lower arm deflects 0.17-0.21 L; at
#   60 s the second-order softening turns the effective stiffness negative at
#   52 s). small.yaml has the same torques divided by 8.
# - Second-order terms are on. With them off, the mass matrix of this model
#   loses positive definiteness when the arm folds (at t = 0.55 T for T = 20,
#   60 and 90 s), and the run stops there saying so. The likely cause: the
#   elbow and wrist housings dominate each link's own mass, so a link's first
#   augmented mode nearly reproduces its rigid rotation (h mu^-1 h^T is 0.9996
#   of I_q), and an inertia truncated before the P_ik eta eta term of Eq. 12
#   has almost no margin to lose.
# The study (examples/first_order/first-order.yaml) runs this scene with first-order terms
# on and off; `terms` below is overridden there.
description: SRMS Example 2, base and pitch joints, large torques
units: slug-ft-s
terms: {first_order: on, second_order: on}
bodies:
  - {name: base, type: rigid, mass: 200.0, centre: [0, 0, 0], inertia: [200.0, 200.0, 200.0],
     interfaces: {S: [0, 0, 0]}}
  - {name: upper_arm, type: flexible, modal_file: upper_arm.pinned-augmented.h5, cutoff_hz: 1000, damping: 0.0}
  - {name: lower_arm, type: flexible, modal_file: lower_arm.pinned-augmented.h5, cutoff_hz: 1000, damping: 0.0}
  # payload: 100 slug sphere, 100 slug ft^2 about its centre, centre W + (1.5, 0, 0)
  - {name: payload, type: rigid, mass: 100.0, centre: [1.5, 0, 0], inertia: [100.0, 100.0, 100.0]}
joints:
  - {name: base, type: spherical, parent: world, child: base}
  - {name: shoulder, type: revolute, parent: base, interface: S, child: upper_arm, axis: [0, 1, 0]}
  - {name: elbow, type: revolute, parent: upper_arm, interface: E, child: lower_arm, axis: [0, 1, 0], q0: [135]}
  - {name: wrist, type: locked, parent: lower_arm, interface: W, child: payload}
loads:  # ft lbf
  - {name: base_torque, joint: base, direction: [61.7284, 0, 14.8148],
     profile: {type: half_sine, amplitude: 1.0, start: 0, duration: 90}}
  - {name: shoulder_torque, joint: shoulder, direction: [0.296296],
     profile: {type: half_sine, amplitude: 1.0, start: 0, duration: 90}}
  - {name: elbow_torque, joint: elbow, direction: [-207.407],
     profile: {type: half_sine, amplitude: 1.0, start: 0, duration: 90}}
integrator: {method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}
t_end: 90
output:
  interval: 0.01
  signals: [joints, {body: upper_arm, interface: E}, energy]
