// The orthographic camera: parallel rays, the image area sized by the look_at distance.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <3, 4, -6> look_at <0, 0, 0> }
light_source { <4, 6, -5> color rgb 1 }
plane { y, -1 pigment { checker color rgb 0.8 color rgb 0.4 } }
sphere { 0, 1 pigment { color rgb <1, 0.4, 0.3> } }
box { <1.5, -1, -0.5>, <2.5, 0.5, 0.5> pigment { color rgb <0.3, 0.5, 1> } }
