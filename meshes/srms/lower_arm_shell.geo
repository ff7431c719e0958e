// SRMS-like lower arm, shell model: the lower boom as a thin tube surface of
// structured quadrilaterals, n_around around x by n_along_lower along, at the
// wall's mid-surface radius R = (outer_diameter - wall)/2, on the axis
// z = z_offset from x_E to x_W. The elbow joint E = (x_E, 0, 0) and the wrist
// joint W = (x_W, 0, z_offset) are separate nodes on the axes; the recipe
// ties "ring_inboard" to E (the elbow bracket) and "ring_outboard" to W by
// rigid links.
// Units ft. Geometry and mesh density only (see README.md); the component
// spec owns the numbers and overrides these defaults (-setnumber name value).
DefineConstant[
  x_E = {20.93, Name "Parameters/x_E"},
  x_W = {44.10, Name "Parameters/x_W"},
  z_offset = {0.75, Name "Parameters/z_offset"},
  outer_diameter = {13.0 / 12, Name "Parameters/outer_diameter"},  // 13.0 in
  wall = {0.08 / 12, Name "Parameters/wall"},                      // 0.08 in
  n_around = {24, Name "Parameters/n_around"},                     // multiple of 4
  n_along_lower = {132, Name "Parameters/n_along_lower"}
];
If (n_around % 4 != 0 || n_around < 8)
  Error("n_around must be a multiple of 4, at least 8; got %g", n_around);
EndIf
R = (outer_diameter - wall) / 2;

Point(1) = {x_E, 0, 0};         // E
Point(2) = {x_W, 0, z_offset};  // W
Point(3) = {x_E, 0, z_offset};  // B, centre of the inboard ring (not a node)
Point(4) = {x_E, R, z_offset};
Point(5) = {x_E, 0, z_offset + R};
Point(6) = {x_E, -R, z_offset};
Point(7) = {x_E, 0, z_offset - R};
Circle(1) = {4, 3, 5};
Circle(2) = {5, 3, 6};
Circle(3) = {6, 3, 7};
Circle(4) = {7, 3, 4};
Transfinite Curve{1:4} = n_around / 4 + 1;
tube[] = Extrude {x_W - x_E, 0, 0} { Curve{1:4}; Layers{n_along_lower}; Recombine; };

Physical Surface("boom") = {tube[1], tube[5], tube[9], tube[13]};
Physical Curve("ring_inboard") = {1:4};
Physical Curve("ring_outboard") = {tube[0], tube[4], tube[8], tube[12]};
Physical Point("E") = {1};
Physical Point("W") = {2};
