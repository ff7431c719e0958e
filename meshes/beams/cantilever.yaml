# A uniform slender beam (paper Example 1 and 2 in nondimensional units:
# mass per length rho A = 1, length 1, EI = 1), the main job until the SRMS
# comparison lands. Mode sets: cantilever, pinned-free, free-free, and pinned
# modes augmented with an end mass Me = 0.5 m (paper Example 2, Eq. 36).
body: beam
units: SI
mesh: cantilever.geo
mesh_options:
  parameters: {length: 1.0, n_elements: 80}
materials:
  unit: {E: 1.0e6, nu: 0.3, density: 1.0}   # E I = 1 and rho A = 1 with A = 1, I = 1e-6 (slender)
sets:
  beam:
    material: unit
    beam: {theory: euler-bernoulli, A: 1.0, Iy: 1.0e-6, Iz: 1.0e-6, J: 2.0e-6, orientation: [0, 0, 1]}
interfaces:
  - {name: root, node: root, role: inboard, joint: {type: revolute, axis: [0, 0, 1]}}
  - {name: tip, node: tip, role: outboard}
mode_sets:
  - name: cantilever
    boundary: {root: fixed}
    modes: 10
  - name: pinned
    boundary: {root: {pinned: [[0, 0, 1]]}}
    modes: 10
  - name: free-free
    modes: 10
  - name: pinned-augmented
    boundary: {root: {pinned: [[0, 0, 1]]}}
    augmentation:
      tip: {mass: 0.5}
    modes: 10
    damping: 0.01
