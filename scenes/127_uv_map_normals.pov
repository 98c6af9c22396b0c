// uv_mapping over a texture_map, material_map or average whose entries have normals: the entries'
// normals turned through the map's transforms into uv space, and from there by the transforms after
// a texture { uv_mapping ... } (an object's uv_mapping flag: uv space stands for world space).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6.5> look_at <0, 0.3, 0> angle 58 }
light_source { <-4, 9, -5> color rgb 1 }
light_source { <5, 4, -6> color rgb 0.3 }
plane { y, 0 pigment { rgb 0.6 } }
#declare A = texture { pigment { rgb <0.9, 0.3, 0.2> } normal { bumps 0.8 scale 0.03 } finish { phong 0.6 } }
#declare B = texture { pigment { rgb <0.9, 0.9, 0.8> } normal { gradient x 0.6 scale 0.05 } finish { phong 0.6 } }
// texture { uv_mapping checker ... }, turned by the object's rotate after it
sphere { 0, 0.8 texture { uv_mapping checker texture { A } texture { B } scale <0.125, 0.25, 1> }
  rotate <30, 40, 0> translate <-2.1, 0.8, 0> }
// an object's uv_mapping over a texture_map
sphere { 0, 0.8 uv_mapping texture { gradient x texture_map { [0.5 A] [0.5 B] } scale 0.2 rotate 20*z }
  rotate <30, 40, 0> translate <-0.7, 0.8, 0> }
// texture { uv_mapping average ... }
sphere { 0, 0.8 texture { uv_mapping average texture_map { [1 A] [1 B] } scale 0.5 rotate 30*z }
  rotate <-20, 10, 0> translate <0.7, 0.8, 0> }
// a texture_map entry uv-mapped as a whole
#declare C = texture { uv_mapping checker texture { A } texture { B } scale 0.25 }
box { -0.7, 0.7 texture { gradient y texture_map { [0.5 pigment { rgb <0.3, 0.5, 0.9> }] [0.5 C] } }
  rotate <20, 30, 0> translate <2.1, 0.8, 0> }
// an object's uv_mapping inside a turned union: the union's turn does not reach the normals
union { sphere { 0, 0.7 uv_mapping texture { gradient x texture_map { [0.5 A] [0.5 B] } scale 0.2 } }
  rotate <0, 0, 50> translate <-1.2, 0.5, -2.3> }
// texture { uv_mapping material_map { ... } }
box { -0.6, 0.6 texture { uv_mapping material_map { png "matmap_index.png" texture { A } texture { B }
        texture { pigment { rgb <0.2, 0.6, 0.3> } normal { dents 0.8 scale 0.05 } } } scale 0.5 }
  rotate <-25, 35, 0> translate <1.1, 0.6, -2.3> }
