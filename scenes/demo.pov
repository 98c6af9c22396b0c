// povc's demo: every foundation feature in one scene.
#version 3.7;
#include "colors.inc"
global_settings { assumed_gamma 1.0 max_trace_level 5 }
camera { location <0, 3.5, -8> look_at <0, 0.6, 0> angle 55 right x * image_width / image_height }
light_source { <-6, 9, -7> color rgb <1, 0.95, 0.9> }
light_source { < 7, 5, -4> color rgb <0.3, 0.35, 0.5> }
background { color rgb <0.05, 0.07, 0.12> }
plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.25 } finish { reflection 0.15 } }
#declare Chrome = finish { ambient 0.05 diffuse 0.2 reflection 0.7 phong 1 phong_size 120 }
#declare Ring = 8;
#declare I = 0;
#while (I < Ring)
  #declare Hue = I / Ring;
  sphere { <2.8, 0.45, 0>, 0.45 rotate y * (I * 360 / Ring + 22.5)
    pigment { color rgb <1 - Hue, 0.3 + 0.5 * Hue, Hue> } finish { specular 0.6 roughness 0.03 } }
  #declare I = I + 1;
#end
sphere { <0, 1.2, 0>, 1.2 pigment { color rgb 0.9 } finish { Chrome } }
box { -0.5, 0.5 scale <1, 0.4, 1> rotate y * 30 translate <-1.6, 0.2, -2.2> pigment { color Orange } }
cylinder { <1.8, 0, -2.0>, <1.8, 1.4, -2.0>, 0.35 pigment { color rgb <0.3, 0.6, 1> } finish { phong 0.8 } }
torus { 0.6, 0.15 rotate x * 70 translate <0, 0.5, -2.8> pigment { color Gold } finish { phong 0.5 metallic } }
