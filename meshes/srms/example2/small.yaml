# SRMS Example 2 (issue 6 item 5; paper Sec. V, Figs. 5 and 6), small torques.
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
# The torques of large.yaml divided by 8 (the choices and their reasons are
# given there): in the rigid system the base turns about 80 deg, the shoulder
# about 120 deg and the elbow about 170 deg, the paper's "rotations limited to
# about 120 deg".
# The study (examples/first_order/first-order.yaml) runs this scene with first-order terms
# on and off; `terms` below is overridden there.
description: SRMS Example 2, base and pitch joints, small torques (large / 8)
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
  - {name: base_torque, joint: base, direction: [7.71605, 0, 1.85185],
     profile: {type: half_sine, amplitude: 1.0, start: 0, duration: 90}}
  - {name: shoulder_torque, joint: shoulder, direction: [0.037037],
     profile: {type: half_sine, amplitude: 1.0, start: 0, duration: 90}}
  - {name: elbow_torque, joint: elbow, direction: [-25.9259],
     profile: {type: half_sine, amplitude: 1.0, start: 0, duration: 90}}
integrator: {method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}
t_end: 90
output:
  interval: 0.01
  signals: [joints, {body: upper_arm, interface: E}, energy]
