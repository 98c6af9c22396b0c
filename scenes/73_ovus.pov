// Ovus: eggs with the bottom radius larger and smaller than the top one, one solved with
// sturm, one scaled and tilted, one rotated, and one whose top radius is twice the bottom
// one (POV-Ray makes it a sphere, with a warning).  (An ovus in CSG is refused for now.)
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -8> look_at <0, 0.8, 0> angle 50 }
light_source { <-5, 9, -6> color rgb 1 }
light_source { <6, 4, -4> color rgb 0.35 }
plane { y, -1 pigment { checker color rgb 0.85 color rgb 0.55 } }

ovus { 1, 0.6 pigment { color rgb <0.9, 0.75, 0.5> } finish { phong 0.6 } translate <-3, 0, 0.5> }
ovus { 0.5, 0.9 sturm pigment { color rgb <0.4, 0.6, 0.9> } finish { specular 0.5 roughness 0.02 } translate <-0.9, -0.5, 0.3> }
ovus { 0.8, 0.5 pigment { gradient y color_map { [0 rgb <0.9, 0.2, 0.2>] [1 rgb <1, 0.9, 0.3>] } scale 0.6 }
  scale <1, 1.3, 0.8> rotate <0, 30, -25> translate <1.2, -0.2, 0.2> }
ovus { 0.9, 0.7 pigment { color rgb <0.5, 0.85, 0.4> } finish { phong 0.4 } rotate <20, 0, 15> translate <3.3, 0.1, 0.8> }
ovus { 0.4, 0.8 pigment { color rgb <0.8, 0.5, 0.9> } translate <0.4, -1, -2.2> }
