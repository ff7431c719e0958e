// SRMS-like upper arm, shell model: the upper boom as a thin tube surface of
// structured quadrilaterals, n_around around x by n_along_upper along, at the
// wall's mid-surface radius R = (outer_diameter - wall)/2, from x_S to x_E.
// The joint nodes S and E are separate nodes on the axis; the recipe ties
// "ring_inboard" to S and "ring_outboard" to E by rigid links.
// Units ft. Geometry and mesh density only (see README.md); the component
// spec owns the numbers and overrides these defaults (-setnumber name value).
DefineConstant[
  x_S = {0.0, Name "Parameters/x_S"},
  x_E = {20.93, Name "Parameters/x_E"},
  outer_diameter = {13.0 / 12, Name "Parameters/outer_diameter"},  // 13.0 in
  wall = {0.08 / 12, Name "Parameters/wall"},                      // 0.08 in
  n_around = {24, Name "Parameters/n_around"},                     // multiple of 4
  n_along_upper = {120, Name "Parameters/n_along_upper"}
];
If (n_around % 4 != 0 || n_around < 8)
  Error("n_around must be a multiple of 4, at least 8; got %g", n_around);
EndIf
R = (outer_diameter - wall) / 2;

Point(1) = {x_S, 0, 0};  // S, also the inboard ring's centre
Point(2) = {x_E, 0, 0};  // E
Point(3) = {x_S, R, 0};
Point(4) = {x_S, 0, R};
Point(5) = {x_S, -R, 0};
Point(6) = {x_S, 0, -R};
Circle(1) = {3, 1, 4};
Circle(2) = {4, 1, 5};
Circle(3) = {5, 1, 6};
Circle(4) = {6, 1, 3};
Transfinite Curve{1:4} = n_around / 4 + 1;
tube[] = Extrude {x_E - x_S, 0, 0} { Curve{1:4}; Layers{n_along_upper}; Recombine; };

Physical Surface("boom") = {tube[1], tube[5], tube[9], tube[13]};
Physical Curve("ring_inboard") = {1:4};
Physical Curve("ring_outboard") = {tube[0], tube[4], tube[8], tube[12]};
Physical Point("S") = {1};
Physical Point("E") = {2};
