// Mirrors: reflection between spheres, limited by max_trace_level and adc_bailout.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 4 adc_bailout 0.01 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> }
light_source { <4, 8, -6> color rgb 1 }
background { color rgb <0.3, 0.5, 0.8> }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.2 } finish { reflection 0.2 } }
sphere { <-1.1, 0, 0>, 1 pigment { color rgb 0.2 } finish { reflection 0.8 diffuse 0.2 } }
sphere { < 1.1, 0, 0>, 1 pigment { color rgb <1, 0.3, 0.2> } finish { reflection <0.5, 0.6, 0.7> phong 1 } }
sphere { <0, 0.2, 2>, 1.2 pigment { color rgb <0.2, 0.8, 0.3> } finish { reflection 0.4 } }
