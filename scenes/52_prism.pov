// prism: 2-d outlines swept along y. Linear, quadratic, cubic and Bezier splines; linear and conic
// sweeps; an outline with a hole (two loops), an open prism, sturm, and prisms in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

camera { location <0, 9, -15> look_at <0, 0.6, 0> angle 48 }
light_source { <-20, 40, -30> color White }
light_source { <25, 15, -10> color rgb 0.4 }
background { color rgb <0.05, 0.07, 0.1> }
plane { y, -0.01 pigment { checker color rgb 0.85 color rgb 0.35 } }

#declare Shiny = finish { phong 0.8 phong_size 40 ambient 0.15 diffuse 0.75 }
#declare Star = array[11] { < 0.2, -1.0>, < 0.2,  0.2>, < 1.0, -0.2>, < 1.0,  0.2>, < 0.2,  1.0>,
  <-0.2,  1.0>, <-1.0,  0.2>, <-1.0, -0.2>, <-0.2,  0.2>, <-0.2, -1.0>, < 0.2, -1.0> }

// a linear outline, extruded (the default spline and sweep)
prism { 0, 1, 11, Star[0], Star[1], Star[2], Star[3], Star[4], Star[5], Star[6], Star[7], Star[8],
  Star[9], Star[10]
  pigment { color rgb <0.9, 0.5, 0.2> } finish { Shiny } scale 1.3 translate <-4.5, 0, 2.5> }

// the same points as a quadratic spline (the first point only steers), conic sweep, upside down
prism { quadratic_spline conic_sweep 0.3, 1, 12
  < 0.2, -1.0>, < 0.2,  0.2>, < 1.0, -0.2>, < 1.0,  0.2>, < 0.2,  1.0>,
  <-0.2,  1.0>, <-1.0,  0.2>, <-1.0, -0.2>, <-0.2,  0.2>, <-0.2, -1.0>,
  < 0.2, -1.0>, < 0.2,  0.2>
  pigment { color rgb <0.3, 0.8, 0.4> } finish { Shiny }
  rotate 180*x translate <-1.5, 1, 2.5> scale 1.5 }

// a cubic spline, with sturm
prism { cubic_spline 0, 0.6, 13
  <-0.2, -1.0>,
  < 0.2, -1.0>, < 0.2,  0.2>, < 1.0, -0.2>, < 1.0,  0.2>, < 0.2,  1.0>,
  <-0.2,  1.0>, <-1.0,  0.2>, <-1.0, -0.2>, <-0.2,  0.2>, <-0.2, -1.0>,
  < 0.2, -1.0>,
  < 0.2,  0.2>
  sturm
  pigment { color rgb <0.3, 0.5, 1> } finish { Shiny } scale 1.4 rotate 20*y translate <1.5, 0, 3> }

// Bezier segments: a rounded square, and a square hole in it (two loops, even-odd)
prism { bezier_spline linear_sweep -0.5, 0.5, 32
  <-1, -1>, <-0.3, -1.4>, <0.3, -1.4>, <1, -1>,
  <1, -1>, <1.4, -0.3>, <1.4, 0.3>, <1, 1>,
  <1, 1>, <0.3, 1.4>, <-0.3, 1.4>, <-1, 1>,
  <-1, 1>, <-1.4, 0.3>, <-1.4, -0.3>, <-1, -1>,
  <-0.4, -0.4>, <0, -0.4>, <0, -0.4>, <0.4, -0.4>,  <0.4, -0.4>, <0.4, 0>, <0.4, 0>, <0.4, 0.4>,
  <0.4, 0.4>, <0, 0.4>, <0, 0.4>, <-0.4, 0.4>,  <-0.4, 0.4>, <-0.4, 0>, <-0.4, 0>, <-0.4, -0.4>
  pigment { color rgb <1, 0.85, 0.3> } finish { Shiny }
  rotate <-60, 20, 0> translate <4.5, 1.6, 3> }

// an open linear prism with a hole, seen from above: the walls without caps
prism { linear_spline 0, 0.8, 10
  <-1, -1>, <1, -1>, <1, 1>, <-1, 1>, <-1, -1>,
  <-0.5, -0.5>, <0.5, -0.5>, <0.5, 0.5>, <-0.5, 0.5>, <-0.5, -0.5>
  open
  pigment { color rgb <0.85, 0.3, 0.6> } finish { Shiny } rotate 30*y translate <-4, 0, -2> }

// CSG: a star prism minus a cylinder, and intersected with a sphere
difference {
  prism { 0, 1, 11, Star[0], Star[1], Star[2], Star[3], Star[4], Star[5], Star[6], Star[7], Star[8],
    Star[9], Star[10] scale <1.5, 1, 1.5> }
  cylinder { <0, -1, 0>, <0, 2, 0>, 0.35 }
  pigment { color rgb <0.6, 0.9, 0.9> } finish { Shiny } rotate -15*y translate <0, 0, -2.5> }
intersection {
  prism { conic_sweep 0.2, 1, 4, <-1, -1>, <1, -1>, <0, 1.2>, <-1, -1> scale <1.6, 2.4, 1.6> }
  sphere { <0, 1.3, 0>, 1.2 }
  pigment { color rgb <0.9, 0.9, 0.5> } finish { Shiny } translate <3.5, -0.4, -2.5> }
