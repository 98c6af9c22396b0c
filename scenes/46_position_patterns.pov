// Patterns of the point's position alone: leopard (plain, with turbulence, on the floor), radial
// (its default map, and with frequency), quilted (control0/control1), and the density shapes
// planar, spherical, cylindrical and boxed.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.6, -6.5> look_at <0, 0.2, 0> angle 60 }
light_source { <4, 8, -6> color rgb 1 }
plane { y, -1 pigment { leopard color_map { [0 rgb <0.9, 0.7, 0.3>] [0.3 rgb <0.5, 0.3, 0.1>] [1 rgb 0] } scale 0.12 } }
sphere { <-2.4, 0, 0>, 0.75 pigment { leopard scale 0.1 } }
sphere { <-0.8, 0, 0>, 0.75
  pigment { leopard turbulence 0.4 color_map { [0 rgb <1, 0.8, 0.4>] [0.25 rgb <0.4, 0.2, 0>] [1 rgb 0] } scale 0.08 } }
sphere { <0.8, 0, 0>, 0.75 pigment { radial rotate <-60, 0, 20> } }
sphere { <2.4, 0, 0>, 0.75 pigment { radial frequency 6 phase 0.1 sine_wave rotate <-90, 0, 0> } }
box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5>
  pigment { quilted control0 0.2 control1 0.9 color_map { [0 rgb <0.2, 0.1, 0.4>] [0.6 rgb <1, 0.9, 0.7>] } scale 0.25 }
  rotate <20, 35, 0> translate <-2.4, -0.3, -1.8> }
box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5>
  pigment { quilted color_map { [0 rgb <0.4, 0.1, 0.1>] [0.6 rgb <1, 0.8, 0.8>] } scale 0.3 }
  rotate <-20, 30, 0> translate <-0.8, -0.3, -1.8> }
sphere { <0.8, -0.4, -1.8>, 0.55
  pigment { spherical color_map { [0 rgb <0, 0, 0.3>] [1 rgb <1, 1, 0.6>] } scale 0.7 translate <0.8, -0.4, -1.8> } }
sphere { <2.4, -0.4, -1.8>, 0.55
  pigment { boxed color_map { [0 rgb <0.2, 0.3, 0>] [1 rgb <1, 0.5, 0.2>] } scale 0.5 rotate <30, 40, 0> translate <2.4, -0.4, -1.8> } }
cylinder { <-2, 1.5, 1.5>, <2, 1.5, 1.5>, 0.4
  pigment { planar color_map { [0 rgb <0.1, 0.1, 0.1>] [1 rgb <0.3, 1, 0.6>] } scale <1, 0.35, 1> translate <0, 1.5, 1.5> } }
cylinder { <3, -1, 2.5>, <3, 2.5, 2.5>, 0.5
  pigment { cylindrical frequency 3 color_map { [0 rgb <0.6, 0.2, 0.1>] [1 rgb <1, 1, 1>] } translate <3, 0, 2.5> } }
