// area_illumination: full area lighting by every point of the grid, on an adaptive square point
// light, a circular spotlight with fading (each grid point's cone and fade), and a backside-lit
// panel (diffuse 0.6, 0.5) that faces some of a light's grid points but not its centre.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.8, 0> angle 55 }
light_source { <-2, 3, -1> color rgb 0.7 area_light <4, 0, 0>, <0, 0, 4>, 5, 5 adaptive 1 area_illumination }
light_source { <3, 2.5, -3> color rgb <0.5, 0.45, 0.4> spotlight point_at <0, 0, 0> radius 15 falloff 30
  fade_distance 4 fade_power 2 area_light <2, 0, 0>, <0, 2, 0>, 4, 6 circular area_illumination on }
light_source { <-2.6, 1.4, 2.6> color rgb 0.6 area_light <3, 0, 0>, <0, 2.5, 0>, 4, 4 adaptive 0 area_illumination }
plane { y, 0 pigment { color rgb 0.9 } finish { diffuse 0.8 ambient 0.05 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.8 phong_size 20 specular 0.4 } }
box { <1.2, 0, 0.5>, <2.2, 0.6, 1.5> pigment { color rgb <0.3, 0.6, 0.9> } finish { specular 0.6 roughness 0.02 } }
box { <-3.4, 0, 1.2>, <-1.6, 1.8, 1.25> rotate y * -30 pigment { rgb <0.8, 0.7, 0.5> } finish { diffuse 0.6, 0.5 phong 0.5 } }
