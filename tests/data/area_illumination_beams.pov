// area_illumination and orient on the lights they were refused on: an oriented parallel light
// (its grid turned square to its axis, the same for every point; each grid point lights along
// its own axis), an oriented cylinder light (its beam about the light's axis, each grid point's
// fading), and an oriented circular spotlight with fading (each lit point's own turned grid,
// each grid point's cone and fade).  The axes lie in the ground plane, so that turning matters.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-4, 4, -3> color rgb 0.5 parallel point_at <0, 0, 0>
  area_light <5, 0, 0>, <0, 0, 5>, 5, 5 adaptive 1 circular orient area_illumination }
light_source { <2, 2.5, 0> color rgb <0.6, 0.5, 0.3> cylinder point_at <0.5, 0, 0> radius 1.5 falloff 2.5 tightness 2
  fade_distance 2 fade_power 1 area_light <5, 0, 0>, <0, 0, 5>, 4, 4 adaptive 0 circular orient area_illumination }
light_source { <2, 2.5, -3.5> color rgb <0.4, 0.5, 0.6> spotlight point_at <0, 0.5, 0> radius 12 falloff 25
  fade_distance 3 fade_power 2 area_light <2, 0, 0>, <0, 2, 0>, 5, 5 adaptive 1 circular orient area_illumination }
plane { y, 0 pigment { color rgb 0.9 } finish { diffuse 0.8 ambient 0.05 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.8 phong_size 20 specular 0.4 } }
box { <1.2, 0, 0.5>, <2.2, 0.6, 1.5> pigment { color rgb <0.3, 0.6, 0.9> } finish { specular 0.6 roughness 0.02 } }
box { <-3.4, 0, 1.2>, <-1.6, 1.8, 1.25> rotate y * -30 pigment { rgb <0.8, 0.7, 0.5> } finish { diffuse 0.6, 0.5 phong 0.5 } }
