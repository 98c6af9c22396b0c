// The classic CSG tree: a box intersected with a sphere, minus three cylinders along the axes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <3, 3, -4> look_at <0, 0, 0> angle 40 }
light_source { <5, 8, -6> color rgb 1 }
plane { y, -1.5 pigment { checker color rgb 0.8 color rgb 0.4 } }
difference {
  intersection { box { -1, 1 } sphere { 0, 1.35 } pigment { color rgb <0.9, 0.3, 0.2> } }
  cylinder { -2*x, 2*x, 0.6 }
  cylinder { -2*y, 2*y, 0.6 }
  cylinder { -2*z, 2*z, 0.6 pigment { color rgb <0.2, 0.5, 1> } }
  finish { phong 0.6 }
  rotate y*20
}
