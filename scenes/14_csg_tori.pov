// CSG with tori only: intersections and differences of rings.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0, 0> angle 55 }
light_source { <-4, 7, -5> color rgb 1 }
plane { y, -1.5 pigment { color rgb 0.75 } }
#declare Ring = torus { 1, 0.45 }
intersection {
  object { Ring }
  object { Ring translate <0.9, 0, 0> }
  pigment { color rgb <1, 0.4, 0.2> } finish { phong 0.7 }
  translate x * -1.6
}
difference {
  torus { 1.1, 0.45 }
  torus { 1.1, 0.3 rotate z * 90 translate x * 1.1 }
  torus { 1.1, 0.3 rotate z * 90 translate x * -1.1 }
  pigment { color rgb <0.3, 0.6, 1> } finish { phong 0.7 }
  rotate x * -30 translate x * 1.6
}
