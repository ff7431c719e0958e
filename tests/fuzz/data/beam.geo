// Tiny beam for the genmodes smoke tests: 10 elements on [0, 1] along x.
DefineConstant[
  length = {1.0, Name "Parameters/length"},
  n_elements = {10, Name "Parameters/n_elements"}
];
Point(1) = {0, 0, 0};
Point(2) = {length, 0, 0};
Line(1) = {1, 2};
Transfinite Curve{1} = n_elements + 1;
Physical Curve("beam") = {1};
Physical Point("root") = {1};
Physical Point("tip") = {2};
