// SRMS-like upper arm, beam model: the upper boom as n_beam_upper two-node
// elements on the tube axis from the shoulder joint S to the elbow joint E.
// Units ft. Geometry and mesh density only (see README.md); the component
// spec owns the numbers and overrides these defaults (-setnumber name value).
DefineConstant[
  x_S = {0.0, Name "Parameters/x_S"},            // shoulder joint S = (x_S, 0, 0)
  x_E = {20.93, Name "Parameters/x_E"},          // elbow joint E = (x_E, 0, 0)
  n_beam_upper = {40, Name "Parameters/n_beam_upper"}
];

Point(1) = {x_S, 0, 0};  // S
Point(2) = {x_E, 0, 0};  // E
Line(1) = {1, 2};
Transfinite Curve{1} = n_beam_upper + 1;

Physical Curve("boom") = {1};
Physical Point("S") = {1};
Physical Point("E") = {2};
