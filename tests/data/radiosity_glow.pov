// A dark room lit only by a glowing sphere (finish emission) through radiosity: tests/test_radiosity.py
#version 3.7;
global_settings { assumed_gamma 1.0 radiosity { count 60 recursion_limit 2 } }
camera { location <0, 1.5, -3.5> look_at <0, 1.0, 0> angle 60 }
#declare W = finish { diffuse 0.8 ambient 0 }
box { <-2, 0, -4>, <2, 3, 2> inverse pigment { rgb <0.9, 0.85, 0.8> } finish { W } }
box { <-1.2, 0, 0.2>, <-0.4, 0.9, 1.0> pigment { rgb <0.9, 0.3, 0.2> } finish { W } }
sphere { <0.6, 0.6, 0>, 0.4 pigment { rgb <1, 0.9, 0.6> } finish { emission 2 diffuse 0 } }
