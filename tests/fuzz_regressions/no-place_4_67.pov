// translate, rotate, scale, matrix and transform{} on objects.
#version 3.7;
#declare FZA = array[1e308][100000];
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0, 0> }
light_source { <3, 6, -4> color rgb 1 }
plane { y, -1.2 pigment { color rgb 0.6 } }
#declare Squash = transform { scale <1.5, 0.5, 1> rotate <0, 0, 30> }
sphere { 0, 1 transform Squash translate <-2, 0, 0> pigment { color rgb <1, 0.3, 0.3> } }
box { -0.7, 0.7 rotate <30, 45, 0> pigment { color rgb <0.3, 1, 0.3> } }
box { -0.6, 0.6 matrix <1, 0, 0,  0.6, 1, 0,  0, 0, 1,  2.2, 0, 0> pigment { color rgb <0.3, 0.4, 1> } }
cylinder { -x, x, 0.3 scale <1, 2, 1> rotate y*60 translate <0, 0.6, 2> pigment { color rgb <1, 1, 0.3> } }
