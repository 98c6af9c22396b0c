// lathe: 2-d profiles rotated about y. Linear, quadratic, cubic and Bezier splines, sturm,
// and lathes in CSG (a closed profile, cut by a box).
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

camera { location <0, 7, -13> look_at <0, 1, 0> angle 50 }
light_source { <-20, 40, -30> color White }
light_source { <25, 15, -10> color rgb 0.4 }
background { color rgb <0.05, 0.07, 0.1> }
plane { y, -0.01 pigment { checker color rgb 0.85 color rgb 0.35 } }

#declare Shiny = finish { phong 0.8 phong_size 40 ambient 0.15 diffuse 0.75 }

// a linear profile: a closed ring with a pointed rim, cut open by a box (CSG)
difference {
  lathe { linear_spline 12,
    <2, 1>, <2, -1>, <3, -1>, <3.4, -2>, <4, -1.1>, <3.6, -0.9>,
    <2.6, 0>, <3.6, 0.9>, <4, 1.1>, <3.4, 2>, <3, 1>, <2, 1> }
  box { <0, -5, 0>, <5, 5, -5> rotate 30*y }
  pigment { color rgb <0.9, 0.5, 0.2> } finish { Shiny } scale 0.45 translate <-4, 0.9, 2> }

// a quadratic profile: a vase, open at the top (seen inside)
lathe { quadratic_spline 8,
  <0, -0.2>, <0, 0>, <1, 0.2>, <1.2, 1>, <0.6, 1.8>, <0.7, 2.5>, <0.9, 2.8>, <1.2, 3.2>
  pigment { color rgb <0.3, 0.8, 0.4> } finish { Shiny } translate <-1.2, 0, 3> }

// a cubic profile, closed (its loop returns to its first interpolated point), with sturm
lathe { cubic_spline 9,
  <0.5, 0.2>, <0.8, 0>, <1.2, 0.5>, <0.9, 1.2>, <0.4, 1.6>, <0.3, 0.8>, <0.4, 0.3>, <0.8, 0>,
  <1.2, 0.5>
  sturm
  pigment { color rgb <0.3, 0.5, 1> } finish { Shiny } translate <1.5, 0, 3> }

// Bezier segments: a spinning top, from the axis back to the axis
lathe { bezier_spline 8,
  <0, 0>, <0.6, 0.2>, <1.6, 0.6>, <1.2, 1>,
  <1.2, 1>, <1, 1.3>, <0.3, 1.2>, <0, 1.8>
  pigment { color rgb <1, 0.85, 0.3> } finish { Shiny } translate <4.2, 0, 2.2> }

// a lathe intersected with a sphere, and tilted
intersection {
  lathe { linear_spline 5, <0, 0>, <1.3, 0>, <1.3, 1.4>, <0.6, 2>, <0, 2> }
  sphere { <0, 1, 0>, 1.35 }
  pigment { color rgb <0.85, 0.3, 0.6> } finish { Shiny } rotate 30*z translate <0.5, 0.3, -1.5> }
