# A rigid compound pendulum: a uniform bar (mass 1 kg, length 1 m) pinned at
# one end about z, hanging along -y under gravity, released from 5 degrees.
# Small-amplitude period 2 pi sqrt(I / (m g d)), I = m L^2/3, d = L/2: 1.6386 s.
description: rigid compound pendulum
units: SI
gravity: [0, -9.81, 0]
bodies:
  - name: bar
    type: rigid
    mass: 1.0
    centre: [0.5, 0, 0]                 # from the pivot q, body axes
    inertia: [1.0e-6, 0.0833333333333333, 0.0833333333333333]   # about the centre
    interfaces: {tip: [1, 0, 0]}
joints:
  - name: pivot
    type: revolute
    parent: world
    child: bar
    axis: [0, 0, 1]
    frame: {sequence: "123", angles: [0, 0, -90]}   # bar along -y at q = 0
    q0: [5]                              # degrees
    u0: [0]                              # deg/s
integrator: {method: cvode-bdf, rtol: 1.0e-10, atol: 1.0e-12}
t_end: 5
output:
  interval: 0.01
  euler: "321"
  signals: [joints, energy, {body: bar}, {body: bar, interface: tip}]
