// Area lights: soft shadows of a full grid (the default: every sample), of adaptive grids
// (adaptive 0 and 1: corners first, quarters where they differ), of a circular light, of
// an oriented spotlight, and through a transparent sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -8> look_at <0, 0.3, 0> angle 55 }

light_source { <-4, 7, -3> color rgb 0.55 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 }
light_source { <5, 6, -1> color rgb 0.35 area_light <1.5, 0, 0>, <0, 1.5, 0>, 9, 9 adaptive 1 }
light_source { <0, 8, 4> color rgb <0.3, 0.3, 0.25> area_light <3, 0, 0>, <0, 0, 3>, 8, 8 adaptive 0 circular }
light_source { <1, 9, -6> color rgb <0.5, 0.45, 0.4>
  spotlight point_at <1, 0, 0> radius 14 falloff 22
  area_light <1.2, 0, 0>, <0, 0, 1.2>, 6, 6 adaptive 2 circular orient }

plane { y, 0 pigment { color rgb 0.9 } finish { diffuse 0.9 ambient 0.05 } }
sphere { <-1.6, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.5 } }
box { <0.4, 0, -0.6>, <1.6, 2.2, 0.6> rotate y * 25 pigment { color rgb <0.3, 0.6, 0.9> } }
sphere { <2.8, 0.8, -1.8>, 0.8 pigment { color rgbf <0.6, 1, 0.6, 0.8> } finish { ambient 0 diffuse 0.2 } }
cylinder { <-3.2, 0, -2.2>, <-3.2, 2.5, -2.2>, 0.15 pigment { color rgb 0.8 } }
