// area_illumination on oriented circular point lights: each lit point's own grid directions.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.8, 0> angle 50 }
light_source { <-2, 2.5, -1> color rgb 0.8 area_light <3, 0, 0>, <0, 0, 3>, 5, 5 adaptive 1 circular orient area_illumination }
light_source { <3, 3, 2> color rgb 0.4 area_light <2, 0, 0>, <0, 2, 0>, 4, 4 circular orient area_illumination }
plane { y, 0 pigment { color rgb 0.9 } finish { diffuse 0.8 ambient 0.05 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.8 phong_size 20 specular 0.4 } }
box { <1.2, 0, 0.5>, <2.2, 0.6, 1.5> pigment { color rgb <0.3, 0.6, 0.9> } }
