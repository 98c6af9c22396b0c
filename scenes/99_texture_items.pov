// The texture items of issues 16 and 17 finished here: an image_map's alpha kept as the PNG stores
// it, straight and with premultiplied on (the blend divided by its opacity); uv_mapping inside
// texture_map and normal_map entries; a mesh's interpolated vertex textures (texture_list, and a
// mesh2 face's three indices); irid with a backside diffuse on a disc lit from behind; and a slope
// texture_map met after an entry with a normal, which sees that entry's normal as in POV-Ray.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -6.5> look_at <0, 0.4, 0> angle 55 }
light_source { <-4, 7, -6> color rgb 1 }
light_source { <1, 3, 8> color rgb 0.7 }
background { rgb <0.15, 0.2, 0.25> }
plane { y, -0.8 pigment { checker rgb 0.75 rgb 0.55 } }

// image_map with alpha: straight (left half), premultiplied on with a blend (right half), over a box
box { <-3.6, 1.0, 0.3>, <-1.0, 2.4, 0.4> pigment { checker rgb <1, 0.8, 0.2> rgb <0.2, 0.2, 0.6> scale 0.3 } }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "alpha_ramp.png" } } scale <1.2, 1.2, 1> translate <-3.5, 1.1, 0> }
box { <0, 0, 0>, <1, 1, 0.01> pigment { image_map { png "alpha_ramp.png" premultiplied on interpolate 2 } }
      scale <1.2, 1.2, 1> translate <-2.25, 1.1, 0> }

// uv_mapping in texture_map and normal_map entries
sphere { <-2.3, 0.1, 0>, 0.8
  texture { gradient x texture_map { [0.5 uv_mapping pigment { checker rgb <1, 0, 0> rgb 1 scale <0.1, 0.2, 1> }
                                                    finish { phong 0.5 }]
                                     [0.5 pigment { rgb <0, 0.5, 1> }] } scale 2 translate -2.3 * x } }
torus { 0.55, 0.22 rotate -70 * x translate <-0.6, 0.1, -0.5>
  normal { gradient y normal_map { [0.5 uv_mapping bumps 0.8 scale <0.05, 0.3, 1>] [0.5 uv_mapping wood 1 scale 0.2] } }
  pigment { rgb <0.9, 0.8, 0.4> } }

// interpolated vertex textures
#declare R = texture { pigment { rgb <1, 0, 0> } finish { phong 0.6 } }
#declare G = texture { pigment { rgbt <0, 1, 0, 0.4> } }
#declare B = texture { pigment { checker rgb <0, 0, 1> rgb 1 scale 0.1 } }
mesh {
  triangle { <-0.2, -0.6, 0>, <1.2, -0.6, 0>, <0.5, 1.0, 0> texture_list { R G B } }
  triangle { <1.2, -0.6, 0>, <0.5, 1.0, 0>, <1.3, 1.1, 0.4> texture_list { G B R } }
  rotate y * 10 translate <0.2, 0, 0>
}
mesh2 {
  vertex_vectors { 4, <0, -0.6, 0>, <1.2, -0.6, 0.3>, <1.2, 0.9, 0>, <0.1, 0.9, 0> }
  texture_list { 3, texture { R } texture { G } texture { B } }
  face_indices { 2, <0, 1, 2>, 0, 1, 2, <0, 2, 3>, 2, 0, 1 }
  translate <1.6, 1.2, 0.5>
}

// irid with a backside diffuse: a disc lit from behind by the second light
disc { <2.7, 0.1, 0>, -z, 0.7 pigment { rgb <0.9, 0.6, 0.3> }
       finish { diffuse 0.6, 0.5 irid { 0.6 thickness 0.8 turbulence 0.3 } } }

// slope in nested texture maps, after an entry with a normal
#declare V = texture { pigment { rgb <0.2, 0.5, 0.1> } normal { bumps 0.5 scale 0.2 } }
#declare S = texture { pigment { rgb <0.7, 0.6, 0.3> } }
#declare VS = texture { slope { -y * 3, 0, 0.5 altitude y, 0.005, 0.4 } texture_map { [0.45 V] [0.55 S] } }
sphere { <1.5, -0.2, -1.2>, 0.55 texture { gradient y scale 10 texture_map { [0 VS] [1 VS] } } }
