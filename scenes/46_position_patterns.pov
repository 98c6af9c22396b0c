// Patterns of the point's position alone: leopard (the square of the mean of sin x, sin y, sin z).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -5.5> look_at <0, 0.2, 0> angle 60 }
light_source { <4, 8, -6> color rgb 1 }
plane { y, -1 pigment { leopard color_map { [0 rgb <0.9, 0.7, 0.3>] [0.3 rgb <0.5, 0.3, 0.1>] [1 rgb 0] } scale 0.12 } }
sphere { <-1.5, 0, 0>, 0.9 pigment { leopard scale 0.1 } }
sphere { <1.5, 0, 0>, 0.9
  pigment { leopard turbulence 0.4 color_map { [0 rgb <1, 0.8, 0.4>] [0.25 rgb <0.4, 0.2, 0>] [1 rgb 0] } scale 0.08 } }
