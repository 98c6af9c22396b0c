// inverse: a half-space cut by intersecting with an inverted sphere; difference = intersection with inverse.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0, 0> }
light_source { <3, 7, -5> color rgb 1 }
plane { y, -1 pigment { color rgb 0.7 } }
intersection {
  box { <-1, -1, -1>, <1, 1, 1> }
  sphere { <0, 1, -1>, 0.9 inverse }
  pigment { color rgb <0.9, 0.5, 0.2> }
  rotate y * 20 translate x * -1.5
}
difference {
  box { <-1, -1, -1>, <1, 1, 1> }
  sphere { <0, 1, -1>, 0.9 }
  pigment { color rgb <0.2, 0.7, 0.4> }
  rotate y * -20 translate x * 1.5
}
