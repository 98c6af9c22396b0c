// Superellipsoids: a rounded box, a pillow, a sphere-like <1,1>, a star with e, n > 2, and a rounded cube minus a sphere.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 3.4, -8> look_at <0, 0.6, 0> angle 52 }
light_source { <-6, 9, -7> color rgb 0.9 }
light_source { <7, 5, -4> color rgb <0.45, 0.45, 0.55> }

plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.45 scale 0.75 } }

#declare Shiny = finish { phong 0.5 phong_size 30 }

// the back row: a rounded box, a pillow (round across, flat on top), a sphere-like one
superellipsoid { <0.15, 0.15> scale 0.8 translate <-2.9, 0.8, 2.2>
  pigment { color rgb <0.9, 0.35, 0.25> } finish { Shiny } }
superellipsoid { <1, 0.25> scale <1, 1, 0.45> rotate x*90 rotate y*20 translate <0, 0.45, 2.4>
  pigment { color rgb <0.3, 0.55, 0.9> } finish { Shiny } }
superellipsoid { <1, 1> scale 0.8 translate <2.9, 0.8, 2.2>
  pigment { color rgb <0.95, 0.8, 0.3> } finish { Shiny } }

// the front row: a star (both exponents above 2), and CSG
superellipsoid { <2.6, 2.4> scale 0.95 rotate <25, 35, 0> translate <-1.6, 1.0, -1.2>
  pigment { color rgb <0.4, 0.85, 0.45> } finish { Shiny } }
difference {
  superellipsoid { <0.3, 0.3> }
  sphere { <0.25, 0.55, -0.95>, 0.8 }
  pigment { color rgb <0.85, 0.55, 0.9> } finish { Shiny }
  scale 0.8 rotate y*25 translate <1.6, 0.8, -1.2>
}
intersection {
  superellipsoid { <0.5, 1.5> }
  box { <-2, -2, -2>, <2, 0.4, 2> }
  pigment { color rgb <0.9, 0.9, 0.85> } finish { Shiny }
  scale 0.55 rotate x*-90 translate <0, 0.55, -2.9>
}
