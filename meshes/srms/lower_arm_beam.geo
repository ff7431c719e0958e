// SRMS-like lower arm, beam model: the lower boom as n_beam_lower two-node
// elements on the tube axis from its inboard end B = E + (0, 0, z_offset) to
// the wrist joint W. The elbow joint E is a separate node on the upper boom's
// axis; the elbow bracket is a rigid link E -> "boom_inboard" (recipe).
// Units ft. Geometry and mesh density only (see README.md); the component
// spec owns the numbers and overrides these defaults (-setnumber name value).
DefineConstant[
  x_E = {20.93, Name "Parameters/x_E"},          // elbow joint E = (x_E, 0, 0)
  x_W = {44.10, Name "Parameters/x_W"},          // wrist joint W = (x_W, 0, z_offset)
  z_offset = {0.75, Name "Parameters/z_offset"}, // lower boom axis above the upper boom's
  n_beam_lower = {40, Name "Parameters/n_beam_lower"}
];

Point(1) = {x_E, 0, 0};         // E
Point(2) = {x_E, 0, z_offset};  // B, the lower boom's first node
Point(3) = {x_W, 0, z_offset};  // W
Line(1) = {2, 3};
Transfinite Curve{1} = n_beam_lower + 1;

Physical Curve("boom") = {1};
Physical Point("E") = {1};
Physical Point("boom_inboard") = {2};
Physical Point("W") = {3};
