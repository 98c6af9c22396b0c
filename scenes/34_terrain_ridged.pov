// A ridged multifractal terrain: an isosurface over f_ridged_mf from functions.inc.
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -4.5> look_at <0, 0, 0.5> angle 50 }
light_source { <-5, 8, -3> color rgb 1 }
background { color rgb <0.6, 0.7, 0.9> }
isosurface {
  function { y - 0.35 * f_ridged_mf(x * 0.8, 0, z * 0.8, 0.6, 2.1, 5, 0.9, 1.1, 2) }
  contained_by { box { <-3, -0.1, -2>, <3, 1.2, 3> } }
  max_gradient 6
  accuracy 0.002
  pigment { color rgb <0.55, 0.5, 0.4> }
}
