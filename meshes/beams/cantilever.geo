// Uniform straight beam on the x axis, root at the origin: a line mesh of
// n_elements two-node elements for the beam-element tests and the demo job.
// Only geometry and mesh density live here; material and section come from
// the recipe or component spec. Override with gmsh -setnumber name value.
DefineConstant[
  length = {1.0, Name "Parameters/length"},
  n_elements = {40, Name "Parameters/n_elements"}
];

Point(1) = {0, 0, 0};
Point(2) = {length, 0, 0};
Line(1) = {1, 2};
Transfinite Curve{1} = n_elements + 1;

Physical Curve("beam") = {1};
Physical Point("root") = {1};
Physical Point("tip") = {2};
