// Area lights on a parallel light (5 x 5, adaptive 1) and a cylinder light (6 x 6 circular): each
// grid point's shadow rays run parallel to its own axis, towards point_at (POV-Ray's rule).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -8> look_at <0, 0.5, 0> angle 55 }
light_source { <-6, 10, -4> color rgb 0.7 parallel point_at <0, 0, 0> area_light <3, 0, 0>, <0, 0, 3>, 5, 5 adaptive 1 }
light_source { <5, 6, -2> color rgb <0.5, 0.45, 0.4> cylinder point_at <0, 0, 0> radius 3 falloff 5 tightness 1
  area_light <1.5, 0, 0>, <0, 1.5, 0>, 6, 6 adaptive 0 circular }
plane { y, 0 pigment { color rgb 0.9 } finish { diffuse 0.8 ambient 0.05 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
box { <1.4, 0, -1.5>, <2.2, 2.6, -0.7> pigment { color rgb <0.3, 0.6, 0.9> } }
cylinder { <-2.5, 0, 1>, <-2.5, 3, 1>, 0.2 pigment { rgb 0.8 } }
