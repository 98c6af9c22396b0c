// An open isosurface: a wavy sheet cut by its box, with no container walls.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -5> look_at <0, 0, 0> angle 50 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, -1.5 pigment { color rgb 0.75 } }
isosurface {
  function { y - 0.25 * sin(3*x) * cos(3*z) }
  contained_by { box { <-1.5, -0.5, -1.5>, <1.5, 0.5, 1.5> } }
  open
  accuracy 0.001
  max_gradient 1.5
  pigment { color rgb <0.2, 0.6, 0.9> } finish { phong 0.5 }
  rotate y * 20
}
