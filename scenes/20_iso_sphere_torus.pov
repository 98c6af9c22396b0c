// Isosurfaces by function: a sphere and a torus, each written as a distance function.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> angle 50 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, -1.2 pigment { color rgb 0.75 } }
isosurface {
  function { sqrt(x*x + y*y + z*z) - 1 }
  contained_by { sphere { 0, 1.1 } }
  accuracy 0.002
  max_gradient 1.1
  pigment { color rgb <1, 0.4, 0.2> } finish { phong 0.6 }
  translate x * -1.4
}
isosurface {
  function { sqrt(pow(sqrt(x*x + z*z) - 0.8, 2) + y*y) - 0.35 }
  contained_by { box { <-1.2, -0.4, -1.2>, <1.2, 0.4, 1.2> } }
  accuracy 0.002
  max_gradient 1.1
  pigment { color rgb <0.3, 0.6, 1> } finish { phong 0.6 }
  rotate x * -25
  translate x * 1.4
}
