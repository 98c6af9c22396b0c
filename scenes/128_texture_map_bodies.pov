// texture_map entries with every body texture { } takes (POV-Ray parses an entry with Parse_Texture):
// checker, tiles, object and material_map, uv-mapped or not; a checker texture with turbulence.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.6, 0> angle 50 }
light_source { <-4, 9, -5> color rgb 1 }
plane { y, 0 pigment { rgb 0.6 } }
#declare A = texture { pigment { rgb <0.9, 0.3, 0.2> } }
#declare B = texture { pigment { rgb <0.9, 0.9, 0.8> } }
box { -0.7, 0.7 texture { gradient y texture_map { [0.5 pigment { rgb <0.3, 0.5, 0.9> }]
        [0.5 uv_mapping checker texture { A } texture { B } scale 0.25] } }
  rotate <20, 30, 0> translate <-1.6, 0.8, 0> }
box { -0.7, 0.7 texture { gradient x texture_map { [0.3 checker texture { A } texture { B } scale 0.2]
        [0.6 tiles { texture { B } tile2 texture { pigment { rgb <0.2, 0.7, 0.3> } } } scale 0.3]
        [0.6 material_map { png "matmap_index.png" texture { A } texture { B } texture { pigment { rgb 0 } } } scale 0.4 ] } }
  rotate <20, 30, 0> translate <0, 0.8, 0> }
sphere { 0, 0.7 texture { gradient y texture_map { [0.5 object { sphere { <0.3, 0, 0>, 0.5 } texture { A } texture { B } } ]
       [0.5 uv_mapping material_map { png "matmap_index.png" texture { A } texture { B } texture { pigment { rgb 0 } } } ] } }
  translate <1.6, 0.8, 0> }
sphere { 0, 0.5 texture { checker texture { A } texture { pigment { rgb <0.2, 0.4, 0.9> } } scale 0.25
                            turbulence 0.5 octaves 3 } translate <0, 0.5, -2> }
