// functions.inc's internal functions: f_torus and f_rounded_box as isosurfaces.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 50 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, -1.2 pigment { color rgb 0.75 } }
isosurface {
  function { f_torus(x, y, z, 0.8, 0.3) }
  contained_by { box { <-1.15, -0.35, -1.15>, <1.15, 0.35, 1.15> } }
  accuracy 0.002
  max_gradient 1.1
  pigment { color rgb <0.3, 0.8, 0.4> } finish { phong 0.6 }
  rotate x * -30
  translate x * -1.4
}
isosurface {
  function { f_rounded_box(x, y, z, 0.2, 0.8, 0.6, 0.7) }
  contained_by { box { -0.9, 0.9 } }
  accuracy 0.002
  max_gradient 1.1
  pigment { color rgb <0.8, 0.3, 0.6> } finish { phong 0.6 }
  rotate y * 30
  translate <1.4, -0.1, 0>
}
