# SRMS locked-joint comparison (issue 15): the three-body model with
# free-interface modes and residual flexibility: upper arm free-free plus the
# six inertia-relief residual-flexibility shapes of E, lower arm fixed at E
# and free at W plus the six residual-flexibility shapes of W; each set
# orthogonalised, payload rigid; the elbow and the wrist locked. The sets are
# cut when generated (cutoff_hz 100, 300, 1000 in the specs, the static shapes
# on top); the study reads the set of each cut, this scene names the
# 1000 Hz one. Free joint from the inertial frame at S, 5 ft lbf about z at S
# for 0.2 s. Units slug-ft-s.
description: SRMS arm, locked joints, three bodies, free-interface modes with residual flexibility
units: slug-ft-s
terms: {first_order: auto, second_order: off}
bodies:
  - {name: upper_arm, type: flexible, modal_file: upper_arm.residual-1000.h5}
  - {name: lower_arm, type: flexible, modal_file: lower_arm.residual-1000.h5}
  # payload: 100 slug sphere, 100 slug ft^2 about its centre, centre W + (1.5, 0, 0)
  - {name: payload, type: rigid, mass: 100.0, centre: [1.5, 0, 0], inertia: [100.0, 100.0, 100.0]}
joints:
  - {name: base, type: free, parent: world, child: upper_arm}
  - {name: elbow, type: locked, parent: upper_arm, interface: E, child: lower_arm}
  - {name: wrist, type: locked, parent: lower_arm, interface: W, child: payload}
loads:
  - name: shoulder_torque
    body: upper_arm
    interface: S
    torque: [0, 0, 5.0]
    frame: world
    profile: {type: pulse, amplitude: 1.0, start: 0, duration: 0.2}
integrator: {method: cvode-bdf, rtol: 1.0e-9, atol: 1.0e-12}
t_end: 0.5
output:
  interval: 0.0025
  euler: "123"
  signals: [{body: lower_arm, interface: W}, {body: upper_arm, interface: E}, {body: upper_arm, interface: S},
            {body: payload}, energy, momentum]
