// sor: surfaces of revolution, the squared radius a cubic of the height. Closed (base and cap
// discs), open, sturm, and in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

camera { location <0, 6, -12> look_at <0, 1.2, 0> angle 48 }
light_source { <-20, 40, -30> color White }
light_source { <25, 15, -10> color rgb 0.4 }
background { color rgb <0.05, 0.07, 0.1> }
plane { y, -0.01 pigment { checker color rgb 0.85 color rgb 0.35 } }

#declare Shiny = finish { phong 0.8 phong_size 40 ambient 0.15 diffuse 0.75 }

// a closed vase (the first and last points only steer)
sor { 8, <0, -0.5>, <0.6, 0>, <1, 0.6>, <0.5, 1.6>, <0.4, 2>, <0.7, 2.6>, <0.6, 3>, <0.4, 3.4>
  pigment { color rgb <0.9, 0.5, 0.2> } finish { Shiny } translate <-3.5, 0, 2> }

// the same, open: no base and no cap, seen from above
sor { 8, <0, -0.5>, <0.6, 0>, <1, 0.6>, <0.5, 1.6>, <0.4, 2>, <0.7, 2.6>, <0.6, 3>, <0.4, 3.4>
  open
  pigment { color rgb <0.3, 0.8, 0.4> } finish { Shiny } rotate -20*x translate <-0.6, 0.4, 2.5> }

// a bulb with sturm
sor { 6, <0, -1>, <0.2, 0>, <1, 0.5>, <0.9, 1.2>, <0.1, 2>, <0, 2.5>
  sturm
  pigment { color rgb <0.3, 0.5, 1> } finish { Shiny } translate <2.2, 0, 2.5> }

// CSG: a sor minus a box (the inside of a closed sor), and one intersected with a sphere
difference {
  sor { 6, <0, -1>, <0.8, 0>, <1.1, 0.8>, <0.7, 1.6>, <0.9, 2>, <1, 3>
    pigment { color rgb <1, 0.85, 0.3> } }
  box { <0, -1, 0>, <2, 3, -2> rotate 20*y }
  finish { Shiny } translate <-2, 0, -1.5> }
intersection {
  sor { 5, <1, -1>, <1, 0>, <1.2, 1>, <0.4, 2>, <0.2, 3> }
  sphere { <0, 1, 0>, 1.1 }
  pigment { color rgb <0.85, 0.3, 0.6> } finish { Shiny } translate <1.8, 0, -1.5> }
