// Instancing by ray transformation: an ellipsoid is a scaled, rotated unit sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0, 0> }
light_source { <4, 6, -5> color rgb 1 }
plane { y, -1.2 pigment { checker color rgb 0.9 color rgb 0.5 } }
sphere { 0, 1 scale <1.8, 0.6, 0.9> rotate <0, 30, 25> translate <-1.2, 0, 0.5>
  pigment { checker color rgb <1, 0.3, 0.2> color rgb <1, 0.9, 0.3> scale 0.25 } finish { phong 0.8 } }
sphere { 0, 1 scale <0.4, 1.1, 0.4> rotate z * -20 translate <1.8, 0, 0>
  pigment { color rgb <0.3, 0.7, 1> } finish { specular 0.6 roughness 0.02 } }
