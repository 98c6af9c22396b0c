// Two coloured lights, a shadowless light, a no_shadow object, ambient_light.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.6, 0.6, 1> }
camera { location <0, 4, -7> look_at <0, 0, 0> }
light_source { <-5, 6, -3> color rgb <1, 0.6, 0.6> }
light_source { < 5, 6, -3> color rgb <0.5, 0.5, 1> }
light_source { < 0, 2, -8> color rgb 0.2 shadowless }
plane { y, -1 pigment { color rgb 1 } }
sphere { <-1.3, 0, 0>, 1 pigment { color rgb 1 } }
box { <0.5, -1, -0.7>, <2, 1.2, 0.7> pigment { color rgb <1, 1, 0.5> } no_shadow }
cylinder { <0, -1, 2>, <0, 2, 2>, 0.3 pigment { color rgb 0.8 } finish { ambient 0.3 } }
