// Every primitive of the foundation subset on a ground plane.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.5, 0> }
light_source { <-4, 8, -6> color rgb 1 }
plane { y, -1 pigment { color rgb <0.8, 0.8, 0.7> } }
sphere { <-2.5, 0, 0>, 0.9 pigment { color rgb <1, 0.2, 0.2> } }
box { <-0.8, -1, -0.8>, <0.8, 0.6, 0.8> pigment { color rgb <0.2, 0.8, 0.2> } }
cylinder { <2.5, -1, 0>, <2.5, 1, 0>, 0.7 pigment { color rgb <0.2, 0.3, 1> } }
cone { <-1.2, -1, 2.5>, 0.8, <-1.2, 1.2, 2.5>, 0.1 pigment { color rgb <1, 1, 0.2> } }
cylinder { <1.4, -1, 2.5>, <1.4, 0.5, 2.5>, 0.6 open pigment { color rgb <1, 0.5, 0> } }
disc { <0, 1.3, 0>, <0, 1, -0.5>, 0.7, 0.3 pigment { color rgb <0.9, 0.2, 0.9> } }
torus { 1.0, 0.25 rotate <-30, 0, 0> translate <0, 2.2, 2.5> pigment { color rgb <0.2, 0.9, 0.9> } }
