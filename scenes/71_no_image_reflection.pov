// no_image and no_reflection: a sphere only its reflection and shadow show, one the mirror
// does not show, one only its shadow shows; through glass (refracted image rays) and in a
// union flagged as a whole.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 1, 0> }
light_source { <-4, 8, -5> color rgb 1 }
plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.4 } }
box { <-3, 0, 2>, <3, 3, 2.2> pigment { color rgb 0.2 } finish { reflection 0.8 } }
sphere { <-1.5, 1, 0>, 0.8 pigment { color rgb <1, 0.2, 0.2> } no_image }
sphere { <0, 1, 0>, 0.8 pigment { color rgb <0.2, 1, 0.2> } no_reflection }
sphere { <1.5, 1, 0>, 0.8 pigment { color rgb <0.2, 0.2, 1> } no_image no_reflection }
sphere { <0, 0.4, -2>, 0.4 pigment { color rgbf <1, 1, 1, 0.9> } interior { ior 1.5 } finish { reflection 0.3 } }
union { sphere { <-2.5, 0.3, -1.5>, 0.3 } box { <2.2, 0, -1.8>, <2.8, 0.6, -1.2> } pigment { color rgb <1, 0.8, 0.2> } no_reflection }
