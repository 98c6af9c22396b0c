// Glass: refraction by interior { ior }, total internal reflection, and light fading through an interior.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }
camera { location <0, 1.5, -5> look_at <0, 0.3, 0> }
light_source { <4, 6, -5> color rgb 1 }
plane { y, -1 pigment { checker color rgb 0.9 color rgb 0.2 } }
plane { z, 4 pigment { checker color rgb <1, 0.5, 0.3> color rgb <0.2, 0.3, 0.8> } }
#declare Glass = interior { ior 1.5 }
sphere { <-1.2, 0, 0>, 0.9 pigment { color rgbf <1, 1, 1, 0.9> } finish { phong 0.8 } interior { Glass } }
box { <0.3, -1, -0.6>, <2, 0.8, 0.6> rotate y * 20 pigment { color rgbt <0.8, 1, 0.8, 0.7> }
      interior { ior 1.33 fade_distance 1 fade_power 2 fade_color rgb <0.2, 0.6, 0.3> } }
