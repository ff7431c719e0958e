// SRMS-like arm as one body, beam model: upper boom S -> E and lower boom
// B -> W (B = E + (0, 0, z_offset)), each n_beam_* two-node elements on its
// axis. E is the upper boom's last node; the elbow bracket is a rigid link
// E -> "lower_boom_inboard" (recipe). Payload and housings are concentrated
// masses from the spec (payload centre W + (1.5, 0, 0), at node W).
// Units ft. Geometry and mesh density only (see README.md).
DefineConstant[
  x_S = {0.0, Name "Parameters/x_S"},
  x_E = {20.93, Name "Parameters/x_E"},
  x_W = {44.10, Name "Parameters/x_W"},
  z_offset = {0.75, Name "Parameters/z_offset"},
  n_beam_upper = {40, Name "Parameters/n_beam_upper"},
  n_beam_lower = {40, Name "Parameters/n_beam_lower"}
];

Point(1) = {x_S, 0, 0};         // S
Point(2) = {x_E, 0, 0};         // E
Point(3) = {x_E, 0, z_offset};  // B
Point(4) = {x_W, 0, z_offset};  // W
Line(1) = {1, 2};
Line(2) = {3, 4};
Transfinite Curve{1} = n_beam_upper + 1;
Transfinite Curve{2} = n_beam_lower + 1;

Physical Curve("upper_boom") = {1};
Physical Curve("lower_boom") = {2};
Physical Point("S") = {1};
Physical Point("E") = {2};
Physical Point("lower_boom_inboard") = {3};
Physical Point("W") = {4};
