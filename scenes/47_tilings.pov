// Tilings with lists of colours: brick (its default colours, and brick_size/mortar), hexagon,
// square and triangular (default colours and given ones, and fewer colours than tiles).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4.5, -7> look_at <0, 0, 0.5> angle 60 }
light_source { <4, 8, -6> color rgb 1 }
plane { y, -1 pigment { hexagon color rgb <0.9, 0.9, 0.8>, color rgb <0.3, 0.4, 0.6> scale 0.4 } }
box { <-3.5, -1, 2>, <3.5, 1.5, 2.5> pigment { brick scale 0.06 } }
box { <-3.4, -1, -1.6>, <-1.6, 0.4, 0.2>
  pigment { brick color rgb <0.9, 0.85, 0.8>, color rgb <0.5, 0.2, 0.1> brick_size <1, 0.45, 0.7> mortar 0.08 scale 0.6 }
  rotate <0, 25, 0> }
box { <-1.2, -1, -1.6>, <0.6, 0.4, 0.2> pigment { square scale 0.3 rotate <0, 20, 0> } }
box { <1.0, -1, -1.6>, <2.8, 0.4, 0.2> pigment { triangular scale 0.35 } }
sphere { <1.9, 0.9, 0.9>, 0.6
  pigment { triangular color rgb 1, color rgb 0, color rgb <1, 0.5, 0> scale 0.15 rotate <60, 0, 0> } }
sphere { <-0.3, 0.9, 0.9>, 0.6 pigment { hexagon scale 0.12 rotate <-50, 0, 0> } }
sphere { <-2.4, 0.9, 0.9>, 0.6
  pigment { square color rgb <0.1, 0.1, 0.1>, color rgb 1 turbulence 0.3 scale 0.2 rotate <-60, 0, 0> } }
