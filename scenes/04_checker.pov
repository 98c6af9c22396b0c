// The checker pattern: on a plane, scaled, and on a transformed object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0, 0> }
light_source { <2, 8, -5> color rgb 1 }
plane { y, -1 pigment { checker color rgb <1, 1, 1> color rgb <0.1, 0.1, 0.1> scale 0.9 } }
sphere { <-1.5, 0, 0>, 1 pigment { checker rgb <1, 0, 0>, rgb <1, 1, 0> scale 0.25 } }
box { -0.8, 0.8 pigment { checker } rotate y*30 translate <1.6, -0.2, 0> }
