// Spotlights (radius, falloff, tightness), a cylinder light, a faded point light and a parallel light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -8> look_at <0, 0.5, 0> angle 60 }

// a hard-edged white spot, a soft tight red one, a wide green one
light_source { <-2.5, 6, -1> color rgb 1 spotlight point_at <-2.5, 0, 0.5> radius 10 falloff 14 }
light_source { <2, 5, -3> color rgb <1, 0.3, 0.2> spotlight point_at <2, 0, 1> radius 8 falloff 30 tightness 20 }
light_source { <0, 8, 2> color rgb <0.2, 0.6, 0.3> spotlight point_at <0, 0, 2> radius 15 falloff 25 tightness 3 }
// a blue beam along x, through the middle sphere
light_source { <-6, 1, 0> color rgb <0.3, 0.4, 1> cylinder point_at <0, 1, 0> radius 0.4 falloff 0.9 tightness 1 }
// a faded light low on the right, and a dim parallel light from behind the camera
light_source { <4, 1.5, -2> color rgb <1, 0.9, 0.6> fade_distance 2 fade_power 2 }
light_source { <0, 20, -30> color rgb 0.15 parallel point_at <0, 0, 0> }

plane { y, 0 pigment { checker color rgb 0.9 color rgb 0.6 } }
plane { z, 4 pigment { color rgb 0.8 } }
sphere { <-2.5, 0.8, 0.5>, 0.8 pigment { color rgb 0.9 } finish { phong 0.6 } }
sphere { <0, 1, 0>, 1 pigment { color rgb <0.9, 0.9, 0.7> } finish { specular 0.5 roughness 0.02 } }
box { <1.4, 0, 0.4>, <2.6, 1.2, 1.6> pigment { color rgb 0.8 } }
cylinder { <3.5, 0, -1.5>, <3.5, 2.5, -1.5>, 0.3 pigment { color rgb 0.9 } }
