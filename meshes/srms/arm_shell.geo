// SRMS-like arm as one body, shell model: both booms as thin tube surfaces of
// structured quadrilaterals (n_around around x; n_along_upper, n_along_lower
// along) at the wall's mid-surface radius R = (outer_diameter - wall)/2. The
// upper boom runs on the x axis from x_S to x_E, the lower boom on z = z_offset
// from x_E to x_W. The joint nodes S, E, W are separate nodes on the axes; the
// recipe ties the rings by rigid links: S -> upper_ring_inboard,
// E -> upper_ring_outboard, E -> lower_ring_inboard (the elbow bracket),
// W -> lower_ring_outboard. Payload and housings are concentrated masses from
// the spec (payload centre W + (1.5, 0, 0), at node W).
// Units ft. Geometry and mesh density only (see README.md).
DefineConstant[
  x_S = {0.0, Name "Parameters/x_S"},
  x_E = {20.93, Name "Parameters/x_E"},
  x_W = {44.10, Name "Parameters/x_W"},
  z_offset = {0.75, Name "Parameters/z_offset"},
  outer_diameter = {13.0 / 12, Name "Parameters/outer_diameter"},  // 13.0 in
  wall = {0.08 / 12, Name "Parameters/wall"},                      // 0.08 in
  n_around = {24, Name "Parameters/n_around"},                     // multiple of 4
  n_along_upper = {120, Name "Parameters/n_along_upper"},
  n_along_lower = {132, Name "Parameters/n_along_lower"}
];
If (n_around % 4 != 0 || n_around < 8)
  Error("n_around must be a multiple of 4, at least 8; got %g", n_around);
EndIf
R = (outer_diameter - wall) / 2;

Point(1) = {x_S, 0, 0};         // S, also the upper inboard ring's centre
Point(2) = {x_E, 0, 0};         // E
Point(3) = {x_W, 0, z_offset};  // W

// Upper boom.
Point(11) = {x_S, R, 0};
Point(12) = {x_S, 0, R};
Point(13) = {x_S, -R, 0};
Point(14) = {x_S, 0, -R};
Circle(11) = {11, 1, 12};
Circle(12) = {12, 1, 13};
Circle(13) = {13, 1, 14};
Circle(14) = {14, 1, 11};
Transfinite Curve{11:14} = n_around / 4 + 1;
upper[] = Extrude {x_E - x_S, 0, 0} { Curve{11:14}; Layers{n_along_upper}; Recombine; };

// Lower boom (tags after those the upper boom's extrusion took).
pB = newp; Point(pB) = {x_E, 0, z_offset};  // B, centre of the lower inboard ring (not a node)
p1 = newp; Point(p1) = {x_E, R, z_offset};
p2 = newp; Point(p2) = {x_E, 0, z_offset + R};
p3 = newp; Point(p3) = {x_E, -R, z_offset};
p4 = newp; Point(p4) = {x_E, 0, z_offset - R};
c1 = newc; Circle(c1) = {p1, pB, p2};
c2 = newc; Circle(c2) = {p2, pB, p3};
c3 = newc; Circle(c3) = {p3, pB, p4};
c4 = newc; Circle(c4) = {p4, pB, p1};
Transfinite Curve{c1, c2, c3, c4} = n_around / 4 + 1;
lower[] = Extrude {x_W - x_E, 0, 0} { Curve{c1, c2, c3, c4}; Layers{n_along_lower}; Recombine; };

Physical Surface("upper_boom") = {upper[1], upper[5], upper[9], upper[13]};
Physical Surface("lower_boom") = {lower[1], lower[5], lower[9], lower[13]};
Physical Curve("upper_ring_inboard") = {11:14};
Physical Curve("upper_ring_outboard") = {upper[0], upper[4], upper[8], upper[12]};
Physical Curve("lower_ring_inboard") = {c1, c2, c3, c4};
Physical Curve("lower_ring_outboard") = {lower[0], lower[4], lower[8], lower[12]};
Physical Point("S") = {1};
Physical Point("E") = {2};
Physical Point("W") = {3};
