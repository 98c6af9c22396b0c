// blob: summed fields of sphere and cylinder components (strengths positive and negative,
// components scaled into ellipsoids, rotated cylinders), the old 'component' syntax, sturm,
// a blob in CSG and one transformed as a whole.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"

camera { location <0, 4, -10> look_at <0, 0.5, 0> angle 52 }
light_source { <-10, 20, -15> color White }
light_source { <15, 8, -10> color rgb 0.3 }
background { color rgb <0.1, 0.12, 0.15> }
plane { y, -1.5 pigment { checker color rgb 0.85 color rgb 0.45 } }

#declare Shiny = finish { phong 0.7 phong_size 40 }

// two spheres melting together, a negative one carving a dent
blob { threshold 0.6
  sphere { <-0.6, 0, 0>, 1.2, 1 }
  sphere { <0.6, 0, 0>, 1.2, strength 1 }
  sphere { <0, 0.9, -0.5>, 0.8, -1.5 }
  pigment { color rgb <0.9, 0.4, 0.2> } finish { Shiny }
  translate <-3.2, 0, 0> }

// cylinders and an ellipsoid, with sturm
blob { threshold 0.5
  cylinder { <-1, 0, 0>, <1, 0, 0>, 0.6, 1 }
  cylinder { <0, -1, 0>, <0, 1.2, 0>, 0.6, 1 rotate 20*z }
  sphere { 0, 0.9, 1 scale <1, 0.5, 1.8> }
  sturm
  pigment { color rgb <0.3, 0.7, 1> } finish { Shiny }
  translate <0, 0, 0.5> }

// the old component syntax, and the whole blob scaled and rotated
blob { threshold 0.4
  component 1, 0.9, <0, 0, 0>
  component 1, 0.9, <0.7, 0.6, 0>
  component 1, 0.9, <-0.2, 1.1, 0.3>
  pigment { color rgb <0.4, 0.9, 0.4> } finish { Shiny }
  scale <1.2, 1, 1> rotate -30*y translate <3.1, -0.5, 0> }

// a blob in CSG: cut by a box
difference {
  blob { threshold 0.5
    sphere { <0, 0, 0>, 1, 1 } sphere { <0.8, 0.3, 0>, 1, 1 } }
  box { <-2, 0.1, -2>, <2, 2, -0.2> }
  pigment { color rgb <1, 0.85, 0.3> } finish { Shiny }
  translate <-1.4, -0.6, -2.6> }
