// Polynomial surfaces: quartic, cubic, poly and polynomial { xyz(i,j,k): c }, solved in
// closed form and (sturm) by Sturm sequences; bounded by intersections, clipped_by and bounded_by.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
#include "shapes.inc"
#include "shapesq.inc"

camera { location <0, 6, -16> look_at <0, 0.5, 0> angle 48 }
light_source { <-20, 40, -30> color White }
light_source { <25, 15, -10> color rgb 0.4 }
background { color rgb <0.05, 0.07, 0.1> }
plane { y, -2.5 pigment { checker color rgb 0.85 color rgb 0.35 } }

#declare Shiny = finish { phong 0.8 phong_size 40 ambient 0.15 diffuse 0.75 }

// a torus written as a quartic (major radius sqrt(40), minor sqrt(12)), Sturm's solver
object { Torus_40_12 sturm
  bounded_by { sphere { 0, 10 } }
  pigment { color rgb <0.9, 0.5, 0.2> } finish { Shiny }
  scale 0.17 rotate -60*x translate <-4.2, 1.6, 2> }

// the piriform (x^4 - x^3 + y^2 + z^2 = 0), the closed-form quartic
object { Piriform
  bounded_by { box { <0, -1, -1>, <1, 1, 1> } }
  pigment { color rgb <0.3, 0.8, 0.4> } finish { Shiny }
  scale 2.2 rotate 90*z translate <-1.2, -1, 0> }

// a cubic saddle cut by a sphere (CSG with the interval lists)
intersection {
  cubic { < 1, 0, 0, 0,  0, 0, 0,  0, 0, 0,
            0, 0, 0,  0, 0, -3, 0,  0, 0, 0 > }
  sphere { 0, 1.4 }
  pigment { color rgb <0.3, 0.5, 1> } finish { Shiny }
  rotate <-20, 30, 0> translate <1.6, 0.3, 0> }

// the same surface as a polynomial of its terms: x^3 - 3 x y^2 ... here a monkey saddle in z
polynomial { 3, xyz(3, 0, 0): 1, xyz(1, 2, 0): -3, xyz(0, 0, 1): -1
  clipped_by { cylinder { -3*z, 3*z, 1.1 } }
  bounded_by { clipped_by }
  pigment { color rgb <1, 0.85, 0.3> } finish { Shiny }
  rotate -90*x translate <4.3, 0.2, 1> }

// an order-6 poly (always Sturm's) inside a box
intersection {
  object { Sinsurf }
  box { <-1, -1, -1>, <1, 1, 1> }
  pigment { color rgb <0.85, 0.3, 0.6> } finish { Shiny }
  scale <1.4, 1.4, 0.35> rotate <-60, 0, 0> translate <0, 2.6, 3> }

// a quadric written as poly { 2 }: an ellipsoid
poly { 2, < 1, 0, 0, 0, 4, 0, 0, 1, 0, -1 >
  pigment { color rgb <0.8, 0.8, 0.85> } finish { Shiny reflection 0.2 }
  translate <2.2, -2, -3> }
