// Antialiasing method 2 (+AM2): hard edges, fine textures and a reflection for the
// recursive supersampling to split; tests/test_adaptive_aa.py renders it with +AM2.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.2, -6> look_at <0, 0.3, 0> }
light_source { <3, 8, -5> color rgb 1 }
background { rgb <0.3, 0.45, 0.7> }
plane { y, -1 pigment { checker color rgb 1 color rgb 0.05 scale 0.6 } }
sphere { <-1.4, 0.1, 0.5>, 1.1
  pigment { rgb <0.9, 0.2, 0.1> } finish { reflection 0.45 specular 0.6 roughness 0.01 } }
box { -0.66, 0.66 pigment { gradient x color_map { [0.5 rgb <1, 0.9, 0.1>] [0.5 rgb <0.1, 0.3, 1>] }
                           scale 0.17 }
  rotate <0, 35, 0> translate <1.5, -0.3, 0> }
cylinder { <0.2, -1, 2>, <0.2, 2.5, 2>, 0.12 pigment { rgb <0.2, 0.9, 0.3> } }
