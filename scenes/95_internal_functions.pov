// functions.inc's internal functions as isosurfaces: f_helix1, f_spiral, f_mesh1 and
// f_lemniscate_of_gerono (each one formula that povc's stack machine runs).
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.3, 0> angle 55 }
light_source { <-4, 8, -6> color rgb 1 }
isosurface {      // two strands of round section winding round y
  function { f_helix1(x, y, z, 2, 3, 0.15, 0.5, 1, 1, 0) }
  contained_by { box { <-0.7, -1, -0.7>, <0.7, 1, 0.7> } }
  accuracy 0.001
  max_gradient 3
  pigment { color rgb <0.9, 0.5, 0.2> } finish { phong 0.5 }
  translate <-2, 0.4, 0.5>
}
isosurface {      // a flat spiral with a square section
  function { f_spiral(x, y, z, 0.3, 0.08, 1.1, 0, 0, 0) }
  contained_by { box { <-1.2, -0.2, -1.2>, <1.2, 0.2, 1.2> } }
  accuracy 0.001
  max_gradient 2
  pigment { color rgb <0.3, 0.6, 0.9> } finish { phong 0.5 }
  rotate x * -40
  translate <0.3, 0.6, 0.3>
}
isosurface {      // a woven mesh
  function { f_mesh1(x, y, z, 0.3, 0.3, 1, 0.06, 1) - 0.05 }
  contained_by { box { <-3, -0.15, -1.5>, <3, 0.15, 1.5> } }
  accuracy 0.001
  max_gradient 2.5
  pigment { color rgb <0.8, 0.8, 0.7> }
  translate <0, -1, 0>
}
isosurface {      // the lemniscate of Gerono turned about x
  function { f_lemniscate_of_gerono(x, y, z, -1) }
  contained_by { box { <-1.05, -0.5, -0.5>, <1.05, 0.5, 0.5> } }
  threshold 0
  accuracy 0.001
  max_gradient 3
  pigment { color rgb <0.4, 0.85, 0.4> } finish { phong 0.5 }
  translate <2.2, 0.2, -0.5>
}
