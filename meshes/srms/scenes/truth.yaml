# SRMS locked-joint comparison (issue 6, the paper's Sec. V Example 1): the
# truth model, the whole arm with its payload as one flexible body (free-free
# modes of meshes/srms/arm_*.yaml, all below 1000 Hz), free to translate and
# rotate through a free joint from the inertial frame to the shoulder node S.
# Load: 5 ft lbf about z at S for 0.2 s. Units slug-ft-s.
# Modal files: mbrun --modal-dir DIR (the genmodes output folder).
description: SRMS arm, locked joints, one-body truth
units: slug-ft-s
terms: {first_order: auto, second_order: off}
bodies:
  - {name: arm, type: flexible, modal_file: arm.free-free.h5, cutoff_hz: 1000, damping: 0.0}
joints:
  - {name: base, type: free, parent: world, child: arm}
loads:
  - name: shoulder_torque
    body: arm
    interface: S
    torque: [0, 0, 5.0]
    frame: world
    profile: {type: pulse, amplitude: 1.0, start: 0, duration: 0.2}
integrator: {method: cvode-bdf, rtol: 1.0e-9, atol: 1.0e-12}
t_end: 0.5
output:
  interval: 0.0025
  euler: "123"
  signals: [{body: arm, interface: W}, {body: arm, interface: E}, {body: arm, interface: S}, energy, momentum]
