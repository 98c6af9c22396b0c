// One sphere, one point light: ambient plus diffuse shading.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -4> look_at <0, 0, 0> }
light_source { <5, 5, -5> color rgb <1, 1, 1> }
background { color rgb <0.1, 0.1, 0.2> }
sphere { <0, 0, 0>, 1.2 pigment { color rgb <1, 0.4, 0.1> } }
