// STRESS: tangent and axial rays on a torus. Left: torus { 1, 0.3 } seen
// exactly edge-on (camera in its plane, y = 0): the rays at the top and
// bottom of the tube graze it and the quartic has double roots. Right: a
// torus seen straight down its axis; render at an odd size (81x61) so that
// the centre pixel's ray runs exactly along the axis, through the hole.
// EXPECT: the edge-on torus is a clean bar with rounded ends, no holes or
// stray pixels along its top and bottom edges; the axial ray (centre pixel)
// sees the background through the hole; no NaN anywhere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -6> look_at <0, 0, 0> angle 60 }
light_source { <3, 5, -6> color rgb 1 }
background { color rgb <0.1, 0.1, 0.2> }
torus { 1, 0.3 translate <-1.5, 0, 0> pigment { color rgb <1, 0.6, 0.2> } }
torus { 1, 0.3 rotate -90*x translate <0, 0, 0> pigment { color rgb <0.4, 0.6, 1> } }
