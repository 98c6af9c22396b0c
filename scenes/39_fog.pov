// Fog: a constant fog thickening with distance, seen directly, through glass and in a mirror sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -6> look_at <0, 1, 0> angle 65 }
light_source { <5, 8, -6> color rgb 1 }
light_source { <-6, 4, -2> color rgb 0.4 shadowless }
background { color rgb <0.2, 0.3, 0.6> }

fog { distance 12 color rgbf <0.75, 0.75, 0.8, 0.2> }

plane { y, 0 pigment { checker color rgb 1 color rgb 0.25 scale 1.5 } finish { reflection 0.1 } }
sphere { <0, 1.2, 1>, 1.2 pigment { color rgb 0.8 } finish { reflection 0.8 phong 0.8 } }
sphere { <-2.6, 0.8, -1>, 0.8 pigment { color rgbf <0.9, 1, 0.9, 0.9> } interior { ior 1.4 } }
sphere { <2.6, 0.8, -1>, 0.8 pigment { color rgbt <1, 0.6, 0.5, 0.6> } hollow }
#for (I, 0, 5)
  cylinder { <-4 + 1.6 * I, 0, 6 + 5 * I>, <-4 + 1.6 * I, 3, 6 + 5 * I>, 0.5 pigment { color rgb <0.9, 0.4, 0.2> } }
#end
