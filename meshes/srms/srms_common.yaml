# SRMS-like arm: every physical number of the arm, written once (issue 3 item 4).
# Units slug, ft, s (force lbf). The link specs (upper_arm_*.yaml,
# lower_arm_*.yaml, arm_*.yaml) start with `include: srms_common.yaml` and use
# these anchors as aliases (*name); the .geo files hold only the geometry
# (joint positions, mesh density), and take the tube's outer diameter and wall
# from here through mesh_options.parameters: *tube.
# This file may hold only `definitions:` (see modes/component_spec.hpp).
definitions:
  units: &units slug-ft-s
  # Boom material (aluminium-like); E in lbf/ft^2, density in slug/ft^3.
  material: &boom_material {E: 2.506e9, nu: 0.3, density: 3.221}
  # Boom tube: outer diameter 13.0 in = 13/12 ft, wall 0.08 in = 0.08/12 ft.
  # The names are also the shell .geo files' parameters.
  tube: &tube {outer_diameter: 1.0833333333333333, wall: &wall 0.006666666666666667}
  # 40 Timoshenko elements per boom (n_beam_* of the .geo), shear factor of the
  # hollow circle by Cowper from circular_tube.
  boom_beam: &boom_beam {theory: timoshenko, circular_tube: *tube, orientation: [0, 0, 1]}
  boom_shell: &boom_shell {thickness: *wall}
  # Joint housings (concentrated masses on the joint nodes, inertia about their centre).
  shoulder_housing: &shoulder_housing {name: shoulder housing, node: S, mass: 8.0, inertia: [0.6, 0.6, 0.6]}
  elbow_housing: &elbow_housing {name: elbow housing, node: E, mass: 7.0, inertia: [0.5, 0.5, 0.5]}
  wrist_housing: &wrist_housing {name: wrist and end effector, node: W, mass: 10.0, inertia: [1.2, 1.2, 1.2]}
  # Payload: a rigid sphere, centre at W + (1.5, 0, 0) ft, rigidly attached at W.
  # `payload` is the rigid body as an augmentation at W, `payload_at_W` the same
  # body as a concentrated mass on node W (the one-body model).
  payload: &payload {mass: &payload_mass 100.0, inertia: &payload_inertia [100.0, 100.0, 100.0],
                     offset: &payload_offset [1.5, 0.0, 0.0]}
  payload_at_W: &payload_at_W {name: payload, node: W, mass: *payload_mass, inertia: *payload_inertia,
                               offset: *payload_offset}
