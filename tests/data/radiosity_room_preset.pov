// The room of radiosity_room.pov with count 100 error_bound 0.5 (rad_def.inc's presets): tests/test_radiosity.py
#version 3.7;
global_settings { assumed_gamma 1.0 radiosity { count 100 error_bound 0.5 } }
camera { location <0, 1.5, -3.5> look_at <0, 1.2, 0> angle 60 }
light_source { <0.5, 2.6, -1> color rgb 1 }
#declare W = finish { diffuse 0.8 ambient 0 }
box { <-2, 0, -4>, <2, 3, 2> inverse pigment { rgb <0.9, 0.9, 0.9> } finish { W } }
box { <-2.01, 0.01, -4>, <-1.99, 3, 2> pigment { rgb <0.9, 0.2, 0.2> } finish { W } }
box { <1.99, 0.01, -4>, <2.01, 3, 2> pigment { rgb <0.2, 0.9, 0.2> } finish { W } }
box { <-1, 0, 0>, <-0.2, 1.2, 0.8> rotate y*20 pigment { rgb 0.8 } finish { W } }
sphere { <0.8, 0.5, -0.3>, 0.5 pigment { rgb <0.3, 0.4, 0.9> } finish { W } }
