// A 1 x 0.5 plate of 4 x 2 quadrilaterals and 2 triangles, its x = 0 edge tied to a root node by a rigid link.
Point(1) = {0, 0, 0}; Point(2) = {1, 0, 0}; Point(3) = {1, 0.5, 0}; Point(4) = {0, 0.5, 0};
Point(5) = {-0.1, 0.25, 0}; Point(6) = {2, 0, 0}; 
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1}; Line(5) = {2, 6}; Line(6) = {6, 3};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, -2}; Plane Surface(2) = {2};
Transfinite Curve{1, 3} = 5; Transfinite Curve{2, 4} = 3; Transfinite Surface{1}; Recombine Surface{1};
Transfinite Curve{5, 6} = 3;
Physical Surface("plate") = {1, 2};
Physical Curve("edge") = {4};
Physical Point("root") = {5};
Physical Point("tip") = {6};
