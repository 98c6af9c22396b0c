// Non-contiguous intervals: a hollow shell (B - A with B enclosing A), cut open by a box.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <2.5, 2, -4> look_at <0, 0, 0> angle 45 }
light_source { <4, 6, -5> color rgb 1 }
light_source { <-3, 2, -6> color rgb 0.3 }
plane { y, -1.2 pigment { color rgb 0.7 } }
difference {
  sphere { 0, 1.1 }
  sphere { 0, 0.8 }
  box { <-2, 0, -2>, <0, 2, 0> }
  pigment { color rgb <0.95, 0.75, 0.3> }
  finish { specular 0.4 roughness 0.05 }
}
sphere { 0, 0.35 pigment { color rgb <0.2, 0.6, 1> } }
